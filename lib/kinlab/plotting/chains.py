"""Planar chains for the IK figures: links and joints, the reachable region, targets."""

from __future__ import annotations

import numpy as np
from matplotlib.patches import Wedge

from .style import COLORS

__all__ = ["setup_plane", "ChainArtist", "draw_chain", "draw_reach", "TargetArtist", "draw_target",
           "plot_ik_convergence"]


def setup_plane(ax, lim=4.0, title=None, xlabel="x", ylabel="y"):
    """Square, equal-aspect axes spanning ``[-lim, lim]`` (or ``((x0, x1), (y0, y1))``).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The 2-D axes to set up.
    lim : float or array_like, shape (2, 2)
        Half-width of both axes, or the limits ``((x0, x1), (y0, y1))``.
    title : str, optional
        Title of the axes.
    xlabel, ylabel : str
        Axis labels.

    Returns
    -------
    matplotlib.axes.Axes
        ``ax``.
    """
    L = np.asarray(lim, dtype=float)
    if L.ndim == 0:
        L = np.array([[-lim, lim], [-lim, lim]], dtype=float)
    ax.set_xlim(*L[0])
    ax.set_ylim(*L[1])
    ax.set_aspect("equal")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    return ax


class ChainArtist:
    """A planar chain drawn as links with joint dots; ``update(points)`` moves it.

    ``points (n + 1, 2)``: the base, the joints, the end effector (as returned by
    :func:`kinlab.ik.planar_chain_points`). ``joints=False`` draws the links only,
    ``end=False`` leaves out the end-effector dot.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The 2-D axes to draw into.
    points : array_like, shape (n + 1, 2)
        The base, the joints and the end effector, in order.
    color : color
        Colour of the links and of the joint-dot edges.
    lw : float
        Line width of the links; the dots are sized from it.
    label : str, optional
        Legend label of the links.
    alpha : float
        Opacity of links and dots.
    ls : str
        Line style (format string) of the links.
    end : bool
        Draw a dot at the end effector.
    joints : bool
        Draw white dots at the base and the joints (every point but the last).
    end_color : color, optional
        Colour of the end-effector dot (default ``color``).
    zorder : float
        Z-order of the links; the dots are one above.

    Attributes
    ----------
    links : matplotlib.lines.Line2D
        The polyline through all points.
    joints : matplotlib.lines.Line2D or None
        The joint dots (``None`` if ``joints=False``).
    end : matplotlib.lines.Line2D or None
        The end-effector dot (``None`` if ``end=False``).
    """

    def __init__(self, ax, points, color=COLORS["blue"], lw=6.0, label=None, alpha=1.0, ls="-", end=True,
                 joints=True, end_color=None, zorder=3):
        P = np.asarray(points, dtype=float)
        (self.links,) = ax.plot(P[:, 0], P[:, 1], ls, color=color, lw=lw, alpha=alpha, label=label,
                                solid_capstyle="round", zorder=zorder)
        self.joints = None
        if joints:
            (self.joints,) = ax.plot(P[:-1, 0], P[:-1, 1], "o", color="white", mec=color, mew=2,
                                     ms=max(5.0, lw + 2), alpha=alpha, zorder=zorder + 1)
        self.end = None
        if end:
            (self.end,) = ax.plot([P[-1, 0]], [P[-1, 1]], "o", color=end_color or color, ms=max(5.0, lw + 1),
                                  alpha=alpha, zorder=zorder + 1)

    def update(self, points):
        """Move the chain to new points.

        Parameters
        ----------
        points : array_like, shape (n + 1, 2)
            The base, the joints and the end effector, in order.

        Returns
        -------
        ChainArtist
            ``self``, updated in place.
        """
        P = np.asarray(points, dtype=float)
        self.links.set_data(P[:, 0], P[:, 1])
        if self.joints is not None:
            self.joints.set_data(P[:-1, 0], P[:-1, 1])
        if self.end is not None:
            self.end.set_data([P[-1, 0]], [P[-1, 1]])
        return self

    def artists(self):
        """Every matplotlib artist :meth:`update` moves (to blit them).

        Returns
        -------
        list of matplotlib.artist.Artist
            The links, then the joint and end-effector dots that were drawn.
        """
        return [a for a in (self.links, self.joints, self.end) if a is not None]


def draw_chain(ax, points, **kwargs):
    """Draw a planar chain; see :class:`ChainArtist`.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The 2-D axes to draw into.
    points : array_like, shape (n + 1, 2)
        The base, the joints and the end effector (e.g. from
        :func:`kinlab.ik.planar_chain_points`).
    **kwargs
        Passed to :class:`ChainArtist` (``color``, ``lw``, ``label``, ``alpha``, ``ls``,
        ``end``, ``joints``, ``end_color``, ``zorder``).

    Returns
    -------
    ChainArtist
        The chain drawn; ``update(points)`` moves it.
    """
    return ChainArtist(ax, points, **kwargs)


def draw_reach(ax, l1, l2, base=(0.0, 0.0), color=COLORS["green"], alpha=0.12, label="reachable"):
    """Shade the ring a two-link arm can reach: ``|l1 - l2| <= distance <= l1 + l2``.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The 2-D axes to draw into.
    l1, l2 : float
        Lengths of the two links.
    base : array_like, shape (2,)
        Centre of the ring (the shoulder).
    color : color
        Face and edge colour.
    alpha : float
        Opacity.
    label : str
        Legend label.

    Returns
    -------
    matplotlib.patches.Wedge
        The ring patch, added to ``ax``.
    """
    ring = Wedge(tuple(base), l1 + l2, 0, 360, width=(l1 + l2) - abs(l1 - l2), facecolor=color, alpha=alpha,
                 edgecolor=color, lw=1.0, label=label, zorder=1)
    ax.add_patch(ring)
    return ring


class TargetArtist:
    """A target marker, and a dotted line to the point actually reached when they differ.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The 2-D axes to draw into.
    target : array_like, shape (2,)
        The target point (a cross).
    reached : array_like, shape (2,), optional
        The point the end effector reached; a dotted line joins it to the target unless
        they coincide (``np.allclose``).
    color : color
        Colour of the cross and of the line.
    label : str
        Legend label of the cross.

    Attributes
    ----------
    marker : matplotlib.lines.Line2D
        The cross at the target.
    miss : matplotlib.lines.Line2D
        The line from the target to the point reached (empty when there is none).
    """

    def __init__(self, ax, target, reached=None, color=COLORS["vermillion"], label="target"):
        t = np.asarray(target, dtype=float)
        (self.marker,) = ax.plot([t[0]], [t[1]], "x", color=color, ms=12, mew=3, label=label, zorder=5)
        (self.miss,) = ax.plot([], [], ":", color=color, lw=2, zorder=5)
        self.update(target, reached)

    def update(self, target, reached=None):
        """Move the target and the point reached.

        Parameters
        ----------
        target : array_like, shape (2,)
            The target point.
        reached : array_like, shape (2,), optional
            The point reached; ``None`` (or equal to ``target``) hides the line.

        Returns
        -------
        TargetArtist
            ``self``, updated in place.
        """
        t = np.asarray(target, dtype=float)
        self.marker.set_data([t[0]], [t[1]])
        if reached is None or np.allclose(reached, t):
            self.miss.set_data([], [])
        else:
            r = np.asarray(reached, dtype=float)
            self.miss.set_data([t[0], r[0]], [t[1], r[1]])
        return self

    def artists(self):
        """Every matplotlib artist :meth:`update` moves (to blit them).

        Returns
        -------
        list of matplotlib.artist.Artist
            The cross and the line to the point reached.
        """
        return [self.marker, self.miss]


def draw_target(ax, target, reached=None, **kwargs):
    """Mark an IK target; see :class:`TargetArtist`.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The 2-D axes to draw into.
    target : array_like, shape (2,)
        The target point.
    reached : array_like, shape (2,), optional
        The point the end effector reached.
    **kwargs
        Passed to :class:`TargetArtist` (``color``, ``label``).

    Returns
    -------
    TargetArtist
        The marker drawn; ``update(target, reached)`` moves it.
    """
    return TargetArtist(ax, target, reached, **kwargs)


def plot_ik_convergence(ax, history, labels=None, title="Distance to the target", colors=None, legend=True):
    """Error against iteration (log scale) for each run of an iterative IK solver.

    ``history`` is ``IKResult.history``: ``(iterations + 1, runs...)``. ``colors``: one
    per run (to match a drawing of the chains); ``legend``: draw one when ``labels`` are
    given.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes to draw into (its y axis is set to log scale).
    history : array_like, shape (iterations + 1, ...)
        Distance to the target after each iteration; the trailing axes (the runs) are
        flattened, one line per run. Values are clipped below at ``1e-16``.
    labels : sequence of str, optional
        One legend label per run.
    title : str
        Title of the axes.
    colors : sequence of color, optional
        One colour per run (default: the colour cycle).
    legend : bool
        Draw a legend (only when ``labels`` are given).

    Returns
    -------
    list of matplotlib.lines.Line2D
        One line per run.
    """
    H = np.asarray(history, dtype=float).reshape(len(history), -1)
    lines = []
    for k in range(H.shape[1]):
        style = {} if colors is None else {"color": colors[k]}
        (ln,) = ax.semilogy(np.arange(H.shape[0]), np.maximum(H[:, k], 1e-16),
                            label=None if labels is None else labels[k], **style)
        lines.append(ln)
    ax.set_xlabel("iteration")
    ax.set_ylabel("distance to target")
    ax.set_title(title)
    if labels is not None and legend:
        ax.legend()
    return lines
