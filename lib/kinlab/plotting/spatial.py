"""3-D drawing: axes, coordinate frames, recognisable objects, spheres and paths on them.

Every ``draw_*`` function returns an artist object with an ``update(...)`` method that
moves the existing matplotlib artists (``set_data_3d``, ``set_verts``) so widgets never
re-plot.
"""

from __future__ import annotations

import numpy as np
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from .style import AXIS_COLORS, COLORS

__all__ = [
    "setup_3d",
    "FrameArtist",
    "draw_frame",
    "airplane_mesh",
    "f_mesh",
    "MeshArtist",
    "draw_mesh",
    "ghost_mesh",
    "draw_sphere",
    "sphere_path",
    "PathArtist",
    "draw_path",
    "view_basis",
    "project_view",
    "draw_sphere_view",
    "plot_sphere_paths_view",
]


def setup_3d(ax, lim=1.2, labels=("x", "y", "z"), title=None, view=(22, 35), ticks=False, zoom=1.0):
    """Equal, labelled 3-D axes spanning ``[-lim, lim]`` on every axis.

    The box aspect follows the limits, so one unit has the same length on every axis.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        The 3-D axes to set up (modified in place).
    lim : float or array_like, shape (3, 2), default: 1.2
        Half-width of the cube, or explicit ``(min, max)`` per axis (rows x, y, z).
    labels : tuple of str, default: ("x", "y", "z")
        Labels of the x, y and z axes.
    title : str, optional
        Axes title (none when empty or None).
    view : tuple of float, default: (22, 35)
        Camera ``(elev, azim)`` in degrees, passed to ``ax.view_init``.
    ticks : bool, default: False
        Keep tick labels (off by default: the axes' letters are what matters).
    zoom : float, default: 1.0
        Below 1 leaves room around the box (for long axis labels).

    Returns
    -------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        The same axes, for chaining.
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
    """Three axis arrows (as lines with end markers) of a frame ``(R, origin)``.

    Axis ``k`` is drawn from ``origin`` to ``origin + length * R[:, k]``: the columns of
    ``R`` are the frame's axes expressed in the world frame (column-vector convention).
    Its label sits a little beyond the tip, at ``1.15 * length``.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        Axes to draw into.
    R : array_like, shape (3, 3), default: identity
        Rotation matrix whose columns are the frame's x, y and z axes.
    origin : array_like, shape (3,), default: (0, 0, 0)
        Origin of the frame.
    length : float, default: 1.0
        Length of each axis line.
    labels : tuple of str or None, default: ("x", "y", "z")
        Text at the tip of each axis; falsy (``None``, ``()``) draws no labels.
    colors : sequence of 3 colours, default: :data:`~kinlab.plotting.style.AXIS_COLORS`
        Colour of the x, y and z axes (and of their labels).
    lw : float, default: 3.0
        Line width.
    alpha : float, default: 1.0
        Opacity of the lines and labels.
    linestyle : str, default: "-"
        Matplotlib line style of the axes.

    Attributes
    ----------
    lines : list of mpl_toolkits.mplot3d.art3d.Line3D
        The three axis lines.
    texts : list of mpl_toolkits.mplot3d.art3d.Text3D
        The three labels (empty when ``labels`` is falsy).
    """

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
        """Move the existing lines and labels to the frame ``(R, origin)``.

        Parameters
        ----------
        R : array_like, shape (3, 3), default: identity
            Rotation matrix whose columns are the new axes.
        origin : array_like, shape (3,), default: (0, 0, 0)
            New origin of the frame.

        Returns
        -------
        FrameArtist
            ``self``, for chaining.
        """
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
    """Draw the frame whose axes are the columns of ``R`` at ``origin``; see :class:`FrameArtist`.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        Axes to draw into.
    R : array_like, shape (3, 3), default: identity
        Rotation matrix whose columns are the frame's axes.
    origin : array_like, shape (3,), default: (0, 0, 0)
        Origin of the frame.
    length : float, default: 1.0
        Length of each axis line.
    **kwargs
        Passed to :class:`FrameArtist` (``labels``, ``colors``, ``lw``, ``alpha``, ``linestyle``).

    Returns
    -------
    FrameArtist
        The artist; ``update(R, origin)`` moves it.
    """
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
    z up here, yaw about z). Before scaling the fuselage spans x in [-0.8, 0.8] with the nose
    reaching x = 1.1, and the wings span y in [-0.95, 0.95].

    Parameters
    ----------
    scale : float, default: 1.0
        Factor applied to every vertex.

    Returns
    -------
    faces : list of ndarray, shape (k, 3)
        Polygons (``k`` = 3 or 4 vertices each) in body coordinates.
    colors : list of str
        One colour per face (fuselage, nose, wings, tail, fin: the fin and the nose make
        the orientation unambiguous).
    """
    faces, cols = [], []

    def add(polys, color):
        """Append polygons, all of one colour, to the mesh.

        Parameters
        ----------
        polys : list of ndarray, shape (k, 3)
            Polygons to append.
        color : str
            Their colour.
        """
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

    Three boxes (stem, top bar, middle bar), 0.8 wide and 1.2 tall (times
    ``scale``), centred near the origin, reading upright seen from +z.

    Parameters
    ----------
    scale : float, default: 1.0
        Factor applied to every vertex.
    depth : float, default: 0.15
        Thickness of the letter along z, before scaling.

    Returns
    -------
    faces : list of ndarray, shape (4, 3)
        The quadrilaterals of the three boxes (6 each), like :func:`airplane_mesh`.
    colors : list of str
        One colour per face (all blue).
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
    """A polygon mesh posed by ``R`` (and ``origin``); ``update(R, origin)`` moves it.

    Each body-frame vertex ``p`` is drawn at ``R @ p + origin``.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        Axes to draw into.
    faces : sequence of array_like, shape (k, 3)
        Polygons in body coordinates (e.g. from :func:`airplane_mesh`).
    colors : list of colours, optional
        One colour per face (or a single colour); blue when None or empty.
    R : array_like, shape (3, 3), default: identity
        Rotation matrix of the pose.
    origin : array_like, shape (3,), default: (0, 0, 0)
        Translation of the pose.
    alpha : float, default: 0.95
        Opacity of the faces.
    edgecolor : colour, default: "k"
        Colour of the polygon edges.
    lw : float, default: 0.5
        Width of the polygon edges.

    Attributes
    ----------
    faces : list of ndarray, shape (k, 3)
        The body-frame polygons.
    coll : mpl_toolkits.mplot3d.art3d.Poly3DCollection
        The drawn collection.
    """

    def __init__(self, ax, faces, colors=None, R=np.eye(3), origin=(0, 0, 0), alpha=0.95,
                 edgecolor="k", lw=0.5):
        self.faces = [np.asarray(f, float) for f in faces]
        self.coll = Poly3DCollection(self._posed(R, origin), facecolors=colors or COLORS["blue"],
                                     edgecolors=edgecolor, linewidths=lw, alpha=alpha)
        ax.add_collection3d(self.coll)

    def _posed(self, R, origin):
        R = np.asarray(R, float)
        o = np.asarray(origin, float)
        return [f @ R.T + o for f in self.faces]

    def update(self, R=np.eye(3), origin=(0, 0, 0)):
        """Pose the mesh by ``R`` and ``origin`` (moves the existing polygons).

        Parameters
        ----------
        R : array_like, shape (3, 3), default: identity
            Rotation matrix of the new pose.
        origin : array_like, shape (3,), default: (0, 0, 0)
            Translation of the new pose.

        Returns
        -------
        MeshArtist
            ``self``, for chaining.
        """
        self.coll.set_verts(self._posed(R, origin))
        return self

    def artists(self):
        """Every matplotlib artist :meth:`update` moves (to blit them).

        Returns
        -------
        list of matplotlib.artist.Artist
            The polygons (one 3-D polygon collection).
        """
        return [self.coll]


def draw_mesh(ax, mesh, R=np.eye(3), origin=(0, 0, 0), **kwargs):
    """Draw ``mesh = (faces, colors)`` (e.g. :func:`airplane_mesh`) posed by ``R``.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        Axes to draw into.
    mesh : tuple (faces, colors)
        Polygons in body coordinates and their colours, as returned by
        :func:`airplane_mesh`, :func:`f_mesh` or :func:`ghost_mesh`.
    R : array_like, shape (3, 3), default: identity
        Rotation matrix of the pose.
    origin : array_like, shape (3,), default: (0, 0, 0)
        Translation of the pose.
    **kwargs
        Passed to :class:`MeshArtist` (``alpha``, ``edgecolor``, ``lw``).

    Returns
    -------
    MeshArtist
        The artist; ``update(R, origin)`` moves it.
    """
    faces, colors = mesh
    return MeshArtist(ax, faces, colors, R, origin, **kwargs)


def ghost_mesh(mesh, color="#b0b0b0"):
    """The same faces in one flat colour: draw it with a low ``alpha`` as a ghost of another pose.

    Parameters
    ----------
    mesh : tuple (faces, colors)
        A mesh as returned by :func:`airplane_mesh` or :func:`f_mesh` (its colours are ignored).
    color : colour, default: "#b0b0b0"
        The colour of every face.

    Returns
    -------
    faces : list of ndarray, shape (k, 3)
        The same polygons (a new list, same arrays).
    colors : list of str
        ``color`` once per face.
    """
    faces, _ = mesh
    return list(faces), [color] * len(faces)


def draw_sphere(ax, radius=1.0, n=13, color=COLORS["grey"], alpha=0.25, lw=0.6):
    """A wireframe sphere (meridians and parallels) as a backdrop for paths.

    Centred on the origin, with the poles on the z axis.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        Axes to draw into.
    radius : float, default: 1.0
        Radius of the sphere.
    n : int, default: 13
        Grid density: ``n + 1`` parallels from pole to pole (the poles included) and
        ``2 n`` meridians.
    color : colour, default: grey
        Line colour.
    alpha : float, default: 0.25
        Line opacity.
    lw : float, default: 0.6
        Line width.

    Returns
    -------
    mpl_toolkits.mplot3d.art3d.Line3DCollection
        The wireframe, from ``ax.plot_wireframe``.
    """
    u = np.linspace(0, 2 * np.pi, 2 * n + 1)
    v = np.linspace(0, np.pi, n + 1)
    x = radius * np.outer(np.cos(u), np.sin(v))
    y = radius * np.outer(np.sin(u), np.sin(v))
    z = radius * np.outer(np.ones_like(u), np.cos(v))
    return ax.plot_wireframe(x, y, z, color=color, alpha=alpha, linewidth=lw)


def sphere_path(R, marker=(0.0, 0.0, 1.0)):
    """Where a marker fixed on the object goes: ``R @ marker`` for a path ``R (..., T, 3, 3)``.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices (e.g. a path of ``T`` orientations, shape ``(T, 3, 3)``).
    marker : array_like, shape (3,), default: (0, 0, 1)
        The marker in body coordinates.

    Returns
    -------
    ndarray, shape (..., 3)
        The rotated marker ``R @ marker`` for each matrix: points on the sphere of radius
        ``|marker|``.
    """
    R = np.asarray(R, float)
    return np.einsum("...ij,j->...i", R, np.asarray(marker, float))


class PathArtist:
    """A 3-D polyline (optionally with a moving head marker); ``update(points)`` moves it.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        Axes to draw into.
    points : array_like, shape (T, 3)
        Vertices of the polyline; the head marker sits on the last one.
    color : colour, default: blue
        Colour of the line and of the head.
    label : str, optional
        Legend label of the line.
    lw : float, default: 2.5
        Line width.
    ls : str, default: "-"
        Line style.
    head : bool, default: True
        Draw a marker at the end of the path.
    marker : str, default: "o"
        Matplotlib format string of the head marker.

    Attributes
    ----------
    line : mpl_toolkits.mplot3d.art3d.Line3D
        The polyline.
    head : mpl_toolkits.mplot3d.art3d.Line3D or None
        The head marker (None when ``head`` is False).
    """

    def __init__(self, ax, points, color=COLORS["blue"], label=None, lw=2.5, ls="-", head=True,
                 marker="o"):
        P = np.asarray(points, float)
        (self.line,) = ax.plot(P[:, 0], P[:, 1], P[:, 2], color=color, lw=lw, ls=ls, label=label)
        self.head = None
        if head:
            (self.head,) = ax.plot([P[-1, 0]], [P[-1, 1]], [P[-1, 2]], marker, color=color, ms=8)

    def update(self, points, head=None):
        """Replace the vertices of the line (and move the head).

        Parameters
        ----------
        points : array_like, shape (T, 3)
            New vertices.
        head : array_like, shape (3,), optional
            Position of the head marker; the last point when None. Ignored when the artist
            was made without a head.

        Returns
        -------
        PathArtist
            ``self``, for chaining.
        """
        P = np.asarray(points, float)
        self.line.set_data_3d(P[:, 0], P[:, 1], P[:, 2])
        if self.head is not None:
            h = P[-1] if head is None else np.asarray(head, float)
            self.head.set_data_3d([h[0]], [h[1]], [h[2]])
        return self

    def artists(self):
        """Every matplotlib artist :meth:`update` moves (to blit them).

        Returns
        -------
        list of matplotlib.artist.Artist
            The line, and the head marker if there is one.
        """
        return [a for a in (self.line, self.head) if a is not None]


def draw_path(ax, points, **kwargs):
    """Draw a path of points ``(T, 3)`` (e.g. from :func:`sphere_path`); see :class:`PathArtist`.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        Axes to draw into.
    points : array_like, shape (T, 3)
        Vertices of the path.
    **kwargs
        Passed to :class:`PathArtist` (``color``, ``label``, ``lw``, ``ls``, ``head``, ``marker``).

    Returns
    -------
    PathArtist
        The artist; ``update(points)`` moves it.
    """
    return PathArtist(ax, points, **kwargs)


# --------------------------------------------------------------------------------------
# The sphere seen straight along one direction (2-D, orthographic): a great circle about
# that direction is the outline, so a path along it shows as an arc, not as a line.
# --------------------------------------------------------------------------------------

def view_basis(normal, up=(0.0, 0.0, 1.0)):
    """Screen axes of an orthographic camera on the ``normal`` side looking at the origin.

    Parameters
    ----------
    normal : array_like, shape (3,)
        Direction from the origin towards the viewer (any length, not zero).
    up : array_like, shape (3,), default: (0, 0, 1)
        World direction that should point up on the screen (its part perpendicular to
        ``normal``; another axis is used when it is parallel to ``normal``).

    Returns
    -------
    right : ndarray, shape (3,)
        Unit vector pointing right on the screen.
    screen_up : ndarray, shape (3,)
        Unit vector pointing up on the screen.
    toward : ndarray, shape (3,)
        ``normal`` normalised, towards the viewer. The three form a right-handed
        orthonormal basis: ``right x screen_up = toward``.
    """
    toward = np.asarray(normal, float)
    toward = toward / np.linalg.norm(toward)
    u = np.asarray(up, float)
    u = u - (u @ toward) * toward
    if np.linalg.norm(u) < 1e-9:
        alt = np.eye(3)[int(np.argmin(np.abs(toward)))]
        u = alt - (alt @ toward) * toward
    screen_up = u / np.linalg.norm(u)
    right = np.cross(screen_up, toward)
    return right, screen_up, toward


def project_view(points, normal, up=(0.0, 0.0, 1.0)):
    """Orthographic projection of points ``(..., 3)`` for the camera of :func:`view_basis`.

    Parameters
    ----------
    points : array_like, shape (..., 3)
        Points in world coordinates.
    normal : array_like, shape (3,)
        Direction from the origin towards the viewer.
    up : array_like, shape (3,), default: (0, 0, 1)
        World direction that should point up on the screen.

    Returns
    -------
    xy : ndarray, shape (..., 2)
        Screen coordinates (along ``right`` and ``screen_up`` of :func:`view_basis`).
    depth : ndarray, shape (...)
        Coordinate along ``normal``, positive towards the viewer.
    """
    right, screen_up, toward = view_basis(normal, up)
    P = np.asarray(points, float)
    return np.stack([P @ right, P @ screen_up], axis=-1), P @ toward


def draw_sphere_view(ax, normal, up=(0.0, 0.0, 1.0), radius=1.0, n=13, color=COLORS["grey"], alpha=0.35, lw=0.8):
    """The sphere of :func:`draw_sphere` seen along ``-normal`` on 2-D axes.

    Draws the front halves (``depth >= 0``) of its meridians and parallels, projected by
    :func:`project_view`, and its outline (a circle of ``radius`` about the origin, drawn
    thicker).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2-D axes to draw into.
    normal : array_like, shape (3,)
        Direction from the origin towards the viewer.
    up : array_like, shape (3,), default: (0, 0, 1)
        World direction that should point up on the screen.
    radius : float, default: 1.0
        Radius of the sphere.
    n : int, default: 13
        Number of parallel bands, as in :func:`draw_sphere`.
    color : colour, default: grey
        Line colour.
    alpha : float, default: 0.35
        Opacity of the grid lines (the outline gets ``min(1, 2 alpha)``).
    lw : float, default: 0.8
        Width of the grid lines (the outline gets ``1.6 lw``).

    Returns
    -------
    list of matplotlib.lines.Line2D
        The grid lines, the outline last.
    """
    u = np.linspace(0, 2 * np.pi, 2 * n + 1)
    v = np.linspace(0, np.pi, n + 1)
    fine = np.linspace(0, 2 * np.pi, 181)
    half = np.linspace(0, np.pi, 91)
    curves = [np.stack([np.cos(a) * np.sin(half), np.sin(a) * np.sin(half), np.cos(half)], -1) for a in u]
    curves += [np.stack([np.cos(fine) * np.sin(b), np.sin(fine) * np.sin(b), np.full_like(fine, np.cos(b))], -1)
               for b in v[1:-1]]
    lines = []
    for c in curves:
        xy, depth = project_view(radius * c, normal, up)
        xy = np.where((depth >= 0)[:, None], xy, np.nan)
        lines += ax.plot(xy[:, 0], xy[:, 1], color=color, alpha=alpha, lw=lw)
    lines += ax.plot(radius * np.cos(fine), radius * np.sin(fine), color=color, lw=1.6 * lw, alpha=min(1, 2 * alpha))
    return lines


def plot_sphere_paths_view(ax, paths, normal, up=(0.0, 0.0, 1.0), points=(), margin=0.1, title=None,
                           axis_names=None, crop=True):
    """Paths on the unit sphere seen straight along ``-normal`` (2-D), cropped to where they are.

    Use it to look at a path on a great circle about ``normal`` from the front: the great
    circle is the sphere's outline, so the path along it shows as an arc and any other
    path as a curve inside it.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2-D axes to draw into.
    paths : dict
        ``label -> (points, style)``: points of shape ``(T, 3)`` and a dict of style keywords
        for ``ax.plot`` (``color``, ``ls``, ``lw``...; ``lw`` defaults to 2.8).
    normal : array_like, shape (3,)
        Direction from the origin towards the viewer; see :func:`view_basis`.
    up : array_like, shape (3,), default: (0, 0, 1)
        World direction that should point up on the screen; see :func:`view_basis`.
    points : sequence of tuple (point, marker, label), default: ()
        Single points (start, end, midpoints...) of shape ``(3,)``, drawn in black with
        the given marker and legend label.
    margin : float, default: 0.1
        Added around the bounding box of the paths and points (sphere radii).
    title : str, optional
        Axes title.
    axis_names : tuple of str, optional
        Labels of the two screen axes (e.g. ``("world y", "world z")``).
    crop : bool, default: True
        Limit the axes to the paths (``False``: the whole sphere).

    Returns
    -------
    dict
        ``xy`` and ``depth`` of each path (by label), for reading values off.
    """
    ax.grid(False)
    draw_sphere_view(ax, normal, up)
    out = {}
    boxes = []
    for label, (pts, style) in paths.items():
        xy, depth = project_view(pts, normal, up)
        ax.plot(xy[:, 0], xy[:, 1], label=label, **{"lw": 2.8, **style})
        out[label] = {"xy": xy, "depth": depth}
        boxes.append(xy)
    for p, marker, label in points:
        xy, _ = project_view(np.asarray(p, float)[None], normal, up)
        ax.plot(xy[:, 0], xy[:, 1], marker, color="k", ms=11, linestyle="none", label=label)
        boxes.append(xy)
    ax.set_aspect("equal")
    if crop and boxes:
        allxy = np.concatenate(boxes)
        lo, hi = allxy.min(axis=0) - margin, allxy.max(axis=0) + margin
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
    else:
        ax.set_xlim(-1.05, 1.05)
        ax.set_ylim(-1.05, 1.05)
    if axis_names:
        ax.set_xlabel(axis_names[0])
        ax.set_ylabel(axis_names[1])
    if title:
        ax.set_title(title)
    return out
