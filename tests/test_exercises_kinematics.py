"""The notebook-03 checkers accept right answers and explain wrong ones."""

from __future__ import annotations

import numpy as np

from kinlab.exercises.kinematics import check_elbow_angle, check_fk_two_link


def fk_right(l1, l2, theta1, theta2):
    return np.array([l1 * np.cos(theta1) + l2 * np.cos(theta1 + theta2),
                     l1 * np.sin(theta1) + l2 * np.sin(theta1 + theta2)])


def test_fk_checker():
    res = check_fk_two_link(fk_right)
    assert res and res.status == "passed" and "passed all 24 cases" in repr(res)

    def elbow_only(l1, l2, theta1, theta2):
        return np.array([l1 * np.cos(theta1), l1 * np.sin(theta1)])

    def absolute(l1, l2, theta1, theta2):
        return np.array([l1 * np.cos(theta1) + l2 * np.cos(theta2), l1 * np.sin(theta1) + l2 * np.sin(theta2)])

    def swapped(l1, l2, theta1, theta2):
        return fk_right(l1, l2, theta1, theta2)[::-1]

    for wrong, hint in ((elbow_only, "that is the elbow"), (absolute, "measured from the upper arm"),
                        (swapped, "x and y are swapped")):
        res = check_fk_two_link(wrong)
        assert not res and res.status == "failed" and hint in repr(res), repr(res)

    def todo(l1, l2, theta1, theta2):
        raise NotImplementedError

    assert check_fk_two_link(todo).status == "not implemented"


def test_elbow_checker():
    def right(x, y, l1, l2):
        return np.arccos((x * x + y * y - l1 * l1 - l2 * l2) / (2 * l1 * l2))

    assert check_elbow_angle(right).passed

    def interior(x, y, l1, l2):
        return np.arccos((l1 * l1 + l2 * l2 - x * x - y * y) / (2 * l1 * l2))

    res = check_elbow_angle(interior)
    assert not res and "inside angle" in repr(res)
    res = check_elbow_angle(lambda x, y, l1, l2: -right(x, y, l1, l2))
    assert not res and "elbow-up" in repr(res)
    res = check_elbow_angle(lambda x, y, l1, l2: np.degrees(right(x, y, l1, l2)))
    assert not res and "radians" in repr(res)
    res = check_elbow_angle(lambda x, y, l1, l2: 1 / 0)
    assert res.status == "error" and "ZeroDivisionError" in repr(res)
