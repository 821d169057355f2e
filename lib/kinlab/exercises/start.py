"""Checkers for notebook 00 (the worked exercise and the warm-up).

Both refuse every kinlab function that builds a rotation or turns a point
(:data:`kinlab.exercises._forbid.NOTEBOOK_00`): the answers are a few lines of NumPy.
"""

from __future__ import annotations

import numpy as np

from ..transforms import rotation_2d, rotation_z
from ._core import Case, close, make_checker
from ._forbid import NOTEBOOK_00, own
from ._numeric import numbers, read_only

__all__ = ["check_rotation_z_degrees", "check_rotate_point_2d"]

_FORBID = NOTEBOOK_00 + own(__name__, "_ref_rotation_z_degrees", "_ref_rotate_point_2d")


def _ref_rotation_z_degrees(angle_deg):
    return rotation_z(np.deg2rad(angle_deg))


def _transposed(case, expected, got):
    if numbers(got) is None:          # not numbers: the checker has said so; no hint needed
        return None
    if close(got, np.asarray(expected).T) and not close(got, expected):
        return "your matrix is the transpose of R_z: that rotates the other way (-angle)"
    if close(got, rotation_z(case.args[0])):
        return "the angle is in degrees: convert with np.deg2rad before calling cos and sin"
    return None


check_rotation_z_degrees = make_checker(
    _ref_rotation_z_degrees,
    cases=[Case(0.0, label="no turn"), Case(90.0, label="quarter turn"), Case(180.0, label="half turn"),
           Case(-30.0, label="negative angle")],
    forbid=_FORBID,
    random_cases=lambda rng: [Case(float(a)) for a in rng.uniform(-360, 360, 6)],
    name="rotation_z_degrees",
    arg_names=["angle_deg"],
    hint="R_z(a) = [[cos a, -sin a, 0], [sin a, cos a, 0], [0, 0, 1]] with a in radians",
    hints=_transposed,
    doc="""Check ``rotation_z_degrees(angle_deg)``: the 3x3 rotation about z by an angle in degrees.

    Parameters
    ----------
    student : callable
        Your ``rotation_z_degrees(angle_deg)``: ``angle_deg`` a float, degrees. It must
        return :math:`R_z`, shape (3, 3), for column vectors (counter-clockwise seen from +z),
        with NumPy only: kinlab's rotations are refused.
    """,
)


def _ref_rotate_point_2d(point, angle):
    return rotation_2d(angle) @ np.asarray(point, dtype=float)


def _rotate_hints(case, expected, got):
    p, a = case.args
    if numbers(got) is None:
        return None
    if close(got, rotation_2d(-a) @ np.asarray(p, float)):
        return "you turned clockwise: counter-clockwise is x' = x cos a - y sin a, y' = x sin a + y cos a"
    if close(got, rotation_2d(np.rad2deg(a)) @ np.asarray(p, float)):
        return "the angle is already in radians: do not convert it"
    return None


check_rotate_point_2d = make_checker(
    _ref_rotate_point_2d,
    cases=read_only([Case(np.array([1.0, 0.0]), np.pi / 2, label="x axis, quarter turn"),
                     Case(np.array([0.0, 2.0]), np.pi, label="half turn"),
                     Case(np.array([3.0, -1.0]), 0.0, label="no turn")]),
    forbid=_FORBID,
    random_cases=lambda rng: [Case(rng.normal(size=2), float(rng.uniform(-np.pi, np.pi))) for _ in range(6)],
    name="rotate_point_2d",
    arg_names=["point", "angle"],
    hint="rotate counter-clockwise by `angle` radians about the origin; return a length-2 array",
    hints=_rotate_hints,
    doc="""Check ``rotate_point_2d(point, angle)``: a 2-D point turned counter-clockwise about the origin.

    Parameters
    ----------
    student : callable
        Your ``rotate_point_2d(point, angle)``: ``point`` an ndarray, shape (2,),
        ``angle`` a float, radians. It must return the turned point, shape (2,), with
        NumPy only: kinlab's rotations are refused.
    """,
)
