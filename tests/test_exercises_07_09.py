"""Checkers of notebooks 07-09: the reference passes, typical mistakes fail with their hint,
a stub gets "not implemented yet", and errors are reported in one line."""

import numpy as np
import pytest

from kinlab import interpolation as I
from kinlab import quaternions as Q
from kinlab import rotations as R
from kinlab.exercises import quaternions as EQ
from kinlab.exercises import representations as ER
from kinlab.exercises import slerp as ES


def stub(*args):
    raise NotImplementedError


def _fails_with(result, *words):
    assert not result and result.status == "failed", result.message
    for w in words:
        assert w in result.message, result.message


# -- 07: product -------------------------------------------------------------------------

def _product_formula(p, q):
    s1, v1, s2, v2 = p[0], p[1:], q[0], q[1:]
    return np.concatenate([[s1 * s2 - v1 @ v2], s1 * v2 + s2 * v1 + np.cross(v1, v2)])


def test_product_reference_and_formula_pass():
    wrapped = EQ.check_quaternion_product(lambda p, q: Q.multiply(p, q))  # kinlab inside a student's function
    assert wrapped.status == "failed" and "calls kinlab.quaternions.multiply" in wrapped.message
    assert "kinlab's own kinlab.quaternions.multiply" in repr(EQ.check_quaternion_product(Q.multiply))
    r = EQ.check_quaternion_product(_product_formula)
    assert r and r.status == "passed" and "13 cases" in r.message


@pytest.mark.parametrize("wrong, hint", [
    (lambda p, q: _product_formula(q, p), "q p instead of p q"),
    (lambda p, q: np.concatenate([[p[0] * q[0] + p[1:] @ q[1:]], p[0] * q[1:] + q[0] * p[1:] + np.cross(p[1:], q[1:])]),
     "minus"),
    (lambda p, q: np.concatenate([[p[0] * q[0] - p[1:] @ q[1:]], p[0] * q[1:] + q[0] * p[1:]]), "cross-product term"),
    (lambda p, q: np.asarray(p) * np.asarray(q), "cross-product term"),  # for i j that is what is missing
])
def test_product_typical_mistakes(wrong, hint):
    _fails_with(EQ.check_quaternion_product(wrong), "hint:", hint)


def test_product_stub_and_error():
    r = EQ.check_quaternion_product(stub)
    assert not r and r.status == "not implemented" and "not implemented yet" in r.message
    r = EQ.check_quaternion_product(lambda p, q: p[7])
    assert r.status == "error" and "IndexError" in r.message and "case 1" in r.message


# -- 07: rotate -------------------------------------------------------------------------

def _rotate_by_products(q, v):
    q = np.asarray(q, float)
    return _product_formula(_product_formula(q, np.concatenate([[0.0], v])), Q.conjugate(q) / (q @ q))[1:]


def _rotate_with_conjugate(q, v):        # right for unit q only
    return _product_formula(_product_formula(q, np.concatenate([[0.0], v])), Q.conjugate(q))[1:]


def test_rotate_reference_passes():
    r = EQ.check_rotate_vector(_rotate_by_products)
    assert r and "13 cases" in r.message
    # kinlab's rotation, or its matrix, inside a student's function: refused (these passed before)
    _fails_with(EQ.check_rotate_vector(lambda q, v: Q.rotate(q, v, normalize=True)), "calls kinlab.quaternions.rotate")
    _fails_with(EQ.check_rotate_vector(lambda q, v: R.matrix_from_quaternion(Q.normalize(q)) @ v),
                "calls kinlab.rotations.matrix_from_quaternion")


@pytest.mark.parametrize("wrong, hint", [
    (lambda q, v: _product_formula(_product_formula(Q.conjugate(q), np.concatenate([[0.0], v])), q)[1:], "-theta"),
    (lambda q, v: _product_formula(_product_formula(q, np.concatenate([[0.0], v])), Q.conjugate(q)),
     "vector part only"),
    (lambda q, v: np.asarray(v, float), "did not move"),
    (_rotate_with_conjugate, "|q|^2 = 4 times too long"),
    (lambda q, v: _rotate_by_products(q, v) / (np.asarray(q) @ np.asarray(q)), "twice"),
])
def test_rotate_typical_mistakes(wrong, hint):
    _fails_with(EQ.check_rotate_vector(wrong), "hint:", hint)


def test_rotate_non_unit_quaternions_are_rotations():
    q = 2.0 * R.quaternion_from_axis_angle([0, 0, 1.0], np.pi / 2)
    np.testing.assert_allclose(EQ.check_rotate_vector.reference(q, np.array([1.0, 0, 0])), [0, 1, 0], atol=1e-12)


def test_rotate_stub():
    assert EQ.check_rotate_vector(stub).status == "not implemented"


# -- 08: slerp --------------------------------------------------------------------------

def _slerp_textbook_guarded(q1, q2, t, shortest=True):
    if shortest and q1 @ q2 < 0:
        q2 = -q2
    om = 2 * np.arctan2(np.linalg.norm(q1 - q2), np.linalg.norm(q1 + q2))
    if om < 1e-7:
        q = (1 - t) * q1 + t * q2
        return q / np.linalg.norm(q)
    return (np.sin((1 - t) * om) * q1 + np.sin(t * om) * q2) / np.sin(om)


def _nlerp(q1, q2, t):
    if q1 @ q2 < 0:
        q2 = -q2
    q = (1 - t) * q1 + t * q2
    return q / np.linalg.norm(q)


def test_slerp_reference_passes():
    assert ES.check_slerp(_slerp_textbook_guarded)
    # returning -q instead of q is accepted (the same rotation)
    assert ES.check_slerp(lambda a, b, t: -_slerp_textbook_guarded(a, b, t))
    # kinlab's slerp inside a student's function: refused (this passed before)
    _fails_with(ES.check_slerp(lambda a, b, t: I.slerp(a, b, t)), "calls kinlab.interpolation.slerp")


def _slerp_flip_only(q1, q2, t):
    """The slide's formula (arccos, no guard) after the flip."""
    if q1 @ q2 < 0:
        q2 = -q2
    with np.errstate(invalid="ignore", divide="ignore"):
        om = np.arccos(np.clip(q1 @ q2, -1.0, 1.0))
        return (np.sin((1 - t) * om) * q1 + np.sin(t * om) * q2) / np.sin(om)


@pytest.mark.parametrize("wrong, label, hint", [
    (_slerp_flip_only, "keys 1e-9 rad apart", "NaN"),
    (lambda a, b, t: _slerp_textbook_guarded(a, b, t, shortest=False), "q1 . q2 < 0", "long way round"),
    (lambda a, b, t: _slerp_textbook_guarded(a, b, 1 - t), "t = 0 gives q1", "wrong way"),
    (_nlerp, "random", "that is nlerp"),  # right at t = 1/2 (same midpoint)
    (lambda a, b, t: (1 - t) * a + t * b, "halfway", "not a unit quaternion"),
])
def test_slerp_typical_mistakes(wrong, label, hint):
    r = ES.check_slerp(wrong)
    _fails_with(r, "hint:", hint)
    assert label in r.message


def test_slerp_stub():
    assert ES.check_slerp(stub).status == "not implemented"


# -- 09: axis-angle and lerp_angle -------------------------------------------------------

def _aa_acos(q):
    q = np.asarray(q, float)
    if q[0] < 0:
        q = -q
    v = q[1:]
    r = np.linalg.norm(v)
    return (v / r if r else np.array([1.0, 0, 0])), 2 * np.arccos(min(q[0], 1.0))


def _aa_atan2(q, axis_at_zero=(1.0, 0.0, 0.0)):
    q = np.asarray(q, float)
    if q[0] < 0:
        q = -q
    r = np.linalg.norm(q[1:])
    return (q[1:] / r if r > 0 else np.array(axis_at_zero)), 2 * np.arctan2(r, q[0])


def test_axis_angle_reference_passes():
    assert ER.check_axis_angle_from_quaternion(_aa_atan2)
    # at the identity any unit axis is right
    assert ER.check_axis_angle_from_quaternion(lambda q: _aa_atan2(q, (0.0, 0.0, 1.0)))
    # kinlab's conversion inside a student's function: refused (this passed before)
    _fails_with(ER.check_axis_angle_from_quaternion(lambda q: R.axis_angle_from_quaternion(q)),
                "calls kinlab.rotations.axis_angle_from_quaternion")


@pytest.mark.parametrize("wrong, label, hint", [
    (lambda q: (q[1:] / np.linalg.norm(q[1:]), 2 * np.arctan2(np.linalg.norm(q[1:]), q[0])), "identity", "undefined"),
    (lambda q: ((q[1:] / np.linalg.norm(q[1:])) if np.linalg.norm(q[1:]) else np.array([1.0, 0, 0]),
                2 * np.arctan2(np.linalg.norm(q[1:]), q[0])), "s < 0", "angle > pi"),
    (lambda q: (q[1:] if np.linalg.norm(q[1:]) else np.array([1.0, 0, 0]),
                2 * np.arctan2(np.linalg.norm(q[1:]), abs(q[0]))), "60 deg", "normalise the axis"),
    (_aa_acos, "tiny angle", "atan2"),
])
@pytest.mark.filterwarnings("ignore:invalid value encountered in divide:RuntimeWarning")
def test_axis_angle_typical_mistakes(wrong, label, hint):
    r = ER.check_axis_angle_from_quaternion(wrong)
    _fails_with(r, "hint:", hint)
    assert label in r.message


def test_axis_angle_bad_return_and_stub():
    r = ER.check_axis_angle_from_quaternion(lambda q: q)
    assert not r and "pair (axis, angle)" in r.message
    assert ER.check_axis_angle_from_quaternion(stub).status == "not implemented"


def _wrap(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


def test_lerp_angle():
    assert ER.check_lerp_angle(lambda a, b, t: a + t * _wrap(b - a))
    # an answer 2 pi off is the same angle
    assert ER.check_lerp_angle(lambda a, b, t: a + t * _wrap(b - a) + 2 * np.pi)
    # kinlab's wrap inside a student's function: refused (this passed before)
    _fails_with(ER.check_lerp_angle(lambda a, b, t: a + t * R.wrap_angle(b - a)), "calls kinlab.rotations.wrap_angle")
    r = ER.check_lerp_angle(lambda a, b, t: (1 - t) * a + t * b)
    _fails_with(r, "across 180", "hint:", "Wrap the difference")
    assert ER.check_lerp_angle(stub).status == "not implemented"
