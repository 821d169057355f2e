"""nbgrader round trip: generate_assignment gives `make student`, autograde gives `make grade`'s grades.

nbgrader is an instructor's tool in its own environment (``make grade-env``: ``.venv-grade``, made
by ``make test`` too), not in the students' ``.venv``. Everything runs offline in a temporary
course folder with its SQLite gradebook there. Without the environment the test skips, saying
why (``.venv-grade/NBGRADER-UNAVAILABLE`` holds pip's reason when nbgrader could not be
installed); with ``CI`` set a missing environment is a failure.
"""

from __future__ import annotations

import json
import os
import subprocess
import textwrap
from pathlib import Path

import nbformat
import pytest

from _grade_sheet import EXERCISES, SHEET, build_sheet, fill, solutions
from kinlab.tools import grade, nbgrader_cells, nbgrader_course, student

#: The classroom tier (make test-class): nbgrader's round trip, in the instructors' .venv-grade.
pytestmark = pytest.mark.classroom

REPO = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((REPO / "notebooks").glob("[0-9][0-9]_*.ipynb"))
GRADE_BIN = Path(os.environ.get("KINLAB_GRADE_VENV", REPO / ".venv-grade")) / "bin"


def _nbgrader_bin() -> Path:
    unavailable = GRADE_BIN.parent / "NBGRADER-UNAVAILABLE"
    if unavailable.is_file():
        pytest.skip("nbgrader could not be installed: " + unavailable.read_text(encoding="utf-8").strip()[-400:])
    if not (GRADE_BIN / "nbgrader").is_file():
        msg = f"no nbgrader in {GRADE_BIN} (make grade-env creates it; make test does too)"
        if os.environ.get("CI"):
            pytest.fail(msg + "; CI is set, so this is a failure, not a skip")
        pytest.skip(msg)
    return GRADE_BIN


def run(cmd, cwd, bin_dir, timeout=600):
    env = dict(os.environ, PATH=f"{bin_dir}{os.pathsep}{os.environ.get('PATH', '')}",
               PYTHONHASHSEED="0", MPLBACKEND="Agg", PYDEVD_DISABLE_FILE_VALIDATION="1")
    for key in ("KINLAB_GRADING", "KINLAB_GRADING_RAISE", "NBGRADER_EXECUTION", "VIRTUAL_ENV", "PYTHONPATH"):
        env.pop(key, None)
    proc = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    assert proc.returncode == 0, f"{' '.join(map(str, cmd))} failed:\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}"
    return proc


GRADEBOOK_SCORES = textwrap.dedent("""
    import json, sys
    from nbgrader.api import Gradebook
    out = {}
    with Gradebook(sys.argv[1]) as gb:
        for assignment in gb.assignments:
            for nb in assignment.notebooks:
                for sub in nb.submissions:
                    row = out.setdefault(sub.student.id, {})
                    for g in sub.grades:
                        if g.cell.cell_type == "code":
                            row[f"{nb.name}:{g.name}"] = g.auto_score
    print(json.dumps(out))
""")


def _release(release_nb):
    return nbformat.read(release_nb, as_version=4)


@pytest.fixture(scope="module")
def course(tmp_path_factory):
    """A course with three assignments: every notebook (generate only), 00_start_here and the sheet."""
    bin_dir = _nbgrader_bin()
    root = tmp_path_factory.mktemp("nbgrader") / "course"
    nbgrader_course.setup_course(root, NOTEBOOKS, "all")
    nbgrader_course.setup_course(root, [REPO / "notebooks" / "00_start_here.ipynb"], "ps1")
    nbgrader_course.setup_course(root, [(SHEET, build_sheet(edition=False))], "ps2")
    for a in ("all", "ps1", "ps2"):
        run([bin_dir / "nbgrader", "generate_assignment", a, "--force"], root, bin_dir)
    return root, bin_dir


def test_config_gives_the_student_editions_stubs(tmp_path):
    text = nbgrader_course.config_text(tmp_path)
    assert repr("\n".join(student.STUB)) in text and repr(student.MD_STUB) in text
    assert f"sqlite:///{tmp_path.resolve() / 'gradebook.db'}" in text


def test_generate_assignment_is_make_student(course):
    """Every notebook: nbgrader's release has the cells, sources and no outputs of `make student`."""
    root, _ = course
    for path in NOTEBOOKS:
        ours, _ = student.student_notebook(nbformat.read(path, as_version=4), path.name)
        theirs = _release(root / "release" / "all" / path.name)
        assert [c.cell_type for c in theirs.cells] == [c.cell_type for c in ours.cells], path.name
        for i, (a, b) in enumerate(zip(theirs.cells, ours.cells)):
            assert a.source == b.source, f"{path.name} cell {i}"
        assert all(c.outputs == [] for c in theirs.cells if c.cell_type == "code")
        graded = [c.metadata["nbgrader"]["grade_id"] for c in theirs.cells
                  if c.metadata.get("nbgrader", {}).get("grade") and c.cell_type == "code"]
        assert graded == [e.checker for e in grade.notebook_exercises(path)], path.name


def _hand_in(root, assignment, name, nb):
    folder = root / "submitted" / name / assignment
    folder.mkdir(parents=True)
    nbformat.write(nb, folder / (SHEET if assignment == "ps2" else "00_start_here.ipynb"))


def test_autograde_gives_the_grades_of_make_grade(course, tmp_path):
    root, bin_dir = course
    sol = solutions()
    ps1 = _release(root / "release" / "ps1" / "00_start_here.ipynb")
    ps2 = _release(root / "release" / "ps2" / SHEET)

    def sheet(**bodies):
        nb = nbformat.from_dict(json.loads(json.dumps(ps2)))
        for ex, body in bodies.items():
            fill(nb, ex, body)
        return nb

    def start(body=None):
        nb = nbformat.from_dict(json.loads(json.dumps(ps1)))
        if body:
            fill(nb, "rotate_point_2d", body)
        return nb

    _hand_in(root, "ps1", "ada", start(sol["rotate_point_2d"]))
    _hand_in(root, "ps1", "ben", start("x, y = point\nreturn np.array([x * np.cos(angle) + y * np.sin(angle), "
                                       "-x * np.sin(angle) + y * np.cos(angle)])"))
    _hand_in(root, "ps1", "cy", start())
    _hand_in(root, "ps2", "ada", sheet(**{e: sol[e] for e in EXERCISES}))
    _hand_in(root, "ps2", "ben", sheet(**{e: sol[e] for e in EXERCISES[:3]},
                                       polar_time="return s"))
    _hand_in(root, "ps2", "cy", sheet(rotate_point_2d=sol["rotate_point_2d"], nearest_rotation="return M"))
    _hand_in(root, "ps2", "dee", sheet())
    for a in ("ps1", "ps2"):
        run([bin_dir / "nbgrader", "autograde", a, "--force"], root, bin_dir)
    db = f"sqlite:///{root / 'gradebook.db'}"
    theirs = json.loads(run([bin_dir / "python", "-c", GRADEBOOK_SCORES, db], root, bin_dir).stdout)

    sources = tmp_path / "sources"
    sources.mkdir()
    for a in ("ps1", "ps2"):
        for nb in (root / "source" / a).glob("*.ipynb"):
            (sources / nb.name).write_bytes(nb.read_bytes())
    ours = grade.grade(root / "submitted", tmp_path / "grades", source=sources, jobs=2, log=None)

    assert sorted(theirs) == sorted(ours["students"]) == ["ada", "ben", "cy", "dee"]
    for s, row in ours["students"].items():
        for column, g in row.items():
            nb_name, ex = column.split(":")
            score = theirs[s].get(f"{nb_name}:check_{ex}")
            if g["status"] == "missing":            # not handed in: nbgrader has no submission either
                assert score in (None, 0.0), (s, column)
                continue
            assert score == (1.0 if g["status"] == "passed" else 0.0), (s, column, g, score)
        assert ours["totals"][s] == sum(v or 0 for v in theirs[s].values()), s
    assert ours["totals"] == {"ada": 6, "ben": 3, "cy": 1, "dee": 0}
    assert ours["students"]["ben"]["90_problem_sheet:polar_time"]["status"] == "failed"


def test_autograded_cells_raise_check_failed(course):
    """In nbgrader a failing test cell raises (the score is 0); a passing one prints its verdict."""
    root, _ = course
    nb = nbformat.read(root / "autograded" / "ben" / "ps1" / "00_start_here.ipynb", as_version=4)
    cell = next(c for c in nb.cells if c.metadata.get("nbgrader", {}).get("grade_id") == "check_rotate_point_2d")
    errors = [o for o in cell.outputs if o.output_type == "error"]
    assert errors and errors[0].ename == "CheckFailed" and "you turned clockwise" in errors[0].evalue
    nb = nbformat.read(root / "autograded" / "ada" / "ps1" / "00_start_here.ipynb", as_version=4)
    cell = next(c for c in nb.cells if c.metadata.get("nbgrader", {}).get("grade_id") == "check_rotate_point_2d")
    assert not [o for o in cell.outputs if o.output_type == "error"]
    assert "passed all" in json.dumps(cell.outputs)


def test_rule_metadata_is_valid_for_nbgrader_in_every_notebook(course):
    """nbgrader's own validator accepts the rule's metadata (generate_assignment would have failed too)."""
    root, bin_dir = course
    code = ("import sys, nbformat\nfrom nbgrader.nbgraderformat import MetadataValidator\n"
            "for p in sys.argv[1:]:\n    MetadataValidator().validate_nb(nbformat.read(p, as_version=4))\n"
            "print('ok', len(sys.argv) - 1)")
    paths = sorted(str(p) for p in (root / "source" / "all").glob("*.ipynb"))
    assert run([bin_dir / "python", "-c", code] + paths, root, bin_dir).stdout.strip() == f"ok {len(NOTEBOOKS)}"
    for p in paths:
        nb = nbformat.read(p, as_version=4)
        assert nbgrader_cells.points(nb) == sum(c.metadata.get("nbgrader", {}).get("points", 0)
                                                for c in nb.cells if c.cell_type == "code")
