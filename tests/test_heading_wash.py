"""Washing out yaw: wash, reanimate, splice (ERRATA section 13), on the sample clips and on
every real CMU clip in ../shared/mocap and ../shared/mocap/more.

Which yaw method, and why: both definitions play every clip back exactly, because the
wrapped deltas telescope (psi_0 + sum of wrap(psi_k - psi_{k-1}) = psi_k modulo 2 pi) and
the remainder is defined as R_y(-psi) G with the *same* psi. So the round trip is tested
with both methods on every clip. The singularities show up in the deltas instead: in the
backflip (87_backflip) the Euler yaw jumps by about 160 deg in one frame when the body's
forward axis passes the vertical, and the swing-twist yaw by about 75 deg near upside
down; test_backflip_singularities_show_in_the_deltas pins that down. "euler" stays the
default ("yxz": it passes on every clip; "yzx" is the slide's literal "yaw, roll, pitch").
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from _mocap_cases import CLIP_IDS, CLIPS, clip_paths
from kinlab import heading as H
from kinlab import mocap
from kinlab import rotations as R
from kinlab.transforms import rotation_x, rotation_y, rotation_z

TOL = 1e-9
SAMPLES = ["walk", "jog"]


def _load(request, clip):
    asf, amc = clip_paths(request, clip)
    skel = mocap.read_asf(asf)
    return skel, mocap.read_amc(amc, skel)


def _sample(name):
    return mocap.sample_skeleton(), mocap.sample_motion(name)


def _rigid(P, start_xz, delta, new_xz):
    """R_y(delta)(p - p0) + p0' for positions (F, J, 3)."""
    p0 = np.array([start_xz[0], 0.0, start_xz[1]])
    p1 = np.array([new_xz[0], 0.0, new_xz[1]])
    return np.einsum("ij,fnj->fni", rotation_y(delta), P - p0) + p1


def _check_round_trip(skel, motion, method):
    fk = mocap.forward_kinematics(skel, motion)
    w = H.wash(motion, method)
    back = H.reanimate(w)
    err = np.abs(mocap.forward_kinematics(skel, back).positions - fk.positions).max()
    assert err < TOL, f"{method}: round trip off by {err:.3g}"
    for k in motion.channels:
        if k != "root":
            assert np.array_equal(back.channels[k], motion.channels[k])
    assert np.array_equal(back.frame_numbers, motion.frame_numbers) and back.fps == motion.fps
    # another start: the whole clip moves rigidly about +y
    delta, new_xz = 2.3, np.array([-40.0, 17.5])
    moved = H.reanimate(w, start_yaw=w.start_yaw + delta, start_xz=new_xz)
    fk2 = mocap.forward_kinematics(skel, moved)
    err2 = np.abs(fk2.positions - _rigid(fk.positions, w.start_xz, delta, new_xz)).max()
    assert err2 < TOL, f"{method}: new start is not a rigid motion ({err2:.3g})"
    G_expected = np.matmul(rotation_y(delta), fk.rotations["root"])
    assert np.abs(fk2.rotations["root"] - G_expected).max() < 1e-12
    # heights and roll/pitch unchanged
    w2 = H.wash(moved, method)
    assert np.abs(w2.height - w.height).max() < 1e-12
    assert np.abs(w2.rest - w.rest).max() < 1e-9
    return err, err2


@pytest.mark.parametrize("method", H.YAW_METHODS)
@pytest.mark.parametrize("name", SAMPLES)
def test_round_trip_and_rigid_move_on_the_sample_clips(name, method):
    _check_round_trip(*_sample(name), method)


@pytest.mark.parametrize("method", H.YAW_METHODS)
@pytest.mark.parametrize("clip", CLIPS, ids=CLIP_IDS)
def test_round_trip_and_rigid_move_on_real_clips(request, clip, method):
    _check_round_trip(*_load(request, clip), method)


def test_backflip_singularities_show_in_the_deltas(request):
    _, flip = _load(request, next(c for c in CLIPS if c[2] == "87_backflip.amc"))
    _, walk = _load(request, next(c for c in CLIPS if c[2] == "07_05.amc"))
    jumps = {m: np.rad2deg(np.abs(H.wash(flip, m).delta_yaw).max()) for m in H.YAW_METHODS}
    assert jumps["yxz"] > 120             # the forward axis passes the vertical: yaw flips by ~180
    assert jumps["swing-twist"] > 45      # near upside down the twist is ill-conditioned
    for m in H.YAW_METHODS:               # an ordinary walk turns by a few degrees per frame at most
        assert np.rad2deg(np.abs(H.wash(walk, m).delta_yaw).max()) < 10
    # the Euler jump happens where the pelvis' forward axis is (nearly) vertical
    pos, G = H.root_transform(flip)
    k = int(np.argmax(np.abs(H.wash(flip, "yxz").delta_yaw)))
    assert np.abs(G[k:k + 2, 1, 2]).max() > 0.9


def test_raw_ry_is_not_the_yaw_in_a_motion():
    skel, walk = _sample("walk")
    m = walk.select(slice(0, 1))
    ch = dict(m.channels)
    ch["root"] = H.root_channels(skel, [[0.0, 17.0, 0.0]], rotation_y(np.deg2rad([150.0])))
    m = mocap.Motion(skel, ch)
    rx, ry, rz = m.channels["root"][0, 3:]
    assert np.allclose([abs(rx), ry, abs(rz)], [180, 30, 180])
    assert np.isclose(np.rad2deg(H.wash(m).start_yaw), 150)
    assert np.isclose(np.rad2deg(H.wash(m, "swing-twist").start_yaw), 150)


def test_root_channels_invert_root_transform_for_any_root():
    skel = mocap.sample_skeleton()
    rng = np.random.default_rng(3)
    Gs = R.random_matrix(300, rng)
    Gs[:5] = R.matrix_from_euler([[10, 90, 20], [0, -90, 0], [33, 90, -40], [0, 0, 0], [180, 0, 180]],
                                 "xyz", degrees=True)   # gimbal lock of the root's Rz Ry Rx, and more
    pos = rng.normal(size=(300, 3)) * 20
    roots = [skel.root, mocap.Root(("RZ", "TX", "RY", "TY", "RX", "TZ"), "ZYX", (1.0, 2.0, 3.0), (10.0, 20.0, 30.0))]
    for root in roots:
        s = mocap.Skeleton([skel.bones[n] for n in skel.file_order], skel.hierarchy, root=root, units=skel.units)
        ch = {k: np.zeros((300, len(s.bones[k].dof))) for k in s.dof_bones}
        ch["root"] = H.root_channels(s, pos, Gs)
        p2, G2 = H.root_transform(mocap.Motion(s, ch))
        assert np.abs(p2 - pos).max() < 1e-12 and np.abs(G2 - Gs).max() < 1e-13
        fk = mocap.forward_kinematics(s, mocap.Motion(s, ch))
        assert np.abs(fk.rotations["root"] - Gs).max() < 1e-13
    bad = mocap.Skeleton([skel.bones[n] for n in skel.file_order], skel.hierarchy,
                         root=mocap.Root(("TX", "TY", "TZ", "RY")), units=skel.units)
    with pytest.raises(ValueError, match="all six channels"):
        H.wash(mocap.Motion.zeros(bad, 3))


def _turning_clip(yaw, xz, pitch=0.0, roll=0.0, height=17.0):
    """A sample-skeleton clip whose root follows the given headings and floor path."""
    skel, walk = _sample("walk")
    F = len(yaw)
    base = walk.select(np.arange(F) % walk.num_frames)
    G = rotation_y(yaw) @ rotation_x(np.broadcast_to(pitch, (F,))) @ rotation_z(np.broadcast_to(roll, (F,)))
    pos = np.column_stack([xz[:, 0], np.broadcast_to(height, (F,)), xz[:, 1]])
    ch = dict(base.channels)
    ch["root"] = H.root_channels(skel, pos, G)
    return mocap.Motion(skel, ch)


def test_deltas_wrap_across_180_and_halving_the_turn_rate():
    F = 400
    yaw = np.linspace(0, 6 * np.pi, F)               # three full turns: crosses +-180 three times
    step = 0.3 * np.column_stack([np.sin(yaw), np.cos(yaw)])
    xz = np.concatenate([[[0, 0]], np.cumsum(step[1:], axis=0)])
    w = H.wash(_turning_clip(yaw, xz, pitch=0.2, roll=-0.1))
    assert np.allclose(w.delta_yaw, yaw[1] - yaw[0], atol=1e-12)
    assert np.isclose(w.delta_yaw.sum(), 6 * np.pi)
    raw = np.diff(H.yaw_of(H.root_transform(_turning_clip(yaw, xz))[1]))   # unwrapped differences
    assert np.abs(raw).max() > np.deg2rad(350)                            # almost a full turn at each crossing
    half = H.reanimate(w.with_deltas(0.5 * w.delta_yaw))
    yaw_half = H.wash(half).heading()
    assert np.allclose(yaw_half - yaw_half[0], 0.5 * (yaw - yaw[0]), atol=1e-9)
    # with unwrapped deltas the halved heading ends up 180 deg off after each crossing
    bad = np.concatenate([[0.0], np.cumsum(0.5 * raw)])
    off = H.wrap(bad - 0.5 * (yaw - yaw[0]))
    assert np.isclose(np.abs(off).max(), np.pi, atol=1e-9)


def test_steps_are_in_the_previous_heading_frame():
    # walking straight ahead at 0.25 units per frame, whatever the heading, drifting left 0.01
    rng = np.random.default_rng(5)
    F = 300
    yaw = np.cumsum(rng.normal(0, 0.05, F)) + 2.0
    local = np.tile([0.01, 0.25], (F - 1, 1))
    _, xz = H.integrate_heading(np.diff(yaw), local, yaw[0], (3.0, -4.0))
    w = H.wash(_turning_clip(yaw, xz, pitch=rng.normal(0, 0.1, F), roll=rng.normal(0, 0.1, F)))
    assert np.abs(w.delta_xz - local).max() < 1e-12
    # the world steps are not constant: the heading frame is what makes them so
    assert np.ptp(np.diff(xz, axis=0), axis=0).max() > 0.1
    assert np.allclose(w.rest_angles[:, 0], H.rest_angles(w.rest)[:, 0])


@given(st.integers(2, 60), st.floats(-10, 10), st.integers(0, 2 ** 32 - 1))
def test_integrate_heading_inverts_heading_deltas(F, y0, seed):
    rng = np.random.default_rng(seed)
    yaw = y0 + np.cumsum(rng.uniform(-3, 3, F))
    xz = rng.normal(size=(F, 2)) * 10
    dy, dxz = H.heading_deltas(yaw, xz)
    assert dy.shape == (F - 1,) and dxz.shape == (F - 1, 2)
    assert np.all(np.abs(dy) <= np.pi)
    y2, xz2 = H.integrate_heading(dy, dxz, yaw[0], xz[0])
    assert np.abs(H.wrap(y2 - yaw)).max() < 1e-9
    assert np.abs(xz2 - xz).max() < 1e-9


def test_rotate_xz_matches_rotation_y():
    rng = np.random.default_rng(8)
    psi = rng.uniform(-4, 4, 50)
    v = rng.normal(size=(50, 3))
    v[:, 1] = 0
    full = np.einsum("fij,fj->fi", rotation_y(psi), v)
    assert np.allclose(H.rotate_xz(psi, v[:, [0, 2]]), full[:, [0, 2]])


@pytest.mark.parametrize("method", H.YAW_METHODS)
def test_rest_angles(method):
    rng = np.random.default_rng(9)
    th, ph = rng.uniform(-1.2, 1.2, 100), rng.uniform(-2, 2, 100)
    G = rotation_y(rng.uniform(-3, 3, 100)) @ rotation_x(th) @ rotation_z(ph)
    yaw, rest = H.split_yaw(G, method)
    if method == "yxz":
        assert np.allclose(H.rest_angles(rest, method), np.column_stack([th, ph]))
    elif method == "yzx":
        _, rest2 = H.split_yaw(rotation_y(rng.uniform(-3, 3, 100)) @ rotation_z(ph / 2) @ rotation_x(th), method)
        w = H.WashedMotion(mocap.sample_motion("walk").select(slice(0, 100)), 0.0, (0.0, 0.0), np.zeros(99),
                           np.zeros((99, 2)), np.zeros(100), rest2, method)
        assert np.allclose(w.rest_angles, np.column_stack([th, ph / 2]))
    else:
        a = H.rest_angles(rest, method)
        w = np.column_stack([a[:, 0], np.zeros(100), a[:, 1]])
        assert np.allclose(R.matrix_from_rotation_vector(w), rest)


def test_splice_continues_heading_and_position():
    skel, walk = _sample("walk")
    _, jog = _sample("jog")
    for method in H.YAW_METHODS:
        sp = H.splice(walk, jog, method)
        Fa = walk.num_frames
        assert sp.num_frames == Fa + jog.num_frames
        assert np.array_equal(sp.frame_numbers, np.arange(1, sp.num_frames + 1))
        w, wa, wb = H.wash(sp, method), H.wash(walk, method), H.wash(jog, method)
        # deltas: a's, then b's first step at the join, then b's
        assert np.abs(w.delta_yaw[:Fa - 1] - wa.delta_yaw).max() < 1e-12
        assert np.abs(w.delta_yaw[Fa - 1] - wb.delta_yaw[0]) < 1e-12
        assert np.abs(w.delta_yaw[Fa:] - wb.delta_yaw).max() < 1e-12
        assert np.abs(w.delta_xz[Fa - 1] - wb.delta_xz[0]).max() < 1e-9
        assert np.abs(w.delta_xz[Fa:] - wb.delta_xz).max() < 1e-9
        # the first clip is untouched; the second is its rigidly moved self
        fk = mocap.forward_kinematics(skel, sp)
        fka = mocap.forward_kinematics(skel, walk)
        assert np.abs(fk.positions[:Fa] - fka.positions).max() < 1e-12
        fkb = mocap.forward_kinematics(skel, jog)
        yb = H.wash(sp.select(slice(Fa, None)), method)
        moved = _rigid(fkb.positions, wb.start_xz, yb.start_yaw - wb.start_yaw, yb.start_xz)
        assert np.abs(fk.positions[Fa:] - moved).max() < TOL
        # the root step across the join is as long as b's first step (no jump, no standstill)
        r = fk["root"][:, [0, 2]]
        assert np.isclose(np.linalg.norm(r[Fa] - r[Fa - 1]), np.linalg.norm(wb.delta_xz[0]))
        assert np.linalg.norm(r[Fa] - r[Fa - 1]) < 2 * np.abs(np.diff(r[Fa - 5:Fa], axis=0)).max() + 1


def test_splice_and_reanimate_refuse_bad_input():
    skel, walk = _sample("walk")
    jog = mocap.sample_motion("jog")
    slow = mocap.Motion(skel, jog.channels, fps=60)
    with pytest.raises(ValueError, match="frame rates"):
        H.splice(walk, slow)
    with pytest.raises(ValueError, match="at least two frames"):
        H.splice(walk, jog.select([0]))
    with pytest.raises(TypeError, match="WashedMotion"):
        H.reanimate(walk)
    with pytest.raises(TypeError, match="Motion"):
        H.wash(np.eye(3))
    with pytest.raises(ValueError, match="method"):
        H.wash(walk, "quaternion")
    w = H.wash(walk)
    with pytest.raises(ValueError, match="start_xz"):
        H.reanimate(w, start_xz=(1.0, 2.0, 3.0))
    with pytest.raises(ValueError, match="keep their shapes"):
        w.with_deltas(np.zeros(3))


def test_washed_motion_holds_what_it_says():
    skel, walk = _sample("walk")
    w = H.wash(walk)
    F = walk.num_frames
    assert w.delta_yaw.shape == (F - 1,) and w.delta_xz.shape == (F - 1, 2)
    assert w.height.shape == (F,) and w.rest.shape == (F, 3, 3) and w.rest_angles.shape == (F, 2)
    assert "root" not in w.channels and set(w.channels) == set(walk.channels) - {"root"}
    assert w.motion is walk and w.skeleton is skel and w.fps == walk.fps
    pos, G = H.root_transform(walk)
    assert np.isclose(w.start_yaw, H.yaw_of(G[0])) and np.allclose(w.start_xz, pos[0, [0, 2]])
    assert np.allclose(w.height, pos[:, 1])
    assert np.allclose(H.wrap(w.heading() - H.yaw_of(G)), 0, atol=1e-12)
    assert np.allclose(w.turn_rate, w.delta_yaw * 120)
    # the sample walk turns left by about 117 degrees
    assert 110 < np.rad2deg(w.heading()[-1] - w.heading()[0]) < 125
    assert "WashedMotion(601 frames" in repr(w)
    fields = {f.name for f in dataclasses.fields(w)}
    assert fields == {"motion", "method", "start_yaw", "start_xz", "delta_yaw", "delta_xz", "height", "rest"}
    with pytest.raises(ValueError, match=r"delta_xz must have shape \(600, 2\)"):
        H.WashedMotion(walk, 0.0, (0, 0), w.delta_yaw, w.delta_xz[1:], w.height, w.rest)
    with pytest.raises(TypeError, match="washed Motion"):
        H.WashedMotion(None, 0.0, (0, 0), w.delta_yaw, w.delta_xz, w.height, w.rest)


def test_wash_report_and_overview(request):
    import matplotlib.pyplot as plt

    from kinlab import plotting as kp

    _, walk = _sample("walk")
    rep = H.wash_report(walk)
    assert rep.frames == 601 and rep.round_trip_error < TOL and rep.rigid_error < TOL
    assert 110 < np.rad2deg(rep.total_turn) < 125 and np.rad2deg(rep.max_ry_vs_yaw) > 30
    assert "round trip, FK error" in str(rep) and "< 1e-09" in str(rep)
    _, flip = _load(request, next(c for c in CLIPS if c[2] == "87_backflip.amc"))
    rep = H.wash_report(flip, lambda m: H.wash(m, "swing-twist"), start_yaw=0.3, start_xz=(5.0, 5.0))
    assert rep.round_trip_error < TOL and rep.rigid_error < TOL and np.rad2deg(rep.max_turn_step) > 45
    fig, rep = kp.wash_overview(walk)
    ax = fig.axes[0]
    assert len(ax.lines) >= 4 and ax.yaxis_inverted() and ax.get_xlabel() == "x [m]"
    heading_line = fig.axes[1].lines[0]
    assert np.allclose(heading_line.get_ydata(), np.rad2deg(rep.washed.heading()))
    plt.close(fig)
