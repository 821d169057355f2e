"""Checkers for notebook 10 (washing out yaw).

* :func:`check_heading_of` - ``heading_of(M) -> psi``: the heading (yaw about +y) of one
  root rotation matrix, by the Y-first Euler decomposition ``M = R_y(psi) R_x R_z``.
* :func:`check_heading_deltas` - ``heading_deltas(yaw, xz) -> (dyaw, dlocal)``: wrapped
  per-frame heading changes ``(F-1,)`` and floor steps ``(F-1, 2)`` in the previous
  frame's heading frame.
* :func:`check_reanimate_step` - ``reanimate_step(yaw_prev, xz_prev, dyaw, dlocal) ->
  (yaw, xz)``: one step of the re-animation recurrences.

Conventions as in :mod:`kinlab.heading`: radians, y up, ``R_y(psi)`` acts on ``(x, z)``
as ``(x cos psi + z sin psi, -x sin psi + z cos psi)``.
"""

from __future__ import annotations

import numpy as np

from .. import heading as _H
from ..rotations import matrix_from_euler, random_matrices
from ..transforms import rotation_x, rotation_y, rotation_z
from ._core import Case, close, compare_allclose, compare_angles, make_checker

__all__ = ["check_heading_of", "check_heading_deltas", "check_reanimate_step"]


# -- 1. the heading of a root matrix --------------------------------------------------------

def _heading_reference(M):
    return float(_H.yaw_of(M, "euler"))


def _heading_hints(case, expected, got):
    (M,) = case.args
    M = np.asarray(M)
    if close(got, np.arcsin(np.clip(-M[2, 0], -1, 1)), angles=True):
        return ("that is the AMC ry: the middle angle of R_z R_y R_x, not the heading. Decompose with yaw "
                "first, M = R_y(psi) R_x(theta) R_z(phi): psi = atan2(M[0, 2], M[2, 2])")
    if close(got, np.arctan(M[0, 2] / M[2, 2]), angles=True):
        return "np.arctan(a / b) only returns -90..90 deg: use np.arctan2(a, b), which knows the quadrant"
    if close(got, np.arctan2(M[2, 2], M[0, 2]), angles=True):
        return "the arguments of np.arctan2 are swapped: atan2(sin-like, cos-like) = atan2(M[0, 2], M[2, 2])"
    if close(got, np.rad2deg(expected), 1e-6, angles=True):
        return "return radians, not degrees"
    if close(got, -expected, angles=True):
        return "the sign is flipped: the body's forward axis is M[:, 2], and R_y(psi) takes +z to (sin psi, 0, cos psi)"
    return None


def _heading_random(rng):
    out = []
    for _ in range(12):
        yaw, pitch, roll = rng.uniform(-np.pi, np.pi), rng.uniform(-1.3, 1.3), rng.uniform(-1.3, 1.3)
        out.append(Case(rotation_y(yaw) @ rotation_x(pitch) @ rotation_z(roll)))
    out += [Case(M) for M in random_matrices(6, rng)]
    return out


check_heading_of = make_checker(
    _heading_reference,
    cases=[Case(rotation_y(np.deg2rad(150.0)), label="a pure 150 deg turn, stored in AMC as (180, 30, 180)"),
           Case(matrix_from_euler([180.0, 30.0, 180.0], "xyz", degrees=True),
                label="the AMC numbers (rx, ry, rz) = (180, 30, 180): M = Rz Ry Rx"),
           Case(rotation_y(np.deg2rad(40)) @ rotation_x(np.deg2rad(20)) @ rotation_z(np.deg2rad(10)),
                label="yaw 40, pitch 20, roll 10 deg"),
           Case(rotation_y(np.deg2rad(-120.0)), label="facing back and to the right")],
    random_cases=_heading_random,
    name="heading_of",
    arg_names=["M"],
    compare=lambda e, g: compare_angles(e, g, atol=1e-9),
    hint="psi is the direction of the body's forward axis M[:, 2] on the floor: atan2(M[0, 2], M[2, 2])",
    hints=_heading_hints,
    doc="Check heading_of(M) -> the heading in radians of a 3x3 root rotation (Y-first Euler).",
)


# -- 2. the deltas ----------------------------------------------------------------------------

def _deltas_reference(yaw, xz):
    return _H.heading_deltas(yaw, xz)


def _compare_pair(expected, got, what=("first", "second"), angles=(True, False)):
    if not isinstance(got, (tuple, list)) or len(got) != 2:
        return f"expected a pair ({what[0]}, {what[1]}), got {type(got).__name__}"
    for e, g, name, is_angle in zip(expected, got, what, angles):
        cmp = compare_angles if is_angle else compare_allclose
        msg = cmp(e, g, atol=1e-9)
        if msg is not None:
            return f"{name}: {msg}"
    return None


def _deltas_hints(case, expected, got):
    yaw, xz = (np.asarray(a, dtype=float) for a in case.args)
    if not isinstance(got, (tuple, list)) or len(got) != 2:
        return "return two arrays: (dyaw of shape (F-1,), dlocal of shape (F-1, 2))"
    dy, dl = got
    if close(dy, np.diff(yaw)) and not close(np.diff(yaw), expected[0]):
        return ("the heading deltas are not wrapped: a step from 179 to -179 deg is +2 deg, not -358; "
                "use np.arctan2(np.sin(d), np.cos(d))")
    step = np.diff(xz, axis=0)
    if close(dl, step):
        return "those are world-frame steps: rotate each by R_y(-yaw[k-1]) into the previous frame's heading frame"
    if close(dl, _H.rotate_xz(-yaw[1:], step)):
        return "use the heading of the previous frame, yaw[k-1], not of the current one"
    if close(dl, _H.rotate_xz(yaw[:-1], step)):
        return "rotated the wrong way: into the heading frame is R_y(-yaw[k-1]), i.e. undo the heading"
    if close(dl, _H.rotate_xz(-yaw[:-1], step)[:, ::-1]):
        return "the columns are swapped: keep the order (x, z)"
    return None


def _walk_case(rng, F, wraps):
    yaw = np.cumsum(rng.normal(0, 0.4 if wraps else 0.05, F)) + rng.uniform(-np.pi, np.pi)
    yaw = _H.wrap(yaw)
    xz = np.cumsum(rng.normal(0, 1.0, (F, 2)), axis=0)
    return Case(yaw, xz)


check_heading_deltas = make_checker(
    _deltas_reference,
    cases=[Case(np.deg2rad([170.0, 179.0, -179.0, -170.0]),
                np.array([[0.0, 0.0], [0.1, 1.0], [0.3, 2.0], [0.6, 2.9]]), label="the heading crosses 180 deg"),
           Case(np.full(4, np.pi / 2), np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [3.0, 0.0]]),
                label="facing +x and walking along +x: every step is straight ahead, (0, 1)"),
           Case(np.deg2rad([0.0, 90.0, 180.0]), np.array([[0.0, 0.0], [0.0, 1.0], [1.0, 1.0]]),
                label="turning left 90 deg per frame")],
    random_cases=lambda rng: [_walk_case(rng, int(rng.integers(5, 40)), bool(k % 2)) for k in range(8)],
    name="heading_deltas",
    arg_names=["yaw", "xz"],
    compare=lambda e, g: _compare_pair(e, g, ("dyaw", "dlocal"), angles=(False, False)),   # wrapping matters
    hint="dyaw[k-1] = wrap(yaw[k] - yaw[k-1]); dlocal[k-1] = R_y(-yaw[k-1]) (xz[k] - xz[k-1])",
    hints=_deltas_hints,
    doc="Check heading_deltas(yaw (F,), xz (F, 2)) -> (dyaw (F-1,), dlocal (F-1, 2)).",
)


# -- 3. one re-animation step ------------------------------------------------------------------

def _step_reference(yaw_prev, xz_prev, dyaw, dlocal):
    return float(yaw_prev + dyaw), np.asarray(xz_prev, dtype=float) + _H.rotate_xz(yaw_prev, dlocal)


def _step_hints(case, expected, got):
    yp, xp, dy, dl = case.args
    if not isinstance(got, (tuple, list)) or len(got) != 2:
        return "return a pair (yaw, xz)"
    _, g = got
    xp = np.asarray(xp, dtype=float)
    if close(g, xp + _H.rotate_xz(yp + dy, dl)):
        return "rotate the step by the heading of the previous frame (yaw_prev), as it was measured in that frame"
    if close(g, xp + _H.rotate_xz(-yp, dl)):
        return "rotated the wrong way: out of the heading frame is R_y(+yaw_prev)"
    if close(g, xp + np.asarray(dl)):
        return "the step is in the heading frame: rotate it by R_y(yaw_prev) before adding it"
    return None


check_reanimate_step = make_checker(
    _step_reference,
    cases=[Case(0.0, np.array([0.0, 0.0]), 0.1, np.array([0.0, 1.0]), label="facing +z, one step ahead"),
           Case(np.pi / 2, np.array([2.0, 3.0]), 0.0, np.array([0.0, 1.0]), label="facing +x: ahead is +x"),
           Case(np.pi / 2, np.array([2.0, 3.0]), 0.3, np.array([0.5, 0.0]), label="facing +x, a step to the left"),
           Case(3.0, np.array([-1.0, 4.0]), 0.4, np.array([0.2, 0.9]), label="across 180 deg")],
    random_cases=lambda rng: [Case(float(rng.uniform(-10, 10)), rng.normal(size=2) * 10, float(rng.normal(0, 0.2)),
                                   rng.normal(size=2)) for _ in range(10)],
    name="reanimate_step",
    arg_names=["yaw_prev", "xz_prev", "dyaw", "dlocal"],
    compare=lambda e, g: _compare_pair(e, g, ("yaw", "xz")),
    hint="yaw = yaw_prev + dyaw; xz = xz_prev + R_y(yaw_prev) dlocal, "
         "with R_y(psi)(x, z) = (x cos psi + z sin psi, -x sin psi + z cos psi)",
    hints=_step_hints,
    doc="Check reanimate_step(yaw_prev, xz_prev, dyaw, dlocal) -> (yaw, xz).",
)
