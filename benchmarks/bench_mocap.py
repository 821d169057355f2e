"""Motion capture: clip-wide FK and AMC parsing against plain per-frame / per-line code,
and the latency of the mocap widgets.

The baselines are the code a student would write first (and what public readers such as
CalciferZh/AMCParser do): FK frame by frame and bone by bone with 3x3 NumPy products,
and an AMC reader that splits and converts line by line. ``tests/test_mocap_fk.py`` checks
that both baselines compute exactly what kinlab computes, so the ratios compare equal work.

The FK and parsing cases read ``../shared/mocap/more/143_35.amc`` (1279 frames, a dance);
when it is missing they are skipped with a note.
"""

from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np

from _harness import Bench

SHARED = Path(os.environ.get("KINLAB_SHARED", Path(__file__).resolve().parents[1].parent / "shared"))
CLIP_ASF = SHARED / "mocap" / "more" / "143.asf"
CLIP_AMC = SHARED / "mocap" / "more" / "143_35.amc"


# -- baselines ------------------------------------------------------------------------
def euler2mat(ai, aj, ak):
    """R_z(ak) R_y(aj) R_x(ai) for radians, built entry by entry (transforms3d's 'sxyz')."""
    si, sj, sk = math.sin(ai), math.sin(aj), math.sin(ak)
    ci, cj, ck = math.cos(ai), math.cos(aj), math.cos(ak)
    cc, cs = ci * ck, ci * sk
    sc, ss = si * ck, si * sk
    M = np.eye(3)
    M[0, 0] = cj * ck
    M[0, 1] = sj * sc - cs
    M[0, 2] = sj * cc + ss
    M[1, 0] = cj * sk
    M[1, 1] = sj * ss + cc
    M[1, 2] = sj * cs - sc
    M[2, 0] = -sj
    M[2, 1] = cj * si
    M[2, 2] = cj * ci
    return M


class _Joint:
    """One bone as a per-frame FK loop keeps it (AMCParser's ``Joint``)."""

    def __init__(self, bone):
        self.name = bone.name
        self.direction = np.reshape(bone.direction, (3, 1))
        self.length = bone.length
        self.C = euler2mat(*np.deg2rad(bone.axis))
        self.Cinv = np.linalg.inv(self.C)
        self.axes = ["xyz".index(d[1]) for d in bone.dof]  # where each AMC value goes
        self.children = []
        self.parent = None
        self.matrix = None
        self.coordinate = None

    def set_motion(self, values):
        if self.name == "root":
            self.coordinate = np.reshape(np.array(values["root"][:3]), (3, 1))
            rotation = np.deg2rad(values["root"][3:])
            self.matrix = self.C.dot(euler2mat(*rotation)).dot(self.Cinv)
        else:
            rotation = np.zeros(3)
            for k, axis in enumerate(self.axes):
                rotation[axis] = values[self.name][k]
            rotation = np.deg2rad(rotation)
            self.matrix = self.parent.matrix.dot(self.C).dot(euler2mat(*rotation)).dot(self.Cinv)
            self.coordinate = self.parent.coordinate + self.length * self.matrix.dot(self.direction)
        for child in self.children:
            child.set_motion(values)


def plain_fk(skeleton, motion):
    """FK frame by frame, bone by bone, with 3x3 NumPy products (AMCParser's ``set_motion``).

    Returns ``{name: (F, 3)}`` END points (root: its position), like ``forward_kinematics``.
    Handles CMU skeletons (root order TX TY TZ RX RY RZ, dofs in rx ry rz order, axis XYZ).
    """
    joints = {n: _Joint(skeleton.bones[n]) for n in skeleton.bone_names}
    for n in skeleton.bone_names[1:]:
        joints[n].parent = joints[skeleton.parent(n)]
        joints[skeleton.parent(n)].children.append(joints[n])
    F = motion.num_frames
    channels = {n: a.tolist() for n, a in motion.channels.items()}
    out = {n: np.empty((F, 3)) for n in joints}
    for k in range(F):
        joints["root"].set_motion({n: v[k] for n, v in channels.items()})
        for n, j in joints.items():
            out[n][k] = j.coordinate[:, 0]
    return out


def plain_read_amc(path):
    """Line-by-line AMC reader: ``(frame_numbers, {bone: (F, n) array})``."""
    frames = []
    data = {}
    with open(path) as f:
        for line in f:
            toks = line.split()
            if not toks or toks[0].startswith("#") or toks[0].startswith(":"):
                continue
            if len(toks) == 1 and toks[0].isdigit():
                frames.append(int(toks[0]))
                continue
            data.setdefault(toks[0], []).append([float(x) for x in toks[1:]])
    return np.array(frames), {k: np.array(v) for k, v in data.items()}


# -- cases ----------------------------------------------------------------------------
def _clip_cases():
    from kinlab.mocap import forward_kinematics, read_amc, read_asf

    if not (CLIP_ASF.is_file() and CLIP_AMC.is_file()):
        print(f"note: {CLIP_AMC} not found; the FK and AMC parsing benchmarks are skipped")
        return []
    skel = read_asf(CLIP_ASF)
    motion = read_amc(CLIP_AMC, skel)
    F = motion.num_frames
    return [
        Bench(f"FK of 143_35 ({F} frames, 31 joints)", lambda: forward_kinematics(skel, motion), ("speedup", 100),
              baseline=lambda: plain_fk(skel, motion), baseline_name="per-frame Python FK loop",
              unit="ms", repeat=7),
        Bench("FK of 143_35, per frame", lambda: forward_kinematics(skel, motion), ("speedup", 100),
              baseline=lambda: plain_fk(skel, motion), baseline_name="per-frame Python FK loop",
              per=F, unit="us", repeat=5),
        Bench("read_amc 143_35 (1.0 MB)", lambda: read_amc(CLIP_AMC, skel), ("speedup", 1.5),
              baseline=lambda: plain_read_amc(CLIP_AMC), baseline_name="line-by-line reader",
              unit="ms", repeat=9),
    ]


def _widget_cases():
    from kinlab.mocap import sample_motion
    from kinlab.widgets import MocapPlayer, TwoLinkIKExplorer

    player = MocapPlayer(sample_motion("walk"))
    F = player.num_frames
    frames = iter(np.resize(np.arange(0, F, 7), 10_000).tolist())
    ik = TwoLinkIKExplorer()
    xs = iter(np.resize(np.linspace(-3.2, 3.2, 37), 10_000).tolist())

    def player_step():
        player.set(frame=next(frames))
        return player.last_update_ms

    def ik_step():
        ik.set(x=next(xs), y=1.0)
        return ik.last_update_ms

    return [
        Bench("MocapPlayer frame change (update + Agg draw)", player_step, ("max_ms", 30), unit="ms", repeat=15),
        Bench("TwoLinkIKExplorer target move (update + Agg draw)", ik_step, ("max_ms", 30), unit="ms", repeat=15),
    ]


def cases():
    return _clip_cases() + _widget_cases()
