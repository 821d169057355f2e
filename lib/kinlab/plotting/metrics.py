"""Evaluation functions (notebook 11): distance matrices as heat maps with transition
candidates, and foot-contact timelines."""

from __future__ import annotations

import numpy as np

from .style import COLORS

__all__ = ["plot_distance_matrix", "plot_contacts"]


def plot_distance_matrix(ax, D, title="Distance matrix", label="distance", candidates=None, fps=None,
                         a_name="clip a", b_name="clip b", cmap="viridis", max_marks=30, colorbar=True):
    """A distance matrix as a heat map; ``D[i, j]`` at row ``i`` (down) and column ``j``.

    Parameters
    ----------
    D : array_like (Na, Nb)
    candidates : TransitionCandidates, optional
        Marked with white circles, the best ``max_marks`` of them, the best one numbered 1.
    fps : float, optional
        Label the axes in seconds instead of frames.

    Returns
    -------
    matplotlib.image.AxesImage
    """
    D = np.asarray(D, dtype=float)
    f = 1.0 / fps if fps else 1.0
    unit = "s" if fps else "frame"
    extent = (-0.5 * f, (D.shape[1] - 0.5) * f, (D.shape[0] - 0.5) * f, -0.5 * f)
    im = ax.imshow(D, cmap=cmap, origin="upper", extent=extent, aspect="auto", interpolation="nearest")
    if colorbar:
        ax.figure.colorbar(im, ax=ax, label=label, shrink=0.9)
    if candidates is not None and len(candidates):
        n = min(len(candidates), max_marks)
        ax.plot(candidates.j[:n] * f, candidates.i[:n] * f, "o", mfc="none", mec="white", mew=2, ms=10,
                label=f"transition candidates ({len(candidates)})")
        ax.plot(candidates.j[0] * f, candidates.i[0] * f, "x", color=COLORS["vermillion"], mew=3, ms=12,
                label="best")
        ax.legend(loc="lower left", fontsize=10)
    ax.set_xlabel(f"{b_name} [{unit}]")
    ax.set_ylabel(f"{a_name} [{unit}]")
    ax.set_title(title)
    ax.grid(False)
    return im


def plot_contacts(ax, contacts, fps=120.0, labels=("left foot", "right foot"), title="Foot contacts"):
    """Contact state over time: one bar per foot, filled where the foot is down."""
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
