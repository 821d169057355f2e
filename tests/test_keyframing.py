"""kinlab.keyframing: planar chain FK, key interpolation, two-link IK as a constraint."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from kinlab import keyframing as K


def test_planar_chain_points_by_hand():
    P = K.planar_chain_points([1.0, 2.0], [np.pi / 2, -np.pi / 2], base=(1.0, 1.0))
    np.testing.assert_allclose(P, [[1, 1], [1, 2], [3, 2]], atol=1e-12)
    down = K.planar_chain_points([0.5, 0.5], [0.0, 0.0], base=(0, 1.0), base_angle=-np.pi / 2)
    np.testing.assert_allclose(down[-1], [0, 0], atol=1e-12)


def test_planar_chain_points_batches():
    rng = np.random.default_rng(0)
    ang = rng.normal(size=(7, 3))
    base = rng.normal(size=(7, 2))
    P = K.planar_chain_points([1.0, 0.5, 0.25], ang, base, base_angle=0.3)
    assert P.shape == (7, 4, 2)
    for f in range(7):
        np.testing.assert_allclose(P[f], K.planar_chain_points([1.0, 0.5, 0.25], ang[f], base[f], 0.3))
    # link lengths are kept
    np.testing.assert_allclose(np.linalg.norm(np.diff(P, axis=-2), axis=-1), np.broadcast_to([1, .5, .25], (7, 3)))
    # one base for all frames broadcasts
    assert K.planar_chain_points([1.0, 0.5, 0.25], ang).shape == (7, 4, 2)


def test_planar_chain_points_rejects_mismatch():
    with pytest.raises(ValueError, match="angles"):
        K.planar_chain_points([1.0], [0.1, 0.2])
    with pytest.raises(ValueError, match="base"):
        K.planar_chain_points([1.0], [0.1], base=(0, 0, 0))


def test_interpolate_keys_linear():
    T = [0.0, 1.0, 3.0]
    V = np.array([[0.0, 10.0], [1.0, 20.0], [3.0, 0.0]])
    np.testing.assert_allclose(K.interpolate_keys(T, V, T), V)
    np.testing.assert_allclose(K.interpolate_keys(T, V, 0.5), [0.5, 15.0])
    np.testing.assert_allclose(K.interpolate_keys(T, V, 2.0), [2.0, 10.0])
    np.testing.assert_allclose(K.interpolate_keys(T, V, [-1.0, 5.0]), V[[0, -1]])  # held outside
    assert K.interpolate_keys(T, V, np.zeros((4, 5))).shape == (4, 5, 2)


def test_interpolate_keys_catmull_rom_smooth_through_keys():
    T = np.array([0.0, 1.0, 2.5, 3.0])
    V = np.array([[0.0], [2.0], [1.0], [3.0]])
    def f(t):
        return K.interpolate_keys(T, V, t, method="catmull-rom")
    np.testing.assert_allclose(f(T), V, atol=1e-12)
    h = 1e-6
    for tk in T[1:-1]:
        left = (f(tk) - f(tk - h)) / h
        right = (f(tk + h) - f(tk)) / h
        np.testing.assert_allclose(left, right, atol=1e-4)
    # a straight line is reproduced exactly
    np.testing.assert_allclose(K.interpolate_keys(T, 2 * T[:, None] + 1, [0.3, 2.7], method="catmull-rom"),
                               [[1.6], [6.4]], atol=1e-12)


@pytest.mark.parametrize("kwargs, match", [
    (dict(key_times=[0.0], key_values=[[1.0]]), "K >= 2"),
    (dict(key_times=[0.0, 0.0], key_values=[[1.0], [2.0]]), "increasing"),
    (dict(key_times=[0.0, 1.0], key_values=[[1.0], [2.0]], method="cubic"), "method"),
])
def test_interpolate_keys_errors(kwargs, match):
    with pytest.raises(ValueError, match=match):
        K.interpolate_keys(t=0.5, **kwargs)


@given(st.floats(0.15, 1.85), st.floats(-np.pi, np.pi), st.sampled_from([1.0, -1.0]))
def test_two_link_ik_reaches_reachable_targets(r, phi, bend):
    L = [1.0, 0.9]
    target = np.array([r * np.cos(phi), r * np.sin(phi)]) + [0.2, -0.1]
    ang = K.two_link_ik(target, L, base=(0.2, -0.1), base_angle=0.4, bend=bend)
    end = K.planar_chain_points(L, ang, base=(0.2, -0.1), base_angle=0.4)[-1]
    np.testing.assert_allclose(end, target, atol=1e-9)
    assert np.sign(ang[1]) in (bend, 0.0)


def test_two_link_ik_unreachable_is_stretched_towards_target():
    ang = K.two_link_ik([5.0, 0.0], [1.0, 1.0])
    np.testing.assert_allclose(ang, [0.0, 0.0], atol=1e-12)


def test_signed_distance():
    np.testing.assert_allclose(K.signed_distance([[0, -0.5], [1, 2]], (0, 2), 0.0), [-0.5, 2.0])
    np.testing.assert_allclose(K.signed_distance([0.9, 0.0], (-1, 0), -0.8), -0.1)


def test_enforce_halfplane_puts_end_on_the_line_and_leaves_others():
    L = np.array([0.5, 0.5])
    t = np.linspace(0, 1, 41)
    hip = np.stack([-0.35 + 0.7 * t, np.full_like(t, 0.85)], -1)
    keys = K.two_link_ik(np.zeros((2, 2)), L, hip[[0, -1]], -np.pi / 2, bend=-1)
    ang = K.interpolate_keys([0, 1], keys, t)
    before = K.planar_chain_points(L, ang, hip, -np.pi / 2)[:, -1]
    assert before[:, 1].min() < -0.05  # the foot sinks through the floor
    fixed, moved = K.enforce_halfplane(ang, L, hip, (0, 1), 0.0, -np.pi / 2, bend=-1)
    after = K.planar_chain_points(L, fixed, hip, -np.pi / 2)[:, -1]
    assert after[:, 1].min() > -1e-12
    np.testing.assert_allclose(after[moved, 1], 0.0, atol=1e-12)
    np.testing.assert_array_equal(fixed[~moved], ang[~moved])
    assert moved.sum() == np.count_nonzero(before[:, 1] < 0)
    # x of the foot is kept where it was moved (projected straight up)
    np.testing.assert_allclose(after[moved, 0], before[moved, 0], atol=1e-12)
