"""The fast kernels agree with the textbook forms printed next to them, to round-off.

Each fast kernel hides its formula (complex pairs, products as rows combined row by row,
sines from ``tan(a/2)``, sinc weights); the readable version beside it is the
reference, checked here on seeded random inputs (Hypothesis, derandomised by conftest and
seeded below) and on the edge cases: the identity, half turns (angle pi, ``s = 0``), ``q``
against ``-q`` and nearly opposite quaternions, batch shapes, stacks longer than a block.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, seed
from hypothesis import strategies as st

from kinlab import interpolation as I
from kinlab import quaternions as Q
from kinlab import rotations as R
from kinlab._array import BLOCK
from kinlab.mocap import fk
from strategies import any_quat, finite, quat

EPS = np.finfo(float).eps
HALF_TURNS = [[0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0],
              [0.0, 0.6, 0.0, 0.8], [0.0, 0.48, 0.6, 0.64]]
EDGE_QUATS = np.array([[1.0, 0.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0], *HALF_TURNS,
                       [np.cos(1e-9), np.sin(1e-9), 0.0, 0.0],           # nearly the identity
                       [np.cos(np.pi / 2 - 1e-9), 0.0, np.sin(np.pi / 2 - 1e-9), 0.0],  # nearly a half turn
                       [0.5, 0.5, 0.5, 0.5], [0.5, -0.5, 0.5, -0.5]])


def unit(q):
    q = np.asarray(q, dtype=float)
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def assert_product_close(p, q):
    """multiply == multiply_textbook within a few ulps of |p| |q| (each component is a sum of 4 products)."""
    fast, book = Q.multiply(p, q), Q.multiply_textbook(p, q)
    assert fast.shape == book.shape
    scale = np.linalg.norm(p, axis=-1) * np.linalg.norm(q, axis=-1)
    np.testing.assert_array_less(np.abs(fast - book).max(axis=-1), 8 * EPS * scale + 1e-300)


# --- quaternion product -------------------------------------------------------------------

@seed(15)
@given(any_quat, any_quat)
def test_product_matches_textbook_on_random_quaternions(p, q):
    assert_product_close(p, q)


@seed(15)
@given(quat, st.floats(1e-12, 1e-3, **finite))
def test_product_of_nearly_opposite_quaternions(q, eps):
    # q (-q') with q' a hair away from q: nearly -1, the vector part nearly cancels
    p = unit(q + eps * np.array([0.3, -0.5, 0.7, 0.1]))
    assert_product_close(q, -p)
    assert_product_close(Q.conjugate(q), -p)


def test_product_edge_cases():
    one = np.array([1.0, 0.0, 0.0, 0.0])
    for q in EDGE_QUATS:
        assert_product_close(one, q)                      # identity
        assert_product_close(q, q)                        # half turns: q q = -1
        assert_product_close(q, -q)                       # opposite
        assert_product_close(q, Q.conjugate(q))           # q q* = |q|^2
    i, j, k = np.eye(4)[1:]
    np.testing.assert_array_equal(Q.multiply_textbook(i, j), k)
    np.testing.assert_array_equal(Q.multiply_textbook(j, i), -k)
    np.testing.assert_array_equal(Q.multiply_textbook(i, i), -one)
    assert_product_close(np.zeros(4), EDGE_QUATS[3])


@pytest.mark.parametrize("pshape, qshape", [((), ()), ((5,), ()), ((), (5,)), ((3, 1), (1, 4)),
                                            ((2, 3, 4), (3, 4)), ((0,), (0,)), ((BLOCK + 7,), ()),
                                            ((2 * Q._MUL_BLOCK + 9,), ()),  # its own blocks
                                            ((3, Q._MUL_BLOCK // 2 + 5), (3, 1))])
def test_product_batch_shapes(pshape, qshape):
    rng = np.random.default_rng(15)
    p = rng.normal(size=pshape + (4,))
    q = rng.normal(size=qshape + (4,))
    assert Q.multiply(p, q).shape == np.broadcast_shapes(pshape, qshape) + (4,)
    assert_product_close(p, q)


# --- rotation matrix of a quaternion ------------------------------------------------------

def assert_matrix_close(q, **kw):
    fast, book = R.matrix_from_quaternion(q, **kw), R.matrix_from_quaternion_textbook(q, **kw)
    assert fast.shape == book.shape == np.shape(q)[:-1] + (3, 3)
    np.testing.assert_allclose(fast, book, rtol=0, atol=8 * EPS)


@seed(15)
@given(quat)
def test_matrix_matches_textbook_on_random_unit_quaternions(q):
    assert_matrix_close(q)
    assert_matrix_close(-q)                                   # q and -q: the same matrix
    np.testing.assert_allclose(R.matrix_from_quaternion(-q), R.matrix_from_quaternion_textbook(q),
                               rtol=0, atol=8 * EPS)


@seed(15)
@given(any_quat.filter(lambda q: np.linalg.norm(q) > 1e-3))
def test_matrix_matches_textbook_when_normalizing(q):
    assert_matrix_close(q, normalize=True)


def test_matrix_edge_cases():
    assert_matrix_close(EDGE_QUATS)
    np.testing.assert_array_equal(R.matrix_from_quaternion_textbook([1.0, 0, 0, 0]), np.eye(3))
    for h in HALF_TURNS:                                      # angle pi: R = 2 n n^T - I
        n = np.array(h[1:])
        np.testing.assert_allclose(R.matrix_from_quaternion_textbook(h), 2 * np.outer(n, n) - np.eye(3),
                                   rtol=0, atol=4 * EPS)


@pytest.mark.parametrize("axis", [0, 1, 2])
def test_matrix_of_a_coordinate_axis_rotation_is_exact_in_that_axis(axis):
    # R_x, R_y, R_z as the lecture prints them: 1 on the axis' diagonal, 0 elsewhere in its row and
    # column, exactly (the diagonal is 1 - (sum of the other two squares), as printed); the other
    # four entries are cos and sin of the angle to round-off.
    th = np.linspace(-np.pi, np.pi, 25)
    q = np.zeros((len(th), 4))
    q[:, 0], q[:, 1 + axis] = np.cos(th / 2), np.sin(th / 2)
    M = R.matrix_from_quaternion(q)
    expected = R.elementary_rotation(axis, th)
    others = [i for i in range(3) if i != axis]
    np.testing.assert_array_equal(M[:, axis, axis], 1.0)
    np.testing.assert_array_equal(M[:, axis, others], 0.0)
    np.testing.assert_array_equal(M[:, others, axis], 0.0)
    np.testing.assert_allclose(M, expected, rtol=0, atol=4 * EPS)


@pytest.mark.parametrize("shape", [(), (1,), (7,), (2, 3), (2, 0), (3 * BLOCK + 17,), (2, BLOCK + 1),
                                   (2 * R._MAT_BLOCK + 5,), (R._MAT_BLOCK - 1, 1)])  # its own blocks
def test_matrix_batch_shapes(shape):
    q = R.random_quaternion(shape, 15)
    assert_matrix_close(q)
    assert_matrix_close(3.0 * q, normalize=True)


def test_matrix_textbook_refuses_what_the_fast_kernel_refuses():
    for bad in ([2.0, 0, 0, 0], [1.0, 0, 0, np.nan]):
        for f in (R.matrix_from_quaternion, R.matrix_from_quaternion_textbook):
            with pytest.raises(ValueError, match="not a unit quaternion"):
                f(bad)


# --- slerp: the guarded kernel against the slide formula ----------------------------------

@seed(15)
@given(quat, quat, st.floats(0, 1, **finite))
def test_slerp_matches_the_printed_formula_where_it_is_accurate(q1, q2, t):
    q2 = np.where(np.dot(q1, q2) < 0, -q2, q2)                # the near side: both take the short arc
    angle = 2 * np.arctan2(np.linalg.norm(q1 - q2), np.linalg.norm(q1 + q2))
    if angle < 1e-2:                                          # arccos of the printed form loses digits
        return
    np.testing.assert_allclose(I.slerp(q1, q2, t), I.slerp_naive(q1, q2, t), rtol=0, atol=1e-12)


def test_slerp_nearly_opposite_keys_follow_the_printed_formula_on_the_near_side():
    q1 = np.array([1.0, 0.0, 0.0, 0.0])
    q2 = unit([-1.0, 1e-3, 0.0, 0.0])                        # nearly -q1: the same rotation, nearly
    t = np.linspace(0, 1, 11)
    np.testing.assert_allclose(I.slerp(q1, q2, t), I.slerp_naive(q1, -q2, t), rtol=0, atol=1e-12)


# --- sines and cosines from tan(a / 2) ----------------------------------------------------

SPECIAL_ANGLES = np.array([0.0, -0.0, np.pi, -np.pi, np.pi / 2, -np.pi / 2, np.pi - 1e-9, 1e-12, -1e-300,
                           2 * np.pi, 3 * np.pi, -7.5, 100.0, -1000.0, 12345.678])


@seed(15)
@given(st.lists(st.floats(-1e4, 1e4, **finite), min_size=1, max_size=20), st.booleans())
def test_sincos_matches_sin_and_cos(angles, degrees):
    a = np.array(angles)
    (s, c), (s0, c0) = fk._sincos(a, degrees), fk._sincos_textbook(a, degrees)
    np.testing.assert_allclose(s, s0, rtol=0, atol=4 * EPS)
    np.testing.assert_allclose(c, c0, rtol=0, atol=4 * EPS)


@pytest.mark.parametrize("degrees", [False, True])
def test_sincos_edge_angles(degrees):
    a = np.rad2deg(SPECIAL_ANGLES) if degrees else SPECIAL_ANGLES
    a = np.concatenate([a, [90.0, 180.0, -180.0, 360.0, -720.0]]) if degrees else a
    (s, c), (s0, c0) = fk._sincos(a.reshape(-1, 1), degrees), fk._sincos_textbook(a.reshape(-1, 1), degrees)
    assert s.shape == c.shape == (len(a), 1)
    np.testing.assert_allclose(s, s0, rtol=0, atol=4 * EPS)
    np.testing.assert_allclose(c, c0, rtol=0, atol=4 * EPS)
