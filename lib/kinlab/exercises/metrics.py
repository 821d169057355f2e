"""Checkers for notebook 11 (evaluation functions).

* :func:`check_geodesic_angles` - ``geodesic_angles(Ra, Rb) -> theta``: the per-joint
  rotation angle between two stacks of rotation matrices ``(..., 3, 3)``, in ``[0, pi]``.
* :func:`check_alignment_angle` - ``alignment_angle(P, Q, w) -> theta``: the rotation about
  +y of Kovar & Gleicher's closed-form alignment of point cloud ``Q`` to ``P``.
"""

from __future__ import annotations

import numpy as np

from ..metrics import point_cloud_alignment
from ..rotations import angle_between, matrix_from_axis_angle, random_matrices
from ..transforms import rotation_y
from ._core import Case, close, compare_allclose, compare_angles, make_checker

__all__ = ["check_geodesic_angles", "check_alignment_angle"]


def _as(x):
    try:
        return np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        return None


# -- 1. geodesic angles ----------------------------------------------------------------------

def _geo_hints(case, expected, got):
    Ra, Rb = case.args
    g = _as(got)
    if g is None:
        return "return an array of angles, one per rotation pair"
    if g.shape == expected.shape and np.isnan(g).any():
        return ("NaN: round-off can push (trace - 1) / 2 a hair above 1 for equal rotations; "
                "clip it to [-1, 1] before np.arccos")
    if close(g, angle_between(np.swapaxes(Ra, -1, -2), Rb), atol=1e-7):
        return "that is the angle of Ra @ Rb; the rotation from Ra to Rb is Ra.T @ Rb"
    if close(g, np.rad2deg(expected), 1e-5):
        return "return radians, not degrees"
    tr = np.trace(np.swapaxes(Ra, -1, -2) @ Rb, axis1=-2, axis2=-1)
    if close(g, np.arccos(np.clip(tr / 3, -1, 1)), atol=1e-7):
        return "cos(theta) = (trace - 1) / 2 (a rotation by theta has trace 1 + 2 cos theta)"
    if g.shape != expected.shape:
        return "one angle per pair: sum over the matrix indices only, keep the leading dimensions"
    return None


def _geo_random(rng):
    A = random_matrices((4, 5), rng)
    B = random_matrices((4, 5), rng)
    small = A @ matrix_from_axis_angle(rng.normal(size=(4, 5, 3)), rng.uniform(0, 1e-3, (4, 5)))
    return [Case(A, B, label="random rotations, 4 x 5 joints"), Case(A, small, label="tiny differences")]


def _equal_pairs():
    R = random_matrices(40, np.random.default_rng(7))
    return Case(R, R.copy(), label="equal rotations: the angle is 0")


check_geodesic_angles = make_checker(
    angle_between,
    cases=[Case(np.eye(3), rotation_y(0.5), label="0.5 rad about y"),
           Case(rotation_y(np.array([0.3, -2.0])), rotation_y(np.array([0.1, 2.0])),
                label="across 180 deg: the angle is 4 - 2 pi, not 4"),
           Case(np.eye(3), matrix_from_axis_angle([1.0, 1.0, 0.0], np.pi), label="a half turn: pi"),
           _equal_pairs()],
    random_cases=_geo_random,
    name="geodesic_angles",
    arg_names=["Ra", "Rb"],
    compare=lambda e, g: compare_allclose(e, g, atol=1e-7),
    hint="theta = arccos((trace(Ra^T Rb) - 1) / 2), computed for every pair along the leading dimensions",
    hints=_geo_hints,
    doc="Check geodesic_angles(Ra, Rb) -> the rotation angle between Ra and Rb, shape (...), radians.",
)


# -- 2. the Kovar-Gleicher alignment angle -------------------------------------------------------

def _kg_reference(P, Q, w):
    return float(point_cloud_alignment(P, Q, w)[0])


def _kg_hints(case, expected, got):
    P, Q, w = case.args
    g = _as(got)
    if g is None or g.shape != ():
        return "return one angle (radians)"
    d = float(np.arctan2(np.sin(g - expected), np.cos(g - expected)))
    if abs(abs(d) - np.pi) < 1e-6:
        return ("off by 180 deg: np.arctan(num / den) lands on the cost maximum when den < 0; "
                "use np.arctan2(num, den)")
    if abs(np.arctan2(np.sin(g + expected), np.cos(g + expected))) < 1e-6:
        return ("the sign is flipped: theta rotates Q onto P, and num = sum w (x z' - x' z) - "
                "(xbar zbar' - xbar' zbar) / W with the primed values from Q")
    # with plain means for the centring terms
    W = w.sum()
    x, z, xq, zq = P[:, 0], P[:, 2], Q[:, 0], Q[:, 2]
    xb, zb, xqb, zqb = (w * x).sum(), (w * z).sum(), (w * xq).sum(), (w * zq).sum()
    A = (w * (x * zq - xq * z)).sum() - (xb * zqb - xqb * zb) / W ** 2
    B = (w * (x * xq + z * zq)).sum() - (xb * xqb + zb * zqb) / W ** 2
    if abs(np.arctan2(np.sin(g - np.arctan2(A, B)), np.cos(g - np.arctan2(A, B)))) < 1e-9:
        return "x-bar is a weighted SUM (sum of w_i x_i), and the correction term divides by W once"
    return None


def _cloud(rng, n, angle, noise):
    P = rng.normal(size=(n, 3)) * [3.0, 1.0, 3.0]
    t = np.array([rng.normal() * 5, 0.0, rng.normal() * 5])
    Q = (rotation_y(-angle) @ (P - t).T).T + noise * rng.normal(size=(n, 3))
    return P, Q


def _kg_random(rng):
    out = []
    for _ in range(10):
        P, Q = _cloud(rng, int(rng.integers(4, 30)), float(rng.uniform(-np.pi, np.pi)), 0.3)
        out.append(Case(P, Q, rng.uniform(0.1, 2.0, len(P))))
    return out


def _fixed_cases():
    rng = np.random.default_rng(42)
    P, Q = _cloud(rng, 12, 2.8, 0.0)
    P2, Q2 = _cloud(rng, 9, -0.7, 0.2)
    return [Case(P, Q, np.ones(12), label="an exact turn of 2.8 rad (the denominator is negative)"),
            Case(P2, Q2, np.linspace(0.5, 2.0, 9), label="a noisy turn, uneven weights")]


check_alignment_angle = make_checker(
    _kg_reference,
    cases=_fixed_cases(),
    random_cases=_kg_random,
    name="alignment_angle",
    arg_names=["P", "Q", "w"],
    compare=lambda e, g: compare_angles(e, g, atol=1e-9),
    hint="theta = atan2(A, B) with A = sum w (x z' - x' z) - (xbar zbar' - xbar' zbar) / W and "
         "B = sum w (x x' + z z') - (xbar xbar' + zbar zbar') / W, bars being weighted sums",
    hints=_kg_hints,
    doc="Check alignment_angle(P, Q, w) -> theta of the closed-form floor alignment of Q to P (radians).",
)
