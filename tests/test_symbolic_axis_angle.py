"""kinlab.symbolic.axis_angle: Rodrigues' formula derived and checked."""

import numpy as np
import pytest
import sympy as sp

from kinlab import rotations as R
from kinlab import symbolic as S

n, th, v = S.axis_angle_symbols()


def test_decomposition_gives_projector_form_exactly():
    D = S.rodrigues_from_decomposition() - S.rodrigues_matrix(form="projector")
    assert S.is_zero_matrix(D)


def test_skew_form_needs_unit_axis():
    D = S.rodrigues_matrix(form="skew") - S.rodrigues_matrix(form="projector")
    assert not S.is_zero_matrix(D)          # not an identity for |n| != 1 ...
    assert S.is_zero_for_unit_axis(D)       # ... but it is for unit n
    # the difference is (1 - cos theta)(1 - |n|^2) I
    assert S.is_zero_matrix(D - (1 - sp.cos(th)) * (1 - n.dot(n)) * sp.eye(3))


def test_rotation_properties_for_unit_axis():
    Rm = S.rodrigues_matrix()
    assert S.is_zero_for_unit_axis(Rm.T * Rm - sp.eye(3))
    assert S.is_zero_for_unit_axis(Rm * n - n)                  # the axis is fixed
    assert S.is_zero_for_unit_axis(Rm.trace() - (1 + 2 * sp.cos(th)))
    assert S.is_zero_for_unit_axis(Rm - Rm.T - 2 * sp.sin(th) * S.cross_matrix(n))
    # not orthonormal for a non-unit axis: the test can fail
    assert not S.is_zero_matrix(Rm.T * Rm - sp.eye(3))


@pytest.mark.parametrize("axis,elem", [((1, 0, 0), S.rotation_x), ((0, 1, 0), S.rotation_y),
                                       ((0, 0, 1), S.rotation_z)])
def test_matches_elementary_rotations(axis, elem):
    for form in ("skew", "projector"):
        assert S.is_zero_matrix(S.rodrigues_matrix(axis, th, form) - elem(th))
    assert S.is_zero_matrix(S.rodrigues_from_decomposition(axis, th) - elem(th))


def test_matches_numeric_rodrigues():
    rng = np.random.default_rng(1)
    for _ in range(5):
        ax = rng.normal(size=3)
        ax /= np.linalg.norm(ax)
        ang = rng.uniform(-np.pi, np.pi)
        M = S.numeric(S.rodrigues_matrix(), {n[0]: ax[0], n[1]: ax[1], n[2]: ax[2], th: ang})
        np.testing.assert_allclose(M, R.matrix_from_axis_angle(ax, ang), atol=1e-13)


def test_steps():
    st = S.rodrigues_steps()
    assert S.is_zero_matrix(st["parallel"] + st["perpendicular"] - v)
    assert sp.expand(st["side"].dot(n)) == 0
    assert S.is_zero_for_unit_axis(st["perpendicular"].dot(n))
    assert S.is_zero_matrix(S.rodrigues_rotate(v) - st["rotated"])
    assert S.is_zero_matrix(S.cross_matrix(n) * v - n.cross(v))


def test_reduce_unit_axis():
    assert S.reduce_unit_axis(n[2] ** 2) == 1 - n[0] ** 2 - n[1] ** 2
    assert S.reduce_unit_axis(n[2] ** 3) == sp.expand(n[2] * (1 - n[0] ** 2 - n[1] ** 2))
    assert S.reduce_unit_axis(n.dot(n) - 1) == 0
    assert not S.is_zero_for_unit_axis(n[0] ** 2 - 1)


def test_bad_input():
    with pytest.raises(ValueError, match="3 components"):
        S.cross_matrix((1, 2))
    with pytest.raises(ValueError, match="form"):
        S.rodrigues_matrix(form="quaternion")
    with pytest.raises(ValueError, match="symbolic"):
        S.reduce_unit_axis(n[0], (1, 0, 0))
