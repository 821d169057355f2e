r"""Checkers for notebook 01 (hierarchies): extend the arm with a hand.

The hand C is a third link. In its own coordinates it has a wrist point :data:`s` and a
fingertip :data:`f`. It hangs from the forearm A: C's point s is attached to A's hand
end ``kinlab.arm.e``, and the new knob ``w`` (wrist angle, radians) turns C about it.
The student writes

* ``hand_matrix(T, u, v, w)``: C's world matrix (3x3), and
* ``fingertip(T, u, v, w)``: the world position (2,) of the fingertip f.

The reference is the hierarchy one level deeper,
:math:`M_C = M_A\,T(\mathbf e)\,R(w)\,T(-\mathbf s)`, computed from the checker's own copies of
the lecture's points. Both checkers refuse the placements that take their points as arguments
(:func:`kinlab.arm.part_matrix`, the symbolic arm's) and :func:`kinlab.ik.planar_chain_points`
(:data:`kinlab.exercises._forbid.NOTEBOOK_01`).
"""

from __future__ import annotations

import numpy as np

from .. import arm as _arm
from ..transforms import homogeneous, rotation_2d, transform_points, translation
from ._core import Case, make_checker
from ._forbid import NOTEBOOK_01, own
from ._numeric import read_only

__all__ = ["HAND_LENGTH", "HAND", "check_hand_matrix", "check_fingertip"]  # and the points s, f

#: Length of the hand, wrist s to fingertip f.
HAND_LENGTH = 0.6
#: Wrist point of the hand C (C's own coordinates).
s = np.array([0.5, 0.5])
#: Fingertip of the hand C (C's own coordinates).
f = np.array([0.5 + HAND_LENGTH, 0.5])
s.setflags(write=False)
f.setflags(write=False)
#: Outline of the hand C (own coordinates), for drawing.
HAND = _arm.capsule(s, f, 0.17, 0.12)

ARGS = ("T", "u", "v", "w")


def _kept(x):
    a = np.array(x, dtype=float)
    a.setflags(write=False)
    return a


# The checker's own copies of the lecture's points, taken at import: the references and the
# hints read only these, never the public names (``kinlab.arm.e``, this module's ``s`` and ``f``),
# which a notebook cell or a student's function can rebind. Every verdict is computed from the
# lecture's arm and hand.
_P, _Q, _R, _E = (_kept(x) for x in (_arm.p, _arm.q, _arm.r, _arm.e))
_S, _F = _kept(s), _kept(f)


def _rot(a):
    return homogeneous(rotation_2d(a))


def _hand_local(w, first=_S, second=_E):
    return translation(second) @ _rot(w) @ translation(-np.asarray(first))


def _arm_matrices(T, u, v):
    """``(M_A, M_B)`` of the lecture's arm, from the checker's copies of its points."""
    M_B = translation(T) @ _rot(u) @ translation(-_P)
    return M_B @ translation(_Q) @ _rot(v) @ translation(-_R), M_B


def _reference_matrix(T, u, v, w):
    return _arm_matrices(T, u, v)[0] @ _hand_local(w)


def _reference_tip(T, u, v, w):
    return transform_points(_reference_matrix(T, u, v, w), _F)


_FORBID = NOTEBOOK_01 + own(__name__, "_reference_matrix", "_reference_tip", "_hand_local", "_arm_matrices")


def _mistakes(T, u, v, w):
    """The classic wrong hand matrices, each with the hint that explains it."""
    M_A, M_B = _arm_matrices(T, u, v)
    local = _hand_local(w)
    e, s, rotation = _E, _S, _rot
    return [
        (local @ M_A, "the hand's own transform T(e) R(w) T(-s) must go on the RIGHT of M_A: "
                      "M_C = M_A T(e) R(w) T(-s). A child's local transform acts first, so it sits "
                      "next to the point."),
        (M_A @ translation(-s) @ rotation(w) @ translation(e),
         "read the product right to left: first T(-s) brings the wrist s to the origin, then R(w) "
         "turns the hand, then T(e) moves s onto A's end e. So it is T(e) R(w) T(-s), not T(-s) R(w) T(e)."),
        (M_B @ local, "the hand hangs from the forearm A, not from the upper arm B: start from M_A."),
        (M_A @ translation(s) @ rotation(w) @ translation(-e),
         "s is the hand's point and e is A's point: bring s to the origin with T(-s), and move it to e with T(e)."),
        (M_A @ translation(e) @ rotation(w),
         "you forgot T(-s): without it the hand turns about its own origin, not about its wrist s."),
        (rotation(w) @ M_A @ translation(e) @ translation(-s),
         "R(w) on the left turns the hand about the WORLD origin; the wrist rotation belongs between "
         "T(e) and T(-s)."),
    ]


def _hint_matrix(case, expected, got):
    try:
        g = np.asarray(got, dtype=float)
    except (TypeError, ValueError):
        return None
    if g.shape != (3, 3):
        return "return the 3x3 homogeneous matrix of the hand (a numpy array)."
    for wrong, hint in _mistakes(*case.args):
        if np.allclose(g, wrong, atol=1e-9):
            return hint
    return None


def _hint_tip(case, expected, got):
    try:
        g = np.asarray(got, dtype=float)
    except (TypeError, ValueError):
        return None
    if g.shape == (3,):
        return "return the point as (x, y): drop the homogeneous w = 1."
    if g.shape != (2,):
        return None
    for wrong, hint in _mistakes(*case.args):
        if np.allclose(g, transform_points(wrong, _F), atol=1e-9):
            return hint
    if np.allclose(g, transform_points(_reference_matrix(*case.args), _S), atol=1e-9):
        return "that is where the wrist s is; the fingertip is the hand's point f."
    return None


def _fixed_cases():
    return read_only([
        Case(np.array([0.0, 0.0]), 0.0, 0.0, 0.0, label="all knobs zero: the arm lies along +x"),
        Case(np.array([0.0, 0.0]), 0.0, 0.0, np.pi / 2, label="wrist only, 90°"),
        Case(np.array([1.0, -0.5]), np.pi / 2, 0.0, 0.0, label="shoulder 90°, moved"),
        Case(np.array([0.5, 0.5]), np.pi / 6, -np.pi / 3, np.pi / 4, label="all three angles"),
    ])


def _random_cases(rng):
    return [Case(rng.uniform(-2, 2, 2), *rng.uniform(-np.pi, np.pi, 3), label="random knobs") for _ in range(8)]


check_hand_matrix = make_checker(
    _reference_matrix,
    cases=_fixed_cases(),
    random_cases=_random_cases,
    name="hand_matrix",
    arg_names=ARGS,
    hint="M_C is the forearm's world matrix times the hand's own transform: attach s to e, turn by w.",
    hints=_hint_matrix,
    forbid=_FORBID,
    doc="""Check ``hand_matrix(T, u, v, w)`` -> the hand's 3x3 world matrix, on fixed and random knobs.

    Parameters
    ----------
    student : callable
        Your ``hand_matrix(T, u, v, w)``: ``T`` an ndarray, shape (2,), the shoulder
        translation, ``u``, ``v``, ``w`` the shoulder, elbow and wrist angles (floats,
        radians). It must return the hand C's world matrix, shape (3, 3), homogeneous,
        :math:`M_C = M_A\\,T(\\mathbf e)\\,R(w)\\,T(-\\mathbf s)`, built from
        ``arm.forearm_matrix``, ``arm.rotation`` and ``translation``
        (:func:`kinlab.arm.part_matrix` and the symbolic placements are refused).
    """,
)

check_fingertip = make_checker(
    _reference_tip,
    cases=_fixed_cases(),
    random_cases=_random_cases,
    name="fingertip",
    arg_names=ARGS,
    hint="the fingertip is the hand's point f moved by the hand's world matrix.",
    hints=_hint_tip,
    forbid=_FORBID,
    doc="""Check ``fingertip(T, u, v, w)`` -> the world position (2,) of the fingertip f.

    Parameters
    ----------
    student : callable
        Your ``fingertip(T, u, v, w)``, with the knobs of :func:`check_hand_matrix`. It
        must return the world position of the hand's point :data:`f`, shape (2,)
        (:func:`kinlab.ik.planar_chain_points` is refused).
    """,
)
