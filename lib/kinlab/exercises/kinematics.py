"""Checkers for the exercises of notebook 03 (forward and inverse kinematics).

* :func:`check_fk_two_link` - ``fk_two_link(l1, l2, theta1, theta2) -> (x, y)``: where the
  end of a planar two-link arm is, with ``theta2`` relative to the first link.
* :func:`check_elbow_angle` - ``elbow_angle(x, y, l1, l2) -> v``: the elbow angle of the
  elbow-down solution (``v >= 0``) from the law of cosines, radians.
"""

from __future__ import annotations

import numpy as np

from ..ik import planar_chain_points, two_link
from ._core import Case, close, make_checker

__all__ = ["check_fk_two_link", "check_elbow_angle"]


def _fk_reference(l1, l2, theta1, theta2):
    return planar_chain_points([l1, l2], [theta1, theta2])[-1]


def _fk_hints(case, expected, got):
    l1, l2, t1, t2 = case.args
    if close(got, planar_chain_points([l1, l2], [t1, t2])[1]):
        return "that is the elbow; add the forearm, l2 long, to reach the end of the arm"
    if close(got, l1 * np.array([np.cos(t1), np.sin(t1)]) + l2 * np.array([np.cos(t2), np.sin(t2)])):
        return "theta2 is measured from the upper arm, not from the x axis: the forearm points at theta1 + theta2"
    if close(got, expected[::-1]):
        return "x and y are swapped: x = l1 cos(theta1) + ..., y = l1 sin(theta1) + ..."
    if close(got, _fk_reference(l1, l2, np.deg2rad(t1), np.deg2rad(t2))):
        return "the angles are already in radians: use np.cos(theta1), not np.cos(np.radians(theta1))"
    return None


check_fk_two_link = make_checker(
    _fk_reference,
    cases=[Case(2.0, 1.5, 0.0, 0.0, label="stretched along x"),
           Case(2.0, 1.5, np.pi / 2, 0.0, label="straight up"),
           Case(2.0, 1.5, 0.0, np.pi / 2, label="elbow at 90 degrees"),
           Case(2.0, 1.5, 0.3, np.pi, label="folded back")],
    random_cases=lambda rng: [Case(float(rng.uniform(0.5, 3)), float(rng.uniform(0.5, 3)),
                                   float(rng.uniform(-np.pi, np.pi)), float(rng.uniform(-np.pi, np.pi)))
                              for _ in range(20)],
    name="fk_two_link",
    arg_names=["l1", "l2", "theta1", "theta2"],
    hint="the elbow is at l1 (cos theta1, sin theta1); the forearm adds l2 (cos(theta1 + theta2), "
         "sin(theta1 + theta2))",
    hints=_fk_hints,
    doc="Check fk_two_link(l1, l2, theta1, theta2) -> the end point (x, y) of a planar two-link arm.",
)


def _elbow_reference(x, y, l1, l2):
    return float(two_link([x, y], l1, l2, warn=False).elbow_down[1])


def _elbow_hints(case, expected, got):
    try:
        g = float(np.asarray(got, dtype=float))
    except (TypeError, ValueError):
        return "return one number: the elbow angle in radians"
    if np.isclose(g, np.pi - expected, atol=1e-9):
        return ("that is the inside angle of the triangle at the elbow; the joint angle is measured from "
                "the straight arm, so it is pi minus that (use d^2 - l1^2 - l2^2 in the numerator)")
    if np.isclose(g, -expected, atol=1e-9):
        return "that is the elbow-up solution; the elbow-down one is the positive angle"
    if np.isclose(g, np.degrees(expected), atol=1e-6):
        return "the answer should be in radians, not degrees"
    return None


def _reachable_targets(rng, n):
    out = []
    while len(out) < n:
        l1, l2 = rng.uniform(0.5, 3, 2)
        d = rng.uniform(abs(l1 - l2) + 1e-3, l1 + l2 - 1e-3)
        a = rng.uniform(-np.pi, np.pi)
        out.append(Case(float(d * np.cos(a)), float(d * np.sin(a)), float(l1), float(l2)))
    return out


check_elbow_angle = make_checker(
    _elbow_reference,
    cases=[Case(3.5, 0.0, 2.0, 1.5, label="fully stretched: 0"),
           Case(0.0, 2.5, 2.0, 1.5, label="d^2 = l1^2 + l2^2: a right angle"),
           Case(-1.0, 1.0, 2.0, 1.5),
           Case(0.5, 0.0, 2.0, 1.5, label="fully folded: pi")],
    random_cases=lambda rng: _reachable_targets(rng, 20),
    name="elbow_angle",
    arg_names=["x", "y", "l1", "l2"],
    hint="law of cosines: cos v = (x^2 + y^2 - l1^2 - l2^2) / (2 l1 l2), and v = arccos(...) >= 0",
    hints=_elbow_hints,
    doc="Check elbow_angle(x, y, l1, l2) -> the elbow-down joint angle (>= 0, radians).",
)
