"""Washing out yaw (notebook 10): root paths on the floor with heading arrows, headings over
time, and the one-call overview of a clip (:func:`wash_overview`).

Seen from above, as in :func:`kinlab.plotting.plot_top_view`: x to the right and z *down*
the page (the z axis inverted), so the view is not a mirror image.
"""

from __future__ import annotations

import numpy as np

from .style import COLORS

__all__ = ["plot_floor_path", "plot_headings", "wash_overview"]


def plot_floor_path(ax, xz, yaw=None, label=None, color=None, every=None, scale=1.0, units="ASF units",
                    title=None, arrow=None, lw=2.2, ls="-"):
    """The root's path on the floor, seen from above, with the heading as arrows.

    Parameters
    ----------
    ax : matplotlib axes
    xz : array_like (F, 2) or (F, 3)
        Floor positions ``(x, z)`` (or world positions, y ignored).
    yaw : array_like (F,), optional
        Headings (radians): an arrow along ``(sin yaw, cos yaw)`` every ``every`` frames.
    every : int, optional
        Arrow spacing in frames (default about 8 arrows).
    scale : float
        Multiplies the positions (e.g. metres per unit).
    arrow : float, optional
        Arrow length in plotted units (default 4 % of the path's extent).

    Returns
    -------
    matplotlib.lines.Line2D
    """
    P = np.asarray(xz, dtype=float)
    if P.shape[-1] == 3:
        P = P[:, [0, 2]]
    P = P * scale
    (ln,) = ax.plot(P[:, 0], P[:, 1], ls, color=color, lw=lw, label=label)
    c = ln.get_color()
    ax.plot(P[:1, 0], P[:1, 1], "o", color=c, ms=8)
    if yaw is not None:
        yaw = np.asarray(yaw, dtype=float)
        n = len(P)
        every = every or max(1, n // 8)
        k = np.arange(0, n, every)
        size = arrow or 0.06 * max(np.ptp(P[:, 0]), np.ptp(P[:, 1]), 1e-9)
        ax.quiver(P[k, 0], P[k, 1], np.sin(yaw[k]) * size, np.cos(yaw[k]) * size, color=c, angles="xy",
                  scale_units="xy", scale=1.0, width=0.006, headwidth=4, headlength=5, zorder=3)
    ax.set_aspect("equal", adjustable="datalim")
    if not ax.yaxis_inverted():
        ax.invert_yaxis()
    ax.set_xlabel(f"x [{units}]")
    ax.set_ylabel(f"z [{units}]")
    if title:
        ax.set_title(title)
    return ln


def plot_headings(ax, t, series, title="Heading", ylabel="angle [deg]"):
    """Angles over time: ``series`` maps a label to radians ``(F,)``, drawn in degrees."""
    lines = []
    for label, a in series.items():
        (ln,) = ax.plot(t, np.rad2deg(a), label=label)
        lines.append(ln)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(loc="best")
    return lines


def wash_overview(motion, wash_fn=None, reanimate_fn=None, start_yaw=None, start_xz=(0.0, 0.0), scale=None,
                  units="m", size=(13.0, 4.8)):
    """Wash a clip, play it back from its own and from a new start, and draw it: one call.

    Left: the root path seen from above, original and re-animated from the new start
    (default: a quarter turn left, at the origin), with heading arrows. Right: the
    heading and the raw AMC ``RY`` over time, which are not the same thing.

    Parameters
    ----------
    motion : Motion
    wash_fn, reanimate_fn : callable, optional
        The wash and the root re-animation to use (the student's own in notebook 10), as
        for :func:`kinlab.heading.wash_report`.
    start_yaw, start_xz
        As for :func:`kinlab.heading.wash_report` (``start_xz`` in raw file units).
    scale : float, optional
        Metres per file unit (default :data:`kinlab.mocap.CMU_METRES_PER_UNIT`).

    Returns
    -------
    fig : matplotlib Figure
    report : kinlab.heading.WashReport
        ``print(report)`` gives the numbers (turn, raw RY vs yaw, round-trip errors).
    """
    import matplotlib.pyplot as plt

    from .. import heading as H
    from ..mocap import CMU_METRES_PER_UNIT
    from .style import use_style

    use_style()
    scale = CMU_METRES_PER_UNIT if scale is None else scale
    rep = H.wash_report(motion, wash_fn, reanimate_fn, start_yaw, start_xz)
    pos, _ = H.root_transform(motion)
    pos2, _ = rep.moved_root
    heading = rep.washed.heading()
    fig, (a, b) = plt.subplots(1, 2, figsize=size)
    plot_floor_path(a, pos, heading, label="original", color=COLORS["blue"], scale=scale, units=units)
    plot_floor_path(a, pos2, rep.washed.heading(rep.start_yaw), label="re-animated from a new start",
                    color=COLORS["orange"], scale=scale, units=units, ls="--")
    a.legend(loc="best")
    a.set_title("Root path from above (dots: start, arrows: heading)")
    plot_headings(b, motion.times, {"heading": heading, "raw AMC RY": rep.raw_ry}, title="Heading is not the raw RY")
    return fig, rep
