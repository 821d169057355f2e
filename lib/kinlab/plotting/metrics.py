"""Evaluation functions (notebook 11): distance matrices as heat maps with transition
candidates, and foot-contact timelines."""

from __future__ import annotations

import numpy as np

from .style import COLORS, legend_outside

__all__ = ["plot_distance_matrix", "plot_contacts"]


def plot_distance_matrix(ax, D, title="Distance matrix", label="distance", candidates=None, fps=None,
                         a_name="clip a", b_name="clip b", cmap="viridis", max_marks=30, colorbar="right",
                         equal=True, legend="below"):
    """A distance matrix as a heat map; ``D[i, j]`` at row ``i`` (down) and column ``j``.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes to draw into (its colour bar is added to ``ax.figure``).
    D : array_like, shape (Na, Nb)
        Distances from each frame of clip a (rows) to each frame of clip b (columns).
    title : str
        Title of the axes.
    label : str
        The colour bar's label: say exactly what the numbers are, with units
        (``"sum of squared angles [rad²]"``, ``"[m²]"``, ...).
    candidates : kinlab.metrics.TransitionCandidates, optional
        The best ``max_marks`` of them ringed (a white ring inside a black one: visible on
        any colour), the best one marked with a large white star.
    fps : float, optional
        Label the axes in seconds instead of frames.
    a_name, b_name : str
        Names of the two clips, for the y (rows) and x (columns) axis labels.
    cmap : str or matplotlib.colors.Colormap
        Colour map of the heat map.
    max_marks : int
        At most this many candidates are ringed.
    colorbar : {"right", "below"} or False
        Where the colour bar goes; ``False`` draws none.
    equal : bool
        The same scale on both axes (with ``fps``: one second is as long across as down),
        so that a 4 s by 1 s matrix is drawn four times as tall as it is wide.
    legend : {"below", "right", "figure"} or None
        Where the candidates' legend goes, if there are candidates: outside the axes, or
        (``"figure"``) once below all the axes of the figure (small multiples).

    Returns
    -------
    matplotlib.image.AxesImage
        The heat map.
    """
    D = np.asarray(D, dtype=float)
    f = 1.0 / fps if fps else 1.0
    unit = "s" if fps else "frame"
    extent = (-0.5 * f, (D.shape[1] - 0.5) * f, (D.shape[0] - 0.5) * f, -0.5 * f)
    im = ax.imshow(D, cmap=cmap, origin="upper", extent=extent, aspect="equal" if equal else "auto",
                   interpolation="nearest")
    if colorbar:
        horizontal = colorbar == "below"
        ax.figure.colorbar(im, ax=ax, label=label, shrink=0.9 if not horizontal else 1.0,
                           location="bottom" if horizontal else "right", pad=0.12 if horizontal else 0.03)
    if candidates is not None and len(candidates):
        n = min(len(candidates), max_marks)
        x, y = candidates.j[:n] * f, candidates.i[:n] * f
        (outer,) = ax.plot(x, y, "o", mfc="none", mec=COLORS["black"], mew=3.6, ms=11, zorder=3)
        (inner,) = ax.plot(x, y, "o", mfc="none", mec="white", mew=1.6, ms=11, zorder=4)
        (best,) = ax.plot(candidates.j[0] * f, candidates.i[0] * f, "*", mfc="white", mec=COLORS["black"], mew=1.5,
                          ms=22, zorder=5)
        handles = [(outer, inner), best]       # a tuple: the two rings drawn on top of each other
        labels = [f"transition candidates ({len(candidates)})", "the best candidate"]
        if legend == "figure":
            ax.figure.legend(handles, labels, loc="outside lower center", ncol=2)
        elif legend:
            legend_outside(ax, legend, handles=handles, labels=labels, **({"ncol": 2} if legend == "below" else {}))
    ax.set_xlabel(f"{b_name} [{unit}]")
    ax.set_ylabel(f"{a_name} [{unit}]")
    ax.set_title(title)
    ax.grid(False)
    return im


def plot_contacts(ax, contacts, fps=120.0, labels=("left foot", "right foot"), title="Foot contacts"):
    """Contact state over time: one bar per foot, filled where the foot is down.

    Left blue, right vermillion (the sides' colours of the stick figures); the bars are
    labelled on the y axis, so no legend is needed.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes to draw into.
    contacts : array_like of bool, shape (F, K)
        Whether each of ``K`` feet is down at each frame (bar ``k`` from ``y = k`` up).
    fps : float
        Frames per second: frame ``f`` covers ``[f / fps, (f + 1) / fps)``.
    labels : sequence of str
        One y-tick label per foot.
    title : str
        Title of the axes.

    Returns
    -------
    matplotlib.axes.Axes
        ``ax``.
    """
    c = np.asarray(contacts, dtype=bool)
    t = np.arange(c.shape[0] + 1) / fps
    colors = [COLORS["blue"], COLORS["vermillion"], COLORS["green"], COLORS["orange"]]
    for k in range(c.shape[1]):
        ax.fill_between(t[:-1], k + 0.1, k + 0.9, where=c[:, k], step="post", color=colors[k % 4],
                        label=labels[k] if k < len(labels) else None)
    ax.set_yticks(np.arange(c.shape[1]) + 0.5)
    ax.set_yticklabels(labels[:c.shape[1]])
    ax.set_ylim(0, c.shape[1])
    ax.set_xlim(0, t[-1])
    ax.set_xlabel("time [s]")
    ax.set_title(title)
    ax.grid(False)
    return ax
