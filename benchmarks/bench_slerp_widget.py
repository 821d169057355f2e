"""The slerp explorer's redraw: one slider move = callback + Agg draw (the 30 ms goal), and the
same with the PNG that the notebook's ipywidgets.Image receives.

Baseline, for context: the same update followed by a full figure draw (what an explorer
that re-renders every artist would pay); the explorer redraws only the moving artists over
a saved background.
"""

from __future__ import annotations

import itertools

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402

from _harness import Bench  # noqa: E402
from kinlab.widgets import SlerpExplorer  # noqa: E402


def _driver(explorer):
    ts = itertools.cycle(np.linspace(0.05, 0.95, 19))
    angles = itertools.cycle([150.0, 200.0, 300.0, 250.0])

    def move():
        explorer.set(t=float(next(ts)), angle2=float(next(angles)))

    return move


def cases():
    agg = SlerpExplorer()                 # no widget view: set() = update + Agg draw
    png = SlerpExplorer()
    png.widget()                          # with the view: set() = update + draw + PNG into the Image
    full = SlerpExplorer()
    full.draw()                           # saves the background once, like the others
    full_ts = itertools.cycle(np.linspace(0.05, 0.95, 19))

    def full_redraw():
        full.update(**dict(full.values(), t=float(next(full_ts))))
        full.figure.canvas.draw()

    return [
        Bench("slerp widget update (set: callback + Agg draw)", _driver(agg), ("max_ms", 30),
              baseline=full_redraw, baseline_name="same update + full figure draw", repeat=31),
        Bench("slerp widget update incl. PNG for ipywidgets.Image", _driver(png), ("max_ms", 50),
              baseline=full_redraw, baseline_name="same update + full figure draw", repeat=31),
    ]
