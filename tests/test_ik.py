"""Inverse kinematics: analytic two-link IK, iterative planar IK, two-bone 3-D IK."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from kinlab.ik import (
    UnreachableTargetWarning,
    planar_chain_jacobian,
    planar_chain_points,
    solve_planar_ik,
    two_bone_ik,
    two_link,
)

L1, L2 = 2.0, 1.5  # the arm of notebook 01


def _annulus(rng, n, lo, hi):
    d = rng.uniform(lo, hi, n)
    a = rng.uniform(-np.pi, np.pi, n)
    return np.stack([d * np.cos(a), d * np.sin(a)], axis=-1)


def test_both_solutions_reach_reachable_targets():
    rng = np.random.default_rng(1)
    T = _annulus(rng, 500, abs(L1 - L2) + 1e-6, L1 + L2 - 1e-6)
    sol = two_link(T, L1, L2)
    assert sol.elbow_down.shape == sol.elbow_up.shape == (500, 2)
    assert np.all(sol.reachable)
    for angles in (sol.elbow_down, sol.elbow_up):
        end = planar_chain_points([L1, L2], angles)[:, -1]
        assert np.abs(end - T).max() < 1e-12
    assert np.all(sol.elbow_down[:, 1] >= 0) and np.all(sol.elbow_up[:, 1] <= 0)
    assert np.allclose(sol.elbow_down[:, 1], -sol.elbow_up[:, 1])
    # the two elbows are mirror images about the line from the shoulder to the target
    e_down = planar_chain_points([L1, L2], sol.elbow_down)[:, 1]
    e_up = planar_chain_points([L1, L2], sol.elbow_up)[:, 1]
    u = T / np.linalg.norm(T, axis=1, keepdims=True)
    reflect = 2 * np.sum(e_down * u, axis=1, keepdims=True) * u - e_down
    assert np.abs(reflect - e_up).max() < 1e-12
    # elbow down: for a target on +x the elbow is below the line
    one = two_link([3.0, 0.0], L1, L2)
    assert planar_chain_points([L1, L2], one.elbow_down)[1, 1] < 0 < planar_chain_points([L1, L2], one.elbow_up)[1, 1]


def test_law_of_cosines():
    x, y = 1.0, 2.5
    sol = two_link([x, y], L1, L2)
    v = np.arccos((x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2))
    assert sol.elbow_down[1] == pytest.approx(v)
    u = np.arctan2(y, x) - np.arctan2(L2 * np.sin(v), L1 + L2 * np.cos(v))
    assert sol.elbow_down[0] == pytest.approx(u)


@pytest.mark.parametrize("d", [L1 + L2, abs(L1 - L2)])
def test_boundary_targets_are_reachable(d):
    sol = two_link([0.0, d], L1, L2, warn=True)
    assert bool(sol.reachable)
    assert np.allclose(planar_chain_points([L1, L2], sol.elbow_up)[-1], [0.0, d])
    assert np.allclose(sol.elbow_up, sol.elbow_down, atol=1e-7) or np.allclose(abs(sol.elbow_up[1]), np.pi)


def test_unreachable_targets_are_clamped_to_the_nearest_point():
    rng = np.random.default_rng(2)
    far = _annulus(rng, 50, L1 + L2 + 0.01, 10.0)
    near = _annulus(rng, 50, 0.01, abs(L1 - L2) - 0.01)
    T = np.concatenate([far, near])
    with pytest.warns(UnreachableTargetWarning, match="100 of 100 targets are out of reach"):
        sol = two_link(T, L1, L2)
    assert not np.any(sol.reachable)
    d = np.linalg.norm(T, axis=1)
    # the reached point is on the same ray, on the boundary of the reachable ring
    r = np.linalg.norm(sol.target, axis=1)
    assert np.allclose(r[:50], L1 + L2) and np.allclose(r[50:], abs(L1 - L2))
    assert np.allclose(sol.target[:, 0] * T[:, 1] - sol.target[:, 1] * T[:, 0], 0.0, atol=1e-12)
    assert np.allclose(sol.clamp_distance, np.abs(d - r))
    for angles in (sol.elbow_down, sol.elbow_up):
        assert np.allclose(planar_chain_points([L1, L2], angles)[:, -1], sol.target)
    # nearest: no reachable end point (a fine sample of the ring) is closer to the target
    dd = np.linspace(abs(L1 - L2), L1 + L2, 200)
    aa = np.linspace(-np.pi, np.pi, 721)
    ring = (dd[:, None, None] * np.stack([np.cos(aa), np.sin(aa)], -1)[None]).reshape(-1, 2)
    best = np.min(np.linalg.norm(ring[None] - T[:, None], axis=-1), axis=1)
    assert np.all(sol.clamp_distance <= best + 1e-12)


def test_warning_can_be_turned_off_and_status_says_why():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        sol = two_link([5.0, 0.0], L1, L2, warn=False)
    assert sol.status.startswith("out of reach: clamped to the nearest reachable point (1.5 away)")
    assert two_link([1.0, 1.0], L1, L2).status == "reachable"
    with pytest.warns(UnreachableTargetWarning, match="the target is out of reach of a 2 \\+ 1.5 arm"):
        two_link([5.0, 0.0], L1, L2)
    statuses = two_link([[1.0, 1.0], [9.0, 0.0]], L1, L2, warn=False).status
    assert statuses[0] == "reachable" and statuses[1].startswith("out of reach")


def test_target_at_the_base():
    sol = two_link([0.0, 0.0], L1, L2, warn=False)
    assert not bool(sol.reachable) and np.allclose(sol.target, [0.5, 0.0])
    equal = two_link([0.0, 0.0], 1.0, 1.0)
    assert bool(equal.reachable)
    assert np.allclose(planar_chain_points([1.0, 1.0], equal.elbow_down)[-1], 0.0, atol=1e-12)


def test_base_offset_and_bad_input():
    sol = two_link([3.0, 2.0], L1, L2, base=(1.0, 1.0))
    assert np.allclose(planar_chain_points([L1, L2], sol.elbow_down, base=(1.0, 1.0))[-1], [3.0, 2.0])
    with pytest.raises(ValueError, match="positive"):
        two_link([1.0, 0.0], -1.0, 1.0)
    with pytest.raises(ValueError, match="shape"):
        two_link([1.0, 0.0, 0.0], L1, L2)
    with pytest.raises(ValueError, match="NaN"):
        two_link([np.nan, 0.0], L1, L2)


def test_planar_chain_points_and_jacobian():
    L = np.array([1.0, 0.7, 0.5, 0.3])
    th = np.array([0.3, -0.4, 0.9, 0.2])
    P = planar_chain_points(L, th)
    assert P.shape == (5, 2) and np.allclose(P[0], 0)
    assert np.allclose(np.linalg.norm(np.diff(P, axis=0), axis=1), L)
    a = np.cumsum(th)
    assert np.allclose(P[-1], [np.sum(L * np.cos(a)), np.sum(L * np.sin(a))])
    J = planar_chain_jacobian(L, th)
    h = 1e-6
    num = np.stack([(planar_chain_points(L, th + h * e)[-1] - planar_chain_points(L, th - h * e)[-1]) / (2 * h)
                    for e in np.eye(4)], axis=-1)
    assert np.allclose(J, num, atol=1e-8)
    batch = planar_chain_points(L, np.zeros((3, 2, 4)))
    assert batch.shape == (3, 2, 5, 2)


CHAIN = np.array([1.0, 0.8, 0.6, 0.4])


@pytest.mark.parametrize("method", ["dls", "ccd"])
def test_iterative_ik_converges(method):
    rng = np.random.default_rng(3)
    T = _annulus(rng, 40, 0.3, CHAIN.sum() * 0.95)
    res = solve_planar_ik(CHAIN, T, method=method, tol=1e-8, max_iter=500)
    assert np.all(res.converged), res.error.max()
    assert np.abs(planar_chain_points(CHAIN, res.angles)[:, -1] - T).max() <= 1e-8
    assert np.allclose(res.position, planar_chain_points(CHAIN, res.angles)[:, -1])
    assert res.history.shape[1:] == (40,) and np.all(res.history[-1] <= 1e-8)
    assert np.all(res.iterations >= 1)


def test_dls_error_decreases_and_is_deterministic():
    target = [1.2, 1.9]
    a = solve_planar_ik(CHAIN, target, initial=[0.1, 0.2, 0.3, 0.4])
    b = solve_planar_ik(CHAIN, target, initial=[0.1, 0.2, 0.3, 0.4])
    assert np.array_equal(a.angles, b.angles) and a.iterations == b.iterations
    h = a.history
    assert h[0] > 1.0 and h[-1] <= 1e-6
    assert np.all(np.diff(h) <= 0)  # no step goes further away


def test_redundancy_different_starts_different_solutions():
    """A 4-link chain reaching a point: each start finds its own solution, all exact."""
    target = np.array([1.3, 1.1])
    starts = np.array([[0.0, 0.0, 0.0, 0.0], [1.5, -1.0, -1.0, 0.5], [-0.5, 1.5, 1.0, -1.5], [2.5, -2.0, 0.5, 1.0]])
    res = solve_planar_ik(CHAIN, target, initial=starts, tol=1e-10, max_iter=500)
    assert np.all(res.converged)
    ends = planar_chain_points(CHAIN, res.angles)[:, -1]
    assert np.abs(ends - target).max() < 1e-10
    wrapped = (res.angles + np.pi) % (2 * np.pi) - np.pi
    gaps = [np.abs(wrapped[i] - wrapped[j]).max() for i in range(4) for j in range(i + 1, 4)]
    assert min(gaps) > 0.3  # genuinely different joint angles ...
    elbows = planar_chain_points(CHAIN, res.angles)[:, 1:-1]
    assert min(np.abs(elbows[i] - elbows[j]).max() for i in range(4) for j in range(i + 1, 4)) > 0.1  # ... and poses


def test_unreachable_target_ends_stretched_towards_it():
    target = np.array([4.0, 3.0])  # 5 away; the chain is 2.8 long
    res = solve_planar_ik(CHAIN, target, max_iter=300)
    assert not bool(res.converged)
    # damped steps slow down near the stretched (singular) pose, but get there
    assert res.error == pytest.approx(5.0 - CHAIN.sum(), abs=1e-3)
    assert np.all(np.diff(res.history) <= 1e-12)
    assert np.allclose(res.position / np.linalg.norm(res.position), target / 5.0, atol=1e-3)


def test_iterative_ik_checks_input():
    with pytest.raises(ValueError, match="method"):
        solve_planar_ik(CHAIN, [1.0, 1.0], method="newton")
    with pytest.raises(ValueError, match="lengths"):
        solve_planar_ik([1.0, -1.0], [1.0, 1.0])
    with pytest.raises(ValueError, match="shape"):
        solve_planar_ik(CHAIN, [1.0, 1.0], initial=[0.0, 0.0])


@given(st.floats(0.2, 3.0), st.floats(0.2, 3.0), st.floats(0.0, 1.0), st.floats(-np.pi, np.pi))
def test_two_link_property(l1, l2, frac, angle):
    lo, hi = abs(l1 - l2), l1 + l2
    d = lo + frac * (hi - lo)
    T = [d * np.cos(angle), d * np.sin(angle)]
    sol = two_link(T, l1, l2, warn=False)
    assert bool(sol.reachable)
    for a in (sol.elbow_down, sol.elbow_up):
        assert np.allclose(planar_chain_points([l1, l2], a)[-1], T, atol=1e-9 * hi)


def test_two_bone_ik():
    rng = np.random.default_rng(4)
    start = rng.normal(size=(200, 3))
    d = rng.uniform(0.2, 1.7, 200)
    u = rng.normal(size=(200, 3))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    target = start + d[:, None] * u
    pole = rng.normal(size=(200, 3))
    mid, end, ok = two_bone_ik(start, target, 1.0, 0.8, pole)
    assert np.all(ok) and np.allclose(end, target)
    assert np.allclose(np.linalg.norm(mid - start, axis=1), 1.0)
    assert np.allclose(np.linalg.norm(target - mid, axis=1), 0.8)
    # the middle joint is in the plane of start, target and pole, on the pole's side
    n = np.cross(target - start, pole)
    assert np.allclose(np.einsum("fi,fi->f", mid - start, n), 0.0, atol=1e-9)
    side = pole - np.einsum("fi,fi->f", pole, u)[:, None] * u
    assert np.all(np.einsum("fi,fi->f", mid - start, side) >= -1e-12)
    far = two_bone_ik([0.0, 0, 0], [0.0, -5.0, 0], 1.0, 0.8, [0.0, 0, 1])
    assert not bool(far[2]) and np.allclose(far[1], [0, -1.8, 0]) and np.allclose(far[0], [0, -1.0, 0])
    with pytest.raises(ValueError, match="parallel"):
        two_bone_ik([0.0, 0, 0], [0.0, -1.0, 0], 1.0, 0.8, [0.0, 1.0, 0])
