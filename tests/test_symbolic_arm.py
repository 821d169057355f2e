"""kinlab.symbolic.arm: the arm's composite matrices in sympy, against the numeric ones."""

import numpy as np
import pytest
import sympy as sp

from kinlab import arm
from kinlab import symbolic as S


def test_elbow_gap_is_zero_for_all_knobs_and_points():
    gap = S.elbow_gap()
    assert gap.free_symbols                       # generic: T, u, v, p, q, r are symbols
    assert S.is_zero_matrix(gap)


def test_wrong_order_is_not_zero():
    s = S.arm_symbols()
    wrong_elbow = S.translation(*(-c for c in s.r)) * S.rotation_2d_h(s.v) * S.translation(*s.q)
    wrong_A = S.upper_arm_matrix() * wrong_elbow
    assert not S.is_zero_matrix(wrong_A * S.point(s.r) - S.upper_arm_matrix() * S.point(s.q))


def test_shoulder_lands_on_T_and_v_does_not_move_the_elbow():
    s = S.arm_symbols()
    assert S.simplify_matrix(S.upper_arm_matrix() * S.point(s.p)) == sp.Matrix([s.Tx, s.Ty, 1])
    assert S.is_zero_matrix(sp.diff(S.forearm_matrix() * S.point(s.r), s.v))


def test_forearm_rotation_part_is_u_plus_v():
    s = S.arm_symbols()
    M = S.simplify_matrix(S.forearm_matrix())
    assert M[:2, :2] == sp.Matrix([[sp.cos(s.u + s.v), -sp.sin(s.u + s.v)], [sp.sin(s.u + s.v), sp.cos(s.u + s.v)]])
    assert M[2, :] == sp.Matrix([[0, 0, 1]])


def test_symbolic_equals_numeric_on_random_knobs():
    s = S.arm_symbols()
    MA, MB = S.forearm_matrix(), S.upper_arm_matrix()
    pts = S.arm_point_values()
    fA = sp.lambdify((s.Tx, s.Ty, s.u, s.v), MA.subs(pts), "numpy")
    fB = sp.lambdify((s.Tx, s.Ty, s.u), MB.subs(pts), "numpy")
    rng = np.random.default_rng(11)
    for _ in range(20):
        T = rng.uniform(-3, 3, 2)
        u, v = rng.uniform(-np.pi, np.pi, 2)
        np.testing.assert_allclose(np.array(fA(*T, u, v), float), arm.forearm_matrix(T, u, v), atol=1e-12)
        np.testing.assert_allclose(np.array(fB(*T, u), float), arm.upper_arm_matrix(T, u), atol=1e-12)


def test_numeric_specialisation():
    M = S.forearm_matrix(T=(1, 2), u=sp.pi / 2, v=0, p=arm.p, q=arm.q, r=arm.r)
    np.testing.assert_allclose(S.numeric(M), arm.forearm_matrix([1, 2], np.pi / 2, 0.0), atol=1e-12)


def test_step_matrices_multiply_to_the_composites():
    steps = S.step_matrices()
    assert len(steps) == 7
    A = B = sp.eye(3)
    for _, mA, mB in steps:
        A, B = mA * A, mB * B
    assert S.is_zero_matrix(A - S.forearm_matrix())
    assert S.is_zero_matrix(B - S.upper_arm_matrix())
    # steps 2-4 leave B alone
    assert all(mB == sp.eye(3) for _, _, mB in steps[1:4])


@pytest.mark.parametrize("k", range(7))
def test_step_matrices_match_numeric_steps(k):
    T, u, v = (1.0, 0.5), 0.7, -0.4
    num = arm.construction_steps(np.array(T), u, v)[k]
    label, mA, mB = S.step_matrices(T=T, u=u, v=v, p=arm.p, q=arm.q, r=arm.r)[k]
    assert label.replace("\\", "") == num.label.replace("\\", "")
    np.testing.assert_allclose(S.numeric(mA), num.A, atol=1e-12)
    np.testing.assert_allclose(S.numeric(mB), num.B, atol=1e-12)


def test_point_values_are_the_library_points():
    vals = S.arm_point_values()
    s = S.arm_symbols()
    assert (float(vals[s.px]), float(vals[s.py])) == tuple(arm.p)
    assert (float(vals[s.qx]), float(vals[s.qy])) == tuple(arm.q)
    assert (float(vals[s.rx]), float(vals[s.ry])) == tuple(arm.r)
