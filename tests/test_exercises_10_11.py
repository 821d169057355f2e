"""The checkers of notebook 11 accept right answers and explain typical wrong ones (notebook 10: test_assignment.py)."""

from __future__ import annotations

import numpy as np
import pytest

from kinlab.exercises.metrics import check_alignment_angle, check_geodesic_angles


def _fails_with(check, f, hint):
    res = check(f)
    assert not res and res.status == "failed", repr(res)
    assert hint in repr(res), repr(res)


def _todo(*args):
    raise NotImplementedError


@pytest.mark.parametrize("check", [check_geodesic_angles, check_alignment_angle])
def test_stub_is_not_implemented_yet(check):
    res = check(_todo)
    assert res.status == "not implemented" and "not implemented yet" in repr(res)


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
