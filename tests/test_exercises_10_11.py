"""The checkers of notebooks 10 and 11 accept right answers and explain typical wrong ones."""

from __future__ import annotations

import numpy as np
import pytest

from kinlab.exercises.metrics import check_alignment_angle, check_geodesic_angles
from kinlab.exercises.yaw import check_heading_deltas, check_heading_of, check_reanimate_step


def wrap(a):
    return np.arctan2(np.sin(a), np.cos(a))


def rot(psi, v):
    """R_y(psi) on (x, z) rows."""
    c, s = np.cos(psi), np.sin(psi)
    return np.stack([c * v[..., 0] + s * v[..., 1], -s * v[..., 0] + c * v[..., 1]], -1)


def _fails_with(check, f, hint):
    res = check(f)
    assert not res and res.status == "failed", repr(res)
    assert hint in repr(res), repr(res)


def _todo(*args):
    raise NotImplementedError


@pytest.mark.parametrize("check", [check_heading_of, check_heading_deltas, check_reanimate_step,
                                   check_geodesic_angles, check_alignment_angle])
def test_stub_is_not_implemented_yet(check):
    res = check(_todo)
    assert res.status == "not implemented" and "not implemented yet" in repr(res)


def test_heading_of():
    res = check_heading_of(lambda M: np.arctan2(M[0, 2], M[2, 2]))
    assert res and "passed all" in repr(res)
    _fails_with(check_heading_of, lambda M: np.arcsin(-M[2, 0]), "that is the AMC ry")
    _fails_with(check_heading_of, lambda M: np.arctan(M[0, 2] / M[2, 2]), "np.arctan2")
    _fails_with(check_heading_of, lambda M: np.arctan2(M[2, 2], M[0, 2]), "swapped")
    _fails_with(check_heading_of, lambda M: np.degrees(np.arctan2(M[0, 2], M[2, 2])), "radians")
    _fails_with(check_heading_of, lambda M: -np.arctan2(M[0, 2], M[2, 2]), "sign is flipped")
    res = check_heading_of(lambda M: 1 / 0)
    assert res.status == "error" and "ZeroDivisionError" in repr(res)


def right_deltas(yaw, xz):
    return wrap(np.diff(yaw)), rot(-yaw[:-1], np.diff(xz, axis=0))


def test_heading_deltas():
    assert check_heading_deltas(right_deltas)
    _fails_with(check_heading_deltas, lambda y, p: (np.diff(y), right_deltas(y, p)[1]), "not wrapped")
    _fails_with(check_heading_deltas, lambda y, p: (right_deltas(y, p)[0], np.diff(p, axis=0)), "world-frame")
    _fails_with(check_heading_deltas, lambda y, p: (right_deltas(y, p)[0], rot(-y[1:], np.diff(p, axis=0))),
                "previous frame")
    _fails_with(check_heading_deltas, lambda y, p: (right_deltas(y, p)[0], rot(y[:-1], np.diff(p, axis=0))),
                "wrong way")
    _fails_with(check_heading_deltas, lambda y, p: right_deltas(y, p)[0], "two arrays")


def test_reanimate_step():
    def right(yp, xp, dy, dl):
        return yp + dy, xp + rot(yp, dl)

    assert check_reanimate_step(right)
    _fails_with(check_reanimate_step, lambda yp, xp, dy, dl: (yp + dy, xp + rot(yp + dy, dl)), "previous frame")
    _fails_with(check_reanimate_step, lambda yp, xp, dy, dl: (yp + dy, xp + rot(-yp, dl)), "wrong way")
    _fails_with(check_reanimate_step, lambda yp, xp, dy, dl: (yp + dy, xp + dl), "rotate it by R_y(yaw_prev)")
    res = check_reanimate_step(lambda yp, xp, dy, dl: (yp, xp + rot(yp, dl)))
    assert not res and "yaw:" in repr(res)


def test_geodesic_angles():
    def right(Ra, Rb):
        A = np.swapaxes(Ra, -1, -2) @ Rb
        c = (np.trace(A, axis1=-2, axis2=-1) - 1) / 2
        return np.arccos(np.clip(c, -1, 1))

    assert check_geodesic_angles(right)

    def unclipped(Ra, Rb):
        with np.errstate(invalid="ignore"):      # the NaN is the point of this wrong answer
            return np.arccos((np.trace(np.swapaxes(Ra, -1, -2) @ Rb, axis1=-2, axis2=-1) - 1) / 2)

    _fails_with(check_geodesic_angles, unclipped, "clip it")
    _fails_with(check_geodesic_angles, lambda Ra, Rb: right(np.swapaxes(Ra, -1, -2), Rb), "Ra.T @ Rb")
    _fails_with(check_geodesic_angles, lambda Ra, Rb: np.degrees(right(Ra, Rb)), "radians")


def kg(P, Q, w, atan=np.arctan2, bar=1):
    W = w.sum()
    x, z, xq, zq = P[:, 0], P[:, 2], Q[:, 0], Q[:, 2]
    xb, zb, xqb, zqb = (w * x).sum(), (w * z).sum(), (w * xq).sum(), (w * zq).sum()
    A = (w * (x * zq - xq * z)).sum() - (xb * zqb - xqb * zb) / W ** bar
    B = (w * (x * xq + z * zq)).sum() - (xb * xqb + zb * zqb) / W ** bar
    return atan(A, B)


def test_alignment_angle():
    assert check_alignment_angle(kg)
    _fails_with(check_alignment_angle, lambda P, Q, w: kg(P, Q, w, atan=lambda a, b: np.arctan(a / b)),
                "np.arctan2(num, den)")
    _fails_with(check_alignment_angle, lambda P, Q, w: -kg(P, Q, w), "sign is flipped")
    _fails_with(check_alignment_angle, lambda P, Q, w: kg(P, Q, w, bar=2), "weighted SUM")
