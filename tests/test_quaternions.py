import numpy as np
import pytest
from hypothesis import given
from scipy.spatial.transform import Rotation

from kinlab import quaternions as Q
from kinlab import rotations as R
from strategies import any_quat, quat, unit_vec

RNG = np.random.default_rng(7)
P = R.random_quaternion(5000, RNG)
QQ = R.random_quaternion(5000, RNG)


def sp(q):
    return Rotation.from_quat(Q.to_scipy(q))


def textbook_product(p, q):
    s1, v1, s2, v2 = p[..., 0], p[..., 1:], q[..., 0], q[..., 1:]
    s = s1 * s2 - np.einsum("...i,...i", v1, v2)
    v = s1[..., None] * v2 + s2[..., None] * v1 + np.cross(v1, v2)
    return np.concatenate([s[..., None], v], -1)


def test_hamilton_table():
    one, i, j, k = np.eye(4)
    for a, b, c in [(i, j, k), (j, k, i), (k, i, j)]:
        assert np.array_equal(Q.multiply(a, b), c)
        assert np.array_equal(Q.multiply(b, a), -c)
    for u in (i, j, k):
        assert np.array_equal(Q.multiply(u, u), -one)
    assert np.array_equal(Q.multiply(Q.multiply(i, j), k), -one)   # ijk = -1


def test_product_matches_scipy_composition():
    ours = Q.multiply(P, QQ)
    ref = Q.from_scipy((sp(P) * sp(QQ)).as_quat())
    assert np.abs(Q.canonical(ours) - Q.canonical(ref)).max() < 1e-15 * 10


@given(any_quat, any_quat)
def test_product_is_the_textbook_formula(p, q):
    assert np.allclose(Q.multiply(p, q), textbook_product(p, q), atol=1e-12, rtol=1e-12)


@given(any_quat, any_quat, any_quat)
def test_associative_not_commutative(p, q, r):
    lhs = Q.multiply(Q.multiply(p, q), r)
    rhs = Q.multiply(p, Q.multiply(q, r))
    assert np.allclose(lhs, rhs, atol=1e-9 * (1 + np.abs(lhs).max()))
    comm = Q.multiply(p, q) - Q.multiply(q, p)
    expected = np.concatenate([[0.0], 2 * np.cross(p[1:], q[1:])])
    assert np.allclose(comm, expected, atol=1e-10 * (1 + np.abs(expected).max()))


def test_broadcasting_and_blocks():
    many = R.random_quaternion((3, 7000), 1)
    one = R.random_quaternion((), 2)
    out = Q.multiply(one, many)
    assert out.shape == (3, 7000, 4)
    assert np.allclose(out[2, 6999], textbook_product(one, many[2, 6999]))
    with pytest.raises(ValueError, match=r"\(\.\.\., 4\)"):
        Q.multiply(np.zeros(3), one)


@given(any_quat.filter(lambda q: np.linalg.norm(q) > 1e-3))
def test_inverse_and_conjugate(q):
    assert np.allclose(Q.multiply(q, Q.inverse(q)), [1, 0, 0, 0], atol=1e-12)
    assert np.allclose(Q.multiply(Q.inverse(q), q), [1, 0, 0, 0], atol=1e-12)
    assert np.allclose(Q.conjugate(Q.conjugate(q)), q)
    assert np.isclose(Q.norm(q) ** 2, Q.dot(q, q))


def test_inverse_of_zero_is_an_error():
    with pytest.raises(ValueError, match="zero"):
        Q.inverse([0.0, 0, 0, 0])
    with pytest.raises(ValueError, match="zero"):
        Q.normalize([0.0, 0, 0, 0])


def test_rotate_matches_scipy_and_matrices():
    v = RNG.normal(size=(5000, 3))
    ours = Q.rotate(P, v)
    assert np.abs(ours - sp(P).apply(v)).max() < 1e-14
    assert np.abs(ours - np.einsum("nij,nj->ni", R.matrix_from_quaternion(P), v)).max() < 1e-14


def test_rotation_composition_order():
    # ERRATA 8: 90 deg about x, then 90 deg about y: q2 q1 sends e_z to (0, -1, 0)
    q1 = R.quaternion_from_axis_angle([1, 0, 0], np.pi / 2)
    q2 = R.quaternion_from_axis_angle([0, 1, 0], np.pi / 2)
    ez = [0.0, 0, 1]
    assert np.allclose(Q.rotate(Q.multiply(q2, q1), ez), [0, -1, 0])
    assert np.allclose(Q.rotate(q2, Q.rotate(q1, ez)), [0, -1, 0])
    assert np.allclose(Q.rotate(Q.multiply(q1, q2), ez), [1, 0, 0])


def test_non_unit_quaternion_is_refused_with_the_distance():
    with pytest.raises(ValueError, match=r"\|q\| = 2, off by 1"):
        Q.rotate([2.0, 0, 0, 0], [1.0, 0, 0])
    # normalize=True accepts and rotates by q / |q|
    assert np.allclose(Q.rotate([0.0, 0, 0, 3.0], [1.0, 0, 0], normalize=True), [-1, 0, 0])
    # within the tolerance the result is still an exact rotation
    q = R.quaternion_from_axis_angle([0, 0, 1], 0.7) * (1 + 5e-7)
    assert np.isclose(np.linalg.norm(Q.rotate(q, [1.0, 0, 0])), 1.0, atol=1e-15)


def test_canonical_sign():
    q = Q.canonical(-P)
    assert np.all(q[:, 0] >= 0)
    assert np.allclose(np.abs(q), np.abs(P))
    # half turns: s = 0, first non-zero vector component positive
    assert np.array_equal(Q.canonical([0.0, -1.0, 0, 0]), [0, 1, 0, 0])
    assert np.array_equal(Q.canonical([0.0, 0.0, -0.6, 0.8]), [0, 0, 0.6, -0.8])


def test_angle_between_matches_scipy_and_is_sign_blind():
    ours = Q.angle_between(P, QQ)
    ref = (sp(P).inv() * sp(QQ)).magnitude()
    assert np.abs(ours - ref).max() < 1e-12
    assert np.allclose(Q.angle_between(P, -P), 0.0, atol=1e-15)


def test_angle_between_tiny_angles_are_accurate():
    q = R.random_quaternion((), 3)
    for a in [1e-6, 1e-9, 1e-12]:
        q2 = Q.multiply(R.quaternion_from_axis_angle([0.3, -0.2, 0.9], a), q)
        assert abs(Q.angle_between(q, q2) - a) < 1e-6 * a + 1e-15  # round-off in q2 itself
        # the naive 2 acos|q1.q2| loses it completely
    naive = 2 * np.arccos(min(1.0, abs(Q.dot(q, q2))))
    assert naive == 0.0


@given(quat)
def test_exp_log_power(q):
    assert np.allclose(Q.exp(Q.log(q)), q, atol=1e-12)
    assert np.allclose(Q.power(q, 1.0), q, atol=1e-12)
    assert np.allclose(Q.power(q, 0.0), [1, 0, 0, 0], atol=1e-12)
    half = Q.power(Q.canonical(q), 0.5)
    assert np.allclose(Q.multiply(half, half), Q.canonical(q), atol=1e-12)


def test_exp_of_zero_is_identity():
    assert np.array_equal(Q.exp(np.zeros(3)), [1, 0, 0, 0])
    assert np.array_equal(Q.log([1.0, 0, 0, 0]), [0, 0, 0])


def test_random_quaternion_is_seeded_unit_and_uniform():
    a = R.random_quaternion(20000, 11)
    assert np.array_equal(a, R.random_quaternion(20000, 11))
    assert np.array_equal(Q.random_unit(50, 3), R.random_quaternion(50, 3))      # the old name still works
    assert np.all(a[:, 0] >= 0)
    assert np.allclose(Q.norm(a), 1.0)
    # uniform on SO(3): the rotation angle has density (1 - cos t) / pi, mean pi/2 + 2/pi
    angles = 2 * np.arccos(np.clip(a[:, 0], -1, 1))
    assert abs(angles.mean() - (np.pi / 2 + 2 / np.pi)) < 0.02


def test_scipy_order_converters():
    q = np.array([0.1, 0.2, 0.3, 0.4])
    assert np.array_equal(Q.to_scipy(q), [0.2, 0.3, 0.4, 0.1])
    assert np.array_equal(Q.from_scipy(Q.to_scipy(q)), q)


@given(quat, unit_vec)
def test_rotation_preserves_length_and_handedness(q, v):
    w = Q.rotate(q, v)
    assert np.isclose(np.linalg.norm(w), 1.0)
    Rm = R.matrix_from_quaternion(q)
    assert np.isclose(np.linalg.det(Rm), 1.0)


def test_identity_shapes():
    assert Q.identity().shape == (4,)
    assert Q.identity((2, 3)).shape == (2, 3, 4)
    assert np.all(Q.is_unit(P))
