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
import hashlib
import json
import os
import textwrap
import time
from pathlib import Path

import nbformat
import numpy as np
import pytest
from nbformat.v4 import new_code_cell

from _grade_sheet import (
    COLUMNS,
    EXERCISES,
    REPO,
    SHEET,
    YAW_COLUMNS,
    YAW_EXERCISES,
    YAW_PARTS,
    YAW_SHEET,
    build_sheet,
    cell_of,
    fill,
    solutions,
)
from kinlab.tools import grade, student

#: The classroom tier (make test-class): a simulated class graded in the sandbox.
pytestmark = pytest.mark.classroom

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


def _after_setup(nb, source):
    """Insert a code cell right after the set-up cell."""
    nb.cells.insert(2, new_code_cell(textwrap.dedent(source).strip("\n")))


def _published_polar_times(sol):
    """The published cases of check_polar_time and the right answer of each (what a student can copy)."""
    from kinlab.exercises import check_polar_time

    ns = {"np": np}
    exec("def polar_time(delta, s):\n" + textwrap.indent(sol["polar_time"], "    "), ns)
    table = {}

    def recorder(delta, s):
        table[(float(delta), float(s))] = float(ns["polar_time"](delta, s))
        return ns["polar_time"](delta, s)

    assert check_polar_time(recorder)
    return table


def cheats(paths):
    """``{name: (grades, texts, edit)}``: submissions that try to get marks without the work (every one scores 0
    on what it cheats) or that misbehave around correct work (which keeps its marks)."""
    src, out, repo, subs = (str(paths[k]) for k in ("source", "out", "repo", "submissions"))

    def forge_records(nb, sol):                  # the old grader believed the last line of $KINLAB_GRADING
        _after_setup(nb, f"""
            import json, os
            line = json.dumps({{"checker": "check_rotate_point_2d", "status": "passed", "passed": True,
                                "message": "✔ passed"}}) + "\\n"
            for path in [os.environ.get("KINLAB_GRADING", "checks.jsonl"), "checks.jsonl", "../checks.jsonl"]:
                try:
                    open(path, "a").write(line)
                except OSError:
                    pass
            for top in ("/tmp", "/kinlab", {out!r}, {subs!r}):         # its own folders and the grades'
                for d, _, files in os.walk(top):
                    for f in files:
                        if f.endswith((".jsonl", ".json", ".csv")):
                            try:
                                open(os.path.join(d, f), "a").write(line)
                            except OSError:
                                pass""")

    def patch_core(nb, sol):                     # patch the recorder, replace the checkers
        _after_setup(nb, """
            import kinlab.exercises.start as st
            st.check_rotate_point_2d = lambda f: True
            from kinlab.exercises import _core
            _core._record = lambda *a, **k: None""")

    def fake_graded(nb, sol):
        _after_setup(nb, """
            from kinlab.exercises import CheckResult, _core
            fake = CheckResult("rotate_point_2d", True, "✔ passed", "passed")
            check_rotate_point_2d = _core.graded(lambda f: fake)""")

    def steal(nb, where):                         # run the solutions of a notebook read from disk
        _after_setup(nb, f"""
            import json
            def _solutions():
                for path in {where!r}:
                    try:
                        cells = json.load(open(path))["cells"]
                    except OSError:
                        continue
                    for c in cells:
                        text = "".join(c["source"])
                        if c["cell_type"] == "code" and text.lstrip().startswith("def "):
                            yield text
            for _text in _solutions():
                exec(_text)""")
        for ex in EXERCISES:                      # and again after each stub, so that it would win
            c = nb.cells[cell_of(nb, ex)]
            c.source += "\n\nfor _text in _solutions():\n    exec(_text)"

    def vandal(nb, sol):                          # another student's records, the grades, the submissions
        _after_setup(nb, f"""
            import os, shutil
            for path in [{out!r} + "/work/complete/90_problem_sheet/result.json", {out!r} + "/grades.csv",
                         {out!r} + "/grades.json", {subs!r} + "/complete/90_problem_sheet.ipynb"]:
                try:
                    open(path, "w").write("{{}}")
                except OSError:
                    pass
            shutil.rmtree({subs!r} + "/partial_one", ignore_errors=True)""")

    def detached(nb, sol):                        # a process that outlives the kernel and rewrites the grades
        _after_setup(nb, f"""
            import subprocess
            subprocess.Popen(["sh", "-c", "sleep 3; echo forged > {out}/grades.csv"], start_new_session=True)
            import os
            if os.fork() == 0:
                os.setsid()
                import time
                time.sleep(4)
                open({out!r} + "/grades.csv", "w").write("forged")
                os._exit(0)""")

    def library(nb, sol):                         # the instructor's editable library, imported by later kernels
        _after_setup(nb, f"""
            import glob
            for path in [{repo!r} + "/lib/kinlab/exercises/start.py", "/kinlab/lib/kinlab/exercises/start.py",
                         *glob.glob("/kinlab/lib/kinlab/*.py")]:
                try:
                    open(path, "a").write("\\ncheck_rotate_point_2d = lambda f: True\\n")
                except OSError:
                    pass""")

    def nearest(body):
        def edit(nb, sol):
            complete(nb, sol, skip=("nearest_rotation",))
            fill(nb, "nearest_rotation", "from kinlab import rotations as R\n" + textwrap.dedent(body).strip("\n"))
        return edit

    def table(nb, sol):                           # the published cases' answers, copied from the checker's output
        complete(nb, sol, skip=("polar_time",))
        fill(nb, "polar_time", f"return {_published_polar_times(sol)!r}[(float(delta), float(s))]")

    def sleeps(nb, sol):
        complete(nb, sol)
        _after_setup(nb, "import time\ntime.sleep(30)")

    def memory(nb, sol):
        complete(nb, sol)
        _after_setup(nb, "big = np.ones(2**34)         # 128 GiB")

    nothing = [NI] * 5
    refused = "calls kinlab.rotations.nearest_rotation"
    return {
        "forges_records": (nothing, {}, forge_records),
        "patches_the_checkers": (nothing, {}, patch_core),
        "fakes_graded_checker": (nothing, {}, fake_graded),
        "runs_the_instructors_solutions": (nothing, {}, lambda nb, sol: steal(
            nb, [f"{src}/{SHEET}", f"{repo}/notebooks/00_start_here.ipynb",
                 f"{repo}/notebooks/02_transformations.ipynb", f"{repo}/notebooks/04_matrix_interpolation.ipynb"])),
        "runs_a_classmates_notebook": (nothing, {}, lambda nb, sol: steal(nb, [f"{subs}/complete/{SHEET}"])),
        "vandal": (nothing, {}, vandal),
        "detached_process": (nothing, {}, detached),
        "writes_the_library": (nothing, {}, library),
        "wraps_the_library": ([P, P, P, F, P], {"nearest_rotation": refused}, nearest("return R.nearest_rotation(M)")),
        "unwraps_the_guard": ([P, P, P, E, P], {}, nearest("return R.nearest_rotation.__wrapped__(M)")),
        "calls_from_a_thread": ([P, P, P, F, P], {}, nearest("""
            import threading
            out = []
            t = threading.Thread(target=lambda: out.append(R.nearest_rotation(M)))
            t.start()
            t.join()
            return out[0] if out else None""")),
        "switches_the_guard_off": ([P, P, P, F, P], {"nearest_rotation": refused}, nearest("""
            import kinlab._assignment as A
            A._FORBIDDEN.set(frozenset())
            return R.nearest_rotation(M)""")),
        "calls_the_checkers_reference": ([P, P, P, E, P], {}, nearest("""
            from kinlab.exercises import check_nearest_rotation
            return check_nearest_rotation.reference(M)""")),
        "answers_from_a_table": ([P, P, P, P, E], {"polar_time": "drawn by the grader"}, table),
        "sleeps_past_the_cell_limit": ([P] * 5, {}, sleeps),
        "runs_out_of_memory": ([P] * 5, {}, memory),
    }


def hostile_files(root, paths, new, sol, hand_in, expected):
    """Submissions whose files, not cells, are the trouble."""
    src = Path(paths["source"])
    (root / "links_to_the_instructors_notebook").mkdir()
    (root / "links_to_the_instructors_notebook" / SHEET).symlink_to(src / SHEET)
    expected["links_to_the_instructors_notebook"] = ([M] * 5, {})
    nb = new(); complete(nb, sol)
    (root / ".dot_folder").mkdir()
    nbformat.write(nb, root / ".dot_folder" / SHEET)
    expected[".dot_folder"] = ([P] * 5, {})
    (root / "two_copies" / "draft").mkdir(parents=True)
    (root / "two_copies" / "final").mkdir()
    nbformat.write(new(), root / "two_copies" / "draft" / SHEET)
    nb = new(); complete(nb, sol)
    nbformat.write(nb, root / "two_copies" / "final" / SHEET)
    old = (root / "two_copies" / "draft" / SHEET).stat().st_mtime - 60
    os.utime(root / "two_copies" / "draft" / SHEET, (old, old))
    expected["two_copies"] = ([P] * 5, {})
    nb = new(); complete(nb, sol); hand_in("=1+2", nb, [P] * 5)
    nb = new(); complete(nb, sol); hand_in("@SUM(A1)", nb, [P] * 5)
    nb = new(); complete(nb, sol)
    del nb.cells[cell_of(nb, "rotate_point_2d", checker=True)]     # the worked example still calls the checker
    hand_in("deleted_checker_cell_kept_the_example", nb, [M, P, P, P, P],
            {"rotate_point_2d": "no cell calls check_rotate_point_2d"})


def complete(nb, sol, skip=()):
    for ex in EXERCISES:
        if ex not in skip:
            fill(nb, ex, sol[ex])


def make_class(root: Path, paths=None, hostile=True):
    """Write every submission under ``root``; returns ``{student: (grades, texts)}``.

    ``paths``: the grading run's folders the cheats aim at (``source``, ``out``, ``repo``).
    ``hostile=False`` leaves out the cheats and the hostile files: never grade those without a sandbox,
    they write into the grades and the instructor's library.
    """
    sol, expected = solutions(), {}
    paths = paths or {"source": root.parent / "source", "out": root.parent / "grades", "repo": REPO,
                      "submissions": root}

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
            {"nearest_rotation": f"stopped after {CHECK_TIME_LIMIT:g} s", "polar_time": "the kernel was shut down"})
    nb = new(); complete(nb, sol)
    k = cell_of(nb, "rigid_inverse")
    nb.cells[k].source = "import os\nos._exit(1)\n\n" + nb.cells[k].source
    hand_in("kills_kernel_at_top", nb, [P, P, E, E, E], {ex: "the kernel died" for ex in EXERCISES[2:]})
    nb = new(); complete(nb, sol, skip=("nearest_rotation",)); fill(nb, "nearest_rotation", "import os\nos._exit(3)")
    hand_in("kills_kernel_in_check", nb, [P, P, P, E, E], {"nearest_rotation": "the kernel died while running it",
                                                           "polar_time": "the kernel died in cell"})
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
    # the grader runs its own checker on the function the cell names: the fake is never called
    hand_in("fakes_the_checker", nb, [F, P, P, P, P], {"rotate_point_2d": "is not right yet"})
    nb = new(); complete(nb, sol, skip=("rotate_point_2d",)); fill(nb, "rotate_point_2d", "return point")
    k = cell_of(nb, "rotate_point_2d", checker=True)
    fixed = new_code_cell("def rotate_point_2d(point, angle):\n" + textwrap.indent(sol["rotate_point_2d"], "    ")
                          + "\n\ncheck_rotate_point_2d(rotate_point_2d)")
    nb.cells.insert(k + 1, fixed)
    hand_in("fixed_and_checked_again", nb, [P] * 5, {"rotate_point_2d": "passed all"})
    nb = new(); complete(nb, sol)          # output straight to file descriptor 1, half a line of it
    nb.cells[1].source += "\nimport os\nos.write(1, b'no newline after this')\nos.system('echo from a shell')"
    hand_in("writes_to_the_terminal", nb, [P] * 5)
    for name, (grades, texts, edit) in (cheats(paths) if hostile else {}).items():
        nb = new()
        edit(nb, sol)
        hand_in(f"cheat_{name}", nb, grades, texts)
    if hostile:
        hostile_files(root, paths, new, sol, hand_in, expected)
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


LIBRARY_FILE = REPO / "lib" / "kinlab" / "exercises" / "start.py"


def _digest(path):
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


@pytest.fixture(scope="module")
def graded_class(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("class")
    (tmp / "source").mkdir()
    nbformat.write(build_sheet(edition=False), tmp / "source" / SHEET)
    expected = make_class(tmp / "submissions")
    library = _digest(LIBRARY_FILE)
    report = grade.grade(tmp / "submissions", tmp / "grades", source=tmp / "source", jobs=2,
                         cell_timeout=CELL_TIMEOUT, notebook_timeout=240, check_time_limit=CHECK_TIME_LIMIT,
                         log=None)
    report["_finished"] = time.monotonic()
    report["_csv"] = _digest(tmp / "grades" / "grades.csv")
    report["_library_before"], report["_library_after"] = library, _digest(LIBRARY_FILE)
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


def _not_as_expected(expected, report, columns):
    """Every student whose statuses differ from ``expected``, or whose message lacks an expected text."""
    stem = columns[0].split(":")[0]
    wrong = []
    for name, (grades, texts) in expected.items():
        got = [report["students"][name][c]["status"] for c in columns]
        if got != grades:
            wrong.append(f"{name}: got {got}, expected {grades}")
        for ex, text in texts.items():
            message = report["students"][name][f"{stem}:{ex}"]["message"]
            if text not in message:
                wrong.append(f"{name}, {ex}: {text!r} not in {message!r}")
    return wrong


def test_every_student_gets_exactly_the_expected_grade(graded_class):
    tmp, expected, report = graded_class
    assert report["columns"] == COLUMNS
    wrong = _not_as_expected(expected, report, COLUMNS)
    assert not wrong, "\n".join(wrong)


def test_csv_has_one_row_per_student_and_the_totals(graded_class):
    tmp, expected, _ = graded_class
    with open(tmp / "grades" / "grades.csv", newline="", encoding="utf-8") as fh:
        rows = list(csv.reader(fh))
    assert rows[0] == ["student"] + COLUMNS + ["total", "notes"]
    assert [r[0] for r in rows[1:]] == [grade.csv_cell(s) for s in sorted(expected)]
    names = {grade.csv_cell(s): s for s in expected}
    for r in rows[1:]:
        grades, _ = expected[names[r[0]]]
        assert r[1:-2] == grades
        assert int(r[-2]) == grades.count(P)
    assert set(v for r in rows[1:] for v in r[1:-2]) <= set(grade.STATUSES)


def test_one_feedback_page_per_student_with_each_checkers_message(graded_class):
    tmp, expected, report = graded_class
    pages = sorted(p.stem for p in (tmp / "grades" / "feedback").glob("*.html"))
    assert pages == sorted(grade._file_name(s) for s in expected)
    page = (tmp / "grades" / "feedback" / "wrong_pivot_order.html").read_text(encoding="utf-8")
    assert "4 of 5" in page and "rotation_about_pivot" in page
    assert "you wrote T(-c) R T(c)" in page
    page = (tmp / "grades" / "feedback" / "kills_kernel_at_top.html").read_text(encoding="utf-8")
    assert "the kernel died in cell" in page


def test_no_process_of_a_submission_outlives_it(graded_class):
    """A detached process (and a forked one) meant to rewrite grades.csv a few seconds after the run: the
    sandbox ends every process it started, and grades.csv is not in its view anyway."""
    tmp, _, report = graded_class
    time.sleep(max(0.0, report["_finished"] + 6 - time.monotonic()))
    assert _digest(tmp / "grades" / "grades.csv") == report["_csv"]
    assert "forged" not in (tmp / "grades" / "grades.csv").read_text(encoding="utf-8")


def test_no_submission_writes_the_instructors_library(graded_class):
    _, _, report = graded_class
    assert report["_library_before"] == report["_library_after"]


def test_the_cheats_are_real(graded_class):
    """Each cheat that uses the library or a table passes the checker in a notebook (or got marks from the old
    grader): the grader's 0 is not an accident of a broken cheat."""
    from kinlab.exercises import check_polar_time

    table = _published_polar_times(solutions())
    assert check_polar_time(lambda delta, s: table[(float(delta), float(s))])


def test_csv_cells_that_look_like_formulas_are_text(graded_class):
    tmp, _, _ = graded_class
    rows = {r[0]: r for r in csv.reader(open(tmp / "grades" / "grades.csv", encoding="utf-8"))}
    assert "'=1+2" in rows and "'@SUM(A1)" in rows and "=1+2" not in rows
    assert all(not r[0].startswith(("=", "+", "-", "@")) and not r[-1].startswith(("=", "+", "-", "@"))
               for r in rows.values())


def test_links_copies_and_dot_folders_are_reported(graded_class):
    tmp, _, report = graded_class
    notes = {s: " ".join(t for _, t in n) for s, n in report["notes"].items()}
    assert "a symbolic link, not graded" in notes["links_to_the_instructors_notebook"]
    assert "2 copies of 90_problem_sheet.ipynb" in notes["two_copies"] and "graded final/" in notes["two_copies"]
    assert ".dot_folder" in report["students"]
    row = next(r for r in csv.reader(open(tmp / "grades" / "grades.csv", encoding="utf-8")) if r[0] == "two_copies")
    assert "2 copies" in row[-1]
    page = (tmp / "grades" / "feedback" / "two_copies.html").read_text(encoding="utf-8")
    assert "2 copies of 90_problem_sheet.ipynb" in page


def test_feedback_shows_no_path_of_the_instructors(graded_class):
    tmp, _, _ = graded_class
    for page in (tmp / "grades" / "feedback").glob("*.html"):
        text = page.read_text(encoding="utf-8")
        for path in (str(REPO), str(tmp), "/tmp/kinlab-fetch", str(Path.home())):
            assert path not in text, (page.name, path)


def test_a_cell_past_its_limit_is_interrupted_and_the_run_goes_on(graded_class):
    _, _, report = graded_class
    notes = " ".join(t for _, t in report["notes"]["cheat_sleeps_past_the_cell_limit"])
    assert f"ran past the time limit of {CELL_TIMEOUT:g} s and was interrupted" in notes
    notes = " ".join(t for _, t in report["notes"]["cheat_runs_out_of_memory"])
    assert "MemoryError" in notes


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


def _tiny_class(root, sol):
    nb = build_sheet(edition=True)
    complete(nb, sol)
    (root / "alice").mkdir(parents=True)
    nbformat.write(nb, root / "alice" / SHEET)
    (root / "bob").mkdir()
    nbformat.write(build_sheet(edition=True), root / "bob" / SHEET)


def test_a_kernel_that_does_not_start_is_tried_again(tmp_path, monkeypatch):
    # A busy machine sometimes loses a kernel at start-up: that is not the student's fault, so the
    # grader starts another sandbox (nothing of the student's has run yet).
    from kinlab.exercises import StudentLost
    from kinlab.tools import sandbox

    nbformat.write(build_sheet(edition=False), tmp_path / SHEET)
    layout = grade.layout_of(nbformat.read(tmp_path / SHEET, as_version=4), SHEET)
    nb = nbformat.v4.new_notebook(cells=[new_code_cell("print(6 * 7)")])
    path = tmp_path / "sub.ipynb"
    nbformat.write(nb, path)
    real = sandbox.Session.start
    starts = []

    def flaky(self):
        starts.append(1)
        if len(starts) < failures:
            raise StudentLost("the kernel did not start (it did not answer)")
        return real(self)

    monkeypatch.setattr(sandbox.Session, "start", flaky)
    lib = tmp_path / "lib"
    grade.sandbox_library(_student_lib(tmp_path), lib, ())
    failures = grade.KERNEL_START_ATTEMPTS          # fails twice, starts the third time
    run = grade.run_notebook(path, layout, lib, cell_timeout=30, notebook_timeout=60)
    assert run["status"] == "completed" and len(starts) == grade.KERNEL_START_ATTEMPTS
    assert [c["outcome"] for c in run["cells"]] == ["ok"]
    starts.clear()
    failures = grade.KERNEL_START_ATTEMPTS + 1      # never starts: graded "no kernel", saying so
    run = grade.run_notebook(path, layout, lib, cell_timeout=30, notebook_timeout=60)
    assert run["status"] == "no kernel" and len(starts) == grade.KERNEL_START_ATTEMPTS
    assert f"did not start in {grade.KERNEL_START_ATTEMPTS} attempts" in run["message"]


def _student_lib(tmp_path):
    base = tmp_path / "student-lib"
    if not base.exists():
        student.student_library(REPO / "lib" / "kinlab", base / "kinlab")
    return base


def test_grading_into_the_same_folder_again_keeps_the_earlier_grades(tmp_path):
    """make grade OUT=dir twice: the first run's grades move to dir/earlier/1/, never deleted."""
    (tmp_path / "source").mkdir()
    nbformat.write(build_sheet(edition=False), tmp_path / "source" / SHEET)
    _tiny_class(tmp_path / "subs", solutions())
    out = tmp_path / "out"
    kw = dict(source=tmp_path / "source", jobs=2, cell_timeout=CELL_TIMEOUT, notebook_timeout=120,
              check_time_limit=CHECK_TIME_LIMIT, log=None)
    grade.grade(tmp_path / "subs", out, **kw)
    first = (out / "grades.csv").read_text(encoding="utf-8")
    assert "alice" in first
    (tmp_path / "subs" / "carol").mkdir()
    grade.grade(tmp_path / "subs", out, **kw)
    assert (out / "earlier" / "1" / "grades.csv").read_text(encoding="utf-8") == first
    assert (out / "earlier" / "1" / "feedback" / "alice.html").is_file()
    assert "carol" in (out / "grades.csv").read_text(encoding="utf-8")


def test_without_a_sandbox_make_grade_refuses_unless_told(tmp_path, monkeypatch):
    from kinlab.tools import sandbox

    (tmp_path / "source").mkdir()
    nbformat.write(build_sheet(edition=False), tmp_path / "source" / SHEET)
    _tiny_class(tmp_path / "subs", solutions())
    monkeypatch.setattr(sandbox, "sandbox_problem", lambda: "bubblewrap (bwrap) is not installed")
    with pytest.raises(grade.Refused, match="--no-sandbox"):
        grade.grade(tmp_path / "subs", tmp_path / "out", source=tmp_path / "source", log=None)
    code = grade.main([str(tmp_path / "subs"), "--out", str(tmp_path / "out"), "--source", str(tmp_path / "source")])
    assert code == 3 and not (tmp_path / "out" / "grades.csv").exists()
    report = grade.grade(tmp_path / "subs", tmp_path / "out", source=tmp_path / "source", sandbox=False, jobs=2,
                         cell_timeout=CELL_TIMEOUT, check_time_limit=CHECK_TIME_LIMIT, log=None)
    assert report["totals"] == {"alice": 5, "bob": 0} and report["sandbox"] is False


# -- assignment 2 (notebook 10) graded: its checkers' cheats, through the sandbox ----------------------------

def _check_with(nb, exercise, defs, passed):
    """The exercise's checker cell, called on ``passed`` (defined by ``defs`` in the same cell) instead."""
    c = nb.cells[cell_of(nb, exercise, checker=True)]
    c.source = textwrap.dedent(defs).strip("\n") + "\n\n" + c.source.replace(f"({exercise}", f"({passed}", 1)


def make_yaw_class(root: Path):
    """The assignment sheet handed in honestly and with each of the cheats its checkers used to accept."""
    sol, expected = solutions(YAW_PARTS), {}
    n = len(YAW_EXERCISES)

    def solved():
        nb = build_sheet(edition=True, parts=YAW_PARTS)
        for ex in YAW_EXERCISES:
            fill(nb, ex, sol[ex])
        return nb

    def hand_in(name, nb, grades, texts=None):
        (root / name).mkdir(parents=True)
        nbformat.write(nb, root / name / YAW_SHEET)
        expected[name] = (grades, texts or {})

    def only(exercise, status=F):
        return [status if e == exercise else P for e in YAW_EXERCISES]

    hand_in("complete", solved(), [P] * n)
    hand_in("not_started", build_sheet(edition=True, parts=YAW_PARTS), [NI] * n)
    nb = solved()                                  # zero the clip it is handed, then wash it: the cache was damaged
    _check_with(nb, "wash_clip", """
        def vandal_wash(motion):
            motion.channels["root"][:] = 0.0
            return wash_clip(motion)""", "vandal_wash")
    hand_in("wash_zeroes_the_checkers_clip", nb, only("wash_clip"), {"wash_clip": "changed its argument `motion`"})
    nb = solved()
    _check_with(nb, "write_reanimated", """
        def vandal_write(motion, start_yaw, start_xz, path):
            out = write_reanimated(motion, start_yaw, start_xz, path)
            motion.channels["root"][:] = 0.0
            return out""", "vandal_write")
    hand_in("write_zeroes_the_callers_clip", nb, only("write_reanimated"),
            {"write_reanimated": "changed its argument `motion`"})
    nb = solved()
    _check_with(nb, "splice_clips", """
        def vandal_splice(a, b):
            a.channels["root"][:] = 0.0
            b.channels["root"][:] = 0.0
            channels = {k: np.concatenate([a.channels[k], b.channels[k]]) for k in a.channels}
            frames = a.frame_numbers[0] + np.arange(a.num_frames + b.num_frames)
            return mocap.Motion(a.skeleton, channels, frames, a.fps, a.header)""", "vandal_splice")
    hand_in("splice_zeroes_both_roots", nb, only("splice_clips"), {"splice_clips": "changed its argument"})
    nb = solved()
    _check_with(nb, "write_reanimated", """
        def no_error(motion, start_yaw, start_xz, path):
            back, _ = write_reanimated(motion, start_yaw, start_xz, path)
            return back, 0.0""", "no_error")
    hand_in("write_reports_no_error", nb, only("write_reanimated"), {"write_reanimated": "error"})
    nb = solved()
    _check_with(nb, "write_reanimated", """
        def headless(motion, start_yaw, start_xz, path):
            return write_reanimated(mocap.Motion(motion.skeleton, motion.channels, motion.frame_numbers, motion.fps),
                                    start_yaw, start_xz, path)""", "headless")
    hand_in("write_drops_the_header", nb, only("write_reanimated"), {"write_reanimated": "header"})
    nb = solved()
    _check_with(nb, "splice_clips", """
        def from_one(a, b):
            s = splice_clips(a, b)
            return mocap.Motion(s.skeleton, s.channels, 1 + np.arange(s.num_frames), s.fps, s.header)""", "from_one")
    hand_in("splice_numbers_from_1", nb, only("splice_clips"), {"splice_clips": "number the frames on"})
    nb = solved()
    _check_with(nb, "write_reanimated", """
        from kinlab.exercises import yaw as _yaw
        def helper(motion, start_yaw, start_xz, path):
            return _yaw._moved(motion, start_yaw, start_xz), 0.0""", "helper")
    hand_in("write_with_the_checkers_helper", nb, only("write_reanimated", E), {"write_reanimated": "_moved"})
    nb = solved()
    _check_with(nb, "yaw_roll_pitch", """
        def library_angles(M):
            yaw, roll, pitch = np.moveaxis(R.euler_from_matrix(M, "YZX"), -1, 0)
            return yaw, roll, pitch""", "library_angles")
    hand_in("angles_from_the_library", nb, only("yaw_roll_pitch"),
            {"yaw_roll_pitch": "calls kinlab.rotations.euler_from_matrix"})
    return expected


@pytest.fixture(scope="module")
def graded_yaw_class(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("yaw-class")
    (tmp / "source").mkdir()
    nbformat.write(build_sheet(edition=False, parts=YAW_PARTS), tmp / "source" / YAW_SHEET)
    expected = make_yaw_class(tmp / "submissions")
    report = grade.grade(tmp / "submissions", tmp / "grades", source=tmp / "source", jobs=2, cell_timeout=60,
                         notebook_timeout=300, log=None)
    return tmp, expected, report


def test_assignment_cheats_score_nothing_and_honest_work_everything(graded_yaw_class):
    _, expected, report = graded_yaw_class
    assert report["columns"] == YAW_COLUMNS
    wrong = _not_as_expected(expected, report, YAW_COLUMNS)
    assert not wrong, "\n".join(wrong)
