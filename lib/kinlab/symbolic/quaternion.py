r"""Quaternion algebra in sympy, built from Hamilton's rules (notebook 07).

Nothing about the product is assumed. The only input is Hamilton's rules

.. math:: i^2 = j^2 = k^2 = ijk = -1

(with real numbers commuting with everything). :func:`derive_unit_product` derives each
product of two of the units :math:`1, i, j, k` by rewriting words with those four rules
only (a breadth-first search over words, so the derivation found is a shortest one);
:func:`multiplication_table` collects the results; :class:`Quat` multiplies two general
quaternions :math:`s + xi + yj + zk` by distributing over that derived table. The
lecture's product formula :func:`hamilton_product_formula` is then a *result* to be
compared, and :func:`to_sympy` cross-checks against ``sympy.algebras.Quaternion``.

Conventions as in :mod:`kinlab.quaternions`: a quaternion is ``[s, x, y, z]``, the
lecture's ``[s, v]``; rotating a vector is :math:`v' = q\,[0, v]\,q^{-1}`; matrices act on
column vectors. :func:`matrix_from_quaternion` expands :math:`q\,[0, v]\,q^{-1}` into the
rotation matrix; :func:`handout_quaternion_matrix` is the matrix printed on the slide
(the transpose, with a typo in entry (2, 3)), kept for comparison.

Examples
--------
>>> from kinlab.symbolic import Quat, quaternion_symbols
>>> i, j, k = Quat(0, 1, 0, 0), Quat(0, 0, 1, 0), Quat(0, 0, 0, 1)
>>> (i * j).components == k.components
True
>>> (j * i).components == (-k).components
True
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from functools import lru_cache
from typing import Dict, Tuple

import sympy as sp
from sympy.algebras.quaternion import Quaternion

__all__ = [
    "UNITS",
    "HAMILTON_RULES",
    "hamilton_rules",
    "Derivation",
    "derive_unit_product",
    "multiplication_table",
    "multiplication_table_matrix",
    "Quat",
    "quaternion_symbols",
    "vector_symbols",
    "pure",
    "dot3",
    "cross3",
    "hamilton_product_formula",
    "quaternion_from_axis_angle",
    "unit_constraint",
    "rotate_vector",
    "sandwich_matrix",
    "matrix_from_quaternion",
    "handout_quaternion_matrix",
    "slerp_weights",
    "to_sympy",
    "from_sympy",
]

#: The four basis units, in the order of the components ``[s, x, y, z]``.
UNITS = ("1", "i", "j", "k")

#: Hamilton's rules as words over ``i, j, k`` that equal -1.
HAMILTON_RULES = ("ii", "jj", "kk", "ijk")

_UNIT_INDEX = {u: n for n, u in enumerate(UNITS)}


def hamilton_rules():
    """Hamilton's rules as sympy equations in non-commuting symbols ``i, j, k`` (for display).

    Returns
    -------
    list of sympy.Eq
        ``i**2 = -1``, ``j**2 = -1``, ``k**2 = -1`` and ``i*j*k = -1``.
    """
    i, j, k = sp.symbols("i j k", commutative=False)
    return [sp.Eq(i**2, -1), sp.Eq(j**2, -1), sp.Eq(k**2, -1), sp.Eq(i * j * k, -1)]


# --------------------------------------------------------------------------------------
# Deriving the table of units from the rules
# --------------------------------------------------------------------------------------

def _word_latex(sign, word):
    body = " ".join(word) if word else "1"
    return ("-" if sign < 0 else "") + body


@dataclass(frozen=True)
class Derivation:
    """A chain of equal signed words from ``a b`` to a single signed unit.

    Attributes
    ----------
    a, b : str
        The units multiplied (``"i"``, ``"j"``, ``"k"``).
    steps : tuple of (int, str, str)
        ``(sign, word, reason)``: the signed word after each step and the rule used to get
        there (the first step's reason is empty). Every step applies one of Hamilton's
        rules once, either contracting a word equal to -1 (``"i j k = -1"``) or inserting
        ``1 = -(that word)``; signs are real and move freely.
    """

    a: str
    b: str
    steps: Tuple[Tuple[int, str, str], ...]

    @property
    def result(self) -> Tuple[int, str]:
        """``(sign, unit)`` with ``a b = sign * unit`` (``unit`` is ``"1"`` for a real).

        Returns
        -------
        tuple (int, str)
            ``sign`` is +1 or -1, ``unit`` one of ``"1"``, ``"i"``, ``"j"``, ``"k"``.
        """
        sign, word, _ = self.steps[-1]
        return sign, (word or "1")

    def latex(self) -> str:
        """The chain as LaTeX (an ``aligned`` block, one step per line with its rule).

        Returns
        -------
        str
            LaTeX source without surrounding ``$``.
        """
        head = _word_latex(*self.steps[0][:2])
        rows = []
        for sign, word, why in self.steps[1:]:
            rows.append(f"&= {_word_latex(sign, word)}" + r"\qquad\text{(" + why + ")}")
        rows[0] = head + " " + rows[0]
        return r"\begin{aligned}" + r" \\ ".join(rows) + r"\end{aligned}"

    def _repr_latex_(self):
        return "$\\displaystyle " + self.latex() + "$"

    def __str__(self):
        parts = [_word_latex(*self.steps[0][:2]).replace(" ", "")]
        for sign, word, why in self.steps[1:]:
            parts.append(f"= {_word_latex(sign, word).replace(' ', '')}   [{why}]")
        return "\n".join(parts)


def _moves(sign, word):
    for r in HAMILTON_RULES:
        p = word.find(r)
        while p != -1:
            yield (-sign, word[:p] + word[p + len(r):]), f"{' '.join(r)} = -1"
            p = word.find(r, p + 1)
    for r in HAMILTON_RULES:
        for p in range(len(word) + 1):
            yield (-sign, word[:p] + r + word[p:]), f"1 = -{' '.join(r)}"


@lru_cache(maxsize=None)
def derive_unit_product(a, b, max_length=6):
    """Derive ``a b`` for units ``a, b`` in ``"ijk"`` from Hamilton's rules alone.

    A breadth-first search over signed words: each move applies one rule once, either
    replacing a sub-word ``ii``, ``jj``, ``kk`` or ``ijk`` by ``-1`` or inserting
    ``1 = -ii`` (and so on) anywhere. The first word of length at most one that is reached
    is the answer, and the path to it is a shortest derivation. Every move is valid in any
    algebra where the rules hold, so the result is forced by the rules.

    Parameters
    ----------
    a, b : {"i", "j", "k"}
        The two units, left and right factor.
    max_length : int, default 6
        Longest intermediate word searched.

    Returns
    -------
    Derivation
        The shortest chain of words from ``a b`` to a signed unit (results are cached).

    Raises
    ------
    ValueError
        If ``a`` or ``b`` is not one of ``"i"``, ``"j"``, ``"k"``.
    """
    if a not in "ijk" or b not in "ijk" or len(a) != 1 or len(b) != 1:
        raise ValueError(f"derive_unit_product multiplies two of 'i', 'j', 'k'; got {a!r}, {b!r}")
    start = (1, a + b)
    parent = {start: None}
    queue = deque([start])
    while queue:
        state = queue.popleft()
        if len(state[1]) <= 1:
            steps = []
            while state is not None:
                prev = parent[state]
                steps.append((state[0], state[1], prev[1] if prev else ""))
                state = prev[0] if prev else None
            return Derivation(a, b, tuple(reversed(steps)))
        for nxt, why in _moves(*state):
            if len(nxt[1]) <= max_length and nxt not in parent:
                parent[nxt] = (state, why)
                queue.append(nxt)
    raise RuntimeError(f"no derivation of {a}{b} within words of length {max_length}")  # pragma: no cover


@lru_cache(maxsize=None)
def _table():
    table = {}
    for a in UNITS:
        for b in UNITS:
            if a == "1":
                table[a, b] = (1, b)
            elif b == "1":
                table[a, b] = (1, a)
            else:
                table[a, b] = derive_unit_product(a, b).result
    return table


def multiplication_table() -> Dict[Tuple[str, str], Tuple[int, str]]:
    """``{(a, b): (sign, c)}`` with ``a b = sign * c`` for the units ``1, i, j, k``.

    The products of ``i, j, k`` come from :func:`derive_unit_product` (``1`` is the
    identity by definition).

    Returns
    -------
    dict
        16 entries ``{(a, b): (sign, c)}``, with ``a, b, c`` in :data:`UNITS` and ``sign``
        +1 or -1 (a fresh copy; changing it does not change the table used by :class:`Quat`).
    """
    return dict(_table())


def multiplication_table_matrix():
    """The table as a 4x4 sympy matrix of non-commuting symbols (row ``a``, column ``b``: ``a b``).

    Returns
    -------
    sympy.Matrix, shape (4, 4)
        Entry ``(r, c)`` is the product ``UNITS[r] UNITS[c]`` as ``±1`` or ``±i``, ``±j``,
        ``±k`` (non-commuting ``sympy.Symbol``).
    """
    sym = {"1": sp.Integer(1)}
    sym.update(zip("ijk", sp.symbols("i j k", commutative=False)))
    t = _table()
    return sp.Matrix(4, 4, lambda r, c: t[UNITS[r], UNITS[c]][0] * sym[t[UNITS[r], UNITS[c]][1]])


# --------------------------------------------------------------------------------------
# General quaternions
# --------------------------------------------------------------------------------------

def _sym(x):
    return sp.sympify(x)


class Quat:
    r"""A symbolic quaternion :math:`s + x\,i + y\,j + z\,k` with sympy components.

    The product ``p * q`` distributes over the components and multiplies the units with
    the table derived from Hamilton's rules (:func:`multiplication_table`); nothing else
    about quaternions is built in. Real numbers and sympy expressions multiply
    component-wise (``2 * q``, ``q / n``). ``==`` is structural; use :meth:`equals` for
    mathematical equality.

    Displays as the lecture's ``[s, (x, y, z)]``.

    Parameters
    ----------
    s, x, y, z : sympy.Expr or number, default 0
        The components (``sympify``-ed): scalar part ``s`` and vector part ``(x, y, z)``,
        in the order ``[s, x, y, z]``.

    Attributes
    ----------
    components : tuple of 4 sympy.Expr
        ``(s, x, y, z)``.
    """

    __slots__ = ("components",)

    def __init__(self, s=0, x=0, y=0, z=0):
        self.components = tuple(_sym(c) for c in (s, x, y, z))

    # -- parts ---------------------------------------------------------------------
    @property
    def s(self):
        """The scalar part.

        Returns
        -------
        sympy.Expr
            ``s``.
        """
        return self.components[0]

    @property
    def v(self):
        """The vector part as a 3x1 sympy matrix.

        Returns
        -------
        sympy.Matrix, shape (3, 1)
            ``(x, y, z)``.
        """
        return sp.Matrix(self.components[1:])

    def as_matrix(self):
        """The components ``[s, x, y, z]`` as a 4x1 sympy matrix.

        Returns
        -------
        sympy.Matrix, shape (4, 1)
            ``(s, x, y, z)``.
        """
        return sp.Matrix(self.components)

    # -- arithmetic ----------------------------------------------------------------
    def __add__(self, other):
        other = _as_quat(other)
        return Quat(*(a + b for a, b in zip(self.components, other.components)))

    __radd__ = __add__

    def __neg__(self):
        return Quat(*(-a for a in self.components))

    def __sub__(self, other):
        return self + (-_as_quat(other))

    def __rsub__(self, other):
        return _as_quat(other) - self

    def __mul__(self, other):
        if not isinstance(other, Quat):
            other = _sym(other)
            return Quat(*(a * other for a in self.components))
        out = [sp.Integer(0)] * 4
        table = _table()
        for ia, a in enumerate(UNITS):
            pa = self.components[ia]
            if pa == 0:
                continue
            for ib, b in enumerate(UNITS):
                qb = other.components[ib]
                if qb == 0:
                    continue
                sign, c = table[a, b]
                out[_UNIT_INDEX[c]] += sign * pa * qb
        return Quat(*out)

    def __rmul__(self, other):
        other = _sym(other)  # a real (or sympy scalar) on the left commutes
        return Quat(*(other * a for a in self.components))

    def __truediv__(self, other):
        if isinstance(other, Quat):
            raise TypeError("divide by a quaternion explicitly: p * q.inverse() or q.inverse() * p")
        return Quat(*(a / _sym(other) for a in self.components))

    # -- the lecture's operations --------------------------------------------------
    def conjugate(self):
        """:math:`\\bar q = [s, -v]`.

        Returns
        -------
        Quat
            The conjugate.
        """
        s, x, y, z = self.components
        return Quat(s, -x, -y, -z)

    def norm2(self):
        """:math:`\\|q\\|^2 = s^2 + x^2 + y^2 + z^2`.

        Returns
        -------
        sympy.Expr
            The squared norm (unsimplified).
        """
        return sum(c**2 for c in self.components)

    def norm(self):
        """:math:`\\|q\\|`.

        Returns
        -------
        sympy.Expr
            ``sqrt(norm2())``.
        """
        return sp.sqrt(self.norm2())

    def inverse(self):
        """:math:`q^{-1} = \\bar q / \\|q\\|^2` (the lecture's ``(1/||q||)^2 [s, -v]``).

        Returns
        -------
        Quat
            The inverse (valid for non-zero ``q``; no check is made).
        """
        return self.conjugate() / self.norm2()

    def dot(self, other):
        """Four-dimensional dot product ``p . q``.

        Parameters
        ----------
        other : Quat or sympy.Expr or number
            The other quaternion (a scalar ``a`` is read as ``[a, 0]``).

        Returns
        -------
        sympy.Expr
            :math:`s_1 s_2 + x_1 x_2 + y_1 y_2 + z_1 z_2`.
        """
        return sum(a * b for a, b in zip(self.components, _as_quat(other).components))

    # -- sympy plumbing ------------------------------------------------------------
    def applyfunc(self, f):
        """Apply ``f`` to each component.

        Parameters
        ----------
        f : callable
            Maps a sympy expression to a sympy expression.

        Returns
        -------
        Quat
            ``Quat(f(s), f(x), f(y), f(z))``.
        """
        return Quat(*(f(c) for c in self.components))

    def expand(self, **kwargs):
        """Component-wise ``sympy.expand``.

        Parameters
        ----------
        **kwargs
            Passed to ``sympy.expand`` (hints such as ``trig=True``).

        Returns
        -------
        Quat
            The expanded quaternion.
        """
        return self.applyfunc(lambda c: sp.expand(c, **kwargs))

    def simplify(self):
        """Component-wise ``sympy.simplify``.

        Returns
        -------
        Quat
            The simplified quaternion.
        """
        return self.applyfunc(sp.simplify)

    def factor(self):
        """Component-wise ``sympy.factor``.

        Returns
        -------
        Quat
            The factored quaternion.
        """
        return self.applyfunc(sp.factor)

    def subs(self, *args, **kwargs):
        """Component-wise ``subs``.

        Parameters
        ----------
        *args, **kwargs
            Passed to ``sympy.Expr.subs`` of each component (``old, new`` or a dict).

        Returns
        -------
        Quat
            The quaternion with the substitution made.
        """
        return self.applyfunc(lambda c: c.subs(*args, **kwargs))

    def is_zero(self):
        """True when every component simplifies to exactly 0.

        Returns
        -------
        bool
            False also when sympy cannot prove a component zero.
        """
        return all(sp.simplify(sp.expand(c)) == 0 for c in self.components)

    def equals(self, other):
        """Mathematical equality (the difference simplifies to 0).

        Parameters
        ----------
        other : Quat or sympy.Expr or number
            The quaternion to compare with (a scalar ``a`` is read as ``[a, 0]``).

        Returns
        -------
        bool
            True if ``self - other`` :meth:`is_zero`.
        """
        return (self - _as_quat(other)).is_zero()

    def __eq__(self, other):
        return isinstance(other, Quat) and self.components == other.components

    def __hash__(self):
        return hash(self.components)

    def latex(self):
        """The lecture's notation ``[s, (x, y, z)]`` as LaTeX.

        Returns
        -------
        str
            LaTeX source without surrounding ``$``.
        """
        s, x, y, z = (sp.latex(c) for c in self.components)
        return rf"\left[{s},\ \left({x},\ {y},\ {z}\right)\right]"

    def _repr_latex_(self):
        return "$\\displaystyle " + self.latex() + "$"

    def __repr__(self):
        return "Quat({}, {}, {}, {})".format(*self.components)


def _as_quat(x):
    return x if isinstance(x, Quat) else Quat(x)


def quaternion_symbols(suffix="", names=("s", "x", "y", "z"), real=True):
    """A general quaternion of real symbols, e.g. ``quaternion_symbols("1")`` is ``[s1, (x1, y1, z1)]``.

    Parameters
    ----------
    suffix : str, default ""
        Appended to each name.
    names : sequence of 4 str, default ("s", "x", "y", "z")
        Names of the components ``[s, x, y, z]``.
    real : bool, default True
        Make the symbols real.

    Returns
    -------
    Quat
        A quaternion whose components are the four ``sympy.Symbol``.
    """
    syms = sp.symbols(" ".join(f"{n}{suffix}" for n in names), real=real)
    return Quat(*syms)


def vector_symbols(name="v", components=("x", "y", "z"), real=True):
    """A 3x1 sympy matrix of real symbols ``name_x, name_y, name_z``.

    Parameters
    ----------
    name : str, default "v"
        Base name of the symbols.
    components : sequence of str, default ("x", "y", "z")
        Subscripts, one symbol each.
    real : bool, default True
        Make the symbols real.

    Returns
    -------
    sympy.Matrix, shape (len(components), 1)
        The column of symbols ``name_c``.
    """
    return sp.Matrix(sp.symbols(" ".join(f"{name}_{c}" for c in components), real=real))


def pure(v):
    """The pure quaternion ``[0, v]`` of a 3-vector (how the lecture writes a point).

    Parameters
    ----------
    v : sequence of 3 sympy.Expr or number
        The vector (a list, tuple or 3x1 ``sympy.Matrix``).

    Returns
    -------
    Quat
        ``[0, v]``.

    Raises
    ------
    ValueError
        If ``v`` does not have 3 components.
    """
    v = list(v)
    if len(v) != 3:
        raise ValueError(f"pure needs a 3-vector, got {len(v)} components")
    return Quat(0, *v)


def dot3(u, v):
    """Dot product of two 3-vectors (sympy).

    Parameters
    ----------
    u, v : sequence of 3 sympy.Expr or number
        The vectors (lists, tuples or 3x1 ``sympy.Matrix``).

    Returns
    -------
    sympy.Expr
        :math:`u \\cdot v`.
    """
    return sum(a * b for a, b in zip(u, v))


def cross3(u, v):
    """Cross product of two 3-vectors, as a 3x1 sympy matrix.

    Parameters
    ----------
    u, v : sequence of 3 sympy.Expr or number
        The vectors (lists, tuples or 3x1 ``sympy.Matrix``).

    Returns
    -------
    sympy.Matrix, shape (3, 1)
        :math:`u \\times v` (right-handed).
    """
    u, v = list(u), list(v)
    return sp.Matrix([u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]])


def hamilton_product_formula(p, q):
    r"""The lecture's formula :math:`[s_1 s_2 - v_1\cdot v_2,\ s_1 v_2 + s_2 v_1 + v_1\times v_2]`.

    Written with dot and cross products, not with the unit table, so comparing it with
    ``p * q`` checks the slide.

    Parameters
    ----------
    p, q : Quat or sympy.Expr or number
        The left and right factor (a scalar ``a`` is read as ``[a, 0]``).

    Returns
    -------
    Quat
        The product ``p q`` by the lecture's formula.
    """
    p, q = _as_quat(p), _as_quat(q)
    v = p.s * q.v + q.s * p.v + cross3(p.v, q.v)
    return Quat(p.s * q.s - dot3(p.v, q.v), *v)


def quaternion_from_axis_angle(axis, angle):
    r"""The slide's :math:`\mathrm{Rot}_{\theta, n} = [\cos\frac\theta2, \sin\frac\theta2\,n]`, axis used as given.

    The axis is **not** normalised (that is the point of the unit-axis discussion):
    the result is a unit quaternion only when ``|axis| = 1``.

    Parameters
    ----------
    axis : sequence of 3 sympy.Expr or number
        The rotation axis ``n``, used as given.
    angle : sympy.Expr or number
        The angle :math:`\theta` in radians.

    Returns
    -------
    Quat
        :math:`[\cos\frac\theta2, \sin\frac\theta2\,n]`.

    Raises
    ------
    ValueError
        If ``axis`` does not have 3 components.
    """
    axis = list(axis)
    if len(axis) != 3:
        raise ValueError(f"axis must have 3 components, got {len(axis)}")
    h = _sym(angle) / 2
    return Quat(sp.cos(h), *(sp.sin(h) * a for a in axis))


def unit_constraint(q):
    """Substitution ``{s**2: 1 - x**2 - y**2 - z**2}`` expressing ``|q| = 1`` (``q`` of symbols).

    Parameters
    ----------
    q : Quat
        A quaternion whose scalar part is a ``sympy.Symbol``.

    Returns
    -------
    dict
        ``{s**2: 1 - x**2 - y**2 - z**2}``, for ``Expr.subs``.

    Raises
    ------
    ValueError
        If the scalar part of ``q`` is not a symbol.
    """
    s, x, y, z = q.components
    if not isinstance(s, sp.Symbol):
        raise ValueError("unit_constraint needs a quaternion whose scalar part is a symbol")
    return {s**2: 1 - x**2 - y**2 - z**2}


def rotate_vector(q, v, inverse="inverse"):
    r""":math:`q\,[0, v]\,q^{-1}` as a :class:`Quat` (expanded).

    Parameters
    ----------
    q : Quat or sympy.Expr or number
        The rotation quaternion (non-zero).
    v : sequence of 3 sympy expressions
        The vector to rotate.
    inverse : {"inverse", "conjugate"}
        What to put on the right: :math:`q^{-1}` (the lecture, correct for any
        non-zero ``q``), or :math:`\bar q` (what formulas written for unit quaternions
        do; for non-unit ``q`` that also scales by :math:`\|q\|^2`).

    Returns
    -------
    Quat
        :math:`q\,[0, v]\,q^{-1}` (or with :math:`\bar q`), each component expanded and
        put over a common denominator; the rotated vector is its vector part ``.v``.

    Raises
    ------
    ValueError
        If ``inverse`` is neither ``"inverse"`` nor ``"conjugate"``.
    """
    q = _as_quat(q)
    right = {"inverse": q.inverse, "conjugate": q.conjugate}.get(inverse)
    if right is None:
        raise ValueError(f"inverse must be 'inverse' or 'conjugate', got {inverse!r}")
    return (q * pure(v) * right()).applyfunc(lambda c: sp.together(sp.expand(c)))


def sandwich_matrix(q):
    r"""The matrix of :math:`v \mapsto q\,[0, v]\,\bar q` (polynomial in the components).

    Equal to :math:`\|q\|^2 R(q)`; quadratic in ``q``, so ``q`` and ``-q`` give the same
    matrix, and the homogeneous identity ``sandwich(q2 q1) = sandwich(q2) sandwich(q1)``
    holds for all quaternions.

    Parameters
    ----------
    q : Quat or sympy.Expr or number
        Any quaternion (need not be unit).

    Returns
    -------
    sympy.Matrix, shape (3, 3)
        The expanded matrix, for column vectors.
    """
    q = _as_quat(q)
    X, Y, Z = sp.symbols("_X _Y _Z", real=True)
    w = (q * pure((X, Y, Z)) * q.conjugate()).expand()
    vec = sp.Matrix(w.components[1:])
    return vec.jacobian([X, Y, Z]).applyfunc(sp.expand)


def matrix_from_quaternion(q, unit=True):
    r"""The rotation matrix of ``q``, derived by expanding :math:`q\,[0, v]\,q^{-1}`.

    Parameters
    ----------
    q : Quat
        Components as symbols (or expressions).
    unit : bool
        Use :math:`|q| = 1`: the inverse is the conjugate, and on the diagonal
        :math:`s^2` is replaced by :math:`1 - x^2 - y^2 - z^2`, giving the familiar
        :math:`1 - 2b^2 - 2c^2` form (needs the scalar part to be a symbol). With
        ``unit=False`` the result is the sandwich matrix divided by :math:`\|q\|^2`,
        valid for any non-zero ``q``.

    Returns
    -------
    sympy.Matrix, shape (3, 3)
        The rotation matrix, for column vectors (``v' = R v``).

    Raises
    ------
    ValueError
        With ``unit=True``, if the scalar part of ``q`` is not a symbol
        (:func:`unit_constraint`).
    """
    q = _as_quat(q)
    M = sandwich_matrix(q)
    if not unit:
        return M / q.norm2()
    sub = unit_constraint(q)
    return M.applyfunc(lambda e: sp.expand(e.subs(sub)))


def handout_quaternion_matrix(q):
    r"""The matrix printed on the handout's "Quaternion Rotation" slide, exactly as printed.

    .. math:: \begin{bmatrix} 1-2b^2-2c^2 & 2ab+2sc & 2ac-2sb\\
              2ab-2sc & 1-2a^2-2c^2 & 2bc+2sc\\ 2ac+2sb & 2bc-2sa & 1-2a^2-2b^2\end{bmatrix}

    for ``q = [s, a, b, c]``. It is the transpose of :func:`matrix_from_quaternion`, and
    entry (2, 3) (row 2, column 3, counting from 1) has ``2sc`` where ``2sa`` belongs.

    Parameters
    ----------
    q : Quat or sympy.Expr or number
        ``[s, a, b, c]``.

    Returns
    -------
    sympy.Matrix, shape (3, 3)
        The matrix as printed (typo included).
    """
    s, a, b, c = _as_quat(q).components
    return sp.Matrix([
        [1 - 2 * b**2 - 2 * c**2, 2 * a * b + 2 * s * c, 2 * a * c - 2 * s * b],
        [2 * a * b - 2 * s * c, 1 - 2 * a**2 - 2 * c**2, 2 * b * c + 2 * s * c],
        [2 * a * c + 2 * s * b, 2 * b * c - 2 * s * a, 1 - 2 * a**2 - 2 * b**2],
    ])


def slerp_weights(u, omega):
    r"""The slerp weights :math:`\left(\frac{\sin((1-u)\Omega)}{\sin\Omega}, \frac{\sin(u\Omega)}{\sin\Omega}\right)`.

    Parameters
    ----------
    u : sympy.Expr or number
        The interpolation parameter (0 at the start, 1 at the end).
    omega : sympy.Expr or number
        The angle :math:`\Omega` between the two quaternions (radians, in 4-D).

    Returns
    -------
    tuple of 2 sympy.Expr
        The weights of the start and of the end quaternion.
    """
    u, omega = _sym(u), _sym(omega)
    return sp.sin((1 - u) * omega) / sp.sin(omega), sp.sin(u * omega) / sp.sin(omega)


def to_sympy(q):
    """The same quaternion as a ``sympy.algebras.Quaternion`` (for cross-checks).

    Parameters
    ----------
    q : Quat or sympy.Expr or number
        The quaternion ``[s, x, y, z]``.

    Returns
    -------
    sympy.algebras.Quaternion
        ``Quaternion(s, x, y, z)``.
    """
    return Quaternion(*_as_quat(q).components)


def from_sympy(Q):
    """A :class:`Quat` from a ``sympy.algebras.Quaternion``.

    Parameters
    ----------
    Q : sympy.algebras.Quaternion
        The quaternion ``a + b i + c j + d k``.

    Returns
    -------
    Quat
        ``Quat(Q.a, Q.b, Q.c, Q.d)``.
    """
    return Quat(Q.a, Q.b, Q.c, Q.d)
