r"""A three-ring gimbal: Euler angles as hardware (notebook 05).

An Euler matrix is a product of three elementary rotations, ``M = R_p(t1) R_q(t2) R_r(t3)``
(see :func:`kinlab.symbolic.euler_factors`). A gimbal builds exactly that product:

* the **outer ring** turns about the fixed axis ``p`` (angle ``t1``): pose ``R_p(t1)``;
* the **middle ring** is pinned inside it and turns about ``q`` (angle ``t2``):
  pose ``R_p(t1) R_q(t2)``;
* the **inner ring** is pinned inside that and turns about ``r`` (angle ``t3``): pose
  ``M``; the object is fixed to the inner ring.

For moving axes (``"XYZ"``) the outer ring carries the first written angle; for fixed
axes (``"xyz"``, ``M = R_z(c) R_y(b) R_x(a)``) the outer ring carries the *last* one.
Each ring lies in the plane of its own pivot axis and the next ring's pivot axis.

**Gimbal lock**: when the middle angle reaches ``+-90 deg`` (Tait-Bryan) or ``0, 180 deg``
(proper Euler) the inner ring's pivot axis lines up with the outer ring's, and turning
either ring does the same thing. :class:`GimbalArtist` colours the two aligned rings and
says so as the middle angle comes within ``warn`` of the lock.

Angles are radians here (the widget converts its degree sliders).
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from ..rotations import axis_angle_from_matrix, elementary_rotation, matrix_from_euler, parse_euler_sequence
from .blit import record_apng
from .spatial import airplane_mesh, draw_frame, draw_mesh, setup_3d
from .style import COLORS, use_style, widget_figure
from .style import COLORS as C

__all__ = [
    "RING_COLORS",
    "LOCK_COLOR",
    "gimbal_factors",
    "gimbal_ring_poses",
    "gimbal_lock_distance",
    "gimbal_geometry",
    "GimbalArtist",
    "draw_gimbal",
    "wing_tip",
    "sweep_paths",
    "GimbalSweepAnimation",
    "gimbal_sweep_animation",
    "plot_lock_nudges",
]

#: Colours of the outer, middle and inner ring.
RING_COLORS = (COLORS["orange"], COLORS["green"], COLORS["blue"])
#: Colour of the two rings whose axes line up at gimbal lock.
LOCK_COLOR = COLORS["vermillion"]

_E = np.eye(3)
_AXIS = {"x": 0, "y": 1, "z": 2}


def gimbal_factors(seq):
    """The rings of convention ``seq``, outer to inner: ``[(axis, written_index), ...]``.

    ``axis`` is 0, 1, 2 (x, y, z) and ``written_index`` says which of the written angles
    ``(a, b, c)`` turns that ring.

    Parameters
    ----------
    seq : str
        Euler convention, any of the 24: lower case = fixed (extrinsic) axes, upper case
        = moving (intrinsic) axes (see :func:`kinlab.rotations.parse_euler_sequence`).

    Returns
    -------
    list of 3 tuple of (int, int)
        ``(axis, written_index)`` of the outer, middle and inner ring. For moving axes
        the rings follow the written order; for fixed axes the order is reversed.

    Raises
    ------
    ValueError
        If ``seq`` is not a valid Euler sequence.

    Examples
    --------
    >>> gimbal_factors("xyz")     # M = R_z(c) R_y(b) R_x(a): the outer ring is c about z
    [(2, 2), (1, 1), (0, 0)]
    """
    axes, intrinsic, _ = parse_euler_sequence(seq)
    pairs = [(ax, k) for k, ax in enumerate(axes)]
    return pairs if intrinsic else pairs[::-1]


def gimbal_ring_poses(angles, seq):
    """Poses of the outer, middle and inner ring: ``(..., 3, 3, 3)``, the ring on axis ``-3``.

    ``poses[..., 0, :, :] = R_p(t1)``, ``poses[..., 1, :, :] = R_p(t1) R_q(t2)`` and
    ``poses[..., 2, :, :] = M = matrix_from_euler(angles, seq)``.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        The three angles (rad) in the order written in ``seq``.
    seq : str
        Euler convention, any of the 24 (see :func:`gimbal_factors`).

    Returns
    -------
    ndarray, shape (..., 3, 3, 3)
        Rotation matrices (columns = the ring's axes in world coordinates) of the outer,
        middle and inner ring, stacked on axis ``-3``.

    Raises
    ------
    ValueError
        If the last axis of ``angles`` is not of length 3, or ``seq`` is not a valid
        Euler sequence.
    """
    ang = np.asarray(angles, dtype=float)
    if ang.shape[-1:] != (3,):
        raise ValueError(f"angles must have shape (..., 3), got {ang.shape}")
    pose = np.broadcast_to(np.eye(3), ang.shape[:-1] + (3, 3))
    out = []
    for axis, k in gimbal_factors(seq):
        pose = pose @ elementary_rotation(axis, ang[..., k])
        out.append(pose)
    return np.stack(out, axis=-3)


def gimbal_lock_distance(middle, seq):
    """Angle (rad, ``>= 0``) from the middle angle to the nearest gimbal lock of ``seq``.

    The locks are at ``+-pi/2`` (Tait-Bryan) or at ``0`` and ``pi`` (proper Euler), so the
    distance is ``arcsin(|cos b|)`` or ``arcsin(|sin b|)``; it is also the angle between
    the inner and the outer pivot axis (0 when they line up).

    Parameters
    ----------
    middle : array_like, shape (...)
        The middle (second written) angle ``b`` (rad).
    seq : str
        Euler convention, any of the 24; only whether it is proper Euler or Tait-Bryan
        matters.

    Returns
    -------
    ndarray, shape (...)
        Distance (rad) to the nearest lock, in ``[0, pi/2]``.

    Raises
    ------
    ValueError
        If ``seq`` is not a valid Euler sequence.
    """
    _, _, proper = parse_euler_sequence(seq)
    b = np.asarray(middle, dtype=float)
    x = np.abs(np.sin(b)) if proper else np.abs(np.cos(b))
    return np.arcsin(np.clip(x, 0.0, 1.0))


def _third_axis(i, j):
    return 3 - i - j


def gimbal_geometry(angles, seq, radii=(1.0, 0.82, 0.64), n=97):
    """Points of the rings and their pivot axles for one set of angles.

    Parameters
    ----------
    angles : array_like, shape (3,)
        The three angles (rad) in the order written in ``seq`` (no batch dimensions).
    seq : str
        Euler convention, any of the 24.
    radii : sequence of 3 float
        Radius of the outer, middle and inner ring.
    n : int
        Points per ring (the circle is closed: the first and last point coincide).

    Returns
    -------
    dict
        ``rings``: ``(3, n, 3)`` closed circles (outer, middle, inner);
        ``axles``: ``(3, 2, 3)`` segments of each ring's pivot axis, from the ring
        outside it (the outer ring's axle reaches a fixed stand at ``1.25 r_outer``);
        ``axes``: ``(3, 3)`` the three pivot directions in world coordinates;
        ``poses``: ``(3, 3, 3)`` (:func:`gimbal_ring_poses`); ``matrix``: ``(3, 3)``
        the object's rotation ``M = matrix_from_euler(angles, seq)``.

    Raises
    ------
    ValueError
        If ``angles`` does not have shape ``(3,)`` or ``seq`` is not a valid Euler
        sequence.
    """
    ang = np.asarray(angles, dtype=float)
    if ang.shape != (3,):
        raise ValueError(f"angles must have shape (3,), got {ang.shape}")
    fac = gimbal_factors(seq)
    proper = fac[0][0] == fac[2][0]
    poses = gimbal_ring_poses(ang, seq)
    u = np.linspace(0.0, 2 * np.pi, n)
    cu, su = np.cos(u), np.sin(u)
    (p, _), (q, _), (r, _) = fac
    # plane of each ring, in its own frame: (own pivot, next pivot)
    spans = [(p, q), (q, r), (r, _third_axis(r, q) if proper else p)]
    rings = np.empty((3, n, 3))
    axles = np.empty((3, 2, 3))
    axes = np.empty((3, 3))
    outer_r = (1.25 * radii[0],) + tuple(radii[:2])
    for k, ((i, j), rad, pose) in enumerate(zip(spans, radii, poses)):
        e1, e2 = pose[:, i], pose[:, j]
        rings[k] = rad * (cu[:, None] * e1 + su[:, None] * e2)
        axes[k] = e1
        axles[k] = np.array([-outer_r[k] * e1, outer_r[k] * e1])
    return {"rings": rings, "axles": axles, "axes": axes, "poses": poses,
            "matrix": matrix_from_euler(ang, seq)}


class GimbalArtist:
    """Three nested rings with an object inside; ``update(angles, seq)`` moves them in place.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        The 3-D axes to draw into.
    angles : array_like, shape (3,)
        Initial angles (rad), in the order written in ``seq``.
    seq : str
        Any of the 24 conventions.
    radii : sequence of 3 float
        Outer, middle and inner ring.
    mesh : tuple of (list of ndarray, list of color), optional
        The object as ``(faces, colors)`` (default :func:`kinlab.plotting.airplane_mesh`
        sized to the inner ring).
    warn : float
        Distance (rad) from the lock within which the lock is highlighted.
    n : int
        Points per ring.
    ring_width : float
        Line width of the rings (1.5 times wider while highlighted).
    angle_names : sequence of 3 str
        Names of the three written angles, used in the ring labels, e.g. ``"α (x)"``.

    Attributes
    ----------
    rings, axles : lists of 3 Line3D (outer, middle, inner)
    labels : list of 3 Text3D, the angle driving each ring at the tip of its axle
    status : Text (2-D, bottom of the axes): distance from the lock (short: it fits a small panel)
    mesh : MeshArtist
    lock_distance : float
        Radians from the middle angle to the nearest lock, after the last update.
    locked : bool
        ``lock_distance < warn``.
    """

    def __init__(self, ax, angles=(0.0, 0.0, 0.0), seq="XYZ", radii=(1.0, 0.82, 0.64), mesh=None,
                 warn=np.deg2rad(10.0), n=97, ring_width=5.0, angle_names=("α", "β", "γ")):
        self.ax = ax
        self.radii = tuple(float(r) for r in radii)
        self.n = int(n)
        self.warn = float(warn)
        self.ring_width = float(ring_width)
        self.angle_names = tuple(angle_names)
        self.seq = None
        self.rings, self.axles, self.labels = [], [], []
        for k in range(3):
            (ring,) = ax.plot([0, 0], [0, 0], [0, 0], color=RING_COLORS[k], lw=ring_width,
                              solid_capstyle="round")
            (axle,) = ax.plot([0, 0], [0, 0], [0, 0], color=RING_COLORS[k], lw=1.6, ls="--")
            label = ax.text(0, 0, 0, "", color=RING_COLORS[k], fontsize=12, ha="center", va="center",
                            fontweight="bold")
            self.rings.append(ring)
            self.axles.append(axle)
            self.labels.append(label)
        if mesh is None:
            mesh = airplane_mesh(scale=0.8 * self.radii[2])
        self.mesh = draw_mesh(ax, mesh, lw=0.4)
        self.status = ax.text2D(0.5, 0.0, "", transform=ax.transAxes, ha="center", va="bottom",
                                fontsize=12)
        self.lock_distance = float("nan")
        self.locked = False
        self.update(angles, seq)

    def update(self, angles, seq=None):
        """Pose the rings and the object for ``angles`` (radians) in ``seq`` (default: unchanged).

        Also updates :attr:`lock_distance`, :attr:`locked`, the colours of the two
        aligned rings, the ring labels and the status text.

        Parameters
        ----------
        angles : array_like, shape (3,)
            The three angles (rad) in the order written in ``seq``.
        seq : str, optional
            A new convention; ``None`` keeps the current one.

        Returns
        -------
        GimbalArtist
            ``self``, updated in place.

        Raises
        ------
        ValueError
            If ``seq`` is not a valid Euler sequence or ``angles`` does not have shape ``(3,)``.
        """
        if seq is not None:
            parse_euler_sequence(seq)
            self.seq = seq
        seq = self.seq
        ang = np.asarray(angles, dtype=float)
        g = gimbal_geometry(ang, seq, self.radii, self.n)
        self.lock_distance = float(gimbal_lock_distance(ang[1], seq))
        self.locked = self.lock_distance < self.warn
        fac = gimbal_factors(seq)
        letters = "xyz"
        for k, (axis, idx) in enumerate(fac):
            P = g["rings"][k]
            self.rings[k].set_data_3d(P[:, 0], P[:, 1], P[:, 2])
            A = g["axles"][k]
            self.axles[k].set_data_3d(A[:, 0], A[:, 1], A[:, 2])
            aligned = self.locked and k != 1
            col = LOCK_COLOR if aligned else RING_COLORS[k]
            self.rings[k].set_color(col)
            self.rings[k].set_linewidth(self.ring_width * (1.5 if aligned else 1.0))
            self.axles[k].set_color(col)
            self.axles[k].set_linewidth(3.0 if aligned else 1.6)
            tip = A[1] * (1.0 + 0.12 / max(np.linalg.norm(A[1]), 1e-9))
            lab = self.labels[k]
            lab.set_text(f"{self.angle_names[idx]} ({letters[axis]})")
            lab.set_color(col)
            lab.set_position((tip[0], tip[1]))
            lab.set_3d_properties(tip[2], None)
        self.mesh.update(g["matrix"])
        d = np.rad2deg(self.lock_distance)
        if self.locked:
            self.status.set_text(f"GIMBAL LOCK: axes {d:.1f}° apart")
            self.status.set_color(LOCK_COLOR)
        else:
            self.status.set_text(f"{d:.1f}° from gimbal lock")
            self.status.set_color(COLORS["black"])
        return self

    def artists(self):
        """Every matplotlib artist :meth:`update` moves (to blit them).

        Returns
        -------
        list of matplotlib.artist.Artist
            The rings, their axles and labels, the object's polygons, the status text.
        """
        return [*self.rings, *self.axles, *self.labels, *self.mesh.artists(), self.status]


def draw_gimbal(ax, angles=(0.0, 0.0, 0.0), seq="XYZ", lim=1.15, title=None, **kwargs):
    """Set up ``ax`` (equal, axis-free 3-D view) and draw a :class:`GimbalArtist` on it.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        The 3-D axes; its limits, box aspect, view (elevation 22, azimuth 35) are set and
        its axes hidden.
    angles : array_like, shape (3,)
        Initial angles (rad), in the order written in ``seq``.
    seq : str
        Any of the 24 Euler conventions.
    lim : float
        Half-width of the view box, as a multiple of the outer ring's radius.
    title : str, optional
        Title of the axes.
    **kwargs
        Passed to :class:`GimbalArtist` (``radii``, ``mesh``, ``warn``, ``n``,
        ``ring_width``, ``angle_names``).

    Returns
    -------
    GimbalArtist
        The gimbal drawn; ``update(angles, seq)`` moves it.
    """
    L = lim * kwargs.get("radii", (1.0,))[0]
    ax.set_xlim(-L, L)
    ax.set_ylim(-L, L)
    ax.set_zlim(-L, L)
    ax.set_box_aspect((1, 1, 1), zoom=1.3)
    ax.set_axis_off()
    ax.view_init(22, 35)
    if title:
        ax.set_title(title)
    return GimbalArtist(ax, angles, seq, **kwargs)


# --------------------------------------------------------------------------------------
# Gimbal lock shown: the first and the third angle doing the same thing (notebook 05)
# --------------------------------------------------------------------------------------

def wing_tip(scale=0.8 * 0.64):
    """The left wing tip of :func:`kinlab.plotting.airplane_mesh` of size ``scale`` (body coordinates).

    The default is the airplane a :class:`GimbalArtist` with the default radii carries.

    Parameters
    ----------
    scale : float
        The ``scale`` the airplane mesh was built with.

    Returns
    -------
    ndarray, shape (3,)
        The point ``scale * (-0.325, 0.95, 0)`` in the airplane's body frame.
    """
    return scale * np.array([-0.325, 0.95, 0.0])


def sweep_paths(seq, middle, sweep, marker, base=(0.0, 0.0), n=61):
    """Where ``marker`` goes while the first angle sweeps, and while the third one does.

    Parameters
    ----------
    seq : str
        Euler convention, any of the 24.
    middle : float
        The middle angle (rad), held fixed.
    sweep : float
        Half-range (rad): each outer angle runs over ``base +- sweep`` while the other
        stays at its base value.
    marker : array_like, shape (3,)
        A point on the object, in body coordinates.
    base : sequence of 2 float
        Base values (rad) of the first and third written angle.
    n : int
        Samples per sweep.

    Returns
    -------
    first : ndarray, shape (n, 3)
        World positions of the marker while the first written angle sweeps.
    third : ndarray, shape (n, 3)
        World positions of the marker while the third written angle sweeps.
    """
    s = np.linspace(-sweep, sweep, n)
    a0, c0 = base
    ang_first = np.stack([a0 + s, np.full(n, middle), np.full(n, c0)], axis=-1)
    ang_third = np.stack([np.full(n, a0), np.full(n, middle), c0 + s], axis=-1)
    m = np.asarray(marker, float)
    return matrix_from_euler(ang_first, seq) @ m, matrix_from_euler(ang_third, seq) @ m


class GimbalSweepAnimation:
    """Two gimbals side by side, one at the lock and one away from it, sweeping the first
    written angle and then the third.

    At the lock both sweeps move the object in the same way (its wing tip runs along
    the same arc, only the rings differ); away from it they do not. Each panel shows the
    two arcs of the wing tip for the whole animation: the first angle's solid, the third
    angle's dashed, in the colours of the rings that carry them.

    Parameters
    ----------
    seq : str
        Convention (default fixed x-y-z, the handout's).
    middles : sequence of float
        Middle angle (rad) of each panel, e.g. ``(pi/2, pi/4)``.
    sweep : float
        Half-range of each sweep (rad).
    base : sequence of 2 float
        Base values (rad) of the first and third angle.
    n : int
        Frames per sweep (one sine period: out, back, the other way, back).
    size : tuple of 2 float
        Figure size ``(w, h)`` in inches.
    dpi : int
        Figure resolution.
    interval : float
        Milliseconds per frame.
    angle_names : sequence of 3 str
        Names of the three written angles, used in the titles and the legend.

    Attributes
    ----------
    figure : matplotlib.figure.Figure
        The figure (Agg, outside pyplot).
    angles : ndarray, shape (P, F, 3)
        The angles of every panel at every frame (rad); ``P`` panels, ``F = 2 n`` frames.
    paths : list of tuple of (ndarray, ndarray)
        :func:`sweep_paths` ``(first, third)`` of each panel.
    artists : list of GimbalArtist
        The gimbal of each panel.
    marker : ndarray, shape (3,)
        The traced point (the left wing tip), body coordinates.
    phase : ndarray of int, shape (F,)
        0 while the first angle sweeps, 1 while the third one does.

    Raises
    ------
    ValueError
        If ``seq`` is not a valid Euler sequence.
    """

    def __init__(self, seq="xyz", middles=(np.pi / 2, np.pi / 4), sweep=np.deg2rad(80.0), base=(0.0, 0.0),
                 n=12, size=(6.6, 3.9), dpi=100, interval=170, angle_names=("α", "β", "γ")):
        parse_euler_sequence(seq)
        self.seq = seq
        self.names = tuple(angle_names)
        self.interval = float(interval)
        wave = sweep * np.sin(2 * np.pi * np.arange(n) / n)
        self.phase = np.repeat([0, 1], n)
        F = 2 * n
        self.angles = np.zeros((len(middles), F, 3))
        for p, b in enumerate(middles):
            self.angles[p, :, 0] = base[0] + np.concatenate([wave, np.zeros(n)])
            self.angles[p, :, 1] = b
            self.angles[p, :, 2] = base[1] + np.concatenate([np.zeros(n), wave])
        fig = widget_figure(size=size, dpi=dpi)
        fig.set_layout_engine("none")
        self.figure = fig
        fac = gimbal_factors(seq)
        ring_of = {idx: k for k, (_, idx) in enumerate(fac)}       # written angle -> ring (0 outer)
        self._colors = (RING_COLORS[ring_of[0]], RING_COLORS[ring_of[2]])
        plane_scale = 0.66
        marker = wing_tip(plane_scale)
        self.paths, self.artists, self._heads, self._traces = [], [], [], []
        width = 1.0 / len(middles)
        for p, b in enumerate(middles):
            ax = fig.add_axes((p * width, 0.13, width, 0.74), projection="3d")
            art = draw_gimbal(ax, self.angles[p, 0], seq, ring_width=3.0, mesh=airplane_mesh(plane_scale))
            art.status.set_visible(False)
            for line in art.rings + art.axles:        # the rings behind, the object and its paths in front
                line.set_alpha(0.45)
            d = np.rad2deg(float(gimbal_lock_distance(b, seq)))
            state = "locked" if d < 1e-9 else f"{d:.0f}° from the lock"
            ax.set_title(f"{self.names[1]} = {np.rad2deg(b):.0f}°: {state}", fontsize=13,
                         color=LOCK_COLOR if d < 1e-9 else COLORS["black"], pad=0)
            first, third = sweep_paths(seq, b, sweep, marker, base)
            (l1,) = ax.plot(*first.T, color=self._colors[0], lw=4.0, label=f"while {self.names[0]} sweeps")
            (l2,) = ax.plot(*third.T, color=self._colors[1], lw=4.0, ls=(0, (2, 1.5)),
                            label=f"while {self.names[2]} sweeps")
            (head,) = ax.plot([], [], [], "o", color="k", ms=9)
            self.paths.append((first, third))
            self.artists.append(art)
            self._heads.append(head)
            self._traces += [l1, l2]
        self.marker = marker
        self._title = fig.text(0.5, 0.985, "", ha="center", va="top", fontsize=14, fontweight="bold")
        fig.legend(handles=self._traces[:2], loc="lower center", ncol=2, fontsize=11, frameon=False,
                   title="path of the left wing tip", title_fontsize=11, bbox_to_anchor=(0.5, 0.0))
        self._set_frame(0)

    @property
    def n_frames(self):
        """Number of frames ``F`` (two sweeps of ``n`` frames).

        Returns
        -------
        int
            ``angles.shape[1]``.
        """
        return self.angles.shape[1]

    def _set_frame(self, f):
        for p, art in enumerate(self.artists):
            art.update(self.angles[p, f])
            tip = matrix_from_euler(self.angles[p, f], self.seq) @ self.marker
            self._heads[p].set_data_3d([tip[0]], [tip[1]], [tip[2]])
        k = 0 if self.phase[f] == 0 else 2
        other = 2 - k
        self._title.set_text(f"sweeping {self.names[k]} ({self.names[other]} fixed)")
        self._title.set_color(self._colors[0 if k == 0 else 1])

    def _moving(self):
        out = []
        for art, head in zip(self.artists, self._heads):
            out += list(art.rings) + list(art.axles) + [art.mesh.coll] + list(art.labels) + [head]
        return out + self._traces + [self._title]

    def png(self):
        """The animation as an animated PNG (it loops).

        Show it with ``IPython.display.Image(data=anim.png(), format="png")``.

        Returns
        -------
        bytes
            The APNG file (:func:`kinlab.plotting.blit.record_apng`, 160 colours).
        """
        return record_apng(self.figure, self._set_frame, self.n_frames, self._moving(), duration=self.interval,
                           colors=160)


def gimbal_sweep_animation(seq="xyz", middles=(np.pi / 2, np.pi / 4), **kwargs):
    """A :class:`GimbalSweepAnimation`: at the lock the first and third angle move the object alike.

    Parameters
    ----------
    seq : str
        Euler convention, any of the 24.
    middles : sequence of float
        Middle angle (rad) of each panel.
    **kwargs
        Passed to :class:`GimbalSweepAnimation` (``sweep``, ``base``, ``n``, ``size``,
        ``dpi``, ``interval``, ``angle_names``).

    Returns
    -------
    GimbalSweepAnimation
        The animation; ``png()`` renders it.
    """
    return GimbalSweepAnimation(seq, middles, **kwargs)


def _turn_arrow(ax, axis, angle, radius=0.55, height=0.75, color="k", lw=2.5):
    """A curved arrow turning by ``angle`` (rad) about the world ``axis`` through the origin."""
    n = np.asarray(axis, float) / np.linalg.norm(axis)
    helper = np.array([1.0, 0, 0]) if abs(n[0]) < 0.9 else np.array([0, 1.0, 0])
    u = np.cross(n, helper)
    u /= np.linalg.norm(u)
    v = np.cross(n, u)
    phi = np.linspace(0.0, angle, 40)
    arc = height * n + radius * (np.cos(phi)[:, None] * u + np.sin(phi)[:, None] * v)
    ax.plot(*arc.T, color=color, lw=lw)
    tangent = np.sign(angle) * (-np.sin(phi[-1]) * u + np.cos(phi[-1]) * v)
    ax.quiver(*arc[-1], *(0.22 * tangent), color=color, lw=lw, arrow_length_ratio=0.9, normalize=False)


def plot_lock_nudges(seq="xyz", base=(0.0, 90.0, 0.0), nudge=30.0, size=(13.0, 4.8), view=(28, -55),
                     angle_names=("α", "β", "γ"), title=None):
    """The same axis, opposite effects: nudge the first angle, the third, and both, at a lock.

    Three panels: the object at ``base`` (a grey ghost) and after adding ``nudge`` to
    the first written angle, to the third, and to both. Each panel draws the world
    rotation that the nudge amounts to, ``M_new M_base^T`` (its axis through the object
    and a curved arrow of its angle), and the path of the left wing tip.

    Parameters
    ----------
    seq : str
        Euler convention, any of the 24.
    base : sequence of 3 float
        Angles in **degrees** (a lock: the middle angle at +-90 deg or 0/180 deg).
    nudge : float
        Degrees added.
    size : tuple of 2 float
        Figure size ``(w, h)`` in inches.
    view : tuple of 2 float
        Camera ``(elev, azim)`` in degrees.
    angle_names : sequence of 3 str
        Names of the three written angles, used in the panel titles.
    title : str, optional
        A title over the three panels.

    Returns
    -------
    fig : matplotlib.figure.Figure
        The figure with the three 3-D panels (a pyplot figure).
    turns : list of tuple of (ndarray or None, float)
        ``(axis, angle)`` of the world rotation of each panel: ``axis`` of shape (3,),
        angle in rad, ``>= 0``; axis ``None`` when the object does not move.
    """
    base_r = np.deg2rad(np.asarray(base, float))
    d = np.deg2rad(nudge)
    M0 = matrix_from_euler(base_r, seq)
    plane = airplane_mesh(0.9)
    ghost = (list(plane[0]), ["#c8c8c8"] * len(plane[0]))
    a, _, c = angle_names
    cases = [(f"{a} + {nudge:g}°", [d, 0, 0]), (f"{c} + {nudge:g}°", [0, 0, d]),
             (f"{a} and {c} + {nudge:g}°", [d, 0, d])]
    use_style()
    fig = plt.figure(figsize=size, layout="none")     # constrained layout cuts the titles of 3-D axes
    fig.subplots_adjust(left=0.0, right=1.0, bottom=0.0, top=0.84 if title else 0.9, wspace=0.0)
    if title:
        fig.suptitle(title, y=0.985)
    axes = [fig.add_subplot(1, 3, k + 1, projection="3d") for k in range(3)]
    turns = []
    reference = None
    for ax, (name, dd) in zip(axes, cases):
        setup_3d(ax, lim=0.95, view=view)
        ax.set_box_aspect((1, 1, 1), zoom=1.25)
        ax.set_axis_off()                  # the world frame drawn below labels the axes
        draw_frame(ax, np.eye(3), length=1.0, lw=1.5, alpha=0.6)
        draw_mesh(ax, ghost, M0, alpha=0.35, lw=0.3)
        M1 = matrix_from_euler(base_r + np.asarray(dd), seq)
        draw_mesh(ax, plane, M1)
        axis, angle = axis_angle_from_matrix(M1 @ M0.T)
        angle = float(angle)
        if angle < 1e-9:
            turns.append((None, 0.0))
            ax.set_title(f"{name}: no motion at all", fontsize=14, color=LOCK_COLOR)
            continue
        turns.append((axis, angle))
        if reference is None:          # the first turn's axis, pointing along the positive world axis
            reference = axis * np.sign(axis[np.argmax(np.abs(axis))])
        signed = angle if axis @ reference > 0 else -angle
        k = int(np.argmax(np.abs(reference)))
        where = f"world {'xyz'[k]}" if abs(abs(reference[k]) - 1) < 1e-9 else "the same world axis"
        ax.plot(*np.array([-1.15 * reference, 1.15 * reference]).T, color=C["black"], lw=2.0, ls="--")
        _turn_arrow(ax, reference, signed, radius=0.7, height=0.55, color=C["black"], lw=3.0)
        turn = f"{np.rad2deg(signed):+.0f}°".replace("-", "−")
        ax.set_title(f"{name}: {turn} about {where}", fontsize=14)
    return fig, turns
