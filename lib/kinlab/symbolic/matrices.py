"""Symbolic translation, scaling and rotation matrices (sympy)."""

from __future__ import annotations

import numpy as np
import sympy as sp

__all__ = [
    "translation",
    "scaling",
    "rotation_x",
    "rotation_y",
    "rotation_z",
    "rotation_2d",
    "homogeneous",
    "simplify_matrix",
    "is_zero_matrix",
    "numeric",
]


def translation(*t):
    """Homogeneous translation by symbols or numbers ``t = (tx, ty)`` or ``(tx, ty, tz)``.

    Parameters
    ----------
    *t : sympy.Expr or float
        The 2 or 3 components, given either separately (``translation(tx, ty)``) or as one
        sequence (``translation((tx, ty))``).

    Returns
    -------
    sympy.Matrix, shape (3, 3) or (4, 4)
        The identity with ``t`` in the last column (column-vector convention).

    Raises
    ------
    ValueError
        If there are not 2 or 3 components.
    """
    t = list(t[0]) if len(t) == 1 and not isinstance(t[0], sp.Basic) else list(t)
    n = len(t)
    if n not in (2, 3):
        raise ValueError(f"translation needs 2 or 3 components, got {n}")
    M = sp.eye(n + 1)
    for i, ti in enumerate(t):
        M[i, n] = ti
    return M


def scaling(*s):
    """Homogeneous scaling ``diag(s..., 1)`` for 2 or 3 factors.

    Parameters
    ----------
    *s : sympy.Expr or float
        The 2 or 3 scale factors, given separately or as one sequence.

    Returns
    -------
    sympy.Matrix, shape (3, 3) or (4, 4)
        ``diag(s..., 1)``.

    Raises
    ------
    ValueError
        If there are not 2 or 3 factors.
    """
    s = list(s[0]) if len(s) == 1 and not isinstance(s[0], sp.Basic) else list(s)
    if len(s) not in (2, 3):
        raise ValueError(f"scaling needs 2 or 3 factors, got {len(s)}")
    return sp.diag(*s, 1)


def rotation_x(a):
    """:math:`R_x(a)` (3x3), the rotation by ``a`` about the x axis (right-handed).

    Parameters
    ----------
    a : sympy.Expr or float
        Angle in radians.

    Returns
    -------
    sympy.Matrix, shape (3, 3)
        The rotation matrix (column-vector convention).
    """
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]])


def rotation_y(a):
    """:math:`R_y(a)` (3x3), the rotation by ``a`` about the y axis (right-handed).

    Parameters
    ----------
    a : sympy.Expr or float
        Angle in radians.

    Returns
    -------
    sympy.Matrix, shape (3, 3)
        The rotation matrix (column-vector convention).
    """
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rotation_z(a):
    """:math:`R_z(a)` (3x3), the rotation by ``a`` about the z axis (right-handed).

    Parameters
    ----------
    a : sympy.Expr or float
        Angle in radians.

    Returns
    -------
    sympy.Matrix, shape (3, 3)
        The rotation matrix (column-vector convention).
    """
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def rotation_2d(a):
    """Planar rotation (2x2), counter-clockwise.

    Parameters
    ----------
    a : sympy.Expr or float
        Angle in radians.

    Returns
    -------
    sympy.Matrix, shape (2, 2)
        ``[[cos a, -sin a], [sin a, cos a]]``.
    """
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[c, -s], [s, c]])


def homogeneous(R, t=None):
    """``[[R, t], [0, 1]]`` for a 2x2 or 3x3 ``R`` (``t`` defaults to 0).

    Parameters
    ----------
    R : sympy.Matrix, shape (n, n)
        The linear part, ``n`` = 2 or 3.
    t : sequence of sympy.Expr, length n, optional
        The translation (last column); zero if omitted.

    Returns
    -------
    sympy.Matrix, shape (n + 1, n + 1)
        The homogeneous matrix.
    """
    n = R.shape[0]
    M = sp.eye(n + 1)
    M[:n, :n] = R
    if t is not None:
        for i in range(n):
            M[i, n] = t[i]
    return M


def simplify_matrix(M):
    """Entry-wise ``trigsimp`` then ``simplify``.

    Parameters
    ----------
    M : sympy.Matrix
        Any matrix.

    Returns
    -------
    sympy.Matrix
        A new matrix of the same shape with every entry simplified.
    """
    return M.applyfunc(lambda e: sp.simplify(sp.trigsimp(e)))


def is_zero_matrix(M):
    """True when every entry simplifies to exactly 0 (a symbolic proof of ``M == 0``).

    Parameters
    ----------
    M : sympy.Matrix
        Any matrix (each entry is ``expand_trig``-ed, then simplified).

    Returns
    -------
    bool
        True if every entry simplifies to 0. False means sympy could not show it, not
        necessarily that ``M`` is nonzero.
    """
    return all(sp.simplify(sp.expand_trig(e)) == 0 for e in M)


def numeric(M, subs=None):
    """A sympy matrix evaluated to a float NumPy array (after substituting ``subs``).

    Parameters
    ----------
    M : sympy.Matrix
        The matrix to evaluate.
    subs : dict, optional
        ``{symbol: value}`` substituted first; every remaining free symbol makes the float
        conversion fail.

    Returns
    -------
    ndarray, shape M.shape
        The float entries.
    """
    M = M.subs(subs or {})
    return np.array(M.evalf(), dtype=float)
