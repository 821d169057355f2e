"""What a 3x3 matrix does to a cube: rotations keep it, matrix lerp shrinks and shears it.

Used by notebook 04 to show the entry-wise lerp of two rotations: a matrix that is not
a rotation squashes the cube (determinant < 1) and shears it (columns no longer
perpendicular). :func:`draw_linear_map` draws the mapped cube, a ghost of the unit cube
and the images of the three basis vectors (the matrix's columns).
"""

from __future__ import annotations

import numpy as np

from .spatial import FrameArtist, MeshArtist
from .style import COLORS

__all__ = ["cube_mesh", "cube_edges", "LinearMapArtist", "draw_linear_map"]

_CORNERS = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=float)
_FACES = [(0, 1, 3, 2), (4, 5, 7, 6), (0, 1, 5, 4), (2, 3, 7, 6), (0, 2, 6, 4), (1, 3, 7, 5)]
_EDGES = [(0, 1), (1, 3), (3, 2), (2, 0), (4, 5), (5, 7), (7, 6), (6, 4), (0, 4), (1, 5), (2, 6), (3, 7)]


def cube_mesh(size=1.0):
    """A cube of edge ``size`` centred at the origin, one colour per pair of opposite faces.

    Returns ``(faces, colors)`` like :func:`kinlab.plotting.airplane_mesh`: the faces
    normal to x are vermillion-ish, to y green-ish, to z blue-ish (the axis colours),
    so a shear or a turn is visible.
    """
    v = _CORNERS * (size / 2.0)
    faces = [v[list(f)] for f in _FACES]
    light = {"x": "#f3b27f", "y": "#7fd0b8", "z": "#7fb8d8"}
    colors = [light["x"], light["x"], light["y"], light["y"], light["z"], light["z"]]
    return faces, colors


def cube_edges(size=1.0):
    """The 12 edges of :func:`cube_mesh` as ``(12, 2, 3)`` segments."""
    v = _CORNERS * (size / 2.0)
    return np.array([[v[i], v[j]] for i, j in _EDGES])


class LinearMapArtist:
    """A cube mapped by a matrix ``M`` (any 3x3), with the unit cube as a dashed ghost.

    ``update(M)`` re-poses the cube and the column arrows in place.

    Attributes
    ----------
    cube : MeshArtist
    columns : FrameArtist
        Arrows ``M e_x, M e_y, M e_z`` (half length, from the centre), labelled.
    ghost : list of Line3D
    """

    def __init__(self, ax, M=np.eye(3), size=1.0, ghost=True, columns=True, alpha=0.6):
        faces, colors = cube_mesh(size)
        self.cube = MeshArtist(ax, faces, colors, R=np.asarray(M, float), alpha=alpha, lw=0.8)
        self.ghost = []
        if ghost:
            for seg in cube_edges(size):
                (ln,) = ax.plot(seg[:, 0], seg[:, 1], seg[:, 2], color=COLORS["grey"], lw=1.0, ls=":")
                self.ghost.append(ln)
        self.columns = None
        if columns:
            self.columns = FrameArtist(ax, np.asarray(M, float), length=1.0 * size,
                                       labels=("Mx", "My", "Mz"), lw=2.5)

    def update(self, M):
        M = np.asarray(M, dtype=float)
        if M.shape != (3, 3):
            raise ValueError(f"M must be a 3x3 matrix, got shape {M.shape}")
        self.cube.update(M)
        if self.columns is not None:
            self.columns.update(M)
        return self


def draw_linear_map(ax, M=np.eye(3), size=1.0, title=None, lim=0.8, view=(18, 30), zoom=1.2, **kwargs):
    """Set up equal 3-D axes on ``ax`` and draw a :class:`LinearMapArtist` of ``M``."""
    from .spatial import setup_3d

    setup_3d(ax, lim=lim * size, title=title, view=view)
    ax.set_box_aspect((1, 1, 1), zoom=zoom)
    return LinearMapArtist(ax, M, size, **kwargs)
