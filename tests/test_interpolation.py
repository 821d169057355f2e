import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation, Slerp

from kinlab import interpolation as I
from kinlab import quaternions as Q
from kinlab import rotations as R
from kinlab import transforms as T
from strategies import quat

RNG = np.random.default_rng(99)
TS = np.linspace(0, 1, 41)


def qa(axis, angle):
    return R.quaternion_from_axis_angle(axis, angle)


def same_rotation(a, b, tol=1e-12):
    return np.abs(R.matrix_from_quaternion(a) - R.matrix_from_quaternion(b)).max() < tol


@given(quat, quat)
def test_slerp_matches_scipy(q1, q2):
    ours = I.slerp(q1, q2, TS)
    ref = Slerp([0, 1], Rotation.from_quat(Q.to_scipy(np.stack([q1, q2]))))(TS).as_matrix()
    assert np.abs(R.matrix_from_quaternion(ours) - ref).max() < 1e-9


def test_slerp_endpoints_are_exact():
    q1, q2 = R.random_quaternion(2, 3)
    assert np.array_equal(I.slerp(q1, q2, 0.0), q1)
    end = I.slerp(q1, q2, 1.0)
    assert np.allclose(end, q2, atol=1e-15) or np.allclose(end, -q2, atol=1e-15)


@pytest.mark.parametrize("angle", [0.0, 1e-15, 1e-12, 2e-9, 1e-6])
def test_slerp_equal_and_nearly_equal_keys(angle):
    q1 = R.random_quaternion((), 5)
    q2 = Q.multiply(qa([0.2, 0.3, -0.9], angle), q1)
    path = I.slerp(q1, q2, TS)
    assert np.all(np.isfinite(path))
    assert np.allclose(Q.norm(path), 1.0)
    assert np.allclose(Q.angle_between(q1, path), TS * angle, atol=1e-15)


def test_naive_formula_gives_nan_for_nearly_equal_keys():
    keys = R.random_quaternion(2000, 8)
    near = Q.multiply(Q.exp(np.array([1e-9, 0, 0])), keys)  # 2e-9 rad apart
    naive = I.slerp_naive(keys, near, 0.5)
    assert np.isnan(naive).any(axis=-1).sum() > 100
    assert np.isfinite(I.slerp(keys, near, 0.5)).all()


@pytest.mark.parametrize("flip", [1.0, -1.0])
def test_slerp_opposite_and_nearly_opposite_keys(flip):
    q1 = R.random_quaternion((), 6)
    q2 = flip * Q.multiply(qa([1, 0, 0], 1e-10), q1)
    path = I.slerp(q1, -q2, TS)     # nearly opposite quaternions = nearly equal rotations
    assert np.all(np.isfinite(path))
    assert Q.angle_between(q1, path).max() < 1e-9


def test_slerp_is_constant_speed_on_the_shortest_arc():
    q1, q2 = R.random_quaternion(2, 12)
    q2 = -q2 if Q.dot(q1, q2) > 0 else q2      # stored the "long" way
    theta = Q.angle_between(q1, q2)
    path = I.slerp(q1, q2, TS)
    speed = I.angular_speed(path, TS)
    assert np.allclose(speed, theta, rtol=1e-6)
    long_way = I.slerp(q1, q2, TS, shortest=False)
    assert np.isclose(I.angular_speed(long_way, TS).mean(), 2 * np.pi - theta, rtol=1e-4)


def test_long_way_for_the_errata_example():
    # 0 -> 60 deg about z with q2 stored as the negative quaternion travels 300 deg
    q1, q2 = qa([0, 0, 1], 0.0), -qa([0, 0, 1], np.pi / 3)
    t = np.linspace(0, 1, 2001)
    length = np.sum(Q.angle_between(I.slerp(q1, q2, t[:-1], shortest=False),
                                    I.slerp(q1, q2, t[1:], shortest=False)))
    assert np.isclose(np.rad2deg(length), 300.0, atol=1e-3)
    assert np.isclose(np.rad2deg(np.sum(Q.angle_between(I.slerp(q1, q2, t[:-1]),
                                                        I.slerp(q1, q2, t[1:])))), 60.0, atol=1e-3)


def test_slerp_exactly_opposite_without_flip_is_defined():
    q = R.random_quaternion((), 1)
    path = I.slerp(q, -q, TS, shortest=False)
    assert np.all(np.isfinite(path)) and np.allclose(Q.norm(path), 1)


def test_slerp_refuses_non_unit_keys():
    with pytest.raises(ValueError, match="not a unit quaternion"):
        I.slerp([2.0, 0, 0, 0], [1.0, 0, 0, 0], 0.5)


@pytest.mark.parametrize("rotation_deg, ratio", [(90, 1.17), (170, 1.84)])
def test_nlerp_speed_ratio(rotation_deg, ratio):
    # ERRATA 12: mid/end angular speed ratio sec^2(Omega/2), Omega = half the rotation angle
    q1, q2 = qa([0, 0, 1], 0.0), qa([0, 0, 1], np.deg2rad(rotation_deg))
    t = np.linspace(0, 1, 2001)
    speed = I.angular_speed(I.nlerp(q1, q2, t), t)
    omega = np.deg2rad(rotation_deg) / 2
    assert np.isclose(speed[1000] / speed[1], 1 / np.cos(omega / 2) ** 2, rtol=2e-3)
    assert round(speed[1000] / speed[1], 2) == ratio
    # same midpoint as slerp
    assert same_rotation(I.nlerp(q1, q2, 0.5), I.slerp(q1, q2, 0.5))


def test_nlerp_through_zero_is_an_error():
    q = R.random_quaternion((), 2)
    with pytest.raises(ValueError, match="passes through 0"):
        I.nlerp(q, -q, 0.5, shortest=False)


def test_lerp_of_quaternions_is_the_chord():
    q1, q2 = R.random_quaternion(2, 4)
    mid = I.lerp(q1, q2, 0.5)
    assert np.allclose(mid, (q1 + q2) / 2)


def test_matrix_lerp_of_the_handout_example():
    Rp, Rm = T.rotation_y(np.pi / 2), T.rotation_y(-np.pi / 2)
    half = I.lerp_matrices(Rp, Rm, 0.5)
    assert np.allclose(half, np.diag([0.0, 1.0, 0.0]), atol=1e-15)
    assert np.isclose(np.linalg.det(half), 0.0)
    assert np.allclose(np.linalg.svd(half, compute_uv=False), [1, 0, 0], atol=1e-15)


@given(st.floats(-3, 3), st.floats(-3, 3), st.floats(0, 1))
def test_matrix_lerp_determinant_formula(a, b, t):
    M = I.lerp_matrices(T.rotation_y(a), T.rotation_y(b), t)
    assert np.isclose(np.linalg.det(M), 1 - 2 * t * (1 - t) * (1 - np.cos(b - a)), atol=1e-12)


def test_polar_lerp_midpoint_is_the_geodesic_midpoint():
    q1, q2 = R.random_quaternion(500, 21), R.random_quaternion(500, 22)
    keep = Q.angle_between(q1, q2) < np.pi - 1e-3
    R1, R2 = R.matrix_from_quaternion(q1[keep]), R.matrix_from_quaternion(q2[keep])
    mid = I.polar_lerp(R1, R2, 0.5)
    geo = R.matrix_from_quaternion(I.slerp(q1[keep], q2[keep], 0.5))
    assert np.abs(mid - geo).max() < 1e-12
    # but not at constant speed: 0 -> 150 deg, t = 1/4 gives 13.2 deg instead of 37.5
    quarter = I.polar_lerp(np.eye(3), T.rotation_y(np.deg2rad(150)), 0.25)
    assert np.isclose(np.rad2deg(R.angle_between(np.eye(3), quarter)), 13.2, atol=0.05)


def test_euler_lerp_of_the_handout_example():
    e1, e2 = [0, 90, 0], [90, 45, 90]
    R1 = R.matrix_from_euler(e1, "xyz", degrees=True)
    R2 = R.matrix_from_euler(e2, "xyz", degrees=True)
    assert np.isclose(np.rad2deg(R.angle_between(R1, R2)), 45.0)
    true_mid = R.matrix_from_quaternion(I.slerp(R.quaternion_from_matrix(R1), R.quaternion_from_matrix(R2), 0.5))
    assert np.allclose(true_mid, R.matrix_from_euler([90, 67.5, 90], "xyz", degrees=True))
    lerped = I.lerp_euler(e1, e2, 0.5, "xyz", degrees=True)
    assert np.allclose(lerped, R.matrix_from_euler([45, 67.5, 45], "xyz", degrees=True))
    assert np.isclose(np.rad2deg(R.angle_between(lerped, true_mid)), 17.126, atol=1e-3)


def test_axis_angle_interpolation_against_slerp():
    # same axis, small turn: identical to slerp
    R1, R2 = T.rotation_z(np.deg2rad(20)), T.rotation_z(np.deg2rad(120))
    t = np.linspace(0, 1, 11)
    aa = I.axis_angle_interpolate(R1, R2, t)
    sl = R.matrix_from_quaternion(I.slerp(R.quaternion_from_matrix(R1), R.quaternion_from_matrix(R2), t))
    assert np.abs(aa - sl).max() < 1e-12
    # 90 about x -> 90 about y: 19.5 deg off slerp at k = 0.5 (ERRATA 7)
    R1, R2 = T.rotation_x(np.pi / 2), T.rotation_y(np.pi / 2)
    mid = I.axis_angle_interpolate(R1, R2, 0.5)
    slm = R.matrix_from_quaternion(I.slerp(R.quaternion_from_matrix(R1), R.quaternion_from_matrix(R2), 0.5))
    assert np.isclose(np.rad2deg(R.angle_between(mid, slm)), 19.47, atol=0.01)


def test_axis_angle_interpolation_parallel_and_opposite_axes():
    ax, an = I.axis_angle_interpolate_pairs([0, 0, 1], 0.2, [0, 0, 2], 1.2, np.linspace(0, 1, 5))
    assert np.allclose(ax, [0, 0, 1]) and np.allclose(an, np.linspace(0.2, 1.2, 5))
    ax, an = I.axis_angle_interpolate_pairs([0, 0, 1], 0.2, [0, 0, -1], 0.4, np.linspace(0, 1, 5))
    assert np.all(np.isfinite(ax)) and np.allclose(np.linalg.norm(ax, axis=-1), 1)
    assert np.allclose(ax[-1], [0, 0, -1], atol=1e-12)
    # the handout's long-way example: 20 -> 300 deg about the same axis travels 280 deg
    t = np.linspace(0, 1, 1001)
    ax, an = I.axis_angle_interpolate_pairs([0, 0, 1], np.deg2rad(20), [0, 0, 1], np.deg2rad(300), t)
    path = R.matrix_from_axis_angle(ax, an)
    assert np.isclose(np.rad2deg(R.angle_between(path[:-1], path[1:]).sum()), 280, atol=1e-6)


def test_squad_passes_through_keys_and_is_smooth():
    keys = R.random_quaternion(6, 31)
    t = np.arange(6.0)
    assert np.all([same_rotation(a, b) for a, b in zip(I.squad(keys, t), keys)])
    jumps_pw, jumps_sq = [], []
    h = 1e-4
    for k in range(1, 5):
        tl, tr = np.array([k - 2 * h, k - h, k]), np.array([k, k + h, k + 2 * h])
        for f, out in ((I.squad, jumps_sq), (I.piecewise_slerp, jumps_pw)):
            wl = I.angular_velocity(f(keys, tl), tl)[-1]
            wr = I.angular_velocity(f(keys, tr), tr)[0]
            out.append(np.linalg.norm(wl - wr))
    assert max(jumps_sq) < 0.01       # continuous (the residue is the one-sided difference, O(h))
    assert min(jumps_pw) > 0.1        # piecewise slerp jumps at every interior key


def test_squad_with_two_keys_is_slerp():
    q1, q2 = R.random_quaternion(2, 40)
    t = np.linspace(0, 1, 9)
    assert np.allclose(R.matrix_from_quaternion(I.squad(np.stack([q1, q2]), t)),
                       R.matrix_from_quaternion(I.slerp(q1, q2, t)), atol=1e-12)


def test_squad_key_validation():
    with pytest.raises(ValueError, match="K >= 2"):
        I.squad(R.random_quaternion(1, 0), 0.0)


def test_angular_velocity_of_a_constant_rotation_rate():
    axis = np.array([0.0, 0.6, 0.8])
    t = np.linspace(0, 2, 201)
    path = qa(axis, 1.5 * t)
    w = I.angular_velocity(path, t)
    assert np.allclose(w, 1.5 * axis, atol=1e-10)
    # body frame = world frame for a rotation about a fixed axis; differ for a composed motion
    base = R.matrix_from_euler([0.4, -0.3, 1.0], "xyz")
    moving = np.einsum("ij,tjk->tik", base, R.matrix_from_quaternion(path))   # R(t) = B Rot(t)
    wb = I.angular_velocity(moving, t, frame="body")
    ww = I.angular_velocity(moving, t, frame="world")
    assert np.allclose(wb, 1.5 * axis, atol=1e-10)
    assert np.allclose(ww, 1.5 * base @ axis, atol=1e-10)
    with pytest.raises(ValueError):
        I.angular_velocity(path, t[:-1])
