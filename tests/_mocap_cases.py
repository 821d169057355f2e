"""Shared helpers for the mocap tests: the real CMU clips and independent oracles.

The clips live in ``../shared/mocap`` (never in the repository); ``clip_paths`` resolves
them through the ``mocap_dir`` / ``mocap_more_dir`` fixtures of ``conftest.py``.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]

#: (folder fixture, asf, amc, number of frames, first frame number, line ends)
CLIPS = [
    ("mocap_dir", "07.asf", "07_05.amc", 517, 1, "LF"),
    ("mocap_dir", "09.asf", "09_06.amc", 141, 1, "LF"),
    ("mocap_dir", "14.asf", "14_24_f099-120.amc", 22, 99, "CRLF"),
    ("mocap_more_dir", "11.asf", "11_01.amc", 597, 1, "CRLF"),
    ("mocap_more_dir", "143.asf", "143_35.amc", 1279, 1, "CRLF"),
    ("mocap_more_dir", "87.asf", "87_backflip.amc", 247, 1, "LF"),
]
CLIP_IDS = [c[2].split(".")[0] for c in CLIPS]

#: The clips with reference joint positions (``*.ref.json``).
REFERENCED = [c for c in CLIPS if c[0] == "mocap_dir"]


def clip_paths(request, clip):
    folder = request.getfixturevalue(clip[0])
    return folder / clip[1], folder / clip[2]


def bench_mocap():
    """The benchmark module (its baselines double as independent oracles here)."""
    path = REPO / "benchmarks" / "bench_mocap.py"
    sys.path.insert(0, str(path.parent))
    try:
        spec = importlib.util.spec_from_file_location("bench_mocap", path)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
    finally:
        sys.path.remove(str(path.parent))
    return mod
