"""The arm widget of notebook 01: one slider move, callback plus Agg draw (goal 30 ms).

``explorer.set(...)`` is what dragging a slider runs when the explorer is not shown
(the knob callback, then the Agg draw: the blitted redraw of the moving artists).
The second figure is the path of a displayed widget: the same callback and Agg draw,
then the PNG encoding that is sent to the browser (``ipywidgets.Image.value``).
The baseline is the approach the issue rules out: clear the axes and re-plot
the arm for every slider move.
"""

from __future__ import annotations

import itertools

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402

from _harness import Bench  # noqa: E402
from kinlab import arm  # noqa: E402
from kinlab.plotting import draw_arm, setup_2d, widget_figure  # noqa: E402
from kinlab.widgets import ArmExplorer  # noqa: E402


def _knob_cycle():
    rng = np.random.default_rng(0)
    vals = [dict(Tx=float(tx), Ty=float(ty), u=float(u), v=float(v))
            for tx, ty, u, v in zip(rng.uniform(-1.5, 1.5, 64), rng.uniform(-1.5, 1.5, 64),
                                    rng.uniform(-180, 180, 64), rng.uniform(-180, 180, 64))]
    return itertools.cycle(vals)


def _replot_baseline():
    fig = widget_figure(size=(7.4, 6.2))
    ax = fig.add_subplot()
    knobs = _knob_cycle()
    lim = arm.UPPER_LENGTH + arm.FOREARM_LENGTH + ArmExplorer.T_RANGE + 0.4

    def run():
        k = next(knobs)
        ax.clear()
        setup_2d(ax, (-lim, lim), (-lim, lim), title="The arm: A's elbow r stays on B's q")
        draw_arm(ax, [k["Tx"], k["Ty"]], np.deg2rad(k["u"]), np.deg2rad(k["v"]), frames=True)
        ax.legend(loc="lower right", fontsize=10)
        fig.canvas.draw()

    return run


def cases():
    ex = ArmExplorer()
    knobs = _knob_cycle()
    ex_png = ArmExplorer()
    ex_png.widget()             # as when displayed: each move now also encodes the PNG for the browser
    knobs_png = _knob_cycle()

    def update():
        ex.set(**next(knobs))

    def update_png():
        ex_png.set(**next(knobs_png))

    return [
        Bench("arm widget update (callback + Agg draw)", update, ("max_ms", 30),
              baseline=_replot_baseline(), baseline_name="clear and re-plot", repeat=31),
        Bench("arm widget update incl. PNG encoding", update_png, ("max_ms", 30),
              baseline=_replot_baseline(), baseline_name="clear and re-plot (no PNG)", repeat=31),
    ]
