"""Figures of the conventions card (notebook 00): a frame turned about z, seen so that the
turn shows.

A turn about z moves x and y in the x-y plane and leaves z where it is, so from a
generic 3-D camera ``z'`` hides behind ``z`` and the angle is hard to read. The figure
therefore shows the 3-D view (right-handedness) beside the view down the z axis (the
angle, labelled). Angles in degrees at this edge, as in the widgets.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from .. import transforms as _T
from .spatial import draw_frame, setup_3d
from .style import AXIS_COLORS, COLORS, use_style

__all__ = ["draw_angle_arc_3d", "turned_frame_figure"]


def draw_angle_arc_3d(ax, angle, radius=0.45, label=None, color=COLORS["black"], fontsize=14):
    """An arc in the x-y plane from the x axis to the angle ``angle`` (radians) about +z.

    The arc has an arrow head at its end (its last segment drawn thicker) and ``label``
    beside its middle, at 1.35 times the radius.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        The 3-D axes to draw into.
    angle : float
        The angle (rad), counter-clockwise seen from +z.
    radius : float
        Radius of the arc.
    label : str, optional
        Text beside the arc's middle.
    color : color
        Colour of the arc and the label.
    fontsize : float
        Font size of the label.

    Returns
    -------
    mpl_toolkits.mplot3d.art3d.Line3D
        The arc (without the arrow head).
    """
    a = np.linspace(0.0, angle, 40)
    (line,) = ax.plot(radius * np.cos(a), radius * np.sin(a), np.zeros_like(a), color=color, lw=2.0)
    tip, before = a[-1], a[-4]
    ax.plot([radius * np.cos(before), radius * np.cos(tip)], [radius * np.sin(before), radius * np.sin(tip)],
            [0, 0], color=color, lw=3.5)
    if label:
        m = angle / 2
        ax.text(1.35 * radius * np.cos(m), 1.35 * radius * np.sin(m), 0.0, label, color=color, fontsize=fontsize,
                ha="center", va="center")
    return line


def turned_frame_figure(angle_deg=30.0, size=(12.0, 5.4)):
    """The world axes and a frame turned by ``angle_deg`` about z: in 3-D and seen down z.

    Left: a 3-D view with the turn marked by an arc in the x-y plane. Right: the same
    seen from the tip of z (z and z' point at the viewer, drawn as a dot in a circle),
    where the angle between x and x' and between y and y' is plain and labelled.

    Parameters
    ----------
    angle_deg : float
        The turn about z, in **degrees**.
    size : tuple of 2 float
        Figure size ``(w, h)`` in inches.

    Returns
    -------
    fig : matplotlib.figure.Figure
        The pyplot figure.
    axes : tuple of (mpl_toolkits.mplot3d.axes3d.Axes3D, matplotlib.axes.Axes)
        ``(ax3d, ax_top)``: the 3-D view and the view down z.
    R : ndarray, shape (3, 3)
        The rotation drawn (``transforms.rotation_z``), so that a cell can print what
        the figure shows.
    """
    a = np.deg2rad(angle_deg)
    R = _T.rotation_z(a)
    use_style()
    fig = plt.figure(figsize=size)
    ax3 = fig.add_subplot(1, 2, 1, projection="3d")
    setup_3d(ax3, lim=1.0, title=rf"3-D: world axes and the frame turned ${angle_deg:g}°$ about z",
             view=(30, -28), zoom=0.9)
    draw_frame(ax3, np.eye(3), length=1.0)
    draw_frame(ax3, R, length=0.75, labels=("x'", "y'", "z'"), alpha=0.6, linestyle="--")
    draw_angle_arc_3d(ax3, a, radius=0.6, label=f"{angle_deg:g}°")

    ax = fig.add_subplot(1, 2, 2)
    ax.set_aspect("equal")
    ax.set(xlim=(-0.45, 1.35), ylim=(-0.45, 1.35), xticks=[], yticks=[],
           title=f"seen down the z axis: x → x′ and y → y′ by {angle_deg:g}°")
    ax.grid(False)
    for k, (name, v) in enumerate((("x", np.eye(3)[0]), ("y", np.eye(3)[1]))):
        c = AXIS_COLORS[k]
        ax.annotate("", xy=v[:2], xytext=(0, 0), arrowprops=dict(arrowstyle="-|>", color=c, lw=3))
        ax.text(*(1.12 * v[:2]), name, color=c, fontsize=15, ha="center", va="center")
        w = R @ v
        ax.annotate("", xy=0.8 * w[:2], xytext=(0, 0),
                    arrowprops=dict(arrowstyle="-|>", color=c, lw=2.2, ls="--", alpha=0.7))
        ax.text(*(0.93 * w[:2]), name + "′", color=c, fontsize=15, ha="center", va="center")
        base = np.pi / 2 * k
        arc = np.linspace(base, base + a, 30)
        ax.plot(0.45 * np.cos(arc), 0.45 * np.sin(arc), color=COLORS["black"], lw=1.8)
        mid = base + a / 2
        ax.text(0.58 * np.cos(mid), 0.58 * np.sin(mid), f"{angle_deg:g}°", fontsize=13, ha="center", va="center")
    ax.plot([0], [0], "o", ms=16, mfc="white", mec=AXIS_COLORS[2], mew=2.5)
    ax.plot([0], [0], "o", ms=5, color=AXIS_COLORS[2])
    ax.text(-0.08, -0.12, "z = z′ (towards you)", color=AXIS_COLORS[2], fontsize=13, ha="left", va="top")
    for side in ("left", "bottom"):
        ax.spines[side].set_visible(False)
    return fig, (ax3, ax), R
