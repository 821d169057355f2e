"""Skeletons in 3-D: stick figures, the floor, joint trajectories, animations.

Motion-capture data is **y up**; matplotlib's 3-D axes draw their *z* axis vertically.
Every function here therefore plots a world point ``(x, y, z)`` at matplotlib's
``(z, x, y)`` (:func:`to_plot`): a rotation (a cyclic permutation of the axes), not a
mirror image, so left stays left. The axis labels name the world axes.

Inputs are the joint positions of :func:`kinlab.mocap.forward_kinematics`: either the
:class:`~kinlab.mocap.FKResult` itself with a frame index, or a ``(J, 3)`` array in its
joint order. ``scale`` multiplies positions (e.g. ``CMU_METRES_PER_UNIT`` for metres).
"""

from __future__ import annotations

from typing import Optional, Sequence

import numpy as np

from .spatial import draw_path, setup_3d
from .style import COLORS

__all__ = [
    "PLOT_AXES",
    "SIDE_COLORS",
    "to_plot",
    "SkeletonArtist",
    "draw_skeleton",
    "FloorArtist",
    "draw_floor_grid",
    "setup_skeleton_axes",
    "draw_trajectory",
    "draw_filmstrip",
    "animate_skeleton",
    "plot_joint_heights",
    "plot_top_view",
]

#: matplotlib's (x, y, z) take the world's (z, x, y): y, the world's up, is drawn vertically.
PLOT_AXES = (2, 0, 1)
#: Colours of the left and right limbs and of the centre line.
SIDE_COLORS = {"left": COLORS["blue"], "right": COLORS["vermillion"], "centre": COLORS["black"]}


def to_plot(P):
    """World points ``(..., 3)`` (y up) in matplotlib's 3-D axes order ``(z, x, y)``."""
    return np.asarray(P, dtype=float)[..., list(PLOT_AXES)]


def _frame_positions(pose, frame, scale):
    if hasattr(pose, "frame") and hasattr(pose, "parents"):
        P = pose.frame(frame)
    else:
        P = np.asarray(pose, dtype=float)
    return P * scale


def _tree(pose, skeleton):
    """(parents, sides) for an FKResult or for a skeleton (joint order ``bone_names``)."""
    skel = getattr(pose, "skeleton", None) or skeleton
    if skel is None:
        raise ValueError("pass an FKResult, or a (J, 3) array together with skeleton=")
    names = skel.bone_names
    idx = {n: j for j, n in enumerate(names)}
    parents = [-1 if n == "root" else idx[skel.parent(n)] for n in names]
    sides = [skel.side(n) for n in names]
    return names, parents, sides


class SkeletonArtist:
    """A stick figure: one segment from each joint's parent to the joint.

    ``update(positions)`` moves it (``positions (J, 3)`` world, y up); left limbs blue,
    right limbs vermillion, the spine black. ``segments (J - 1, 2, 3)`` holds the current
    segments in matplotlib's axes order (see :func:`to_plot`).
    """

    def __init__(self, ax, names, parents, sides, positions, lw=3.0, joints=True, alpha=1.0,
                 colors=None, head=True, axlim_clip=False):
        from mpl_toolkits.mplot3d.art3d import Line3DCollection

        self.ax = ax
        self.names = tuple(names)
        self.parents = np.asarray(parents)
        self._child = np.flatnonzero(self.parents >= 0)
        self._parent = self.parents[self._child]
        cols = colors or SIDE_COLORS
        seg_colors = [cols[sides[j]] for j in self._child]
        self.segments = self._segments(positions)
        self.bones = Line3DCollection(self.segments, colors=seg_colors, linewidths=lw,
                                      alpha=alpha, capstyle="round", axlim_clip=axlim_clip)
        ax.add_collection3d(self.bones)
        self.joints = None
        Q = to_plot(positions)
        if joints:
            (self.joints,) = ax.plot(Q[:, 0], Q[:, 1], Q[:, 2], "o", color=COLORS["grey"], ms=2.5,
                                     alpha=alpha, axlim_clip=axlim_clip)
        self.head = None
        if head and "head" in self.names:
            h = Q[self.names.index("head")]
            (self.head,) = ax.plot([h[0]], [h[1]], [h[2]], "o", color=COLORS["black"], ms=9, alpha=alpha,
                                   axlim_clip=axlim_clip)

    def _segments(self, positions):
        Q = to_plot(positions)
        return np.stack([Q[self._parent], Q[self._child]], axis=1)

    def update(self, positions):
        P = np.asarray(positions, dtype=float)
        self.segments = self._segments(P)
        self.bones.set_segments(self.segments)
        Q = to_plot(P)
        if self.joints is not None:
            self.joints.set_data_3d(Q[:, 0], Q[:, 1], Q[:, 2])
        if self.head is not None:
            h = Q[self.names.index("head")]
            self.head.set_data_3d([h[0]], [h[1]], [h[2]])
        return self


def draw_skeleton(ax, pose, frame=0, skeleton=None, scale=1.0, **kwargs):
    """Draw one frame of a clip as a stick figure; returns a :class:`SkeletonArtist`.

    Parameters
    ----------
    ax : 3-D axes
    pose : FKResult or array (J, 3)
        Joint positions (an array needs ``skeleton`` for the tree).
    frame : int
        Frame ordinal when ``pose`` is an FKResult.
    skeleton : Skeleton, optional
    scale : float
        Multiplies the positions (``CMU_METRES_PER_UNIT`` for metres).
    """
    names, parents, sides = _tree(pose, skeleton)
    return SkeletonArtist(ax, names, parents, sides, _frame_positions(pose, frame, scale), **kwargs)


class FloorArtist:
    """Grid lines on the floor ``y = 0`` over a square; ``update(centre)`` moves the square.

    The lines stay at multiples of ``spacing`` in the world, so a window that follows a
    walking character shows the floor passing under it. ``segments`` holds the current
    lines in matplotlib's axes order.
    """

    def __init__(self, ax, centre=(0.0, 0.0), half=1.0, spacing=0.25, color=COLORS["grey"], lw=0.8, alpha=0.5):
        from mpl_toolkits.mplot3d.art3d import Line3DCollection

        self.half = float(half)
        self.spacing = float(spacing)
        self.segments = self._segments(centre)
        self.lines = Line3DCollection(self.segments, colors=color, linewidths=lw, alpha=alpha)
        ax.add_collection3d(self.lines)

    def _segments(self, centre):
        cx, cz = float(centre[0]), float(centre[1])
        h, s = self.half, self.spacing
        xs = np.arange(np.ceil((cx - h) / s), np.floor((cx + h) / s) + 1) * s
        zs = np.arange(np.ceil((cz - h) / s), np.floor((cz + h) / s) + 1) * s
        segs = [[(x, 0.0, cz - h), (x, 0.0, cz + h)] for x in xs]
        segs += [[(cx - h, 0.0, z), (cx + h, 0.0, z)] for z in zs]
        return to_plot(np.array(segs)) if segs else np.zeros((0, 2, 3))

    def update(self, centre):
        self.segments = self._segments(centre)
        self.lines.set_segments(self.segments)
        return self


def draw_floor_grid(ax, centre=(0.0, 0.0), half=1.0, spacing=0.25, **kwargs):
    """A grid on the floor ``y = 0`` around ``centre = (x, z)``; returns a :class:`FloorArtist`."""
    return FloorArtist(ax, centre, half, spacing, **kwargs)


def setup_skeleton_axes(ax, points, margin=0.1, floor=True, spacing=None, units="ASF units", title=None,
                        view=(15, -60), ticks=True):
    """Equal y-up axes around ``points`` with the floor ``y = 0`` in view, and a floor grid.

    Parameters
    ----------
    ax : 3-D axes
    points : array_like (..., 3)
        World points the view must contain (a clip's ``fk.positions``, one frame, ...).
    margin : float
        Extra room, as a fraction of the largest extent.
    floor : bool
        Draw the floor grid (returned as a :class:`FloorArtist`; ``None`` otherwise).
    spacing : float, optional
        Grid spacing (default: about a tenth of the view).
    units : str
        For the axis labels.
    view : (elev, azim)
        Camera angles in matplotlib's frame (azimuth about the vertical, world y).

    Returns
    -------
    FloorArtist or None
    """
    P = np.asarray(points, dtype=float).reshape(-1, 3)
    lo = P.min(axis=0)
    hi = P.max(axis=0)
    lo[1] = min(lo[1], 0.0)
    size = float(np.max(hi - lo)) * (1 + 2 * margin)
    mid = (lo + hi) / 2
    half = size / 2
    ylo = min(lo[1], 0.0) - 0.02 * size
    box = np.array([[mid[0] - half, mid[0] + half], [ylo, ylo + size], [mid[2] - half, mid[2] + half]])
    setup_3d(ax, lim=box[list(PLOT_AXES)], labels=(f"z [{units}]", f"x [{units}]", f"y, up [{units}]"),
             title=title, view=view, ticks=ticks, zoom=0.88)   # zoom: room for the vertical axis' labels
    if ticks:
        from matplotlib.ticker import MaxNLocator

        for axis in (ax.xaxis, ax.yaxis, ax.zaxis):  # a few round numbers: 3-D tick labels crowd
            axis.set_major_locator(MaxNLocator(4))
    if not floor:
        return None
    if spacing is None:
        spacing = float(10 ** np.floor(np.log10(size / 4)))
        spacing *= 2.0 if size / spacing > 16 else 1.0
    return draw_floor_grid(ax, (mid[0], mid[2]), half, spacing)


def draw_trajectory(ax, points, scale=1.0, **kwargs):
    """The path ``(F, 3)`` of a joint (world, y up); see :func:`kinlab.plotting.draw_path`."""
    return draw_path(ax, to_plot(np.asarray(points, dtype=float) * scale), **kwargs)


def draw_filmstrip(ax, fk, frames, scale=1.0, fade=0.25, lw=2.0, **kwargs):
    """Several frames of a clip in one view, earlier ones fainter; returns the artists."""
    frames = list(frames)
    out = []
    for i, k in enumerate(frames):
        a = fade + (1 - fade) * (i + 1) / len(frames)
        out.append(draw_skeleton(ax, fk, k, scale=scale, alpha=a, lw=lw, joints=False, **kwargs))
    return out


def animate_skeleton(fk, frames=None, scale=1.0, size=(5.0, 5.0), dpi=72, title=None, units="ASF units",
                     trails: Sequence[str] = (), follow: Optional[float] = None, view=(15, -60)):
    """A matplotlib animation of a clip (``anim.to_jshtml()`` for a notebook page).

    Parameters
    ----------
    fk : FKResult
    frames : sequence of int, optional
        Frame ordinals to show (default every 4th frame).
    scale, units, view, title
        As for :func:`setup_skeleton_axes`.
    trails : names of joints
        Draw each one's path up to the current frame.
    follow : float, optional
        Half-width of a window that follows the root (default: the whole clip in view).

    Returns
    -------
    matplotlib.animation.FuncAnimation
        Its figure is closed, so it is not also shown as a still image.
    """
    import matplotlib.pyplot as plt
    from matplotlib.animation import FuncAnimation

    from .style import use_style

    use_style()
    frames = list(range(0, fk.num_frames, 4)) if frames is None else list(frames)
    P = fk.positions * scale
    fig = plt.figure(figsize=size, dpi=dpi)
    ax = fig.add_subplot(projection="3d")

    def window(r):
        return np.array([[r[0] - follow, 0.0, r[2] - follow], [r[0] + follow, 2 * follow, r[2] + follow]])

    if follow is None:
        floor = setup_skeleton_axes(ax, P[frames], units=units, title=title, view=view)
    else:
        floor = setup_skeleton_axes(ax, window(P[frames[0], 0]), margin=0.0, units=units, title=title, view=view)
    art = draw_skeleton(ax, fk, frames[0], scale=scale)
    paths = [draw_trajectory(ax, P[frames[:1], fk.index(n)], label=n, lw=1.5) for n in trails]
    label = ax.text2D(0.02, 0.95, "", transform=ax.transAxes)

    def step(i):
        k = frames[i]
        art.update(P[k])
        for n, path in zip(trails, paths):
            path.update(P[frames[:i + 1], fk.index(n)][:, list(PLOT_AXES)])
        if follow is not None:
            r = P[k, 0]
            Q = to_plot(window(r))
            ax.set_xlim(Q[0, 0], Q[1, 0])
            ax.set_ylim(Q[0, 1], Q[1, 1])
            floor.update((r[0], r[2]))
        label.set_text(f"frame {fk.frame_numbers[k]}  t = {k / fk.fps:.2f} s")
        return []

    anim = FuncAnimation(fig, step, frames=len(frames), interval=1000.0 * (frames[1] - frames[0] if len(frames) > 1
                                                                          else 1) / fk.fps)
    plt.close(fig)
    return anim


def plot_joint_heights(ax, fk, joints, scale=1.0, units="ASF units", title="Joint heights"):
    """Height (world y) of some joints over time, one line each; returns the lines."""
    t = (np.arange(fk.num_frames)) / fk.fps
    lines = []
    for n in joints:
        side = fk.skeleton.side(n)
        ls = "-" if side != "right" else "--"
        (ln,) = ax.plot(t, fk[n][:, 1] * scale, ls, label=n, color=SIDE_COLORS[side] if side != "centre" else None)
        lines.append(ln)
    ax.axhline(0.0, color=COLORS["grey"], lw=1)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(f"height y [{units}]")
    ax.set_title(title)
    ax.legend(loc="upper right", ncol=2)
    return lines


def plot_top_view(ax, fk, joints, scale=1.0, units="ASF units", title="Seen from above", every=None):
    """Paths of some joints on the floor plane (x to the right, z up the page, seen from above).

    Seen from above with y towards the viewer, x points right and z *down* the page; the
    z axis is inverted so that the view is not a mirror image. ``every`` marks every
    n-th frame with a dot.
    """
    lines = []
    for n in joints:
        P = fk[n] * scale
        side = fk.skeleton.side(n)
        (ln,) = ax.plot(P[:, 0], P[:, 2], label=n, color=SIDE_COLORS[side] if side != "centre" else COLORS["black"],
                        lw=1.5 if n != "root" else 2.5)
        if every:
            ax.plot(P[::every, 0], P[::every, 2], ".", color=ln.get_color(), ms=4)
        lines.append(ln)
    r = fk["root"] * scale
    ax.plot([r[0, 0]], [r[0, 2]], "o", color=COLORS["green"], ms=8, label="start")
    ax.set_aspect("equal")
    if not ax.yaxis_inverted():
        ax.invert_yaxis()
    ax.set_xlabel(f"x [{units}]")
    ax.set_ylabel(f"z [{units}]")
    ax.set_title(title)
    ax.legend(loc="best")
    return lines
