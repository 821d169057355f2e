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

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.animation import FuncAnimation
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.lines import Line2D
from matplotlib.ticker import MultipleLocator
from mpl_toolkits.mplot3d.art3d import Line3DCollection

from .blit import freeze_layout
from .spatial import draw_path, setup_3d
from .style import ANIMATION_DPI, COLORS, legend_outside, use_style

__all__ = [
    "PLOT_AXES",
    "SIDE_COLORS",
    "to_plot",
    "SkeletonArtist",
    "draw_skeleton",
    "FloorArtist",
    "draw_floor_grid",
    "setup_skeleton_axes",
    "nice_step",
    "mark_points",
    "skeleton_legend",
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
    """World points ``(..., 3)`` (y up) in matplotlib's 3-D axes order ``(z, x, y)``.

    Parameters
    ----------
    P : array_like, shape (..., 3)
        Points in world coordinates ``(x, y, z)``, y up.

    Returns
    -------
    ndarray, shape (..., 3)
        The same points as ``(z, x, y)`` (a cyclic permutation, :data:`PLOT_AXES`), so that
        world y is matplotlib's vertical z axis.
    """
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

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        Axes to draw into.
    names : sequence of str
        Joint names, in the order of the rows of ``positions``.
    parents : sequence of int
        Index of each joint's parent in ``names``, -1 for the root (which gets no segment).
    sides : sequence of str
        Side of each joint, a key of ``colors`` (``"left"``, ``"right"`` or ``"centre"``);
        the segment ending at the joint takes its colour.
    positions : array_like, shape (J, 3)
        Joint positions in world coordinates (y up).
    lw : float, default: 3.0
        Width of the bones.
    joints : bool, default: True
        Draw a small grey dot on every joint.
    alpha : float, default: 1.0
        Opacity of the bones, joints and head.
    colors : dict, optional
        ``side -> colour``; :data:`SIDE_COLORS` when None.
    head : bool, default: True
        Draw a large black dot on the joint named ``"head"`` (if there is one).
    axlim_clip : bool, default: False
        Hide what lies outside the axes' limits (matplotlib's ``axlim_clip``; for a view
        that follows the character).

    Attributes
    ----------
    segments : ndarray, shape (J - 1, 2, 3)
        The current ``(parent, joint)`` segments, in matplotlib's axes order.
    bones : mpl_toolkits.mplot3d.art3d.Line3DCollection
        The drawn segments.
    joints : mpl_toolkits.mplot3d.art3d.Line3D or None
        The joint dots.
    head : mpl_toolkits.mplot3d.art3d.Line3D or None
        The head dot.
    """

    def __init__(self, ax, names, parents, sides, positions, lw=3.0, joints=True, alpha=1.0,
                 colors=None, head=True, axlim_clip=False):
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
        """Move the stick figure to new joint positions.

        Parameters
        ----------
        positions : array_like, shape (J, 3)
            Joint positions in world coordinates (y up), in the order of ``names``.

        Returns
        -------
        SkeletonArtist
            ``self``, for chaining.
        """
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

    def artists(self):
        """Every matplotlib artist :meth:`update` moves (to blit them).

        Returns
        -------
        list of matplotlib.artist.Artist
            The bones (a 3-D line collection), then the joint and head dots that were drawn.
        """
        return [a for a in (self.bones, self.joints, self.head) if a is not None]


def draw_skeleton(ax, pose, frame=0, skeleton=None, scale=1.0, **kwargs):
    """Draw one frame of a clip as a stick figure; returns a :class:`SkeletonArtist`.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        Axes to draw into.
    pose : FKResult or array_like, shape (J, 3)
        Joint positions, world y up (an array needs ``skeleton`` for the tree).
    frame : int, default: 0
        Frame ordinal when ``pose`` is an FKResult (ignored for an array).
    skeleton : Skeleton, optional
        Gives the tree (parents, sides) of an array ``pose``, whose rows are in
        ``skeleton.bone_names`` order; an FKResult's own skeleton is used otherwise.
    scale : float, default: 1.0
        Multiplies the positions (``CMU_METRES_PER_UNIT`` for metres).
    **kwargs
        Passed to :class:`SkeletonArtist` (``lw``, ``joints``, ``alpha``, ``colors``, ``head``,
        ``axlim_clip``).

    Returns
    -------
    SkeletonArtist
        The stick figure; ``update(positions)`` moves it.

    Raises
    ------
    ValueError
        If ``pose`` is an array and no ``skeleton`` is given.
    """
    names, parents, sides = _tree(pose, skeleton)
    return SkeletonArtist(ax, names, parents, sides, _frame_positions(pose, frame, scale), **kwargs)


class FloorArtist:
    """Grid lines on the floor ``y = 0`` over a rectangle; ``update(centre)`` moves it.

    The lines stay at multiples of ``spacing`` in the world, so a window that follows a
    walking character shows the floor passing under it. ``half`` is the half-width of
    the rectangle, one number (a square) or ``(half_x, half_z)``. ``segments`` holds the
    current lines in matplotlib's axes order.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        Axes to draw into.
    centre : tuple of float, default: (0.0, 0.0)
        World ``(x, z)`` of the centre of the rectangle.
    half : float or tuple of float, default: 1.0
        Half-width of the rectangle, one number or ``(half_x, half_z)``.
    spacing : float, default: 0.25
        Distance between grid lines (lines at the multiples of it inside the rectangle).
    color : colour, default: grey
        Line colour.
    lw : float, default: 0.8
        Line width.
    alpha : float, default: 0.5
        Line opacity.

    Attributes
    ----------
    segments : ndarray, shape (N, 2, 3)
        The current grid lines, in matplotlib's axes order.
    lines : mpl_toolkits.mplot3d.art3d.Line3DCollection
        The drawn lines.
    """

    def __init__(self, ax, centre=(0.0, 0.0), half=1.0, spacing=0.25, color=COLORS["grey"], lw=0.8, alpha=0.5):
        hx, hz = np.broadcast_to(np.asarray(half, dtype=float), (2,))
        self.half = (float(hx), float(hz))
        self.spacing = float(spacing)
        self.segments = self._segments(centre)
        self.lines = Line3DCollection(self.segments, colors=color, linewidths=lw, alpha=alpha)
        ax.add_collection3d(self.lines)

    def _segments(self, centre):
        cx, cz = float(centre[0]), float(centre[1])
        (hx, hz), s = self.half, self.spacing
        xs = np.arange(np.ceil((cx - hx) / s), np.floor((cx + hx) / s) + 1) * s
        zs = np.arange(np.ceil((cz - hz) / s), np.floor((cz + hz) / s) + 1) * s
        segs = [[(x, 0.0, cz - hz), (x, 0.0, cz + hz)] for x in xs]
        segs += [[(cx - hx, 0.0, z), (cx + hx, 0.0, z)] for z in zs]
        return to_plot(np.array(segs)) if segs else np.zeros((0, 2, 3))

    def update(self, centre):
        """Centre the rectangle on a new point; the lines stay on the world's grid.

        Parameters
        ----------
        centre : tuple of float
            World ``(x, z)`` of the new centre.

        Returns
        -------
        FloorArtist
            ``self``, for chaining.
        """
        self.segments = self._segments(centre)
        self.lines.set_segments(self.segments)
        return self

    def artists(self):
        """Every matplotlib artist :meth:`update` moves (to blit them).

        Returns
        -------
        list of matplotlib.artist.Artist
            The grid lines (one 3-D line collection).
        """
        return [self.lines]


def draw_floor_grid(ax, centre=(0.0, 0.0), half=1.0, spacing=0.25, **kwargs):
    """A grid on the floor ``y = 0`` around ``centre = (x, z)``; returns a :class:`FloorArtist`.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        Axes to draw into.
    centre : tuple of float, default: (0.0, 0.0)
        World ``(x, z)`` of the centre of the grid.
    half : float or tuple of float, default: 1.0
        Half-width of the grid, one number or ``(half_x, half_z)``.
    spacing : float, default: 0.25
        Distance between grid lines.
    **kwargs
        Passed to :class:`FloorArtist` (``color``, ``lw``, ``alpha``).

    Returns
    -------
    FloorArtist
        The grid; ``update(centre)`` moves it.
    """
    return FloorArtist(ax, centre, half, spacing, **kwargs)


def nice_step(x):
    """The largest 1-2-5 number (..., 0.1, 0.2, 0.5, 1, 2, ...) not above ``x > 0``.

    Parameters
    ----------
    x : float
        A positive number.

    Returns
    -------
    float
        ``m * 10**e`` with ``m`` in (1, 2, 5), the largest not above ``x`` (up to a relative
        tolerance of 1e-9).
    """
    e = 10.0 ** np.floor(np.log10(x))
    return float(max(m * e for m in (1, 2, 5) if m * e <= x * (1 + 1e-9)))


def setup_skeleton_axes(ax, points, margin=0.1, floor=True, spacing=None, units="ASF units", title=None,
                        view=(15, -60), ticks=True, tight=True, min_depth=0.3, zoom=0.9):
    """Equal-scale y-up axes around ``points``, the floor ``y = 0`` in view, and a floor grid.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        Axes to set up (limits, labels, view; see :func:`kinlab.plotting.setup_3d`).
    points : array_like, shape (..., 3)
        World points the view must contain (a clip's ``fk.positions``, one frame, ...).
    margin : float, default: 0.1
        Extra room on every side, as a fraction of the largest extent.
    floor : bool, default: True
        Draw the floor grid (returned as a :class:`FloorArtist`; ``None`` otherwise).
    spacing : float, optional
        Grid spacing (default: a power of ten about a quarter of the view, doubled when
        that gives more than 16 lines).
    units : str, default: "ASF units"
        For the axis labels.
    title : str, optional
        Axes title.
    view : tuple of float, default: (15, -60)
        Camera ``(elev, azim)`` in degrees in matplotlib's frame (azimuth about the
        vertical, world y).
    ticks : bool, default: True
        Tick labels, at the same round step on all three axes (so that the short
        depth axis gets one or two labels instead of a crowd).
    tight : bool, default: True
        Fit each axis to the points (with the same scale on all three: the box takes
        their shape), so that a standing figure fills the view. ``False`` gives a cube.
    min_depth : float, default: 0.3
        With ``tight``, no horizontal side of the box is shorter than this fraction of
        the longest (a figure seen edge-on still stands on a visible floor).
    zoom : float, default: 0.9
        Below 1 leaves room around the box for the axis labels.

    Returns
    -------
    FloorArtist or None
        The floor grid, or None when ``floor`` is False.
    """
    P = np.asarray(points, dtype=float).reshape(-1, 3)
    lo = P.min(axis=0)
    hi = P.max(axis=0)
    lo[1] = min(lo[1], 0.0)
    ext = hi - lo
    big = float(np.max(ext))
    if tight:
        ext[[0, 2]] = np.maximum(ext[[0, 2]], min_depth * big)
        half = ext / 2 + margin * big
    else:
        half = np.full(3, big * (1 + 2 * margin) / 2)
    mid = (lo + hi) / 2
    ylo = lo[1] - 0.02 * big
    box = np.array([[mid[0] - half[0], mid[0] + half[0]], [ylo, ylo + 2 * half[1]],
                    [mid[2] - half[2], mid[2] + half[2]]])
    setup_3d(ax, lim=box[list(PLOT_AXES)], labels=(f"z [{units}]", f"x [{units}]", f"y, up [{units}]"),
             title=title, view=view, ticks=ticks, zoom=zoom)
    for axis, pad in ((ax.xaxis, 12), (ax.yaxis, 12), (ax.zaxis, 16)):   # labels clear of the tick labels
        axis.labelpad = pad if ticks else 2
    if ticks:
        step = nice_step(2 * float(half.max()) / 3.2)      # 3 or 4 labels on the longest axis
        for axis in (ax.xaxis, ax.yaxis, ax.zaxis):        # the same step on all: short axes get few
            axis.set_major_locator(MultipleLocator(step))
    if not floor:
        return None
    if spacing is None:
        size = 2 * float(half.max())
        spacing = float(10 ** np.floor(np.log10(size / 4)))
        spacing *= 2.0 if size / spacing > 16 else 1.0
    return draw_floor_grid(ax, (mid[0], mid[2]), (half[0], half[2]), spacing)


def mark_points(ax, points, scale=1.0, label=None, color=COLORS["green"], marker="o", ms=18, mew=3.0, **kwargs):
    """Ring world points ``(3,)`` or ``(N, 3)`` (y up) in a skeleton view, e.g. a planted foot.

    Drawn as large hollow markers, so the bones inside stay visible; returns the
    matplotlib line (pass it to :func:`skeleton_legend` as an ``extra`` entry).

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        Axes of a skeleton view.
    points : array_like, shape (3,) or (N, 3)
        World points (y up).
    scale : float, default: 1.0
        Multiplies the points (as for the skeleton they go with).
    label : str, optional
        Legend label.
    color : colour, default: green
        Colour of the rings.
    marker : str, default: "o"
        Matplotlib marker (format string).
    ms : float, default: 18
        Marker size.
    mew : float, default: 3.0
        Width of the rings' edge.
    **kwargs
        Passed to ``ax.plot``.

    Returns
    -------
    mpl_toolkits.mplot3d.art3d.Line3D
        The markers (a line without line style).
    """
    Q = to_plot(np.atleast_2d(np.asarray(points, dtype=float)) * scale)
    (ln,) = ax.plot(Q[:, 0], Q[:, 1], Q[:, 2], marker, mfc="none", mec=color, ms=ms, mew=mew,
                    ls="none", label=label, zorder=10, **kwargs)
    return ln


def skeleton_legend(ax, extra=(), where="corner", **kwargs):
    """A legend for stick figures: left side, right side, spine (and ``extra`` handles).

    Parameters
    ----------
    ax : matplotlib.axes.Axes or mpl_toolkits.mplot3d.axes3d.Axes3D
        Axes (2-D or 3-D) of the stick figures.
    extra : sequence of matplotlib.artist.Artist, default: ()
        More entries (for example the line of :func:`mark_points`).
    where : {"corner", "figure", "below", "right"} or None, default: "corner"
        ``"corner"``: the top left corner of the axes, which a 3-D box leaves empty;
        ``"figure"``: one legend below all the axes of ``ax``'s figure (small multiples);
        ``"below"``, ``"right"``: outside the axes (:func:`kinlab.plotting.legend_outside`);
        ``None``: matplotlib's ``loc="best"``.
    **kwargs
        Passed to ``ax.legend`` (``"corner"``, None), ``ax.figure.legend`` (``"figure"``) or
        :func:`kinlab.plotting.legend_outside` (``"below"``, ``"right"``).

    Returns
    -------
    matplotlib.legend.Legend
        The legend.
    """
    handles = [Line2D([], [], color=SIDE_COLORS[s], lw=3, label=f"{s} side" if s != "centre" else "spine, head")
               for s in ("left", "right", "centre")]
    handles += list(extra)
    if where is None:
        return ax.legend(handles=handles, **kwargs)
    if where == "figure":
        kwargs.setdefault("ncol", len(handles))
        return ax.figure.legend(handles=handles, loc="outside lower center", **kwargs)
    if where == "corner":
        kwargs.setdefault("fontsize", 11)
        return ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(0.0, 1.0), borderaxespad=0.2,
                         **kwargs)
    kwargs.setdefault("ncol", len(handles) if where == "below" else 1)
    return legend_outside(ax, where, handles=handles, **kwargs)


def draw_trajectory(ax, points, scale=1.0, **kwargs):
    """The path ``(F, 3)`` of a joint (world, y up); see :func:`kinlab.plotting.draw_path`.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        Axes of a skeleton view.
    points : array_like, shape (F, 3)
        World positions of the joint (e.g. ``fk["lfoot"]``).
    scale : float, default: 1.0
        Multiplies the points.
    **kwargs
        Passed to :class:`~kinlab.plotting.spatial.PathArtist` (``color``, ``label``, ``lw``,
        ``ls``, ``head``, ``marker``).

    Returns
    -------
    PathArtist
        The path. Its ``update`` takes points already in matplotlib's axes order
        (:func:`to_plot`).
    """
    return draw_path(ax, to_plot(np.asarray(points, dtype=float) * scale), **kwargs)


def draw_filmstrip(ax, fk, frames, scale=1.0, fade=0.25, lw=2.0, **kwargs):
    """Several frames of a clip in one view, earlier ones fainter; returns the artists.

    Frame ``i`` of ``n`` gets the opacity ``fade + (1 - fade) * (i + 1) / n``: the last one is
    opaque. The joint dots are left out.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        Axes of a skeleton view.
    fk : FKResult
        The clip's joint positions.
    frames : iterable of int
        Frame ordinals to draw, earliest first.
    scale : float, default: 1.0
        Multiplies the positions.
    fade : float, default: 0.25
        Opacity approached by the earliest frame.
    lw : float, default: 2.0
        Width of the bones.
    **kwargs
        Passed to :func:`draw_skeleton` (``colors``, ``head``, ``axlim_clip``).

    Returns
    -------
    list of SkeletonArtist
        One stick figure per frame, in the order of ``frames``.
    """
    frames = list(frames)
    out = []
    for i, k in enumerate(frames):
        a = fade + (1 - fade) * (i + 1) / len(frames)
        out.append(draw_skeleton(ax, fk, k, scale=scale, alpha=a, lw=lw, joints=False, **kwargs))
    return out


def animate_skeleton(fk, frames=None, scale=1.0, size=(6.0, 5.4), dpi=ANIMATION_DPI, title=None, units="ASF units",
                     trails: Sequence[str] = (), follow: Optional[float] = None, view=(15, -60), ticks=True,
                     spacing=None, trail_window: Optional[float] = None):
    """A matplotlib animation of a clip: show it with :func:`kinlab.plotting.animation_png`.

    Parameters
    ----------
    fk : FKResult
        The clip's joint positions.
    frames : sequence of int, optional
        Frame ordinals to show (default every 4th frame). The time between animation
        frames is that between the first two of them.
    scale : float, default: 1.0
        Multiplies the positions.
    size : tuple of float, default: (6.0, 5.4)
        Figure size in inches.
    dpi : float, default: :data:`~kinlab.plotting.ANIMATION_DPI`
        Figure resolution.
    title : str, optional
        Axes title, as for :func:`setup_skeleton_axes`.
    units : str, default: "ASF units"
        For the axis labels, as for :func:`setup_skeleton_axes`.
    trails : sequence of str, default: ()
        Names of joints: draw each one's path (in its side's colour).
    follow : float, optional
        Half-width of a window that follows the root (default: the whole clip in view).
    view : tuple of float, default: (15, -60)
        Camera ``(elev, azim)`` in degrees, as for :func:`setup_skeleton_axes`.
    ticks : bool, default: True
        Tick labels, as for :func:`setup_skeleton_axes`.
    spacing : float, optional
        Spacing of the floor grid, as for :func:`setup_skeleton_axes`.
    trail_window : float, optional
        Seconds of trail either side of the current frame (as the
        :class:`~kinlab.widgets.MocapPlayer` draws them); default: from the first frame
        shown up to the current one.

    Returns
    -------
    matplotlib.animation.FuncAnimation
        Its figure is closed, so it is not also shown as a still image. The layout is
        computed once (the frames move artists, not labels), which halves the time per
        frame.
    """
    use_style()
    frames = list(range(0, fk.num_frames, 4)) if frames is None else list(frames)
    P = fk.positions * scale
    fig = plt.figure(figsize=size, dpi=dpi)
    ax = fig.add_subplot(projection="3d")

    def window(r):
        """Corners of the box of half-width ``follow`` over the root, from the floor up.

        Parameters
        ----------
        r : ndarray, shape (3,)
            World position of the root.

        Returns
        -------
        ndarray, shape (2, 3)
            Lowest and highest corner, world coordinates.
        """
        return np.array([[r[0] - follow, 0.0, r[2] - follow], [r[0] + follow, 2 * follow, r[2] + follow]])

    if follow is None:
        floor = setup_skeleton_axes(ax, P[frames], units=units, title=title, view=view, ticks=ticks, spacing=spacing)
    else:
        floor = setup_skeleton_axes(ax, window(P[frames[0], 0]), margin=0.0, units=units, title=title, view=view,
                                    tight=False, ticks=ticks, spacing=spacing)
    art = draw_skeleton(ax, fk, frames[0], scale=scale, axlim_clip=follow is not None)
    paths = [draw_trajectory(ax, P[frames[:1], fk.index(n)], label=n, lw=1.5,
                             color=SIDE_COLORS[fk.skeleton.side(n)]) for n in trails]
    label = ax.text2D(0.02, 0.95, "", transform=ax.transAxes)
    half = None if trail_window is None else int(round(trail_window * fk.fps))

    def trail(i):
        """Frame ordinals of the trails at animation frame ``i``.

        Parameters
        ----------
        i : int
            Index into ``frames``.

        Returns
        -------
        ndarray of int
            The frames shown so far, or those within ``trail_window`` of the current one.
        """
        if half is None:
            return np.asarray(frames[:i + 1])
        k = frames[i]
        return np.arange(max(k - half, 0), min(k + half + 1, fk.num_frames))

    def step(i):
        """Pose the figure, trails, window and label at animation frame ``i``.

        Parameters
        ----------
        i : int
            Index into ``frames``.

        Returns
        -------
        list
            Empty (no blitting).
        """
        k = frames[i]
        art.update(P[k])
        for n, path in zip(trails, paths):
            path.update(P[trail(i), fk.index(n)][:, list(PLOT_AXES)], head=to_plot(P[k, fk.index(n)]))
        if follow is not None:
            r = P[k, 0]
            Q = to_plot(window(r))
            ax.set_xlim(Q[0, 0], Q[1, 0])
            ax.set_ylim(Q[0, 1], Q[1, 1])
            floor.update((r[0], r[2]))
        label.set_text(f"frame {fk.frame_numbers[k]}  t = {k / fk.fps:.2f} s")
        return []

    step(0)
    FigureCanvasAgg(fig)
    freeze_layout(fig)
    anim = FuncAnimation(fig, step, frames=len(frames), interval=1000.0 * (frames[1] - frames[0] if len(frames) > 1
                                                                          else 1) / fk.fps)
    plt.close(fig)
    return anim


#: Line styles of the joints of one limb in :func:`plot_joint_heights` (the colour says the side).
_JOINT_STYLES = ("-", "--", ":", "-.")


def _limb_part(name, side):
    return name[1:] if side in ("left", "right") and name[:1] in "lr" else name


def plot_joint_heights(ax, fk, joints, scale=1.0, units="ASF units", title="Joint heights", labels=None,
                       legend="right", floor=0.0):
    """Height (world y) of some joints over time, one line each; returns the lines.

    The colour says the side (left blue, right vermillion, as in the stick figures), the
    line style the joint (the first kind of joint solid, the next dashed, ...), so that
    ``["ltoes", "rtoes", "ltibia", "rtibia"]`` gives four lines that are all told apart.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2-D axes to draw into.
    fk : FKResult
        The clip's joint positions (the time axis is ``frame / fk.fps`` in seconds).
    joints : sequence of str
        Names of the joints to plot.
    scale : float, default: 1.0
        Multiplies the heights.
    units : str, default: "ASF units"
        For the axis label.
    title : str, default: "Joint heights"
        Axes title.
    labels : dict, optional
        ``name -> str``: legend entries (default the joint names).
    legend : {"right", "below"} or None, default: "right"
        Outside the axes (:func:`kinlab.plotting.legend_outside`), or no legend.
    floor : float or None, default: 0.0
        Height of a grey floor line (None: no line).

    Returns
    -------
    list of matplotlib.lines.Line2D
        One line per joint, in the order of ``joints``.
    """
    t = np.arange(fk.num_frames) / fk.fps
    labels = labels or {}
    parts = []
    lines = []
    for n in joints:
        side = fk.skeleton.side(n)
        part = _limb_part(n, side)
        if part not in parts:
            parts.append(part)
        ls = _JOINT_STYLES[parts.index(part) % len(_JOINT_STYLES)]
        (ln,) = ax.plot(t, fk[n][:, 1] * scale, ls=ls, label=labels.get(n, n), color=SIDE_COLORS[side])
        lines.append(ln)
    if floor is not None:
        ax.axhline(floor, color=COLORS["grey"], lw=1)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(f"height y [{units}]")
    ax.set_title(title)
    if legend:
        legend_outside(ax, legend)
    return lines


def plot_top_view(ax, fk, joints, scale=1.0, units="ASF units", title="Seen from above", every=None,
                  legend="right", along="x", labels=None, origin=False):
    """Paths of some joints on the floor plane, seen from above (never a mirror image).

    Seen from above (y towards the viewer) with x to the right, z points *down* the page,
    so the z axis is inverted (``along="x"``, the default). For a clip that travels along
    z, ``along="z"`` puts z to the right instead; x then points *up* the page. Equal
    scale on both axes. ``every`` marks every n-th frame with a dot.

    The root's first position is marked with a green dot (legend entry ``"start"``).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2-D axes to draw into.
    fk : FKResult
        The clip's joint positions.
    joints : sequence of str
        Names of the joints whose paths are drawn (the root's is drawn thicker).
    scale : float, default: 1.0
        Multiplies the positions.
    units : str, default: "ASF units"
        For the axis labels.
    title : str, default: "Seen from above"
        Axes title.
    every : int, optional
        Mark every ``every``-th frame of each path with a dot (None or 0: no dots).
    legend : {"right", "below"}, a matplotlib ``loc`` string, or None, default: "right"
        ``"right"``/``"below"`` put it outside the axes.
    along : {"x", "z"}, default: "x"
        The world axis drawn from left to right.
    labels : dict, optional
        ``name -> str``: legend entries (default the joint names).
    origin : bool, default: False
        Mark the world's origin (where the capture room's coordinates start).

    Returns
    -------
    list of matplotlib.lines.Line2D
        One path per joint, in the order of ``joints``.

    Raises
    ------
    ValueError
        If ``along`` is neither ``"x"`` nor ``"z"``.
    """
    if along not in ("x", "z"):
        raise ValueError(f"along must be 'x' or 'z', got {along!r}")
    h, v = (0, 2) if along == "x" else (2, 0)
    labels = labels or {}
    lines = []
    for n in joints:
        P = fk[n] * scale
        side = fk.skeleton.side(n)
        (ln,) = ax.plot(P[:, h], P[:, v], label=labels.get(n, n), color=SIDE_COLORS[side],
                        lw=1.5 if n != "root" else 2.5)
        if every:
            ax.plot(P[::every, h], P[::every, v], ".", color=ln.get_color(), ms=4)
        lines.append(ln)
    r = fk["root"] * scale
    ax.plot([r[0, h]], [r[0, v]], "o", color=COLORS["green"], ms=9, label="start", mec=COLORS["black"])
    if origin:
        ax.plot([0.0], [0.0], "P", color=COLORS["black"], ms=11, label="origin (0, 0)")
    ax.set_aspect("equal", adjustable="datalim")
    if along == "x" and not ax.yaxis_inverted():
        ax.invert_yaxis()
    ax.set_xlabel(f"{'xz'[h // 2]} [{units}]")
    ax.set_ylabel(f"{'xz'[v // 2]} [{units}]")
    ax.set_title(title)
    if legend in ("right", "below"):
        legend_outside(ax, legend)
    elif legend:
        ax.legend(loc=legend)
    return lines
