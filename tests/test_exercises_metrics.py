"""The notebook-11 checkers accept right answers and explain the typical wrong ones."""

from __future__ import annotations

import numpy as np

from kinlab import metrics as M
from kinlab.exercises.metrics import check_geodesic_angles, check_velocity_distance
from kinlab.transforms import rotation_y


def _fails_with(check, f, hint):
    res = check(f)
    assert not res and res.status == "failed", repr(res)
    assert hint in repr(res), repr(res)


def _todo(*args):
    raise NotImplementedError


def test_stubs_are_not_implemented_yet():
    for check in (check_geodesic_angles, check_velocity_distance):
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

    def three_cos(Ra, Rb):
        return np.arccos(np.clip(np.trace(np.swapaxes(Ra, -1, -2) @ Rb, axis1=-2, axis2=-1) / 3, -1, 1))

    _fails_with(check_geodesic_angles, unclipped, "clip it")
    _fails_with(check_geodesic_angles, lambda Ra, Rb: right(np.swapaxes(Ra, -1, -2), Rb), "Ra.T @ Rb")
    _fails_with(check_geodesic_angles, lambda Ra, Rb: np.degrees(right(Ra, Rb)), "radians")
    _fails_with(check_geodesic_angles, three_cos, "not 3 cos(theta)")
    _fails_with(check_geodesic_angles, lambda Ra, Rb: right(Ra, Rb) / 2, "factor 2")
    res = check_geodesic_angles(lambda Ra, Rb: 0.0 * Ra)
    assert not res and "arccos" not in repr(res)          # the hints never print the answer's formula


def velocity_right(A, B, fps):
    theta = M.point_cloud_alignment(A.reshape(-1, 3), B.reshape(-1, 3))[0]
    va = np.diff(A, axis=0) * fps
    vb = np.einsum("ij,fnj->fni", rotation_y(theta), np.diff(B, axis=0) * fps)
    return ((va - vb) ** 2).sum()


def velocity_from_moved_positions(A, B, fps):
    # align the positions completely, then differentiate: the shift cancels, so this is right too
    theta, x0, z0 = M.point_cloud_alignment(A.reshape(-1, 3), B.reshape(-1, 3))
    Bm = M.apply_floor_transform(B, theta, x0, z0)
    return ((np.diff(A, axis=0) - np.diff(Bm, axis=0)) ** 2).sum() * fps ** 2


def _turned(v, theta):
    return np.einsum("ij,fnj->fni", rotation_y(theta), v)


def _theta(A, B):
    return M.point_cloud_alignment(A.reshape(-1, 3), B.reshape(-1, 3))


def test_velocity_distance_accepts_right_answers():
    for f in (velocity_right, velocity_from_moved_positions):
        res = check_velocity_distance(f)
        assert res and "passed all" in repr(res), repr(res)


def test_velocity_distance_explains_typical_mistakes():
    d, a = np.diff, {"axis": 0}
    _fails_with(check_velocity_distance, lambda A, B, fps: ((d(A, **a) - d(B, **a)) ** 2).sum() * fps ** 2,
                "faces another way")
    _fails_with(check_velocity_distance,
                lambda A, B, fps: ((d(A, **a) - _turned(d(B, **a), -_theta(A, B)[0])) ** 2).sum() * fps ** 2,
                "wrong way round")
    _fails_with(check_velocity_distance, lambda A, B, fps: velocity_right(A, B, fps) / fps ** 2, "per second")
    _fails_with(check_velocity_distance,
                lambda A, B, fps: ((d(A, **a) * fps
                                    - M.apply_floor_transform(d(B, **a) * fps, *_theta(A, B))) ** 2).sum(),
                "directions (w = 0)")
    _fails_with(check_velocity_distance,
                lambda A, B, fps: M.point_cloud_distance((d(A, **a) * fps).reshape(-1, 3),
                                                         (d(B, **a) * fps).reshape(-1, 3)),
                "subtracts the mean velocity")
    _fails_with(check_velocity_distance,
                lambda A, B, fps: M.point_cloud_distance(A.reshape(-1, 3), B.reshape(-1, 3)), "between the positions")
    _fails_with(check_velocity_distance,
                lambda A, B, fps: velocity_right(A, B, fps) / (A.shape[0] - 1) / A.shape[1], "not a mean")
    _fails_with(check_velocity_distance, lambda A, B, fps: np.zeros(3), "one number")
    res = check_velocity_distance(lambda A, B, fps: 1 / 0)
    assert res.status == "error" and "ZeroDivisionError" in repr(res)


def test_velocity_distance_cases_include_real_capture():
    res = check_velocity_distance(lambda A, B, fps: 0.0)
    assert not res and "case 2 of" in repr(res)                        # case 1 (a moved copy) is 0 indeed
    from kinlab.exercises import metrics as X

    labels = [c.label for c in X._velocity_cases()]
    assert any("CMU walk" in lab for lab in labels)
