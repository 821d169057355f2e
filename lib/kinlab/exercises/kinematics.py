"""Checkers for the exercises of notebook 03 (forward and inverse kinematics).

* :func:`check_chain_points` - ``chain_points(lengths, angles) -> (n + 1, 2)``: forward
  kinematics of a planar chain of any number of links (the notebook shows two), every
  joint from the base at the origin to the end, angles relative to the previous link.
* :func:`check_two_link_angles` - ``two_link_angles(x, y, l1, l2) -> (u, v)``: the
  elbow-down inverse kinematics of the two-link arm, derived by the student (the notebook
  does not print the formulas). Checked by its properties: the arm must reach the target
  with ``0 <= v <= pi``; there is no hidden reference.

Both refuse answers that call a solver of :mod:`kinlab.ik` (:func:`~kinlab.ik.planar_chain_points`,
:func:`~kinlab.ik.two_link`, :func:`~kinlab.ik.two_bone_ik`, :func:`~kinlab.ik.solve_planar_ik`) or
:func:`kinlab.keyframing.two_link_ik` (:data:`kinlab.exercises._forbid.NOTEBOOK_03`).
"""

from __future__ import annotations

import numpy as np

from ..ik import planar_chain_points, two_link
from ._core import Case, close, make_checker, not_numbers
from ._forbid import NOTEBOOK_03, own
from ._numeric import read_only

__all__ = ["check_chain_points", "check_two_link_angles"]

_FORBID = NOTEBOOK_03 + own(__name__, "_chain_reference")


def _as(x):
    try:
        return np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        return None


# -- 1. forward kinematics of an n-link chain ---------------------------------------------------

def _chain_reference(lengths, angles):
    return planar_chain_points(lengths, angles)


def _absolute(lengths, angles):
    """The chain with every angle measured from the x axis (the typical mistake)."""
    L, a = np.asarray(lengths, float), np.asarray(angles, float)
    steps = L[:, None] * np.stack([np.cos(a), np.sin(a)], -1)
    return np.vstack([[0.0, 0.0], np.cumsum(steps, axis=0)])


def _chain_hints(case, expected, got):
    lengths, angles = case.args
    g = _as(got)
    n = len(lengths)
    if g is None:
        return None
    if g.shape == (2,) and close(g, expected[-1]):
        return f"that is the end point only; return every joint, the base first: shape ({n + 1}, 2)"
    if g.shape == (n, 2) and close(g, expected[1:]):
        return f"the base (0, 0) is missing: the first row is the base, then the {n} joints that follow it"
    if g.shape == (n + 1, 2) and close(g, _absolute(lengths, angles)):
        return ("each angle is measured from the previous link, not from the x axis: "
                "a link's direction is the sum of its own angle and all the angles before it")
    if g.shape == (n + 1, 2) and close(g, expected[:, ::-1]):
        return "x and y are swapped (x goes with the cosine)"
    if g.shape == (n + 1, 2) and close(g, planar_chain_points(lengths, np.deg2rad(angles))):
        return "the angles are already in radians: do not convert them"
    if g.shape == (n + 1, 2) and close(g, planar_chain_points(lengths, np.cumsum(angles))):
        return "the angles were summed twice: the running sum of the angles is already each link's direction"
    if g.shape != (n + 1, 2):
        return f"expected one row (x, y) per joint, base included: shape ({n + 1}, 2)"
    return None


def _chain_random(rng):
    out = []
    for n in (1, 3, 4, 5, 6):
        L = rng.uniform(0.3, 2.0, n)
        out.append(Case(L, rng.uniform(-np.pi, np.pi, n), label=f"{n} links"))
    for _ in range(6):
        n = int(rng.integers(2, 8))
        out.append(Case(rng.uniform(0.3, 2.0, n), rng.uniform(-np.pi, np.pi, n)))
    return out


check_chain_points = make_checker(
    _chain_reference,
    cases=read_only([
        Case(np.array([2.0, 1.5]), np.array([0.0, 0.0]), label="two links, stretched along x"),
        Case(np.array([2.0, 1.5]), np.array([np.pi / 2, -np.pi / 2]), label="up, then turned back to +x"),
        Case(np.array([1.0, 1.0, 1.0]), np.array([0.0, np.pi / 2, np.pi / 2]), label="three links, a U shape"),
        Case(np.array([1.2, 1.0, 0.8, 0.5]), np.array([0.3, 0.3, 0.3, 0.3]), label="four links curling")]),
    random_cases=_chain_random,
    name="chain_points",
    arg_names=["lengths", "angles"],
    hint="walk along the chain: keep a running direction (the angles add up) and a running position "
         "(each link adds its length in that direction)",
    hints=_chain_hints,
    forbid=_FORBID,
    doc="""Check ``chain_points(lengths, angles)`` -> the (n + 1, 2) joint positions of a planar chain, base first.

    Parameters
    ----------
    student : callable
        Your ``chain_points(lengths, angles)``: ``lengths`` and ``angles`` ndarrays,
        shape (n,), for any number n of links; each angle (radians) relative to the
        previous link. It must return the joints from the base at the origin to the end,
        shape (n + 1, 2). It may not call :func:`kinlab.ik.planar_chain_points` or the other
        solvers of :mod:`kinlab.ik`.
    """,
)


# -- 2. two-link IK, derived ------------------------------------------------------------------------

def _end(l1, l2, u, v):
    return np.array([l1 * np.cos(u) + l2 * np.cos(u + v), l1 * np.sin(u) + l2 * np.sin(u + v)])


def _pair(got):
    """``(u, v)`` as floats, or a sentence why ``got`` is not two numbers."""
    why = not_numbers(got)
    if why is not None:
        return None, why
    g = np.asarray(got, dtype=float)
    if g.shape != (2,):
        if g.shape == ():
            return None, "expected the two angles (u, v), got one number"
        return None, f"expected the two angles (u, v), got shape {g.shape}"
    if not np.all(np.isfinite(g)):
        return None, f"the result is not finite: (u, v) = ({g[0]}, {g[1]})"
    return (float(g[0]), float(g[1])), None


def _ik_verify(case, got):
    x, y, l1, l2 = case.args
    uv, why = _pair(got)
    if why:
        return why
    u, v = uv
    reach = _end(l1, l2, u, v)
    miss = float(np.hypot(*(reach - (x, y))))
    if miss > 1e-8 * (l1 + l2):
        return (f"with u = {u:.6g}, v = {v:.6g} the hand is at ({reach[0]:.6g}, {reach[1]:.6g}), "
                f"{miss:.3g} from the target ({x:.6g}, {y:.6g})")
    if not -1e-9 <= v <= np.pi + 1e-9:
        return f"the hand reaches the target, but v = {v:.6g}: the elbow-down solution has 0 <= v <= pi"
    return None


def _ik_hints(case, expected, got):
    x, y, l1, l2 = case.args
    uv, why = _pair(got)
    if uv is None:
        if "not finite" in (why or ""):
            return ("NaN: at the edge of the reachable ring round-off can push the cosine of the elbow angle "
                    "a hair past +-1; clip it to [-1, 1] before arccos")
        return None
    u, v = uv
    true_u, true_v = (float(a) for a in two_link([x, y], l1, l2, warn=False).elbow_down)
    same = lambda a, b: abs(np.arctan2(np.sin(a - b), np.cos(a - b))) < 1e-6     # noqa: E731
    if same(v, -true_v) and same(u, float(two_link([x, y], l1, l2, warn=False).elbow_up[0])):
        return "that is the elbow-up solution (v < 0); the exercise asks for the one with v >= 0"
    if same(v, np.pi - true_v):
        return ("v is the inside angle of the triangle at the elbow; the joint angle is measured from the "
                "straight arm (v = 0 stretched), so the two add up to pi")
    if same(v, np.degrees(true_v)) or same(u, np.degrees(true_u)):
        return "return radians, not degrees"
    if same(v, true_v) and same(u, true_u + np.pi):
        return ("u is off by 180 degrees: arctan(y / x) cannot tell the target (x, y) from (-x, -y); "
                "np.arctan2(y, x) gives the direction in every quadrant")
    if same(v, true_v) and not same(u, true_u):
        return ("v is right, u is not: the upper arm does not point at the target; "
                "find the angle at the shoulder between the upper arm and the line to the target "
                "(draw the triangle), and mind which side of that line the elbow lies on")
    return None


def _reachable(rng, n):
    out = []
    while len(out) < n:
        l1, l2 = rng.uniform(0.5, 3.0, 2)
        d = rng.uniform(abs(l1 - l2) + 1e-3, l1 + l2 - 1e-3)
        a = rng.uniform(-np.pi, np.pi)
        out.append(Case(float(d * np.cos(a)), float(d * np.sin(a)), float(l1), float(l2)))
    return out


def _edge_cases():
    a = 0.1       # at this angle (x^2 + y^2 - l1^2 - l2^2) / (2 l1 l2) rounds to 1 + 2e-16
    return [Case(1.0, 2.5, 2.0, 1.5, label="the target of section 8"),
            Case(-2.0, -1.0, 2.0, 1.5, label="behind and below the shoulder (x < 0)"),
            Case(0.0, 2.5, 2.0, 1.5, label="d^2 = l1^2 + l2^2: a right angle at the elbow"),
            Case(float(3.5 * np.cos(a)), float(3.5 * np.sin(a)), 2.0, 1.5, label="on the outer edge: stretched"),
            Case(0.0, -0.5, 2.0, 1.5, label="on the inner edge: folded back")]


check_two_link_angles = make_checker(
    None,
    cases=_edge_cases(),
    random_cases=lambda rng: _reachable(rng, 20),
    name="two_link_angles",
    arg_names=["x", "y", "l1", "l2"],
    verify=_ik_verify,
    hint=("the shoulder, the elbow and the target make a triangle with sides l1, l2 and d; the law of cosines "
          "in that triangle gives the elbow, then the shoulder is the target's direction corrected by the "
          "angle between the upper arm and the line to the target"),
    hints=_ik_hints,
    forbid=_FORBID,
    doc="""Check ``two_link_angles(x, y, l1, l2) -> (u, v)``: the elbow-down IK (v >= 0) reaches the target.

    Parameters
    ----------
    student : callable
        Your ``two_link_angles(x, y, l1, l2)``: a reachable target ``(x, y)`` and the two
        link lengths (floats). It must return the shoulder and elbow angles ``(u, v)`` in
        radians (two numbers) with ``0 <= v <= pi`` that put the hand on the target. No
        reference: checked by where the arm ends. It may not call
        :func:`kinlab.ik.two_link` or the other solvers of :mod:`kinlab.ik`.
    """,
)
