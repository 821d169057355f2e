"""Checkers of notebooks 04-06: the reference passes, typical mistakes fail with their hint,
a stub reports "not implemented yet", and a crash is reported in one line."""

import numpy as np
import pytest

from kinlab import rotations as R
from kinlab.exercises import axis_angle as XA
from kinlab.exercises import euler as XE
from kinlab.exercises import matrix_interpolation as XM
from kinlab.transforms import rotation_x, rotation_y, rotation_z


def stub(*args):
    raise NotImplementedError


def _passes(res):
    assert res.passed and res.status == "passed", res.message
    assert res.message.startswith("✔")


def _fails(res, *words):
    assert not res.passed and res.status == "failed", res.message
    for w in words:
        assert w in res.message, res.message


def _stubbed(check):
    res = check(stub)
    assert not res.passed and res.status == "not implemented"
    assert "not implemented yet" in res.message


# ---- 04: nearest rotation ------------------------------------------------------------

def nearest_ok(M):
    U, S, Vt = np.linalg.svd(M)
    d = np.sign(np.linalg.det(U @ Vt))
    return U @ np.diag([1.0, 1.0, d]) @ Vt


def test_nearest_rotation_checker():
    _passes(XM.check_nearest_rotation(nearest_ok))
    _stubbed(XM.check_nearest_rotation)

    def no_det_fix(M):
        U, S, Vt = np.linalg.svd(M)
        return U @ Vt

    _fails(XM.check_nearest_rotation(no_det_fix), "det = -1", "det < 0")

    def transposed(M):
        return nearest_ok(M).T

    _fails(XM.check_nearest_rotation(transposed), "transpose")

    def keeps_s(M):
        U, S, Vt = np.linalg.svd(M)
        return U @ np.diag(S) @ Vt

    _fails(XM.check_nearest_rotation(keeps_s), "M itself")

    def gram_schmidt(M):  # a plausible but different answer: not the closest rotation
        Q, Rr = np.linalg.qr(M)
        return Q * np.sign(np.diag(Rr))

    res = XM.check_nearest_rotation(gram_schmidt)
    assert not res.passed

    def crash(M):
        raise KeyError("oops")

    res = XM.check_nearest_rotation(crash)
    assert res.status == "error" and "KeyError" in res.message and "Traceback" not in res.message


def polar_time_ok(delta, s):
    if delta == 0:
        return s                                   # equal keys: the limit of the formula
    return np.sin(s * delta) / (np.sin(s * delta) + np.sin((1 - s) * delta))


def _turned(delta, t):
    """The angle the polar lerp has turned at t: section 7's formula (the student's own code may use it;
    kinlab's polar_lerp and nearest_rotation are refused by the checkers of notebook 04)."""
    return float(np.arctan2(t * np.sin(delta), 1 - t + t * np.cos(delta)))


def test_the_formula_for_the_angle_turned_is_the_polar_lerp():
    from kinlab import interpolation as I

    for delta in (0.0, 0.4, 2.6, 3.1):
        for t in (0.0, 0.3, 0.8, 1.0):
            want = float(R.angle_between(np.eye(3), I.polar_lerp(np.eye(3), rotation_y(delta), t)))
            assert abs(_turned(delta, t) - want) < 1e-12


def test_polar_time_checker_accepts_any_correct_method():
    _passes(XM.check_polar_time(polar_time_ok))
    _stubbed(XM.check_polar_time)
    assert XM.check_polar_time.reference is None       # checked by its property: no hidden solution

    def tan_form(delta, s):                           # the same inverse before simplifying
        if delta == 0:
            return s
        ts = np.tan(s * delta)
        return ts / (np.sin(delta) + ts * (1 - np.cos(delta)))

    _passes(XM.check_polar_time(tan_form))

    def bisection(delta, s):       # solving phi(t) = s delta numerically with one's own phi is fine too
        lo, hi = 0.0, 1.0
        for _ in range(80):
            mid = (lo + hi) / 2
            lo, hi = (mid, hi) if _turned(delta, mid) < s * delta else (lo, mid)
        return (lo + hi) / 2

    _passes(XM.check_polar_time(bisection))

    def bisection_on_kinlab(delta, s):                # the same with kinlab's polar lerp: refused
        from kinlab import interpolation as I

        lo, hi = 0.0, 1.0
        for _ in range(80):
            mid = (lo + hi) / 2
            turned = R.angle_between(np.eye(3), I.polar_lerp(np.eye(3), rotation_y(delta), mid))
            lo, hi = (mid, hi) if turned < s * delta else (lo, mid)
        return (lo + hi) / 2

    _fails(XM.check_polar_time(bisection_on_kinlab), "calls kinlab.interpolation.polar_lerp")


def test_polar_time_checker_catches_typical_mistakes():
    _fails(XM.check_polar_time(lambda d, s: s), "case 1", "constant speed")
    _fails(XM.check_polar_time(lambda d, s: _turned(d, s) / d if d else s), "case 1", "forward map")
    _fails(XM.check_polar_time(lambda d, s: 1 - polar_time_ok(d, s)), "case 1", "wrong key")
    _fails(XM.check_polar_time(lambda d, s: polar_time_ok(np.deg2rad(d), s) if d else s), "case 1", "radians")
    with np.errstate(invalid="ignore", divide="ignore"):
        res = XM.check_polar_time(lambda d, s: np.sin(s * d) / (np.sin(s * d) + np.sin((1 - s) * d)))
    _fails(res, "equal keys", "nan", "limit")
    _fails(XM.check_polar_time(lambda d, s: 2.0), "outside [0, 1]")
    _fails(XM.check_polar_time(lambda d, s: [s, s]), "shape (2,)")
    _fails(XM.check_polar_time(lambda d, s: None), "return")
    _fails(XM.check_polar_time(lambda d, s: "0.5"), "text")


def test_polar_time_property_against_slerp():
    """The re-timed polar lerp is slerp (the reason the exercise matters): seeded pairs about any axis."""
    from kinlab import interpolation as I

    rng = np.random.default_rng(4)
    for _ in range(20):
        R1 = R.random_matrix((), rng)
        R2 = R1 @ R.matrix_from_axis_angle(rng.normal(size=3), rng.uniform(0.1, 3.0))
        delta = float(R.angle_between(R1, R2))
        s = float(rng.uniform(0, 1))
        q = I.slerp(R.quaternion_from_matrix(R1), R.quaternion_from_matrix(R2), s)
        got = I.polar_lerp(R1, R2, polar_time_ok(delta, s))
        assert R.angle_between(got, R.matrix_from_quaternion(q)) < 1e-9


# ---- 05: Euler angles to matrix ------------------------------------------------------

def _elem(axis, a):
    return {"x": rotation_x, "y": rotation_y, "z": rotation_z}[axis](a)


def e2m_ok(angles, seq):
    Ms = [_elem(ax, a) for ax, a in zip(seq.lower(), angles)]
    if seq.isupper():
        return Ms[0] @ Ms[1] @ Ms[2]
    return Ms[2] @ Ms[1] @ Ms[0]


def test_euler_to_matrix_checker():
    _passes(XE.check_euler_to_matrix(e2m_ok))
    _stubbed(XE.check_euler_to_matrix)
    _fails(XE.check_euler_to_matrix(lambda a, s: e2m_ok(a, s.swapcase())), "other case")
    _fails(XE.check_euler_to_matrix(lambda a, s: e2m_ok(np.deg2rad(a), s)), "radians")
    _fails(XE.check_euler_to_matrix(lambda a, s: e2m_ok(a, s).T), "transpose")
    _fails(XE.check_euler_to_matrix(lambda a, s: e2m_ok(np.asarray(a)[::-1], s)), "written order")

    def only_lower(a, s):  # right for fixed axes only: fails on the second case
        return e2m_ok(a, s.lower())

    res = XE.check_euler_to_matrix(only_lower)
    _fails(res, "case 2", "other case")


# ---- 05: lock sign ---------------------------------------------------------------------

def lock_sign_ok(seq, middle):
    # numeric, with the student's own euler_to_matrix of Exercise 1 (R.matrix_from_euler is refused):
    # move a by +d and c by -d; if nothing changes only a + c matters
    d = 0.3
    M = e2m_ok([0.2, middle, 0.5], seq)
    M2 = e2m_ok([0.2 + d, middle, 0.5 - d], seq)
    return 1 if np.allclose(M, M2) else -1


def test_lock_sign_checker():
    _passes(XE.check_lock_sign(lock_sign_ok))
    _stubbed(XE.check_lock_sign)
    _fails(XE.check_lock_sign(lambda s, m: -lock_sign_ok(s, m)), "left-most")
    # ignoring the sign of the middle angle: right at +90, wrong at -90
    _fails(XE.check_lock_sign(
        lambda s, m: lock_sign_ok(s, abs(m) if m != 0 else np.pi) if m < 0 else lock_sign_ok(s, m)),
           "case 2", "depends on the middle angle")
    _fails(XE.check_lock_sign(lambda s, m: "plus"), "expected the number")
    _fails(XE.check_lock_sign(lambda s, m: 0), "+1 or -1")


def test_lock_reference_against_symbolic():
    from kinlab import symbolic as S

    for seq in R.EULER_SEQUENCES:
        for m, ms in zip(XE.lock_values(seq), S.gimbal_lock_values(seq)):
            assert XE._lock_sign_reference(seq, m) == S.gimbal_lock(seq, ms, simplify=False).sign
    with pytest.raises(ValueError):
        XE._lock_sign_reference("xyz", 0.3)


# ---- 06: Rodrigues ---------------------------------------------------------------------

def rodrigues_ok(axis, angle):
    n = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def test_rodrigues_checker():
    _passes(XA.check_rodrigues(rodrigues_ok))
    _stubbed(XA.check_rodrigues)

    def unnormalised(axis, angle):
        n = np.asarray(axis, float)
        K = np.array([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
        return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K

    _fails(XA.check_rodrigues(unnormalised), "case 2", "normalise")
    _fails(XA.check_rodrigues(lambda a, t: rodrigues_ok(a, t).T), "inverse")
    _fails(XA.check_rodrigues(lambda a, t: rodrigues_ok(a, np.deg2rad(t))), "radians")


# ---- 06: composing axis-angle ----------------------------------------------------------

def compose_ok(a1, t1, a2, t2):
    M = rodrigues_ok(a2, t2) @ rodrigues_ok(a1, t1)
    angle = np.arccos(np.clip((np.trace(M) - 1) / 2, -1, 1))
    w, V = np.linalg.eig(M)
    axis = np.real(V[:, np.argmin(np.abs(w - 1))])
    # pick the axis sign that matches the skew part (or either at 0 and pi)
    skew = np.array([M[2, 1] - M[1, 2], M[0, 2] - M[2, 0], M[1, 0] - M[0, 1]])
    if skew @ axis < 0:
        axis = -axis
    return axis, angle


def test_compose_axis_angle_checker():
    _passes(XA.check_compose_axis_angle(compose_ok))
    _stubbed(XA.check_compose_axis_angle)
    _fails(XA.check_compose_axis_angle(lambda a1, t1, a2, t2: compose_ok(a2, t2, a1, t1)), "case 2", "wrong order")

    def add_vectors(a1, t1, a2, t2):
        r = t1 * np.asarray(a1) / np.linalg.norm(a1) + t2 * np.asarray(a2) / np.linalg.norm(a2)
        n = np.linalg.norm(r)
        return (r / n if n else np.array([1.0, 0, 0])), n

    _fails(XA.check_compose_axis_angle(add_vectors), "case 2", "added the rotation vectors")
    _fails(XA.check_compose_axis_angle(lambda *a: np.eye(3)), "expected a pair")
    # an axis-angle pair with the opposite axis and angle is the same rotation: accepted
    _passes(XA.check_compose_axis_angle(lambda *a: (-compose_ok(*a)[0], -compose_ok(*a)[1])))
