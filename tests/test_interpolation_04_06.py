"""The interpolation methods of notebooks 04-06 (matrix lerp, polar lerp, Euler lerp, the
lecture's axis-angle scheme, angular speed), against SciPy and the verified numbers of
ERRATA sections 5-7."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

from kinlab import interpolation as I
from kinlab import quaternions as Q
from kinlab import rotations as R
from kinlab.transforms import rotation_y, rotation_z

DEG = np.pi / 180


def test_lerp_matrices_handout_example():
    M = I.lerp_matrices(rotation_y(np.pi / 2), rotation_y(-np.pi / 2), 0.5)
    np.testing.assert_allclose(M, np.diag([0.0, 1.0, 0.0]), atol=1e-15)
    np.testing.assert_allclose(np.linalg.svd(M, compute_uv=False), [1, 0, 0], atol=1e-15)
    t = np.linspace(0, 1, 11)
    P = I.lerp_matrices(rotation_y(0.3), rotation_y(1.2), t)
    assert P.shape == (11, 3, 3)
    np.testing.assert_allclose(P[0], rotation_y(0.3))
    np.testing.assert_allclose(P[-1], rotation_y(1.2))


@pytest.mark.parametrize("delta", [0.4, np.pi / 2, 2.6, np.pi])
def test_lerp_determinant_formula(delta):
    t = np.linspace(0, 1, 9)
    det = np.linalg.det(I.lerp_matrices(rotation_y(0.2), rotation_y(0.2 + delta), t))
    np.testing.assert_allclose(det, 1 - 2 * t * (1 - t) * (1 - np.cos(delta)), atol=1e-14)


def test_lerp_non_degenerate_0_to_90():
    M = I.lerp_matrices(np.eye(3), rotation_y(np.pi / 2), 0.5)
    assert np.isclose(np.linalg.det(M), 0.5)
    np.testing.assert_allclose(np.linalg.svd(M, compute_uv=False), [1, np.sqrt(0.5), np.sqrt(0.5)])
    np.testing.assert_allclose(R.nearest_rotation(M), rotation_y(np.pi / 4), atol=1e-14)


def test_polar_lerp_midpoint_is_geodesic_midpoint_and_speed_is_not_constant():
    rng = np.random.default_rng(2)
    R1 = R.random_matrix(200, rng)
    R2 = R.random_matrix(200, rng)
    keep = R.angle_between(R1, R2) < np.pi - 0.05
    q1, q2 = R.quaternion_from_matrix(R1[keep]), R.quaternion_from_matrix(R2[keep])
    mid = R.matrix_from_quaternion(I.slerp(q1, q2, 0.5))
    assert R.angle_between(I.polar_lerp(R1[keep], R2[keep], 0.5), mid).max() < 1e-12
    # 0 -> 150 deg about y: t = 1/4 reaches 13.2 deg, not 37.5
    P = I.polar_lerp(np.eye(3), rotation_y(150 * DEG), 0.25)
    assert abs(R.angle_between(np.eye(3), P) / DEG - 13.2) < 0.05
    # speed: sin(delta)/det, against the numeric angular speed
    t = np.linspace(0, 1, 2001)
    path = I.polar_lerp(np.eye(3), rotation_y(150 * DEG), t)
    w = I.angular_speed(path, t)
    d = 150 * DEG
    expected = np.sin(d) / (1 - 2 * t * (1 - t) * (1 - np.cos(d)))
    np.testing.assert_allclose(w[1:-1], expected[1:-1], rtol=1e-5)


def test_lerp_euler_errata_example():
    e1, e2 = np.array([0.0, 90.0, 0.0]), np.array([90.0, 45.0, 90.0])
    A = R.matrix_from_euler(e1, "xyz", degrees=True)
    B = R.matrix_from_euler(e2, "xyz", degrees=True)
    assert abs(R.angle_between(A, B) / DEG - 45.0) < 1e-10
    t = np.array([0.1, 0.3, 0.5, 0.7, 0.9])
    pe = I.lerp_euler(e1, e2, t, "xyz", degrees=True)
    np.testing.assert_allclose(pe[2], R.matrix_from_euler([45, 67.5, 45], "xyz", degrees=True), atol=1e-15)
    key = Rotation.from_matrix(np.stack([A, B]))
    ps = Slerp([0, 1], key)(t).as_matrix()
    np.testing.assert_allclose(R.angle_between(pe, ps) / DEG, [5.8, 14.1, 17.1, 14.5, 6.2], atol=0.05)
    mid = ps[2]
    np.testing.assert_allclose(R.euler_from_matrix(mid, "xyz", degrees=True), [90, 67.5, 90], atol=1e-9)
    assert abs(R.angle_between(pe[2], mid) / DEG - 17.13) < 0.005
    with pytest.raises(ValueError):
        I.lerp_euler([0, 0], [1, 1], 0.5, "xyz")


def test_axis_angle_interpolate_pairs_unit_axis_and_edge_cases():
    assert I.interpolate_axis_angle is I.axis_angle_interpolate_pairs          # the old name still works
    ax, th = I.axis_angle_interpolate_pairs([2.0, 0, 0], 0.3, [0, 0, 5.0], 1.3, np.array([0.0, 0.5, 1.0]))
    np.testing.assert_allclose(np.linalg.norm(ax, axis=-1), 1.0)
    np.testing.assert_allclose(ax[1], [np.sqrt(0.5), 0, np.sqrt(0.5)], atol=1e-15)
    np.testing.assert_allclose(th, [0.3, 0.8, 1.3])
    ax, th = I.axis_angle_interpolate_pairs([0, 0, 1.0], 0.3, [0, 0, 1.0], 1.3, 0.5)   # parallel axes
    np.testing.assert_allclose(ax, [0, 0, 1.0])
    ax, _ = I.axis_angle_interpolate_pairs([0, 0, 1.0], 0.3, [0, 0, -1.0], 1.3, 0.5)   # opposite axes
    assert np.isfinite(ax).all() and abs(ax @ [0, 0, 1.0]) < 1e-12


@pytest.mark.parametrize("key1,key2,geo,length,dev,ratio", [
    ((np.array([1.0, 0, 0]), 90), (np.array([0, 1.0, 0]), 90), 120.0, 127.3, 19.5, 1.000),
    ((np.array([1.0, 0, 0]), 30), (np.array([0, 0, 1.0]), 150), 151.0, 173.0, 41.6, 1.641),
    ((np.array([0, 0, 1.0]), 20), (np.array([0, 0, 1.0]), 120), 100.0, 100.0, 0.0, 1.0),
])
def test_axis_angle_interpolate_errata_table(key1, key2, geo, length, dev, ratio):
    R1 = R.matrix_from_axis_angle(key1[0], key1[1] * DEG)
    R2 = R.matrix_from_axis_angle(key2[0], key2[1] * DEG)
    t = np.linspace(0, 1, 2001)
    path = I.axis_angle_interpolate(R1, R2, t)
    np.testing.assert_allclose(path[0], R1, atol=1e-13)
    np.testing.assert_allclose(path[-1], R2, atol=1e-13)
    sl = R.matrix_from_quaternion(I.slerp(R.quaternion_from_matrix(R1), R.quaternion_from_matrix(R2), t))
    assert abs(R.angle_between(R1, R2) / DEG - geo) < 0.05
    w = I.angular_speed(path, t)
    assert abs(np.trapezoid(w, t) / DEG - length) < 0.1
    assert abs(R.angle_between(path, sl).max() / DEG - dev) < 0.05
    assert abs(w.max() / w.min() - ratio) < 2e-3
    ws = I.angular_speed(sl, t)
    np.testing.assert_allclose(ws, R.angle_between(R1, R2), rtol=1e-5)


def test_axis_angle_same_axis_long_way():
    R1, R2 = rotation_z(20 * DEG), rotation_z(300 * DEG)
    t = np.linspace(0, 1, 1001)
    # the lecture's scheme with the angles as given (20 -> 300 deg) goes the long way
    ax, th = I.axis_angle_interpolate_pairs([0, 0, 1.0], 20 * DEG, [0, 0, 1.0], 300 * DEG, t)
    path = R.matrix_from_axis_angle(ax, th)
    assert abs(np.trapezoid(I.angular_speed(path, t), t) / DEG - 280) < 0.1
    sl = R.matrix_from_quaternion(I.slerp(R.quaternion_from_matrix(R1), R.quaternion_from_matrix(R2), t))
    assert abs(R.angle_between(path, sl).max() / DEG - 180) < 0.5


def test_angular_velocity_matches_scipy_for_a_constant_rate():
    w = np.array([0.3, -0.5, 0.8])
    t = np.linspace(0, 1, 21)
    R0 = Rotation.from_euler("xyz", [0.1, 0.2, 0.3])
    path = (Rotation.from_rotvec(t[:, None] * w) * R0).as_matrix()    # world-frame rate w
    np.testing.assert_allclose(I.angular_velocity(path, t), np.broadcast_to(w, (21, 3)), atol=1e-12)
    q = Q.from_scipy(Rotation.from_matrix(path).as_quat())
    np.testing.assert_allclose(I.angular_speed(q, t), np.linalg.norm(w), atol=1e-12)
    with pytest.raises(ValueError):
        I.angular_velocity(path, t[:-1])

