"""Washing out yaw (notebook 10): root paths on the floor with heading arrows, headings over
time, the raw AMC angles against the heading, steps in the world and in the heading frame,
headings through flips, the re-animation seen from above and animated, and the one-call
overview of a clip (:func:`wash_overview`).

Seen from above, as in :func:`kinlab.plotting.plot_top_view`: x to the right and z *down*
the page (the z axis inverted), so the view is not a mirror image. Headings are angles
about +y from +z towards +x; an arrow along ``(sin psi, cos psi)`` points where the body faces.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.animation import FuncAnimation

from .. import heading as H
from ..mocap import CMU_METRES_PER_UNIT
from .skeleton import draw_skeleton, draw_trajectory, setup_skeleton_axes
from .style import COLORS, legend_outside, use_style

__all__ = ["plot_floor_path", "plot_headings", "plot_ry_fold", "plot_step_frames", "plot_heading_sweeps",
           "plot_reanimation_top_view", "animate_two_clips", "wash_overview"]


def plot_floor_path(ax, xz, yaw=None, label=None, color=None, every=None, scale=1.0, units="ASF units",
                    title=None, arrow=None, lw=2.2, ls="-", start_size=12):
    """The root's path on the floor, seen from above, with the heading as arrows.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The 2-D axes; its aspect is made equal and its y axis (z) inverted.
    xz : array_like, shape (F, 2) or (F, 3)
        Floor positions ``(x, z)`` (or world positions, y ignored).
    yaw : array_like, shape (F,), optional
        Headings (radians): an arrow along ``(sin yaw, cos yaw)`` every ``every`` frames.
    label : str, optional
        Legend label of the path.
    color : color, optional
        Colour of the path, its start dot and its arrows (default: the colour cycle).
    every : int, optional
        Arrow spacing in frames (default about 8 arrows).
    scale : float
        Multiplies the positions (e.g. metres per unit).
    units : str
        Units of the plotted positions, for the axis labels ``"x [units]"``.
    title : str, optional
        Title of the axes.
    arrow : float, optional
        Arrow length in plotted units (default 6 % of the path's extent).
    lw : float
        Line width of the path.
    ls : str
        Line style (format string) of the path.
    start_size : float
        Size of the dot at the start (smaller for paths drawn over a shared start).

    Returns
    -------
    matplotlib.lines.Line2D
        The path.
    """
    P = np.asarray(xz, dtype=float)
    if P.shape[-1] == 3:
        P = P[:, [0, 2]]
    P = P * scale
    (ln,) = ax.plot(P[:, 0], P[:, 1], ls, color=color, lw=lw, label=label)
    c = ln.get_color()
    ax.plot(P[:1, 0], P[:1, 1], "o", color=c, ms=start_size, mec="white", mew=2.0, zorder=4)   # the start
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


def plot_headings(ax, t, series, title="Heading", ylabel="angle [deg]", legend="best", styles=None):
    """Angles over time: ``series`` maps a label to radians ``(F,)``, drawn in degrees.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes to draw into.
    t : array_like, shape (F,)
        Times [s].
    series : dict of str to array_like, shape (F,)
        Angles in radians, by legend label.
    title : str
        Title of the axes.
    ylabel : str
        Label of the y axis.
    legend : str
        ``"best"`` (or another ``loc`` of :meth:`matplotlib.axes.Axes.legend`), or
        ``"right"`` / ``"below"`` for a legend outside the axes.
    styles : dict of str to dict, optional
        Extra line properties per series label.

    Returns
    -------
    list of matplotlib.lines.Line2D
        One line per series, in the order of ``series``.
    """
    lines = []
    for label, a in series.items():
        (ln,) = ax.plot(t, np.rad2deg(a), label=label, **(styles or {}).get(label, {}))
        lines.append(ln)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    if legend in ("right", "below"):
        legend_outside(ax, legend)
    else:
        ax.legend(loc=legend)
    return lines


def plot_ry_fold(axes, t, heading, rx, ry, rz):
    """The raw AMC root angles against the heading of a turning clip (two panels).

    Top: the heading, the raw ``RY`` and ``180 deg - heading``: ``RY`` follows the heading
    until the heading passes 90 deg, then folds back along ``180 - heading``. Bottom:
    ``RX`` and ``RZ``, which swing from near 0 to near 180 deg at the fold (the same
    rotation, the other Euler solution). A dotted line marks where ``RY`` peaks.

    Parameters
    ----------
    axes : sequence of 2 matplotlib.axes.Axes
        The top and the bottom panel.
    t : array_like, shape (F,)
        Times [s].
    heading : array_like, shape (F,)
        Unwrapped heading [deg].
    rx, ry, rz : array_like, shape (F,)
        The AMC root channels [deg].

    Returns
    -------
    float
        The time [s] where ``RY`` peaks.
    """
    top, bottom = axes
    heading, ry = np.asarray(heading, dtype=float), np.asarray(ry, dtype=float)
    k = int(np.argmax(ry))
    top.plot(t, heading, color=COLORS["blue"], lw=4.0, alpha=0.8, label=r"heading $\psi$")
    top.plot(t, ry, "--", color=COLORS["vermillion"], lw=2.2, label=r"raw AMC $RY$")
    top.plot(t, 180.0 - heading, ":", color=COLORS["grey"], lw=1.8, label=r"$180° - \psi$")
    top.set(ylabel="angle [deg]", title=r"A turn past 90°: $RY$ folds back, $RX$ and $RZ$ swing to 180°")
    bottom.plot(t, rx, color=COLORS["green"], label=r"raw AMC $RX$")
    bottom.plot(t, rz, color=COLORS["purple"], label=r"raw AMC $RZ$", ls="--")
    bottom.set(xlabel="time [s]", ylabel="angle [deg]")
    for ax in axes:
        ax.axvline(t[k], color=COLORS["black"], lw=1.2, ls=":")
        legend_outside(ax, "right")
    top.annotate(f"RY peaks at {ry[k]:.0f}°", (t[k], ry[k]), xytext=(-150, -10), textcoords="offset points",
                 arrowprops=dict(arrowstyle="->", color=COLORS["black"]), fontsize=12)
    return float(t[k])


def plot_step_frames(axes, t, world, local, units="m/s",
                     titles=("World frame: turns with the path", "Heading frame: the gait itself")):
    """Root velocity on the floor in the world frame (left) and in the heading frame (right).

    Parameters
    ----------
    axes : sequence of 2 matplotlib.axes.Axes
        The left (world) and the right (heading frame) panel.
    t : array_like, shape (F-1,)
        Times [s] of the steps.
    world : array_like, shape (F-1, 2)
        World ``(x, z)`` velocity.
    local : array_like, shape (F-1, 2)
        The same steps in the previous frame's heading frame ``(left, forward)``.
    units : str
        Units of the velocities, for the y label ``"root velocity [units]"``.
    titles : tuple of 2 str
        Titles of the two panels.
    """
    a, b = axes
    world, local = np.asarray(world), np.asarray(local)
    a.plot(t, world[:, 0], label="x", color=COLORS["blue"])
    a.plot(t, world[:, 1], label="z", color=COLORS["orange"])
    a.set(xlabel="time [s]", ylabel=f"root velocity [{units}]", title=titles[0])
    b.plot(t, local[:, 0], label="sideways (left +)", color=COLORS["green"])
    b.plot(t, local[:, 1], label="forward", color=COLORS["vermillion"])
    b.set(xlabel="time [s]", title=titles[1])
    for ax in axes:
        ax.axhline(0.0, color=COLORS["grey"], lw=1)
        legend_outside(ax, "below", ncol=2)


def plot_heading_sweeps(ax, x, series, singular=(), xlabel="angle [deg]", title=None, true=None):
    """Headings extracted along a sweep (a somersault, a cartwheel), one line per method.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes to draw into.
    x : array_like, shape (N,)
        The sweep parameter [deg].
    series : dict of str to array_like, shape (N,)
        Headings [rad], wrapped, by legend label; drawn in degrees, with breaks where
        they jump by more than 90 deg. Line styles and colours repeat after three series.
    singular : sequence of float
        Sweep values where a decomposition is singular (vertical lines).
    xlabel : str
        Label of the x axis.
    title : str, optional
        Title of the axes.
    true : float, optional
        The true heading [deg] of the motion (a thin horizontal line).
    """
    styles = ["-", "--", ":"]
    colors = [COLORS["blue"], COLORS["orange"], COLORS["green"]]
    for i, (label, a) in enumerate(series.items()):
        y = np.rad2deg(np.asarray(a, dtype=float))
        y = np.where(np.abs(np.diff(y, prepend=y[0])) > 90, np.nan, y)      # no vertical lines at wraps
        ax.plot(x, y, styles[i % 3], color=colors[i % 3], lw=2.6, label=label)
    for v in singular:
        ax.axvline(v, color=COLORS["grey"], lw=1)
    if true is not None:
        ax.axhline(true, color=COLORS["black"], lw=1, alpha=0.6, label=f"true heading {true:g}°")
    ax.set(xlabel=xlabel, ylabel="extracted heading [deg]", ylim=(-185, 185), yticks=range(-180, 181, 90))
    if title:
        ax.set_title(title)


def plot_reanimation_top_view(ax, paths, scale=1.0, units="m", every=60):
    """Root paths seen from above, each with its start dot and heading arrows.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes to draw into (see :func:`plot_floor_path`).
    paths : list of tuple of (str, array_like, array_like, dict)
        ``(label, xz, heading, style)``: ``xz`` of shape (F, 2) or (F, 3), ``heading`` of
        shape (F,) [rad]. Drawn in order; ``style`` goes to :func:`plot_floor_path`
        (``color``, ``ls``, ...). Later start dots are drawn smaller, so that starts at one
        place stay visible as rings.
    scale : float
        Metres per file unit.
    units : str
        Units of the plotted positions, for the axis labels.
    every : int
        Arrow spacing in frames.
    """
    P = [np.asarray(xz, dtype=float)[:, [0, -1]] * scale for _, xz, _, _ in paths]
    size = 0.05 * max(max(np.ptp(np.concatenate(P)[:, 0]), np.ptp(np.concatenate(P)[:, 1])), 1e-9)
    sizes = []
    for p, (label, xz, yaw, style) in zip(P, paths):
        shared = [sz for q, sz in zip(P, sizes) if np.linalg.norm(q[0] - p[0]) < size / 2]
        sizes.append(min(shared) - 5 if shared else 14)          # a ring inside the dot it shares
        style = dict(dict(start_size=sizes[-1]), **style)
        plot_floor_path(ax, xz, yaw, label=label, scale=scale, units=units, every=every, arrow=size, **style)
    ax.plot([], [], "o", color=COLORS["grey"], ms=12, mec="white", mew=2.0, label="start")
    legend_outside(ax, "right")


def animate_two_clips(fk_a, fk_b, frames, labels=("before", "after"), scale=1.0, units="m", size=(6.4, 5.2),
                      dpi=100, title=None, view=(28, -50)):
    """Two clips playing at once in one 3-D scene: the original as a grey ghost, the other in colour.

    Parameters
    ----------
    fk_a, fk_b : kinlab.mocap.FKResult
        The two clips (same number of frames), e.g. the original and its re-animation.
    frames : sequence of int
        Frame ordinals to show (evenly spaced: the first step sets the frame interval).
    labels : tuple of 2 str
        Names of the two clips in the legend.
    scale : float
        Metres per file unit.
    units : str
        Units of the plotted positions, for the axis labels.
    size : tuple of 2 float
        Figure size ``(w, h)`` in inches.
    dpi : int
        Figure resolution.
    title : str, optional
        Title of the axes.
    view : tuple of 2 float
        Camera ``(elev, azim)`` in degrees, as for
        :func:`kinlab.plotting.setup_skeleton_axes`.

    Returns
    -------
    matplotlib.animation.FuncAnimation
        Its figure is closed (show it with :func:`kinlab.plotting.animation_png`).
    """
    use_style()
    frames = list(frames)
    A, B = fk_a.positions * scale, fk_b.positions * scale
    fig = plt.figure(figsize=size, dpi=dpi)
    ax = fig.add_subplot(projection="3d")
    both = np.concatenate([A[frames], B[frames]])
    setup_skeleton_axes(ax, both, margin=0.02, units=units, title=title, view=view)
    # a flat box: the floor extent across, only the body's height up (equal scale on all axes)
    lo, hi = both.reshape(-1, 3).min(axis=0), both.reshape(-1, 3).max(axis=0)
    side = max(hi[0] - lo[0], hi[2] - lo[2]) * 1.04
    top = hi[1] * 1.05
    mid = (lo + hi) / 2
    ax.set_xlim(mid[2] - side / 2, mid[2] + side / 2)        # matplotlib x = world z
    ax.set_ylim(mid[0] - side / 2, mid[0] + side / 2)        # matplotlib y = world x
    ax.set_zlim(0.0, top)
    ax.set_box_aspect((side, side, top), zoom=0.95)
    grey = {k: COLORS["grey"] for k in ("left", "right", "centre")}
    ghost = draw_skeleton(ax, fk_a, frames[0], scale=scale, lw=2.4, joints=False, colors=grey, alpha=0.8)
    live = draw_skeleton(ax, fk_b, frames[0], scale=scale, lw=2.8, joints=False)
    for P, c, lab in ((A, COLORS["grey"], labels[0]), (B, COLORS["orange"], labels[1])):
        draw_trajectory(ax, P[frames, 0], color=c, lw=2.0, label=f"{lab}: root path", head=False)
        ax.plot(*P[frames[0], 0][[2, 0, 1]], "o", color=c, ms=11, mec="white", mew=1.5)
    ax.plot([], [], "o", color=COLORS["grey"], ms=11, mec="white", mew=1.5, label="starts")
    ax.legend(loc="upper left", fontsize=11)
    clock = ax.text2D(0.98, 0.97, "", transform=ax.transAxes, ha="right", va="top", fontsize=13)

    def step(i):
        """Pose both skeletons and the clock for the ``i``-th shown frame.

        Parameters
        ----------
        i : int
            Index into ``frames``.

        Returns
        -------
        list
            Empty (the animation does not blit).
        """
        k = frames[i]
        ghost.update(A[k])
        live.update(B[k])
        clock.set_text(f"t = {k / fk_a.fps:.2f} s")
        return []

    step_s = (frames[1] - frames[0]) / fk_a.fps if len(frames) > 1 else 0.1
    anim = FuncAnimation(fig, step, frames=len(frames), interval=1000.0 * step_s)
    plt.close(fig)
    return anim


def wash_overview(motion, wash_fn=None, reanimate_fn=None, start_yaw=None, start_xz=(0.0, 0.0), scale=None,
                  units="m", size=(13.0, 4.8)):
    """Wash a clip, play it back from its own and from a new start, and draw it: one call.

    Left: the root path seen from above, original and re-animated from the new start
    (default: a quarter turn left, at the origin), with heading arrows. Right: the
    heading and the raw AMC ``RY`` over time, which are not the same thing.

    Parameters
    ----------
    motion : kinlab.mocap.Motion
        The clip.
    wash_fn, reanimate_fn : callable, optional
        The wash and the root re-animation to use (the student's own in notebook 10), as
        for :func:`kinlab.heading.wash_report`.
    start_yaw : float, optional
        New heading [rad] of the first frame, as for :func:`kinlab.heading.wash_report`
        (default: a quarter turn left of the original).
    start_xz : array_like, shape (2,)
        New floor position of the first frame, in raw file units.
    scale : float, optional
        Metres per file unit (default :data:`kinlab.mocap.CMU_METRES_PER_UNIT`).
    units : str
        Units of the plotted positions, for the axis labels.
    size : tuple of 2 float
        Figure size ``(w, h)`` in inches.

    Returns
    -------
    fig : matplotlib.figure.Figure
        The two-panel pyplot figure.
    report : kinlab.heading.WashReport
        ``print(report)`` gives the numbers (turn, raw RY vs yaw, round-trip errors).
    """
    use_style()
    scale = CMU_METRES_PER_UNIT if scale is None else scale
    rep = H.wash_report(motion, wash_fn, reanimate_fn, start_yaw, start_xz)
    pos, _ = H.root_transform(motion)
    pos2, _ = rep.moved_root
    heading = rep.heading
    fig, (a, b) = plt.subplots(1, 2, figsize=size)
    plot_floor_path(a, pos, heading, label="original", color=COLORS["blue"], scale=scale, units=units)
    plot_floor_path(a, pos2, rep.moved_heading, label="re-animated from a new start",
                    color=COLORS["orange"], scale=scale, units=units, ls="--")
    a.legend(loc="best")
    a.set_title("Root path from above (dots: start, arrows: heading)")
    plot_headings(b, motion.times, {r"heading $\psi$": heading, r"raw AMC $RY$": rep.raw_ry},
                  title=r"Heading and the raw $RY$", ylabel="angle [deg]",
                  styles={r"raw AMC $RY$": dict(ls="--")})
    return fig, rep
