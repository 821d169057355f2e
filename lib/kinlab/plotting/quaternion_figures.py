"""Figures of notebooks 07-09: the slerp sphere views, the double cover, the Jacobians of
the rotation parameterisations, interpolation profiles.

Conventions as everywhere: quaternions ``[s, x, y, z]``, column vectors, angles in
radians in the arguments and in degrees on the axes (``"angle [deg]"``). Each function
returns ``(fig, axes, ...)`` with what a notebook cell needs to print the figure's
numbers, and leaves ``plt.show()`` to the cell.
"""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from .keyframes import draw_interpolation_paths
from .style import COLORS, METHOD_COLORS, legend_outside, use_style

__all__ = ["slerp_paths_figure"]


def slerp_paths_figure(q1, q2, t=0.5, panels=((True, "with the shortest-path flip"), (False, "no flip: the long way")),
                       marker=(1.0, 0.0, 0.0), size=(13.0, 6.4), suptitle=None):
    """The marker paths of lerp, nlerp and slerp between two keys, one 3-D panel per setting
    of the shortest-path flip, each seen face on (:func:`~kinlab.plotting.view_of_path`).

    Parameters
    ----------
    q1, q2 : (4,) unit quaternions, as given (``q2`` may have ``q1 . q2 < 0``).
    t : float
        The current t, drawn as big dots (and named in the legend).
    panels : sequence of (shortest: bool, title: str)

    Returns
    -------
    fig, axes, artists
        ``artists[k]`` is the :class:`~kinlab.plotting.InterpolationPathsArtist` of panel
        ``k`` (``dot``, ``flipped``, ``travel``, ``points``).
    """
    import matplotlib.pyplot as plt

    use_style()
    fig = plt.figure(figsize=size)
    axes, arts = [], []
    for k, (shortest, title) in enumerate(panels):
        ax = fig.add_subplot(1, len(panels), k + 1, projection="3d")
        arts.append(draw_interpolation_paths(ax, q1, q2, t=t, shortest=shortest, marker=marker, title=title,
                                             view="path", legend=False))
        axes.append(ax)
    fig.legend(handles=arts[0].legend_handles(t), loc="outside lower center", ncols=5, fontsize=12)
    if suptitle:
        fig.suptitle(suptitle)
    return fig, axes, arts
