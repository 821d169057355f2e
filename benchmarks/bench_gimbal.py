"""Gimbal explorer latency: one slider move = update callback + Agg draw (+ PNG for the widget).

The goal (<= 30 ms) is for ``explorer.set(...)`` without a displayed widget: the callback
that moves the rings, the axles, the labels and the airplane in place, plus the Agg 3-D
draw. With the widget displayed the figure is also PNG-encoded for the ``ipywidgets.Image``;
that figure is reported beside it (goal 60 ms, for context).
"""

from __future__ import annotations

import itertools

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402

from _harness import Bench  # noqa: E402
from kinlab.widgets import GimbalExplorer  # noqa: E402


def _driver(explorer, values):
    it = itertools.cycle(values)

    def run():
        explorer.set(beta=next(it))
    return run


def cases():
    betas = list(np.linspace(-89.0, 89.0, 37))   # sweeps through the lock highlight too
    plain = GimbalExplorer(seq="xyz", angles=(30.0, 0.0, 20.0))
    shown = GimbalExplorer(seq="xyz", angles=(30.0, 0.0, 20.0))
    shown.widget()   # from now on every update also encodes the PNG for the Image widget
    return [
        Bench("gimbal explorer set (update + Agg draw)", _driver(plain, betas), ("max_ms", 30),
              repeat=25, unit="ms"),
        Bench("gimbal explorer set (update + Agg draw + PNG)", _driver(shown, betas), ("max_ms", 60),
              repeat=25, unit="ms"),
    ]
