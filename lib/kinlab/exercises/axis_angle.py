"""Checkers for notebook 06 (axis-angle).

* :func:`check_rodrigues` -- the matrix of a rotation about any (not necessarily unit) axis
* :func:`check_compose_axis_angle` -- axis and angle of "rotation 1, then rotation 2"

Both refuse every kinlab function that builds a rotation matrix, turns a vector, or reads the
axis or the angle off a rotation (:data:`kinlab.exercises._forbid.NOTEBOOK_06`): Rodrigues'
formula and reading the product are the exercises.
"""

from __future__ import annotations

import numpy as np

from ..rotations import axis_angle_from_matrix, matrix_from_axis_angle
from ._core import Case, compare_allclose, make_checker
from ._forbid import NOTEBOOK_06, own
from ._numeric import read_only

__all__ = ["check_rodrigues", "check_compose_axis_angle"]

_FORBID = NOTEBOOK_06 + own(__name__, "_rodrigues_reference", "_compose_reference", "_as_rotation")


def _skew(n):
    return np.array([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]], dtype=float)


def _rodrigues_reference(axis, angle):
    return matrix_from_axis_angle(axis, angle)


def _rodrigues_hints(case, expected, got):
    axis, angle = np.asarray(case.args[0], dtype=float), float(case.args[1])
    try:
        g = np.asarray(got, dtype=float)
        if g.shape != (3, 3):
            return None
    except (TypeError, ValueError):
        return None
    K = _skew(axis)
    raw = np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K
    if np.allclose(g, raw, atol=1e-9) and not np.isclose(np.linalg.norm(axis), 1):
        return ("normalise the axis first: the formula needs a unit vector n (this axis has length %.3g)"
                % np.linalg.norm(axis))
    if np.allclose(g, expected.T, atol=1e-9):
        return "that is the inverse rotation (the transpose): [n]_x v must equal n x v, check its signs"
    if np.allclose(g, matrix_from_axis_angle(axis, np.deg2rad(angle)), atol=1e-9):
        return "the angle is in radians: don't convert it from degrees"
    return None


def _rodrigues_random(rng):
    return [Case(rng.normal(size=3) * rng.uniform(0.2, 3.0), float(rng.uniform(-np.pi, np.pi))) for _ in range(8)]


check_rodrigues = make_checker(
    _rodrigues_reference,
    cases=read_only([
        Case(np.array([1.0, 0.0, 0.0]), np.pi / 2, label="90 deg about x: must be R_x(90 deg)"),
        Case(np.array([0.0, 0.0, 2.0]), np.pi / 2, label="an axis of length 2"),
        Case(np.array([1.0, 1.0, 0.0]), np.pi, label="a half turn"),
        Case(np.array([0.0, 1.0, 0.0]), 0.0, label="angle 0"),
        Case(np.array([1.0, 2.0, 3.0]), -0.4, label="a negative angle"),
    ]),
    random_cases=_rodrigues_random,
    name="rodrigues",
    arg_names=["axis", "angle"],
    hint="R = I + sin(angle) K + (1 - cos(angle)) K @ K with K = [n]_x for the UNIT axis n",
    hints=_rodrigues_hints,
    forbid=_FORBID,
    doc="""Check ``rodrigues(axis, angle)``: the 3x3 rotation by ``angle`` (radians) about ``axis`` (any length).

    Parameters
    ----------
    student : callable
        Your ``rodrigues(axis, angle)``: ``axis`` an ndarray, shape (3,), of any non-zero
        length (normalise it), ``angle`` a float in radians. It must return the rotation
        matrix, shape (3, 3), for column vectors (right-handed), compared with the
        reference entry by entry. kinlab's rotation builders
        (:func:`kinlab.rotations.matrix_from_axis_angle` and the like) are refused.
    """,
)


def _compose_reference(axis1, angle1, axis2, angle2):
    R = matrix_from_axis_angle(axis2, angle2) @ matrix_from_axis_angle(axis1, angle1)
    return axis_angle_from_matrix(R)


def _as_rotation(result):
    axis, angle = result
    return matrix_from_axis_angle(np.asarray(axis, dtype=float), float(angle))


def _compose_compare(expected, got):
    try:
        axis, angle = got
        axis = np.asarray(axis, dtype=float)
        angle = float(angle)
    except (TypeError, ValueError):
        return f"expected a pair (axis, angle), got {type(got).__name__}: {got!r}"
    if axis.shape != (3,) or not np.all(np.isfinite(axis)) or not np.isfinite(angle):
        return f"expected an axis of shape (3,) and a finite angle, got axis {axis!r}, angle {angle!r}"
    if np.linalg.norm(axis) == 0 and angle != 0:
        return "the axis is zero but the angle is not"
    given = matrix_from_axis_angle(axis, angle) if np.linalg.norm(axis) else np.eye(3)
    why = compare_allclose(_as_rotation(expected), given, atol=1e-8)
    return None if why is None else "the rotation differs (compared as matrices):\n" + why


def _compose_hints(case, expected, got):
    a1, t1, a2, t2 = case.args
    try:
        G = _as_rotation(got)
    except (TypeError, ValueError):
        return None
    R1, R2 = matrix_from_axis_angle(a1, t1), matrix_from_axis_angle(a2, t2)
    if np.allclose(G, R1 @ R2, atol=1e-8):
        return "wrong order: 'rotation 1, then rotation 2' is R2 @ R1 (column vectors, the right-most acts first)"
    n1, n2 = np.asarray(a1) / np.linalg.norm(a1), np.asarray(a2) / np.linalg.norm(a2)
    r = t1 * n1 + t2 * n2
    if np.linalg.norm(r) > 0 and np.allclose(G, matrix_from_axis_angle(r, np.linalg.norm(r)), atol=1e-8):
        return ("you added the rotation vectors: that is right only for a common axis. Convert both"
                " to matrices (or quaternions), multiply, and convert back")
    return None


def _compose_random(rng):
    return [Case(rng.normal(size=3), float(rng.uniform(-np.pi, np.pi)), rng.normal(size=3),
                 float(rng.uniform(-np.pi, np.pi))) for _ in range(8)]


check_compose_axis_angle = make_checker(
    _compose_reference,
    cases=read_only([
        Case(np.array([0.0, 0.0, 1.0]), 0.5, np.array([0.0, 0.0, 1.0]), 0.7, label="a common axis: angles add"),
        Case(np.array([1.0, 0.0, 0.0]), np.pi / 2, np.array([0.0, 1.0, 0.0]), np.pi / 2,
             label="90 deg about x, then 90 deg about y"),
        Case(np.array([0.0, 1.0, 0.0]), 2.0, np.array([0.0, 1.0, 0.0]), -2.0, label="back to the identity"),
        Case(np.array([1.0, 1.0, 0.0]), 3.0, np.array([0.0, 1.0, 1.0]), 2.5, label="non-unit axes"),
    ]),
    random_cases=_compose_random,
    name="compose_axis_angle",
    arg_names=["axis1", "angle1", "axis2", "angle2"],
    compare=_compose_compare,
    hint=("axis-angle pairs do not compose directly: go through matrices (Rodrigues, multiply, axis from the "
          "eigenvector, angle from the trace)"),
    hints=_compose_hints,
    forbid=_FORBID,
    doc="""Check ``compose_axis_angle(axis1, angle1, axis2, angle2) -> (axis, angle)`` of rotation 1 then rotation 2.

    Parameters
    ----------
    student : callable
        Your ``compose_axis_angle(axis1, angle1, axis2, angle2)``: two rotations as axes
        (ndarray, shape (3,), any non-zero length) and angles (float, radians). It must
        return the pair ``(axis, angle)`` (axis shape (3,)) of rotation 1 followed by
        rotation 2, ``R2 @ R1``; any pair of that rotation passes (compared as matrices).
        Use your ``rodrigues``: kinlab's builders and the functions that read an axis or an
        angle off a rotation (:func:`kinlab.rotations.axis_angle_from_matrix` and the like)
        are refused.
    """,
)
