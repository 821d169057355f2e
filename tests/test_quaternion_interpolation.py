"""lerp / nlerp / slerp, piecewise slerp, squad and angular velocity (notebook 08's library).

SciPy is the oracle for slerp; the spline is tested for what it promises: through the keys,
unit, angular velocity continuous at the keys (piecewise slerp's is not).
"""

import warnings

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation, Slerp

from kinlab import interpolation as I
from kinlab import quaternions as Q
from kinlab import rotations as R


def test_slerp_matches_scipy():
    rng = np.random.default_rng(0)
    q1, q2 = R.random_quaternion(2, rng)
    t = np.linspace(0, 1, 11)
    ref = Slerp([0, 1], Rotation.from_quat(Q.to_scipy(np.stack([q1, q2]))))(t)
    got = Rotation.from_quat(Q.to_scipy(I.slerp(q1, q2, t)))
    assert np.max((ref.inv() * got).magnitude()) < 1e-12


@given(st.integers(0, 10_000), st.floats(0, 1))
def test_slerp_unit_constant_speed_and_endpoints(seed, t):
    q1, q2 = R.random_quaternion(2, seed)
    q = I.slerp(q1, q2, t)
    assert abs(Q.norm(q) - 1) < 1e-12
    total = Q.angle_between(q1, q2)
    assert abs(Q.angle_between(q1, q) - t * total) < 1e-9
    np.testing.assert_allclose(I.slerp(q1, q2, 0.0), q1, rtol=0, atol=1e-15)
    assert Q.angle_between(I.slerp(q1, q2, 1.0), q2) < 1e-12


def test_slerp_edge_cases_no_nan():
    q = R.quaternion_from_axis_angle([1, 2, 3], 0.7)
    np.testing.assert_allclose(I.slerp(q, q, 0.3), q, atol=1e-15)
    tiny = Q.multiply(q, R.quaternion_from_axis_angle([0, 0, 1], 2e-9))
    out = I.slerp(q, tiny, 0.5)
    assert np.all(np.isfinite(out)) and Q.angle_between(out, q) == pytest.approx(1e-9, rel=1e-6)
    # q and -q: the same rotation; with the flip nothing moves
    assert np.max(Q.angle_between(I.slerp(q, -q, np.linspace(0, 1, 5)), q)) < 1e-12
    # without the flip, opposite keys turn a full 360 deg (no NaN either)
    long = I.slerp(q, -q, np.linspace(0, 1, 9), shortest=False)
    assert np.all(np.isfinite(long)) and Q.angle_between(long[4], q) == pytest.approx(np.pi)


def test_naive_slerp_gives_nan_for_nearly_equal_keys():
    rng = np.random.default_rng(5)
    q1 = R.random_quaternion(200, rng)
    q2 = Q.multiply(q1, Q.exp(np.array([0.0, 0.0, 1e-9])))
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the teaching function returns NaN quietly
        nan = np.isnan(I.slerp_naive(q1, q2, 0.3)).any(axis=-1)
    assert nan.sum() > 50
    assert not np.isnan(I.slerp(q1, q2, 0.3)).any()


def test_shortest_flip_60_vs_300_degrees():
    q1 = Q.identity()
    q2 = -R.quaternion_from_axis_angle([0, 0, 1], np.pi / 3)
    t = np.linspace(0, 1, 301)
    for shortest, total in ((True, 60.0), (False, 300.0)):
        path = I.slerp(q1, q2, t, shortest=shortest)
        travelled = np.sum(Q.angle_between(path[1:], path[:-1]))
        assert np.rad2deg(travelled) == pytest.approx(total, abs=1e-9)


@pytest.mark.parametrize("rotation_deg, ratio", [(90.0, 1.1716), (170.0, 1.8397)])
def test_nlerp_speed_ratio_is_sec2_half_arc(rotation_deg, ratio):
    q1 = Q.identity()
    q2 = R.quaternion_from_axis_angle([1, 1, 0], np.deg2rad(rotation_deg))
    t = np.linspace(0, 1, 2001)
    w = I.angular_speed(I.nlerp(q1, q2, t), t)
    om = np.deg2rad(rotation_deg) / 2  # the arc on S^3 is half the rotation angle
    c2 = 1 - 2 * t * (1 - t) * (1 - np.cos(om))  # |chord|^2
    np.testing.assert_allclose(w[1:-1], (2 * np.sin(om) / c2)[1:-1], rtol=1e-6)
    # mid-arc to end: sec^2(Omega / 2)
    mid, end = 2 * np.sin(om) / c2[1000], 2 * np.sin(om) / c2[0]
    assert mid / end == pytest.approx(1 / np.cos(om / 2) ** 2, rel=1e-12)
    assert w[1000] / w[1] == pytest.approx(ratio, abs=2e-3)
    assert mid / end == pytest.approx(ratio, abs=1e-4)
    ws = I.angular_speed(I.slerp(q1, q2, t), t)
    np.testing.assert_allclose(ws, np.deg2rad(rotation_deg), rtol=1e-8)


def test_nlerp_opposite_without_flip_raises():
    q = Q.identity()
    with pytest.raises(ValueError, match="chord"):
        I.nlerp(q, -q, 0.5, shortest=False)


def test_angular_velocity_of_constant_rotation():
    t = np.linspace(0, 2, 21)
    axis = np.array([0.0, 0.6, 0.8])
    q = R.quaternion_from_axis_angle(axis, 1.5 * t)
    np.testing.assert_allclose(I.angular_velocity(q, t), np.broadcast_to(1.5 * axis, (21, 3)), atol=1e-12)
    np.testing.assert_allclose(I.angular_velocity(R.matrix_from_quaternion(q), t), 1.5 * np.broadcast_to(axis, (21, 3)),
                               atol=1e-12)
    # body frame: rotate the axis into the body (constant about a fixed axis: the same)
    np.testing.assert_allclose(I.angular_velocity(q, t, frame="body"), np.broadcast_to(1.5 * axis, (21, 3)), atol=1e-12)


def _keys():
    return R.quaternion_from_euler(np.deg2rad([[0, 0, 0], [0, 0, 90], [90, 0, 90], [90, 60, 180], [20, 80, 200]]),
                                   "xyz")


def test_squad_through_keys_and_unit():
    keys = _keys()
    t = np.arange(len(keys), dtype=float)
    assert np.max(Q.angle_between(I.squad(keys, t), keys)) < 1e-12
    dense = np.linspace(0, len(keys) - 1, 301)
    assert np.max(np.abs(Q.norm(I.squad(keys, dense)) - 1)) < 1e-12


@pytest.mark.parametrize("seed", range(5))
def test_squad_angular_velocity_continuous_at_keys(seed):
    keys = R.random_quaternion(6, seed)
    knots = np.arange(1, 5, dtype=float)
    jumps_squad = np.linalg.norm(I.angular_velocity_jumps(lambda t: I.squad(keys, t), knots, h=1e-6), axis=-1)
    jumps_pw = np.linalg.norm(I.angular_velocity_jumps(lambda t: I.piecewise_slerp(keys, t), knots, h=1e-6), axis=-1)
    assert np.all(jumps_squad < 1e-4)
    assert np.all(jumps_pw > 1e-2)
    # the jump shrinks with h (it is a finite-difference artefact), while piecewise slerp's does not
    coarse = np.linalg.norm(I.angular_velocity_jumps(lambda t: I.squad(keys, t), knots, h=1e-4), axis=-1)
    assert np.all(jumps_squad < coarse / 10)


def test_angular_velocity_jumps_of_piecewise_slerp_are_the_segment_change():
    keys = _keys()
    q = I._aligned_keys(keys)
    seg = 2 * Q.log(Q.canonical(Q.multiply(q[1:], Q.conjugate(q[:-1]))))  # constant w on each segment
    jumps = I.angular_velocity_jumps(lambda t: I.piecewise_slerp(keys, t), [1.0, 2.0, 3.0], h=1e-7)
    np.testing.assert_allclose(jumps, seg[1:] - seg[:-1], atol=1e-5)
    body = I.angular_velocity_jumps(lambda t: I.piecewise_slerp(keys, t), [1.0, 2.0, 3.0], frame="body")
    assert body.shape == (3, 3)


@pytest.mark.parametrize("kwargs, match", [(dict(h=0.0), "positive"), (dict(frame="moon"), "frame"),
                                           (dict(t=np.zeros((2, 2))), "1-D")])
def test_angular_velocity_jumps_errors(kwargs, match):
    args = dict(path=lambda t: I.squad(_keys(), t), t=[1.0])
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        I.angular_velocity_jumps(**args)


def test_piecewise_lerp_euler_hits_keys_and_lerps_between():
    E = np.deg2rad([[0, 0, 0], [10, 20, 30], [40, -20, 100]])
    M = I.piecewise_lerp_euler(E, np.array([0.0, 1.0, 2.0]), "xyz")
    np.testing.assert_allclose(M, R.matrix_from_euler(E, "xyz"), atol=1e-15)
    np.testing.assert_allclose(I.piecewise_lerp_euler(E, 1.5, "xyz"), R.matrix_from_euler((E[1] + E[2]) / 2, "xyz"),
                               atol=1e-15)
    np.testing.assert_allclose(I.piecewise_lerp_euler(np.rad2deg(E), 0.25, "XYZ", degrees=True),
                               I.lerp_euler(E[0], E[1], 0.25, "XYZ"), atol=1e-15)
    # its angular velocity jumps at the keys (matrices accepted by angular_velocity_jumps)
    jump = I.angular_velocity_jumps(lambda t: I.piecewise_lerp_euler(E, t, "xyz"), [1.0])
    assert np.linalg.norm(jump) > 0.1
    with pytest.raises(ValueError, match="K >= 2"):
        I.piecewise_lerp_euler(E[:1], 0.0, "xyz")
