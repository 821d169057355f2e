"""What a 3x3 matrix does to a cube: rotations keep it, matrix lerp shrinks and shears it.

Used by notebook 04 to show the entry-wise lerp of two rotations: a matrix that is not
a rotation squashes the cube (determinant < 1) and shears it (columns no longer
perpendicular). :func:`draw_linear_map` draws the mapped cube, a ghost of the unit cube
and the images of the three basis vectors (the matrix's columns).
"""

from __future__ import annotations

import numpy as np

from .blit import record_apng
from .spatial import FrameArtist, MeshArtist, setup_3d
from .style import COLORS, METHOD_COLORS, widget_figure

__all__ = ["cube_mesh", "cube_edges", "LinearMapArtist", "draw_linear_map", "lerp_timeline", "LerpCollapseAnimation",
           "lerp_collapse_animation"]

_CORNERS = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=float)
_FACES = [(0, 1, 3, 2), (4, 5, 7, 6), (0, 1, 5, 4), (2, 3, 7, 6), (0, 2, 6, 4), (1, 3, 7, 5)]
_EDGES = [(0, 1), (1, 3), (3, 2), (2, 0), (4, 5), (5, 7), (7, 6), (6, 4), (0, 4), (1, 5), (2, 6), (3, 7)]


def cube_mesh(size=1.0):
    """A cube of edge ``size`` centred at the origin, one colour per pair of opposite faces.

    Returns ``(faces, colors)`` like :func:`kinlab.plotting.airplane_mesh`: the faces
    normal to x are vermillion-ish, to y green-ish, to z blue-ish (the axis colours),
    so a shear or a turn is visible.

    Parameters
    ----------
    size : float
        Edge length; the corners are at ``+-size / 2``.

    Returns
    -------
    faces : list of ndarray, shape (4, 3)
        The six square faces (normal to x, x, y, y, z, z).
    colors : list of str
        One colour per face.
    """
    v = _CORNERS * (size / 2.0)
    faces = [v[list(f)] for f in _FACES]
    light = {"x": "#f3b27f", "y": "#7fd0b8", "z": "#7fb8d8"}
    colors = [light["x"], light["x"], light["y"], light["y"], light["z"], light["z"]]
    return faces, colors


def cube_edges(size=1.0):
    """The 12 edges of :func:`cube_mesh` as ``(12, 2, 3)`` segments.

    Parameters
    ----------
    size : float
        Edge length; the corners are at ``+-size / 2``.

    Returns
    -------
    ndarray, shape (12, 2, 3)
        The two end points of each edge.
    """
    v = _CORNERS * (size / 2.0)
    return np.array([[v[i], v[j]] for i, j in _EDGES])


class LinearMapArtist:
    """A cube mapped by a matrix ``M`` (any 3x3), with the unmapped cube as a dotted ghost.

    ``update(M)`` re-poses the cube and the column arrows in place.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        The 3-D axes to draw into.
    M : array_like, shape (3, 3)
        The matrix; each corner ``v`` of the cube is drawn at ``M v`` (column vectors).
    size : float
        Edge length of the cube (before the map).
    ghost : bool
        Draw the edges of the unmapped cube as grey dotted lines.
    columns : bool
        Draw the columns of ``M`` as labelled arrows.
    alpha : float
        Opacity of the cube's faces.

    Attributes
    ----------
    cube : MeshArtist
        The mapped cube (:func:`cube_mesh`).
    columns : FrameArtist or None
        Arrows ``M e_x, M e_y, M e_z`` (length ``size`` times each column, from the
        centre), labelled ``Mx, My, Mz``; ``None`` if ``columns=False``.
    ghost : list of Line3D
        The 12 edges of the unmapped cube (empty if ``ghost=False``).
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
        self.update(M)

    def update(self, M):
        """Re-pose the cube and the column arrows for a new matrix.

        A column label is hidden while its column is shorter than 0.05.

        Parameters
        ----------
        M : array_like, shape (3, 3)
            The matrix.

        Returns
        -------
        LinearMapArtist
            ``self``, updated in place.

        Raises
        ------
        ValueError
            If ``M`` does not have shape ``(3, 3)``.
        """
        M = np.asarray(M, dtype=float)
        if M.shape != (3, 3):
            raise ValueError(f"M must be a 3x3 matrix, got shape {M.shape}")
        self.cube.update(M)
        if self.columns is not None:
            self.columns.update(M)
            for k, txt in enumerate(self.columns.texts):   # a column squashed to nothing has no label
                txt.set_visible(bool(np.linalg.norm(M[:, k]) > 0.05))
        return self


def draw_linear_map(ax, M=np.eye(3), size=1.0, title=None, lim=0.8, view=(18, 30), zoom=1.2, **kwargs):
    """Set up equal 3-D axes on ``ax`` and draw a :class:`LinearMapArtist` of ``M``.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        The 3-D axes (set up with :func:`kinlab.plotting.setup_3d`).
    M : array_like, shape (3, 3)
        The matrix.
    size : float
        Edge length of the cube.
    title : str, optional
        Title of the axes.
    lim : float
        Half-width of the view box, as a multiple of ``size``.
    view : tuple of 2 float
        Camera ``(elev, azim)`` in degrees.
    zoom : float
        Box zoom (``Axes3D.set_box_aspect``).
    **kwargs
        Passed to :class:`LinearMapArtist` (``ghost``, ``columns``, ``alpha``).

    Returns
    -------
    LinearMapArtist
        The mapped cube; ``update(M)`` re-poses it.
    """
    setup_3d(ax, lim=lim * size, title=title, view=view)
    ax.set_box_aspect((1, 1, 1), zoom=zoom)
    return LinearMapArtist(ax, M, size, **kwargs)


def lerp_timeline(hold=4, n=12):
    """Parameter values for a lerp animation: ``0 -> 1/2``, a pause at ``1/2``, ``1/2 -> 1``, a pause at 1.

    Returns ``(2 n + 2 hold + 1,)`` values in ``[0, 1]`` (``n`` steps per half, ``hold``
    repeated frames at the midpoint and at the end), so the moment of collapse is held.

    Parameters
    ----------
    hold : int
        Extra frames at ``t = 1/2`` and at ``t = 1``.
    n : int
        Steps per half.

    Returns
    -------
    ndarray, shape (2 n + 2 hold + 1,)
        The parameter value of each frame.
    """
    first = np.linspace(0.0, 0.5, n + 1)
    second = np.linspace(0.5, 1.0, n + 1)[1:]
    return np.concatenate([first, np.full(hold, 0.5), second, np.full(hold, 1.0)])


class LerpCollapseAnimation:
    """The entry-wise lerp of two matrices acting on a cube, beside its determinant and singular values.

    Left: the cube mapped by ``M(t) = (1 - t) R1 + t R2`` (a :class:`LinearMapArtist`, the
    unit cube dotted). Right: ``det M(t)`` and the singular values of ``M(t)`` against
    ``t``, with the current ``t`` marked. The title gives ``t``, the determinant and the
    rank, so a frame where the cube is squashed flat says "rank 1" or "rank 2".

    Parameters
    ----------
    R1, R2 : array_like, shape (3, 3)
        The keys (usually rotations).
    t : array_like, shape (F,), optional
        Parameter value of each frame (default :func:`lerp_timeline`).
    size : tuple of 2 float
        Figure size ``(w, h)`` in inches (drawn at ``dpi``; about 6 in wide for the notebooks).
    dpi : int
        Figure resolution.
    interval : float
        Milliseconds per frame.
    view : tuple of 2 float
        Camera ``(elev, azim)`` of the cube panel, in degrees.
    labels : tuple of 2 str, optional
        Names of the keys for the figure's title.

    Attributes
    ----------
    figure : matplotlib.figure.Figure
        The figure (Agg, outside pyplot: never shown twice).
    t : ndarray, shape (F,)
        Parameter value of each frame.
    matrices : ndarray, shape (F, 3, 3)
        ``M(t)`` at each frame.
    det, singular_values, rank : ndarray, shape (F,), (F, 3), (F,)
        Of ``M(t)`` at each frame (singular values in decreasing order; rank with
        tolerance ``1e-9``).

    Raises
    ------
    ValueError
        If ``R1`` or ``R2`` does not have shape ``(3, 3)``.
    """

    def __init__(self, R1, R2, t=None, size=(6.4, 3.5), dpi=100, interval=150, view=(18, 30), labels=None):
        self.R1 = np.asarray(R1, dtype=float)
        self.R2 = np.asarray(R2, dtype=float)
        if self.R1.shape != (3, 3) or self.R2.shape != (3, 3):
            raise ValueError(f"R1 and R2 must be 3x3 matrices, got shapes {self.R1.shape} and {self.R2.shape}")
        self.t = lerp_timeline() if t is None else np.asarray(t, dtype=float)
        M = (1 - self.t)[:, None, None] * self.R1 + self.t[:, None, None] * self.R2
        self.matrices = M
        self.det = np.linalg.det(M)
        self.singular_values = np.linalg.svd(M, compute_uv=False)
        self.rank = (self.singular_values > 1e-9).sum(axis=-1)
        fig = widget_figure(size=size, dpi=dpi)
        self.figure = fig
        gs = fig.add_gridspec(1, 2, width_ratios=(1.2, 1.0))
        ax3 = fig.add_subplot(gs[0, 0], projection="3d")
        setup_3d(ax3, lim=0.8, view=view)
        ax3.set_box_aspect((1, 1, 1), zoom=1.1)
        self.cube = LinearMapArtist(ax3, M[0])
        ax = fig.add_subplot(gs[0, 1])
        dense = np.linspace(0.0, 1.0, 201)
        Md = (1 - dense)[:, None, None] * self.R1 + dense[:, None, None] * self.R2
        sv = np.linalg.svd(Md, compute_uv=False)
        color = METHOD_COLORS["lerp"]
        ax.plot(dense, np.linalg.det(Md), color=color, lw=2.6, label="det")
        ax.plot(dense, sv[:, -1], "--", color=COLORS["black"], lw=1.8, label="smallest σ")
        ax.plot(dense, sv[:, 0], ":", color=COLORS["grey"], lw=1.8, label="largest σ")
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.25), ncol=3, fontsize=10, handlelength=1.5,
                  columnspacing=0.8, borderaxespad=0.0)
        ax.set(xlabel="t", ylabel="value", xlim=(0, 1), ylim=(-0.05, 1.1))
        ax.set_title("det and singular values σ", fontsize=12)
        (self._vline,) = ax.plot([0, 0], [-0.05, 1.1], color=COLORS["grey"], lw=1.0)
        (self._det_dot,) = ax.plot([], [], "o", color=color, ms=8)
        (self._sv_dot,) = ax.plot([], [], "o", color=COLORS["black"], ms=6)
        self._title = fig.suptitle("", fontsize=13)
        self._prefix = "" if labels is None else f"lerp from {labels[0]} to {labels[1]}:  "
        self.interval = float(interval)
        self._frame(0)

    def _frame(self, f):
        t = self.t[f]
        self.cube.update(self.matrices[f])
        self._vline.set_xdata([t, t])
        self._det_dot.set_data([t], [self.det[f]])
        self._sv_dot.set_data([t], [self.singular_values[f, -1]])
        self._title.set_text(f"{self._prefix}t = {t:.2f}, det = {self.det[f] + 0.0:.2f}, rank {self.rank[f]}")
        return []

    def _moving(self):
        cube = self.cube
        out = [cube.cube.coll] + list(cube.columns.lines) + list(cube.columns.texts)
        return out + [self._vline, self._det_dot, self._sv_dot, self._title]

    def png(self):
        """The animation as an animated PNG (it loops).

        Show it with ``IPython.display.Image(data=anim.png(), format="png")``.

        Returns
        -------
        bytes
            The APNG file (:func:`kinlab.plotting.blit.record_apng`, 160 colours).
        """
        return record_apng(self.figure, self._frame, len(self.t), self._moving(), duration=self.interval, colors=160)


def lerp_collapse_animation(R1, R2, **kwargs):
    """A :class:`LerpCollapseAnimation` of the matrix lerp from ``R1`` to ``R2`` (see there).

    Parameters
    ----------
    R1, R2 : array_like, shape (3, 3)
        The keys (usually rotations).
    **kwargs
        Passed to :class:`LerpCollapseAnimation` (``t``, ``size``, ``dpi``, ``interval``,
        ``view``, ``labels``).

    Returns
    -------
    LerpCollapseAnimation
        The animation; ``png()`` renders it.
    """
    return LerpCollapseAnimation(R1, R2, **kwargs)
