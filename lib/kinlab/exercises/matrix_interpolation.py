"""Checkers for notebook 04 (interpolating rotation matrices).

* :func:`check_nearest_rotation` -- the rotation closest to a matrix (polar factor, SVD)
* :func:`check_polar_time` -- re-time the polar lerp: the t at which it has turned a given fraction

Both refuse :func:`kinlab.rotations.nearest_rotation` and :func:`kinlab.interpolation.polar_lerp`
(:data:`kinlab.exercises._forbid.NOTEBOOK_04`). The polar lerp that ``check_polar_time`` runs is
built from functions bound here at import, so a notebook that replaces ``R.nearest_rotation``
by its own (``R.nearest_rotation = nearest_rotation``) does not change what the check measures.
"""

from __future__ import annotations

import numpy as np

from ..interpolation import lerp_matrices
from ..rotations import angle_between, matrix_from_axis_angle, nearest_rotation, random_matrix
from ..transforms import rotation_y
from ._core import Case, compare_allclose, make_checker, not_numbers
from ._forbid import NOTEBOOK_04, own
from ._numeric import read_only

__all__ = ["check_nearest_rotation", "check_polar_time"]

_FORBID = NOTEBOOK_04 + own(__name__, "_nearest_reference", "_polar_lerp", "_turned", "_forward_fraction")


def _nearest_reference(M):
    return nearest_rotation(M)


def _nearest_random(rng):
    cases = []
    for _ in range(4):  # lerp midpoints of random pairs less than 180 deg apart
        R1 = random_matrix((), rng)
        R2 = R1 @ matrix_from_axis_angle(rng.normal(size=3), rng.uniform(0.2, 2.8))
        t = rng.uniform(0.1, 0.9)
        cases.append(Case(lerp_matrices(R1, R2, t), label="a lerp of two rotations"))
    for _ in range(3):  # a rotation times a stretch
        S = np.diag(rng.uniform(0.3, 3.0, 3))
        cases.append(Case(random_matrix((), rng) @ S @ random_matrix((), rng).T @ random_matrix((), rng),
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
    cases=read_only([
        Case(np.eye(3), label="already a rotation"),
        Case(lerp_matrices(np.eye(3), rotation_y(np.pi / 2), 0.5), label="halfway from R_y(0) to R_y(90 deg)"),
        Case(2.0 * rotation_y(0.7), label="a scaled rotation"),
        Case(np.diag([3.0, 2.0, -1.0]), label="det < 0: U V^T alone is a reflection"),
    ]),
    random_cases=_nearest_random,
    name="nearest_rotation",
    arg_names=["M"],
    compare=lambda e, g: compare_allclose(e, g, atol=1e-8, rtol=0),
    hint="start from the singular value decomposition of section 6, and check the determinant of what you return",
    hints=_nearest_hints,
    forbid=_FORBID,
    doc="""Check ``nearest_rotation(M)``: the rotation closest to a 3x3 matrix ``M`` (Frobenius norm).

    Parameters
    ----------
    student : callable
        Your ``nearest_rotation(M)``: ``M`` an ndarray, shape (3, 3). It must return the
        rotation matrix (determinant +1) closest to it, shape (3, 3), to 1e-8, from
        ``np.linalg.svd`` (:func:`kinlab.rotations.nearest_rotation` is refused).
    """,
)


# ---- Exercise 2: re-time the polar lerp ------------------------------------------------
# No reference solution: the answer t is checked by what it must do (the polar lerp at t
# has turned s * delta), so nothing here prints or encodes the formula.

def _polar_lerp(R1, R2, t):
    """The polar lerp, from the library functions bound at import (not ``kinlab.interpolation``'s,
    whose ``_R.nearest_rotation`` a notebook can replace)."""
    return nearest_rotation(lerp_matrices(R1, R2, t))


def _turned(delta, t):
    """Angle (rad) the polar lerp from R_y(0) to R_y(delta) has turned at parameter t."""
    return float(angle_between(np.eye(3), _polar_lerp(np.eye(3), rotation_y(delta), t)))


def _forward_fraction(delta, s):
    """How far (fraction of delta) the polar lerp has turned at t = s: a typical mix-up."""
    return _turned(delta, s) / delta


def _polar_time_verify(case, got):
    delta, s = case.args
    why = not_numbers(got)
    if why is not None:
        return why
    g = np.asarray(got, dtype=float)
    if g.shape != ():
        return f"expected one number t, got an array of shape {g.shape}"
    t = float(g)
    if not np.isfinite(t):
        return f"the result is {t}: a division by zero?"
    if not -1e-12 <= t <= 1 + 1e-12:
        return f"t = {t:.6g} is outside [0, 1], where the lerp runs from one key to the other"
    turned, want = _turned(delta, t), s * delta
    if abs(turned - want) > 1e-7:
        return (f"at t = {t:.6g} the polar lerp has turned {np.rad2deg(turned):.4f} deg,"
                f" but s * delta = {np.rad2deg(want):.4f} deg")
    return None


def _polar_time_hints(case, expected, got):
    delta, s = case.args
    try:
        t = float(np.asarray(got, dtype=float))
    except (TypeError, ValueError):
        return None
    if not np.isfinite(t):
        if delta == 0:
            return ("the keys are equal here (delta = 0), so your formula divides 0 by 0; every t gives"
                    " the same rotation: return the limit of your formula as delta -> 0")
        return "look for a division that can be 0 inside [0, 1] or a tan of 90 deg"
    if np.isclose(t, s, atol=1e-9):
        return ("you returned s itself: right only if the polar lerp turned at constant speed; it is slow"
                " near the keys and fast in the middle (notebook 04, section 7), so t and s differ")
    if delta > 0 and np.isclose(t, _forward_fraction(delta, s), atol=1e-7):
        return ("you computed how far the polar lerp has turned at t = s (phi(s) / delta): that is the"
                " forward map. The exercise asks for its inverse: the t at which phi(t) = s * delta")
    if delta > 0 and abs(_turned(delta, 1.0 - t) - s * delta) < 1e-7:
        return "you measured from the wrong key: t = 0 is R_y(0), t = 1 is R_y(delta)"
    if delta > 0 and abs(_turned(np.deg2rad(delta), t) - s * np.deg2rad(delta)) < 1e-7:
        return "delta is already in radians (np.sin and np.cos take radians): don't convert it"
    return None


def _polar_time_random(rng):
    return [Case(float(rng.uniform(0.1, 3.0)), float(rng.uniform(0.05, 0.95))) for _ in range(6)]


check_polar_time = make_checker(
    None,
    cases=[
        Case(np.deg2rad(150.0), 0.25, label="the 150 deg pair of section 7, a quarter of the way"),
        Case(np.pi / 2, 0.5, label="90 deg apart, halfway"),
        Case(np.deg2rad(120.0), 0.0, label="s = 0: at the first key"),
        Case(np.deg2rad(120.0), 1.0, label="s = 1: at the second key"),
        Case(np.deg2rad(150.0), 0.8, label="s * delta = 120 deg"),
        Case(np.deg2rad(179.0), 0.25, label="keys 179 deg apart"),
        Case(0.0, 0.3, label="equal keys (delta = 0)"),
    ],
    random_cases=_polar_time_random,
    name="polar_time",
    arg_names=["delta", "s"],
    verify=_polar_time_verify,
    hint=("set phi(t) = s * delta in the formula for phi(t) of section 7 and solve for t"
          " (tan of both sides, then collect the terms in t)"),
    hints=_polar_time_hints,
    forbid=_FORBID,
    doc="""Check ``polar_time(delta, s)``: the t at which the polar lerp has turned ``s * delta``.

    The polar lerp runs from R_y(0) to R_y(delta) (delta in radians, 0 <= delta < pi,
    0 <= s <= 1). Checked by its property, no reference.

    Parameters
    ----------
    student : callable
        Your ``polar_time(delta, s)``: ``delta`` a float (radians, ``0 <= delta < pi``),
        ``s`` a float in [0, 1]. It must return one number ``t`` in [0, 1] at which the
        polar lerp has turned ``s * delta`` (to 1e-7 rad), also for ``delta = 0``. The polar
        lerp itself (:func:`kinlab.interpolation.polar_lerp`, :func:`kinlab.rotations.nearest_rotation`)
        is refused: a numerical solution must use your own formula for the angle turned.
    """,
)
