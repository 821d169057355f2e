r"""What each rotation operation costs, counted from its formula (notebook 09).

Timings depend on the machine; operation counts do not. Each operation of the
"choose the representation by task" table is written here as sympy expressions of
generic symbols (the same formulas as the numeric code in :mod:`kinlab.rotations`,
:mod:`kinlab.quaternions` and :mod:`kinlab.interpolation`), common subexpressions are
shared (``sympy.cse``, as any careful implementation would), and
:func:`operation_counts` counts the arithmetic left: multiplications, additions (a
subtraction counts as an addition; a sign change is free), divisions, square roots and
each named function (``sin``, ``cos``, ``atan2``, ...).
"""

from __future__ import annotations

from collections import Counter
from typing import Dict, Iterable, List

import sympy as sp

from .quaternion import cross3, quaternion_symbols

__all__ = [
    "operation_counts",
    "format_counts",
    "total_counts",
    "OPERATIONS",
    "REPRESENTATIONS",
    "operation_expressions",
    "program_counts",
    "cost_table",
]


def _count(e, c):
    if e.is_Atom:
        return
    if isinstance(e, sp.Add):
        c["add"] += len(e.args) - 1
        for a in e.args:
            _count(a, c)
        return
    if isinstance(e, sp.Mul):
        num, den = 0, 0
        for a in e.args:
            if a.is_Number:
                if a in (1, -1):
                    continue  # a sign: folded into the neighbouring addition
                r = sp.Rational(a)
                if abs(r.p) != 1:
                    num += 1
                if r.q != 1:
                    den += 1
                continue
            if isinstance(a, sp.Pow) and a.exp.is_Number and a.exp < 0:
                den += 1
                _count(sp.Pow(a.base, -a.exp), c)
                continue
            num += 1
            _count(a, c)
        c["mul"] += max(num - 1, 0)
        c["div"] += den
        return
    if isinstance(e, sp.Pow):
        b, x = e.args
        _count(b, c)
        if x.is_Integer and x > 0:
            c["mul"] += int(x) - 1
        elif x == sp.Rational(1, 2):
            c["sqrt"] += 1
        elif x.is_Integer and x < 0:
            c["div"] += 1
            c["mul"] += int(-x) - 1
        elif x == -sp.Rational(1, 2):
            c["sqrt"] += 1
            c["div"] += 1
        else:
            c["pow"] += 1
            _count(x, c)
        return
    if isinstance(e, sp.Function):
        c[type(e).__name__.lower()] += 1
        for a in e.args:
            _count(a, c)
        return
    for a in e.args:  # anything else: count inside
        _count(a, c)


def operation_counts(exprs: Iterable, cse=True) -> Counter:
    """Arithmetic operations needed to evaluate ``exprs`` (a list of sympy expressions).

    Parameters
    ----------
    exprs : iterable of sympy expressions (or a sympy Matrix)
        The expressions, evaluated together (so shared subexpressions count once).
    cse : bool, default True
        Share common subexpressions first (each ``sin(a)`` or ``2*x*y`` computed once).

    Returns
    -------
    collections.Counter
        Keys ``"mul"``, ``"add"``, ``"div"``, ``"sqrt"``, and one key per function name
        (``"sin"``, ``"cos"``, ``"atan2"``, ``"asin"``, ...).

    Examples
    --------
    >>> import sympy as sp
    >>> a, b, c = sp.symbols("a b c")
    >>> dict(operation_counts([a * b + c, a * b - c]))
    {'mul': 1, 'add': 2}
    """
    exprs = list(exprs)
    c = Counter()
    if cse:
        repl, reduced = sp.cse(exprs, optimizations=None)
        for _, e in repl:
            _count(e, c)
        exprs = reduced
    for e in exprs:
        _count(sp.sympify(e), c)
    return Counter({k: v for k, v in c.items() if v})


_ORDER = ["mul", "add", "div", "sqrt"]


def format_counts(c: Dict[str, int]) -> str:
    """``"16 mul + 12 add + 1 sqrt"``: the counts in a fixed order (functions last).

    Parameters
    ----------
    c : mapping of str to int
        Counts as returned by :func:`operation_counts`; zero counts are left out.

    Returns
    -------
    str
        ``mul``, ``add``, ``div``, ``sqrt`` in that order, then the function names
        alphabetically; ``"0"`` when nothing is counted.
    """
    keys = [k for k in _ORDER if c.get(k)] + sorted(k for k in c if k not in _ORDER and c[k])
    return " + ".join(f"{c[k]} {k}" for k in keys) if keys else "0"


def total_counts(*counters) -> Counter:
    """The sum of several counts (an operation done as several steps).

    Parameters
    ----------
    *counters : mapping of str to int
        Counts as returned by :func:`operation_counts`.

    Returns
    -------
    collections.Counter
        The key-wise sum.
    """
    out = Counter()
    for c in counters:
        out.update(c)
    return out


def _mat(name):
    return sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"{name}{i}{j}", real=True))


def _vec(name):
    return sp.Matrix(sp.symbols(f"{name}0:3", real=True))


def _syms(names):
    return sp.symbols(names, real=True)


# Each operation is a straight-line program: a list of steps, each step the list of
# expressions computed in it. Intermediate results are fresh symbols, exactly as a
# careful implementation keeps them in variables.

def _p_matrix_from_euler_xyz(a, b, c):
    """kinlab.rotations' kernel for 'xyz': R = R_z(c) R_y(b) R_x(a)."""
    sa, ca, sb, cb, sc, cc, sbcc, sbsc = _syms("S_a C_a S_b C_b S_c C_c S_bC_c S_bS_c")
    return [
        [sp.sin(a), sp.cos(a), sp.sin(b), sp.cos(b), sp.sin(c), sp.cos(c)],
        [sb * cc, sb * sc],
        [cb * cc, sa * sbcc - ca * sc, ca * sbcc + sa * sc,
         cb * sc, sa * sbsc + ca * cc, ca * sbsc - sa * cc,
         -sb, sa * cb, ca * cb],
    ]


def _p_euler_xyz_from_matrix(M):
    """The textbook extraction: a = atan2(M21, M22), b = atan2(-M20, hypot(M00, M10)), c = atan2(M10, M00)."""
    return [[sp.atan2(M[2, 1], M[2, 2]), sp.atan2(-M[2, 0], sp.sqrt(M[0, 0] ** 2 + M[1, 0] ** 2)),
             sp.atan2(M[1, 0], M[0, 0])]]


def _p_matrix_from_quaternion(q):
    """The classic form for a unit quaternion: products 2xy etc. computed once."""
    s, x, y, z = q.components
    x2, y2, z2 = _syms("x_2 y_2 z_2")
    xx, yy, zz, xy, xz, yz, sx, sy, sz = _syms("xx yy zz xy xz yz sx sy sz")
    return [
        [2 * x, 2 * y, 2 * z],
        [x * x2, y * y2, z * z2, x * y2, x * z2, y * z2, s * x2, s * y2, s * z2],
        [1 - (yy + zz), xy - sz, xz + sy, xy + sz, 1 - (xx + zz), yz - sx, xz - sy, yz + sx, 1 - (xx + yy)],
    ]


def _p_quaternion_from_matrix(M):
    """The Shepperd branch used when the trace is largest (the other three cost the same)."""
    k0, k1, k2, k3, n = _syms("k_0 k_1 k_2 k_3 n")
    return [
        [1 + M[0, 0] + M[1, 1] + M[2, 2], M[2, 1] - M[1, 2], M[0, 2] - M[2, 0], M[1, 0] - M[0, 1]],
        [sp.sqrt(k0**2 + k1**2 + k2**2 + k3**2)],
        [k0 / n, k1 / n, k2 / n, k3 / n],
    ]


def _p_quaternion_from_axis_angle(n, th):
    h, sh = _syms("h s_h")
    return [[th / 2], [sp.cos(h), sp.sin(h)], [sh * n[0], sh * n[1], sh * n[2]]]


def _p_axis_angle_from_quaternion(q):
    s, x, y, z = q.components
    r = sp.Symbol("r", positive=True)
    return [[sp.sqrt(x**2 + y**2 + z**2)], [x / r, y / r, z / r, 2 * sp.atan2(r, s)]]


def _p_matrix_from_axis_angle(n, th):
    """Rodrigues' formula for a unit axis, with the products n_i n_j (1 - cos) computed once."""
    x, y, z = n
    c, s, C, xC, yC, zC = _syms("c s C xC yC zC")
    xxC, yyC, zzC, xyC, xzC, yzC, xs, ys, zs = _syms("xxC yyC zzC xyC xzC yzC xs ys zs")
    return [
        [sp.cos(th), sp.sin(th)],
        [1 - c],
        [x * C, y * C, z * C],
        [x * xC, y * yC, z * zC, x * yC, x * zC, y * zC, x * s, y * s, z * s],
        [c + xxC, xyC - zs, xzC + ys, xyC + zs, c + yyC, yzC - xs, xzC - ys, yzC + xs, c + zzC],
    ]


def _p_rotate_quaternion(q, v):
    """v' = v + s t + u x t with t = 2 u x v (u the vector part of a unit q)."""
    W = _syms("w_0 w_1 w_2")
    T = sp.Matrix(_syms("t_0 t_1 t_2"))
    return [list(cross3(q.v, v)), [2 * w for w in W], list(v + q.s * T + cross3(q.v, T))]


def _p_slerp(p, q, t):
    """kinlab.interpolation.slerp: flip test, Omega by atan2 of the chord lengths, sine weights."""
    a, b = p.components, q.components
    D, S_, om, s0, s1, s2, w = _syms("D S Omega s_0 s_1 s_2 w")
    d = _syms("d0:4")
    m = _syms("m0:4")
    return [
        [sum(x * y for x, y in zip(a, b))],                       # q1 . q2 for the flip
        [x - y for x, y in zip(a, b)] + [x + y for x, y in zip(a, b)],
        [sp.sqrt(sum(x**2 for x in d)), sp.sqrt(sum(x**2 for x in m))],
        [2 * sp.atan2(D, S_)],
        [sp.sin((1 - t) * om), sp.sin(t * om), sp.sin(om)],
        [1 / s2],
        [s0 * w, s1 * w],
        [s0 * x + s1 * y for x, y in zip(a, b)],
    ]


def _p_gram_schmidt(M):
    c0, c1 = M[:, 0], M[:, 1]
    n0, n1 = _syms("n_0 n_1")
    e0 = sp.Matrix(_syms("e0:3"))
    d = sp.Symbol("d")
    u1 = sp.Matrix(_syms("u0:3"))
    e1 = sp.Matrix(_syms("f0:3"))
    return [
        [sp.sqrt(c0.dot(c0))], [x / n0 for x in c0],
        [e0.dot(c1)], list(c1 - d * e0),
        [sp.sqrt(u1.dot(u1))], [x / n1 for x in u1],
        list(cross3(e0, e1)),
    ]


def _p_normalise(v):
    n = sp.Symbol("n")
    return [[sp.sqrt(sum(x**2 for x in v))], [x / n for x in v]]


#: The operations of the cost table, in display order.
OPERATIONS = ("compose two rotations", "rotate one vector", "to a matrix (for drawing)",
              "interpolate (one in-between)", "renormalise after drift")

#: The representations of the cost table, in display order.
REPRESENTATIONS = ("matrix", "quaternion", "Euler (xyz)", "axis-angle")


def operation_expressions() -> Dict[str, Dict[str, List]]:
    """``{operation: {representation: [parts]}}``, each part a straight-line program.

    A program is a list of steps, each step the list of sympy expressions computed in it
    (intermediate results are symbols, as in code). Where a representation cannot do an
    operation itself, its parts are the conversions it needs: Euler angles are composed
    through matrices and axis-angle through quaternions (the lecture's "must convert to
    matrices first"); matrices are interpolated through quaternions. Euler angles
    "interpolate" by lerping the angles, which is cheap but follows the wrong path
    (notebook 05).

    Returns
    -------
    dict
        ``{operation: {representation: parts}}`` with the keys of :data:`OPERATIONS` and
        :data:`REPRESENTATIONS`; ``parts`` is a list of programs, a program a list of
        steps, a step a list of ``sympy.Expr`` (an empty list: nothing to do).
    """
    A, B = _mat("a"), _mat("b")
    v = _vec("v")
    p, q = quaternion_symbols("_1"), quaternion_symbols("_2")
    e1, e2 = _syms("alpha_1 beta_1 gamma_1"), _syms("alpha_2 beta_2 gamma_2")
    n1, n2 = _vec("n"), _vec("m")
    th1, th2, t = _syms("theta_1 theta_2 t")
    return {
        "compose two rotations": {
            "matrix": [[list(A * B)]],
            "quaternion": [[list((p * q).components)]],
            "Euler (xyz)": [_p_matrix_from_euler_xyz(*e1), _p_matrix_from_euler_xyz(*e2), [list(A * B)],
                            _p_euler_xyz_from_matrix(A)],
            "axis-angle": [_p_quaternion_from_axis_angle(n1, th1), _p_quaternion_from_axis_angle(n2, th2),
                           [list((p * q).components)], _p_axis_angle_from_quaternion(q)],
        },
        "rotate one vector": {
            "matrix": [[list(A * v)]],
            "quaternion": [_p_rotate_quaternion(q, v)],
            "Euler (xyz)": [_p_matrix_from_euler_xyz(*e1), [list(A * v)]],
            "axis-angle": [_p_matrix_from_axis_angle(n1, th1), [list(A * v)]],
        },
        "to a matrix (for drawing)": {
            "matrix": [],
            "quaternion": [_p_matrix_from_quaternion(q)],
            "Euler (xyz)": [_p_matrix_from_euler_xyz(*e1)],
            "axis-angle": [_p_matrix_from_axis_angle(n1, th1)],
        },
        "interpolate (one in-between)": {
            "matrix": [_p_quaternion_from_matrix(A), _p_quaternion_from_matrix(B), _p_slerp(p, q, t),
                       _p_matrix_from_quaternion(q)],
            "quaternion": [_p_slerp(p, q, t)],
            "Euler (xyz)": [[[1 - t], [sp.Symbol("u") * a + t * b for a, b in zip(e1, e2)]]],
            "axis-angle": [_p_quaternion_from_axis_angle(n1, th1), _p_quaternion_from_axis_angle(n2, th2),
                           _p_slerp(p, q, t), _p_axis_angle_from_quaternion(q)],
        },
        "renormalise after drift": {
            "matrix": [_p_gram_schmidt(A)],
            "quaternion": [_p_normalise(q.components)],
            "Euler (xyz)": [],
            "axis-angle": [_p_normalise(n1)],
        },
    }


def program_counts(parts) -> Counter:
    """Total operation counts of a list of programs (see :func:`operation_expressions`).

    Parameters
    ----------
    parts : list of programs
        Each program a list of steps, each step a list of sympy expressions. Steps are
        counted without ``cse`` (their intermediate results are already symbols).

    Returns
    -------
    collections.Counter
        The summed counts of every step of every program.
    """
    return total_counts(*(operation_counts(step, cse=False) for prog in parts for step in prog))


def cost_table(stored=None):
    """Rows ``[operation, matrix, quaternion, Euler (xyz), axis-angle]`` of formatted counts.

    A part count in parentheses, ``"(3 parts)"``, says how many separate programs
    (conversions) the operation needs. ``stored`` (mapping representation -> numbers per
    rotation, which the notebook measures from kinlab's arrays) adds a row
    ``"numbers stored"``.

    Parameters
    ----------
    stored : mapping of str to int, optional
        Numbers stored per rotation for each of :data:`REPRESENTATIONS` (every one must
        be a key).

    Returns
    -------
    list of list of str
        One row per operation of :data:`OPERATIONS` (then ``"numbers stored"`` if
        ``stored`` is given): the operation name, then one formatted count (or
        ``"nothing to do"``) per representation.
    """
    exprs = operation_expressions()
    rows = []
    for op in OPERATIONS:
        row = [op]
        for r in REPRESENTATIONS:
            parts = exprs[op][r]
            total = program_counts(parts)
            label = format_counts(total) if total else "nothing to do"
            if len(parts) > 1:
                label += f" ({len(parts)} parts)"
            row.append(label)
        rows.append(row)
    if stored is not None:
        rows.append(["numbers stored"] + [str(stored[r]) for r in REPRESENTATIONS])
    return rows
