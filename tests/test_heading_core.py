import numpy as np
import pytest

from kinlab import heading as H
from kinlab import quaternions as Q
from kinlab import rotations as R
from kinlab.transforms import rotation_x, rotation_y, rotation_z

RNG = np.random.default_rng(13)


def amc_root(rx, ry, rz):
    """CMU root rotation M = Rz(rz) Ry(ry) Rx(rx), degrees."""
    return R.matrix_from_euler([rx, ry, rz], "xyz", degrees=True)


def test_raw_ry_is_not_the_yaw():
    M = rotation_y(np.deg2rad(150))
    rx, ry, rz = R.euler_from_matrix(M, "xyz", degrees=True)
    assert np.allclose(np.abs([rx, rz]), 180) and np.isclose(ry, 30)
    for method in H.YAW_METHODS:
        assert np.isclose(np.rad2deg(H.yaw_of(amc_root(rx, ry, rz), method)), 150)


def test_yaw_pitch_roll_example():
    # yaw 40, pitch 20, roll 10 (Y-X-Z): AMC ry = 35.98 (ERRATA 13)
    M = rotation_y(np.deg2rad(40)) @ rotation_x(np.deg2rad(20)) @ rotation_z(np.deg2rad(10))
    assert np.isclose(R.euler_from_matrix(M, "xyz", degrees=True)[1], 35.98, atol=0.005)
    assert np.isclose(np.rad2deg(H.yaw_of(M)), 40)


@pytest.mark.parametrize("method", H.YAW_METHODS)
def test_split_yaw_recomposes(method):
    Ms = R.random_matrix(2000, 3)
    yaw, rest = H.split_yaw(Ms, method)
    assert np.abs(rotation_y(yaw) @ rest - Ms).max() < 1e-14
    if method == "yxz":
        assert np.abs(rest[:, 0, 2]).max() < 1e-14     # rest's forward axis has no x part
    elif method == "yzx":
        assert np.abs(rest[:, 2, 0]).max() < 1e-14     # rest's left axis has no z part
    else:
        q = R.quaternion_from_matrix(rest)
        assert np.abs(q[:, 2]).max() < 1e-12            # swing: no y component


def test_yaw_roll_pitch_is_the_slides_order_and_survives_its_lock():
    rng = np.random.default_rng(4)
    y, r, p = rng.uniform(-3, 3, 300), rng.uniform(-1.5, 1.5, 300), rng.uniform(-3, 3, 300)
    M = rotation_y(y) @ rotation_z(r) @ rotation_x(p)
    y2, r2, p2 = H.yaw_roll_pitch(M)
    assert np.abs(rotation_y(y2) @ rotation_z(r2) @ rotation_x(p2) - M).max() < 1e-13
    assert np.allclose(H.wrap(y2 - y), 0) and np.allclose(r2, r)
    # lying on one side (roll 90 deg): only yaw - pitch (or yaw + pitch) is defined
    for roll in (np.pi / 2, -np.pi / 2):
        L = rotation_y(0.4) @ rotation_z(roll) @ rotation_x(0.3)
        y3, r3, p3 = H.yaw_roll_pitch(L)
        assert p3 == 0 and np.isclose(r3, roll) and np.abs(rotation_y(y3) @ rotation_z(r3) - L).max() < 1e-12
    # the three headings agree for an upright pose
    upright = rotation_y(y) @ rotation_x(rng.normal(0, 0.03, 300)) @ rotation_z(rng.normal(0, 0.03, 300))
    for m in ("yzx", "swing-twist"):
        assert np.abs(H.wrap(H.yaw_of(upright, m) - H.yaw_of(upright))).max() < np.deg2rad(0.5)   # 2nd order in tilt
    assert np.allclose(H.yaw_of(M, "euler"), H.yaw_of(M, "yxz"))


def test_rest_angles_need_no_heading():
    G = R.random_matrix(200, 6)
    assert np.allclose(H.rest_angles(G), H.rest_angles(H.split_yaw(G)[1]))
    with pytest.raises(ValueError, match="yaw_roll_pitch"):
        H.rest_angles(G, "yzx")


def test_swing_twist():
    q = R.random_quaternion(1000, 5)
    tw, sw = H.swing_twist(q)
    assert np.allclose(Q.multiply(tw, sw), q)
    assert np.allclose(tw[:, [1, 3]], 0)
    assert np.abs(sw[:, 2]).max() < 1e-12
    # a pure yaw is all twist; a pure tilt all swing
    qy = R.quaternion_from_axis_angle([0, 1, 0], 0.7)
    assert np.allclose(H.swing_twist(qy)[0], qy)
    with pytest.raises(ValueError, match="undefined"):
        H.swing_twist(R.quaternion_from_axis_angle([1, 0, 0], np.pi))


def test_the_two_definitions_agree_for_small_tilts_and_differ_otherwise():
    yaw = RNG.uniform(-np.pi, np.pi, 500)
    small = rotation_y(yaw) @ rotation_x(RNG.normal(0, 0.05, 500)) @ rotation_z(RNG.normal(0, 0.05, 500))
    d = H.wrap(H.yaw_of(small, "yxz") - H.yaw_of(small, "swing-twist"))
    assert np.abs(d).max() < np.deg2rad(0.5)
    big = rotation_y(yaw) @ rotation_x(np.full(500, 0.6)) @ rotation_z(np.full(500, 0.6))
    assert np.abs(H.wrap(H.yaw_of(big, "yxz") - H.yaw_of(big, "swing-twist"))).max() > np.deg2rad(3)


def test_singularities():
    eps = 1e-4
    prone = rotation_x(np.full(2, np.pi / 2 - 1e-8))      # body z nearly vertical
    bumped = prone @ rotation_y(np.array([0.0, eps]))
    jump = abs(H.wrap(np.diff(H.yaw_of(bumped, "yxz"))))
    assert jump > np.deg2rad(10)                             # tiny change, big yaw change
    sideways = rotation_z(np.full(2, np.pi / 2 - 1e-8)) @ rotation_y(np.array([0.0, eps]))   # body x nearly vertical
    assert abs(H.wrap(np.diff(H.yaw_of(sideways, "yzx")))) > np.deg2rad(10)
    assert abs(H.wrap(np.diff(H.yaw_of(sideways, "yxz")))) < np.deg2rad(0.1)
    upside = rotation_x(np.full(2, np.pi - 1e-8)) @ rotation_z(np.array([0.0, eps]))
    assert abs(H.wrap(np.diff(H.yaw_of(upside, "swing-twist")))) > np.deg2rad(10)


def test_deltas_wrap():
    yaw = np.deg2rad([170.0, 179.0, -179.0, -170.0])
    assert np.allclose(np.rad2deg(H.yaw_deltas(yaw)), [9, 2, 9])
    assert np.isclose(H.wrap(np.pi), np.pi) and np.isclose(H.wrap(-np.pi), np.pi)
    with pytest.raises(ValueError):
        H.yaw_of(np.eye(3), "bogus")
