"""Planar chains for the IK figures: links and joints, the reachable region, targets."""

from __future__ import annotations

import numpy as np
from matplotlib.patches import Wedge

from .style import COLORS

__all__ = ["setup_plane", "ChainArtist", "draw_chain", "draw_reach", "TargetArtist", "draw_target",
           "plot_ik_convergence"]


def setup_plane(ax, lim=4.0, title=None, xlabel="x", ylabel="y"):
    """Square, equal-aspect axes spanning ``[-lim, lim]`` (or ``((x0, x1), (y0, y1))``)."""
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
        P = np.asarray(points, dtype=float)
        self.links.set_data(P[:, 0], P[:, 1])
        if self.joints is not None:
            self.joints.set_data(P[:-1, 0], P[:-1, 1])
        if self.end is not None:
            self.end.set_data([P[-1, 0]], [P[-1, 1]])
        return self


def draw_chain(ax, points, **kwargs):
    """Draw a planar chain; see :class:`ChainArtist`."""
    return ChainArtist(ax, points, **kwargs)


def draw_reach(ax, l1, l2, base=(0.0, 0.0), color=COLORS["green"], alpha=0.12, label="reachable"):
    """Shade the ring a two-link arm can reach: ``|l1 - l2| <= distance <= l1 + l2``."""
    ring = Wedge(tuple(base), l1 + l2, 0, 360, width=(l1 + l2) - abs(l1 - l2), facecolor=color, alpha=alpha,
                 edgecolor=color, lw=1.0, label=label, zorder=1)
    ax.add_patch(ring)
    return ring


class TargetArtist:
    """A target marker, and a dashed line to the point actually reached when they differ."""

    def __init__(self, ax, target, reached=None, color=COLORS["vermillion"], label="target"):
        t = np.asarray(target, dtype=float)
        (self.marker,) = ax.plot([t[0]], [t[1]], "x", color=color, ms=12, mew=3, label=label, zorder=5)
        (self.miss,) = ax.plot([], [], ":", color=color, lw=2, zorder=5)
        self.update(target, reached)

    def update(self, target, reached=None):
        t = np.asarray(target, dtype=float)
        self.marker.set_data([t[0]], [t[1]])
        if reached is None or np.allclose(reached, t):
            self.miss.set_data([], [])
        else:
            r = np.asarray(reached, dtype=float)
            self.miss.set_data([t[0], r[0]], [t[1], r[1]])
        return self


def draw_target(ax, target, reached=None, **kwargs):
    """Mark an IK target; see :class:`TargetArtist`."""
    return TargetArtist(ax, target, reached, **kwargs)


def plot_ik_convergence(ax, history, labels=None, title="Distance to the target", colors=None, legend=True):
    """Error against iteration (log scale) for each run of an iterative IK solver.

    ``history`` is ``IKResult.history``: ``(iterations + 1, runs...)``. ``colors``: one
    per run (to match a drawing of the chains); ``legend``: draw one when ``labels`` are
    given.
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
