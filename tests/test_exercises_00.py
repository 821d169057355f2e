"""Checkers of notebook 00: the worked example and the warm-up (right answers pass, typical
mistakes fail with their hint, stubs say "not implemented yet")."""

import numpy as np
import pytest

from kinlab import transforms as T
from kinlab.exercises import start


def _rz_deg(a):
    a = np.deg2rad(a)
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _rz_forgot_radians(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def test_rotation_z_degrees():
    assert start.check_rotation_z_degrees(_rz_deg)
    r = start.check_rotation_z_degrees(_rz_forgot_radians)
    assert not r and "convert with np.deg2rad" in r.message
    r = start.check_rotation_z_degrees(lambda a: T.rotation_z(np.deg2rad(a)))   # right, but kinlab's answer
    assert not r and "calls kinlab.transforms.rotation_z" in r.message
    r = start.check_rotation_z_degrees(lambda a: _rz_deg(a).T)
    assert not r and "transpose" in r.message
    r = start.check_rotation_z_degrees(lambda a: "todo")
    assert not r and r.status == "failed" and "text" in r.message


def _rot2(p, a):
    x, y = p
    return np.array([np.cos(a) * x - np.sin(a) * y, np.sin(a) * x + np.cos(a) * y])


@pytest.mark.parametrize("wrong, hint", [
    (lambda p, a: _rot2(p, -a), "clockwise"),
    (lambda p, a: _rot2(p, np.rad2deg(a)), "already in radians"),
])
def test_rotate_point_2d(wrong, hint):
    assert start.check_rotate_point_2d(_rot2)
    r = start.check_rotate_point_2d(wrong)
    assert not r and hint in r.message


def test_stubs_and_odd_results():
    def stub(*args):
        raise NotImplementedError

    assert start.check_rotate_point_2d(stub).status == "not implemented"
    for odd in (None, "todo", 1j, object()):
        r = start.check_rotate_point_2d(lambda p, a, odd=odd: odd)
        assert not r and "Traceback" not in r.message
