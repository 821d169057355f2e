"""Assignment 2 (notebook 10), issue 24: verdicts an instructor can trust.

Answers that cheat fail: changing the clip they are handed, letting the library do the
exercise, reporting an error they did not measure, dropping the header or renumbering the
frames, computing in float32 (told so). The checkers' own data stays pristine and read-only,
their published moved clips are data files that both editions read, nothing in the student
edition computes what the student writes, and the hints fire for the mistake they name only.
"""

from __future__ import annotations

import ast
import json
import os
import re
import subprocess
import sys
import textwrap
from pathlib import Path

import nbformat
import numpy as np
import pytest

from kinlab import _assignment, mocap
from kinlab import heading as H
from kinlab import metrics as Mt
from kinlab import rotations as R
from kinlab.exercises import _core
from kinlab.exercises import yaw as Y
from kinlab.tools import student
from test_assignment import _world_steps, moonwalk, notebook_solutions

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    import tomli as tomllib

REPO = Path(__file__).resolve().parents[1]
NB10 = REPO / "notebooks" / "10_yaw_wash.ipynb"
NOTEBOOKS = sorted((REPO / "notebooks").glob("[0-9][0-9]_*.ipynb"))
CHECKERS = {"heading_of": Y.check_heading_of, "yaw_roll_pitch": Y.check_yaw_roll_pitch,
            "wash_clip": Y.check_wash_clip, "reanimate_root": Y.check_reanimate_root,
            "root_channels": Y.check_root_channels, "write_reanimated": Y.check_write_reanimated,
            "splice_clips": Y.check_splice_clips}
NEEDS_WASH = ("reanimate_root", "splice_clips")


@pytest.fixture(scope="module")
def sol():
    return notebook_solutions()


def check(name, f, sol):
    return CHECKERS[name](f, *((sol["wash_clip"],) if name in NEEDS_WASH else ()))


def _fails(res, text):
    assert not res and res.status == "failed", repr(res)
    assert text in repr(res), repr(res)


# -- 1. answers that change what they are handed ---------------------------------------------------------

def _fresh_clips():
    """The checkers' clips made again from the bundled files (what the cache must still equal)."""
    walk, run, stand = (mocap.cmu_clip(n)[1] for n in ("07_05", "09_06", "14_24_f099-120"))
    moved = mocap.read_amc(Y._DATA / "07_05_f001-300_turned174.amc", mocap.cmu_clip("07_05")[0])
    return [walk.select(slice(0, 300)), run, stand, mocap.sample_motion("walk").select(slice(0, 601, 2)), moved]


def test_an_answer_that_changes_its_clip_fails_and_the_checkers_data_stays_as_it_was(sol):
    def wash_zeroes(motion):                  # the right wash of the clip, and the caller's clip zeroed
        W = sol["wash_clip"](motion.copy())
        motion.channels["root"][:] = 0.0
        return W

    _fails(Y.check_wash_clip(wash_zeroes), "changed its argument `motion` in place")

    def write_zeroes(motion, start_yaw, start_xz, path):
        out = sol["write_reanimated"](motion.copy(), start_yaw, start_xz, path)
        for a in motion.channels.values():
            a[:] = 0.0
        return out

    _fails(Y.check_write_reanimated(write_zeroes), "changed its argument `motion` in place")

    def splice_zeroes(a, b):
        a.channels["root"][:] = 0.0
        b.channels["root"][:] = 0.0
        ch = {k: np.concatenate([a.channels[k], b.channels[k]]) for k in a.channels}
        return mocap.Motion(a.skeleton, ch, a.frame_numbers[0] + np.arange(a.num_frames + b.num_frames), a.fps,
                            a.header)

    _fails(Y.check_splice_clips(splice_zeroes, sol["wash_clip"]), "changed its arguments `a`, `b` in place")

    cached = [m for _, m in Y._clips()] + [m for _, a, b in Y._splice_cases() for m in (a, b)]
    assert [m for m in cached[:5]] == _fresh_clips()
    for m in cached:
        assert not any(a.flags.writeable for a in m.channels.values()) and not m.frame_numbers.flags.writeable
        assert not m.skeleton.root.position.flags.writeable
    _fails(Y.check_wash_clip(_world_steps(sol)), "world-frame steps")

    _fails(Y.check_reanimate_root(moonwalk(sol), sol["wash_clip"]), "moonwalk")


def test_the_student_never_gets_the_checkers_own_objects(sol):
    seen = []

    def wash(motion):
        seen.append(motion)
        return sol["wash_clip"](motion)

    assert Y.check_wash_clip(wash)
    cached = {id(m) for _, m in Y._clips()}
    assert seen and not any(id(m) in cached for m in seen)
    assert all(a.flags.writeable for m in seen for a in m.channels.values())    # copies the student may change


def _student_calls(fn_node):
    """Calls inside a checker of one of its own parameters (the student's functions): there must be none."""
    params = {a.arg for a in fn_node.args.args}
    return [n.lineno for n in ast.walk(fn_node) if isinstance(n, ast.Call) and isinstance(n.func, ast.Name)
            and n.func.id in params]


def test_every_call_of_a_students_function_goes_through_call_student_with_argument_names():
    tree = ast.parse(Path(Y.__file__).read_text(encoding="utf-8"))
    for node in tree.body:
        if isinstance(node, ast.FunctionDef) and node.name.startswith("check_"):
            assert not _student_calls(node), (node.name, _student_calls(node))
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and getattr(node.func, "id", None) in ("call_student", "check_function"):
            keys = {k.arg for k in node.keywords}
            assert {"arg_names", "forbid", "name"} <= keys, (node.lineno, keys)


# -- 2. the library doing the exercise ---------------------------------------------------------------------

def _columns(skel, p, angles):
    values = dict(zip(("TX", "TY", "TZ", "RX", "RY", "RZ"), np.column_stack([p, angles]).T))
    return np.stack([values[c] for c in skel.root.order], axis=-1)


def _alignment_heading(M):
    f = np.asarray(M)[..., :, 2]
    return Mt.point_cloud_alignment(np.stack([np.zeros_like(f), f], axis=-2), np.array([[0, 0, 0], [0, 0, 1.0]]))[0]


LIBRARY_CHEATS = {
    "heading_of": [
        (lambda M: R.euler_from_matrix(M, "YXZ")[..., 0], "kinlab.rotations.euler_from_matrix"),
        (lambda M: R.euler_from_quaternion(R.quaternion_from_matrix(M), "YXZ")[..., 0],
         "kinlab.rotations.euler_from_quaternion"),
        (_alignment_heading, "kinlab.metrics.point_cloud_alignment"),
        (lambda M: H.yaw_of.__wrapped__(M), "kinlab.heading.yaw_of"),                 # past the guard
    ],
    "yaw_roll_pitch": [
        (lambda M: tuple(np.moveaxis(R.euler_from_matrix(M, "YZX"), -1, 0)), "kinlab.rotations.euler_from_matrix"),
        (lambda M: tuple(np.moveaxis(R.euler_from_quaternion(R.quaternion_from_matrix(M), "YZX"), -1, 0)),
         "kinlab.rotations.euler_from_quaternion"),
        (lambda M: H.yaw_roll_pitch.__wrapped__(M), "kinlab.rotations.euler_from_matrix"),   # what it calls
    ],
    "root_channels": [
        (lambda s, p, G: _columns(s, p, np.rad2deg(np.stack(R._extract_canonical(np.asarray(G), False, False)[:3],
                                                              -1))), "kinlab.rotations._extract_canonical"),
        (lambda s, p, G: _columns(s, p, R.euler_from_matrix(G, "xyz", degrees=True)),
         "kinlab.rotations.euler_from_matrix"),
    ],
    "wash_clip": [(lambda m: H.wash.__wrapped__(m), "kinlab.heading.")],
}


@pytest.mark.parametrize("name", list(LIBRARY_CHEATS))
def test_the_library_cannot_do_the_exercise(sol, name):
    for cheat, who in LIBRARY_CHEATS[name]:
        _fails(check(name, cheat, sol), f"your function calls {who}")


def test_the_given_helpers_do_not_do_exercises_1_and_2_so_they_stay_allowed():
    """twist_yaw, swing_twist and rest_angles are other decompositions: they fail on a tilted root."""
    def swing(M):
        tw, _ = H.swing_twist(R.quaternion_from_matrix(M))
        return 2 * np.arctan2(tw[..., 2], tw[..., 0])

    def rest(M):
        M = np.asarray(M)
        pitch_roll = H.rest_angles(M)                      # Y-X-Z's pitch and roll, not Y-Z-X's
        return np.arctan2(-M[..., 2, 0], M[..., 0, 0]), pitch_roll[..., 1], pitch_roll[..., 0]

    for f in (H.twist_yaw.__call__, swing):
        _fails(Y.check_heading_of(f), "yaw 40, pitch 20, roll 10 deg")
    _fails(Y.check_yaw_roll_pitch(rest), "does not rebuild M")
    assert not any(q.endswith(("twist_yaw", "swing_twist", "rest_angles")) for c in CHECKERS.values()
                   for q in c.forbid)


def _exercise_cells(nb):
    return {int(m.group(1)): c.source for c in nb.cells if c.cell_type == "markdown"
            for m in [re.search(r"\*\*Exercise (\d) · ", c.source)] if m}


NOTEBOOK_SPELLING = {"kinlab.rotations.": "R.", "kinlab.heading.": "H."}


def test_every_checker_says_what_it_refuses_and_the_exercise_says_it_too():
    cells = _exercise_cells(nbformat.read(NB10, as_version=4))
    assert sorted(cells) == list(range(1, 8))
    heading_answers = {q for q in _assignment.ASSIGNMENT_FUNCTIONS if q.startswith("kinlab.heading.")}
    tail = ("or any other kinlab function that does this for you. The checker refuses them, and when your "
            "notebook is graded they are not in the library.")
    for k, (name, checker) in enumerate(CHECKERS.items(), 1):
        forbid = checker.forbid
        assert isinstance(forbid, tuple) and heading_answers <= set(forbid), name
        assert forbid == Y.FORBID[name]
        for q in forbid:
            assert _core._code_of(q) is not None, f"{name}: {q} does not resolve to code"
        text = cells[k]
        assert "*What you may use:* " in text and tail in text, (name, text[-400:])
        sentence = text[text.index("*What you may use:* "):]
        for q in forbid:
            last = q.rsplit(".", 1)[1]
            if last.startswith("_") or q.startswith("kinlab.heading."):
                continue                          # private kernels, and the stubs of kinlab.heading
            spelled = next((q.replace(k_, v) for k_, v in NOTEBOOK_SPELLING.items() if q.startswith(k_)), q)
            assert f"`{spelled}`" in sentence, (name, spelled)
        own = {"heading_of": "yaw_of", "yaw_roll_pitch": "yaw_roll_pitch", "wash_clip": "wash",
               "reanimate_root": "reanimate_root", "root_channels": "root_channels", "write_reanimated": "reanimate",
               "splice_clips": "splice"}[name]
        assert f"`H.{own}`" in sentence, name


def test_what_is_refused_is_not_needed_by_what_an_answer_may_use(sol):
    """Under every refusal of notebook 10 at once, the solutions and the given code still run."""
    import matplotlib.pyplot as plt

    from kinlab import plotting as kp

    refused = tuple(sorted({q for c in CHECKERS.values() for q in c.forbid}))
    _, run = mocap.cmu_clip("09_06")

    def everything_allowed(tmp):
        loaded = (mocap.cmu_clip("07_05"), mocap.sample_motion("walk"), mocap.sample_skeleton(),
                  mocap.cmu_skeleton("07_05"))
        w = sol["wash_clip"](run)
        back, err = sol["write_reanimated"](run, 0.5, np.array([1.0, 2.0]), str(tmp / "x.amc"))
        spliced = sol["splice_clips"](run.select(slice(0, 50)), run.select(slice(50, None)))
        fig, rep = kp.wash_overview(run, sol["wash_clip"], sol["reanimate_root"])
        plt.close(fig)
        return (w, back, err, spliced, rep, loaded, H.twist_yaw(mocap.root_transform(run.skeleton, run)[1]),
                H.rotate_xz(0.3, [1.0, 0.0]), H.wrap(4.0), H.rest_angles(np.eye(3)), sol["heading_of"](np.eye(3)),
                sol["yaw_roll_pitch"](np.eye(3)), sol["root_channels"](run.skeleton, np.zeros((1, 3)), np.eye(3)[None]))

    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        value, failed = _core.call_student(everything_allowed, (Path(tmp),), name="everything", forbid=refused)
    assert failed is None, repr(failed)
    assert value[4].round_trip_error < 1e-9


# -- 3. the published moved clips are data files; the grader adds its own ------------------------------------

def test_the_published_moved_clips_are_the_data_files_made_again_byte_for_byte(tmp_path):
    assert sorted(p.name for p in Y._DATA.glob("*.amc")) == sorted(Y.MOVED_CLIPS)
    for file_name, (clip, frames, turn, shift) in Y.MOVED_CLIPS.items():
        _, m = mocap.cmu_clip(clip)
        mocap.write_amc(Y._moved(m.select(frames), np.deg2rad(turn), shift), tmp_path / file_name)
        assert (tmp_path / file_name).read_bytes() == (Y._DATA / file_name).read_bytes(), file_name
    data = tomllib.loads((REPO / "pyproject.toml").read_text(encoding="utf-8"))
    assert "exercises/data/*.amc" in data["tool"]["setuptools"]["package-data"]["kinlab"]
    assert "lib/kinlab/exercises/data/*.amc -text" in (REPO / ".gitattributes").read_text()


def test_make_grade_adds_cases_no_student_has_seen_and_the_solution_still_passes(sol):
    for name in CHECKERS:
        plain = check(name, sol[name], sol)
        with _core.extra_cases(20261224):
            graded = check(name, sol[name], sol)
        assert plain and graded, (name, graded)
        count = lambda res: int(re.search(r"(\d+) (?:cases|clips|files|splices)", repr(res)).group(1))  # noqa: E731
        assert count(graded) > count(plain), (name, plain, graded)
    with _core.extra_cases(20261224):
        _fails(Y.check_wash_clip(_world_steps(sol)), "world-frame steps")


# -- 4. nothing in the student edition computes what the student writes ---------------------------------------

@pytest.fixture(scope="module")
def edition(tmp_path_factory):
    out = tmp_path_factory.mktemp("edition")
    report = student.student_library(REPO / "lib" / "kinlab", out / "lib" / "kinlab")
    nb = nbformat.read(NB10, as_version=4)
    (out / "notebooks").mkdir()
    nbformat.write(student.student_notebook(nb, NB10.name)[0], out / "notebooks" / NB10.name)
    return out, report


ANGLE_FROM_ENTRIES = {"arctan2", "arctan", "arcsin", "arccos", "euler_from_matrix", "euler_from_quaternion",
                      "rotate_xz", "twist_yaw", "point_cloud_alignment"}


def _angle_extractions(source):
    tree = ast.parse(source)
    return sorted({(n.lineno, getattr(n.func, "attr", getattr(n.func, "id", ""))) for n in ast.walk(tree)
                   if isinstance(n, ast.Call) and getattr(n.func, "attr", getattr(n.func, "id", ""))
                   in ANGLE_FROM_ENTRIES})


def test_the_student_editions_checkers_compute_no_angle_of_a_matrix(edition):
    out, report = edition
    assert report["kinlab.exercises.yaw"][0] == ["kinlab.exercises.yaw._moved"]
    shipped = (out / "lib" / "kinlab" / "exercises" / "yaw.py").read_text(encoding="utf-8")
    assert _angle_extractions(shipped) == []
    # the instructor's yaw.py: only _moved (stubbed above) takes angles out of matrices
    tree = ast.parse(Path(Y.__file__).read_text(encoding="utf-8"))
    moved = next(n for n in tree.body if isinstance(n, ast.FunctionDef) and n.name == "_moved")
    lines = set(range(moved.lineno, moved.end_lineno + 1))
    assert {ln for ln, _ in _angle_extractions(Path(Y.__file__).read_text(encoding="utf-8"))} <= lines


def _provided(source):
    """The names of ``__all__`` in a module's source that are not ``raise NotImplementedError`` stubs."""
    tree = ast.parse(source)
    names = next(ast.literal_eval(n.value) for n in tree.body if isinstance(n, ast.Assign)
                 and getattr(n.targets[0], "id", "") == "__all__")
    defs = {n.name: n for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}

    def stub(node):
        body = [b for b in node.body if not (isinstance(b, ast.Expr) and isinstance(b.value, ast.Constant))]
        return isinstance(node, ast.FunctionDef) and len(body) == 1 and isinstance(body[0], ast.Raise)

    return {n for n in names if not (n in defs and stub(defs[n]))}


def test_the_student_editions_kinlab_heading_holds_what_notebook_10_says(edition):
    out, _ = edition
    shipped = (out / "lib" / "kinlab" / "heading.py").read_text(encoding="utf-8")
    cell0 = nbformat.read(out / "notebooks" / NB10.name, as_version=4).cells[0].source
    said = set(re.findall(r"`H\.(\w+)`", cell0))
    assert _provided(shipped) == said
    assert "empty" not in cell0
    for line in shipped.splitlines():               # nothing of the answers in what stays
        assert "np.cumsum(self.delta_yaw)" not in line and "rotate_xz(-yaw[:-1]" not in line


STUDENT_RUN = """
import json, sys
import matplotlib
matplotlib.use("Agg")
import numpy as np
import kinlab
from kinlab import heading as H, mocap, notebook as nb, plotting as kp, rotations as R, transforms as tf
from kinlab.exercises import yaw as check, _core
exec(sys.stdin.read())
CHECKS = {checks}
out = {{"lib": kinlab.__file__}}
for seed in (None, 5):
    with _core.extra_cases(seed):
        for name, extra in CHECKS.items():
            res = getattr(check, "check_" + name)(globals()[name], *[globals()[e] for e in extra])
            out[f"{{name}} {{seed}}"] = res.status + " " + repr(res).splitlines()[0]
_, run = mocap.cmu_clip("09_06")
try:
    check._moved(run, 1.0, (0.0, 0.0))
except NotImplementedError as exc:
    out["_moved"] = str(exc)
try:
    wash_clip(run).heading()
except NotImplementedError as exc:
    out["heading()"] = str(exc)
fig, rep = kp.wash_overview(run, wash_clip, reanimate_root)
out["report"] = str(rep)
print(json.dumps(out))
"""


def test_the_student_edition_checks_the_solutions_with_the_same_clips_and_runs_the_given_code(edition):
    out, _ = edition
    nb = nbformat.read(NB10, as_version=4)
    solutions = "\n\n".join(c.source for c in nb.cells if c.cell_type == "code" and student.BEGIN in c.source)
    checks = {name: ["wash_clip"] if name in NEEDS_WASH else [] for name in CHECKERS}
    env = dict(os.environ, PYTHONPATH=str(out / "lib"))
    res = subprocess.run([sys.executable, "-c", STUDENT_RUN.format(checks=checks)], input=solutions, env=env,
                         capture_output=True, text=True, cwd=out)
    assert res.returncode == 0, res.stderr[-3000:]
    got = json.loads(res.stdout.splitlines()[-1])
    assert got["lib"].startswith(str(out / "lib" / "kinlab")), got["lib"]
    for name in CHECKERS:
        assert got[f"{name} None"].startswith("passed"), got[f"{name} None"]
        assert got[f"{name} 5"].startswith("passed"), got[f"{name} 5"]
    assert "in the instructor's edition only" in got["_moved"]
    assert "integrate_heading is yours to write: notebook 10, Exercise 4" in got["heading()"]
    assert "round trip, FK error            < 1e-09 (round-off)" in got["report"]


# -- 5. Exercise 6: the error returned is the one measured ---------------------------------------------------

def test_write_reanimated_must_report_the_error_it_measured(sol, tmp_path):
    def zero(m, y, p, path):
        return sol["write_reanimated"](m, y, p, path)[0], 0.0

    _fails(Y.check_write_reanimated(zero), "you report a largest FK error of 0")
    label, m, y, p, psi0 = next(c for c in Y._write_cases() if c[4] is not None)
    back, err = sol["write_reanimated"](m.copy(), y, np.array(p), str(tmp_path / "lock.amc"))
    measured, _ = Y._measured_error(m, back, y, p, psi0)
    assert 1e-9 < measured < 1e-6 and abs(err - measured) <= 1e-3 * measured, (err, measured)

    def doubled(m, y, p, path):
        back, e = sol["write_reanimated"](m, y, p, path)
        return back, 2 * e

    _fails(Y.check_write_reanimated(doubled), "you report a largest FK error of")


# -- 6. headers and frame numbers -------------------------------------------------------------------------------

def test_the_header_and_the_frame_numbers_are_checked(sol):
    def no_header(m, y, p, path):
        back, e = sol["write_reanimated"](m, y, p, path)
        mocap.write_amc(mocap.Motion(back.skeleton, back.channels, back.frame_numbers, back.fps), path)
        return mocap.read_amc(path, m.skeleton), e

    _fails(Y.check_write_reanimated(no_header), "write the clip's own header")
    assert any(m.frame_numbers[0] == 99 for _, m, *_ in Y._write_cases())

    def splice_no_header(a, b):
        s = sol["splice_clips"](a, b)
        return mocap.Motion(s.skeleton, s.channels, s.frame_numbers, s.fps)

    _fails(Y.check_splice_clips(splice_no_header, sol["wash_clip"]), "keep a's")

    def splice_b_header(a, b):
        s = sol["splice_clips"](a, b)
        return mocap.Motion(s.skeleton, s.channels, s.frame_numbers, s.fps, b.header)

    _fails(Y.check_splice_clips(splice_b_header, sol["wash_clip"]), "keep a's")

    def renumbered(a, b):
        s = sol["splice_clips"](a, b)
        return mocap.Motion(s.skeleton, s.channels, np.arange(1, s.num_frames + 1), s.fps, s.header)

    _fails(Y.check_splice_clips(renumbered, sol["wash_clip"]), "number the frames on from a's first frame (99, 100")


# -- 7. float32 ---------------------------------------------------------------------------------------------------

def test_float32_results_are_told_to_use_float64(sol):
    def wash32(m):
        W = sol["wash_clip"](m)
        return H.WashedMotion(m, W.start_yaw, W.start_xz, W.delta_yaw.astype(np.float32),
                              W.delta_xz.astype(np.float32), W.height, W.rest)

    def reanimate32(W, y, p):
        return tuple(a.astype(np.float32) for a in sol["reanimate_root"](W, y, p))

    def write32(m, y, p, path):            # the root channels built in a float32 array
        root = sol["root_channels"](m.skeleton, *sol["reanimate_root"](sol["wash_clip"](m), y, p)).astype(np.float32)
        moved = mocap.Motion(m.skeleton, dict(m.channels, root=root), m.frame_numbers, m.fps, m.header)
        mocap.write_amc(moved, path)
        back = mocap.read_amc(path, m.skeleton)
        return back, 0.0

    def splice32(a, b):
        s = sol["splice_clips"](a, b)
        root = s.channels["root"].copy()
        root[a.num_frames:] = root[a.num_frames:].astype(np.float32)
        return mocap.Motion(s.skeleton, dict(s.channels, root=root), s.frame_numbers, s.fps, s.header)

    for name, f in (("wash_clip", wash32), ("reanimate_root", reanimate32), ("write_reanimated", write32),
                    ("splice_clips", splice32)):
        _fails(check(name, f, sol), "your result is float32")
        assert "compute in float64" in repr(check(name, f, sol))
    assert Y.check_wash_clip(sol["wash_clip"])                         # float64 answers are not told so


# -- 8. hints that name the mistake made -------------------------------------------------------------------------

def test_a_lock_test_that_is_too_loose_gets_its_own_hint(sol):
    def yrp_loose(M):
        s = np.clip(M[..., 1, 0], -1.0, 1.0)
        lock = np.abs(s) > 0.999
        yaw = np.where(lock, np.arctan2(M[..., 0, 2], M[..., 2, 2]), np.arctan2(-M[..., 2, 0], M[..., 0, 0]))
        return yaw, np.arcsin(s), np.where(lock, 0.0, np.arctan2(-M[..., 1, 2], M[..., 1, 1]))

    _fails(Y.check_yaw_roll_pitch(yrp_loose), "your lock test is too loose")

    def channels_loose(skel, p, M):
        s = np.clip(-M[..., 2, 0], -1.0, 1.0)
        lock = np.abs(s) > 0.999
        rx = np.where(lock, np.arctan2(-M[..., 1, 2], M[..., 1, 1]), np.arctan2(M[..., 2, 1], M[..., 2, 2]))
        rz = np.where(lock, 0.0, np.arctan2(M[..., 1, 0], M[..., 0, 0]))
        return _columns(skel, p, np.rad2deg(np.stack([rx, np.arcsin(s), rz], -1)))

    _fails(Y.check_root_channels(channels_loose), "your lock test is too loose")


def test_the_column_order_hint_only_when_reordering_would_make_it_right(sol):
    def ry_flipped(skel, p, M):
        a = sol["root_channels"](skel, p, M)
        col = skel.root.order.index("RY")
        a[:, col] *= -1
        return a

    res = Y.check_root_channels(ry_flipped)
    assert not res and "skeleton.root.order" not in repr(res), repr(res)

    def swapped(skel, p, M):                  # right values, the CMU columns on any skeleton
        return sol["root_channels"](mocap.cmu_skeleton("07_05"), p, M)

    _fails(Y.check_root_channels(swapped), "skeleton.root.order")


def test_the_heading_hints_test_the_answer_transformed(sol):
    right = sol["heading_of"]
    for wrong, text in ((lambda M: np.degrees(right(M)), "radians"), (lambda M: -right(M), "sign is flipped"),
                        (lambda M: np.pi / 2 - right(M), "which argument"),
                        (lambda M: H.wrap(right(M) + np.pi), "0, y, +z")):      # backwards: no hint guesses
        _fails(Y.check_heading_of(wrong), text)


# -- 9. the Think answers ------------------------------------------------------------------------------------

@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_the_student_edition_shows_no_instructors_answer(path):
    nb, _ = student.student_notebook(nbformat.read(path, as_version=4), path.name)
    for i, c in enumerate(nb.cells):
        if c.cell_type == "markdown":
            assert "Instructor's answer" not in c.source, f"{path.name} cell {i}"


# -- 10. each kernel its own temporary folder ------------------------------------------------------------------

def test_each_process_gets_its_own_scratch_folder_removed_at_exit():
    code = textwrap.dedent("""
        from kinlab import notebook as nb
        a = nb.scratch_dir()
        assert a.is_dir() and nb.scratch_dir() == a and a.name.startswith("kinlab-")
        (a / "x.amc").write_text("x")
        print(a)
    """)
    env = dict(os.environ, PYTHONPATH=str(REPO / "lib"))
    folders = []
    for _ in range(2):
        res = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
        assert res.returncode == 0, res.stderr
        folders.append(Path(res.stdout.strip()))
    assert folders[0] != folders[1]
    assert not folders[0].exists() and not folders[1].exists()           # removed when the kernel ended
    nb10 = nbformat.read(NB10, as_version=4)
    code_cells = "\n".join(c.source for c in nb10.cells if c.cell_type == "code")
    assert "gettempdir" not in code_cells and "nb.scratch_dir()" in code_cells
