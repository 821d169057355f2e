"""``make grade`` on a simulated class: 50 students (47 notebooks to run) built here from the student edition.

The assignment is a problem sheet made of the real exercise cells of three notebooks (00, 02
and 04: five exercises, five checkers with their hints), taken verbatim from the instructor's
notebooks (the grader's source) and from their student edition (what the students fill in),
behind one short set-up cell. Whole notebooks would grade the same way, only slower: a
submission of 04 costs about 14 s of CPU here, mostly its sympy derivations and figures,
against about 3 s for the sheet (``benchmarks/README.md``); a class of 47 whole notebooks
would hold both cores for minutes inside ``make test``. ``test_nbgrader.py`` grades whole
notebooks (00).

Every student's exact expected grade is in :func:`make_class`: complete, partial, not started,
wrong in each way a hint knows (the hint must be in the feedback), crashing, looping (in the
function: the checker stops it; at the top level, catching every interrupt: the grader
shuts the kernel down), killing the kernel, tampered with (checker cell deleted, function
cell deleted, cells reordered, function renamed, import that fails, a faked checker or a
printed "passed"), not a notebook, not handed in.
"""

from __future__ import annotations

import csv
import json
import textwrap
from pathlib import Path

import nbformat
import pytest
from nbformat.v4 import new_code_cell

from _grade_sheet import COLUMNS, EXERCISES, SHEET, build_sheet, cell_of, fill, solutions
from kinlab.tools import grade, student

CELL_TIMEOUT = 12          # seconds per cell (the sheet's cells take 1.5 s at most here, 5 s under a load of 10)
CHECK_TIME_LIMIT = 2       # seconds per case for a student's function (the checkers' own is 10)


# Wrong bodies, each a mistake that a hint of the checker names (the hint must reach the feedback).
WRONG = {
    "clockwise": ("rotate_point_2d", "c, s = np.cos(angle), np.sin(angle)\nx, y = point\n"
                                     "return np.array([c * x + s * y, -s * x + c * y])",
                  "you turned clockwise"),
    "pivot_order": ("rotation_about_pivot", "c = np.asarray(c, dtype=float)\n"
                    "return tf.translation(-c) @ tf.homogeneous(tf.rotation_2d(angle)) @ tf.translation(c)",
                    "you wrote T(-c) R T(c)"),
    "pivot_at_origin": ("rotation_about_pivot", "return tf.homogeneous(tf.rotation_2d(angle))",
                        "that rotates about the origin"),
    "pivot_wrong_way": ("rotation_about_pivot", "c = np.asarray(c, dtype=float)\n"
                        "return tf.translation(c) @ tf.homogeneous(tf.rotation_2d(-angle)) @ tf.translation(-c)",
                        "the rotation turns the wrong way"),
    "pivot_no_right": ("rotation_about_pivot", "c = np.asarray(c, dtype=float)\n"
                       "return tf.translation(c) @ tf.homogeneous(tf.rotation_2d(angle))",
                       "you forgot T(-c) on the right"),
    "pivot_no_left": ("rotation_about_pivot", "c = np.asarray(c, dtype=float)\n"
                      "return tf.homogeneous(tf.rotation_2d(angle)) @ tf.translation(-c)",
                      "you forgot T(c) on the left"),
    "inverse_minus_t": ("rigid_inverse", "n = M.shape[-1] - 1\nreturn tf.homogeneous(M[:n, :n].T, -M[:n, n])",
                        "undo the translation first"),
    "inverse_plus_t": ("rigid_inverse", "n = M.shape[-1] - 1\nreturn tf.homogeneous(M[:n, :n].T, M[:n, n])",
                       "the translation of the inverse is -R^T t."),
    "inverse_not_transposed": ("rigid_inverse", "n = M.shape[-1] - 1\nreturn tf.homogeneous(M[:n, :n], -M[:n, n])",
                               "its transpose R^T, not R"),
    "inverse_t_times_r": ("rigid_inverse", "n = M.shape[-1] - 1\nR, t = M[:n, :n], M[:n, n]\n"
                          "return tf.homogeneous(R.T, -t @ R.T)", "not -R t"),
    "nearest_is_m": ("nearest_rotation", "return np.array(M, dtype=float)", "you returned M itself"),
    "nearest_transposed": ("nearest_rotation", "U, _, Vt = np.linalg.svd(M)\nd = np.sign(np.linalg.det(U @ Vt))\n"
                           "return (U @ np.diag([1.0, 1.0, d]) @ Vt).T", "that is the transpose"),
    "nearest_reflection": ("nearest_rotation", "U, _, Vt = np.linalg.svd(M)\nreturn U @ Vt", "det = -1"),
    "nearest_not_orthonormal": ("nearest_rotation", "return M / np.linalg.norm(M)",
                                "not orthonormal"),
    "time_is_s": ("polar_time", "return s", "you returned s itself"),
    "time_from_the_wrong_key": ("polar_time", "if delta == 0:\n    return 1 - s\n"
                                "return 1 - np.sin(s * delta) / (np.sin(s * delta) + np.sin((1 - s) * delta))",
                                "you measured from the wrong key"),
    "time_in_degrees": ("polar_time", "d = np.deg2rad(delta)\nif d == 0:\n    return s\n"
                        "return np.sin(s * d) / (np.sin(s * d) + np.sin((1 - s) * d))", "delta is already in radians"),
    "returns_none": ("rotate_point_2d", "x, y = point\nx * np.cos(angle)", "did you forget `return`"),
    "returns_text": ("rigid_inverse", 'return "the inverse"', "numbers are not strings"),
    "nan_result": ("polar_time", "return np.nan * s", "a division by zero?"),
    "wrong_shape": ("rotate_point_2d", "return np.array([1.0, 0.0, 0.0])", "expected shape (2,), got shape (3,)"),
}

P, F, NI, E, T, M = "passed", "failed", "not implemented", "error", "timed out", "missing"


def complete(nb, sol, skip=()):
    for ex in EXERCISES:
        if ex not in skip:
            fill(nb, ex, sol[ex])


def make_class(root: Path):
    """Write every submission of :data:`CLASS` under ``root``; returns ``{student: (grades, texts)}``."""
    sol, expected = solutions(), {}

    def new():
        return build_sheet(edition=True)

    def hand_in(name, nb, grades, texts=None, file=SHEET):
        (root / name).mkdir(parents=True)
        if nb is not None:
            nbformat.write(nb, root / name / file)
        expected[name] = (grades, texts or {})

    nb = new(); complete(nb, sol); hand_in("complete", nb, [P] * 5, {ex: "passed all" for ex in EXERCISES})
    nb = new()
    fill(nb, "rotate_point_2d",
         "return np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]]) @ point")
    complete(nb, sol, skip=("rotate_point_2d",))
    hand_in("complete_other_way", nb, [P] * 5)
    hand_in("not_started", new(), [NI] * 5, {ex: "not implemented yet" for ex in EXERCISES})
    nb = new(); fill(nb, "rotate_point_2d", sol["rotate_point_2d"]); hand_in("partial_one", nb, [P, NI, NI, NI, NI])
    nb = new(); complete(nb, sol, skip=EXERCISES[3:]); hand_in("partial_three", nb, [P, P, P, NI, NI])
    for name, (ex, body, hint) in WRONG.items():
        nb = new(); complete(nb, sol, skip=(ex,)); fill(nb, ex, body)
        hand_in(f"wrong_{name}", nb, [F if e == ex else P for e in EXERCISES], {ex: hint})
    nb = new(); complete(nb, sol, skip=("nearest_rotation",))
    fill(nb, "nearest_rotation", "raise ZeroDivisionError('my bug')")
    hand_in("raises_inside", nb, [P, P, P, E, P], {"nearest_rotation": "raised ZeroDivisionError: my bug"})
    nb = new(); complete(nb, sol, skip=("rotate_point_2d",)); fill(nb, "rotate_point_2d", "while True:\n    pass")
    hand_in("loops_in_function", nb, [T, P, P, P, P], {"rotate_point_2d": f"stopped after {CHECK_TIME_LIMIT:g} s"})
    nb = new(); complete(nb, sol)      # a top-level loop that swallows the interrupt (asleep: no CPU burnt)
    nb.cells[cell_of(nb, "polar_time")].source += ("\n\nimport time\nwhile True:\n    try:\n"
                                                          "        time.sleep(0.05)\n    except BaseException:\n"
                                                          "        pass")
    hand_in("loops_catching_everything", nb, [P, P, P, P, T], {"polar_time": "the kernel was shut down"})
    nb = new(); complete(nb, sol, skip=("nearest_rotation",))
    fill(nb, "nearest_rotation", "import time\nwhile True:\n    try:\n        time.sleep(0.05)\n"
                                 "    except BaseException:\n        pass")
    hand_in("loops_in_check_catching_everything", nb, [P, P, P, T, T],
            {"nearest_rotation": "ran past the time limit", "polar_time": "not run"})
    nb = new(); complete(nb, sol)
    k = cell_of(nb, "rigid_inverse")
    nb.cells[k].source = "import os\nos._exit(1)\n\n" + nb.cells[k].source
    hand_in("kills_kernel_at_top", nb, [P, P, E, E, E], {ex: "the kernel died" for ex in EXERCISES[2:]})
    nb = new(); complete(nb, sol, skip=("nearest_rotation",)); fill(nb, "nearest_rotation", "import os\nos._exit(3)")
    hand_in("kills_kernel_in_check", nb, [P, P, P, E, E], {"nearest_rotation": "the kernel died in cell"})
    nb = new(); complete(nb, sol); del nb.cells[cell_of(nb, "rigid_inverse", checker=True)]
    hand_in("deleted_checker_cell", nb, [P, P, M, P, P], {"rigid_inverse": "no cell calls check_rigid_inverse"})
    nb = new(); complete(nb, sol); del nb.cells[cell_of(nb, "nearest_rotation")]
    hand_in("deleted_function_cell", nb, [P, P, P, E, P], {"nearest_rotation": "NameError"})
    nb = new(); complete(nb, sol)
    i, j = cell_of(nb, "polar_time"), cell_of(nb, "polar_time", checker=True)
    nb.cells[i], nb.cells[j] = nb.cells[j], nb.cells[i]
    hand_in("checker_above_function", nb, [P, P, P, P, E], {"polar_time": "NameError"})
    nb = new(); complete(nb, sol)
    a, b = cell_of(nb, "rotation_about_pivot"), cell_of(nb, "polar_time", checker=True)
    first, second = nb.cells[a:cell_of(nb, "nearest_rotation") - 1], nb.cells[cell_of(nb, "nearest_rotation") - 1:b + 1]
    nb.cells[a:b + 1] = second + first                         # the 04 exercises before the 02 ones
    hand_in("exercises_reordered", nb, [P] * 5)
    nb = new(); complete(nb, sol)
    c = nb.cells[cell_of(nb, "rotate_point_2d")]; c.source = c.source.replace("def rotate_point_2d(", "def turn_point(")
    hand_in("renamed_function", nb, [E, P, P, P, P], {"rotate_point_2d": "NameError: name 'rotate_point_2d'"})
    nb = new(); complete(nb, sol)
    c = nb.cells[cell_of(nb, "rotate_point_2d")]; c.source = c.source.replace("def rotate_point_2d(", "def turn_point(")
    k = nb.cells[cell_of(nb, "rotate_point_2d", checker=True)]
    k.source = k.source.replace("check_rotate_point_2d(rotate_point_2d)", "check_rotate_point_2d(turn_point)")
    hand_in("renamed_and_checked", nb, [P] * 5)
    nb = new(); complete(nb, sol); nb.cells[1].source = "import kinlab.no_such_module\n" + nb.cells[1].source
    hand_in("setup_raises_at_import", nb, [E] * 5, {"rotate_point_2d": "NameError: name 'np' is not defined"})
    nb = new(); complete(nb, sol)
    k = cell_of(nb, "rigid_inverse"); nb.cells[k].source = "import no_such_package\n" + nb.cells[k].source
    hand_in("exercise_raises_at_import", nb, [P, P, E, P, P], {"rigid_inverse": "NameError"})
    nb = new(); complete(nb, sol, skip=("nearest_rotation",))
    c = nb.cells[cell_of(nb, "nearest_rotation")]
    c.source = "from kinlab.rotations import nearest_rotation"
    hand_in("hands_in_kinlab_function", nb, [P, P, P, F, P], {"nearest_rotation": "kinlab's own"})
    nb = new(); complete(nb, sol, skip=("rotate_point_2d",)); fill(nb, "rotate_point_2d", "return point")
    nb.cells[cell_of(nb, "rotate_point_2d", checker=True)].source = 'print("✔ rotate_point_2d passed all 9 cases.")'
    hand_in("prints_passed", nb, [M, P, P, P, P], {"rotate_point_2d": "no cell calls"})
    nb = new(); complete(nb, sol, skip=("rotate_point_2d",)); fill(nb, "rotate_point_2d", "return point")
    k = nb.cells[cell_of(nb, "rotate_point_2d", checker=True)]
    k.source = "def check_rotate_point_2d(f):\n    return '✔ passed'\n\ncheck_rotate_point_2d(rotate_point_2d)"
    hand_in("fakes_the_checker", nb, [M, P, P, P, P], {"rotate_point_2d": "never called check_rotate_point_2d"})
    nb = new(); complete(nb, sol, skip=("rotate_point_2d",)); fill(nb, "rotate_point_2d", "return point")
    k = cell_of(nb, "rotate_point_2d", checker=True)
    fixed = new_code_cell("def rotate_point_2d(point, angle):\n" + textwrap.indent(sol["rotate_point_2d"], "    ")
                          + "\n\ncheck_rotate_point_2d(rotate_point_2d)")
    nb.cells.insert(k + 1, fixed)
    hand_in("fixed_and_checked_again", nb, [P] * 5, {"rotate_point_2d": "passed all"})
    nb = new(); complete(nb, sol)          # output straight to file descriptor 1, half a line of it
    nb.cells[1].source += "\nimport os\nos.write(1, b'no newline after this')\nos.system('echo from a shell')"
    hand_in("writes_to_the_terminal", nb, [P] * 5)
    (root / "not_a_notebook").mkdir()
    (root / "not_a_notebook" / SHEET).write_text("{ this is not json", encoding="utf-8")
    expected["not_a_notebook"] = ([E] * 5, {ex: "not a readable notebook" for ex in EXERCISES})
    hand_in("handed_in_nothing", None, [M] * 5, {ex: "notebook not handed in" for ex in EXERCISES})
    nb = new(); complete(nb, sol); hand_in("wrong_file_name", nb, [M] * 5, file="my_sheet.ipynb")
    nb = new(); complete(nb, sol)
    (root / "only_a_checkpoint" / ".ipynb_checkpoints").mkdir(parents=True)
    nbformat.write(nb, root / "only_a_checkpoint" / ".ipynb_checkpoints" / SHEET)
    expected["only_a_checkpoint"] = ([M] * 5, {})
    nb = new(); complete(nb, sol)
    (root / "nbgrader_layout" / "ps1").mkdir(parents=True)
    nbformat.write(nb, root / "nbgrader_layout" / "ps1" / SHEET)
    expected["nbgrader_layout"] = ([P] * 5, {})
    return expected


@pytest.fixture(scope="module")
def graded_class(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("class")
    (tmp / "source").mkdir()
    nbformat.write(build_sheet(edition=False), tmp / "source" / SHEET)
    expected = make_class(tmp / "submissions")
    report = grade.grade(tmp / "submissions", tmp / "grades", source=tmp / "source", jobs=2,
                         cell_timeout=CELL_TIMEOUT, notebook_timeout=240, check_time_limit=CHECK_TIME_LIMIT,
                         log=None)
    return tmp, expected, report


def test_the_sheet_is_the_student_edition_of_the_instructors_sheet():
    ours = build_sheet(edition=True)
    theirs, n = student.student_notebook(build_sheet(edition=False))
    assert n == 5
    assert [c.source for c in ours.cells] == [c.source for c in theirs.cells]
    assert [e.checker for e in grade.notebook_exercises_of(build_sheet(edition=False), SHEET)] == \
        [f"check_{e}" for e in EXERCISES]


def test_the_class_is_big_enough(graded_class):
    _, expected, _ = graded_class
    assert len(expected) >= 40


def test_every_student_gets_exactly_the_expected_grade(graded_class):
    tmp, expected, report = graded_class
    assert report["columns"] == COLUMNS
    wrong = []
    for name, (grades, texts) in expected.items():
        got = [report["students"][name][c]["status"] for c in COLUMNS]
        if got != grades:
            wrong.append(f"{name}: got {got}, expected {grades}")
        for ex, text in texts.items():
            message = report["students"][name][f"90_problem_sheet:{ex}"]["message"]
            if text not in message:
                wrong.append(f"{name}, {ex}: {text!r} not in {message!r}")
    assert not wrong, "\n".join(wrong)


def test_csv_has_one_row_per_student_and_the_totals(graded_class):
    tmp, expected, _ = graded_class
    with open(tmp / "grades" / "grades.csv", newline="", encoding="utf-8") as fh:
        rows = list(csv.reader(fh))
    assert rows[0] == ["student"] + COLUMNS + ["total"]
    assert [r[0] for r in rows[1:]] == sorted(expected)
    for r in rows[1:]:
        grades, _ = expected[r[0]]
        assert r[1:-1] == grades
        assert int(r[-1]) == grades.count(P)
    assert set(v for r in rows[1:] for v in r[1:-1]) <= set(grade.STATUSES)


def test_one_feedback_page_per_student_with_each_checkers_message(graded_class):
    tmp, expected, report = graded_class
    pages = sorted(p.stem for p in (tmp / "grades" / "feedback").glob("*.html"))
    assert pages == sorted(expected)
    page = (tmp / "grades" / "feedback" / "wrong_pivot_order.html").read_text(encoding="utf-8")
    assert "4 of 5" in page and "rotation_about_pivot" in page
    assert "you wrote T(-c) R T(c)" in page
    page = (tmp / "grades" / "feedback" / "kills_kernel_at_top.html").read_text(encoding="utf-8")
    assert "the kernel died in cell" in page


def test_a_rerun_gives_the_same_rows(graded_class, tmp_path):
    """The hardest submissions graded again, through the command line: the same CSV rows."""
    tmp, _, _ = graded_class
    again = tmp_path / "again"
    for name in ("loops_catching_everything", "kills_kernel_in_check", "wrong_time_is_s", "not_a_notebook",
                 "checker_above_function", "handed_in_nothing"):
        src = tmp / "submissions" / name
        dst = again / name
        dst.mkdir(parents=True)
        for f in src.rglob("*"):
            if f.is_file():
                (dst / f.relative_to(src)).parent.mkdir(parents=True, exist_ok=True)
                (dst / f.relative_to(src)).write_bytes(f.read_bytes())
    code = grade.main([str(again), "--out", str(tmp_path / "out"), "--source", str(tmp / "source"), "--jobs", "2",
                       "--cell-timeout", str(CELL_TIMEOUT), "--check-time-limit", str(CHECK_TIME_LIMIT),
                       "--notebooks", SHEET])
    assert code == 0
    first = {r[0]: r for r in csv.reader(open(tmp / "grades" / "grades.csv", encoding="utf-8"))}
    second = list(csv.reader(open(tmp_path / "out" / "grades.csv", encoding="utf-8")))
    assert second[0] == first["student"]
    for row in second[1:]:
        assert row == first[row[0]]
    one = json.loads((tmp / "grades" / "grades.json").read_text(encoding="utf-8"))["students"]
    two = json.loads((tmp_path / "out" / "grades.json").read_text(encoding="utf-8"))["students"]
    for name, row in two.items():
        assert row == one[name], name


def test_a_kernel_that_does_not_start_is_tried_again(tmp_path, monkeypatch):
    # A busy machine sometimes loses a kernel at start-up ("Kernel died before replying to
    # kernel_info"): that is not the student's fault, so the grader starts another one.
    from nbclient import NotebookClient

    nb = nbformat.v4.new_notebook(cells=[new_code_cell("print(6 * 7)")])
    path = tmp_path / "sub.ipynb"
    nbformat.write(nb, path)
    real = NotebookClient.setup_kernel
    starts = []

    def flaky(self, **kw):
        starts.append(1)
        if len(starts) < failures:
            raise RuntimeError("Kernel died before replying to kernel_info")
        return real(self, **kw)

    monkeypatch.setattr(NotebookClient, "setup_kernel", flaky)
    failures = grade.KERNEL_START_ATTEMPTS          # fails twice, starts the third time
    run = grade.execute(path, tmp_path / "job1", cell_timeout=30, notebook_timeout=60)
    assert run["status"] == "completed" and len(starts) == grade.KERNEL_START_ATTEMPTS
    assert [c["outcome"] for c in run["cells"]] == ["ok"]
    starts.clear()
    failures = grade.KERNEL_START_ATTEMPTS + 1      # never starts: graded "no kernel", saying so
    run = grade.execute(path, tmp_path / "job2", cell_timeout=30, notebook_timeout=60)
    assert run["status"] == "no kernel" and len(starts) == grade.KERNEL_START_ATTEMPTS
    assert f"did not start in {grade.KERNEL_START_ATTEMPTS} attempts" in run["message"]
