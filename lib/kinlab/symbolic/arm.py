r"""The 2-D arm of :mod:`kinlab.arm` in sympy: composite matrices and the elbow proof.

With 3x3 homogeneous matrices, translation ``T(t)`` and rotation ``R(a)``,

.. math::

    M_B = T(\mathbf T)\,R(u)\,T(-\mathbf p), \qquad
    M_A = M_B\,T(\mathbf q)\,R(v)\,T(-\mathbf r),

and the elbow stays attached because :math:`M_A\mathbf r - M_B\mathbf q` simplifies to
zero for every ``T, u, v`` (and every choice of the points p, q, r). By default the
functions use generic real symbols (:func:`arm_symbols`); pass numbers to specialise.
"""

from __future__ import annotations

from types import SimpleNamespace

import sympy as sp

from .. import arm
from .matrices import homogeneous, rotation_2d, translation

__all__ = [
    "arm_symbols",
    "point",
    "rotation_2d_h",
    "upper_arm_matrix",
    "elbow_matrix",
    "forearm_matrix",
    "elbow_gap",
    "step_matrices",
    "arm_point_values",
]


def arm_symbols():
    """Real symbols of the arm: knobs ``Tx, Ty, u, v`` and points ``px, py, qx, qy, rx, ry``.

    Returns
    -------
    types.SimpleNamespace
        Attributes ``Tx, Ty, u, v, px, py, qx, qy, rx, ry`` (real ``sympy.Symbol``) and
        the tuples ``T = (Tx, Ty)``, ``p``, ``q``, ``r``.
    """
    Tx, Ty, u, v = sp.symbols("T_x T_y u v", real=True)
    px, py, qx, qy, rx, ry = sp.symbols("p_x p_y q_x q_y r_x r_y", real=True)
    return SimpleNamespace(Tx=Tx, Ty=Ty, u=u, v=v, px=px, py=py, qx=qx, qy=qy, rx=rx, ry=ry,
                           T=(Tx, Ty), p=(px, py), q=(qx, qy), r=(rx, ry))


_S = arm_symbols()


def point(x):
    """The homogeneous column ``(x, y, 1)`` of a 2-D point.

    Parameters
    ----------
    x : sequence of 2 sympy.Expr or float
        The point ``(x, y)``.

    Returns
    -------
    sympy.Matrix, shape (3, 1)
        ``(x, y, 1)``.
    """
    return sp.Matrix([x[0], x[1], 1])


def rotation_2d_h(a):
    """Homogeneous 2-D rotation ``R(a)`` (3x3).

    Parameters
    ----------
    a : sympy.Expr or float
        Angle in radians, counter-clockwise.

    Returns
    -------
    sympy.Matrix, shape (3, 3)
        The rotation about the origin in homogeneous coordinates.
    """
    return homogeneous(rotation_2d(a))


def _neg(x):
    return tuple(-c for c in x)


def upper_arm_matrix(T=None, u=None, p=None):
    r""":math:`M_B = T(\mathbf T)\,R(u)\,T(-\mathbf p)` (symbols by default).

    Parameters
    ----------
    T : sequence of 2 sympy.Expr or float, optional
        Translation of the upper arm (shoulder position); symbols ``(T_x, T_y)`` if omitted.
    u : sympy.Expr or float, optional
        Shoulder angle in radians; symbol ``u`` if omitted.
    p : sequence of 2 sympy.Expr or float, optional
        Shoulder pivot in the upper arm B's coordinates; symbols ``(p_x, p_y)`` if omitted.

    Returns
    -------
    sympy.Matrix, shape (3, 3)
        The homogeneous matrix of the upper arm B (B's coordinates to world).
    """
    T = _S.T if T is None else tuple(T)
    u = _S.u if u is None else u
    p = _S.p if p is None else tuple(p)
    return translation(*T) * rotation_2d_h(u) * translation(*_neg(p))


def elbow_matrix(v=None, q=None, r=None):
    r""":math:`T(\mathbf q)\,R(v)\,T(-\mathbf r)`: A placed in B's coordinates.

    Parameters
    ----------
    v : sympy.Expr or float, optional
        Elbow angle in radians; symbol ``v`` if omitted.
    q : sequence of 2 sympy.Expr or float, optional
        Elbow point in B's coordinates; symbols ``(q_x, q_y)`` if omitted.
    r : sequence of 2 sympy.Expr or float, optional
        Elbow point in the forearm A's coordinates; symbols ``(r_x, r_y)`` if omitted.

    Returns
    -------
    sympy.Matrix, shape (3, 3)
        The homogeneous matrix from the forearm A's coordinates to B's.
    """
    v = _S.v if v is None else v
    q = _S.q if q is None else tuple(q)
    r = _S.r if r is None else tuple(r)
    return translation(*q) * rotation_2d_h(v) * translation(*_neg(r))


def forearm_matrix(T=None, u=None, v=None, p=None, q=None, r=None):
    r""":math:`M_A = M_B\,T(\mathbf q)\,R(v)\,T(-\mathbf r)` (symbols by default).

    Parameters
    ----------
    T : sequence of 2 sympy.Expr or float, optional
        Translation of the upper arm (shoulder position); symbols ``(T_x, T_y)`` if omitted.
    u : sympy.Expr or float, optional
        Shoulder angle in radians; symbol ``u`` if omitted.
    v : sympy.Expr or float, optional
        Elbow angle in radians; symbol ``v`` if omitted.
    p : sequence of 2 sympy.Expr or float, optional
        Shoulder pivot in the upper arm B's coordinates; symbols ``(p_x, p_y)`` if omitted.
    q : sequence of 2 sympy.Expr or float, optional
        Elbow point in B's coordinates; symbols ``(q_x, q_y)`` if omitted.
    r : sequence of 2 sympy.Expr or float, optional
        Elbow point in the forearm A's coordinates; symbols ``(r_x, r_y)`` if omitted.

    Returns
    -------
    sympy.Matrix, shape (3, 3)
        The homogeneous matrix of the forearm A (A's coordinates to world).
    """
    return upper_arm_matrix(T, u, p) * elbow_matrix(v, q, r)


def elbow_gap(T=None, u=None, v=None, p=None, q=None, r=None):
    r"""The unsimplified difference :math:`M_A\mathbf r - M_B\mathbf q` (a 3x1 matrix).

    ``kinlab.symbolic.is_zero_matrix(elbow_gap())`` is the proof that the elbow stays
    attached for every knob value.

    Parameters
    ----------
    T : sequence of 2 sympy.Expr or float, optional
        Translation of the upper arm (shoulder position); symbols ``(T_x, T_y)`` if omitted.
    u : sympy.Expr or float, optional
        Shoulder angle in radians; symbol ``u`` if omitted.
    v : sympy.Expr or float, optional
        Elbow angle in radians; symbol ``v`` if omitted.
    p : sequence of 2 sympy.Expr or float, optional
        Shoulder pivot in the upper arm B's coordinates; symbols ``(p_x, p_y)`` if omitted.
    q : sequence of 2 sympy.Expr or float, optional
        Elbow point in B's coordinates; symbols ``(q_x, q_y)`` if omitted.
    r : sequence of 2 sympy.Expr or float, optional
        Elbow point in the forearm A's coordinates; symbols ``(r_x, r_y)`` if omitted.

    Returns
    -------
    sympy.Matrix, shape (3, 1)
        :math:`M_A\mathbf r - M_B\mathbf q` in homogeneous coordinates (last entry 0).
    """
    r_ = _S.r if r is None else tuple(r)
    q_ = _S.q if q is None else tuple(q)
    return forearm_matrix(T, u, v, p, q, r) * point(r_) - upper_arm_matrix(T, u, p) * point(q_)


def step_matrices(T=None, u=None, v=None, p=None, q=None, r=None):
    """The seven construction steps as ``(label, matrix for A, matrix for B)``.

    Labels are LaTeX; the matrices are those of :func:`kinlab.arm.construction_steps`.

    Parameters
    ----------
    T : sequence of 2 sympy.Expr or float, optional
        Translation of the upper arm (shoulder position); symbols ``(T_x, T_y)`` if omitted.
    u : sympy.Expr or float, optional
        Shoulder angle in radians; symbol ``u`` if omitted.
    v : sympy.Expr or float, optional
        Elbow angle in radians; symbol ``v`` if omitted.
    p : sequence of 2 sympy.Expr or float, optional
        Shoulder pivot in the upper arm B's coordinates; symbols ``(p_x, p_y)`` if omitted.
    q : sequence of 2 sympy.Expr or float, optional
        Elbow point in B's coordinates; symbols ``(q_x, q_y)`` if omitted.
    r : sequence of 2 sympy.Expr or float, optional
        Elbow point in the forearm A's coordinates; symbols ``(r_x, r_y)`` if omitted.

    Returns
    -------
    list of tuple (str, sympy.Matrix, sympy.Matrix)
        Seven ``(label, M_A_step, M_B_step)``: the factor applied at that step to the forearm
        A and to the upper arm B, each a 3x3 homogeneous ``sympy.Matrix``, in the order they
        are applied (the first is the identity).
    """
    T = _S.T if T is None else tuple(T)
    u = _S.u if u is None else u
    v = _S.v if v is None else v
    p = _S.p if p is None else tuple(p)
    q = _S.q if q is None else tuple(q)
    r = _S.r if r is None else tuple(r)
    I3 = sp.eye(3)
    return [
        ("I", I3, I3),
        (r"T(-\mathbf{r})", translation(*_neg(r)), I3),
        (r"R(v)", rotation_2d_h(v), I3),
        (r"T(\mathbf{q})", translation(*q), I3),
        (r"T(-\mathbf{p})", translation(*_neg(p)), translation(*_neg(p))),
        (r"R(u)", rotation_2d_h(u), rotation_2d_h(u)),
        (r"T(\mathbf{T})", translation(*T), translation(*T)),
    ]


def arm_point_values():
    """``{px: ..., ..., ry: ...}``: the numeric points of :mod:`kinlab.arm` as exact rationals.

    Returns
    -------
    dict
        ``{sympy.Symbol: sympy.Rational}`` for the six point symbols of :func:`arm_symbols`,
        ready for ``Matrix.subs``.
    """
    vals = {}
    for name in ("p", "q", "r"):
        pt = getattr(arm, name)
        vals[getattr(_S, name + "x")] = sp.nsimplify(float(pt[0]))
        vals[getattr(_S, name + "y")] = sp.nsimplify(float(pt[1]))
    return vals
