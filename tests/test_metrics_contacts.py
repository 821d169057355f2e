"""Contacts on real capture: runs of frames, planted phases, foot skate and the floor's plane."""

from __future__ import annotations

import numpy as np
import pytest

from kinlab import metrics as M
from kinlab import mocap

U = mocap.CMU_METRES_PER_UNIT


@pytest.fixture(scope="module")
def walk_fk():
    skel, walk = mocap.cmu_clip("07_05")
    return mocap.forward_kinematics(skel, walk)


def _footprints_fk(floor=(0.0, 0.0, 0.0), steps=4, still=0.5, swing=0.3):
    """A known case: each foot stands still on footprints 1.4 m apart along z (the feet take
    turns), the soles exactly on the plane ``y = a + b x + c z``, and moves in between."""
    skel = mocap.sample_skeleton()
    fps = 120.0
    per = int((still + swing) * fps)
    F = steps * per
    base = mocap.forward_kinematics(skel, mocap.sample_motion("walk").select(slice(0, F)))
    P = np.array(base._P)                                       # (J, F, 3), raw units
    k = np.arange(F)
    a, b, c = floor
    for n in ("lfoot", "ltoes", "rfoot", "rtoes"):
        side = 0 if n[0] == "l" else 1
        x = 0.0 if side == 0 else 0.3
        phase = (k - side * per // 2) % (2 * per)            # the right foot half a step later
        step = (k - side * per // 2) // (2 * per)
        moving = phase >= int(still * fps)
        z = 1.4 * step + side * 0.7 + np.where(moving, 1.4 * (phase - still * fps) / (2 * per - still * fps), 0.0)
        P[base.index(n), :, 0] = x / U
        P[base.index(n), :, 2] = z / U
        P[base.index(n), :, 1] = (a + b * x + c * z + np.where(moving, 0.1, 0.0)) / U
    return mocap.FKResult(skel, P, np.array(base._G), base.frame_numbers, fps)


def test_intervals():
    s, e = M.intervals([0, 1, 1, 0, 1, 1, 1])
    assert s.tolist() == [1, 4] and e.tolist() == [3, 7]
    s, e = M.intervals([1, 1, 0, 1], min_length=2)
    assert s.tolist() == [0] and e.tolist() == [2]
    assert M.intervals(np.zeros(5, bool))[0].size == 0
    with pytest.raises(ValueError, match="1-D"):
        M.intervals(np.zeros((2, 2)))


def test_planted_phases_and_foot_skate_on_a_known_case():
    fk = _footprints_fk()
    s, e = M.planted_phases(fk, "ltoes")
    assert len(s) >= 2 and np.allclose((e - s)[1:] / fk.fps, 0.5, atol=0.03)   # every stand lasts 0.5 s
    sk = M.foot_skate(fk, "ltoes")
    assert len(sk) == len(s) and np.all(sk.slide < 1e-9)              # standing perfectly still: no skate
    # let the planted toe creep 3 cm along x while it stands: the skate is those 3 cm (no trim)
    P = np.array(fk._P)
    j = fk.index("ltoes")
    for a, b in zip(s, e):
        P[j, a:b, 0] += np.linspace(0.0, 0.03, b - a) / U
    moved = mocap.FKResult(fk.skeleton, P, np.array(fk._G), fk.frame_numbers, fk.fps)
    sk = M.foot_skate(moved, "ltoes", trim=0.0)
    assert np.all((sk.slide > 0.028) & (sk.slide <= 0.03 + 1e-9))   # (central differences blur the ends by a frame)
    assert np.allclose(sk.height, 0.0)


def test_fit_floor_recovers_a_tilted_floor():
    fk = _footprints_fk(floor=(0.03, 0.0, 0.02))
    a, b, c = M.fit_floor(fk)
    assert np.isclose(c, 0.02, atol=1e-9) and np.isclose(a, 0.03, atol=1e-9)
    assert b == 0.0                      # the feet stand at two x only (0.3 m apart): no x slope is fitted
    assert np.allclose(M.floor_height((a, b, c), 1.0, 2.0), a + b + 2 * c)
    assert np.array_equal(M.floor_height(None, np.ones(3), 0.0), np.zeros(3))
    with pytest.raises(ValueError, match="slower than"):
        M.fit_floor(fk, speed=0.0)
    # contacts measured from the fitted floor: feet down exactly while they stand
    c_fit = M.foot_contacts(fk, floor="fit", min_duration=0)
    c_flat = M.foot_contacts(fk, min_duration=0)
    assert c_fit.mean() > c_flat.mean()


def test_real_walk_floor_and_skate(walk_fk):
    # CMU 07_05: the stance feet rise along the walk (the capture's floor is not y = 0 and tilts
    # about 1 degree); measured from the fitted floor, a walk always has a foot down
    a, b, c = M.fit_floor(walk_fk)
    tilt = np.degrees(np.arctan(np.hypot(b, c)))
    assert 0.5 < tilt < 2.0 and c > 0
    flat = M.foot_contacts(walk_fk)
    fitted = M.foot_contacts(walk_fk, floor="fit")
    assert (~flat.any(axis=1)).mean() > 0.1 and (~fitted.any(axis=1)).mean() < 0.01
    assert np.array_equal(M.foot_contacts(walk_fk, floor=(a, b, c)), fitted)
    sk = M.foot_skate(walk_fk, "ltoes")
    assert len(sk) >= 3 and np.all(sk.slide > 0.005) and np.all(sk.slide < 0.05)   # real toes slide cm
    assert np.all(np.diff(sk.height) > 0)                          # ... on a floor that rises
    with pytest.raises(ValueError, match="floor must be"):
        M.foot_contacts(walk_fk, floor="flat")


def test_distance_matrix_contacts_take_the_floor(walk_fk):
    D = M.distance_matrix(walk_fk, walk_fk, "contacts", floor="fit")
    c = M.foot_contacts(walk_fk, floor="fit").astype(float)
    assert np.allclose(D, c @ (1 - c).T + (1 - c) @ c.T)
