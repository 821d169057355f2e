"""Assignment 2 (notebook 10): the checkers pass the notebook's solutions, reject typical wrong
answers with a hint, refuse kinlab's own functions, and the student edition ships no answer."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import nbformat
import numpy as np
import pytest

from kinlab import _assignment, mocap
from kinlab import heading as H
from kinlab.exercises import yaw as Y
from kinlab.rotations import euler_from_matrix
from kinlab.tools import student
from kinlab.transforms import rotation_y

REPO = Path(__file__).resolve().parents[1]
NB10 = REPO / "notebooks" / "10_yaw_wash.ipynb"


def _bound_and_used(src):
    """Names a cell binds at top level, and every name it reads (functions' bodies included)."""
    import ast

    tree = ast.parse(src)
    bound, used = set(), set()
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            bound.add(node.name)
        elif isinstance(node, (ast.Import, ast.ImportFrom)):
            bound.update((a.asname or a.name).split(".")[0] for a in node.names)
    for node in ast.walk(tree):
        if isinstance(node, ast.Name):
            (bound if isinstance(node.ctx, ast.Store) and node in _top_level_targets(tree) else used).add(node.id)
    return bound, used


def _top_level_targets(tree):
    import ast

    out = set()
    for node in tree.body:
        for sub in ast.walk(node):
            if isinstance(sub, ast.Name) and isinstance(sub.ctx, ast.Store):
                scopes = (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)
                if not any(isinstance(f, scopes) for f in _parents(node, sub)):
                    out.add(sub)
    return out


def _parents(root, target):
    """The chain of nodes from ``root`` down to ``target`` (exclusive)."""
    import ast

    path = []

    def visit(node):
        if node is target:
            return True
        for child in ast.iter_child_nodes(node):
            path.append(node)
            if visit(child):
                return True
            path.pop()
        return False

    visit(root)
    return path


def notebook_solutions(path=NB10):
    """The namespace holding a notebook's exercise solutions, and what they need.

    Runs, in order and in this process, the setup cell, every exercise cell, and the earlier
    cells that bind a name those cells read (transitively): not the figures and widgets.
    """
    import contextlib
    import io

    nb = nbformat.read(path, as_version=4)
    cells = [(i, "\n".join(ln for ln in c.source.splitlines() if not ln.lstrip().startswith(("%", "!"))))
             for i, c in enumerate(nb.cells) if c.cell_type == "code"]
    info = [_bound_and_used(src) for _, src in cells]
    need = {k for k, (_, src) in enumerate(cells) if student.BEGIN in src} | {0}
    for k, (_, src) in enumerate(cells):               # and the functions handed to a checker
        for arg in re.findall(r"check_\w+\(((?:\w+(?:, )?)+)\)", src):
            for name in arg.split(", "):
                need |= {max((m for m in range(k) if name in info[m][0]), default=0)}
    todo = list(need)
    while todo:
        k = todo.pop()
        for name in info[k][1]:
            for m in range(k - 1, -1, -1):               # the latest earlier cell that binds it
                if name in info[m][0]:
                    if m not in need:
                        need.add(m)
                        todo.append(m)
                    break
    ns: dict = {"display": lambda *a, **k: None}
    for k in sorted(need):
        i, src = cells[k]
        with contextlib.redirect_stdout(io.StringIO()):
            exec(compile(src, f"{path.name} cell {i}", "exec"), ns)
    return ns


@pytest.fixture(scope="module")
def sol():
    return notebook_solutions()


CHECKS = [("heading_of", Y.check_heading_of, ()), ("yaw_roll_pitch", Y.check_yaw_roll_pitch, ()),
          ("wash_clip", Y.check_wash_clip, ()), ("reanimate_root", Y.check_reanimate_root, ("wash_clip",)),
          ("root_channels", Y.check_root_channels, ()), ("write_reanimated", Y.check_write_reanimated, ()),
          ("splice_clips", Y.check_splice_clips, ("wash_clip",))]


def run(check, f, sol, extra):
    return check(f, *(sol[e] for e in extra))


@pytest.mark.parametrize("name, check, extra", CHECKS, ids=[c[0] for c in CHECKS])
def test_the_notebooks_solution_passes(sol, name, check, extra):
    res = run(check, sol[name], sol, extra)
    assert res and res.status == "passed", repr(res)


@pytest.mark.parametrize("name, check, extra", CHECKS, ids=[c[0] for c in CHECKS])
def test_an_empty_exercise_is_not_implemented_yet(sol, name, check, extra):
    def todo(*args):
        raise NotImplementedError("Exercise: write your code here")

    res = run(check, todo, sol, extra)
    assert res.status == "not implemented" and "not implemented yet" in repr(res)


LIBRARY = {"heading_of": H.yaw_of, "yaw_roll_pitch": H.yaw_roll_pitch, "wash_clip": H.wash,
           "reanimate_root": H.reanimate_root, "root_channels": H.root_channels, "write_reanimated": H.reanimate,
           "splice_clips": H.splice}


@pytest.mark.parametrize("name, check, extra", CHECKS, ids=[c[0] for c in CHECKS])
def test_kinlabs_own_function_is_refused(sol, name, check, extra):
    res = run(check, LIBRARY[name], sol, extra)
    assert not res and "kinlab's own kinlab.heading" in repr(res), repr(res)


@pytest.mark.parametrize("name, check, extra", CHECKS, ids=[c[0] for c in CHECKS])
def test_calling_kinlab_heading_inside_does_not_pass(sol, name, check, extra):
    lib = LIBRARY[name]

    def calls_library(*args):
        if name == "write_reanimated":
            m, y, p, path = args
            mocap.write_amc(H.reanimate(H.wash(m), y, p), path)
            return mocap.read_amc(path, m.skeleton), 0.0
        return lib(*args)

    res = run(check, calls_library, sol, extra)
    assert not res and "which you write yourself in notebook 10, Exercise" in repr(res), repr(res)


@pytest.mark.parametrize("name, check, extra", CHECKS, ids=[c[0] for c in CHECKS])
def test_returning_the_input_does_not_pass(sol, name, check, extra):
    res = run(check, lambda *args: args[0], sol, extra)
    assert not res and res.status == "failed", repr(res)


# -- typical wrong answers, one per hint ----------------------------------------------------------

def _fails(res, text):
    assert not res and res.status == "failed", repr(res)
    assert text in repr(res), repr(res)


def test_heading_mistakes(sol):
    _fails(Y.check_heading_of(lambda M: np.arcsin(-M[..., 2, 0])), "that is the AMC ry")
    _fails(Y.check_heading_of(lambda M: np.arctan(M[..., 0, 2] / M[..., 2, 2])), "np.arctan2")
    _fails(Y.check_heading_of(lambda M: np.arctan2(M[..., 2, 2], M[..., 0, 2])), "which argument")
    _fails(Y.check_heading_of(lambda M: np.degrees(sol["heading_of"](M))), "radians")
    _fails(Y.check_heading_of(lambda M: -sol["heading_of"](M)), "sign is flipped")
    _fails(Y.check_heading_of(lambda M: np.arctan2(-M[..., 2, 0], M[..., 0, 0])), "left axis")
    _fails(Y.check_heading_of(H.twist_yaw.__call__), "straight ahead")       # swing-twist is another heading
    _fails(Y.check_heading_of(lambda M: np.arctan2(M[0, 2], M[2, 2])), "stacks")


def test_yaw_roll_pitch_mistakes(sol):
    def no_lock(M):
        return (np.arctan2(-M[..., 2, 0], M[..., 0, 0]), np.arcsin(M[..., 1, 0]),
                np.arctan2(-M[..., 1, 2], M[..., 1, 1]))

    _fails(Y.check_yaw_roll_pitch(no_lock), "lock of Y-Z-X")

    def yxz(M):              # yaw, pitch, roll (Y-X-Z), by hand: the library's euler_from_matrix is refused here
        return (np.arctan2(M[..., 0, 2], M[..., 2, 2]), np.arcsin(-M[..., 1, 2]),
                np.arctan2(M[..., 1, 0], M[..., 1, 1]))

    _fails(Y.check_yaw_roll_pitch(yxz), "yaw, pitch, roll")
    _fails(Y.check_yaw_roll_pitch(lambda M: tuple(np.degrees(a) for a in sol["yaw_roll_pitch"](M))), "radians")


def _world_steps(sol):
    def wash(m):
        W = sol["wash_clip"](m)
        pos, _ = mocap.root_transform(m.skeleton, m)
        return H.WashedMotion(m, W.start_yaw, W.start_xz, W.delta_yaw, np.diff(pos[:, [0, 2]], axis=0),
                              W.height, W.rest)
    return wash


def test_wash_mistakes(sol):
    _fails(Y.check_wash_clip(_world_steps(sol)), "world-frame steps")

    def unwrapped(m):
        W = sol["wash_clip"](m)
        y = sol["heading_of"](mocap.root_transform(m.skeleton, m)[1])
        return H.WashedMotion(m, W.start_yaw, W.start_xz, np.diff(y), W.delta_xz, W.height, W.rest)

    _fails(Y.check_wash_clip(unwrapped), "not wrapped")

    def current_heading(m):
        W = sol["wash_clip"](m)
        pos, G = mocap.root_transform(m.skeleton, m)
        y = sol["heading_of"](G)
        return H.WashedMotion(m, W.start_yaw, W.start_xz, W.delta_yaw,
                              H.rotate_xz(-y[1:], np.diff(pos[:, [0, 2]], axis=0)),
                              W.height, W.rest)

    _fails(Y.check_wash_clip(current_heading), "previous frame")

    def rest_is_root(m):
        W = sol["wash_clip"](m)
        return H.WashedMotion(m, W.start_yaw, W.start_xz, W.delta_yaw, W.delta_xz, W.height,
                              mocap.root_transform(m.skeleton, m)[1])

    _fails(Y.check_wash_clip(rest_is_root), "rest")
    _fails(Y.check_wash_clip(lambda m: None), "did you forget `return`")
    _fails(Y.check_wash_clip(lambda m: m), "return a kinlab.heading.WashedMotion")


def moonwalk(sol):
    """A re-animation that turns the body to the new heading but keeps its steps in the world's frame."""
    def reanimate(W, y, p):
        pos, G = sol["reanimate_root"](W, W.start_yaw, W.start_xz)
        pos = pos.copy()
        pos[:, [0, 2]] += np.asarray(p) - pos[0, [0, 2]]
        return pos, rotation_y(y - W.start_yaw) @ G

    return reanimate


def test_reanimate_mistakes(sol):
    def original(W, y, p):
        return mocap.root_transform(W.motion.skeleton, W.motion)

    _fails(Y.check_reanimate_root(original, sol["wash_clip"]), "that is the original root")

    def stash(W, y, p):          # a rigid move of the stored original ignores the deltas
        pos, G = mocap.root_transform(W.motion.skeleton, W.motion)
        A = rotation_y(y - W.start_yaw)
        return (pos - pos[0]) @ A.T + [p[0], pos[0, 1], p[1]], A @ G

    _fails(Y.check_reanimate_root(stash, sol["wash_clip"]), "does not follow the deltas")

    _fails(Y.check_reanimate_root(moonwalk(sol), sol["wash_clip"]), "moonwalk")
    res = Y.check_reanimate_root(sol["reanimate_root"])
    assert res.status == "error" and "pass your wash_clip" in repr(res)
    res = Y.check_reanimate_root(sol["reanimate_root"], _world_steps(sol))
    _fails(res, "check_wash_clip(wash_clip) must pass first")


def test_root_channels_mistakes(sol):
    def library(skel, p, G):
        return np.column_stack([p, euler_from_matrix(G, "xyz", degrees=True)])

    res = Y.check_root_channels(library)
    _fails(res, "kinlab.rotations.euler_from_matrix: the exercise asks for your own code")

    def no_lock(skel, p, M):
        a = np.rad2deg([np.arctan2(M[..., 2, 1], M[..., 2, 2]), np.arcsin(-M[..., 2, 0]),
                        np.arctan2(M[..., 1, 0], M[..., 0, 0])]).T
        return np.column_stack([p, a])

    _fails(Y.check_root_channels(no_lock), "RZ = 0")
    _fails(Y.check_root_channels(
        lambda s, p, M: np.column_stack([p, np.deg2rad(sol["root_channels"](s, p, M)[:, 3:])])),
           "AMC angles are degrees")
    cmu = mocap.cmu_skeleton("07_05")
    _fails(Y.check_root_channels(lambda s, p, M: sol["root_channels"](cmu, p, M)), "skeleton.root.order")


def test_write_mistakes(sol):
    def original(m, y, p, path):
        mocap.write_amc(m, path)
        return mocap.read_amc(path, m.skeleton), 0.0

    _fails(Y.check_write_reanimated(original), "not the requested start_yaw")

    def wrong_error(m, y, p, path):
        back, _ = sol["write_reanimated"](m, y, p, path)
        return back, 0.5

    _fails(Y.check_write_reanimated(wrong_error), "you report a largest FK error of 0.5")

    def nothing_written(m, y, p, path):
        return m, 0.0

    _fails(Y.check_write_reanimated(nothing_written), "no file was written")

    def renumbered(m, y, p, path):
        back, e = sol["write_reanimated"](m, y, p, path)
        renum = mocap.Motion(back.skeleton, back.channels, np.arange(1, back.num_frames + 1), back.fps, back.header)
        mocap.write_amc(renum, path)
        return mocap.read_amc(path, m.skeleton), e

    res = Y.check_write_reanimated(renumbered)
    _fails(res, "frame numbers")


def test_splice_mistakes(sol):
    def concatenated(a, b):
        ch = {k: np.concatenate([a.channels[k], b.channels[k]]) for k in a.channels}
        frames = a.frame_numbers[0] + np.arange(a.num_frames + b.num_frames)
        return mocap.Motion(a.skeleton, ch, frames, a.fps, a.header)

    _fails(Y.check_splice_clips(concatenated, sol["wash_clip"]), "b must continue from a's last frame")

    def standstill(a, b):
        wa, wb = sol["wash_clip"](a), sol["wash_clip"](b)
        last_yaw = wa.start_yaw + wa.delta_yaw.sum()
        position, rotation = sol["reanimate_root"](wb, last_yaw, mocap.root_transform(a.skeleton, a)[0][-1, [0, 2]])
        ch = {k: np.concatenate([a.channels[k], b.channels[k]]) for k in a.channels}
        ch["root"] = np.concatenate([a.channels["root"], sol["root_channels"](b.skeleton, position, rotation)])
        frames = a.frame_numbers[0] + np.arange(a.num_frames + b.num_frames)
        return mocap.Motion(a.skeleton, ch, frames, a.fps, a.header)

    _fails(Y.check_splice_clips(standstill, sol["wash_clip"]), "the join")
    res = Y.check_splice_clips(sol["splice_clips"])
    assert res.status == "error" and "pass your wash_clip" in repr(res)


def test_checkers_use_real_cmu_clips():
    labels = [label for label, _ in Y._clips()]
    assert sum("CMU" in label for label in labels) >= 3


# -- the guard and the student edition ----------------------------------------------------------------

def test_assignment_functions_are_refused_only_inside_a_check():
    names = set(_assignment.ASSIGNMENT_FUNCTIONS)
    assert {"kinlab.heading.wash", "kinlab.heading.reanimate_root", "kinlab.heading.root_channels",
            "kinlab.heading.splice", "kinlab.heading.yaw_of", "kinlab.heading.yaw_roll_pitch"} <= names
    R = rotation_y(0.3)
    assert np.isclose(H.yaw_of(R), 0.3)
    with _assignment.forbidden():
        with pytest.raises(_assignment.OwnCodeRequired, match="notebook 10, Exercise 1"):
            H.yaw_of(R)
        assert np.isclose(H.twist_yaw(R), 0.3)                          # not an exercise: allowed
        assert euler_from_matrix(R, "xyz").shape == (3,)               # refusable, but not refused here
    with _assignment.forbidden(["kinlab.rotations.euler_from_matrix"], assignments=False):
        with pytest.raises(_assignment.OwnCodeRequired):
            euler_from_matrix(R, "xyz")
        assert np.isclose(H.yaw_of(R), 0.3)
    assert np.isclose(H.yaw_of(R), 0.3)


@pytest.fixture(scope="module")
def edition(tmp_path_factory):
    out = tmp_path_factory.mktemp("edition") / "student"
    report = student.build(sorted((REPO / "notebooks").glob("[0-9][0-9]_*.ipynb")), out, repo=REPO)
    return out, report


def test_student_library_stubs_every_assignment_function(edition):
    out, report = edition
    stubbed = set(report["library"]["kinlab.heading"])
    assert stubbed == set(_assignment.ASSIGNMENT_FUNCTIONS)
    code = ("import inspect, kinlab, kinlab.heading as H\n"
            "from kinlab._assignment import ASSIGNMENT_FUNCTIONS as A\n"
            "print(kinlab.__file__)\n"
            "for name in sorted(A):\n"
            "    f = getattr(H, name.rsplit('.', 1)[1])\n"
            "    n = sum(p.default is p.empty for p in inspect.signature(f).parameters.values())\n"
            "    try:\n"
            "        f(*[None] * n)\n"
            "    except NotImplementedError as e:\n"
            "        print('stub', e)\n")
    env = dict(os.environ, PYTHONPATH=str(out / "lib"))
    res = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, cwd=out)
    assert res.returncode == 0, res.stderr
    lines = res.stdout.splitlines()
    assert lines[0].startswith(str(out / "lib" / "kinlab")), lines[0]
    stubs = [ln for ln in lines if ln.startswith("stub ")]
    assert len(stubs) == len(stubbed)
    assert all(re.search(r"is yours to write: notebook 10, Exercise [1-7] \(", s) for s in stubs)


def test_student_library_holds_no_line_of_the_answers(edition):
    import ast

    out, _ = edition
    shipped = (out / "lib" / "kinlab" / "heading.py").read_text()
    lines = shipped.split("\n")
    tree = ast.parse(shipped)
    stubs = [n for n in ast.walk(tree) if isinstance(n, ast.FunctionDef) and student._assignment_mark(n)]
    assert len(stubs) == len(_assignment.ASSIGNMENT_FUNCTIONS)
    for fn in stubs:
        docstring = isinstance(fn.body[0], ast.Expr) and isinstance(fn.body[0].value, ast.Constant)
        body = fn.body[1:] if docstring else fn.body
        assert len(body) == 1 and isinstance(body[0], ast.Raise), fn.name          # nothing but the stub
        after_doc = lines[fn.body[0].end_lineno:fn.end_lineno]
        assert len([ln for ln in after_doc if ln.strip()]) == 1, (fn.name, after_doc)   # no comment survives
    # nor do the formulas of exercises 2 and 5 survive in comments or docstrings
    for formula in ("atan2(-R20, R00)", "asin(-M20)", "atan2(M21, M22)", "np.cumsum(dy)"):
        assert formula not in shipped
    nb10 = nbformat.read(out / "notebooks" / "10_yaw_wash.ipynb", as_version=4)
    text = "\n".join(c.source for c in nb10.cells)
    assert "np.arctan2(forward[..., 0], forward[..., 2])" not in text and "np.cumsum(steps" not in text


def test_student_edition_is_a_folder_a_class_can_use(edition):
    out, report = edition
    for name in ("README.md", "Makefile", "pyproject.toml", "environment.yml", "lib/kinlab/__init__.py",
                 "lib/kinlab/data/cmu/07_05.amc", "notebooks/10_yaw_wash.ipynb"):
        assert (out / name).is_file(), name
    assert report["10_yaw_wash.ipynb"] == 7
    assert "make lab" in (out / "README.md").read_text()
    assert not (out / "tests").exists() and not (out / "benchmarks").exists()
