"""Checkers for notebook 09: a conversion with its edge cases, and interpolating an angle.

* :func:`check_axis_angle_from_quaternion`: ``f(q) -> (axis, angle)`` with a unit axis
  and the angle in ``[0, pi]``; at angle 0 any unit axis is right. Checked by rebuilding
  the rotation from the answer.
* :func:`check_lerp_angle`: ``f(a, b, t)`` interpolates one angle (a heading) the short
  way round; answers equal modulo 2 pi are right.

Both refuse the functions that read an axis or an angle off a rotation, the angle wrap and
slerp (:data:`kinlab.exercises._forbid.NOTEBOOK_09`). The checks use library functions bound
here at import, so a notebook that installs its own (``R.wrap_angle = ...``) does not change
what is checked.
"""

from __future__ import annotations

import numpy as np

from ..rotations import axis_angle_from_quaternion, quaternion_from_axis_angle, random_quaternion, wrap_angle
from ._core import Case, compare_angles, make_checker
from ._forbid import NOTEBOOK_09, own
from ._numeric import read_only

__all__ = ["check_axis_angle_from_quaternion", "check_lerp_angle"]

_FORBID = NOTEBOOK_09 + own(__name__, "_the_quaternion", "_lerp_angle_ref")

_ATOL = 1e-12


def _parse(got):
    """(axis, angle) as floats, or a reason why not."""
    if not isinstance(got, (tuple, list)) or len(got) != 2:
        return None, f"return a pair (axis, angle), got {type(got).__name__}"
    try:
        axis = np.asarray(got[0], float)
        angle = float(got[1])
    except (TypeError, ValueError):
        return None, "axis must be 3 numbers and angle one number"
    if axis.shape != (3,):
        return None, f"axis must have shape (3,), got {axis.shape}"
    return (axis, angle), None


def _compare_axis_angle(expected_q, got):
    parsed, why = _parse(got)
    if why:
        return why
    axis, angle = parsed
    if not (np.all(np.isfinite(axis)) and np.isfinite(angle)):
        return "the result contains NaN or infinity"
    if abs(np.linalg.norm(axis) - 1.0) > 1e-9:
        return f"the axis must be a unit vector; |axis| = {np.linalg.norm(axis):.6g}"
    if not (-1e-12 <= angle <= np.pi + 1e-12):
        return f"the angle must be in [0, pi]; got {angle:.6g} rad"
    q = quaternion_from_axis_angle(axis, angle)
    e = np.asarray(expected_q, float)
    err = min(np.abs(q - e).max(), np.abs(q + e).max())
    if err <= _ATOL:
        return None
    ax_e, an_e = axis_angle_from_quaternion(e)
    return (f"expected a rotation of {an_e:.12g} rad about {np.round(ax_e, 6).tolist()},\n"
            f"     got {angle:.12g} rad about {np.round(axis, 6).tolist()}"
            f" (rebuilt quaternion off by {err:.3g})")


def _axis_angle_hints(case, expected, got):
    q = np.asarray(case.args[0], float)
    parsed, why = _parse(got)
    if why:
        return None
    axis, angle = parsed
    if not (np.all(np.isfinite(axis)) and np.isfinite(angle)):
        if np.allclose(q[1:], 0):
            return "at angle 0 the axis is undefined (0/0): return any unit axis, e.g. (1, 0, 0)."
        return None
    if angle > np.pi + 1e-12:
        return ("angle > pi: the quaternion has s < 0. q and -q are the same rotation; flip to s >= 0"
                " first, then the angle 2 atan2(|v|, s) lies in [0, pi].")
    if abs(np.linalg.norm(axis) - 1.0) > 1e-9:
        return "normalise the axis: divide the vector part by its length |v| = sin(angle / 2)."
    ang_true = 2 * np.arctan2(np.linalg.norm(q[1:]), abs(q[0]))
    if ang_true < 1e-6 and abs(angle - ang_true) > 1e-3 * ang_true:
        return ("for tiny angles 2 acos(s) loses all accuracy (s rounds to 1); use"
                " 2 atan2(|v|, s), which is accurate at every angle.")
    return None


def _random_axis_angle(rng):
    return [Case(q, label="random") for q in random_quaternion(6, rng) * rng.choice([-1.0, 1.0], (6, 1))]


def _the_quaternion(q):
    """The reference "answer" is the rotation itself (compared by rebuilding it): a copy of ``q``."""
    return np.array(q, dtype=float)


check_axis_angle_from_quaternion = make_checker(
    _the_quaternion,
    cases=read_only([
        Case(quaternion_from_axis_angle([0, 0, 1.0], np.pi / 3), label="60 deg about z"),
        Case(np.array([1.0, 0, 0, 0]), label="identity: angle 0, any unit axis"),
        Case(quaternion_from_axis_angle([0, 0, 1.0], np.radians(300)), label="s < 0 (300 deg about z)"),
        Case(np.array([0.0, 0.0, 0.6, 0.8]), label="half turn: s = 0"),
        Case(quaternion_from_axis_angle([1.0, -2.0, 2.0], 1e-8), label="tiny angle, 1e-8 rad"),
    ]),
    random_cases=_random_axis_angle,
    name="axis_angle_from_quaternion",
    arg_names=("q",),
    compare=_compare_axis_angle,
    hint="angle = 2 atan2(|v|, s) after making s >= 0; axis = v / |v| (any unit axis when v = 0).",
    hints=_axis_angle_hints,
    forbid=_FORBID,
    doc="""Check ``axis_angle_from_quaternion(q)`` -> (unit axis (3,), angle in [0, pi]) for a unit quaternion q.

    Parameters
    ----------
    student : callable
        Your ``axis_angle_from_quaternion(q)``: ``q`` a unit quaternion, ndarray, shape
        (4,), ``[s, x, y, z]`` (``s`` may be negative). It must return ``(axis, angle)``:
        a unit axis, shape (3,) (any unit axis at angle 0), and the angle in [0, pi],
        radians; checked by rebuilding the rotation.
        :func:`kinlab.rotations.axis_angle_from_quaternion` and the other functions that read
        an axis or an angle off a rotation are refused.
    """,
)


def _lerp_angle_ref(a, b, t):
    return a + t * wrap_angle(b - a)


def _lerp_angle_hints(case, expected, got):
    a, b, t = case.args
    try:
        g = np.asarray(got, dtype=float)
    except (TypeError, ValueError):
        return None
    if g.size != 1:
        return None
    if compare_angles((1 - t) * a + t * b, float(g.reshape(()))) is None:
        return ("you lerped the raw numbers. Angles wrap: from 170 deg to -170 deg is 20 deg through"
                " 180, not 340 deg through 0. Wrap the difference b - a to (-pi, pi] first.")
    return None


def _random_lerp_angle(rng):
    out = []
    for _ in range(6):
        a, b = rng.uniform(-3 * np.pi, 3 * np.pi, 2)
        out.append(Case(float(a), float(b), float(rng.random()), label="random"))
    return out


_d = np.radians
check_lerp_angle = make_checker(
    _lerp_angle_ref,
    cases=[
        Case(_d(10.0), _d(50.0), 0.5, label="10 deg to 50 deg"),
        Case(_d(170.0), _d(-170.0), 0.5, label="170 deg to -170 deg, across 180"),
        Case(_d(-170.0), _d(170.0), 0.25, label="-170 deg to 170 deg"),
        Case(_d(350.0), _d(10.0), 0.5, label="350 deg to 10 deg"),
        Case(_d(30.0), _d(30.0), 0.8, label="equal angles"),
        Case(_d(100.0), _d(-120.0), 0.0, label="t = 0"),
        Case(_d(100.0), _d(-120.0), 1.0, label="t = 1"),
    ],
    random_cases=_random_lerp_angle,
    name="lerp_angle",
    arg_names=("a", "b", "t"),
    compare=compare_angles,
    hint="a + t * wrap(b - a), with wrap taking the difference to (-pi, pi].",
    hints=_lerp_angle_hints,
    forbid=_FORBID,
    doc="""Check ``lerp_angle(a, b, t)`` -> the angle t of the way from a to b the short way round (radians).

    Parameters
    ----------
    student : callable
        Your ``lerp_angle(a, b, t)``: angles ``a``, ``b`` (floats, radians) and ``t`` in
        [0, 1]. It must return one angle, radians; answers equal modulo 2 pi pass.
        :func:`kinlab.rotations.wrap_angle` and slerp are refused.
    """,
)
