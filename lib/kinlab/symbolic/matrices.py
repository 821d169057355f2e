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
    """Homogeneous translation by symbols or numbers ``t = (tx, ty)`` or ``(tx, ty, tz)``."""
    t = list(t[0]) if len(t) == 1 and not isinstance(t[0], sp.Basic) else list(t)
    n = len(t)
    if n not in (2, 3):
        raise ValueError(f"translation needs 2 or 3 components, got {n}")
    M = sp.eye(n + 1)
    for i, ti in enumerate(t):
        M[i, n] = ti
    return M


def scaling(*s):
    """Homogeneous scaling ``diag(s..., 1)`` for 2 or 3 factors."""
    s = list(s[0]) if len(s) == 1 and not isinstance(s[0], sp.Basic) else list(s)
    if len(s) not in (2, 3):
        raise ValueError(f"scaling needs 2 or 3 factors, got {len(s)}")
    return sp.diag(*s, 1)


def rotation_x(a):
    """:math:`R_x(a)` (3x3)."""
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]])


def rotation_y(a):
    """:math:`R_y(a)` (3x3)."""
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rotation_z(a):
    """:math:`R_z(a)` (3x3)."""
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def rotation_2d(a):
    """Planar rotation (2x2), counter-clockwise."""
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[c, -s], [s, c]])


def homogeneous(R, t=None):
    """``[[R, t], [0, 1]]`` for a 2x2 or 3x3 ``R`` (``t`` defaults to 0)."""
    n = R.shape[0]
    M = sp.eye(n + 1)
    M[:n, :n] = R
    if t is not None:
        for i in range(n):
            M[i, n] = t[i]
    return M


def simplify_matrix(M):
    """Entry-wise ``trigsimp`` then ``simplify``."""
    return M.applyfunc(lambda e: sp.simplify(sp.trigsimp(e)))


def is_zero_matrix(M):
    """True when every entry simplifies to exactly 0 (a symbolic proof of ``M == 0``)."""
    return all(sp.simplify(sp.expand_trig(e)) == 0 for e in M)


def numeric(M, subs=None):
    """A sympy matrix evaluated to a float NumPy array (after substituting ``subs``)."""
    M = M.subs(subs or {})
    return np.array(M.evalf(), dtype=float)
