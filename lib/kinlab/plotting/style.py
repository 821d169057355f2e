"""Style, colours and figure helpers shared by every figure."""

from __future__ import annotations

import matplotlib as mpl

__all__ = ["COLORS", "AXIS_COLORS", "METHOD_COLORS", "use_style", "subplots", "widget_figure", "animation_html"]

#: Okabe-Ito colours (distinguishable with colour-blindness and on a projector).
COLORS = {
    "blue": "#0072B2",
    "orange": "#E69F00",
    "green": "#009E73",
    "vermillion": "#D55E00",
    "purple": "#CC79A7",
    "sky": "#56B4E9",
    "yellow": "#F0E442",
    "black": "#000000",
    "grey": "#7f7f7f",
}

#: x, y, z axes of a frame: red-ish, green, blue (the usual RGB = XYZ).
AXIS_COLORS = (COLORS["vermillion"], COLORS["green"], COLORS["blue"])

#: One colour per interpolation method, the same in every notebook.
METHOD_COLORS = {
    "slerp": COLORS["blue"],
    "nlerp": COLORS["orange"],
    "lerp": COLORS["vermillion"],
    "euler": COLORS["purple"],
    "axis-angle": COLORS["green"],
    "polar": COLORS["sky"],
    "squad": COLORS["blue"],
    "piecewise": COLORS["orange"],
}

_RC = {
    "figure.figsize": (8.0, 4.5),
    "figure.dpi": 100,
    "savefig.dpi": 100,
    "font.size": 13,
    "axes.titlesize": 15,
    "axes.labelsize": 14,
    "xtick.labelsize": 12,
    "ytick.labelsize": 12,
    "legend.fontsize": 12,
    "legend.framealpha": 0.9,
    "lines.linewidth": 2.2,
    "lines.markersize": 7,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "figure.constrained_layout.use": True,
    "axes.prop_cycle": mpl.cycler(color=[COLORS[c] for c in
                                         ("blue", "orange", "green", "vermillion", "purple", "sky", "black")]),
}


def use_style():
    """Apply the workbook style: large fonts and thick lines that read on a projector."""
    mpl.rcParams.update(_RC)


def subplots(nrows=1, ncols=1, size=None, **kwargs):
    """``plt.subplots`` in the workbook style; ``size=(w, h)`` in inches.

    Use it for static figures in notebooks (shown by the inline backend at the end
    of the cell).
    """
    import matplotlib.pyplot as plt

    use_style()
    return plt.subplots(nrows, ncols, figsize=size, **kwargs)


def widget_figure(size=(7.0, 4.5), dpi=100):
    """A figure outside pyplot, drawn with Agg, for widgets (never shown inline twice)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    use_style()
    fig = Figure(figsize=size, dpi=dpi, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def animation_html(anim, frame_format="png", default_mode="once", embed_limit_mb=40.0):
    """A matplotlib animation as self-contained HTML (show it with ``IPython.display.HTML``).

    Frames are embedded at the figure's own dpi (not ``savefig.dpi``); ``frame_format="jpeg"``
    keeps long animations (mocap clips) small. ``default_mode`` is ``"once"``, ``"loop"``
    or ``"reflect"``.
    """
    with mpl.rc_context({"animation.frame_format": frame_format, "savefig.dpi": "figure",
                         "animation.embed_limit": embed_limit_mb}):
        return anim.to_jshtml(default_mode=default_mode)
