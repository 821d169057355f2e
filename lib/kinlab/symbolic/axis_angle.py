r"""Symbolic axis-angle: Rodrigues' formula derived step by step (notebook 06).

The derivation splits a vector :math:`v` into its part along the unit axis :math:`n`
and the part perpendicular to it, and turns only the perpendicular part, in the plane
spanned by :math:`v_\perp` and :math:`n\times v`:

.. math::
    v_\parallel = n\,(n\cdot v),\qquad v_\perp = v - v_\parallel,\qquad
    v' = v_\parallel + \cos\theta\,v_\perp + \sin\theta\,(n\times v)

Collecting the coefficients of :math:`v` gives the matrix
:math:`R = \cos\theta\,I + \sin\theta\,[n]_\times + (1-\cos\theta)\,n n^\mathsf{T}`, and with
:math:`[n]_\times^2 = n n^\mathsf{T} - |n|^2 I` the familiar
:math:`R = I + \sin\theta\,[n]_\times + (1-\cos\theta)\,[n]_\times^2` **for a unit axis**.
Identities that need :math:`|n| = 1` are checked with :func:`reduce_unit_axis`, which
replaces :math:`n_3^2` by :math:`1 - n_1^2 - n_2^2`.

Same conventions as :mod:`kinlab.rotations`: column vectors, right-handed, radians.
"""

from __future__ import annotations

import sympy as sp

__all__ = [
    "axis_angle_symbols",
    "cross_matrix",
    "rodrigues_rotate",
    "rodrigues_steps",
    "rodrigues_from_decomposition",
    "rodrigues_matrix",
    "reduce_unit_axis",
    "is_zero_for_unit_axis",
]

N1, N2, N3 = sp.symbols("n_1 n_2 n_3", real=True)
THETA = sp.symbols("theta", real=True)
V1, V2, V3 = sp.symbols("v_1 v_2 v_3", real=True)


def axis_angle_symbols():
    """``(n, theta, v)``: a symbolic axis ``n = (n_1, n_2, n_3)``, angle, and vector ``v``.

    Returns
    -------
    n : sympy.Matrix, shape (3, 1)
        The real symbols ``n_1, n_2, n_3``.
    theta : sympy.Symbol
        The real symbol ``theta``.
    v : sympy.Matrix, shape (3, 1)
        The real symbols ``v_1, v_2, v_3``.
    """
    return sp.Matrix([N1, N2, N3]), THETA, sp.Matrix([V1, V2, V3])


def _vec(x, name):
    M = sp.Matrix(x)
    if M.shape != (3, 1):
        raise ValueError(f"{name} must have 3 components, got shape {M.shape}")
    return M


def cross_matrix(n):
    r"""The skew matrix :math:`[n]_\times` with :math:`[n]_\times v = n \times v`.

    Parameters
    ----------
    n : sequence of 3 sympy.Expr or number
        The vector (list, tuple or 3x1 ``sympy.Matrix``).

    Returns
    -------
    sympy.Matrix, shape (3, 3)
        ``[[0, -n3, n2], [n3, 0, -n1], [-n2, n1, 0]]``.

    Raises
    ------
    ValueError
        If ``n`` does not have 3 components.
    """
    n = _vec(n, "n")
    return sp.Matrix([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])


def rodrigues_steps(n=None, theta=None, v=None):
    """The derivation's intermediate vectors, for display.

    The formulas assume a unit axis; ``n`` is used as given.

    Parameters
    ----------
    n : sequence of 3 sympy.Expr or number, optional
        The axis (default the symbols ``n_1, n_2, n_3``); used as given, not normalised.
    theta : sympy.Expr or number, optional
        The angle in radians (default the symbol ``theta``).
    v : sequence of 3 sympy.Expr or number, optional
        The vector to rotate (default the symbols ``v_1, v_2, v_3``).

    Returns
    -------
    dict
        ``parallel`` (:math:`v_\\parallel`), ``perpendicular`` (:math:`v_\\perp`),
        ``side`` (:math:`n \\times v`), ``rotated`` (:math:`v'`), each a
        ``sympy.Matrix``, shape (3, 1).

    Raises
    ------
    ValueError
        If ``n`` or ``v`` does not have 3 components.
    """
    n0, t0, v0 = axis_angle_symbols()
    n = n0 if n is None else _vec(n, "n")
    theta = t0 if theta is None else sp.sympify(theta)
    v = v0 if v is None else _vec(v, "v")
    par = n * n.dot(v)
    perp = v - par
    side = n.cross(v)
    rotated = par + sp.cos(theta) * perp + sp.sin(theta) * side
    return {"parallel": par, "perpendicular": perp, "side": side, "rotated": rotated}


def rodrigues_rotate(v, n=None, theta=None):
    r""":math:`v' = n(n\cdot v) + \cos\theta\,(v - n(n\cdot v)) + \sin\theta\,n\times v` (unit ``n``).

    Parameters
    ----------
    v : sequence of 3 sympy.Expr or number, or None
        The vector to rotate (``None``: the symbols ``v_1, v_2, v_3``).
    n : sequence of 3 sympy.Expr or number, optional
        The axis (default the symbols ``n_1, n_2, n_3``); used as given, not normalised.
    theta : sympy.Expr or number, optional
        The angle in radians (default the symbol ``theta``).

    Returns
    -------
    sympy.Matrix, shape (3, 1)
        The rotated vector :math:`v'` (unexpanded).
    """
    return rodrigues_steps(n, theta, v)["rotated"]


def rodrigues_from_decomposition(n=None, theta=None):
    r"""The matrix of :func:`rodrigues_rotate`: the Jacobian of :math:`v'` with respect to :math:`v`.

    Equals :math:`\cos\theta I + \sin\theta[n]_\times + (1-\cos\theta) n n^\mathsf{T}`
    (entries expanded).

    Parameters
    ----------
    n : sequence of 3 sympy.Expr or number, optional
        The axis (default the symbols ``n_1, n_2, n_3``); used as given, not normalised.
    theta : sympy.Expr or number, optional
        The angle in radians (default the symbol ``theta``).

    Returns
    -------
    sympy.Matrix, shape (3, 3)
        The matrix, for column vectors.
    """
    _, _, v = axis_angle_symbols()
    rotated = rodrigues_steps(n, theta, v)["rotated"]
    return rotated.jacobian(list(v)).applyfunc(sp.expand)


def rodrigues_matrix(n=None, theta=None, form="skew"):
    r"""Rodrigues' rotation matrix for a **unit** axis ``n`` and angle ``theta``.

    Parameters
    ----------
    n : 3 sympy expressions or numbers, optional
        The axis (default the symbols ``n_1, n_2, n_3``); not normalised here.
    theta : sympy expression, optional
        The angle in radians (default the symbol ``theta``).
    form : {"skew", "projector"}, default "skew"
        ``"skew"``: :math:`I + \sin\theta K + (1-\cos\theta)K^2` with :math:`K = [n]_\times`;
        ``"projector"``: :math:`\cos\theta I + \sin\theta K + (1-\cos\theta) n n^\mathsf{T}`.
        Equal when :math:`|n| = 1`.

    Returns
    -------
    sympy.Matrix, shape (3, 3)
        The matrix, for column vectors.

    Raises
    ------
    ValueError
        If ``form`` is unknown or ``n`` does not have 3 components.
    """
    n0, t0, _ = axis_angle_symbols()
    n = n0 if n is None else _vec(n, "n")
    theta = t0 if theta is None else sp.sympify(theta)
    K = cross_matrix(n)
    if form == "skew":
        return sp.eye(3) + sp.sin(theta) * K + (1 - sp.cos(theta)) * K * K
    if form == "projector":
        return sp.cos(theta) * sp.eye(3) + sp.sin(theta) * K + (1 - sp.cos(theta)) * n * n.T
    raise ValueError(f"form must be 'skew' or 'projector', got {form!r}")


def reduce_unit_axis(expr, n=None):
    r"""Use :math:`|n|^2 = 1`: expand, then replace :math:`n_3^2` by :math:`1 - n_1^2 - n_2^2`.

    Works entry-wise on matrices. The result is a canonical form for polynomials in
    ``n`` (with any coefficients) modulo the unit constraint, once every power of
    :math:`n_3` is reduced to 0 or 1.

    Parameters
    ----------
    expr : sympy.Expr or sympy.Matrix
        A polynomial in the components of ``n`` (coefficients may be any expressions).
    n : sequence of 3 sympy.Expr, optional
        The axis (default the symbols ``n_1, n_2, n_3``); its third component must be a
        symbol.

    Returns
    -------
    sympy.Expr or sympy.Matrix
        The reduced, expanded expression (a matrix of the same shape for a matrix).

    Raises
    ------
    ValueError
        If the third component of ``n`` is not a symbol.
    """
    n = axis_angle_symbols()[0] if n is None else _vec(n, "n")
    n1, n2, n3 = n
    if not isinstance(n3, sp.Symbol):
        raise ValueError("reduce_unit_axis needs a symbolic third component")

    def red(e):
        """Reduce one scalar expression ``e`` (expand, then lower the powers of ``n3``).

        Parameters
        ----------
        e : sympy.Expr
            A polynomial in ``n3``.

        Returns
        -------
        sympy.Expr
            The expanded reduced form.
        """
        e = sp.expand(e)
        p = sp.Poly(e, n3)
        out = 0
        for (k,), coeff in p.terms():
            out += coeff * (1 - n1**2 - n2**2) ** (k // 2) * n3 ** (k % 2)
        return sp.expand(out)

    if isinstance(expr, sp.MatrixBase):
        return expr.applyfunc(red)
    return red(sp.sympify(expr))


def is_zero_for_unit_axis(expr, n=None):
    """True when ``expr`` (scalar or matrix) is 0 for every unit axis ``n`` (a symbolic proof).

    Parameters
    ----------
    expr : sympy.Expr or sympy.Matrix
        A polynomial in the components of ``n``.
    n : sequence of 3 sympy.Expr, optional
        The axis, as for :func:`reduce_unit_axis`.

    Returns
    -------
    bool
        True if every entry reduces (:func:`reduce_unit_axis`) and simplifies to 0;
        False also when sympy cannot show it.
    """
    r = reduce_unit_axis(expr, n)
    entries = list(r) if isinstance(r, sp.MatrixBase) else [r]
    return all(sp.simplify(e) == 0 for e in entries)
