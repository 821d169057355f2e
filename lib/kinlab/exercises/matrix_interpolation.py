"""Checkers for notebook 04 (interpolating rotation matrices).

* :func:`check_nearest_rotation` -- the rotation closest to a matrix (polar factor, SVD)
* :func:`check_lerp_determinant` -- the determinant of the lerp of two rotations about y
"""

from __future__ import annotations

import numpy as np

from ..interpolation import lerp_matrices
from ..rotations import matrix_from_axis_angle, nearest_rotation, random_matrices
from ..transforms import rotation_y
from ._core import Case, compare_allclose, make_checker

__all__ = ["check_nearest_rotation", "check_lerp_determinant"]


def _nearest_reference(M):
    return nearest_rotation(M)


def _nearest_random(rng):
    cases = []
    for _ in range(4):  # lerp midpoints of random pairs less than 180 deg apart
        R1 = random_matrices((), rng)
        R2 = R1 @ matrix_from_axis_angle(rng.normal(size=3), rng.uniform(0.2, 2.8))
        t = rng.uniform(0.1, 0.9)
        cases.append(Case(lerp_matrices(R1, R2, t), label="a lerp of two rotations"))
    for _ in range(3):  # a rotation times a stretch
        S = np.diag(rng.uniform(0.3, 3.0, 3))
        cases.append(Case(random_matrices((), rng) @ S @ random_matrices((), rng).T @ random_matrices((), rng),
                          label="a rotation times a stretch"))
    return cases


def _nearest_hints(case, expected, got):
    M = np.asarray(case.args[0], dtype=float)
    try:
        g = np.asarray(got, dtype=float)
        if g.shape != (3, 3) or not np.all(np.isfinite(g)):
            return None
    except (TypeError, ValueError):
        return None
    if np.allclose(g, M, atol=1e-8):
        return "you returned M itself: keep U and V of the SVD and drop the singular values (R = U V^T)"
    if np.allclose(g, expected.T, atol=1e-8):
        return "that is the transpose: with M = U S V^T (numpy: U, S, Vt = svd(M)) the answer is U @ Vt"
    if np.allclose(g.T @ g, np.eye(3), atol=1e-8) and np.linalg.det(g) < 0:
        return ("your matrix is orthonormal but det = -1: a reflection, not a rotation. When"
                " det(U V^T) < 0 flip the sign of the last column of U (the smallest singular value)")
    if not np.allclose(g.T @ g, np.eye(3), atol=1e-6):
        return "your result is not orthonormal: R = U V^T uses the singular vectors only"
    return None


check_nearest_rotation = make_checker(
    _nearest_reference,
    cases=[
        Case(np.eye(3), label="already a rotation"),
        Case(lerp_matrices(np.eye(3), rotation_y(np.pi / 2), 0.5), label="halfway from R_y(0) to R_y(90 deg)"),
        Case(2.0 * rotation_y(0.7), label="a scaled rotation"),
        Case(np.diag([3.0, 2.0, -1.0]), label="det < 0: U V^T alone is a reflection"),
    ],
    random_cases=_nearest_random,
    name="nearest_rotation",
    arg_names=["M"],
    compare=lambda e, g: compare_allclose(e, g, atol=1e-8, rtol=0),
    hint="use numpy.linalg.svd: M = U S V^T, R = U diag(1, 1, det(U V^T)) V^T",
    hints=_nearest_hints,
    doc="Check nearest_rotation(M): the rotation closest to a 3x3 matrix M (Frobenius norm).",
)


def _det_reference(delta, t):
    return float(np.linalg.det(lerp_matrices(np.eye(3), rotation_y(delta), t)))


def _det_hints(case, expected, got):
    delta, t = case.args
    try:
        g = float(got)
    except (TypeError, ValueError):
        return None
    if np.isclose(g, _det_reference(np.deg2rad(delta), t), atol=1e-9) and not np.isclose(g, expected):
        return "delta is in radians (np.cos takes radians); don't convert it from degrees"
    if np.isclose(g, (1 - t) + t * np.cos(delta), atol=1e-9):
        return ("that is only a diagonal entry; the xz-block is [[a, b], [-b, a]] with"
                " a = (1-t) + t cos(delta), b = t sin(delta): its determinant is a^2 + b^2")
    if np.isclose(g, 1 - t * (1 - t) * (1 - np.cos(delta)), atol=1e-9):
        return "close: expand a^2 + b^2 again, the t(1-t) term has a factor 2"
    return None


check_lerp_determinant = make_checker(
    _det_reference,
    cases=[
        Case(np.pi, 0.5, label="the handout's example: 180 deg apart, halfway"),
        Case(np.pi / 2, 0.5, label="90 deg apart, halfway"),
        Case(0.0, 0.3, label="equal keys"),
        Case(2.0, 0.0, label="t = 0"),
        Case(2.0, 1.0, label="t = 1"),
    ],
    random_cases=lambda rng: [Case(float(rng.uniform(-np.pi, np.pi)), float(rng.uniform(0, 1))) for _ in range(8)],
    name="lerp_determinant",
    arg_names=["delta", "t"],
    hint="write the lerp's xz-block [[a, b], [-b, a]] and take its determinant; the y row is (0, 1, 0)",
    hints=_det_hints,
    doc="Check lerp_determinant(delta, t) = det((1-t) R_y(0) + t R_y(delta)), delta in radians.",
)
