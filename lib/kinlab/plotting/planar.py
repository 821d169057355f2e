"""2-D drawing: polygons, points, frames, arrows, the lecture's arm, and the figures of
notebooks 01 (hierarchies) and 02 (transformations).

Every ``draw_*`` function returns an artist object whose ``update(...)`` moves the
existing matplotlib artists (``set_xy``, ``set_data``, ``set_positions``), so widgets and
animations never re-plot. Figure functions (``*_figure``) return ``(fig, axes, ...)`` and
leave ``plt.show()`` to the notebook cell. Coordinates are in the arm's length units
(the upper arm is 2.0 long, the forearm 1.5).
"""

from __future__ import annotations

from typing import Optional, Sequence

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.animation import FuncAnimation
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import to_rgba
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, FancyArrowPatch, Patch, Polygon

from .. import arm as _arm
from ..transforms import transform_points, transform_vectors, translation
from .blit import BlitRecorder, apng_bytes, freeze_layout
from .style import AXIS_COLORS, COLORS, use_style

__all__ = [
    "ARM_COLORS",
    "F_SHAPE",
    "setup_2d",
    "PolygonArtist",
    "draw_polygon",
    "PointsArtist",
    "draw_points",
    "ArrowArtist",
    "draw_arrow",
    "Frame2DArtist",
    "draw_frame_2d",
    "ArmArtist",
    "draw_arm",
    "arm_limits",
    "arm_steps_figure",
    "ArmStepsScene",
    "arm_steps_animation",
    "arm_steps_png",
    "arm_poses_figure",
    "arm_overlay_figure",
    "workspace_figure",
    "shape_steps_figure",
    "points_directions_figure",
]

#: Colours of the arm's parts, the same in every figure and widget.
ARM_COLORS = {
    "A": COLORS["orange"],       # forearm
    "B": COLORS["blue"],         # upper arm
    "points": COLORS["black"],
    "end": COLORS["vermillion"],
    "gap": COLORS["vermillion"],
    "ghost": COLORS["grey"],
}

#: The letter F (no symmetry: every rotation and reflection shows), corner at the origin.
F_SHAPE = np.array([[0.0, 0.0], [0.3, 0.0], [0.3, 0.6], [0.8, 0.6], [0.8, 0.9], [0.3, 0.9],
                    [0.3, 1.2], [1.0, 1.2], [1.0, 1.5], [0.0, 1.5]])
F_SHAPE.setflags(write=False)

UNITS = "units"


def setup_2d(ax, xlim=None, ylim=None, title=None, xlabel=f"x [{UNITS}]", ylabel=f"y [{UNITS}]",
             origin=True):
    """Equal-aspect, labelled 2-D axes; thin lines through the origin when ``origin``.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes to set up (modified in place).
    xlim : tuple of float, optional
        ``(left, right)``; matplotlib's autoscaling when None.
    ylim : tuple of float, optional
        ``(bottom, top)``; matplotlib's autoscaling when None.
    title : str, optional
        Axes title.
    xlabel : str, default: "x [units]"
        Label of the x axis.
    ylabel : str, default: "y [units]"
        Label of the y axis.
    origin : bool, default: True
        Draw thin grey lines along ``x = 0`` and ``y = 0``.

    Returns
    -------
    matplotlib.axes.Axes
        The same axes, for chaining.
    """
    if xlim is not None:
        ax.set_xlim(*xlim)
    if ylim is not None:
        ax.set_ylim(*ylim)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    if origin:
        ax.axhline(0, color=COLORS["grey"], lw=0.8, zorder=0)
        ax.axvline(0, color=COLORS["grey"], lw=0.8, zorder=0)
    return ax


class PolygonArtist:
    """A filled polygon; ``update(points)`` moves it with ``set_xy``.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Axes to draw into.
    points : array_like, shape (n, 2)
        Vertices (the polygon is closed).
    color : colour, default: blue
        Colour of the edge and of the fill.
    alpha : float, default: 0.55
        Opacity of the fill only (the edge stays opaque).
    label : str, optional
        Legend label.
    lw : float, default: 2.0
        Edge width.
    ls : str, default: "-"
        Edge line style.
    zorder : float, default: 2
        Drawing order.
    fill : bool, default: True
        Fill the polygon (False: the outline only).

    Attributes
    ----------
    patch : matplotlib.patches.Polygon
        The drawn polygon.
    """

    def __init__(self, ax, points, color=COLORS["blue"], alpha=0.55, label=None, lw=2.0, ls="-",
                 zorder=2, fill=True):
        P = np.asarray(points, float)
        self.patch = Polygon(P, closed=True, facecolor=color if fill else "none", edgecolor=color,
                             alpha=None, lw=lw, ls=ls, zorder=zorder, label=label)
        if fill:
            self.patch.set_facecolor(to_rgba(color, alpha))
        ax.add_patch(self.patch)

    def update(self, points):
        """Replace the vertices.

        Parameters
        ----------
        points : array_like, shape (n, 2)
            New vertices (any number).

        Returns
        -------
        PolygonArtist
            ``self``, for chaining.
        """
        self.patch.set_xy(np.asarray(points, float))
        return self


def draw_polygon(ax, points, **kwargs):
    """Draw a closed polygon ``(n, 2)``; see :class:`PolygonArtist`.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Axes to draw into.
    points : array_like, shape (n, 2)
        Vertices.
    **kwargs
        Passed to :class:`PolygonArtist` (``color``, ``alpha``, ``label``, ``lw``, ``ls``,
        ``zorder``, ``fill``).

    Returns
    -------
    PolygonArtist
        The polygon; ``update(points)`` moves it.
    """
    return PolygonArtist(ax, points, **kwargs)


class PointsArtist:
    """Markers with optional text labels; ``update(points)`` moves both.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Axes to draw into.
    points : array_like, shape (n, 2) or (2,)
        Positions of the markers.
    labels : sequence of str, optional
        Text next to each point (the first ``len(labels)`` points).
    color : colour, default: black
        Colour of the markers (white edge) and of the texts.
    marker : str, default: "o"
        Matplotlib marker.
    ms : float, default: 8
        Marker size.
    offsets : array_like, shape (n, 2), optional
        Position of each text relative to its point; default ``(0, 0.3)`` (above).
    fontsize : float, default: 14
        Font size of the texts.
    zorder : float, default: 6
        Drawing order of the markers (the texts are one above).
    label : str, optional
        Legend label of the markers.

    Attributes
    ----------
    line : matplotlib.lines.Line2D
        The markers.
    texts : list of matplotlib.text.Text
        The labels.
    offsets : ndarray, shape (n, 2)
        The text offsets (may be reassigned before :meth:`update`).
    """

    def __init__(self, ax, points, labels: Optional[Sequence[str]] = None, color=COLORS["black"], marker="o",
                 ms=8, offsets=None, fontsize=14, zorder=6, label=None):
        P = np.atleast_2d(np.asarray(points, float))
        (self.line,) = ax.plot(P[:, 0], P[:, 1], ls="none", marker=marker, ms=ms, color=color,
                               zorder=zorder, label=label, markeredgecolor="white", markeredgewidth=1.0)
        self.offsets = np.zeros_like(P) + (0.0, 0.3) if offsets is None else np.asarray(offsets, float)
        self.texts = []
        for k, name in enumerate(labels or []):
            self.texts.append(ax.text(*(P[k] + self.offsets[k]), name, fontsize=fontsize, ha="center",
                                      va="center", color=color, zorder=zorder + 1))
        self.update(P)

    def update(self, points):
        """Move the markers and their texts.

        Parameters
        ----------
        points : array_like, shape (n, 2) or (2,)
            New positions (at least as many as there are texts).

        Returns
        -------
        PointsArtist
            ``self``, for chaining.
        """
        P = np.atleast_2d(np.asarray(points, float))
        self.line.set_data(P[:, 0], P[:, 1])
        for k, t in enumerate(self.texts):
            t.set_position(P[k] + self.offsets[k])
        return self


def draw_points(ax, points, labels=None, **kwargs):
    """Draw points ``(n, 2)`` with labels; see :class:`PointsArtist`.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Axes to draw into.
    points : array_like, shape (n, 2) or (2,)
        Positions of the markers.
    labels : sequence of str, optional
        Text next to each point.
    **kwargs
        Passed to :class:`PointsArtist` (``color``, ``marker``, ``ms``, ``offsets``,
        ``fontsize``, ``zorder``, ``label``).

    Returns
    -------
    PointsArtist
        The points; ``update(points)`` moves them.
    """
    return PointsArtist(ax, points, labels, **kwargs)


class ArrowArtist:
    """An arrow from ``tail`` along ``vector``; ``update(tail, vector)`` moves it.

    The tip is at ``tail + vector`` exactly (no shrinking).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Axes to draw into.
    tail : array_like, shape (2,)
        Start of the arrow.
    vector : array_like, shape (2,)
        The arrow itself, from tail to tip.
    color : colour, default: black
        Colour of the arrow.
    lw : float, default: 2.5
        Line width.
    ls : str, default: "-"
        Line style.
    label : str, optional
        Legend label.
    zorder : float, default: 4
        Drawing order.
    head : float, default: 18
        Size of the head (matplotlib's ``mutation_scale``, in points).

    Attributes
    ----------
    patch : matplotlib.patches.FancyArrowPatch
        The drawn arrow.
    """

    def __init__(self, ax, tail, vector, color=COLORS["black"], lw=2.5, ls="-", label=None, zorder=4,
                 head=18):
        t = np.asarray(tail, float)
        self.patch = FancyArrowPatch(t, t + np.asarray(vector, float), arrowstyle="-|>", mutation_scale=head,
                                     color=color, lw=lw, ls=ls, zorder=zorder, label=label,
                                     shrinkA=0, shrinkB=0)
        ax.add_patch(self.patch)

    def update(self, tail, vector):
        """Move the arrow.

        Parameters
        ----------
        tail : array_like, shape (2,)
            New start.
        vector : array_like, shape (2,)
            New arrow, from tail to tip.

        Returns
        -------
        ArrowArtist
            ``self``, for chaining.
        """
        t = np.asarray(tail, float)
        self.patch.set_positions(tuple(t), tuple(t + np.asarray(vector, float)))
        return self


def draw_arrow(ax, tail, vector, **kwargs):
    """Draw an arrow from ``tail`` to ``tail + vector``; see :class:`ArrowArtist`.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Axes to draw into.
    tail : array_like, shape (2,)
        Start of the arrow.
    vector : array_like, shape (2,)
        The arrow, from tail to tip.
    **kwargs
        Passed to :class:`ArrowArtist` (``color``, ``lw``, ``ls``, ``label``, ``zorder``, ``head``).

    Returns
    -------
    ArrowArtist
        The arrow; ``update(tail, vector)`` moves it.
    """
    return ArrowArtist(ax, tail, vector, **kwargs)


class Frame2DArtist:
    """The x and y axes of a 2-D frame ``M`` (3x3); ``update(M)`` moves them.

    Arrows from ``M``'s origin ``M[:2, 2]`` along its first two columns ``M[:2, 0]`` and
    ``M[:2, 1]`` (homogeneous matrix, column vectors), scaled by ``length``; the labels sit
    at ``1.25 * length`` along each axis.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Axes to draw into.
    M : array_like, shape (3, 3), default: identity
        Homogeneous 2-D transform of the frame (to world).
    length : float, default: 0.6
        Length of the arrows for unit columns.
    labels : tuple of str or None, default: ("x", "y")
        Texts at the arrow tips; None draws none.
    colors : sequence of 2 colours, default: the x and y of :data:`~kinlab.plotting.style.AXIS_COLORS`
        Colours of the x and y arrows.
    lw : float, default: 2.2
        Arrow line width.
    name : str, optional
        Name of the frame, written just below and left of its origin.
    fontsize : float, default: 12
        Font size of the labels and the name.

    Attributes
    ----------
    arrows : list of ArrowArtist
        The x and y arrows.
    texts : list of matplotlib.text.Text
        The axis labels.
    name : matplotlib.text.Text or None
        The frame's name.
    """

    def __init__(self, ax, M=np.eye(3), length=0.6, labels=("x", "y"), colors=AXIS_COLORS[:2], lw=2.2,
                 name=None, fontsize=12):
        self.length = length
        self.arrows = [ArrowArtist(ax, (0, 0), (1, 0), color=c, lw=lw, zorder=7, head=14) for c in colors]
        self.texts = [ax.text(0, 0, lab, color=c, fontsize=fontsize, ha="center", va="center", zorder=7)
                      for lab, c in zip(labels or (), colors)]
        self.name = ax.text(0, 0, name, fontsize=fontsize, ha="right", va="top", zorder=7) if name else None
        self.update(M)

    def update(self, M):
        """Move the frame to the transform ``M``.

        Parameters
        ----------
        M : array_like, shape (3, 3)
            New homogeneous 2-D transform of the frame.

        Returns
        -------
        Frame2DArtist
            ``self``, for chaining.
        """
        M = np.asarray(M, float)
        o = M[:2, 2]
        for k, a in enumerate(self.arrows):
            a.update(o, self.length * M[:2, k])
        for k, t in enumerate(self.texts):
            t.set_position(o + 1.25 * self.length * M[:2, k])
        if self.name is not None:
            self.name.set_position(o - 0.08)
        return self


def draw_frame_2d(ax, M=np.eye(3), **kwargs):
    """Draw a 2-D frame (its x and y axes as arrows); see :class:`Frame2DArtist`.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Axes to draw into.
    M : array_like, shape (3, 3), default: identity
        Homogeneous 2-D transform of the frame.
    **kwargs
        Passed to :class:`Frame2DArtist` (``length``, ``labels``, ``colors``, ``lw``, ``name``,
        ``fontsize``).

    Returns
    -------
    Frame2DArtist
        The frame; ``update(M)`` moves it.
    """
    return Frame2DArtist(ax, M, **kwargs)


class ArmArtist:
    """The arm of :mod:`kinlab.arm`, its pieces posed by their world matrices.

    B under A (so B can hide behind A), the points p, q (on B) and r (on A), the hand end
    e, optionally the shoulder and elbow frames and a dotted line showing an elbow gap.

    ``update_matrices(M_A, M_B)`` poses the pieces by their world matrices (any matrices,
    for the naive model and the construction steps); ``update(T, u, v)`` by the knobs.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Axes to draw into.
    M_A : array_like, shape (3, 3), default: identity
        World matrix of the forearm A (homogeneous, column vectors).
    M_B : array_like, shape (3, 3), default: identity
        World matrix of the upper arm B.
    points : bool, default: True
        Draw and label the points p, q and r.
    end : bool, default: True
        Draw the hand end e as a star.
    frames : bool, default: False
        Draw the upper-arm frame (origin p) and the forearm frame (origin r).
    gap : bool, default: True
        Draw a dotted line from q to r, labelled with its length, when they are apart.
    alpha : float, default: 0.6
        Fill opacity of the pieces.
    ghost : bool, default: False
        Draw only the pieces' outlines, grey and dashed, and nothing else (a reference pose).
    legend_labels : bool, default: True
        Give the pieces and the hand end legend labels (never for a ghost).
    fontsize : float, default: 14
        Font size of the point labels (the gap's is one smaller).

    Attributes
    ----------
    A, B : PolygonArtist
        The forearm and the upper arm.
    points, end : PointsArtist or None
        The points p, q, r and the hand end.
    frames : tuple of Frame2DArtist or None
        Upper-arm and forearm frames.
    world : dict
        ``"p"``, ``"q"``, ``"r"``, ``"e"`` -> ndarray, shape (2,): the points in the world.
    gap : float
        ``|r - q|`` in the world, 0 for a proper arm.
    """

    def __init__(self, ax, M_A=np.eye(3), M_B=np.eye(3), points=True, end=True, frames=False, gap=True,
                 alpha=0.6, ghost=False, legend_labels=True, fontsize=14):
        ca = ARM_COLORS["ghost"] if ghost else ARM_COLORS["A"]
        cb = ARM_COLORS["ghost"] if ghost else ARM_COLORS["B"]
        kw = dict(alpha=0.12, ls="--", lw=1.3) if ghost else dict(alpha=alpha)
        lab = legend_labels and not ghost
        self.B = PolygonArtist(ax, _arm.UPPER_ARM, color=cb, zorder=2, label="B (upper arm)" if lab else None, **kw)
        self.A = PolygonArtist(ax, _arm.FOREARM, color=ca, zorder=3, label="A (forearm)" if lab else None, **kw)
        self.points = None
        if points and not ghost:
            names = ["p", "q", "r"]
            self.points = PointsArtist(ax, np.zeros((3, 2)), names, fontsize=fontsize, ms=7)
        self.end = None
        if end and not ghost:
            self.end = PointsArtist(ax, np.zeros((1, 2)), color=ARM_COLORS["end"], marker="*", ms=16,
                                    label="hand end e" if lab else None)
        self.gap_line = None
        self.gap_text = None
        if gap and not ghost:
            (self.gap_line,) = ax.plot([], [], ls=":", color=ARM_COLORS["gap"], lw=2.5, zorder=8)
            self.gap_text = ax.text(0, 0, "", color=ARM_COLORS["gap"], fontsize=fontsize - 1, zorder=8,
                                    ha="left", va="bottom",
                                    bbox=dict(fc="white", ec="none", alpha=0.8, pad=1.0))
        self.frames = None
        if frames and not ghost:
            self.frames = (Frame2DArtist(ax, length=0.55, labels=None),
                           Frame2DArtist(ax, length=0.55, labels=None))
        self.gap = 0.0
        self.update_matrices(M_A, M_B)

    def update_matrices(self, M_A, M_B):
        """Pose the pieces by their world matrices (``world`` and ``gap`` updated).

        Parameters
        ----------
        M_A : array_like, shape (3, 3)
            World matrix of the forearm A.
        M_B : array_like, shape (3, 3)
            World matrix of the upper arm B.

        Returns
        -------
        ArmArtist
            ``self``, for chaining.
        """
        M_A, M_B = np.asarray(M_A, float), np.asarray(M_B, float)
        A, B = _arm.pose_pieces(M_A, M_B)
        self.A.update(A)
        self.B.update(B)
        pw = transform_points(M_B, _arm.p)
        qw = transform_points(M_B, _arm.q)
        rw = transform_points(M_A, _arm.r)
        self.world = {"p": pw, "q": qw, "r": rw, "e": transform_points(M_A, _arm.e)}
        if self.points is not None:
            # labels beside the pieces: p and q on either side of B, r below A and a little
            # towards the hand, so that q and r stay apart even when the arm is folded
            nB, dA = transform_vectors(M_B, (0.0, 1.0)), transform_vectors(M_A, (1.0, 0.0))
            nA = transform_vectors(M_A, (0.0, 1.0))
            nB, nA, dA = (x / np.linalg.norm(x) for x in (nB, nA, dA))
            self.points.offsets = np.stack([-0.58 * nB, 0.58 * nB, -0.58 * nA + 0.35 * dA])
            self.points.update(np.stack([pw, qw, rw]))
        if self.end is not None:
            self.end.update(self.world["e"][None])
        self.gap = float(np.linalg.norm(rw - qw))
        if self.gap_line is not None:
            if self.gap > 1e-9:
                self.gap_line.set_data([qw[0], rw[0]], [qw[1], rw[1]])
                self.gap_text.set_position((qw + rw) / 2 + (0.15, 0.0))
                self.gap_text.set_text(f"gap {self.gap:.2f}")
            else:
                self.gap_line.set_data([], [])
                self.gap_text.set_text("")
        if self.frames is not None:
            self.frames[0].update(M_B @ translation(_arm.p))   # upper-arm frame: origin p
            self.frames[1].update(M_A @ translation(_arm.r))   # lower-arm frame: origin r (= q)
        return self

    def update(self, T, u, v):
        """Pose the arm by its knobs (:func:`kinlab.arm.matrices`).

        Parameters
        ----------
        T : array_like, shape (2,)
            Shoulder position (where p goes).
        u : float
            Shoulder angle [rad], counter-clockwise.
        v : float
            Elbow angle [rad], counter-clockwise.

        Returns
        -------
        ArmArtist
            ``self``, for chaining.
        """
        return self.update_matrices(*_arm.matrices(T, u, v))

    def artists(self):
        """Every matplotlib artist this object moves.

        Returns
        -------
        list of matplotlib.artist.Artist
            The pieces' patches, the points and their texts, the hand end, the gap line
            and text, the frames' arrows and texts (those that were drawn).
        """
        out = [self.A.patch, self.B.patch]
        if self.points is not None:
            out += [self.points.line, *self.points.texts]
        if self.end is not None:
            out.append(self.end.line)
        if self.gap_line is not None:
            out += [self.gap_line, self.gap_text]
        if self.frames is not None:
            for f in self.frames:
                out += [a.patch for a in f.arrows] + f.texts + ([f.name] if f.name else [])
        return out


def draw_arm(ax, T=None, u=0.0, v=0.0, *, matrices=None, **kwargs):
    """Draw the arm posed by knobs ``T, u, v`` or by ``matrices=(M_A, M_B)``.

    Returns an :class:`ArmArtist` (``update(T, u, v)``, ``update_matrices(M_A, M_B)``).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Axes to draw into.
    T : array_like, shape (2,), optional
        Shoulder position; default the origin.
    u : float, default: 0.0
        Shoulder angle [rad].
    v : float, default: 0.0
        Elbow angle [rad].
    matrices : tuple of array_like, shape (3, 3), optional
        ``(M_A, M_B)``, world matrices of the forearm and the upper arm; they replace the
        knobs when given (keyword only).
    **kwargs
        Passed to :class:`ArmArtist` (``points``, ``end``, ``frames``, ``gap``, ``alpha``,
        ``ghost``, ``legend_labels``, ``fontsize``).

    Returns
    -------
    ArmArtist
        The arm.
    """
    if matrices is None:
        matrices = _arm.matrices((0.0, 0.0) if T is None else T, u, v)
    return ArmArtist(ax, *matrices, **kwargs)


def arm_limits(M_A, M_B, margin=0.5, include_origin=True):
    """Equal-ish axis limits ``(xlim, ylim)`` that contain every pose of ``M_A, M_B (..., 3, 3)``.

    The bounding box of both pieces' outlines in every pose, grown by ``margin`` on each side.

    Parameters
    ----------
    M_A : array_like, shape (..., 3, 3)
        World matrices of the forearm A.
    M_B : array_like, shape (..., 3, 3)
        World matrices of the upper arm B (broadcast against ``M_A``).
    margin : float, default: 0.5
        Added on every side [units].
    include_origin : bool, default: True
        Make the box contain the origin too.

    Returns
    -------
    xlim : tuple of float
        ``(left, right)``.
    ylim : tuple of float
        ``(bottom, top)``.
    """
    A, B = _arm.pose_pieces(M_A, M_B)
    P = np.concatenate([A.reshape(-1, 2), B.reshape(-1, 2)] + ([np.zeros((1, 2))] if include_origin else []))
    lo, hi = P.min(0) - margin, P.max(0) + margin
    return (lo[0], hi[0]), (lo[1], hi[1])


def _grid(n, ncols):
    ncols = min(ncols, n)
    return int(np.ceil(n / ncols)), ncols


def _panel_size(limits, nrows, ncols, panel_w=4.0, extra_h=0.8):
    """Figure size for equal-aspect panels of the given limits (little white space)."""
    (x0, x1), (y0, y1) = limits
    aspect = (y1 - y0) / (x1 - x0)
    return (panel_w * ncols + 0.8, (panel_w * aspect + 0.7) * nrows + extra_h)


def _product_label(labels):
    labels = [s for s in labels if s != "I"]
    return "$" + " ".join(labels) + "$" if labels else "$I$"


def arm_steps_figure(T, u, v, ncols=4, size=(15.0, 8.4)):
    """The seven construction steps as small multiples.

    Each panel shows A and B after the step, the previous pose dashed, the step's own
    matrix in the title and the accumulated matrices of A and B in a box. The eighth
    panel is the key. Returns ``(fig, axes, steps)``.

    Parameters
    ----------
    T : array_like, shape (2,)
        Shoulder position of the finished arm.
    u : float
        Shoulder angle of the finished arm [rad] (shown in degrees in the title).
    v : float
        Elbow angle of the finished arm [rad].
    ncols : int, default: 4
        Panels per row.
    size : tuple of float, default: (15.0, 8.4)
        Figure ``(width, height)`` in inches.

    Returns
    -------
    fig : matplotlib.figure.Figure
        The figure (made with pyplot).
    axes : ndarray of matplotlib.axes.Axes
        Every panel, flattened (the steps, the key, then unused panels, switched off).
    steps : tuple of kinlab.arm.Step
        The construction steps (:func:`kinlab.arm.construction_steps`).
    """
    use_style()
    steps = _arm.construction_steps(T, u, v)
    MA, MB = _arm.cumulative_matrices(steps)
    xlim, ylim = arm_limits(MA, MB)
    nrows, ncols = _grid(len(steps) + 1, ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=size, sharex=True, sharey=True)
    axes = np.atleast_1d(axes).ravel()
    labA, labB = [], []
    for k, s in enumerate(steps):
        ax = axes[k]
        if "A" in s.moves:
            labA.insert(0, s.label)
        if "B" in s.moves:
            labB.insert(0, s.label)
        if k > 0:
            ArmArtist(ax, MA[k - 1], MB[k - 1], ghost=True)
        ArmArtist(ax, MA[k], MB[k], legend_labels=False, fontsize=12, gap=False)
        head = "start" if s.kind == "start" else f"${s.label}$ on {' and '.join(s.moves)}"
        setup_2d(ax, xlim, ylim, title=f"{s.number}. {head}",
                 xlabel=f"x [{UNITS}]" if k >= (nrows - 1) * ncols else "",
                 ylabel=f"y [{UNITS}]" if k % ncols == 0 else "")
        ax.text(0.03, 0.97, f"A: {_product_label(labA)}\nB: {_product_label(labB)}", transform=ax.transAxes,
                ha="left", va="top", fontsize=11, bbox=dict(fc="white", ec=COLORS["grey"], alpha=0.9))
    key = axes[len(steps)]
    handles = [Patch(fc=ARM_COLORS["A"], alpha=0.6, label="A (forearm)"),
               Patch(fc=ARM_COLORS["B"], alpha=0.6, label="B (upper arm)"),
               Patch(fc="none", ec=ARM_COLORS["ghost"], ls="--", label="pose before the step"),
               Line2D([], [], marker="o", ls="none", color="k", label="points p, q, r"),
               Line2D([], [], marker="*", ms=14, ls="none", color=ARM_COLORS["end"], label="hand end e")]
    key.legend(handles=handles, loc="center", frameon=False, fontsize=12)
    key.set_axis_off()
    for ax in axes[len(steps) + 1:]:
        ax.set_axis_off()
    fig.suptitle(f"Building the arm: T = ({T[0]:g}, {T[1]:g}), u = {np.rad2deg(u):.0f}°, "
                 f"v = {np.rad2deg(v):.0f}°   (each step multiplies on the left)")
    return fig, axes, steps


class ArmStepsScene:
    """The arm part way through its construction: the picture shared by the step slider
    (:class:`kinlab.widgets.ArmStepsExplorer`) and the animations of this module.

    :meth:`show` ``(x)`` with ``x`` in ``[1, 7]`` poses the arm after ``floor(x)`` steps and
    the fraction ``x - floor(x)`` of the next one, the pose before the step on screen
    dashed, the step's caption as the title and the accumulated matrices of A and B in a
    box. Only the artists in :attr:`dynamic` change.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Axes to draw into (limits fitted to every step, see :func:`arm_limits`).
    T : array_like, shape (2,)
        Shoulder position of the finished arm.
    u, v : float
        Knobs of the finished arm, **radians**.
    fontsize : float, default: 13
        Font size of the title and of the point labels (the box and legend are smaller).

    Attributes
    ----------
    steps, MA, MB
        The construction steps and the world matrices of A and B after each
        (:func:`kinlab.arm.cumulative_matrices`), ``MA[k]`` after step ``k + 1``.
    title, box : matplotlib.text.Text
        The caption above the axes and the box of accumulated matrices.
    arm, ghost : ArmArtist
        The arm and its pose before the step (dashed).
    dynamic : list of matplotlib.artist.Artist
        Every artist that :meth:`show` changes, in drawing order.
    """

    def __init__(self, ax, T, u, v, fontsize=13):
        self.ax = ax
        self.steps = _arm.construction_steps(np.asarray(T, float), u, v)
        self.MA, self.MB = _arm.cumulative_matrices(self.steps)
        setup_2d(ax, *arm_limits(self.MA, self.MB))
        # ax.title, so that the layout leaves room for it; y given, so that drawing never moves it
        self.title = ax.set_title(" ", fontsize=fontsize, y=1.0, pad=8)
        self.ghost = ArmArtist(ax, self.MA[0], self.MB[0], ghost=True)
        self.arm = ArmArtist(ax, self.MA[0], self.MB[0], gap=False, fontsize=fontsize)
        self.box = ax.text(0.02, 0.98, "", transform=ax.transAxes, ha="left", va="top", fontsize=fontsize - 1,
                           zorder=9, bbox=dict(fc="white", ec=COLORS["grey"], alpha=0.9))
        ax.legend(loc="lower right", fontsize=fontsize - 2)
        self.dynamic = sorted([self.ghost.B.patch, self.ghost.A.patch] + self.arm.artists() + [self.box, self.title],
                              key=lambda a: a.get_zorder())     # stable: the ghost under the arm

    def pose(self, x):
        """``(M_A, M_B, k, f)`` at ``x``: ``k`` steps done, the fraction ``f`` of step ``k + 1``.

        Parameters
        ----------
        x : float
            Position in the construction, clipped to ``[1, 7]`` (1: the start, 7: finished).

        Returns
        -------
        M_A : ndarray, shape (3, 3)
            World matrix of the forearm at ``x``.
        M_B : ndarray, shape (3, 3)
            World matrix of the upper arm at ``x``.
        k : int
            Number of steps done, ``floor(x)``.
        f : float
            Fraction of step ``k + 1`` done, in ``[0, 1)`` (0 after the last step).
        """
        n = len(self.steps)
        x = float(np.clip(x, 1.0, n))
        k = int(np.floor(x + 1e-9))
        f = x - k
        if k >= n or f < 1e-9:
            return self.MA[k - 1], self.MB[k - 1], k, 0.0
        a, b = self.steps[k].partial(f)
        return a @ self.MA[k - 1], b @ self.MB[k - 1], k, f

    def show(self, x):
        """Pose every artist for the value ``x``; returns :meth:`pose`'s ``(M_A, M_B, k, f)``.

        Parameters
        ----------
        x : float
            Position in the construction, clipped to ``[1, 7]``.

        Returns
        -------
        M_A : ndarray, shape (3, 3)
            World matrix of the forearm at ``x``.
        M_B : ndarray, shape (3, 3)
            World matrix of the upper arm at ``x``.
        k : int
            Number of steps done.
        f : float
            Fraction of the next step done.
        """
        M_A, M_B, k, f = self.pose(x)
        self.arm.update_matrices(M_A, M_B)
        before = k - 1 if f else max(k - 2, 0)          # the pose before the step on screen
        self.ghost.update_matrices(self.MA[before], self.MB[before])
        shown = self.steps[k] if f else self.steps[k - 1]
        self.title.set_text(f"step {shown.number}: {shown.caption}" + (f" ({100 * f:.0f}%)" if f else ""))
        labA = [s.label for s in self.steps[:k] if "A" in s.moves][::-1]
        labB = [s.label for s in self.steps[:k] if "B" in s.moves][::-1]
        self.box.set_text(f"after step {k}:\nA: $" + (" ".join(labA) or "I") + "$\nB: $"
                          + (" ".join(labB) or "I") + "$")
        return M_A, M_B, k, f


def _arm_steps_schedule(n_steps, frames_per_step, hold):
    """Values of x for an animation: each step from 0 to 1 in ``frames_per_step`` frames,
    the finished step held ``hold`` extra frames."""
    xs = [1.0] * (1 + hold)
    for k in range(1, n_steps):
        xs += [k + s for s in np.linspace(0, 1, frames_per_step + 1)[1:-1]] + [k + 1.0] * (1 + hold)
    return xs


def _arm_steps_figure(T, u, v, size, dpi):
    use_style()
    fig = Figure(figsize=size, dpi=dpi, layout="constrained")
    FigureCanvasAgg(fig)
    return fig, ArmStepsScene(fig.add_subplot(), T, u, v)


def arm_steps_animation(T, u, v, frames_per_step=3, hold=1, size=(7.0, 5.2), dpi=100, interval=220):
    """The construction as a ``matplotlib.animation.FuncAnimation``; the same picture as :func:`arm_steps_png`.

    For slides and :func:`kinlab.plotting.animation_html`. Each step plays from 0 to its
    full amount in ``frames_per_step`` frames and is then held for ``hold`` frames; the
    animation keeps its :class:`ArmStepsScene` as ``anim.scene``. For a notebook,
    :func:`arm_steps_png` is much faster (it redraws only the arm).

    Parameters
    ----------
    T : array_like, shape (2,)
        Shoulder position of the finished arm.
    u : float
        Shoulder angle of the finished arm [rad].
    v : float
        Elbow angle of the finished arm [rad].
    frames_per_step : int, default: 3
        Frames over which each step plays.
    hold : int, default: 1
        Frames showing the start, and extra frames holding each finished step.
    size : tuple of float, default: (7.0, 5.2)
        Figure ``(width, height)`` in inches.
    dpi : float, default: 100
        Figure resolution.
    interval : float, default: 220
        Milliseconds per frame.

    Returns
    -------
    matplotlib.animation.FuncAnimation
        The animation (its figure outside pyplot, so never shown as a still), with the
        scene as ``anim.scene``.
    """
    fig, scene = _arm_steps_figure(T, u, v, size, dpi)
    xs = [1.0] * hold
    for k in range(1, len(scene.steps)):
        xs += [k + s for s in np.linspace(0, 1, frames_per_step + 1)[1:]] + [k + 1.0] * hold
    scene.show(1.0)
    freeze_layout(fig)      # a fixed layout: saving then draws each frame once, not twice

    def frame(i):
        """Show animation frame ``i``.

        Parameters
        ----------
        i : int
            Frame index.

        Returns
        -------
        list of matplotlib.artist.Artist
            The scene's changed artists.
        """
        scene.show(xs[i])
        return scene.dynamic

    anim = FuncAnimation(fig, frame, frames=len(xs), interval=interval, blit=False)
    anim.scene = scene
    return anim


def arm_steps_png(T, u, v, frames_per_step=4, step_ms=180, hold_ms=1200, size=(7.0, 5.2), dpi=100):
    """The seven construction steps as an animated PNG (plays anywhere, no JavaScript).

    The same picture as the step slider of :class:`kinlab.widgets.ArmStepsExplorer`:
    each step moves in ``frames_per_step`` frames of ``step_ms`` milliseconds and the
    finished step is held for ``hold_ms``. Only the arm, its ghost, the title and the
    matrix box are redrawn per frame (:class:`~kinlab.plotting.blit.BlitRecorder`).

    Parameters
    ----------
    T : array_like, shape (2,)
        Shoulder position of the finished arm.
    u, v : float
        Knobs of the finished arm, radians.
    frames_per_step : int, default: 4
        Frames over which each step moves.
    step_ms : float, default: 180
        Milliseconds per moving frame.
    hold_ms : float, default: 1200
        Milliseconds for which the start and each finished step are shown.
    size : tuple of float, default: (7.0, 5.2)
        Figure ``(width, height)`` in inches.
    dpi : float, default: 100
        Resolution of the frames.

    Returns
    -------
    bytes
        The APNG; show it with ``IPython.display.Image(data=png, format="png")``.
    """
    fig, scene = _arm_steps_figure(T, u, v, size, dpi)
    scene.show(7.0)                     # lay out with the longest texts in place
    rec = BlitRecorder(fig, scene.dynamic)
    frames, durations = [], []
    for x in _arm_steps_schedule(len(scene.steps), frames_per_step, 0):
        scene.show(x)
        frames.append(rec.frame())
        durations.append(hold_ms if abs(x - round(x)) < 1e-9 else step_ms)
    return apng_bytes(frames, durations)


def arm_poses_figure(poses, titles, ncols=3, size=None, limits=None, ghost=None, frames=False, suptitle=None,
                     legend=True):
    """Small multiples of arm poses given by matrices.

    Each panel marks an elbow gap, when there is one, with a dotted line and its length.
    Returns ``(fig, axes, artists)``.

    Parameters
    ----------
    poses : sequence of tuple (M_A, M_B)
        World matrices, shape (3, 3) each, of the forearm and the upper arm of each panel.
    titles : sequence of str
        Panel titles, one per pose.
    ncols : int, default: 3
        Panels per row (fewer when there are fewer poses).
    size : tuple of float, optional
        Figure ``(width, height)`` in inches; default fitted to the limits.
    limits : (xlim, ylim), optional
        Shared limits (default: fitted to all poses).
    ghost : (M_A, M_B), optional
        A reference pose drawn dashed in every panel.
    frames : bool, default: False
        Draw the upper-arm and forearm frames (see :class:`ArmArtist`).
    suptitle : str, optional
        Title of the figure.
    legend : bool, default: True
        One legend below the panels.

    Returns
    -------
    fig : matplotlib.figure.Figure
        The figure (made with pyplot).
    axes : ndarray of matplotlib.axes.Axes
        The panels in use, flattened, one per pose.
    artists : list of ArmArtist
        The arm of each panel (not the ghosts).
    """
    use_style()
    n = len(poses)
    nrows, ncols = _grid(n, ncols)
    if limits is None:
        MA = np.stack([np.asarray(a, float) for a, _ in poses] + ([ghost[0]] if ghost else []))
        MB = np.stack([np.asarray(b, float) for _, b in poses] + ([ghost[1]] if ghost else []))
        limits = arm_limits(MA, MB)
    size = size or _panel_size(limits, nrows, ncols, extra_h=0.3 + 0.5 * legend + 0.5 * bool(suptitle))
    fig, axes = plt.subplots(nrows, ncols, figsize=size, sharex=True, sharey=True, squeeze=False)
    axes = axes.ravel()
    artists = []
    for k, ((M_A, M_B), title) in enumerate(zip(poses, titles)):
        ax = axes[k]
        if ghost is not None:
            ArmArtist(ax, *ghost, ghost=True)
        artists.append(ArmArtist(ax, M_A, M_B, frames=frames, legend_labels=(k == 0)))
        setup_2d(ax, *limits, title=title, xlabel=f"x [{UNITS}]" if k >= (nrows - 1) * ncols else "",
                 ylabel=f"y [{UNITS}]" if k % ncols == 0 else "")
    for ax in axes[n:]:
        ax.set_axis_off()
    if legend:
        fig.legend(*axes[0].get_legend_handles_labels(), loc="outside lower center", ncols=3, fontsize=12)
    if suptitle:
        fig.suptitle(suptitle)
    return fig, axes[:n], artists


def arm_overlay_figure(M_A, M_B, highlight=None, wall_x=None, target=None, title=None, size=(8.0, 6.0),
                       limits=None, highlight_label="highlighted poses", path_label="path of the hand end e"):
    """Many poses ``M_A, M_B (N, 3, 3)`` drawn on one axes, faint, with the path of the hand end.

    ``highlight`` (N bools) draws those poses in vermillion (e.g. the ones inside a wall);
    ``wall_x`` draws a wall filling ``x >= wall_x``; ``target`` marks a point (e.g. a hip).
    Returns ``(fig, ax)``.

    Parameters
    ----------
    M_A : array_like, shape (N, 3, 3)
        World matrices of the forearm A.
    M_B : array_like, shape (N, 3, 3)
        World matrices of the upper arm B.
    highlight : array_like of bool, shape (N,), optional
        Poses drawn in vermillion, their hand ends marked.
    wall_x : float, optional
        Draw a hatched wall filling ``x >= wall_x`` (the x limits are extended to show
        at least 0.5 of it).
    target : array_like, shape (2,), optional
        A point marked with a green cross.
    title : str, optional
        Axes title.
    size : tuple of float, default: (8.0, 6.0)
        Figure ``(width, height)`` in inches.
    limits : (xlim, ylim), optional
        Axis limits (default: :func:`arm_limits` of all poses).
    highlight_label : str, default: "highlighted poses"
        Legend label of the highlighted hand ends.
    path_label : str, default: "path of the hand end e"
        Legend label of the hand end's path.

    Returns
    -------
    fig : matplotlib.figure.Figure
        The figure (made with pyplot).
    ax : matplotlib.axes.Axes
        Its axes.
    """
    use_style()
    M_A, M_B = np.asarray(M_A, float), np.asarray(M_B, float)
    A, B = _arm.pose_pieces(M_A, M_B)
    hl = np.zeros(len(A), bool) if highlight is None else np.asarray(highlight, bool)
    fig, ax = plt.subplots(figsize=size)
    limits = limits or arm_limits(M_A, M_B)
    for k in range(len(A)):
        c = ARM_COLORS["gap"] if hl[k] else ARM_COLORS["A"]
        ax.add_patch(Polygon(A[k], closed=True, fc=to_rgba(c, 0.10), ec=to_rgba(c, 0.55), lw=1.0, zorder=3))
        ax.add_patch(Polygon(B[k], closed=True, fc=to_rgba(ARM_COLORS["B"], 0.05),
                             ec=to_rgba(ARM_COLORS["B"], 0.35), lw=1.0, zorder=2))
    end = transform_points(M_A, _arm.e)
    ax.plot(end[:, 0], end[:, 1], color=COLORS["black"], lw=2.0, zorder=5, label=path_label)
    if hl.any():
        ax.plot(end[hl, 0], end[hl, 1], "o", color=ARM_COLORS["gap"], ms=5, zorder=6, label=highlight_label)
    if wall_x is not None:
        (x0, x1), (y0, y1) = limits
        x1 = max(x1, wall_x + 0.5)
        limits = ((x0, x1), (y0, y1))
        ax.axvspan(wall_x, x1, color=COLORS["grey"], alpha=0.35, zorder=1, hatch="//", label="wall")
        ax.axvline(wall_x, color=COLORS["black"], lw=2.5, zorder=1)
    if target is not None:
        ax.plot(*np.asarray(target, float), marker="X", ms=15, color=COLORS["green"], ls="none", zorder=7,
                label="target")
    setup_2d(ax, *limits, title=title)
    ax.legend(loc="best", fontsize=11)
    return fig, ax


def workspace_figure(T=(0.0, 0.0), n=41, example=None, size=(11.0, 6.6)):
    """Where the hand end can go: ``e`` for an ``n x n`` grid of ``(u, v)``, and the reach circles.

    The two circles of radius ``|L1 - L2|`` and ``L1 + L2`` about the shoulder bound the
    workspace. ``example = [(u1, v1), (u2, v2), ...]`` draws those poses on top (e.g. the
    two elbow solutions that reach the same point). Returns ``(fig, ax)``.

    Parameters
    ----------
    T : array_like, shape (2,), default: (0.0, 0.0)
        Shoulder position.
    n : int, default: 41
        Grid points per knob, ``u`` and ``v`` each evenly spaced over ``[-pi, pi]``.
    example : sequence of tuple (u, v), optional
        Poses drawn as shoulder-elbow-hand polylines, angles in radians (shown in degrees
        in the legend).
    size : tuple of float, default: (11.0, 6.6)
        Figure ``(width, height)`` in inches.

    Returns
    -------
    fig : matplotlib.figure.Figure
        The figure (made with pyplot).
    ax : matplotlib.axes.Axes
        Its axes.
    """
    use_style()
    T = np.asarray(T, float)
    g = np.linspace(-np.pi, np.pi, n)
    U, V = np.meshgrid(g, g, indexing="ij")
    E = _arm.end_effector(T, U, V).reshape(-1, 2)
    fig, ax = plt.subplots(figsize=size)
    ax.plot(E[:, 0], E[:, 1], ".", ms=3, color=COLORS["grey"], label=f"hand end e, {n}x{n} grid of (u, v)")
    L1, L2 = _arm.UPPER_LENGTH, _arm.FOREARM_LENGTH
    rings = [(L1 + L2, "-", rf"reach $L_1 + L_2 = {L1 + L2:g}$"),
             (abs(L1 - L2), "--", rf"$|L_1 - L_2| = {abs(L1 - L2):g}$")]
    for rad, ls, lab in rings:
        ax.add_patch(Circle(T, rad, fill=False, ec=COLORS["green"], lw=2.0, ls=ls, label=lab, zorder=4))
    colors = [COLORS["blue"], COLORS["purple"], COLORS["orange"], COLORS["sky"]]
    for k, (u, v) in enumerate(example or []):
        J = _arm.joint_positions(T, u, v)
        ax.plot(J[:, 0], J[:, 1], "-o", color=colors[k % len(colors)], lw=3, ms=7, zorder=5,
                label=f"u = {np.rad2deg(u):.1f}°, v = {np.rad2deg(v):.1f}°")
    R = L1 + L2 + 0.4
    setup_2d(ax, (T[0] - R, T[0] + R), (T[1] - R, T[1] + R), title="Workspace of the two-link arm")
    ax.legend(loc="upper left", fontsize=10, bbox_to_anchor=(1.0, 1.0))
    return fig, ax


def _draw_shape_sequence(ax, shape, matrices, marks, color, names=None, numbers=True):
    """Draw ``shape`` and its images after M_k, M_{k-1} M_k, ... (right-most first).

    The intermediate shapes get darker in the order the matrices act and carry that
    order as a number (with the matrix just applied when ``names`` are given); the
    result is drawn solid. Returns the product.
    """
    shape = np.asarray(shape, float)
    n = len(matrices)
    PolygonArtist(ax, shape, color=COLORS["grey"], alpha=0.15, ls="--", lw=1.5, zorder=2, label="start")
    M = np.eye(3)
    tracks = [] if marks is None else [[np.asarray(m, float)] for m in marks]
    order = list(range(n))[::-1]                     # index of the matrix applied at each step
    for j, Mj in enumerate(reversed(matrices)):
        M = np.asarray(Mj, float) @ M
        last = j == n - 1
        pts = transform_points(M, shape)
        shade = 0.06 + 0.16 * (j + 1) / n            # later steps darker
        PolygonArtist(ax, pts, color=color, alpha=0.55 if last else shade,
                      ls="-" if last else ":", lw=2.2 if last else 1.4, zorder=3 if last else 2,
                      label="result" if last else ("after each matrix (numbered in order)" if j == 0 else None))
        if numbers and n > 1:
            name = names[order[j]] if names is not None else None
            text = f"{j + 1}" if name is None else rf"{j + 1}: ${name}$"
            ax.text(*pts.mean(axis=0), text, ha="center", va="center", fontsize=12, zorder=8,
                    color="k" if not last else "white", fontweight="bold",
                    bbox=dict(boxstyle="round,pad=0.15", fc=to_rgba("white" if not last else color, 0.85),
                              ec=color, lw=1.0))
        for t, m in zip(tracks, marks or []):
            t.append(transform_points(M, np.asarray(m, float)))
    for t in tracks:
        t = np.array(t)
        ax.plot(t[:, 0], t[:, 1], "-o", color=COLORS["black"], lw=1.3, ms=5, zorder=6)
        ax.plot(*t[-1], "o", color=COLORS["vermillion"], ms=9, zorder=7, gid="mark-end")
    return M


def shape_steps_figure(shape, sequences, titles, marks=None, ncols=3, size=None, limits=None, colors=None,
                       suptitle=None, names=None, numbers=True):
    """Small multiples of a 2-D shape under products of matrices.

    Parameters
    ----------
    shape : array_like, shape (n, 2)
        E.g. :data:`F_SHAPE`.
    sequences : list of lists of (3, 3)
        Panel ``k`` applies the product ``M1 @ M2 @ ... @ Mm`` of ``sequences[k]``; the
        figure draws the shape after each factor, **right-most first**, so the order in
        which a column-vector product acts is visible.
    titles : sequence of str
        Panel titles.
    marks : list of (2,) points, optional
        Points whose path (after each factor) is drawn, e.g. the origin or a pivot.
    ncols : int, default: 3
        Panels per row (fewer when there are fewer sequences).
    size : tuple of float, optional
        Figure ``(width, height)`` in inches; default fitted to the limits.
    limits : (xlim, ylim), optional
        Shared limits; default the bounding box of every shape drawn, the marks and the
        origin, grown by 0.4.
    colors : sequence of colours, optional
        Colour of each panel's shapes (cycled); default blue, vermillion, green, purple.
    suptitle : str, optional
        Title of the figure.
    names : list of lists of str, optional
        Mathtext names of the factors of each sequence (``["M_1", ..., "M_6"]``, without
        dollars): each intermediate shape is then labelled "k: M_j", the k-th matrix to act.
    numbers : bool, default: True
        Number the intermediate shapes in the order the matrices act (they also get
        darker in that order).

    Returns
    -------
    fig : matplotlib.figure.Figure
        The figure (made with pyplot).
    axes : ndarray of matplotlib.axes.Axes
        The panels in use, flattened, one per sequence.
    finals : list of ndarray, shape (3, 3)
        ``finals[k]`` is the product of panel ``k``.
    """
    use_style()
    n = len(sequences)
    nrows, ncols = _grid(n, ncols)
    pts = [np.asarray(shape, float)]
    for seq in sequences:
        M = np.eye(3)
        for Mj in reversed(seq):
            M = np.asarray(Mj, float) @ M
            pts.append(transform_points(M, shape))
            if marks:
                pts.append(transform_points(M, np.asarray(marks, float)))
    if limits is None:
        P = np.concatenate(pts + ([np.asarray(marks, float)] if marks else []) + [np.zeros((1, 2))])
        lo, hi = P.min(0) - 0.4, P.max(0) + 0.4
        limits = ((lo[0], hi[0]), (lo[1], hi[1]))
    size = size or _panel_size(limits, nrows, ncols, panel_w=4.4, extra_h=0.6 + 0.35 * bool(suptitle))
    fig, axes = plt.subplots(nrows, ncols, figsize=size, sharex=True, sharey=True, squeeze=False)
    axes = axes.ravel()
    colors = colors or [COLORS["blue"], COLORS["vermillion"], COLORS["green"], COLORS["purple"]]
    finals = []
    for k, seq in enumerate(sequences):
        finals.append(_draw_shape_sequence(axes[k], shape, seq, marks, colors[k % len(colors)],
                                           names=None if names is None else names[k], numbers=numbers))
    for k, title in enumerate(titles):
        setup_2d(axes[k], *limits, title=title, xlabel=f"x [{UNITS}]" if k >= (nrows - 1) * ncols else "",
                 ylabel=f"y [{UNITS}]" if k % ncols == 0 else "")
    seen = {}
    for ax in axes[:n]:                          # one legend for every panel, each label once
        for h, lab in zip(*ax.get_legend_handles_labels()):
            seen.setdefault(lab, h)
    order = sorted(seen, key=lambda lab: ("start", "after", "result").index(lab.split()[0]) if lab.split()[0] in
                   ("start", "after", "result") else 3)
    fig.legend([seen[lab] for lab in order], order, loc="outside lower center", ncols=3, fontsize=11)
    for ax in axes[n:]:
        ax.set_axis_off()
    if suptitle:
        fig.suptitle(suptitle)
    return fig, axes[:n], finals


def points_directions_figure(M, point, direction, size=(12.5, 5.2)):
    """A point (w = 1) and a direction (w = 0) before and after the transform ``M`` (3x3).

    Left: the point P and the direction d drawn from P. Right: ``M P`` and ``M d`` (w = 0,
    correct) drawn from ``M P``, and, dashed, d transformed as if it were a point
    (w = 1), which picks up the translation. Returns ``(fig, axes, values)`` with the
    transformed point and both versions of the direction.

    Parameters
    ----------
    M : array_like, shape (3, 3)
        Homogeneous 2-D transform.
    point : array_like, shape (2,)
        The point P.
    direction : array_like, shape (2,)
        The direction d.
    size : tuple of float, default: (12.5, 5.2)
        Figure ``(width, height)`` in inches.

    Returns
    -------
    fig : matplotlib.figure.Figure
        The figure (made with pyplot).
    axes : ndarray of matplotlib.axes.Axes, shape (2,)
        The "before" and "after" panels.
    values : dict
        ``"MP"``: the transformed point; ``"Md (w=0)"``: the direction transformed as a
        direction; ``"Md (w=1)"``: as a point (wrong). Each an ndarray, shape (2,).
    """
    use_style()
    M = np.asarray(M, float)
    P = np.asarray(point, float)
    d = np.asarray(direction, float)
    P2 = transform_points(M, P)
    d_ok = transform_vectors(M, d)
    d_bad = transform_points(M, d)
    fig, axes = plt.subplots(1, 2, figsize=size, sharex=True, sharey=True)
    ax = axes[0]
    ax.plot(*P, "o", color=COLORS["blue"], ms=10, label="point P (w = 1)")
    ArrowArtist(ax, P, d, color=COLORS["green"], label="direction d (w = 0), drawn at P")
    ax = axes[1]
    ax.plot(*P, "o", color=COLORS["grey"], ms=8, alpha=0.5)
    ArrowArtist(ax, P, d, color=COLORS["grey"], lw=1.5)
    ax.plot(*P2, "o", color=COLORS["blue"], ms=10, label="M P")
    ArrowArtist(ax, P2, d_ok, color=COLORS["green"], label="M d with w = 0 (right)")
    ArrowArtist(ax, P2, d_bad, color=COLORS["vermillion"], ls="--", label="M d with w = 1 (wrong)")
    pts = np.array([P, P + d, P2, P2 + d_ok, P2 + d_bad, [0.0, 0.0]])
    lo, hi = pts.min(0) - 0.6, pts.max(0) + 0.6
    setup_2d(axes[0], (lo[0], hi[0]), (lo[1], hi[1]), title="before")
    setup_2d(axes[1], (lo[0], hi[0]), (lo[1], hi[1]), title="after M (rotate, then translate)", ylabel="")
    for ax in axes:
        h, lab = ax.get_legend_handles_labels()
        h = [Line2D([], [], color=x.get_edgecolor(), ls=x.get_linestyle(), lw=2.5)
             if not isinstance(x, Line2D) else x for x in h]
        ax.legend(h, lab, loc="upper left", fontsize=10)
    return fig, axes, {"MP": P2, "Md (w=0)": d_ok, "Md (w=1)": d_bad}
