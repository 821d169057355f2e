"""kinlab.symbolic.euler: symbolic Euler matrices, gimbal lock and Jacobians.

SciPy is the oracle for the matrices; the gimbal-lock and Jacobian statements are
checked symbolically and numerically.
"""

import numpy as np
import pytest
import sympy as sp
from scipy.spatial.transform import Rotation

from kinlab import rotations as R
from kinlab import symbolic as S

SEQS = R.EULER_SEQUENCES
a, b, c = S.euler_symbols()


@pytest.mark.parametrize("seq", SEQS)
def test_euler_matrix_matches_scipy_and_numeric(seq):
    rng = np.random.default_rng(abs(hash(seq)) % 2**32)
    ang = rng.uniform(-np.pi, np.pi, 3)
    M = S.numeric(S.euler_matrix(seq), dict(zip((a, b, c), ang)))
    np.testing.assert_allclose(M, Rotation.from_euler(seq, ang).as_matrix(), atol=1e-13)
    np.testing.assert_allclose(M, R.matrix_from_euler(ang, seq), atol=1e-13)


def test_euler_matrix_products_spelled_out():
    assert S.euler_matrix("xyz") == S.rotation_z(c) * S.rotation_y(b) * S.rotation_x(a)
    assert S.euler_matrix("XYZ") == S.rotation_x(a) * S.rotation_y(b) * S.rotation_z(c)
    assert S.euler_factors("zxz") == [("z", c), ("x", b), ("z", a)]
    # moving axes = fixed axes in reverse order, angles reversed (the true statement)
    assert S.euler_matrix("XYZ", (a, b, c)) == S.euler_matrix("zyx", (c, b, a))


def test_handout_equation_is_false_symbolically():
    D = S.rotation_x(a) * S.rotation_y(b) * S.rotation_z(c) - S.rotation_z(c) * S.rotation_y(b) * S.rotation_x(a)
    assert not S.is_zero_matrix(D)
    expected = -sp.sin(a) * sp.sin(b) * sp.cos(c) + sp.sin(c) * sp.cos(a) - sp.sin(c) * sp.cos(b)
    assert sp.simplify(D[0, 1] - expected) == 0


def test_bad_input():
    with pytest.raises(ValueError, match="repeats an axis"):
        S.euler_matrix("xxy")
    with pytest.raises(ValueError, match="three angles"):
        S.euler_matrix("xyz", (a, b))
    with pytest.raises(ValueError, match="locks only"):
        S.gimbal_lock("xyz", sp.pi / 4)
    with pytest.raises(ValueError, match="symbols"):
        S.entry_jacobian("xyz", (a, 1, c))
    with pytest.raises(ValueError, match="frame"):
        S.angular_velocity_jacobian("xyz", frame="space")
    with pytest.raises(ValueError, match="axis"):
        S.elementary_matrix("w", a)


def test_gimbal_lock_values():
    assert S.gimbal_lock_values("xyz") == (-sp.pi / 2, sp.pi / 2)
    assert S.gimbal_lock_values("ZXZ") == (0, sp.pi)


def test_gimbal_lock_fixed_xyz_matches_errata():
    lock = S.gimbal_lock("xyz", sp.pi / 2)
    assert lock.sign == -1
    assert sp.simplify(lock.combination - (c - a)) == 0
    expected = sp.Matrix([[0, sp.sin(a - c), sp.cos(a - c)], [0, sp.cos(a - c), -sp.sin(a - c)], [-1, 0, 0]])
    assert S.is_zero_matrix(lock.matrix - expected)
    assert S.is_zero_matrix(lock.factored - S.rotation_z(c - a) * S.rotation_y(sp.pi / 2))
    lock_m = S.gimbal_lock("xyz", -sp.pi / 2)
    assert sp.simplify(lock_m.combination - (a + c)) == 0
    assert S.is_zero_matrix(lock_m.factored - S.rotation_z(c + a) * S.rotation_y(-sp.pi / 2))


def test_gimbal_lock_intrinsic_xyz_matches_errata():
    assert sp.simplify(S.gimbal_lock("XYZ", sp.pi / 2).combination - (a + c)) == 0
    assert sp.simplify(S.gimbal_lock("XYZ", -sp.pi / 2).combination - (a - c)) == 0
    assert S.gimbal_lock("XYZ").outer_axis == "x"


@pytest.mark.parametrize("seq", SEQS)
def test_every_lock_depends_on_one_combination(seq):
    for middle in S.gimbal_lock_values(seq):
        lock = S.gimbal_lock(seq, middle)
        assert lock.is_equal()
        M = lock.matrix
        # the matrix depends on a + s c only: d/dc = s d/da
        assert S.is_zero_matrix(M.diff(c) - lock.sign * M.diff(a))
        # numeric: moving a by +d and c by -s d changes nothing
        rng = np.random.default_rng(7)
        x, z, d = rng.uniform(-2, 2, 3)
        m = float(middle)
        M1 = R.matrix_from_euler([x, m, z], seq)
        M2 = R.matrix_from_euler([x + d, m, z - lock.sign * d], seq)
        np.testing.assert_allclose(M1, M2, atol=1e-12)
        M3 = R.matrix_from_euler([x + d, m, z + lock.sign * d], seq)
        assert np.abs(M1 - M3).max() > 1e-3


def test_no_lock_away_from_singular_value():
    # at an ordinary middle angle, a and c are independent (shows the lock test can fail)
    M = S.euler_matrix("xyz", (a, sp.pi / 3, c))
    for s in (1, -1):
        assert not S.is_zero_matrix(M.diff(c) - s * M.diff(a))


@pytest.mark.parametrize("seq", ["xyz", "XYZ", "zxz", "ZYZ", "yxz"])
@pytest.mark.parametrize("frame", ["world", "body"])
def test_angular_velocity_jacobian_constructed_equals_derived(seq, frame):
    J = S.angular_velocity_jacobian(seq, frame)
    Jd = S.angular_velocity_jacobian_derived(seq, frame)
    assert S.is_zero_matrix(J - Jd)


def test_angular_velocity_jacobian_fixed_xyz_matches_errata():
    J = S.angular_velocity_jacobian("xyz")
    expected = sp.Matrix([[sp.cos(b) * sp.cos(c), -sp.sin(c), 0],
                          [sp.cos(b) * sp.sin(c), sp.cos(c), 0],
                          [-sp.sin(b), 0, 1]])
    assert S.is_zero_matrix(J - expected)
    assert S.jacobian_determinant("xyz") == sp.cos(b)


@pytest.mark.parametrize("seq", SEQS)
def test_jacobian_determinant_vanishes_exactly_at_locks(seq):
    det = S.jacobian_determinant(seq)
    _, _, proper = R.parse_euler_sequence(seq)
    f = sp.sin(b) if proper else sp.cos(b)
    assert sp.simplify(det - f) == 0 or sp.simplify(det + f) == 0
    assert sp.simplify(det - S.jacobian_determinant(seq, "body")) == 0
    for m in S.gimbal_lock_values(seq):
        assert det.subs(b, m) == 0


def test_angular_velocity_jacobian_against_finite_differences():
    """omega from the symbolic J equals the numeric angular velocity of the Euler path."""
    from kinlab.interpolation import angular_velocity

    rng = np.random.default_rng(3)
    for seq in ["xyz", "ZXZ", "YZX"]:
        e0 = rng.uniform(-1, 1, 3)
        rate = rng.uniform(-1, 1, 3)
        t = np.linspace(-1e-3, 1e-3, 3)
        path = R.matrix_from_euler(e0 + t[:, None] * rate, seq)
        w_num = angular_velocity(path, t)[1]
        J = S.numeric(S.angular_velocity_jacobian(seq), dict(zip((a, b, c), e0)))
        np.testing.assert_allclose(J @ rate, w_num, atol=1e-6)


def test_entry_jacobian_rank_and_singular_values():
    J = S.entry_jacobian("xyz")
    assert J.shape == (9, 3)
    assert J.subs(b, sp.pi / 2).rank(simplify=True) == 2
    assert J.subs({a: sp.Rational(1, 3), b: sp.Rational(1, 2), c: sp.Rational(1, 5)}).rank() == 3
    # at the lock dM/da + dM/dc = 0 (fixed xyz, beta = +90 deg)
    assert S.is_zero_matrix((J[:, 0] + J[:, 2]).subs(b, sp.pi / 2))
    f = S.entry_jacobian_function("xyz")
    beta = np.deg2rad([45.0, 80.0, 89.0, 90.0])
    Jn = f(0.0, beta, 0.0)
    assert Jn.shape == (4, 9, 3)
    smallest = np.linalg.svd(Jn, compute_uv=False)[:, -1]
    np.testing.assert_allclose(smallest[:3], [0.765, 0.174, 0.0175], atol=6e-4)
    assert smallest[3] < 1e-12
    # the singular values are sqrt(2) times those of the angular-velocity Jacobian
    Jw = S.numeric(S.angular_velocity_jacobian("xyz"), {a: 0.3, b: 0.7, c: -0.4})
    np.testing.assert_allclose(np.linalg.svd(f(0.3, 0.7, -0.4), compute_uv=False),
                               np.sqrt(2) * np.linalg.svd(Jw, compute_uv=False), atol=1e-12)


def test_vee():
    w = sp.Matrix(sp.symbols("w1:4"))
    W = sp.Matrix([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])
    assert S.vee(W) == w
