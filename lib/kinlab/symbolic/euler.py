r"""Symbolic Euler angles: the 24 conventions, gimbal lock, and the Jacobians (notebook 05).

Conventions are those of :mod:`kinlab.rotations` (SciPy's spelling): a sequence such as
``"xyz"`` names the axes of the three angles ``(a, b, c)`` in the order they are written;
lower case = **fixed** (extrinsic) axes, upper case = **moving** (intrinsic) axes::

    euler_matrix("xyz") == R_z(c) R_y(b) R_x(a)      # fixed x, then y, then z
    euler_matrix("XYZ") == R_x(a) R_y(b) R_z(c)      # moving x, then y', then z''

Every matrix is a product of three elementary rotations ``R_p(t1) R_q(t2) R_r(t3)`` (the
*factors*, left to right). The middle factor always carries the middle angle ``b``; the
left-most factor carries ``a`` for moving axes and ``c`` for fixed axes.

**Gimbal lock.** When the middle rotation takes the right-most axis onto the left-most
one, ``R_q(b0) e_r = s e_p`` with ``s = +-1``, then
``R_q(b0) R_r(t3) = R_p(s t3) R_q(b0)`` and the whole matrix collapses to
``R_p(t1 + s t3) R_q(b0)``: it depends on the single combination ``a + s c`` of the first
and third angles. That happens at ``b0 = +-pi/2`` for Tait-Bryan orders (three
different axes) and at ``b0 = 0, pi`` for proper Euler orders (first axis = third).
:func:`gimbal_lock` returns the lock with its combination and factorisation.

**Jacobians.** :func:`entry_jacobian` is the 9x3 Jacobian of the nine entries of the
matrix (row by row) with respect to ``(a, b, c)``; :func:`angular_velocity_jacobian` is
the 3x3 ``J`` with ``omega = J (a', b', c')`` (world or body frame), built from the axes
of the factors; :func:`angular_velocity_jacobian_derived` derives the same matrix from
``[omega]_x = (dR/dt) R^T`` so the two can be checked against each other.

Angles are radians (sympy expressions or numbers); ``sp.pi / 2`` is 90 degrees.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp

from ..rotations import parse_euler_sequence
from .matrices import rotation_x, rotation_y, rotation_z

__all__ = [
    "euler_symbols",
    "elementary_matrix",
    "euler_factors",
    "euler_matrix",
    "gimbal_lock_values",
    "GimbalLock",
    "gimbal_lock",
    "entry_jacobian",
    "entry_jacobian_function",
    "angular_velocity_jacobian",
    "angular_velocity_jacobian_derived",
    "jacobian_determinant",
    "vee",
]

#: The default angle symbols: ``alpha, beta, gamma`` for the first, middle and third angle.
ALPHA, BETA, GAMMA = sp.symbols("alpha beta gamma", real=True)

_ELEMENTARY = {"x": rotation_x, "y": rotation_y, "z": rotation_z}
_UNIT = {"x": sp.Matrix([1, 0, 0]), "y": sp.Matrix([0, 1, 0]), "z": sp.Matrix([0, 0, 1])}


def euler_symbols():
    """The symbols ``(alpha, beta, gamma)`` (real) used when no angles are given.

    Returns
    -------
    tuple of 3 sympy.Symbol
        :data:`ALPHA`, :data:`BETA`, :data:`GAMMA`: the first, middle and third angle.
    """
    return ALPHA, BETA, GAMMA


def _angles(angles):
    if angles is None:
        return euler_symbols()
    angles = tuple(sp.sympify(a) for a in angles)
    if len(angles) != 3:
        raise ValueError(f"need three angles (first, middle, third), got {len(angles)}")
    return angles


def elementary_matrix(axis, angle):
    """``R_x``, ``R_y`` or ``R_z`` of ``angle`` for ``axis`` in ``'x', 'y', 'z'`` (any case).

    Parameters
    ----------
    axis : {"x", "y", "z", "X", "Y", "Z"}
        The rotation axis.
    angle : sympy.Expr or number
        Angle in radians.

    Returns
    -------
    sympy.Matrix, shape (3, 3)
        The elementary rotation (column vectors, right-handed).

    Raises
    ------
    ValueError
        If ``axis`` is not one of x, y, z.
    """
    try:
        return _ELEMENTARY[axis.lower()](angle)
    except (KeyError, AttributeError):
        raise ValueError(f"axis must be 'x', 'y' or 'z', got {axis!r}") from None


def euler_factors(seq, angles=None):
    """The three factors of the Euler matrix, left to right: ``[(axis, angle), ...]``.

    ``euler_matrix(seq) == R_{axis0}(angle0) R_{axis1}(angle1) R_{axis2}(angle2)``.
    For moving axes the factors are in the written order; for fixed axes reversed.

    Parameters
    ----------
    seq : str
        One of the 24 conventions, ``"xyz"`` (fixed axes) ... ``"ZXZ"`` (moving axes); see
        the module docstring.
    angles : sequence of 3 sympy.Expr or number, optional
        ``(a, b, c)`` in the written order, radians; default the symbols
        ``alpha, beta, gamma``.

    Returns
    -------
    list of 3 tuple (str, sympy.Expr)
        ``(axis, angle)`` of each factor, left to right, ``axis`` in lower case.

    Raises
    ------
    ValueError
        If ``seq`` is not a valid convention or ``angles`` does not have 3 entries.

    Examples
    --------
    >>> euler_factors("xyz")
    [('z', gamma), ('y', beta), ('x', alpha)]
    >>> euler_factors("XYZ")
    [('x', alpha), ('y', beta), ('z', gamma)]
    """
    _, intrinsic, _ = parse_euler_sequence(seq)
    a = _angles(angles)
    pairs = list(zip(seq.lower(), a))
    return pairs if intrinsic else pairs[::-1]


def euler_matrix(seq, angles=None):
    """The symbolic rotation matrix of Euler angles in convention ``seq`` (any of the 24).

    Parameters
    ----------
    seq : str
        One of the 24 conventions, ``"xyz"`` (fixed axes) ... ``"ZXZ"`` (moving axes); see
        the module docstring.
    angles : sequence of 3 sympy.Expr or number, optional
        ``(a, b, c)`` in the written order, radians; default the symbols
        ``alpha, beta, gamma``.

    Returns
    -------
    sympy.Matrix, shape (3, 3)
        Equal to :func:`kinlab.rotations.matrix_from_euler` entry by entry (column vectors).
    """
    M = sp.eye(3)
    for axis, ang in euler_factors(seq, angles):
        M = M * elementary_matrix(axis, ang)
    return M


def gimbal_lock_values(seq):
    """The middle angles at which ``seq`` locks: ``(-pi/2, pi/2)`` or, for proper Euler, ``(0, pi)``.

    Parameters
    ----------
    seq : str
        One of the 24 conventions, ``"xyz"`` (fixed axes) ... ``"ZXZ"`` (moving axes); see
        the module docstring.

    Returns
    -------
    tuple of 2 sympy.Expr
        The two lock values of the middle angle (radians), the positive one second.
    """
    _, _, proper = parse_euler_sequence(seq)
    return (sp.S(0), sp.pi) if proper else (-sp.pi / 2, sp.pi / 2)


@dataclass
class GimbalLock:
    """A gimbal lock of one convention, as returned by :func:`gimbal_lock`.

    Attributes
    ----------
    seq : str
        The convention.
    middle : sympy expression
        The middle angle at the lock.
    matrix : sympy.Matrix
        The Euler matrix with the middle angle substituted, entries simplified.
    sign : int
        ``+1`` or ``-1``: the matrix depends on ``a + sign * c`` only (``a``, ``c`` the
        first and third written angles).
    combination : sympy expression
        The surviving combination, the angle of the left-most factor: ``t1 + s t3``
        (for fixed axes ``c + s a``, for moving axes ``a + s c``).
    outer_axis : str
        Axis of the left-most factor (``'x'``, ``'y'``, ``'z'``).
    middle_axis : str
        Axis of the middle factor.
    factored : sympy.Matrix
        ``R_outer(combination) R_middle(middle)``; equal to :attr:`matrix`.
    factored_latex : str
        The factorisation written as a product, e.g. ``R_z(gamma - alpha) R_y(pi/2)``.
    """

    seq: str
    middle: sp.Expr
    matrix: sp.Matrix
    sign: int
    combination: sp.Expr
    outer_axis: str
    middle_axis: str
    factored: sp.Matrix
    factored_latex: str

    def is_equal(self):
        """True when ``matrix - factored`` simplifies to 0 (a symbolic proof).

        Returns
        -------
        bool
            False also when sympy cannot show the difference is zero.
        """
        D = (self.matrix - self.factored).applyfunc(lambda e: sp.simplify(sp.expand_trig(e)))
        return all(e == 0 for e in D)


def gimbal_lock(seq, middle=None, angles=None, simplify=True):
    """The gimbal lock of ``seq`` at middle angle ``middle`` (default: the positive lock).

    Parameters
    ----------
    seq : str
        Any of the 24 conventions.
    middle : sympy expression, optional
        One of :func:`gimbal_lock_values`; default the second one, ``pi/2`` (Tait-Bryan)
        or ``pi`` (proper Euler).
    angles : (a, c) symbols, optional
        The first and third angle (default ``alpha, gamma``).
    simplify : bool, default True
        Simplify the entries of :attr:`GimbalLock.matrix` (``trigsimp``).

    Returns
    -------
    GimbalLock
        The locked matrix, the surviving combination of the outer angles and the
        factorisation.

    Raises
    ------
    ValueError
        When ``middle`` is not a lock of ``seq``.

    Examples
    --------
    >>> lock = gimbal_lock("xyz")             # fixed x-y-z at beta = 90 deg
    >>> lock.combination, lock.sign
    (-alpha + gamma, -1)
    """
    locks = gimbal_lock_values(seq)
    if middle is None:
        middle = locks[1]
    middle = sp.nsimplify(sp.sympify(middle), [sp.pi])
    if not any(sp.simplify(middle - v) == 0 for v in locks):
        raise ValueError(f"{seq!r} locks only at the middle angle {', '.join(map(str, locks))}"
                         f" (radians), not at {middle}")
    a, c = (ALPHA, GAMMA) if angles is None else tuple(sp.sympify(x) for x in angles)
    factors = euler_factors(seq, (a, middle, c))
    (p, t1), (q, _), (r, t3) = factors
    # R_q(b0) e_r = s e_p
    image = elementary_matrix(q, middle) * _UNIT[r]
    s = int(sp.simplify(image.dot(_UNIT[p])))
    if s not in (1, -1):  # cannot happen for a genuine lock
        raise ValueError(f"{seq!r} at {middle}: the third axis does not line up with the first")
    comb = sp.expand(t1 + s * t3)
    M = euler_matrix(seq, (a, middle, c))
    if simplify:
        M = M.applyfunc(lambda e: sp.trigsimp(sp.expand_trig(e)))
        M = M.applyfunc(sp.trigsimp)
    factored = elementary_matrix(p, comb) * elementary_matrix(q, middle)
    latex = rf"R_{{{p}}}({sp.latex(comb)}) R_{{{q}}}({sp.latex(middle)})"
    return GimbalLock(seq=seq, middle=middle, matrix=M, sign=s, combination=comb, outer_axis=p,
                      middle_axis=q, factored=factored, factored_latex=latex)


def _vec9(M):
    return sp.Matrix(9, 1, list(M))


def entry_jacobian(seq, angles=None):
    r"""The 9x3 Jacobian :math:`\partial\,\mathrm{vec}(M) / \partial(a, b, c)`.

    Rows are the entries of the matrix row by row (``M[0,0], M[0,1], ..., M[2,2]``),
    columns the written angles. Its rank is 3 away from gimbal lock and 2 at the lock.

    Parameters
    ----------
    seq : str
        One of the 24 conventions, ``"xyz"`` (fixed axes) ... ``"ZXZ"`` (moving axes); see
        the module docstring.
    angles : sequence of 3 sympy.Symbol, optional
        ``(a, b, c)`` in the written order; default ``alpha, beta, gamma``. They must be
        symbols (the result is differentiated by them).

    Returns
    -------
    sympy.Matrix, shape (9, 3)
        The Jacobian.

    Raises
    ------
    ValueError
        If ``angles`` are not three symbols.
    """
    a = _angles(angles)
    if not all(isinstance(x, sp.Symbol) for x in a):
        raise ValueError("entry_jacobian needs three symbols to differentiate by")
    return _vec9(euler_matrix(seq, a)).jacobian(list(a))


def entry_jacobian_function(seq):
    """A vectorised NumPy function ``f(a, b, c) -> (..., 9, 3)`` of :func:`entry_jacobian`.

    The angles broadcast against each other (radians).

    Parameters
    ----------
    seq : str
        One of the 24 conventions, ``"xyz"`` (fixed axes) ... ``"ZXZ"`` (moving axes); see
        the module docstring.

    Returns
    -------
    callable
        ``jac(a, b, c)`` taking array_like angles of broadcastable shapes ``(...)`` and
        returning an ndarray, shape (..., 9, 3).
    """
    a, b, c = euler_symbols()
    J = entry_jacobian(seq, (a, b, c))
    f = sp.lambdify((a, b, c), list(J), modules="numpy")

    def jac(a_, b_, c_):
        """Entry Jacobian at angles ``(a_, b_, c_)`` (radians).

        Parameters
        ----------
        a_, b_, c_ : array_like, shape (...)
            The three written angles, broadcast against each other.

        Returns
        -------
        ndarray, shape (..., 9, 3)
            The Jacobian at each angle triple.
        """
        a_, b_, c_ = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (a_, b_, c_)))
        vals = [np.broadcast_to(np.asarray(v, dtype=float), a_.shape) for v in f(a_, b_, c_)]
        return np.stack(vals, axis=-1).reshape(a_.shape + (9, 3))

    jac.__doc__ = f"Entry Jacobian (9x3) of Euler convention {seq!r} at angles (a, b, c) in radians."
    return jac


def vee(W):
    """The vector ``w`` of a skew-symmetric matrix ``W = [w]_x`` (sympy 3x1).

    Parameters
    ----------
    W : sympy.Matrix, shape (3, 3)
        A skew-symmetric matrix (not checked; entries ``W[2, 1], W[0, 2], W[1, 0]`` are read).

    Returns
    -------
    sympy.Matrix, shape (3, 1)
        ``w`` with ``W v = w x v``.
    """
    return sp.Matrix([W[2, 1], W[0, 2], W[1, 0]])


def _index_of_written(seq):
    """Positions (in the written order a, b, c) of the factors, left to right."""
    _, intrinsic, _ = parse_euler_sequence(seq)
    return (0, 1, 2) if intrinsic else (2, 1, 0)


def angular_velocity_jacobian(seq, frame="world", angles=None):
    r"""The 3x3 ``J`` with :math:`\omega = J\,(\dot a, \dot b, \dot c)^\mathsf{T}`.

    For ``M = F_1 F_2 F_3`` with factors ``F_i = R_{e_i}(t_i)`` the world-frame angular
    velocity is :math:`\omega = \dot t_1 e_1 + \dot t_2 F_1 e_2 + \dot t_3 F_1 F_2 e_3`
    (each rate turns about its axis as placed by the factors to its left); the body
    frame one is :math:`M^\mathsf{T}\omega`. Columns are in the written order (a, b, c).

    Parameters
    ----------
    seq : str
        One of the 24 conventions, ``"xyz"`` (fixed axes) ... ``"ZXZ"`` (moving axes); see
        the module docstring.
    frame : {"world", "body"}, default "world"
        Express :math:`\omega` in world (fixed) or body (moving) coordinates.
    angles : sequence of 3 sympy.Expr or number, optional
        ``(a, b, c)`` in the written order, radians; default the symbols
        ``alpha, beta, gamma``.

    Returns
    -------
    sympy.Matrix, shape (3, 3)
        ``J``; columns in the written order (a, b, c).

    Raises
    ------
    ValueError
        If ``frame`` is neither ``"world"`` nor ``"body"``.
    """
    if frame not in ("world", "body"):
        raise ValueError(f"frame must be 'world' or 'body', got {frame!r}")
    a = _angles(angles)
    factors = euler_factors(seq, a)
    cols = []
    left = sp.eye(3)
    for axis, ang in factors:
        cols.append(left * _UNIT[axis])
        left = left * elementary_matrix(axis, ang)
    if frame == "body":
        Mt = left.T
        cols = [(Mt * col).applyfunc(lambda e: sp.trigsimp(sp.expand(e))) for col in cols]
    order = _index_of_written(seq)
    J = sp.zeros(3, 3)
    for k, col in zip(order, cols):
        J[:, k] = col
    return J


def angular_velocity_jacobian_derived(seq, frame="world", angles=None):
    r"""The same ``J`` derived from the matrix: column ``i`` is
    :math:`\mathrm{vee}(\partial_i M\,M^\mathsf{T})` (world) or
    :math:`\mathrm{vee}(M^\mathsf{T}\partial_i M)` (body), simplified.

    Slower than :func:`angular_velocity_jacobian`; used to check it.

    Parameters
    ----------
    seq : str
        One of the 24 conventions, ``"xyz"`` (fixed axes) ... ``"ZXZ"`` (moving axes); see
        the module docstring.
    frame : {"world", "body"}, default "world"
        Express :math:`\omega` in world (fixed) or body (moving) coordinates.
    angles : sequence of 3 sympy.Symbol, optional
        ``(a, b, c)`` in the written order; default ``alpha, beta, gamma``. They must be
        symbols (the result is differentiated by them).

    Returns
    -------
    sympy.Matrix, shape (3, 3)
        ``J``; columns in the written order (a, b, c).

    Raises
    ------
    ValueError
        If ``frame`` is neither ``"world"`` nor ``"body"``.
    """
    if frame not in ("world", "body"):
        raise ValueError(f"frame must be 'world' or 'body', got {frame!r}")
    a = _angles(angles)
    M = euler_matrix(seq, a)
    J = sp.zeros(3, 3)
    for k, x in enumerate(a):
        dM = M.diff(x)
        W = dM * M.T if frame == "world" else M.T * dM
        J[:, k] = vee(W).applyfunc(lambda e: sp.trigsimp(sp.simplify(e)))
    return J


def jacobian_determinant(seq, frame="world", angles=None):
    r"""``det J`` of :func:`angular_velocity_jacobian`, simplified.

    It is :math:`\pm\cos b` for Tait-Bryan orders and :math:`\pm\sin b` for proper Euler
    orders: zero exactly at the gimbal locks. (Same in both frames: ``det M = 1``.)

    Parameters
    ----------
    seq : str
        One of the 24 conventions, ``"xyz"`` (fixed axes) ... ``"ZXZ"`` (moving axes); see
        the module docstring.
    frame : {"world", "body"}, default "world"
        Express :math:`\omega` in world (fixed) or body (moving) coordinates.
    angles : sequence of 3 sympy.Expr or number, optional
        ``(a, b, c)`` in the written order, radians; default the symbols
        ``alpha, beta, gamma``.

    Returns
    -------
    sympy.Expr
        The simplified determinant.
    """
    return sp.trigsimp(sp.simplify(angular_velocity_jacobian(seq, frame, angles).det()))
