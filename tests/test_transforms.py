import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from kinlab import transforms as T
from strategies import angle, angle3, finite


def test_translation_2d_and_3d():
    M = T.translation([2.0, 3.0])
    assert M.shape == (3, 3)
    assert np.array_equal(M @ [1, 1, 1], [3, 4, 1])
    M3 = T.translation([1.0, 2.0, 3.0])
    # the handout's garbled matrix, written correctly: [[I, t], [0, 1]]
    assert np.array_equal(M3, [[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]])
    assert T.translation(np.zeros((5, 3))).shape == (5, 4, 4)


def test_translation_rejects_bad_shape():
    with pytest.raises(ValueError, match=r"\(\.\.\., 2\) or \(\.\.\., 3\)"):
        T.translation([1.0, 2.0, 3.0, 4.0])


def test_scaling():
    assert np.array_equal(T.scaling([2.0, 3.0, 4.0]) @ [1, 1, 1, 1], [2, 3, 4, 1])
    assert np.array_equal(T.scaling(2.0, dim=2), np.diag([2.0, 2.0, 1.0]))
    assert T.scaling(np.ones(7), dim=3).shape == (7, 4, 4)
    with pytest.raises(ValueError):
        T.scaling(2.0)


@pytest.mark.parametrize("rot, src, dst", [
    (T.rotation_x, [0, 1, 0], [0, 0, 1]),   # R_x(90): y -> z
    (T.rotation_y, [0, 0, 1], [1, 0, 0]),   # R_y(90): z -> x
    (T.rotation_z, [1, 0, 0], [0, 1, 0]),   # R_z(90): x -> y
])
def test_right_handed_quarter_turns(rot, src, dst):
    assert np.allclose(rot(np.pi / 2) @ src, dst, atol=1e-15)


@pytest.mark.parametrize("rot, axis", [(T.rotation_x, 0), (T.rotation_y, 1), (T.rotation_z, 2)])
def test_generators_are_the_skew_matrices(rot, axis):
    h = 1e-6
    G = (rot(h) - rot(-h)) / (2 * h)
    K = np.zeros((3, 3))
    i, j = (axis + 1) % 3, (axis + 2) % 3
    K[j, i], K[i, j] = 1.0, -1.0
    assert np.allclose(G, K, atol=1e-9)


@given(angle)
def test_axis_rotations_are_rotations(a):
    for rot in (T.rotation_x, T.rotation_y, T.rotation_z):
        R = rot(a)
        assert np.allclose(R.T @ R, np.eye(3), atol=1e-15)
        assert np.isclose(np.linalg.det(R), 1.0)


def test_batch_shapes():
    a = np.zeros((4, 5))
    assert T.rotation_x(a).shape == (4, 5, 3, 3)
    assert T.rotation_2d(a).shape == (4, 5, 2, 2)
    assert np.allclose(T.rotation_2d(0.3), T.rotation_z(0.3)[:2, :2])


def test_points_versus_directions():
    M = T.translation([5.0, 0, 0]) @ T.homogeneous(T.rotation_z(np.pi / 2))
    p = T.transform_points(M, [1.0, 0, 0])
    v = T.transform_vectors(M, [1.0, 0, 0])
    assert np.allclose(p, [5, 1, 0])
    assert np.allclose(v, [0, 1, 0])  # w = 0: the translation does not act
    assert np.allclose(T.to_homogeneous([1.0, 2, 3], w=0), [1, 2, 3, 0])
    assert np.allclose(T.from_homogeneous([2.0, 4, 6, 2]), [1, 2, 3])
    with pytest.raises(ValueError, match="direction"):
        T.from_homogeneous([1.0, 0, 0, 0])


def test_composition_order_matters():
    # ERRATA 1: R_z(90) then translate (1,0,0) sends the origin to (1,0,0); the other order to (0,1,0)
    R = T.homogeneous(T.rotation_z(np.pi / 2))
    Tr = T.translation([1.0, 0, 0])
    o = np.zeros(3)
    assert np.allclose(T.transform_points(T.compose(Tr, R), o), [1, 0, 0])
    assert np.allclose(T.transform_points(T.compose(R, Tr), o), [0, 1, 0])


@given(angle3, st.tuples(*[st.floats(-10, 10, **finite)] * 3).map(np.array))
def test_invert_rigid_matches_inverse(ang, t):
    R = T.rotation_z(ang[2]) @ T.rotation_y(ang[1]) @ T.rotation_x(ang[0])
    M = T.homogeneous(R, t)
    assert np.allclose(T.invert_rigid(M), np.linalg.inv(M), atol=1e-12)
    assert np.allclose(T.invert_rigid(M) @ M, np.eye(4), atol=1e-12)


@given(angle, st.tuples(st.floats(-5, 5, **finite), st.floats(-5, 5, **finite)).map(np.array))
def test_rotation_about_point_fixes_the_pivot(a, c):
    M = T.rotation_about_point(T.rotation_2d(a), c)
    assert np.allclose(T.transform_points(M, c), c, atol=1e-12)
    expected = T.translation(c) @ T.homogeneous(T.rotation_2d(a)) @ T.translation(-c)
    assert np.allclose(M, expected, atol=1e-12)


def test_is_right_handed():
    assert T.is_right_handed(np.eye(3))
    assert not T.is_right_handed(np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(ValueError):
        T.compose()
