"""Checkers for notebook 05 (Euler angles and gimbal lock).

* :func:`check_euler_to_matrix` -- the rotation matrix of Euler angles in any convention
* :func:`check_lock_sign` -- which combination of the first and third angle survives a lock

Both refuse :func:`kinlab.rotations.matrix_from_euler`, the functions that return its matrices or
the order of its factors, and :func:`kinlab.symbolic.gimbal_lock`
(:data:`kinlab.exercises._forbid.NOTEBOOK_05`); ``tf.rotation_x``, ``rotation_y`` and
``rotation_z`` are the building blocks.
"""

from __future__ import annotations

import numpy as np

from ..rotations import EULER_SEQUENCES, elementary_rotation, matrix_from_euler, parse_euler_sequence
from ._core import Case, make_checker
from ._forbid import NOTEBOOK_05, own
from ._numeric import read_only

__all__ = ["check_euler_to_matrix", "check_lock_sign", "lock_values"]

_FORBID = NOTEBOOK_05 + own(__name__, "_e2m_reference", "_lock_sign_reference")


def _e2m_reference(angles, seq):
    return matrix_from_euler(angles, seq)


def _e2m_random(rng):
    seqs = rng.choice(EULER_SEQUENCES, size=10, replace=False)
    return [Case(rng.uniform(-np.pi, np.pi, 3), str(s)) for s in seqs]


def _e2m_hints(case, expected, got):
    angles, seq = case.args
    try:
        g = np.asarray(got, dtype=float)
        if g.shape != (3, 3):
            return None
    except (TypeError, ValueError):
        return None
    other = matrix_from_euler(angles, seq.swapcase())
    if np.allclose(g, other, atol=1e-9):
        return ("you multiplied in the order of the other case. Lower case (fixed axes): the first"
                " written axis acts first, so its matrix is right-most, 'xyz' -> R_z(c) R_y(b) R_x(a)."
                " Upper case (moving axes): 'XYZ' -> R_x(a) R_y(b) R_z(c)")
    if np.allclose(g, matrix_from_euler(angles, seq, degrees=True), atol=1e-9):
        return "the angles are in radians: don't convert them from degrees"
    if np.allclose(g, expected.T, atol=1e-9):
        return ("you built the transpose (the inverse rotation): check the signs of the sines,"
                " R_z(90 deg) must take x to y (right-handed)")
    if np.allclose(g, matrix_from_euler(np.asarray(angles)[::-1], seq), atol=1e-9):
        return "the angles are given in the written order: angles[0] goes with seq[0]"
    return None


check_euler_to_matrix = make_checker(
    _e2m_reference,
    cases=read_only([
        Case(np.deg2rad([30.0, 40.0, 50.0]), "xyz", label="fixed x-y-z, the handout's convention"),
        Case(np.deg2rad([30.0, 40.0, 50.0]), "XYZ", label="moving X-Y'-Z''"),
        Case(np.deg2rad([30.0, 40.0, 50.0]), "ZYX", label="moving Z-Y'-X'' (= fixed x-y-z with reversed angles)"),
        Case(np.deg2rad([20.0, 90.0, 35.0]), "xyz", label="at gimbal lock"),
        Case(np.deg2rad([10.0, 70.0, -40.0]), "zxz", label="proper Euler, fixed axes"),
        Case(np.deg2rad([10.0, 180.0, -40.0]), "ZXZ", label="proper Euler at its lock"),
    ]),
    random_cases=_e2m_random,
    name="euler_to_matrix",
    arg_names=["angles", "seq"],
    hint="build R_x, R_y, R_z and multiply them in the order the convention says",
    hints=_e2m_hints,
    forbid=_FORBID,
    doc="""Check ``euler_to_matrix(angles, seq)``: ``angles`` (3,) radians, ``seq`` one of the 24 conventions.

    Parameters
    ----------
    student : callable
        Your ``euler_to_matrix(angles, seq)``: ``angles`` an ndarray, shape (3,), radians,
        in the written order; ``seq`` a str such as ``"xyz"`` (fixed axes) or ``"ZXZ"``
        (moving axes). It must return the rotation matrix, shape (3, 3), equal to
        :func:`kinlab.rotations.matrix_from_euler`, built from ``rotation_x``, ``rotation_y``
        and ``rotation_z`` (``matrix_from_euler`` and its wrappers are refused).
    """,
)


def lock_values(seq):
    """The middle angles (radians) where ``seq`` locks: ``(-pi/2, pi/2)`` or ``(0, pi)``.

    Parameters
    ----------
    seq : str
        One of the 24 Euler conventions (:data:`kinlab.rotations.EULER_SEQUENCES`).

    Returns
    -------
    tuple of 2 float
        ``(0, pi)`` for proper Euler orders (first axis = third), else ``(-pi/2, pi/2)``.

    Raises
    ------
    ValueError
        If ``seq`` is not a valid convention.
    """
    _, _, proper = parse_euler_sequence(seq)
    return (0.0, np.pi) if proper else (-np.pi / 2, np.pi / 2)


def _lock_sign_reference(seq, middle):
    """+1 when only a + c matters at the lock, -1 when only a - c does (numeric rule)."""
    axes, intrinsic, _ = parse_euler_sequence(seq)
    left, mid, right = (axes if intrinsic else axes[::-1])
    image = elementary_rotation(mid, middle) @ np.eye(3)[right]
    s = float(image[left])
    if abs(abs(s) - 1) > 1e-9:
        raise ValueError(f"{seq!r} does not lock at middle angle {middle}")
    return int(round(s))


def _lock_cases():
    return [(s, m) for s in EULER_SEQUENCES for m in lock_values(s)]


def _lock_compare(expected, got):
    if isinstance(got, bool) or not isinstance(got, (int, np.integer, float, np.floating)):
        return f"expected the number +1 or -1, got {type(got).__name__}: {got!r}"
    if got not in (1, -1):
        return f"expected +1 or -1, got {got!r}"
    return None if int(got) == expected else f"expected {expected:+d}, got {int(got):+d}"


_OTHER_LOCK = "the other lock of the case before"


def _lock_hints(case, expected, got):
    if _OTHER_LOCK in case.label:
        # the case before (same convention, the other lock) passed
        return ("the sign depends on the middle angle: R_y(+90 deg) sends x to -z, R_y(-90 deg)"
                " sends x to +z (and R_x(180 deg) sends z to -z, R_x(0) leaves it alone)")
    return ("find the left-most and right-most factor of the product (for lower case the left-most"
            " is the LAST written axis), then see where the middle rotation sends the right-most axis:"
            " onto +(left-most axis) gives a + c, onto -(left-most axis) gives a - c")


check_lock_sign = make_checker(
    _lock_sign_reference,
    cases=[
        Case("xyz", np.pi / 2, label="fixed x-y-z at +90 deg, the handout's lock"),
        Case("xyz", -np.pi / 2, label=f"fixed x-y-z at -90 deg, {_OTHER_LOCK}"),
        Case("XYZ", np.pi / 2, label="moving X-Y'-Z'' at +90 deg"),
        Case("XYZ", -np.pi / 2, label=f"moving X-Y'-Z'' at -90 deg, {_OTHER_LOCK}"),
        Case("ZXZ", np.pi, label="proper Euler at 180 deg"),
        Case("ZXZ", 0.0, label=f"proper Euler at 0 deg, {_OTHER_LOCK}"),
    ],
    random_cases=lambda rng: [Case(*_lock_cases()[i]) for i in rng.choice(48, size=20, replace=False)],
    name="lock_sign",
    arg_names=["seq", "middle"],
    compare=_lock_compare,
    hint="at the lock the matrix is R_p(t1 + s t3) R_q(middle); s = +1 or -1",
    hints=_lock_hints,
    forbid=_FORBID,
    doc="""Check ``lock_sign(seq, middle)``: +1 if at the lock only a + c matters, -1 if only a - c.

    Parameters
    ----------
    student : callable
        Your ``lock_sign(seq, middle)``: ``seq`` one of the 24 conventions, ``middle`` a
        middle angle (float, radians) at which it locks (:func:`lock_values`). It must
        return the number +1 or -1 (an int or float, not a bool). It may use your own
        ``euler_to_matrix``, not :func:`kinlab.rotations.matrix_from_euler` or
        :func:`kinlab.symbolic.gimbal_lock`.
    """,
)
