"""kinlab.arm: the lecture's 2-D arm, its knobs and its seven construction steps."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from kinlab import arm
from kinlab.transforms import rotation_2d, rotation_about_point, transform_points, translation

angles = st.floats(-2 * np.pi, 2 * np.pi, allow_nan=False)
coords = st.floats(-5, 5, allow_nan=False)


def test_dimensions_are_the_published_ones():
    # notebook 03 (IK) relies on these two numbers
    assert arm.UPPER_LENGTH == 2.0
    assert arm.FOREARM_LENGTH == 1.5
    assert np.linalg.norm(arm.q - arm.p) == pytest.approx(arm.UPPER_LENGTH)
    assert np.linalg.norm(arm.e - arm.r) == pytest.approx(arm.FOREARM_LENGTH)


def test_points_are_read_only():
    with pytest.raises(ValueError):
        arm.p[0] = 5.0


def test_pieces_start_overlapping():
    # "B is hiding behind A": the untransformed outlines overlap (A's elbow r lies inside B's box)
    lo, hi = arm.UPPER_ARM.min(0), arm.UPPER_ARM.max(0)
    assert np.all((arm.r > lo) & (arm.r < hi))
    assert np.all((arm.e > lo) & (arm.e < hi))


@given(coords, coords, angles, angles)
def test_elbow_stays_attached_and_shoulder_lands_at_T(tx, ty, u, v):
    T = np.array([tx, ty])
    M_A, M_B = arm.matrices(T, u, v)
    assert arm.elbow_gap(M_A, M_B) < 1e-12
    np.testing.assert_allclose(transform_points(M_B, arm.p), T, atol=1e-12)


def test_elbow_gap_random_knob_stack():
    rng = np.random.default_rng(3)
    T = rng.uniform(-3, 3, (500, 2))
    u, v = rng.uniform(-np.pi, np.pi, (2, 500))
    M_A, M_B = arm.matrices(T, u, v)
    assert M_A.shape == M_B.shape == (500, 3, 3)
    assert np.max(arm.elbow_gap(M_A, M_B)) < 1e-12


@given(coords, coords, angles, angles)
def test_end_effector_closed_form(tx, ty, u, v):
    expected = (np.array([tx, ty]) + arm.UPPER_LENGTH * np.array([np.cos(u), np.sin(u)])
                + arm.FOREARM_LENGTH * np.array([np.cos(u + v), np.sin(u + v)]))
    np.testing.assert_allclose(arm.end_effector([tx, ty], u, v), expected, atol=1e-11)


def test_joint_positions_rows():
    J = arm.joint_positions([0.5, -1.0], np.pi / 2, -np.pi / 2)
    np.testing.assert_allclose(J, [[0.5, -1.0], [0.5, 1.0], [2.0, 1.0]], atol=1e-12)


def test_v_turns_A_about_the_elbow_only():
    T, u = np.array([0.3, 0.2]), 0.4
    v = np.linspace(-3, 3, 7)
    elbows = transform_points(arm.forearm_matrix(T, u, v), arm.r)
    np.testing.assert_allclose(elbows, np.broadcast_to(elbows[0], elbows.shape), atol=1e-12)
    # B does not depend on v at all
    np.testing.assert_allclose(arm.matrices(T, u, v)[1], np.broadcast_to(arm.upper_arm_matrix(T, u), (7, 3, 3)))


def test_elbow_matrix_is_rotation_about_r_then_r_to_q():
    v = 0.7
    expected = translation(arm.q - arm.r) @ rotation_about_point(rotation_2d(v), arm.r)
    np.testing.assert_allclose(arm.elbow_matrix(v), expected, atol=1e-12)


def test_wrong_order_separates_the_elbow():
    # the product written the other way round does not keep r on q
    T, u, v = np.array([1.0, 0.5]), 0.7, 1.0
    wrong_A = (translation(-arm.r) @ arm.rotation(v) @ translation(arm.q)
               @ translation(-arm.p) @ arm.rotation(u) @ translation(T))
    assert arm.elbow_gap(wrong_A, arm.upper_arm_matrix(T, u)) > 0.5


def test_construction_steps_data():
    T, u, v = np.array([1.0, 0.5]), np.deg2rad(40), np.deg2rad(60)
    steps = arm.construction_steps(T, u, v)
    assert [s.number for s in steps] == list(range(1, 8))
    assert [s.moves for s in steps] == ["", "A", "A", "A", "AB", "AB", "AB"]
    assert [s.kind for s in steps] == ["start", "translate", "rotate", "translate", "translate", "rotate", "translate"]
    for s in steps:
        assert s.A.shape == s.B.shape == (3, 3)
        assert s.caption
        if "B" not in s.moves:
            np.testing.assert_array_equal(s.B, np.eye(3))
    np.testing.assert_allclose(steps[1].A, translation(-arm.r))
    np.testing.assert_allclose(steps[3].A, translation(arm.q))
    np.testing.assert_allclose(steps[4].B, translation(-arm.p))
    np.testing.assert_allclose(steps[6].A, translation(T))


def test_cumulative_steps_give_the_composites_and_close_the_elbow_at_step_4():
    T, u, v = np.array([1.0, 0.5]), np.deg2rad(40), np.deg2rad(60)
    MA, MB = arm.cumulative_matrices(arm.construction_steps(T, u, v))
    assert MA.shape == (7, 3, 3)
    np.testing.assert_allclose(MA[-1], arm.forearm_matrix(T, u, v), atol=1e-12)
    np.testing.assert_allclose(MB[-1], arm.upper_arm_matrix(T, u), atol=1e-12)
    gaps = arm.elbow_gap(MA, MB)
    assert np.all(gaps[:3] > 0.5)           # steps 1-3: r not yet on q
    assert np.all(gaps[3:] < 1e-12)         # from step 4 on: attached
    np.testing.assert_allclose(transform_points(MA[1], arm.r), [0, 0], atol=1e-12)   # step 2: r at origin
    np.testing.assert_allclose(transform_points(MB[4], arm.p), [0, 0], atol=1e-12)   # step 5: p at origin


def test_steps_broadcast_over_knob_stacks():
    rng = np.random.default_rng(0)
    T = rng.normal(size=(5, 2))
    u, v = rng.normal(size=(2, 5))
    steps = arm.construction_steps(T, u, v)
    MA, MB = arm.cumulative_matrices(steps)
    assert MA.shape == MB.shape == (7, 5, 3, 3)
    np.testing.assert_allclose(MA[-1], arm.forearm_matrix(T, u, v), atol=1e-12)


def test_step_partial_goes_from_identity_to_the_step():
    steps = arm.construction_steps([1.0, 0.5], 0.7, 1.0)
    for s in steps:
        np.testing.assert_allclose(s.matrix(0.0), np.eye(3), atol=1e-15)
        a, b = s.partial(1.0)
        np.testing.assert_allclose(a, s.A, atol=1e-15)
        np.testing.assert_allclose(b, s.B, atol=1e-15)
    half_a, half_b = steps[2].partial(0.5)
    np.testing.assert_allclose(half_a, arm.rotation(0.5), atol=1e-15)
    np.testing.assert_array_equal(half_b, np.eye(3))


def test_naive_model_falls_apart_when_the_shoulder_moves():
    T, u, v = np.array([1.0, 0.5]), 0.7, 1.0
    elbow = arm.joint_positions(T, u, v)[1]
    M_A, M_B = arm.naive_matrices(T, u, elbow, u + v)
    # placed correctly, the naive model agrees with the hierarchy ...
    np.testing.assert_allclose(M_A, arm.forearm_matrix(T, u, v), atol=1e-12)
    assert arm.elbow_gap(M_A, M_B) < 1e-12
    # ... but turning the shoulder alone leaves the forearm behind
    M_A2, M_B2 = arm.naive_matrices(T, u + 0.6, elbow, u + v)
    expected = 2 * arm.UPPER_LENGTH * np.sin(0.6 / 2)     # chord of the elbow's circle
    assert arm.elbow_gap(M_A2, M_B2) == pytest.approx(expected)


def test_part_matrix_moves_anchor_to_position():
    M = arm.part_matrix([1.0, 2.0], [-3.0, 0.5], 1.1)
    np.testing.assert_allclose(transform_points(M, [1.0, 2.0]), [-3.0, 0.5], atol=1e-12)


def test_pose_pieces_shapes():
    M_A, M_B = arm.matrices(np.zeros((4, 2)), np.zeros(4), np.zeros(4))
    A, B = arm.pose_pieces(M_A, M_B)
    assert A.shape == (4,) + arm.FOREARM.shape
    assert B.shape == (4,) + arm.UPPER_ARM.shape


@pytest.mark.parametrize("bad", [[1.0, 2.0, 3.0], 1.0])
def test_bad_T_raises(bad):
    with pytest.raises(ValueError, match="T must be"):
        arm.upper_arm_matrix(bad, 0.0)


def test_non_finite_angle_raises():
    with pytest.raises(ValueError, match="finite"):
        arm.forearm_matrix([0, 0], 0.0, np.nan)


@pytest.mark.parametrize("grouped", [False, True])
def test_tree_agrees_with_the_matrices(grouped):
    rng = np.random.default_rng(7)
    knobs = {"T": rng.uniform(-2, 2, (50, 2)), "u": rng.uniform(-3, 3, 50), "v": rng.uniform(-3, 3, 50)}
    W = arm.tree(grouped).world_transforms(knobs)
    M_A, M_B = arm.matrices(knobs["T"], knobs["u"], knobs["v"])
    np.testing.assert_allclose(W["A"], M_A, atol=1e-12)
    np.testing.assert_allclose(W["B"], M_B, atol=1e-12)


def test_tree_shape_matches_the_slide():
    t = arm.tree()
    assert t.children_map() == {"T(T)": ["R(u)"], "R(u)": ["T(-p)"], "T(-p)": ["B", "T(q)"], "T(q)": ["R(v)"],
                                "R(v)": ["T(-r)"], "T(-r)": ["A"]}
    kinds = {n.name: n.kind for n, _ in t.walk()}
    assert [k for k, v in kinds.items() if v == "primitive"] == ["B", "A"]
