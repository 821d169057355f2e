"""The notebook-03 checkers accept right answers and explain the typical wrong ones."""

from __future__ import annotations

import numpy as np
import pytest

from kinlab.exercises.kinematics import check_chain_points, check_two_link_angles
from kinlab.ik import planar_chain_points, two_link


def chain_right(lengths, angles):
    direction = np.cumsum(angles)
    steps = np.asarray(lengths)[:, None] * np.stack([np.cos(direction), np.sin(direction)], axis=-1)
    return np.vstack([[0.0, 0.0], np.cumsum(steps, axis=0)])


def chain_loop(lengths, angles):           # a plain loop is as right as the vectorised one
    pts, p, a = [np.zeros(2)], np.zeros(2), 0.0
    for L, t in zip(lengths, angles):
        a += t
        p = p + L * np.array([np.cos(a), np.sin(a)])
        pts.append(p)
    return np.array(pts)


def _fails_with(check, f, hint):
    res = check(f)
    assert not res and res.status == "failed", repr(res)
    assert hint in repr(res), repr(res)


def test_chain_points_accepts_right_answers():
    for f in (chain_right, chain_loop):
        res = check_chain_points(f)
        assert res and res.status == "passed" and "passed all 15 cases" in repr(res), repr(res)


def absolute(lengths, angles):
    steps = np.asarray(lengths)[:, None] * np.stack([np.cos(angles), np.sin(angles)], axis=-1)
    return np.vstack([[0.0, 0.0], np.cumsum(steps, axis=0)])


@pytest.mark.parametrize("wrong, hint", [
    (lambda L, a: chain_right(L, a)[-1], "end point only"),
    (lambda L, a: chain_right(L, a)[1:], "base (0, 0) is missing"),
    (absolute, "measured from the previous link"),
    (lambda L, a: chain_right(L, a)[:, ::-1], "x and y are swapped"),
    (lambda L, a: chain_right(L, np.deg2rad(a)), "already in radians"),
    (lambda L, a: chain_right(L, np.cumsum(a)), "summed twice"),
])
def test_chain_points_explains_typical_mistakes(wrong, hint):
    _fails_with(check_chain_points, wrong, hint)


def test_chain_points_refuses_the_library():
    res = check_chain_points(planar_chain_points)
    assert not res and "kinlab's own" in repr(res)
    res = check_chain_points(lambda L, a: planar_chain_points(L, a))
    assert not res and "your own code" in repr(res)
    assert check_chain_points(lambda L, a: 1 / 0).status == "error"

    def todo(lengths, angles):
        raise NotImplementedError

    assert check_chain_points(todo).status == "not implemented"


def ik_right(x, y, l1, l2):
    c = np.clip((x * x + y * y - l1 * l1 - l2 * l2) / (2 * l1 * l2), -1.0, 1.0)
    v = np.arccos(c)
    return np.arctan2(y, x) - np.arctan2(l2 * np.sin(v), l1 + l2 * np.cos(v)), v


def ik_other_derivation(x, y, l1, l2):
    # the shoulder from the law of cosines too (the angle at the shoulder), not from atan2 of the elbow
    d = np.hypot(x, y)
    v = np.arccos(np.clip((d * d - l1 * l1 - l2 * l2) / (2 * l1 * l2), -1, 1))
    alpha = np.arccos(np.clip((l1 * l1 + d * d - l2 * l2) / (2 * l1 * d), -1, 1))
    return np.arctan2(y, x) - alpha, v


def test_two_link_angles_accepts_any_right_derivation():
    for f in (ik_right, ik_other_derivation):
        res = check_two_link_angles(f)
        assert res and "passed all 25 cases" in repr(res), repr(res)


def _unclipped(x, y, l1, l2):
    with np.errstate(invalid="ignore"):     # the NaN at the edge of the ring is the point
        v = np.arccos((x * x + y * y - l1 * l1 - l2 * l2) / (2 * l1 * l2))
    return np.arctan2(y, x) - np.arctan2(l2 * np.sin(v), l1 + l2 * np.cos(v)), v


def _arctan(x, y, l1, l2):
    u, v = ik_right(x, y, l1, l2)
    return u - np.arctan2(y, x) + np.arctan(y / x), v


@pytest.mark.parametrize("wrong, hint", [
    (lambda x, y, l1, l2: tuple(two_link([x, y], l1, l2, warn=False).elbow_up.tolist()), "your own code"),
    (lambda x, y, l1, l2: (ik_right(x, y, l1, l2)[0] + 2 * np.arctan2(l2 * np.sin(ik_right(x, y, l1, l2)[1]),
                                                                      l1 + l2 * np.cos(ik_right(x, y, l1, l2)[1])),
                           -ik_right(x, y, l1, l2)[1]), "elbow-up solution"),
    (lambda x, y, l1, l2: (ik_right(x, y, l1, l2)[0], np.pi - ik_right(x, y, l1, l2)[1]), "inside angle"),
    (lambda x, y, l1, l2: np.degrees(ik_right(x, y, l1, l2)), "radians, not degrees"),
    (_arctan, "np.arctan2(y, x)"),
    (lambda x, y, l1, l2: (np.arctan2(y, x) + np.arctan2(l2 * np.sin(ik_right(x, y, l1, l2)[1]),
                                                        l1 + l2 * np.cos(ik_right(x, y, l1, l2)[1])),
                           ik_right(x, y, l1, l2)[1]), "v is right, u is not"),
    (_unclipped, "clip it to [-1, 1]"),
    (lambda x, y, l1, l2: ik_right(x, y, l1, l2)[1], "got one number"),
])
def test_two_link_angles_explains_typical_mistakes(wrong, hint):
    _fails_with(check_two_link_angles, wrong, hint)


def test_two_link_angles_has_no_hidden_reference():
    assert check_two_link_angles.reference is None
    res = check_two_link_angles(lambda x, y, l1, l2: None)
    assert not res and "did you forget `return`" in repr(res)
    res = check_two_link_angles(lambda x, y, l1, l2: "0.3, 1.2")
    assert not res and "not strings" in repr(res)
