"""Notebook 07's claims about the handout's matrix and "no gimbal lock", against SciPy (seeded)."""

import numpy as np
import pytest
import sympy as sp
from scipy.spatial.transform import Rotation

from kinlab import quaternions as Q
from kinlab import rotations as R
from kinlab import symbolic as S

s, a, b, c = sp.symbols("s a b c", real=True)
_G = sp.lambdify((s, a, b, c), S.handout_quaternion_matrix(S.Quat(s, a, b, c)), "numpy")


def _scipy_matrix(q):
    return Rotation.from_quat(Q.to_scipy(q)).as_matrix()


@pytest.mark.parametrize("seed", range(5))
def test_handout_matrix_is_the_transpose_but_for_one_entry(seed):
    for q in R.random_quaternion(20, rng=seed):
        D = np.array(_G(*q), float) - _scipy_matrix(q).T
        expected = np.zeros((3, 3))
        expected[1, 2] = -2 * q[0] * (q[1] - q[3])
        np.testing.assert_allclose(D, expected, atol=1e-12)


def test_handout_matrix_is_a_rotation_exactly_when_a_equals_c_or_s_is_zero():
    rng = np.random.default_rng(7)
    q = R.random_quaternion(200, rng=rng)
    q[:100, 3] = q[:100, 1]                        # a = c
    q[100:, 0] = 0.0                               # s = 0
    q = Q.normalize(q)
    for qq in q:
        G = np.array(_G(*qq), float)
        np.testing.assert_allclose(G @ G.T, np.eye(3), atol=1e-12)
        np.testing.assert_allclose(G, _scipy_matrix(qq).T, atol=1e-12)


def _tangent_singular_values(q, h=1e-6):
    basis = np.linalg.svd(q[None, :])[2][1:]       # three unit directions orthogonal to q
    cols = [(_scipy_matrix(Q.normalize(q + h * d)) - _scipy_matrix(Q.normalize(q - h * d))).ravel() / (2 * h)
            for d in basis]
    return np.linalg.svd(np.stack(cols, -1), compute_uv=False)


def test_quaternion_jacobian_along_the_sphere_is_2_root_2_everywhere():
    for q in R.random_quaternion(30, rng=11):
        np.testing.assert_allclose(_tangent_singular_values(q), 2 * np.sqrt(2), rtol=1e-6)
    # including at notebook 05's lock of the Euler angles, xyz (0, 90 deg, 0)
    q_lock = Q.from_scipy(Rotation.from_euler("xyz", [0, 90, 0], degrees=True).as_quat())
    np.testing.assert_allclose(_tangent_singular_values(q_lock), 2 * np.sqrt(2), rtol=1e-6)


def test_euler_jacobian_loses_a_direction_at_the_lock():
    jac = S.entry_jacobian_function("xyz")
    sv = np.linalg.svd(jac(0.0, np.pi / 2, 0.0), compute_uv=False)
    assert sv[-1] < 1e-12 and sv[-2] > 1.0
