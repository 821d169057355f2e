"""The checkers of notebook 10 accept right answers and explain typical wrong ones (notebook 11's are in
test_exercises_metrics.py)."""

from __future__ import annotations

import numpy as np
import pytest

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


@pytest.mark.parametrize("check", [check_heading_of, check_heading_deltas, check_reanimate_step])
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
