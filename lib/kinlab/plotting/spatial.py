"""3-D drawing: axes, coordinate frames, recognisable objects, spheres and paths on them.

Every ``draw_*`` function returns an artist object with an ``update(...)`` method that
moves the existing matplotlib artists (``set_data_3d``, ``set_verts``) so widgets never
re-plot.
"""

from __future__ import annotations

import numpy as np

from .style import AXIS_COLORS, COLORS

__all__ = [
    "setup_3d",
    "FrameArtist",
    "draw_frame",
    "airplane_mesh",
    "f_mesh",
    "MeshArtist",
    "draw_mesh",
    "draw_sphere",
    "sphere_path",
    "PathArtist",
    "draw_path",
]


def setup_3d(ax, lim=1.2, labels=("x", "y", "z"), title=None, view=(22, 35), ticks=False, zoom=1.0):
    """Equal, labelled 3-D axes spanning ``[-lim, lim]`` on every axis.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
    lim : float or (3, 2) array_like
        Half-width of the cube, or explicit (min, max) per axis.
    labels : tuple of str
    title : str, optional
    view : (elev, azim) in degrees
    ticks : bool
        Keep tick labels (off by default: the axes' letters are what matters).
    zoom : float
        Below 1 leaves room around the box (for long axis labels).
    """
    L = np.asarray(lim, dtype=float)
    if L.ndim == 0:
        L = np.array([[-lim, lim]] * 3, dtype=float)
    ax.set_xlim(*L[0])
    ax.set_ylim(*L[1])
    ax.set_zlim(*L[2])
    ax.set_box_aspect(L[:, 1] - L[:, 0], zoom=zoom)
    ax.set_xlabel(labels[0])
    ax.set_ylabel(labels[1])
    ax.set_zlabel(labels[2])
    if not ticks:
        ax.set_xticklabels([])
        ax.set_yticklabels([])
        ax.set_zticklabels([])
    if title:
        ax.set_title(title)
    ax.view_init(*view)
    return ax


class FrameArtist:
    """Three axis arrows (as lines with end markers) of a frame ``(R, origin)``."""

    def __init__(self, ax, R=np.eye(3), origin=(0, 0, 0), length=1.0, labels=("x", "y", "z"),
                 colors=AXIS_COLORS, lw=3.0, alpha=1.0, linestyle="-"):
        self.ax = ax
        self.length = length
        self.lines = []
        self.texts = []
        for k in range(3):
            (ln,) = ax.plot([0, 0], [0, 0], [0, 0], color=colors[k], lw=lw, alpha=alpha, ls=linestyle,
                            solid_capstyle="round")
            self.lines.append(ln)
            if labels:
                self.texts.append(ax.text(0, 0, 0, labels[k], color=colors[k], fontsize=13,
                                          ha="center", va="center", alpha=alpha))
        self.update(R, origin)

    def update(self, R=np.eye(3), origin=(0, 0, 0)):
        R = np.asarray(R, dtype=float)
        o = np.asarray(origin, dtype=float)
        for k, ln in enumerate(self.lines):
            tip = o + self.length * R[:, k]
            ln.set_data_3d([o[0], tip[0]], [o[1], tip[1]], [o[2], tip[2]])
            if self.texts:
                p = o + 1.15 * self.length * R[:, k]
                self.texts[k].set_position((p[0], p[1]))
                self.texts[k].set_3d_properties(p[2], None)
        return self


def draw_frame(ax, R=np.eye(3), origin=(0, 0, 0), length=1.0, **kwargs):
    """Draw the frame whose axes are the columns of ``R`` at ``origin``; see :class:`FrameArtist`."""
    return FrameArtist(ax, R, origin, length, **kwargs)


def _box(center, size):
    c = np.asarray(center, float)
    h = np.asarray(size, float) / 2
    v = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * h + c
    faces = [(0, 1, 3, 2), (4, 5, 7, 6), (0, 1, 5, 4), (2, 3, 7, 6), (0, 2, 6, 4), (1, 3, 7, 5)]
    return [v[list(f)] for f in faces]


def airplane_mesh(scale=1.0):
    """A small airplane in its body frame: nose along +x, left wing along +y, fin up +z.

    Body axes as in aviation (x forward, roll about x; y along the wing, pitch about y;
    z up here, yaw about z). Returns ``(faces, colors)``: a list of ``(k, 3)`` polygons
    and one colour per face (fuselage, wings, tail, fin: the fin and the nose make the
    orientation unambiguous).
    """
    faces, cols = [], []

    def add(polys, color):
        faces.extend(polys)
        cols.extend([color] * len(polys))

    add(_box((0.0, 0, 0), (1.6, 0.22, 0.22)), COLORS["grey"])                       # fuselage
    add([np.array([[0.8, -0.11, -0.11], [0.8, 0.11, -0.11], [1.1, 0, 0]]),
         np.array([[0.8, 0.11, -0.11], [0.8, 0.11, 0.11], [1.1, 0, 0]]),
         np.array([[0.8, 0.11, 0.11], [0.8, -0.11, 0.11], [1.1, 0, 0]]),
         np.array([[0.8, -0.11, 0.11], [0.8, -0.11, -0.11], [1.1, 0, 0]])], COLORS["vermillion"])  # nose
    add([np.array([[0.25, 0, 0], [-0.2, 0.95, 0], [-0.45, 0.95, 0], [-0.25, 0, 0]])], COLORS["blue"])    # left wing
    add([np.array([[0.25, 0, 0], [-0.2, -0.95, 0], [-0.45, -0.95, 0], [-0.25, 0, 0]])], COLORS["sky"])   # right wing
    add([np.array([[-0.55, 0, 0], [-0.75, 0.38, 0], [-0.85, 0.38, 0], [-0.8, 0, 0]]),
         np.array([[-0.55, 0, 0], [-0.75, -0.38, 0], [-0.85, -0.38, 0], [-0.8, 0, 0]])], COLORS["green"])  # tail
    add([np.array([[-0.5, 0, 0.1], [-0.8, 0, 0.5], [-0.9, 0, 0.5], [-0.8, 0, 0.1]])], COLORS["orange"])  # fin
    return [f * scale for f in faces], cols


def f_mesh(scale=1.0, depth=0.15):
    """A flat letter F (no symmetry, so every rotation is visible), in the x-y plane.

    Returns ``(faces, colors)`` like :func:`airplane_mesh`.
    """
    blocks = [((-0.25, 0.0, 0), (0.2, 1.2, depth)),     # stem
              ((0.15, 0.5, 0), (0.6, 0.2, depth)),      # top bar
              ((0.05, 0.05, 0), (0.4, 0.2, depth))]     # middle bar
    faces, cols = [], []
    for c, s in blocks:
        faces += _box(c, s)
        cols += [COLORS["blue"]] * 6
    return [f * scale for f in faces], cols


class MeshArtist:
    """A polygon mesh posed by ``R`` (and ``origin``); ``update(R, origin)`` moves it."""

    def __init__(self, ax, faces, colors=None, R=np.eye(3), origin=(0, 0, 0), alpha=0.95,
                 edgecolor="k", lw=0.5):
        from mpl_toolkits.mplot3d.art3d import Poly3DCollection

        self.faces = [np.asarray(f, float) for f in faces]
        self.coll = Poly3DCollection(self._posed(R, origin), facecolors=colors or COLORS["blue"],
                                     edgecolors=edgecolor, linewidths=lw, alpha=alpha)
        ax.add_collection3d(self.coll)

    def _posed(self, R, origin):
        R = np.asarray(R, float)
        o = np.asarray(origin, float)
        return [f @ R.T + o for f in self.faces]

    def update(self, R=np.eye(3), origin=(0, 0, 0)):
        self.coll.set_verts(self._posed(R, origin))
        return self


def draw_mesh(ax, mesh, R=np.eye(3), origin=(0, 0, 0), **kwargs):
    """Draw ``mesh = (faces, colors)`` (e.g. :func:`airplane_mesh`) posed by ``R``."""
    faces, colors = mesh
    return MeshArtist(ax, faces, colors, R, origin, **kwargs)


def draw_sphere(ax, radius=1.0, n=13, color=COLORS["grey"], alpha=0.25, lw=0.6):
    """A wireframe sphere (meridians and parallels) as a backdrop for paths."""
    u = np.linspace(0, 2 * np.pi, 2 * n + 1)
    v = np.linspace(0, np.pi, n + 1)
    x = radius * np.outer(np.cos(u), np.sin(v))
    y = radius * np.outer(np.sin(u), np.sin(v))
    z = radius * np.outer(np.ones_like(u), np.cos(v))
    return ax.plot_wireframe(x, y, z, color=color, alpha=alpha, linewidth=lw)


def sphere_path(R, marker=(0.0, 0.0, 1.0)):
    """Where a marker fixed on the object goes: ``R @ marker`` for a path ``R (..., T, 3, 3)``.

    Returns ``(..., T, 3)`` points on the sphere of radius ``|marker|``.
    """
    R = np.asarray(R, float)
    return np.einsum("...ij,j->...i", R, np.asarray(marker, float))


class PathArtist:
    """A 3-D polyline (optionally with a moving head marker); ``update(points)`` moves it."""

    def __init__(self, ax, points, color=COLORS["blue"], label=None, lw=2.5, ls="-", head=True,
                 marker="o"):
        P = np.asarray(points, float)
        (self.line,) = ax.plot(P[:, 0], P[:, 1], P[:, 2], color=color, lw=lw, ls=ls, label=label)
        self.head = None
        if head:
            (self.head,) = ax.plot([P[-1, 0]], [P[-1, 1]], [P[-1, 2]], marker, color=color, ms=8)

    def update(self, points, head=None):
        P = np.asarray(points, float)
        self.line.set_data_3d(P[:, 0], P[:, 1], P[:, 2])
        if self.head is not None:
            h = P[-1] if head is None else np.asarray(head, float)
            self.head.set_data_3d([h[0]], [h[1]], [h[2]])
        return self


def draw_path(ax, points, **kwargs):
    """Draw a path of points ``(T, 3)`` (e.g. from :func:`sphere_path`); see :class:`PathArtist`."""
    return PathArtist(ax, points, **kwargs)
