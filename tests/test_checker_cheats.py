"""Verdicts an instructor can trust (issue 24): the checkers of notebooks 00-09 and 11 pass the
student's own code only, and compute every verdict from pristine data.

For every checker of these notebooks (parametrised over the modules' ``check_*``, so a new
checker is covered):

(a) every name in its ``forbid`` resolves, and a student function that calls it is refused,
    naming it; every cheat found so far (a right answer made of kinlab calls) passes with the
    checker's watch switched off, so it is a real cheat, and is refused with the watch on;
(b) a student function that calls the checker's reference is refused, and the reference is in
    ``forbid`` (so ``make grade`` removes it from the sandbox's library too);
(c) the notebook's own solution passes; the same solution writing into its first array argument
    fails with "changed its argument"; the honest solution passes again afterwards;
(d) the solution's result cast to float32 is told to compute in float64, or passes where the
    checker's tolerance allows it (:data:`FLOAT32_PASSES` says which, and why);
(e) no notebook's solution calls a function that a checker of its notebook refuses (what
    ``make grade`` removes for the whole notebook).

And the data: fixed cases are read-only, and rebinding the library's public names
(``R.nearest_rotation = ...``, ``Q.rotate = ...``, ``ex01.f = ...``, ``arm.e = ...``) does not
change what a checker compares with.
"""

from __future__ import annotations

import contextlib
import importlib
import inspect
import re
from pathlib import Path

import matplotlib.pyplot as plt
import nbformat
import numpy as np
import pytest
import sympy

from kinlab import arm, ik
from kinlab import heading as H
from kinlab import interpolation as I
from kinlab import keyframing as KF
from kinlab import metrics as M
from kinlab import quaternions as Q
from kinlab import rotations as R
from kinlab import transforms as tf
from kinlab._assignment import qualified_name, resolve
from kinlab.exercises import _core
from kinlab.exercises import hierarchies as ex01
from kinlab.mocap import fk as MFK
from kinlab.plotting import gimbal as PG
from kinlab.plotting import keyframes as PK
from kinlab.symbolic import arm as SARM
from kinlab.symbolic import axis_angle as SA
from kinlab.symbolic import euler as SE
from kinlab.symbolic import matrices as SM
from kinlab.symbolic import quaternion as SQ
from test_assignment import notebook_solutions

#: The checker modules of this issue, with their notebooks (10, the yaw wash, is not here).
MODULES = {"start": "00", "hierarchies": "01", "transformations": "02", "kinematics": "03",
           "matrix_interpolation": "04", "euler": "05", "axis_angle": "06", "quaternions": "07",
           "slerp": "08", "representations": "09", "metrics": "11"}
NOTEBOOKS = Path(__file__).resolve().parents[1] / "notebooks"
CALL = re.compile(r"(check_\w+)\((\w+)\)")


def _checkers():
    out = []
    for mod_name, number in MODULES.items():
        mod = importlib.import_module(f"kinlab.exercises.{mod_name}")
        for name in mod.__all__:
            if name.startswith("check_"):
                out.append((number, f"{mod_name}.{name}", getattr(mod, name)))
    return out


CHECKERS = _checkers()
IDS = [q for _, q, _ in CHECKERS]
BY_NAME = {c.__name__: c for _, _, c in CHECKERS}
NOTEBOOK_OF = {c.__name__: n for n, _, c in CHECKERS}


@pytest.fixture(scope="module")
def solutions():
    """``checker name -> the notebook's own solution`` (the function its checker cell hands over)."""
    out = {}
    for number in sorted(set(MODULES.values())):
        path = next(NOTEBOOKS.glob(f"{number}_*.ipynb"))
        nb = nbformat.read(path, as_version=4)
        ns = notebook_solutions(path)
        plt.close("all")                          # the figures of the cells the solutions need
        solved = {n for c in nb.cells if c.cell_type == "code" and "### BEGIN SOLUTION" in c.source
                  for n in re.findall(r"^def (\w+)", c.source, re.M)}
        for c in nb.cells:
            for checker, fn in (CALL.findall(c.source) if c.cell_type == "code" else ()):
                if checker in BY_NAME and fn in ns and (checker not in out or fn in solved and not out[checker][1]):
                    out[checker] = (ns[fn], fn in solved)
    return {k: f for k, (f, _) in out.items()}


def _resolve(name):
    """The object a qualified name names (a module's function, a class's method)."""
    return resolve(name)


@contextlib.contextmanager
def _nothing(*args, **kwargs):
    yield []


@pytest.fixture
def watch_off(monkeypatch):
    """The checker's refusals switched off: the profile hook sees nothing, refusable functions work."""
    monkeypatch.setattr(_core, "_watching", _nothing)
    monkeypatch.setattr(_core, "forbidden", _nothing)


# -- (a) what each checker refuses -------------------------------------------------------------

def test_every_checker_of_the_issue_is_here():
    assert len(CHECKERS) == 21
    assert set(CHEATS) == set(BY_NAME), "list the known cheats of every checker in CHEATS"


@pytest.mark.parametrize("number, qual, check", CHECKERS, ids=IDS)
def test_every_forbidden_name_resolves_to_its_own_code(number, qual, check):
    assert check.forbid, f"{qual} refuses nothing"
    codes = {}
    for name in check.forbid:
        code = _core._code_of(name)
        assert code is not None, f"{qual}: {name} does not resolve to a function"
        assert code not in codes, f"{qual}: {name} and {codes.get(code)} are the same function"
        codes[code] = name


@pytest.mark.parametrize("number, qual, check", CHECKERS, ids=IDS)
def test_the_checkers_of_a_notebook_refuse_the_same_library_functions(number, qual, check):
    """make grade removes the union of a notebook's forbid lists: the notebook's verdicts say the same."""
    library = {n for n in check.forbid if not n.startswith("kinlab.exercises.")}
    for other_number, other_qual, other in CHECKERS:
        if other_number == number:
            assert library == {n for n in other.forbid if not n.startswith("kinlab.exercises.")}, other_qual


def _calling(fn):
    """A student function that calls ``fn`` with its own arguments (as many as ``fn`` requires)."""
    params = [p for p in inspect.signature(fn).parameters.values()
              if p.default is p.empty and p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
    keywords = [p.name for p in inspect.signature(fn).parameters.values()
                if p.default is p.empty and p.kind is p.KEYWORD_ONLY]

    def student(*args):
        pos = [args[k % len(args)] for k in range(len(params))]
        return fn(*pos, **{k: None for k in keywords})

    return student


def _names(message, name, forbid):
    """Whether the refusal names ``name``, or a refusable function of ``forbid`` that ``name`` calls.

    A :func:`kinlab._assignment.refusable` function (``ik.two_link``) raises when it is called from
    a refused call, and the core reports that exception: a wrapper of it (``keyframing.two_link_ik``)
    is refused under the refusable function's name.
    """
    if f"your function calls {name}" in message:
        return True
    return any(f"your function calls {n}" in message for n in forbid if hasattr(_resolve(n), "__kinlab_exercise__"))


@pytest.mark.parametrize("number, qual, check", CHECKERS, ids=IDS)
def test_a_student_function_calling_a_forbidden_function_is_refused(number, qual, check):
    for name in check.forbid:
        res = check(_calling(_resolve(name)))
        assert not res and res.status == "failed", f"{qual}, {name}: {res!r}"
        assert _names(res.message, name, check.forbid), f"{qual}, {name}: {res!r}"


def _n(q):
    q = np.asarray(q, float)
    return q / np.linalg.norm(q)


def _unit(a):
    return _n(a)


def _rz_block(a):
    return tf.homogeneous(tf.rotation_2d(a))


_E, _S, _F = arm.e.copy(), ex01.s.copy(), ex01.f.copy()
_Z = np.array([0.0, 0.0, 1.0])
_SYM = SM.numeric


def _polar_bisection(delta, s):
    lo, hi = 0.0, 1.0
    for _ in range(60):
        mid = (lo + hi) / 2
        turned = R.angle_between(np.eye(3), I.polar_lerp(np.eye(3), tf.rotation_y(delta), mid))
        lo, hi = (mid, hi) if turned < s * delta else (lo, mid)
    return (lo + hi) / 2


def _own_rodrigues(n, a):
    n = _unit(n)
    K = np.array([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
    return np.eye(3) + np.sin(a) * K + (1 - np.cos(a)) * K @ K


def _pair(axis_angle):
    axis, angle = axis_angle
    return np.asarray(axis, float), float(angle)


def _from_vector(r, angle_factor=1.0):
    n = float(np.linalg.norm(r))
    return (np.asarray(r) / n if n else np.array([1.0, 0.0, 0.0])), angle_factor * n


def _euler_by_factors(angles, seq):
    by_axis = {0: tf.rotation_x, 1: tf.rotation_y, 2: tf.rotation_z, "x": tf.rotation_x, "y": tf.rotation_y,
               "z": tf.rotation_z}
    Ms = [by_axis[axis](angles[k]) for axis, k in PG.gimbal_factors(seq)]
    return Ms[0] @ Ms[1] @ Ms[2]


def _slerp_by_power(q1, q2, t):
    if q1 @ q2 < 0:
        q2 = -q2
    return Q.multiply(q1, Q.power(Q.multiply(Q.conjugate(q1), q2), t))


def _flip_then(q1, q2, t, f):
    if q1 @ q2 < 0:
        q2 = -q2
    if np.linalg.norm(q1 - q2) < 1e-6:
        q = (1 - t) * q1 + t * q2
        return q / np.linalg.norm(q)
    return f(q1, q2, t)


def _slerp_by_weights(q1, q2, t):
    def weighted(a, b, u):
        om = 2 * np.arctan2(np.linalg.norm(a - b), np.linalg.norm(a + b))
        w1, w2 = (float(w) for w in SQ.slerp_weights(u, om))
        return w1 * a + w2 * b
    return _flip_then(q1, q2, t, weighted)


def _q_product(a1, t1, a2, t2):
    """Rotation 1 then rotation 2 as a quaternion (kinlab's product: allowed in notebook 06)."""
    return Q.multiply(R.quaternion_from_axis_angle(a2, t2), R.quaternion_from_axis_angle(a1, t1))


def _quat_of(q):
    return SQ.Quat(*(float(c) for c in q))


def _quat_array(x):
    return np.array([float(c) for c in x.components])


#: checker name -> [(the function the message must name, a cheat: right answers made of kinlab calls)].
#: Each one passed before its checker refused it (test_known_cheats_are_right_answers_and_refused).
CHEATS = {
    "check_rotation_z_degrees": [
        ("kinlab.transforms.rotation_z", lambda a: tf.rotation_z(np.deg2rad(a))),
        ("kinlab.transforms._axis_rotation", lambda a: tf._axis_rotation(np.deg2rad(a), 0, 1)),
        ("kinlab.transforms.rotation_2d", lambda a: _rz_block(np.deg2rad(a))),
        ("kinlab.arm.rotation", lambda a: arm.rotation(np.deg2rad(a))),
        ("kinlab.arm.part_matrix", lambda a: arm.part_matrix([0.0, 0.0], [0.0, 0.0], np.deg2rad(a))),
        ("kinlab.rotations.elementary_rotation", lambda a: R.elementary_rotation("z", np.deg2rad(a))),
        ("kinlab.rotations.matrix_from_euler", lambda a: R.matrix_from_euler([0, 0, a], "xyz", degrees=True)),
        ("kinlab.rotations.matrix_from_axis_angle", lambda a: R.matrix_from_axis_angle(_Z, np.deg2rad(a))),
        ("kinlab.rotations.matrix_from_rotation_vector", lambda a: R.matrix_from_rotation_vector(_Z * np.deg2rad(a))),
        ("kinlab.rotations.matrix_from_quaternion",
         lambda a: R.matrix_from_quaternion(R.quaternion_from_axis_angle(_Z, np.deg2rad(a)))),
        ("kinlab.mocap.fk.axis_matrix", lambda a: MFK.axis_matrix([0, 0, a], "XYZ")),
        ("kinlab.plotting.gimbal.gimbal_ring_poses", lambda a: PG.gimbal_ring_poses([0, 0, np.deg2rad(a)], "xyz")[2]),
        ("kinlab.interpolation.lerp_euler", lambda a: I.lerp_euler([0, 0, a], [0, 0, a], 0.0, "xyz", degrees=True)),
        ("kinlab.symbolic.matrices.rotation_z", lambda a: _SYM(SM.rotation_z(np.deg2rad(a)))),
        ("kinlab.symbolic.matrices.rotation_2d", lambda a: _SYM(SM.homogeneous(SM.rotation_2d(np.deg2rad(a))))),
        ("kinlab.symbolic.euler.elementary_matrix", lambda a: _SYM(SE.elementary_matrix("z", np.deg2rad(a)))),
        ("kinlab.symbolic.arm.rotation_2d_h", lambda a: _SYM(SARM.rotation_2d_h(np.deg2rad(a)))),
        ("kinlab.symbolic.axis_angle.rodrigues_matrix", lambda a: _SYM(SA.rodrigues_matrix([0, 0, 1], np.deg2rad(a)))),
    ],
    "check_rotate_point_2d": [
        ("kinlab.transforms.rotation_2d", lambda p, a: tf.rotation_2d(a) @ p),
        ("kinlab.transforms.rotation_z", lambda p, a: (tf.rotation_z(a) @ np.append(p, 0.0))[:2]),
        ("kinlab.transforms.rotation_x", lambda p, a: (tf.rotation_x(a) @ np.array([0.0, *p]))[1:]),
        ("kinlab.transforms.rotation_y", lambda p, a: (tf.rotation_y(-a) @ np.array([p[0], 0.0, p[1]]))[[0, 2]]),
        ("kinlab.arm.rotation", lambda p, a: tf.transform_points(arm.rotation(a), p)),
        ("kinlab.heading.rotate_xz", lambda p, a: H.rotate_xz(-a, p)),
        ("kinlab.metrics.apply_floor_transform",
         lambda p, a: M.apply_floor_transform(np.array([[p[0], 0.0, p[1]]]), -a, 0.0, 0.0)[0, [0, 2]]),
        ("kinlab.ik.planar_chain_points",
         lambda p, a: ik.planar_chain_points([np.hypot(*p)], [np.arctan2(p[1], p[0]) + a])[-1]),
        ("kinlab.quaternions.rotate",
         lambda p, a: Q.rotate(R.quaternion_from_axis_angle(_Z, a), np.append(p, 0.0))[:2]),
        ("kinlab.symbolic.matrices.rotation_2d", lambda p, a: _SYM(SM.rotation_2d(a)) @ p),
    ],
    "check_hand_matrix": [
        ("kinlab.arm.part_matrix", lambda T, u, v, w: arm.forearm_matrix(T, u, v) @ arm.part_matrix(_S, _E, w)),
        ("kinlab.symbolic.arm.upper_arm_matrix",
         lambda T, u, v, w: arm.forearm_matrix(T, u, v) @ _SYM(SARM.upper_arm_matrix(list(_E), w, list(_S)))),
        ("kinlab.symbolic.arm.elbow_matrix",
         lambda T, u, v, w: arm.forearm_matrix(T, u, v) @ _SYM(SARM.elbow_matrix(w, list(_E), list(_S)))),
        ("kinlab.symbolic.arm.forearm_matrix",
         lambda T, u, v, w: arm.upper_arm_matrix(T, u) @ _SYM(SARM.forearm_matrix(list(arm.q), v, w, list(arm.r),
                                                                                 list(_E), list(_S)))),
    ],
    "check_fingertip": [
        ("kinlab.ik.planar_chain_points",
         lambda T, u, v, w: ik.planar_chain_points([2.0, 1.5, 0.6], [u, v, w], base=T)[-1]),
        ("kinlab.arm.part_matrix",
         lambda T, u, v, w: tf.transform_points(arm.forearm_matrix(T, u, v) @ arm.part_matrix(_S, _E, w), _F)),
    ],
    "check_rotation_about_pivot": [
        ("kinlab.transforms.rotation_about_point", lambda a, c: tf.rotation_about_point(tf.rotation_2d(a), c)),
        ("kinlab.arm.part_matrix", lambda a, c: arm.part_matrix(c, c, a)),
        ("kinlab.symbolic.arm.upper_arm_matrix", lambda a, c: _SYM(SARM.upper_arm_matrix(list(c), a, list(c)))),
        ("kinlab.symbolic.arm.elbow_matrix", lambda a, c: _SYM(SARM.elbow_matrix(a, list(c), list(c)))),
        ("kinlab.symbolic.arm.forearm_matrix",
         lambda a, c: _SYM(SARM.forearm_matrix(list(c), a, 0, list(c), list(c), list(c)))),
    ],
    "check_rigid_inverse": [
        ("kinlab.transforms.invert_rigid", lambda M_: tf.invert_rigid(M_)),
        ("numpy.linalg.inv", lambda M_: np.linalg.inv(M_)),           # "without a general matrix inverse"
        ("numpy.linalg.solve", lambda M_: np.linalg.solve(M_, np.eye(len(M_)))),
        ("numpy.linalg.pinv", lambda M_: np.linalg.pinv(M_)),
    ],
    "check_chain_points": [
        ("kinlab.ik.planar_chain_points", lambda L, a: ik.planar_chain_points(L, a)),
    ],
    "check_two_link_angles": [
        ("kinlab.ik.two_link", lambda x, y, l1, l2: tuple(ik.two_link([x, y], l1, l2, warn=False).elbow_down)),
        ("kinlab.keyframing.two_link_ik", lambda x, y, l1, l2: tuple(KF.two_link_ik([x, y], [l1, l2]))),
    ],
    "check_nearest_rotation": [
        ("kinlab.rotations.nearest_rotation", lambda M_: R.nearest_rotation(M_)),
        ("kinlab.interpolation.polar_lerp", lambda M_: I.polar_lerp(M_, M_, 0.0)),
    ],
    "check_polar_time": [
        ("kinlab.interpolation.polar_lerp", _polar_bisection),
    ],
    "check_euler_to_matrix": [
        ("kinlab.rotations.matrix_from_euler", lambda a, s: R.matrix_from_euler(a, s)),
        ("kinlab.rotations.quaternion_from_euler",
         lambda a, s: R.matrix_from_quaternion(R.quaternion_from_euler(a, s))),
        ("kinlab.plotting.gimbal.gimbal_ring_poses", lambda a, s: PG.gimbal_ring_poses(a, s)[2]),
        ("kinlab.plotting.gimbal.gimbal_factors", _euler_by_factors),
        ("kinlab.interpolation.lerp_euler", lambda a, s: I.lerp_euler(a, a, 0.0, s)),
        ("kinlab.interpolation.piecewise_lerp_euler", lambda a, s: I.piecewise_lerp_euler(np.stack([a, a]), 0.0, s)),
        ("kinlab.symbolic.euler.euler_matrix", lambda a, s: _SYM(SE.euler_matrix(s, list(a)))),
        ("kinlab.symbolic.euler.euler_factors",
         lambda a, s: np.linalg.multi_dot([_SYM(SE.elementary_matrix(ax, an))
                                           for ax, an in SE.euler_factors(s, list(a))])),
    ],
    "check_lock_sign": [
        ("kinlab.symbolic.euler.gimbal_lock", lambda s, m: int(SE.gimbal_lock(s, m).sign)),
        ("kinlab.rotations.matrix_from_euler",
         lambda s, m: 1 if np.allclose(R.matrix_from_euler([0.2, m, 0.5], s), R.matrix_from_euler([0.5, m, 0.2], s))
         else -1),
    ],
    "check_rodrigues": [
        ("kinlab.rotations.matrix_from_axis_angle", lambda n, a: R.matrix_from_axis_angle(n, a)),
        ("kinlab.rotations.matrix_from_rotation_vector", lambda n, a: R.matrix_from_rotation_vector(_unit(n) * a)),
        ("kinlab.rotations.matrix_from_quaternion",
         lambda n, a: R.matrix_from_quaternion(R.quaternion_from_axis_angle(n, a))),
        ("kinlab.quaternions.rotate", lambda n, a: Q.rotate(R.quaternion_from_axis_angle(n, a), np.eye(3)).T),
        ("kinlab.symbolic.axis_angle.rodrigues_matrix", lambda n, a: _SYM(SA.rodrigues_matrix(list(_unit(n)), a))),
        ("kinlab.symbolic.axis_angle.rodrigues_from_decomposition",
         lambda n, a: _SYM(SA.rodrigues_from_decomposition(list(_unit(n)), a))),
        ("kinlab.symbolic.quaternion.sandwich_matrix",
         lambda n, a: _SYM(SQ.sandwich_matrix(_quat_of(R.quaternion_from_axis_angle(n, a))))),
    ],
    "check_compose_axis_angle": [
        ("kinlab.rotations.axis_angle_from_matrix",
         lambda a1, t1, a2, t2: _pair(R.axis_angle_from_matrix(_own_rodrigues(a2, t2) @ _own_rodrigues(a1, t1)))),
        ("kinlab.rotations.rotation_vector_from_matrix",
         lambda a1, t1, a2, t2: _from_vector(R.rotation_vector_from_matrix(_own_rodrigues(a2, t2)
                                                                            @ _own_rodrigues(a1, t1)))),
        ("kinlab.rotations.axis_angle_from_quaternion",
         lambda a1, t1, a2, t2: _pair(R.axis_angle_from_quaternion(_q_product(a1, t1, a2, t2)))),
        ("kinlab.quaternions.log",
         lambda a1, t1, a2, t2: _from_vector(Q.log(Q.canonical(_q_product(a1, t1, a2, t2))), 2.0)),
        ("kinlab.rotations.matrix_from_axis_angle",
         lambda a1, t1, a2, t2: _pair(R.axis_angle_from_matrix(R.matrix_from_axis_angle(a2, t2)
                                                               @ R.matrix_from_axis_angle(a1, t1)))),
    ],
    "check_quaternion_product": [
        ("kinlab.quaternions.multiply", lambda p, q: Q.multiply(p, q)),
        ("kinlab.quaternions.multiply_textbook", lambda p, q: Q.multiply_textbook(p, q)),
        ("kinlab.symbolic.quaternion.hamilton_product_formula",
         lambda p, q: _quat_array(SQ.hamilton_product_formula(_quat_of(p), _quat_of(q)))),
        ("kinlab.symbolic.quaternion.Quat.__mul__", lambda p, q: _quat_array(_quat_of(p) * _quat_of(q))),
        ("sympy.algebras.quaternion.Quaternion._generic_mul",             # SymPy's own quaternions
         lambda p, q: np.array([float(x) for x in (sympy.Quaternion(*p) * sympy.Quaternion(*q)).args])),
    ],
    "check_rotate_vector": [
        ("sympy.algebras.quaternion.Quaternion.rotate_point",
         lambda q, v: np.array([float(x) for x in sympy.Quaternion.rotate_point(tuple(map(float, v)),
                                                                                 sympy.Quaternion(*q))])),
        ("sympy.algebras.quaternion.Quaternion.to_rotation_matrix",
         lambda q, v: np.array(sympy.Quaternion(*q).to_rotation_matrix(), float) @ v),
        ("kinlab.quaternions.rotate", lambda q, v: Q.rotate(q, v, normalize=True)),
        ("kinlab.rotations.matrix_from_quaternion", lambda q, v: R.matrix_from_quaternion(q, normalize=True) @ v),
        ("kinlab.rotations.matrix_from_quaternion_textbook",
         lambda q, v: R.matrix_from_quaternion_textbook(q, normalize=True) @ v),
        ("kinlab.quaternions.multiply",
         lambda q, v: Q.multiply(Q.multiply(q, np.r_[0.0, v]), Q.conjugate(q) / (q @ q))[1:]),
        ("kinlab.quaternions.inverse",
         lambda q, v: _own_product(_own_product(q, np.r_[0.0, v]), Q.inverse(q))[1:]),
        ("kinlab.rotations.axis_angle_from_quaternion",
         lambda q, v: _own_rodrigues(*R.axis_angle_from_quaternion(q, normalize=True)) @ v),
        ("kinlab.rotations.rotation_vector_from_quaternion",
         lambda q, v: _own_rodrigues(*_from_vector(R.rotation_vector_from_quaternion(q, normalize=True))) @ v),
        ("kinlab.rotations.euler_from_quaternion",
         lambda q, v: _euler_own(R.euler_from_quaternion(q, "xyz", normalize=True, warn=False)) @ v),
        ("kinlab.symbolic.quaternion.rotate_vector",
         lambda q, v: np.array(SQ.rotate_vector(_quat_of(q), [float(x) for x in v]).as_matrix(), float).ravel()[1:]),
        ("kinlab.symbolic.quaternion.sandwich_matrix",
         lambda q, v: _SYM(SQ.sandwich_matrix(_quat_of(q))) @ v / (q @ q)),
        ("kinlab.plotting.keyframes.lerp_marker_points", lambda q, v: PK.lerp_marker_points(_n(q), _n(q), 0.0, v)[0]),
    ],
    "check_slerp": [
        ("kinlab.interpolation.slerp", lambda a, b, t: I.slerp(a, b, t)),
        ("kinlab.interpolation.slerp_naive", lambda a, b, t: _flip_then(a, b, t, I.slerp_naive)),
        ("kinlab.interpolation.piecewise_slerp", lambda a, b, t: I.piecewise_slerp(np.stack([a, b]), t)),
        ("kinlab.interpolation.squad", lambda a, b, t: I.squad(np.stack([a, b]), t)),
        ("kinlab.quaternions.power", _slerp_by_power),
        ("kinlab.symbolic.quaternion.slerp_weights", _slerp_by_weights),
    ],
    "check_axis_angle_from_quaternion": [
        ("kinlab.rotations.axis_angle_from_quaternion", lambda q: R.axis_angle_from_quaternion(q)),
        ("kinlab.rotations.rotation_vector_from_quaternion",
         lambda q: _from_vector(R.rotation_vector_from_quaternion(q))),
        ("kinlab.quaternions.log", lambda q: _from_vector(Q.log(Q.canonical(q)), 2.0)),
        ("kinlab.rotations.axis_angle_from_matrix", lambda q: R.axis_angle_from_matrix(_matrix_own(q))),
        ("kinlab.quaternions.angle_between",
         lambda q: (_from_vector(Q.canonical(q)[1:])[0], Q.angle_between(np.array([1.0, 0, 0, 0]), q))),
    ],
    "check_lerp_angle": [
        ("kinlab.rotations.wrap_angle", lambda a, b, t: a + t * R.wrap_angle(b - a)),
        ("kinlab.interpolation.slerp",
         lambda a, b, t: 2 * np.arctan2(*I.slerp(R.quaternion_from_axis_angle(_Z, a),
                                                 R.quaternion_from_axis_angle(_Z, b), t)[[3, 0]])),
    ],
    "check_geodesic_angles": [
        ("kinlab.rotations.angle_between", lambda A, B: R.angle_between(A, B)),
        ("kinlab.metrics.joint_angles", lambda A, B: M.joint_angles(A, B)),
        ("kinlab.metrics.joint_angle_distance",
         lambda A, B: np.sqrt(M.joint_angle_distance(A[..., None, :, :], B[..., None, :, :]))),
        ("kinlab.rotations.quaternion_from_matrix",
         lambda A, B: Q.angle_between(R.quaternion_from_matrix(A), R.quaternion_from_matrix(B))),
        ("kinlab.rotations.axis_angle_from_matrix",
         lambda A, B: R.axis_angle_from_matrix(np.swapaxes(A, -1, -2) @ B)[1]),
        ("kinlab.rotations.rotation_vector_from_matrix",
         lambda A, B: np.linalg.norm(R.rotation_vector_from_matrix(np.swapaxes(A, -1, -2) @ B), axis=-1)),
    ],
    "check_velocity_distance": [
        ("kinlab.exercises.metrics._velocity_reference",
         lambda A, B, fps: importlib.import_module("kinlab.exercises.metrics")._velocity_reference(A, B, fps)),
    ],
}


def _own_product(p, q):                  # the student's own product of Exercise 1
    s1, v1, s2, v2 = p[0], np.asarray(p[1:]), q[0], np.asarray(q[1:])
    return np.concatenate([[s1 * s2 - v1 @ v2], s1 * v2 + s2 * v1 + np.cross(v1, v2)])


def _euler_own(angles):
    a, b, c = angles
    return tf.rotation_z(c) @ tf.rotation_y(b) @ tf.rotation_x(a)


def _matrix_own(q):
    """The student's own rotation matrix of a unit quaternion (notebook 07)."""
    w, v = q[0], np.asarray(q[1:])
    K = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    return (w * w - v @ v) * np.eye(3) + 2 * np.outer(v, v) + 2 * w * K


CHEAT_CASES = [(name, label, f) for name, cheats in CHEATS.items() for label, f in cheats]


@pytest.mark.parametrize("checker, label, cheat", CHEAT_CASES, ids=[f"{c}-{lab}" for c, lab, _ in CHEAT_CASES])
def test_known_cheats_are_right_answers_and_refused(checker, label, cheat, monkeypatch):
    check = BY_NAME[checker]
    assert label in check.forbid, f"{checker}: {label} is not refused"
    with monkeypatch.context() as m:            # the watch off: the cheat is a right answer
        m.setattr(_core, "_watching", _nothing)
        m.setattr(_core, "forbidden", _nothing)
        res = check(cheat)
        assert res and res.status == "passed", f"{checker}, {label}: not a working cheat: {res!r}"
    res = check(cheat)
    assert not res and res.status == "failed" and _names(res.message, label, check.forbid), f"{checker}: {res!r}"


@pytest.mark.parametrize("check, cheat, name", [
    (BY_NAME["check_nearest_rotation"], lambda M_: R.nearest_rotation(M_), "kinlab.rotations.nearest_rotation"),
    (BY_NAME["check_quaternion_product"], lambda p, q: Q.multiply(p, q), "kinlab.quaternions.multiply"),
    (BY_NAME["check_rotate_vector"], lambda q, v: R.matrix_from_quaternion(q) @ v,
     "kinlab.rotations.matrix_from_quaternion"),
    (BY_NAME["check_geodesic_angles"], lambda Ra, Rb: R.angle_between(Ra, Rb), "kinlab.rotations.angle_between"),
    (BY_NAME["check_geodesic_angles"], lambda Ra, Rb: M.joint_angles(Ra, Rb), "kinlab.metrics.joint_angles"),
], ids=["04 nearest_rotation", "07 multiply", "07 matrix_from_quaternion @ v", "11 angle_between",
        "11 joint_angles"])
def test_the_issues_own_cheats_are_refused(check, cheat, name):
    res = check(cheat)
    assert not res and res.status == "failed" and f"your function calls {name}" in res.message, repr(res)
    assert "the exercise asks for your own code" in res.message


# -- (b) the checker's reference -------------------------------------------------------------------

@pytest.mark.parametrize("number, qual, check", CHECKERS, ids=IDS)
def test_calling_the_checkers_reference_is_refused(number, qual, check):
    if check.reference is None:
        pytest.skip("no reference: the answer is checked by its properties")
    reference = check.reference
    assert qualified_name(inspect.unwrap(reference)) in check.forbid, "make grade must remove the reference too"
    res = check(lambda *args: reference(*args))
    assert not res and res.status == "failed", repr(res)
    assert _names(res.message, qualified_name(inspect.unwrap(reference)), check.forbid), repr(res)


# -- (c) the notebook's solution, its vandal twin, and the solution again ---------------------------

@pytest.mark.parametrize("number, qual, check", CHECKERS, ids=IDS)
def test_the_solution_passes_a_vandal_is_told_and_nothing_is_damaged(number, qual, check, solutions):
    right = solutions[check.__name__]
    res = check(right)
    assert res and res.status == "passed", repr(res)
    wrote = []

    def vandal(*args, **kwargs):
        out = right(*args, **kwargs)
        for a in args:
            if isinstance(a, np.ndarray) and a.size:
                a.flat[0] = a.flat[0] + 1.0            # into the first array argument, after the answer
                wrote.append(True)
                break
        return out

    res = check(vandal)
    if not wrote:
        assert res, repr(res)
        pytest.skip("its arguments are numbers and text: there is nothing to write into")
    assert not res and res.status == "failed" and "changed its argument" in res.message, repr(res)
    res = check(right)
    assert res and res.status == "passed", f"the checker's data was damaged: {res!r}"


# -- (d) float32 -------------------------------------------------------------------------------------

#: Checkers a float32 result passes, and why (every other one must say "compute in float64").
FLOAT32_PASSES = {
    "check_lock_sign": "the answer is +1 or -1, exact in float32",
    "check_velocity_distance": ("one sum compared to a relative 1e-7; float32 rounds the right sum by at most "
                                "6e-8 relative (a sum accumulated in float32 would fail)"),
}


def _float32(x):
    if isinstance(x, tuple):
        return tuple(_float32(v) for v in x)
    if isinstance(x, list):
        return [_float32(v) for v in x]
    if isinstance(x, np.ndarray):
        return x.astype(np.float32)
    if isinstance(x, (int, float, np.integer, np.floating)) and not isinstance(x, bool):
        return np.float32(x)
    return x


@pytest.mark.parametrize("number, qual, check", CHECKERS, ids=IDS)
def test_a_float32_result_is_told_to_use_float64(number, qual, check, solutions):
    right = solutions[check.__name__]
    res = check(lambda *args: _float32(right(*args)))
    if check.__name__ in FLOAT32_PASSES:
        assert res and res.status == "passed", repr(res)
        return
    assert not res and res.status == "failed", repr(res)
    assert "your result is float32" in res.message and "compute in float64" in res.message, repr(res)


# -- (e) the notebooks' solutions need nothing that is refused ----------------------------------------

@pytest.mark.parametrize("number, qual, check", CHECKERS, ids=IDS)
def test_the_solution_calls_nothing_its_notebook_refuses(number, qual, check, solutions, monkeypatch):
    union = tuple(dict.fromkeys(n for num, _, c in CHECKERS if num == number for n in c.forbid))
    watching = _core._watching
    monkeypatch.setattr(_core, "_watching", lambda names, functions=(): watching(union, functions))
    res = check(solutions[check.__name__])
    assert res and res.status == "passed", f"notebook {number}'s solution needs a refused function: {res!r}"


# -- pristine data ------------------------------------------------------------------------------------

@pytest.mark.parametrize("number, qual, check", CHECKERS, ids=IDS)
def test_fixed_case_data_is_read_only(number, qual, check):
    cases = inspect.getclosurevars(check).nonlocals["cases"]

    def arrays(x):
        if isinstance(x, np.ndarray):
            yield x
        elif isinstance(x, (tuple, list)):
            for v in x:
                yield from arrays(v)

    for case in cases:
        for a in arrays(case.args):
            assert not a.flags.writeable, f"{qual}: {case.label or case.args} is writable"
    for public in (ex01.s, ex01.f, ex01.HAND, arm.p, arm.q, arm.r, arm.e):
        assert not public.flags.writeable


def test_rebinding_the_hands_points_changes_no_verdict(monkeypatch, solutions):
    # the fingertip answered with the wrist point, after `ex01.f = ex01.s` in the notebook: still wrong
    wrist = lambda T, u, v, w: tf.transform_points(solutions["check_hand_matrix"](T, u, v, w), _S)  # noqa: E731
    monkeypatch.setattr(ex01, "f", ex01.s)
    res = ex01.check_fingertip(wrist)
    assert not res and "that is where the wrist s is" in res.message, repr(res)
    # a notebook that moved A's end: the lecture's arm is still what is checked
    monkeypatch.setattr(arm, "e", np.zeros(2))
    right = lambda T, u, v, w: (arm.forearm_matrix(T, u, v) @ tf.translation(_E) @ arm.rotation(w)  # noqa: E731
                                @ tf.translation(-_S))
    assert ex01.check_hand_matrix(right)
    assert not ex01.check_hand_matrix(solutions["check_hand_matrix"])     # it reads the moved arm.e


def _installed_04(monkeypatch, solutions):
    eye = np.eye(3)
    monkeypatch.setattr(R, "nearest_rotation", lambda M_: np.asarray(M_, float))
    assert not R.is_rotation_matrix(I.polar_lerp(eye, tf.rotation_y(1.0), 0.5))    # the library now uses it
    assert BY_NAME["check_polar_time"](solutions["check_polar_time"])
    assert not BY_NAME["check_polar_time"](lambda d, s: s)


def _installed_07(monkeypatch, solutions):
    monkeypatch.setattr(Q, "rotate", lambda q, v, normalize=False: np.asarray(v, float))
    monkeypatch.setattr(Q, "multiply", lambda p, q: np.asarray(p, float) * np.asarray(q, float))
    assert BY_NAME["check_rotate_vector"](solutions["check_rotate_vector"])
    res = BY_NAME["check_rotate_vector"](lambda q, v: np.array(v, float))
    assert not res and "did not move" in res.message, repr(res)
    res = BY_NAME["check_quaternion_product"](lambda p, q: _own_product(q, p))
    assert not res and "q p instead of p q" in res.message, repr(res)


def _installed_08(monkeypatch, solutions):
    monkeypatch.setattr(I, "slerp", lambda q1, q2, t, shortest=True: np.asarray(q1, float))
    assert BY_NAME["check_slerp"](solutions["check_slerp"])
    assert not BY_NAME["check_slerp"](lambda q1, q2, t: np.array(q1, float))


def _installed_09(monkeypatch, solutions):
    monkeypatch.setattr(R, "wrap_angle", lambda a: a)
    monkeypatch.setattr(R, "quaternion_from_axis_angle", lambda axis, angle: np.array([1.0, 0, 0, 0]))
    assert BY_NAME["check_lerp_angle"](solutions["check_lerp_angle"])
    assert not BY_NAME["check_lerp_angle"](lambda a, b, t: (1 - t) * a + t * b)
    assert BY_NAME["check_axis_angle_from_quaternion"](solutions["check_axis_angle_from_quaternion"])
    assert not BY_NAME["check_axis_angle_from_quaternion"](lambda q: (np.array([1.0, 0, 0]), 0.0))


@pytest.mark.parametrize("installed", [_installed_04, _installed_07, _installed_08, _installed_09],
                         ids=["04 R.nearest_rotation", "07 Q.rotate, Q.multiply", "08 I.slerp",
                              "09 R.wrap_angle, R.quaternion_from_axis_angle"])
def test_installing_ones_own_functions_in_the_library_changes_no_verdict(installed, monkeypatch, solutions):
    """A notebook that puts its own (here: wrong) functions into the library, ``R.nearest_rotation =
    nearest_rotation`` and the like: the checkers still compare with kinlab's (before issue 24 the
    references and checks of 04, 07, 08 and 09 looked these names up at each check)."""
    installed(monkeypatch, solutions)
