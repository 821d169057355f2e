import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from kinlab import heading
from kinlab import quaternions as Q
from kinlab import rotations as R
from kinlab import transforms as T
from strategies import edge_angle, quat, unit_vec

SEQS = R.EULER_SEQUENCES
TAIT_BRYAN = [s for s in SEQS if s[0].lower() != s[2].lower()]
PROPER = [s for s in SEQS if s[0].lower() == s[2].lower()]
RNG = np.random.default_rng(2026)
ANG = RNG.uniform(-np.pi, np.pi, (4000, 3))
Qs = R.random_quaternion(4000, RNG)
Ms = R.matrix_from_quaternion(Qs)
PRECISION = 1e-9  # the goal: rebuilt rotations within 1e-9 (max abs entry)


def quiet(f, *a, **k):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # ours and SciPy's gimbal-lock warnings
        return f(*a, **k)


def test_24_conventions():
    assert len(SEQS) == 24 and len(set(SEQS)) == 24
    assert len(TAIT_BRYAN) == 12 and len(PROPER) == 12


@pytest.mark.parametrize("seq", SEQS)
def test_matrix_from_euler_matches_scipy_and_the_product(seq):
    M = R.matrix_from_euler(ANG, seq)
    assert np.abs(M - Rotation.from_euler(seq, ANG).as_matrix()).max() < 1e-14
    E = [R.elementary_rotation(c.lower(), ANG[:, i]) for i, c in enumerate(seq)]
    prod = E[0] @ E[1] @ E[2] if seq.isupper() else E[2] @ E[1] @ E[0]
    assert np.abs(M - prod).max() < 1e-14


def test_documented_products():
    a, b, c = 0.3, -1.1, 2.0
    assert np.allclose(R.matrix_from_euler([a, b, c], "xyz"), T.rotation_z(c) @ T.rotation_y(b) @ T.rotation_x(a))
    assert np.allclose(R.matrix_from_euler([a, b, c], "XYZ"), T.rotation_x(a) @ T.rotation_y(b) @ T.rotation_z(c))
    assert np.allclose(R.matrix_from_euler([a, b, c], "XYZ"), R.matrix_from_euler([c, b, a], "zyx"))
    assert np.allclose(R.matrix_from_euler([30, 40, 50], "xyz", degrees=True),
                       R.matrix_from_euler(np.deg2rad([30, 40, 50]), "xyz"))


@pytest.mark.parametrize("seq", SEQS)
def test_euler_round_trip_and_scipy_angles(seq):
    ang = quiet(R.euler_from_matrix, Ms, seq)
    assert np.abs(R.matrix_from_euler(ang, seq) - Ms).max() < 1e-14
    ref = quiet(Rotation.from_matrix(Ms).as_euler, seq)
    # away from the lock the angles are unique: they must equal SciPy's
    mid = ang[:, 1]
    away = (np.abs(np.cos(mid)) > 1e-3) if seq in TAIT_BRYAN else (np.abs(np.sin(mid)) > 1e-3)
    assert np.abs(R.wrap_angle(ang[away] - ref[away])).max() < 1e-10
    # documented ranges
    assert np.all((ang[:, [0, 2]] >= -np.pi) & (ang[:, [0, 2]] < np.pi))
    if seq in TAIT_BRYAN:
        assert np.all(np.abs(mid) <= np.pi / 2)
    else:
        assert np.all((mid >= 0) & (mid <= np.pi))


@settings(max_examples=60)
@given(st.sampled_from(SEQS), st.tuples(edge_angle, edge_angle, edge_angle).map(np.array))
def test_euler_round_trip_at_the_edges(seq, ang):
    M = R.matrix_from_euler(ang, seq)
    back = quiet(R.euler_from_matrix, M, seq)
    assert np.abs(R.matrix_from_euler(back, seq) - M).max() < PRECISION


@pytest.mark.parametrize("seq", SEQS)
@pytest.mark.parametrize("offset", [0.0, 1e-14, 1e-12, 1e-10, 1e-8, 1e-6])
@pytest.mark.parametrize("side", [1.0, -1.0])
def test_gimbal_lock_in_every_order(seq, offset, side):
    locks = [0.0, np.pi] if seq in PROPER else [np.pi / 2, -np.pi / 2]
    for lock in locks:
        ang = RNG.uniform(-np.pi, np.pi, (50, 3))
        ang[:, 1] = lock + side * offset
        M = R.matrix_from_euler(ang, seq)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            back = R.euler_from_matrix(M, seq)
        lock_warnings = [w for w in caught if issubclass(w.category, R.GimbalLockWarning)]
        if offset <= 1e-8:
            assert len(lock_warnings) == 1
            assert "third angle is set to 0" in str(lock_warnings[0].message)
        else:
            assert not lock_warnings
        if offset == 0.0:
            assert np.all(back[:, 2] == 0.0)          # the documented choice
        # the rebuilt matrix is exact either way
        assert np.abs(R.matrix_from_euler(back, seq) - M).max() < PRECISION


def test_no_warning_when_asked():
    M = R.matrix_from_euler([0.2, np.pi / 2, 0.3], "xyz")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        R.euler_from_matrix(M, "xyz", warn=False)


@pytest.mark.parametrize("seq", PROPER)
def test_near_identity_proper_euler_is_at_least_as_precise_as_scipy(seq):
    tiny = RNG.uniform(-1e-5, 1e-5, (500, 3))
    M = R.matrix_from_euler(tiny, seq)
    ours = np.abs(R.matrix_from_euler(quiet(R.euler_from_matrix, M, seq), seq) - M).max()
    theirs = np.abs(Rotation.from_euler(seq, quiet(Rotation.from_matrix(M).as_euler, seq)).as_matrix() - M).max()
    assert ours < PRECISION
    assert ours <= max(theirs, 1e-15)


@pytest.mark.parametrize("seq", SEQS)
def test_quaternion_euler_conversions(seq):
    q = R.quaternion_from_euler(ANG, seq)
    ref = Q.from_scipy(Rotation.from_euler(seq, ANG).as_quat(canonical=True))
    assert np.abs(q - ref).max() < 1e-14
    back = quiet(R.euler_from_quaternion, Qs, seq)
    assert np.abs(R.matrix_from_euler(back, seq) - Ms).max() < 1e-14


def test_euler_sequence_errors():
    for bad in ["xxy", "xyy", "xYz", "abc", "xy", "xyzx", 3]:
        with pytest.raises(ValueError):
            R.matrix_from_euler([0, 0, 0], bad)
    assert R.equivalent_euler("xyz") == "ZYX"
    assert R.equivalent_euler("ZXZ") == "zxz"
    assert "R = R_z(c) R_y(b) R_x(a)" in R.describe_euler("xyz")
    assert "R = R_x(a) R_y(b) R_z(c)" in R.describe_euler("XYZ")


def test_matrix_from_quaternion_matches_scipy():
    assert np.abs(Ms - Rotation.from_quat(Q.to_scipy(Qs)).as_matrix()).max() < 1e-15 * 4


def test_matrix_from_quaternion_refuses_non_unit():
    with pytest.raises(ValueError, match="not a unit quaternion"):
        R.matrix_from_quaternion([1.0, 1.0, 0, 0])
    big = np.tile([1.0, 0, 0, 0], (10000, 1))
    big[9000] = [1.0, 0.1, 0, 0]
    with pytest.raises(ValueError, match="1 of 10000"):
        R.matrix_from_quaternion(big)
    assert np.allclose(R.matrix_from_quaternion([2.0, 0, 0, 0], normalize=True), np.eye(3))


def test_quaternion_from_matrix_matches_scipy_everywhere():
    q = R.quaternion_from_matrix(Ms)
    assert np.abs(q - Q.canonical(Qs)).max() < 1e-15 * 8
    # Shepperd branches: near 180 deg about each axis, near identity, exact half turns
    specials = [T.rotation_x(np.pi), T.rotation_y(np.pi), T.rotation_z(np.pi),
                T.rotation_x(np.pi - 1e-9), R.matrix_from_axis_angle([1, 1, 1], np.pi),
                R.matrix_from_axis_angle([1, -2, 0.5], 1e-10), np.eye(3)]
    for M in specials:
        q = R.quaternion_from_matrix(M)
        assert np.abs(R.matrix_from_quaternion(q) - M).max() < 1e-15 * 8
        assert q[0] >= 0


def test_rotation_checks():
    with pytest.raises(ValueError, match="not a rotation matrix"):
        R.quaternion_from_matrix(2 * np.eye(3))
    with pytest.raises(ValueError, match=r"det = -1"):
        R.euler_from_matrix(np.diag([1.0, 1.0, -1.0]), "xyz")
    assert R.is_rotation_matrix(Ms).all()
    assert R.orthonormality_error(Ms).max() < 1e-15 * 8


@given(unit_vec, edge_angle)
def test_axis_angle_matches_scipy(axis, a):
    M = R.matrix_from_axis_angle(axis, a)
    assert np.abs(M - Rotation.from_rotvec(axis * a).as_matrix()).max() < 1e-14
    ax, th = R.axis_angle_from_matrix(M)
    assert 0 <= th <= np.pi
    assert np.abs(R.matrix_from_axis_angle(ax, th) - M).max() < PRECISION


@pytest.mark.parametrize("a", [0.0, 1e-12, np.pi - 1e-9, np.pi])
def test_axis_angle_edges(a):
    axis = np.array([-0.36, 0.48, 0.8])
    ax, th = R.axis_angle_from_matrix(R.matrix_from_axis_angle(axis, a))
    if a == 0:
        assert np.array_equal(ax, [1, 0, 0]) and th == 0
    else:
        assert np.isclose(th, a, atol=1e-12)
        # at pi both n and -n are valid: the one with a positive first component comes back
        assert np.allclose(ax, axis if a < np.pi else -axis, atol=1e-6)


def test_axis_is_normalised_and_zero_axis_refused():
    assert np.allclose(R.matrix_from_axis_angle([0, 0, 5.0], 0.4), T.rotation_z(0.4))
    assert np.allclose(R.quaternion_from_axis_angle([0, 0, 5.0], 0.4), R.quaternion_from_axis_angle([0, 0, 1], 0.4))
    with pytest.raises(ValueError, match="zero length"):
        R.matrix_from_axis_angle([0, 0, 0], 0.4)
    assert np.allclose(R.matrix_from_axis_angle([0, 0, 0], 0.0), np.eye(3))


def test_double_cover_from_axis_angle():
    q = R.quaternion_from_axis_angle([0, 1, 0], 0.5)
    assert np.allclose(R.quaternion_from_axis_angle([0, 1, 0], 0.5 + 2 * np.pi), -q)
    assert np.allclose(R.quaternion_from_axis_angle([0, -1, 0], 2 * np.pi - 0.5), -q)
    assert np.allclose(R.quaternion_from_axis_angle([0, -1, 0], -0.5), q)


@given(quat)
def test_axis_angle_quaternion_round_trip(q):
    ax, th = R.axis_angle_from_quaternion(q)
    back = R.quaternion_from_axis_angle(ax, th)
    assert min(np.abs(back - q).max(), np.abs(back + q).max()) < 1e-12  # q and -q: one rotation


def test_rotation_vectors_match_scipy():
    rv = R.rotation_vector_from_matrix(Ms)
    assert np.abs(rv - Rotation.from_matrix(Ms).as_rotvec()).max() < 1e-12
    assert np.abs(R.matrix_from_rotation_vector(rv) - Ms).max() < 1e-14


def test_angle_between_matrices():
    ours = R.angle_between(Ms[:-1], Ms[1:])
    ref = (Rotation.from_matrix(Ms[:-1]).inv() * Rotation.from_matrix(Ms[1:])).magnitude()
    assert np.abs(ours - ref).max() < 1e-12
    for a in [1e-9, np.pi - 1e-7, np.pi]:
        assert np.isclose(R.angle_between(np.eye(3), T.rotation_x(a)), a, rtol=1e-7, atol=1e-15)


def test_nearest_rotation():
    noisy = Ms[:200] + 1e-3 * RNG.normal(size=(200, 3, 3))
    Rn = R.nearest_rotation(noisy)
    assert R.is_rotation_matrix(Rn, tol=1e-12).all()
    # it is the polar factor: R^T M is symmetric positive definite
    S = np.swapaxes(Rn, -1, -2) @ noisy
    assert np.abs(S - np.swapaxes(S, -1, -2)).max() < 1e-12
    assert np.all(np.linalg.eigvalsh(S) > 0)
    assert np.allclose(R.nearest_rotation(Ms[:5]), Ms[:5])
    with pytest.warns(RuntimeWarning, match="not unique"):
        R.nearest_rotation(np.diag([0.0, 1.0, 0.0]))


def test_random_matrix_and_wrap():
    assert R.random_matrix((2, 3), 0).shape == (2, 3, 3, 3)
    assert np.array_equal(R.random_matrices(4, 1), R.random_matrix(4, 1))          # the old name still works
    assert np.array_equal(R.random_matrix(4, 1), R.matrix_from_quaternion(R.random_quaternion(4, 1)))
    # one wrap, to (-pi, pi] (the range of atan2, as SciPy's Euler angles); heading.wrap is the same function
    assert np.allclose(R.wrap_angle([np.pi, -np.pi, 3 * np.pi, -3 * np.pi, 0.5, 7.0]),
                       [np.pi, np.pi, np.pi, np.pi, 0.5, 7.0 - 2 * np.pi])
    assert heading.wrap is R.wrap_angle


@given(st.floats(-1e6, 1e6))
def test_wrap_angle_range_and_exact_inside(a):
    w = float(R.wrap_angle(a))
    assert -np.pi < w <= np.pi
    assert abs(np.sin(w) - np.sin(a)) < 1e-9 and abs(np.cos(w) - np.cos(a)) < 1e-9
    if -np.pi < a <= np.pi:
        assert w == a
