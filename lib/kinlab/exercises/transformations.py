r"""Checkers for notebook 02 (transformations): rotate about a pivot, invert a rigid transform.

* ``rotation_about_pivot(angle, c)``: the 3x3 homogeneous matrix of the 2-D rotation by
  ``angle`` (radians, counter-clockwise) about the point ``c``, which is
  :math:`T(\mathbf c)\,R(\theta)\,T(-\mathbf c)`.
* ``rigid_inverse(M)``: the inverse of a rigid transform ``[[R, t], [0, 1]]`` (2-D 3x3
  or 3-D 4x4) without a general matrix inverse: ``[[R^T, -R^T t], [0, 1]]``.

Both refuse :func:`kinlab.transforms.rotation_about_point`, :func:`kinlab.transforms.invert_rigid`
and the placements that take their points as arguments
(:data:`kinlab.exercises._forbid.NOTEBOOK_02`).
"""

from __future__ import annotations

import numpy as np

from ..rotations import random_matrix
from ..transforms import homogeneous, invert_rigid, rotation_2d, rotation_about_point, translation
from ._core import Case, make_checker
from ._forbid import NOTEBOOK_02, own
from ._numeric import read_only

__all__ = ["check_rotation_about_pivot", "check_rigid_inverse"]

_FORBID = NOTEBOOK_02 + own(__name__, "_reference_pivot")


def _reference_pivot(angle, c):
    return rotation_about_point(rotation_2d(angle), c)


def _as_matrix(got, shape):
    try:
        g = np.asarray(got, dtype=float)
    except (TypeError, ValueError):
        return None
    return g if g.shape == shape else None


def _hint_pivot(case, expected, got):
    g = _as_matrix(got, (3, 3))
    if g is None:
        return "return a 3x3 numpy array (homogeneous 2-D matrix)."
    angle, c = case.args
    R = homogeneous(rotation_2d(angle))
    c = np.asarray(c, float)
    wrong = [
        (translation(-c) @ R @ translation(c),
         "you wrote T(-c) R T(c). The right-most matrix acts first, so T(-c) must be on the RIGHT: "
         "T(c) R T(-c) first brings the pivot to the origin, rotates, then moves it back."),
        (R, "that rotates about the origin. Bring the pivot c to the origin first, and back afterwards."),
        (translation(c) @ homogeneous(rotation_2d(-angle)) @ translation(-c),
         "the rotation turns the wrong way: positive angles are counter-clockwise, R = [[cos, -sin], [sin, cos]]."),
        (translation(c) @ R, "you forgot T(-c) on the right: without it the pivot does not stay where it is."),
        (R @ translation(-c), "you forgot T(c) on the left: the pivot has to be moved back after the rotation."),
    ]
    for W, hint in wrong:
        if np.allclose(g, W, atol=1e-9):
            return hint
    return None


check_rotation_about_pivot = make_checker(
    _reference_pivot,
    cases=read_only([
        Case(np.pi / 2, np.array([1.0, 0.0]), label="90° about (1, 0)"),
        Case(0.0, np.array([2.0, -1.0]), label="zero angle: the identity"),
        Case(np.pi / 3, np.array([0.0, 0.0]), label="pivot at the origin: a plain rotation"),
        Case(-np.pi / 4, np.array([-1.5, 2.0]), label="negative angle"),
    ]),
    random_cases=lambda rng: [Case(rng.uniform(-np.pi, np.pi), rng.uniform(-3, 3, 2), label="random")
                              for _ in range(8)],
    name="rotation_about_pivot",
    arg_names=("angle", "c"),
    hint="the pivot must stay where it is: check that your matrix maps c to c.",
    hints=_hint_pivot,
    forbid=_FORBID,
    doc="""Check ``rotation_about_pivot(angle, c)`` -> 3x3 homogeneous matrix of the rotation about c.

    Parameters
    ----------
    student : callable
        Your ``rotation_about_pivot(angle, c)``: ``angle`` a float (radians,
        counter-clockwise), ``c`` an ndarray, shape (2,), the pivot. It must return the
        homogeneous matrix, shape (3, 3), :math:`T(\\mathbf c)\\,R(\\theta)\\,T(-\\mathbf c)`, from
        ``translation``, ``rotation_2d`` and ``homogeneous`` (:func:`kinlab.transforms.rotation_about_point`
        is refused).
    """,
)


def _random_rigid(rng, n):
    if n == 3:
        R = random_matrix((), rng)
    else:
        R = rotation_2d(rng.uniform(-np.pi, np.pi))
    return homogeneous(R, rng.uniform(-3, 3, n))


def _hint_inverse(case, expected, got):
    M = np.asarray(case.args[0], float)
    n = M.shape[-1] - 1
    g = _as_matrix(got, M.shape)
    if g is None:
        return f"return a {n + 1}x{n + 1} numpy array, the same shape as M."
    R, t = M[:n, :n], M[:n, n]
    wrong = [
        (homogeneous(R.T, -t), "the rotation part R^T is right, but the translation of the inverse is -R^T t, "
                               "not -t: undo the translation first, then the rotation."),
        (homogeneous(R.T, t), "the translation of the inverse is -R^T t."),
        (homogeneous(R, -t), "the inverse of a rotation is its transpose R^T, not R."),
        (homogeneous(R.T, -t @ R.T), "the translation is -R^T t (R^T times t), not -R t."),
    ]
    for W, hint in wrong:
        if np.allclose(g, W, atol=1e-9):
            return hint
    return None


def _inverse_cases():
    return read_only([
        Case(np.eye(3), label="identity (2-D)"),
        Case(translation([2.0, -1.0]), label="pure translation (2-D)"),
        Case(homogeneous(rotation_2d(np.pi / 2), [1.0, 0.0]), label="rotate 90° then move (2-D)"),
        Case(np.eye(4), label="identity (3-D)"),
    ])


check_rigid_inverse = make_checker(
    invert_rigid,
    cases=_inverse_cases(),
    random_cases=lambda rng: ([Case(_random_rigid(rng, 2), label="random 2-D rigid") for _ in range(4)]
                              + [Case(_random_rigid(rng, 3), label="random 3-D rigid") for _ in range(4)]),
    name="rigid_inverse",
    arg_names=("M",),
    hint="test it: rigid_inverse(M) @ M should be the identity.",
    hints=_hint_inverse,
    forbid=_FORBID,
    doc="""Check ``rigid_inverse(M)`` -> the inverse of a rigid 2-D (3x3) or 3-D (4x4) transform.

    Parameters
    ----------
    student : callable
        Your ``rigid_inverse(M)``: ``M`` a rigid transform ``[[R, t], [0, 1]]``, ndarray,
        shape (3, 3) or (4, 4). It must return its inverse, same shape
        (:func:`kinlab.transforms.invert_rigid` is refused).
    """,
)
