"""Checkers of notebooks 01 and 02: the reference passes, typical mistakes fail with the
right hint, and a stub is "not implemented yet"."""

import numpy as np
import pytest

from kinlab import arm
from kinlab.exercises import hierarchies as H
from kinlab.exercises import transformations as X
from kinlab.transforms import homogeneous, rotation_2d, transform_points, translation


def _local(w):
    return translation(arm.e) @ arm.rotation(w) @ translation(-H.s)


def hand_ok(T, u, v, w):
    return arm.forearm_matrix(T, u, v) @ _local(w)


def stub(*args):
    raise NotImplementedError


# -- hand matrix ----------------------------------------------------------------------

def test_hand_reference_passes():
    res = H.check_hand_matrix(hand_ok)
    assert res and res.status == "passed"
    assert "passed all 12 cases" in repr(res)


def test_hand_matrix_keeps_the_wrist_on_the_forearm():
    # an independent property of the reference: s lands on A's end e for every knob
    rng = np.random.default_rng(5)
    for _ in range(10):
        T, (u, v, w) = rng.uniform(-2, 2, 2), rng.uniform(-3, 3, 3)
        np.testing.assert_allclose(transform_points(H._reference_matrix(T, u, v, w), H.s),
                                   arm.end_effector(T, u, v), atol=1e-12)


@pytest.mark.parametrize("wrong, words", [
    (lambda T, u, v, w: _local(w) @ arm.forearm_matrix(T, u, v), "on the RIGHT of M_A"),
    (lambda T, u, v, w: arm.forearm_matrix(T, u, v) @ translation(-H.s) @ arm.rotation(w) @ translation(arm.e),
     "right to left"),
    (lambda T, u, v, w: arm.upper_arm_matrix(T, u) @ _local(w), "not from the upper arm B"),
    (lambda T, u, v, w: arm.forearm_matrix(T, u, v) @ translation(arm.e) @ arm.rotation(w), "forgot T(-s)"),
])
def test_hand_mistakes_get_their_hint(wrong, words):
    res = H.check_hand_matrix(wrong)
    assert not res and res.status == "failed"
    assert "hint: " in res.message and words in res.message


def test_hand_unrecognised_mistake_gets_general_hint():
    res = H.check_hand_matrix(lambda T, u, v, w: hand_ok(T, u, v, w) @ translation([0.1, 0.0]))
    assert res.status == "failed" and "attach s to e" in res.message


def test_hand_wrong_shape_and_stub_and_exception():
    res = H.check_hand_matrix(lambda T, u, v, w: hand_ok(T, u, v, w)[:2])
    assert res.status == "failed" and "3x3" in res.message
    res = H.check_hand_matrix(stub)
    assert res.status == "not implemented" and "not implemented yet" in res.message
    res = H.check_hand_matrix(lambda T, u, v, w: 1 / 0)
    assert res.status == "error" and "ZeroDivisionError" in res.message


# -- fingertip ------------------------------------------------------------------------

def test_fingertip_reference_passes():
    assert H.check_fingertip(lambda T, u, v, w: transform_points(hand_ok(T, u, v, w), H.f))


def test_fingertip_mistakes():
    res = H.check_fingertip(lambda T, u, v, w: transform_points(_local(w) @ arm.forearm_matrix(T, u, v), H.f))
    assert res.status == "failed" and "on the RIGHT of M_A" in res.message
    res = H.check_fingertip(lambda T, u, v, w: np.append(transform_points(hand_ok(T, u, v, w), H.f), 1.0))
    assert res.status == "failed" and "drop the homogeneous w = 1" in res.message
    res = H.check_fingertip(lambda T, u, v, w: transform_points(hand_ok(T, u, v, w), H.s))
    assert res.status == "failed" and "wrist s" in res.message
    assert H.check_fingertip(stub).status == "not implemented"


def test_fingertip_at_zero_knobs_is_the_sum_of_lengths():
    tip = H._reference_tip(np.zeros(2), 0.0, 0.0, 0.0)
    np.testing.assert_allclose(tip, [arm.UPPER_LENGTH + arm.FOREARM_LENGTH + H.HAND_LENGTH, 0.0], atol=1e-12)


# -- rotation about a pivot -----------------------------------------------------------

def pivot_ok(angle, c):
    return translation(c) @ homogeneous(rotation_2d(angle)) @ translation(-np.asarray(c))


def test_pivot_reference_passes_and_fixes_the_pivot():
    assert X.check_rotation_about_pivot(pivot_ok)
    c = np.array([1.5, -0.5])
    np.testing.assert_allclose(transform_points(X._reference_pivot(0.8, c), c), c, atol=1e-12)


@pytest.mark.parametrize("wrong, words", [
    (lambda a, c: translation(-np.asarray(c)) @ homogeneous(rotation_2d(a)) @ translation(c), "you wrote T(-c) R T(c)"),
    (lambda a, c: homogeneous(rotation_2d(a)), "rotates about the origin"),
    (lambda a, c: pivot_ok(-a, c), "wrong way"),
    (lambda a, c: translation(c) @ homogeneous(rotation_2d(a)), "forgot T(-c)"),
])
def test_pivot_mistakes_get_their_hint(wrong, words):
    res = X.check_rotation_about_pivot(wrong)
    assert res.status == "failed" and words in res.message


def test_pivot_stub_and_shape():
    assert X.check_rotation_about_pivot(stub).status == "not implemented"
    res = X.check_rotation_about_pivot(lambda a, c: rotation_2d(a))
    assert res.status == "failed" and "3x3" in res.message


# -- rigid inverse --------------------------------------------------------------------

def inverse_ok(M):
    n = M.shape[0] - 1
    R, t = M[:n, :n], M[:n, n]
    return homogeneous(R.T, -R.T @ t)


def test_inverse_reference_passes_and_a_general_inverse_is_refused():
    """The exercise inverts a rigid transform without a general inverse: np.linalg.inv (which agrees) is refused."""
    assert X.check_rigid_inverse(inverse_ok)
    r = X.check_rigid_inverse(np.linalg.inv)
    assert r.status == "failed" and "calls numpy.linalg.inv" in r.message


@pytest.mark.parametrize("wrong, words", [
    (lambda M: homogeneous(M[:-1, :-1].T, -M[:-1, -1]), "-R^T t, not -t"),
    (lambda M: homogeneous(M[:-1, :-1], -M[:-1, -1]), "transpose"),
])
def test_inverse_mistakes(wrong, words):
    res = X.check_rigid_inverse(wrong)
    assert res.status == "failed" and words in res.message


def test_inverse_stub():
    assert X.check_rigid_inverse(stub).status == "not implemented"
