"""Checker for notebook 08: slerp with its edge cases.

Fixed cases come first: ``t = 0`` and ``1``, equal keys, keys 1e-9 rad apart (the naive
formula gives NaN), keys on opposite sides (``q1 . q2 < 0``: the shortest-path flip), and
``q`` with ``-q`` (the same rotation: nothing should move). Results are compared as
rotations (``q`` and ``-q`` both right).

It refuses :func:`kinlab.interpolation.slerp` and everything that returns it (slerp as printed,
nlerp, piecewise slerp, squad, quaternion powers, the symbolic weights:
:data:`kinlab.exercises._forbid.NOTEBOOK_08`). The reference and the hints use functions bound
here at import, so a notebook that installs its own (``I.slerp = slerp``) does not change what
is checked.
"""

from __future__ import annotations

import numpy as np

from ..interpolation import nlerp, slerp
from ..quaternions import multiply
from ..rotations import quaternion_from_axis_angle, random_quaternion
from ._core import Case, close, compare_rotation_quaternion, make_checker
from ._forbid import NOTEBOOK_08, own
from ._numeric import read_only

__all__ = ["check_slerp"]

_FORBID = NOTEBOOK_08 + own(__name__, "_slerp_reference")


def _slerp_reference(q1, q2, t):
    return slerp(q1, q2, t)


def _slerp_hints(case, expected, got):
    q1, q2, t = case.args
    try:
        g = np.asarray(got, float)
    except (TypeError, ValueError):
        return None
    if g.shape == (4,) and not np.all(np.isfinite(g)):
        return ("NaN or infinity: for (nearly) equal keys sin(theta) is 0 and acos(q1 . q2) rounds to 0,"
                " so the weights are 0/0. When theta is tiny use nlerp (or write the weights with"
                " np.sinc), and compute theta = 2 atan2(|q1 - q2|, |q1 + q2|) rather than acos.")
    if close(g, slerp(q1, q2, t, shortest=False), up_to_sign=True):
        return ("this is the long way round: when q1 . q2 < 0, replace q2 by -q2 first (the same"
                " rotation), so the arc is at most 90 degrees on the 4-D sphere.")
    if close(g, slerp(q1, q2, 1.0 - t), up_to_sign=True):
        return "t runs the wrong way: t = 0 must give q1 and t = 1 must give q2."
    if g.shape == (4,) and abs(np.linalg.norm(g) - 1.0) > 1e-6:
        return ("the result is not a unit quaternion: check the weights sin((1-t) theta)/sin theta and "
                "sin(t theta)/sin theta.")
    if close(g, nlerp(q1, q2, t), atol=1e-9, up_to_sign=True):
        return "that is nlerp (same path, wrong spacing): slerp uses the sine weights."
    return None


def _random_cases(rng):
    k = random_quaternion((6, 2), rng)
    return [Case(a, b, float(t), label="random") for (a, b), t in zip(k, rng.random(6))]


_qa = quaternion_from_axis_angle([1.0, 2.0, 2.0], 1.1)
_qb = quaternion_from_axis_angle([0.0, -1.0, 3.0], 2.0)
_tiny = multiply(_qa, quaternion_from_axis_angle([0.0, 0.6, 0.8], 1e-9))
_neg = -quaternion_from_axis_angle([0.0, 0.0, 1.0], np.pi / 3)  # 60 deg about z, stored as -q

check_slerp = make_checker(
    _slerp_reference,
    cases=read_only([
        Case(_qa, _qb, 0.0, label="t = 0 gives q1"),
        Case(_qa, _qb, 1.0, label="t = 1 gives q2"),
        Case(_qa, _qb, 0.5, label="halfway"),
        Case(_qa, _qa.copy(), 0.3, label="equal keys"),
        Case(_qa, _tiny, 0.4, label="keys 1e-9 rad apart"),
        Case(np.array([1.0, 0, 0, 0]), _neg, 0.5, label="q1 . q2 < 0: 60 deg about z stored as -q"),
        Case(_qb, -_qb, 0.7, label="q and -q: the same rotation, nothing moves"),
    ]),
    random_cases=_random_cases,
    name="slerp",
    arg_names=("q1", "q2", "t"),
    compare=compare_rotation_quaternion,
    hint=("slerp = sin((1-t) theta)/sin(theta) q1 + sin(t theta)/sin(theta) q2 with cos(theta) = q1 . q2, "
          "after the flip."),
    hints=_slerp_hints,
    forbid=_FORBID,
    doc="""Check ``slerp(q1, q2, t)`` for unit quaternions q1, q2 (shape (4,)) and a float t in [0, 1].

    Parameters
    ----------
    student : callable
        Your ``slerp(q1, q2, t)``: ``q1``, ``q2`` unit quaternions, ndarrays, shape (4,),
        ``[s, x, y, z]``; ``t`` a float in [0, 1]. It must return the interpolated unit
        quaternion, shape (4,), along the shortest path (``q`` and ``-q`` both pass).
        :func:`kinlab.interpolation.slerp`, ``slerp_naive``, ``nlerp`` and the functions
        that return slerp are refused.
    """,
)
