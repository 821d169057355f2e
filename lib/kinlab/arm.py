r"""The lecture's minimal 2-D jointed object: forearm A, upper arm B, and how to build it.

.. rubric:: Pieces and points (each in the piece's **own**, untransformed coordinates)

* **B**, the upper arm, :data:`UPPER_ARM`: the shoulder point :data:`p` and the elbow
  point :data:`q`, ``|q - p| = UPPER_LENGTH = 2.0``.
* **A**, the forearm, :data:`FOREARM`: its elbow point :data:`r` and its far (hand) end
  :data:`e`, ``|e - r| = FOREARM_LENGTH = 1.5``.

Untransformed, the two pieces overlap ("B is hiding behind A"), as on the slides.

.. rubric:: Control knobs

* ``T`` shape ``(..., 2)``: shoulder position, the point where ``p`` ends up;
* ``u`` shape ``(...)``: shoulder angle (A and B rotate together about p);
* ``v`` shape ``(...)``: elbow angle (A rotates about r, which stays attached to q).

Angles in radians, counter-clockwise; column vectors, 3x3 homogeneous matrices. With
``T(t)`` a translation and ``R(a)`` a rotation, the construction of the slides gives

.. math::

    M_B = T(\mathbf T)\,R(u)\,T(-\mathbf p), \qquad
    M_A = M_B\,T(\mathbf q)\,R(v)\,T(-\mathbf r).

The seven construction steps are data (:func:`construction_steps`): for each, the matrix
applied to A and the one applied to B, and the slide's caption. Every function
broadcasts over stacks of knobs.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Tuple

import numpy as np

from ._array import as_float
from .hierarchy import Node
from .transforms import homogeneous, rotation_2d, transform_points, translation

__all__ = [
    "UPPER_LENGTH",
    "FOREARM_LENGTH",
    "p",
    "q",
    "r",
    "e",
    "UPPER_ARM",
    "FOREARM",
    "rotation",
    "upper_arm_matrix",
    "elbow_matrix",
    "forearm_matrix",
    "matrices",
    "joint_positions",
    "end_effector",
    "elbow_gap",
    "pose_pieces",
    "part_matrix",
    "naive_matrices",
    "Step",
    "construction_steps",
    "cumulative_matrices",
    "tree",
]

#: Length of the upper arm B, shoulder p to elbow q.
UPPER_LENGTH = 2.0
#: Length of the forearm A, elbow r to its hand end e.
FOREARM_LENGTH = 1.5


def _frozen(x):
    a = np.array(x, dtype=float)
    a.setflags(write=False)
    return a


#: Shoulder point on B (B's own coordinates).
p = _frozen([1.0, 1.0])
#: Elbow point on B (B's own coordinates).
q = _frozen([1.0 + UPPER_LENGTH, 1.0])
#: Elbow point on A (A's own coordinates).
r = _frozen([1.25, 1.0])
#: Hand end of A (A's own coordinates): the end effector of the two-link arm.
e = _frozen([1.25 + FOREARM_LENGTH, 1.0])


def capsule(a, b, ra, rb, n=12):
    """Outline of a tapered capsule around the segment from ``a`` to ``b``, for drawing.

    Parameters
    ----------
    a, b : array_like, shape (2,)
        The ends of the segment (the piece's own coordinates).
    ra, rb : float
        Radius of the rounded end at ``a`` and at ``b``.
    n : int, optional
        Points on each rounded end (default 12).

    Returns
    -------
    ndarray, shape (2 n, 2)
        The closed outline (read-only), half circle around ``b`` then half circle around ``a``.
    """
    a, b = np.asarray(a, float), np.asarray(b, float)
    d = (b - a) / np.linalg.norm(b - a)
    ang0 = np.arctan2(d[1], d[0])
    t_b = ang0 + np.linspace(-np.pi / 2, np.pi / 2, n)
    t_a = ang0 + np.linspace(np.pi / 2, 3 * np.pi / 2, n)
    end_b = b + rb * np.stack([np.cos(t_b), np.sin(t_b)], -1)
    end_a = a + ra * np.stack([np.cos(t_a), np.sin(t_a)], -1)
    return _frozen(np.concatenate([end_b, end_a]))


#: Outline of the upper arm B (own coordinates), a capsule around p-q.
UPPER_ARM = capsule(p, q, 0.34, 0.28)
#: Outline of the forearm A (own coordinates), a tapered capsule around r-e.
FOREARM = capsule(r, e, 0.26, 0.19)


def _angle(a, name):
    a = as_float(a)
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite angles in radians")
    return a


def _vec2(t, name):
    t = as_float(t)
    if t.ndim == 0 or t.shape[-1] != 2:
        raise ValueError(f"{name} must be a 2-D point or a stack of them, shape (..., 2); got {t.shape}")
    return t


def rotation(a):
    """Homogeneous 2-D rotation ``R(a)`` about the origin, shape ``(..., 3, 3)``.

    Parameters
    ----------
    a : array_like, shape (...)
        Angle in radians, counter-clockwise.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        ``[[cos a, -sin a, 0], [sin a, cos a, 0], [0, 0, 1]]`` (column vectors).

    Raises
    ------
    ValueError
        If an angle is not finite.
    """
    return homogeneous(rotation_2d(_angle(a, "the angle")))


def upper_arm_matrix(T, u):
    r"""World matrix of B, :math:`M_B = T(\mathbf T)\,R(u)\,T(-\mathbf p)`.

    Parameters
    ----------
    T : array_like, shape (..., 2)
        Shoulder position.
    u : array_like, shape (...)
        Shoulder angle, radians.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        The homogeneous matrix taking B's own coordinates to the world; leading
        dimensions those of ``T`` and ``u`` broadcast.

    Raises
    ------
    ValueError
        If ``T`` is not of shape ``(..., 2)`` or ``u`` is not finite.
    """
    T = _vec2(T, "T")
    return translation(T) @ rotation(_angle(u, "u")) @ translation(-p)


def elbow_matrix(v):
    r"""A's placement in B's coordinates, :math:`T(\mathbf q)\,R(v)\,T(-\mathbf r)`.

    Read right to left: bring r to the origin, rotate by the elbow angle, move r onto q.
    Shape ``(..., 3, 3)``.

    Parameters
    ----------
    v : array_like, shape (...)
        Elbow angle, radians.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        The homogeneous matrix taking A's own coordinates to B's.

    Raises
    ------
    ValueError
        If ``v`` is not finite.
    """
    return translation(q) @ rotation(_angle(v, "v")) @ translation(-r)


def forearm_matrix(T, u, v):
    r"""World matrix of A, :math:`M_A = M_B\,T(\mathbf q)\,R(v)\,T(-\mathbf r)`.

    Parameters
    ----------
    T : array_like, shape (..., 2)
        Shoulder position.
    u, v : array_like, shape (...)
        Shoulder and elbow angles, radians.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        The homogeneous matrix taking A's own coordinates to the world; leading
        dimensions those of the knobs broadcast.

    Raises
    ------
    ValueError
        If ``T`` is not of shape ``(..., 2)`` or an angle is not finite.
    """
    return upper_arm_matrix(T, u) @ elbow_matrix(v)


def matrices(T, u, v) -> Tuple[np.ndarray, np.ndarray]:
    """``(M_A, M_B)`` for the knobs, each ``(..., 3, 3)`` (leading dimensions broadcast).

    Parameters
    ----------
    T : array_like, shape (..., 2)
        Shoulder position: where the shoulder point ``p`` ends up.
    u : array_like, shape (...)
        Shoulder angle, radians, counter-clockwise.
    v : array_like, shape (...)
        Elbow angle, radians, counter-clockwise.

    Returns
    -------
    M_A : ndarray, shape (..., 3, 3)
        World matrix of the forearm A (:func:`forearm_matrix`).
    M_B : ndarray, shape (..., 3, 3)
        World matrix of the upper arm B (:func:`upper_arm_matrix`), broadcast to the
        shape of ``M_A``.

    Raises
    ------
    ValueError
        If ``T`` is not of shape ``(..., 2)`` or an angle is not finite.
    """
    M_B = upper_arm_matrix(T, u)
    M_A = M_B @ elbow_matrix(v)
    M_B = np.broadcast_to(M_B, M_A.shape).copy() if M_B.shape != M_A.shape else M_B
    return M_A, M_B


def joint_positions(T, u, v):
    """World positions of shoulder (``M_B p``), elbow (``M_A r``) and hand end (``M_A e``).

    Parameters
    ----------
    T : array_like, shape (..., 2)
        Shoulder position: where the shoulder point ``p`` ends up.
    u : array_like, shape (...)
        Shoulder angle, radians, counter-clockwise.
    v : array_like, shape (...)
        Elbow angle, radians, counter-clockwise.

    Returns
    -------
    ndarray, shape (..., 3, 2)
        Rows: shoulder, elbow, hand end.
    """
    M_A, M_B = matrices(T, u, v)
    return np.stack([transform_points(M_B, p), transform_points(M_A, r), transform_points(M_A, e)], axis=-2)


def end_effector(T, u, v):
    r"""World position of A's hand end: :math:`\mathbf T + 2(\cos u, \sin u) + 1.5(\cos(u+v), \sin(u+v))`.

    Computed as ``M_A e``; shape ``(..., 2)``.

    Parameters
    ----------
    T : array_like, shape (..., 2)
        Shoulder position: where the shoulder point ``p`` ends up.
    u : array_like, shape (...)
        Shoulder angle, radians, counter-clockwise.
    v : array_like, shape (...)
        Elbow angle, radians, counter-clockwise.

    Returns
    -------
    ndarray, shape (..., 2)
        The hand end in world coordinates.
    """
    return transform_points(forearm_matrix(T, u, v), e)


def elbow_gap(M_A, M_B):
    """Distance between A's elbow point and B's, ``|M_A r - M_B q|``, shape ``(...)``.

    Zero for a hierarchy (the elbow is attached); positive when the model falls apart.

    Parameters
    ----------
    M_A : array_like, shape (..., 3, 3)
        World matrix of the forearm A.
    M_B : array_like, shape (..., 3, 3)
        World matrix of the upper arm B (leading dimensions broadcast with ``M_A``'s).

    Returns
    -------
    ndarray, shape (...)
        The distance between the two elbow points in world units.
    """
    return np.linalg.norm(transform_points(M_A, r) - transform_points(M_B, q), axis=-1)


def pose_pieces(M_A, M_B):
    """World outlines ``(A (..., n, 2), B (..., m, 2))`` of the two pieces.

    Parameters
    ----------
    M_A : array_like, shape (..., 3, 3)
        World matrix of the forearm A.
    M_B : array_like, shape (..., 3, 3)
        World matrix of the upper arm B.

    Returns
    -------
    A : ndarray, shape (..., n, 2)
        :data:`FOREARM` moved by ``M_A``.
    B : ndarray, shape (..., m, 2)
        :data:`UPPER_ARM` moved by ``M_B``.
    """
    M_A, M_B = as_float(M_A), as_float(M_B)
    return (transform_points(M_A[..., None, :, :], FOREARM), transform_points(M_B[..., None, :, :], UPPER_ARM))


def part_matrix(anchor, position, angle):
    r"""Place one part by itself: :math:`T(\text{position})\,R(\text{angle})\,T(-\text{anchor})`.

    The part's point ``anchor`` goes to ``position`` and the part is turned by ``angle``
    about it. Shape ``(..., 3, 3)``.

    Parameters
    ----------
    anchor : array_like, shape (..., 2)
        The point of the part (its own coordinates) that is placed.
    position : array_like, shape (..., 2)
        Where ``anchor`` goes in the world.
    angle : array_like, shape (...)
        The part's world angle, radians, counter-clockwise.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        The homogeneous matrix from the part's own coordinates to the world.

    Raises
    ------
    ValueError
        If ``anchor`` or ``position`` is not of shape ``(..., 2)`` or ``angle`` is not
        finite.
    """
    return translation(_vec2(position, "position")) @ rotation(_angle(angle, "angle")) @ translation(
        -_vec2(anchor, "anchor"))


def naive_matrices(T, u, elbow, phi):
    """The *naive* model: each part placed by its own transform, no hierarchy.

    B is placed by its shoulder position ``T`` and angle ``u``; A, independently, by the
    world position ``elbow`` of its point r and its world angle ``phi``. Nothing ties
    A to B: change ``T`` or ``u`` alone and the elbow separates (see :func:`elbow_gap`).

    Parameters
    ----------
    T : array_like, shape (..., 2)
        World position of B's shoulder point ``p``.
    u : array_like, shape (...)
        World angle of B, radians.
    elbow : array_like, shape (..., 2)
        World position of A's elbow point ``r``.
    phi : array_like, shape (...)
        World angle of A, radians.

    Returns
    -------
    M_A : ndarray, shape (..., 3, 3)
        ``part_matrix(r, elbow, phi)``.
    M_B : ndarray, shape (..., 3, 3)
        ``part_matrix(p, T, u)``.
    """
    return part_matrix(r, elbow, phi), part_matrix(p, T, u)


@dataclass(frozen=True)
class Step:
    """One of the seven construction steps of the slides "Making an arm, step 1..7".

    Attributes
    ----------
    number : int
        1 to 7.
    caption : str
        What the slide says.
    kind : {"start", "translate", "rotate"}
    amount : ndarray
        The translation ``(..., 2)`` or the angle ``(...)`` of the step (empty for "start").
    moves : {"", "A", "AB"}
        Which pieces the step moves.
    label : str
        The step's matrix in mathtext, e.g. ``"T(-\\mathbf{r})"``.
    A, B : ndarray (..., 3, 3)
        The matrix applied at this step to A and to B (the identity for a piece that
        stays where it is).
    """

    number: int
    caption: str
    kind: str
    amount: np.ndarray
    moves: str
    label: str
    A: np.ndarray
    B: np.ndarray

    def matrix(self, s=1.0):
        """The step's matrix done to the fraction ``s`` in [0, 1] (for animations).

        Parameters
        ----------
        s : array_like, shape (...), optional
            How much of the step is done: 0 the identity, 1 (default) the whole step
            (``s * amount`` is translated or rotated).

        Returns
        -------
        ndarray, shape (..., 3, 3)
            The partial translation or rotation (the identity for the "start" step);
            leading dimensions those of ``s`` and ``amount`` broadcast.
        """
        s = as_float(s)
        if self.kind == "translate":
            return translation(s[..., None] * self.amount)
        if self.kind == "rotate":
            return rotation(s * self.amount)
        return np.broadcast_to(np.eye(3), s.shape + (3, 3)).copy()

    def partial(self, s=1.0):
        """``(matrix for A, matrix for B)`` at the fraction ``s`` of this step.

        Parameters
        ----------
        s : array_like, shape (...), optional
            How much of the step is done, in [0, 1] (default 1).

        Returns
        -------
        A : ndarray, shape (..., 3, 3)
            :meth:`matrix` ``(s)`` if the step moves A, else the identity (a read-only
            broadcast view).
        B : ndarray, shape (..., 3, 3)
            The same for B.
        """
        M = self.matrix(s)
        eye = np.broadcast_to(np.eye(3), M.shape)
        return (M if "A" in self.moves else eye), (M if "B" in self.moves else eye)


def construction_steps(T, u, v) -> Tuple[Step, ...]:
    """The seven steps that build the arm for the knobs ``T, u, v``.

    Steps 2-4 move A only (translate by -r, rotate by v, translate by q); steps 5-7 move
    A and B together (translate by -p, rotate by u, translate by T). Step 1 is the start.
    Multiplying the step matrices newest-on-the-left gives :func:`forearm_matrix` and
    :func:`upper_arm_matrix` (see :func:`cumulative_matrices`).

    Parameters
    ----------
    T : array_like, shape (..., 2)
        Shoulder position: where the shoulder point ``p`` ends up.
    u : array_like, shape (...)
        Shoulder angle, radians, counter-clockwise.
    v : array_like, shape (...)
        Elbow angle, radians, counter-clockwise.

    Returns
    -------
    tuple of Step
        The seven steps, numbered 1 to 7; each step's ``A`` and ``B`` have the shape
        ``(..., 3, 3)`` of the knobs broadcast.

    Raises
    ------
    ValueError
        If ``T`` is not of shape ``(..., 2)`` or an angle is not finite.
    """
    T = _vec2(T, "T")
    u = _angle(u, "u")
    v = _angle(v, "v")
    lead = np.broadcast_shapes(T.shape[:-1], u.shape, v.shape)
    eye = np.broadcast_to(np.eye(3), lead + (3, 3))

    def full(M):
        """``M`` broadcast to the knobs' leading shape.

        Parameters
        ----------
        M : ndarray, shape (..., 3, 3)
            A step matrix.

        Returns
        -------
        ndarray, shape (lead..., 3, 3)
            A read-only broadcast view.
        """
        return np.broadcast_to(M, lead + (3, 3))

    specs = [
        (1, "Start: A and B untransformed (B is hiding behind A)", "start", np.zeros((0,)), "", "I"),
        (2, "Translate A by -r: r to the origin", "translate", -r, "A", r"T(-\mathbf{r})"),
        (3, "Rotate A by v, the elbow angle", "rotate", v, "A", r"R(v)"),
        (4, "Translate A by q: r meets q, the elbow", "translate", q, "A", r"T(\mathbf{q})"),
        (5, "Translate A and B by -p: p to the origin", "translate", -p, "AB", r"T(-\mathbf{p})"),
        (6, "Rotate A and B by u, the shoulder angle", "rotate", u, "AB", r"R(u)"),
        (7, "Translate A and B by T: p to T", "translate", T, "AB", r"T(\mathbf{T})"),
    ]
    steps = []
    for number, caption, kind, amount, moves, label in specs:
        amount = as_float(amount)
        if kind == "translate":
            M = full(translation(amount))
        elif kind == "rotate":
            M = full(rotation(amount))
        else:
            M = eye
        steps.append(Step(number, caption, kind, amount, moves, label,
                          M if "A" in moves else eye, M if "B" in moves else eye))
    return tuple(steps)


def cumulative_matrices(steps) -> Tuple[np.ndarray, np.ndarray]:
    """The world matrices of A and of B after each step.

    ``after[k] = step[k] @ after[k-1]``: each new step multiplies on the **left**,
    because it is applied after everything before it.

    Parameters
    ----------
    steps : sequence of Step
        The steps in order, e.g. :func:`construction_steps`; their matrices must have
        one shape.

    Returns
    -------
    M_A : ndarray, shape (len(steps), ..., 3, 3)
        World matrix of A after each step (the last is :func:`forearm_matrix`).
    M_B : ndarray, shape (len(steps), ..., 3, 3)
        World matrix of B after each step (the last is :func:`upper_arm_matrix`).
    """
    MA, MB = [], []
    A = B = None
    for s in steps:
        A = s.A if A is None else s.A @ A
        B = s.B if B is None else s.B @ B
        MA.append(A)
        MB.append(B)
    return np.stack(MA), np.stack(MB)


def _knob(knobs: Mapping, name):
    return knobs[name]


def tree(grouped: bool = False):
    """The arm as a transform tree (:class:`kinlab.hierarchy.Node`) with knobs ``T, u, v``.

    ``grouped=False`` is the slide's tree, one node per transform::

        T(T) -> R(u) -> T(-p) -> { B, T(q) -> R(v) -> T(-r) -> A }

    ``grouped=True`` is the slide's "other point of view": a *shoulder* node
    ``T(T) R(u) T(-p)`` above B and an *elbow* node ``T(q) R(v) T(-r)`` above A.
    Knobs are passed as ``{"T": (..., 2), "u": (...), "v": (...)}``.

    Parameters
    ----------
    grouped : bool, optional
        Whether to build the two-node "other point of view" (default False: one node
        per transform).

    Returns
    -------
    Node
        The root of a new tree (``"T(T)"``, or ``"shoulder"`` when grouped) whose
        leaves ``"A"`` and ``"B"`` carry :data:`FOREARM` and :data:`UPPER_ARM`.
    """
    A = Node("A", geometry=FOREARM, label="A (forearm)")
    B = Node("B", geometry=UPPER_ARM, label="B (upper arm)")
    if grouped:
        elbow = Node("elbow", local=lambda k: elbow_matrix(_knob(k, "v")), children=[A],
                     label="elbow\n" + r"$T(\mathbf{q})R(v)T(-\mathbf{r})$")
        return Node("shoulder", local=lambda k: upper_arm_matrix(_knob(k, "T"), _knob(k, "u")),
                    children=[B, elbow], label="shoulder\n" + r"$T(\mathbf{T})R(u)T(-\mathbf{p})$")
    Tr = Node("T(-r)", local=translation(-r), children=[A], label=r"$T(-\mathbf{r})$")
    Rv = Node("R(v)", local=lambda k: rotation(_knob(k, "v")), children=[Tr], label=r"$R(v)$")
    Tq = Node("T(q)", local=translation(q), children=[Rv], label=r"$T(\mathbf{q})$")
    Tp = Node("T(-p)", local=translation(-p), children=[B, Tq], label=r"$T(-\mathbf{p})$")
    Ru = Node("R(u)", local=lambda k: rotation(_knob(k, "u")), children=[Tp], label=r"$R(u)$")
    return Node("T(T)", local=lambda k: translation(_vec2(_knob(k, "T"), "T")), children=[Ru],
                label=r"$T(\mathbf{T})$")
