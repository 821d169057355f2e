"""Evaluation functions and washing out yaw (notebooks 10 and 11).

* The Kovar-Gleicher point-cloud distance matrix between two 1000-frame clips (every
  window of 10 frames of one against every window of the other, 31 joints, so 310
  points per cloud): goal at most 1 s. The baseline is the plain loop a student writes
  first, ``point_cloud_distance`` (the closed form) called once per pair; it takes
  minutes for the full matrix, so it is timed on a 40 x 40 block of pairs and scaled by
  (991 x 991) / (40 x 40), as the case name says. ``tests/test_metrics.py`` checks that
  the matrix equals that loop.
* wash + reanimate of a whole clip, for information.

The clips are two 1000-frame windows of ``../shared/mocap/more/143_35.amc`` (frames
1-1000 and 280-1279 of a 1279-frame dance); without it, the sample walk and jog tiled
to 1000 frames each (the note says which).
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from _harness import Bench

SHARED = Path(os.environ.get("KINLAB_SHARED", Path(__file__).resolve().parents[1].parent / "shared"))
CLIP_ASF = SHARED / "mocap" / "more" / "143.asf"
CLIP_AMC = SHARED / "mocap" / "more" / "143_35.amc"
WINDOW = 10
BLOCK = 40


def _clips():
    from kinlab import mocap

    if CLIP_ASF.is_file() and CLIP_AMC.is_file():
        skel = mocap.read_asf(CLIP_ASF)
        m = mocap.read_amc(CLIP_AMC, skel)
        return "143_35", m.select(slice(0, 1000)), m.select(slice(m.num_frames - 1000, None)), m
    print(f"note: {CLIP_AMC} not found; the metrics benchmarks use the sample walk and jog tiled to 1000 frames")
    walk, jog = mocap.sample_motion("walk"), mocap.sample_motion("jog")
    tile = lambda m: m.select(np.arange(1000) % m.num_frames)   # noqa: E731
    return "sample walk/jog tiled", tile(walk), tile(jog), walk


def per_pair_loop(ca, cb):
    """The baseline: one closed-form alignment per pair of windows, in a Python loop."""
    from kinlab.metrics import point_cloud_distance

    out = np.empty((len(ca), len(cb)))
    for i in range(len(ca)):
        for j in range(len(cb)):
            out[i, j] = point_cloud_distance(ca[i], cb[j])
    return out


def cases():
    from kinlab import heading as H
    from kinlab import metrics as M
    from kinlab import mocap

    name, a, b, whole = _clips()
    fa, fb = mocap.forward_kinematics(a.skeleton, a), mocap.forward_kinematics(b.skeleton, b)
    ca, cb = M.window_point_clouds(fa, WINDOW), M.window_point_clouds(fb, WINDOW)
    n = len(ca)
    scale = (n * len(cb)) / (BLOCK * BLOCK)
    return [
        Bench(f"point-cloud distance matrix, {name}: 1000 x 1000 frames, window {WINDOW} ({n} x {len(cb)} pairs)",
              lambda: M.distance_matrix(fa, fb, "point_cloud", window=WINDOW, progress=False), ("max_ms", 1000),
              baseline=lambda: per_pair_loop(ca[:BLOCK], cb[:BLOCK]),
              baseline_name=f"per-pair loop, timed on {BLOCK} x {BLOCK} pairs and scaled x{scale:.0f}",
              baseline_scale=scale, unit="ms", repeat=5),
        Bench(f"joint-angle distance matrix, {name}: 1000 x 1000 frames, window {WINDOW}",
              lambda: M.distance_matrix(a, b, "joint_angles", window=WINDOW, progress=False), ("max_ms", 1000),
              unit="ms", repeat=5),
        Bench(f"wash + reanimate, {whole.num_frames} frames (for information)",
              lambda: H.reanimate(H.wash(whole)), ("max_ms", 100), unit="ms", repeat=9),
    ]
