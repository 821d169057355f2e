r"""Drawing interpolation: the handout's circle and sphere pictures, marker paths of
lerp / nlerp / slerp on the sphere, key sequences, an object posed along a path (small
multiples and animations), angular-speed profiles, and keyframed planar chains with the
floor and wall they should not pass through (notebooks 08 and 09).

Conventions as in :mod:`kinlab.plotting.spatial`: rotation matrices act on column
vectors, a "marker" is a point fixed on the object whose image ``R @ marker`` traces the
orientation on the sphere. Every ``draw_*`` returns an artist with ``update(...)`` that
moves the existing matplotlib artists.
"""

from __future__ import annotations

from typing import Dict, Mapping, Optional, Sequence

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Rectangle

from .. import interpolation as _I
from .. import quaternions as _Q
from .. import rotations as _R
from .blit import BlitRecorder, apng_bytes
from .chains import ChainArtist
from .spatial import draw_frame, draw_mesh, draw_sphere, setup_3d
from .style import ANIMATION_DPI, COLORS, METHOD_COLORS, subplots, use_style

__all__ = [
    "CirclePictureArtist",
    "draw_circle_interpolation",
    "SpherePictureArtist",
    "draw_sphere_interpolation",
    "view_facing",
    "view_of_path",
    "lerp_marker_points",
    "InterpolationPathsArtist",
    "draw_interpolation_paths",
    "KeySequenceArtist",
    "draw_key_sequence",
    "pose_grid",
    "PoseAnimation",
    "pose_animation",
    "ProfileArtist",
    "plot_profiles",
    "plot_angular_speed",
    "draw_chain_strobe",
    "draw_floor",
    "draw_wall",
    "keyed_chain_figure",
]

_LABELS = {"lerp": "lerp", "nlerp": "nlerp", "slerp": "slerp"}


def _unit(v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


# --------------------------------------------------------------------------------------
# The handout's circle and sphere pictures
# --------------------------------------------------------------------------------------

class CirclePictureArtist:
    """The handout's unit-circle picture; ``update(angle1, angle2)`` moves the keys.

    The keys are the points ``(cos angle, sin angle)`` of the unit circle (two components
    of a unit quaternion). Drawn: the circle, the slerp arc between the keys, the chord,
    ``n + 1`` lerp points evenly spaced on the chord, their projections onto the circle
    (nlerp, with dotted rays from the origin) and ``n + 1`` slerp points evenly spaced
    on the arc. Fixes the axes to an equal-aspect square ``[-1.25, 1.25]``.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2-D axes to draw into.
    angle1 : float
        Angle of the first key on the circle [rad].
    angle2 : float
        Angle of the second key [rad]; the arc goes from ``angle1`` to ``angle2`` (the
        short or the long way, as the numbers say).
    n : int, default: 6
        Number of steps: ``n + 1`` points per method, the keys included.
    annotate : bool, default: True
        Write ``q_1``, ``q_2`` next to the keys.

    Attributes
    ----------
    nlerp_angles : ndarray, shape (n + 1,)
        Angles of the nlerp points [rad], in ``(-pi, pi]``.
    slerp_angles : ndarray, shape (n + 1,)
        Angles of the slerp points [rad] (evenly spaced).
    """

    def __init__(self, ax, angle1, angle2, n=6, annotate=True):
        self.ax = ax
        self.n = n
        u = np.linspace(0, 2 * np.pi, 241)
        ax.plot(np.cos(u), np.sin(u), color=COLORS["grey"], lw=1.2, zorder=1)
        (self.arc,) = ax.plot([], [], color=METHOD_COLORS["slerp"], lw=3, alpha=0.35, zorder=2)
        (self.chord,) = ax.plot([], [], color=METHOD_COLORS["lerp"], lw=1.5, zorder=2)
        self.rays = [ax.plot([], [], color=COLORS["grey"], lw=0.8, ls=":", zorder=1)[0] for _ in range(n + 1)]
        (self.lerp_pts,) = ax.plot([], [], "s", color=METHOD_COLORS["lerp"], ms=7, zorder=4,
                                   label="lerp: even steps on the chord")
        (self.nlerp_pts,) = ax.plot([], [], "o", color=METHOD_COLORS["nlerp"], ms=8, zorder=5,
                                    label="nlerp: lerp pushed out to the circle")
        (self.slerp_pts,) = ax.plot([], [], "o", mfc="none", mec=METHOD_COLORS["slerp"], mew=2.2, ms=13,
                                    zorder=3, label="slerp: even steps on the arc")
        (self.keys,) = ax.plot([], [], "k*", ms=15, zorder=6, label="keys $q_1$, $q_2$")
        self.texts = [ax.text(0, 0, s, fontsize=14, ha="center", va="center") for s in ("$q_1$", "$q_2$")] \
            if annotate else []
        ax.set_aspect("equal")
        ax.set_xlim(-1.25, 1.25)
        ax.set_ylim(-1.25, 1.25)
        self.update(angle1, angle2)

    def update(self, angle1, angle2):
        """Move the keys to new angles and redraw the points, chord and arc.

        Parameters
        ----------
        angle1 : float
            Angle of the first key [rad].
        angle2 : float
            Angle of the second key [rad].

        Returns
        -------
        CirclePictureArtist
            ``self``, for chaining (``nlerp_angles`` and ``slerp_angles`` updated).
        """
        q1 = np.array([np.cos(angle1), np.sin(angle1)])
        q2 = np.array([np.cos(angle2), np.sin(angle2)])
        t = np.linspace(0, 1, self.n + 1)
        chord = (1 - t)[:, None] * q1 + t[:, None] * q2
        proj = _unit(chord)
        a = angle1 + t * (angle2 - angle1)
        arc_u = np.linspace(angle1, angle2, 100)
        self.arc.set_data(np.cos(arc_u), np.sin(arc_u))
        self.chord.set_data([q1[0], q2[0]], [q1[1], q2[1]])
        for r, p in zip(self.rays, proj):
            r.set_data([0, p[0]], [0, p[1]])
        self.lerp_pts.set_data(chord[:, 0], chord[:, 1])
        self.nlerp_pts.set_data(proj[:, 0], proj[:, 1])
        self.slerp_pts.set_data(np.cos(a), np.sin(a))
        self.keys.set_data([q1[0], q2[0]], [q1[1], q2[1]])
        for txt, p in zip(self.texts, (q1, q2)):
            txt.set_position(1.14 * p)
        self.nlerp_angles = np.arctan2(proj[:, 1], proj[:, 0])
        self.slerp_angles = a
        return self


def draw_circle_interpolation(ax, angle1, angle2, n=6, annotate=True, title=None):
    """The handout's "interpolating on the unit circle" picture, drawn exactly.

    Keys at ``angle1`` and ``angle2`` on the unit circle; ``n + 1`` evenly spaced lerp
    points on the chord, their projections onto the circle (nlerp), and ``n + 1`` evenly
    spaced slerp points on the arc. The artist keeps ``nlerp_angles`` and
    ``slerp_angles`` (radians) so the spacing can be printed.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2-D axes to draw into.
    angle1 : float
        Angle of the first key on the unit circle [rad].
    angle2 : float
        Angle of the second key [rad].
    n : int, default: 6
        Number of steps (``n + 1`` points per method).
    annotate : bool, default: True
        Write ``q_1``, ``q_2`` next to the keys.
    title : str, optional
        Axes title.

    Returns
    -------
    CirclePictureArtist
        The picture; ``update(angle1, angle2)`` moves the keys.
    """
    art = CirclePictureArtist(ax, angle1, angle2, n, annotate)
    ax.set_xlabel("component 1 (e.g. $s$)")
    ax.set_ylabel("component 2 (e.g. $x$)")
    if title:
        ax.set_title(title)
    return art


class SpherePictureArtist:
    """The handout's unit-sphere picture; ``update(p1, p2)`` moves the keys.

    The 3-D version of :class:`CirclePictureArtist`: a wireframe unit sphere, the great
    arc between the keys (slerp), the chord, ``n + 1`` lerp points on the chord, their
    projections onto the sphere (nlerp) and ``n + 1`` slerp points evenly spaced on the arc.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        Axes to draw into.
    p1 : array_like, shape (3,)
        First key (normalised to the unit sphere).
    p2 : array_like, shape (3,)
        Second key (normalised). Equal keys draw everything at the one point; opposite
        keys raise ``ValueError`` (every great circle through them is an arc, and the
        chord's midpoint is the centre, which nlerp cannot project).
    n : int, default: 6
        Number of steps (``n + 1`` points per method).
    wire : int, default: 11
        Density of the sphere's wireframe (``n`` of :func:`kinlab.plotting.draw_sphere`).
    """

    def __init__(self, ax, p1, p2, n=6, wire=11):
        self.ax = ax
        self.n = n
        draw_sphere(ax, n=wire, alpha=0.18)
        (self.arc,) = ax.plot([], [], [], color=METHOD_COLORS["slerp"], lw=3, alpha=0.45)
        (self.chord,) = ax.plot([], [], [], color=METHOD_COLORS["lerp"], lw=1.5)
        (self.lerp_pts,) = ax.plot([], [], [], "s", color=METHOD_COLORS["lerp"], ms=6, label="lerp (chord)")
        (self.nlerp_pts,) = ax.plot([], [], [], "o", color=METHOD_COLORS["nlerp"], ms=7, label="nlerp")
        (self.slerp_pts,) = ax.plot([], [], [], "o", mfc="none", mec=METHOD_COLORS["slerp"], mew=2, ms=11,
                                    label="slerp")
        (self.keys,) = ax.plot([], [], [], "k*", ms=14, label="keys")
        self.update(p1, p2)

    def update(self, p1, p2):
        """Move the keys and redraw the arc, chord and points.

        Parameters
        ----------
        p1 : array_like, shape (3,)
            First key (normalised to the unit sphere).
        p2 : array_like, shape (3,)
            Second key (normalised); not opposite to ``p1``.

        Returns
        -------
        SpherePictureArtist
            ``self``, for chaining.

        Raises
        ------
        ValueError
            If the keys are opposite (within 1e-9 rad).
        """
        p1, p2 = _unit(p1), _unit(p2)
        om = 2 * np.arctan2(np.linalg.norm(p1 - p2), np.linalg.norm(p1 + p2))   # the angle, accurate near 0 and pi
        if om > np.pi - 1e-9:
            raise ValueError("opposite keys: every great circle through them is an arc from one to the "
                             "other, and the chord's midpoint is the centre (nlerp cannot project it)")
        t = np.linspace(0, 1, self.n + 1)
        chord = (1 - t)[:, None] * p1 + t[:, None] * p2
        proj = _unit(chord)
        tt = np.linspace(0, 1, 100)

        def _slide_slerp(u):
            # the slide's slerp formula on the sphere's points p1, p2 at the parameters u, shape (len(u), 3)
            # (interpolation.slerp_naive is the same formula for quaternions, shape (..., 4)), with
            # sin(a om) / sin(om) written as a sinc(a om / pi) / sinc(om / pi): no 0 / 0 for equal keys
            def weight(a):
                return a * np.sinc(a * om / np.pi) / np.sinc(om / np.pi)
            return weight(1 - u)[:, None] * p1 + weight(u)[:, None] * p2

        arc, sl = _slide_slerp(tt), _slide_slerp(t)
        self.arc.set_data_3d(*arc.T)
        self.chord.set_data_3d(*np.stack([p1, p2]).T)
        self.lerp_pts.set_data_3d(*chord.T)
        self.nlerp_pts.set_data_3d(*proj.T)
        self.slerp_pts.set_data_3d(*sl.T)
        self.keys.set_data_3d(*np.stack([p1, p2]).T)
        return self


def view_facing(p1, p2, tilt=0.0):
    """``(elev, azim)`` in degrees of a camera looking at the arc from ``p1`` to ``p2`` from the front.

    The camera looks along the arc's normal ``p1 x p2``, tilted by ``tilt`` towards its
    midpoint, so the arc shows open (not edge-on).

    Parameters
    ----------
    p1 : array_like, shape (3,)
        Start of the arc (any length, not zero).
    p2 : array_like, shape (3,)
        End of the arc. When it is parallel to ``p1`` the normal is taken as +z.
    tilt : float, default: 0.0
        Weight of the unit midpoint direction added to the unit normal (0: straight along
        the normal; 1: halfway, 45 degrees, towards the midpoint).

    Returns
    -------
    elev : float
        Elevation [deg], for ``ax.view_init`` / :func:`kinlab.plotting.setup_3d`.
    azim : float
        Azimuth [deg].
    """
    p1, p2 = _unit(p1), _unit(p2)
    n = np.cross(p1, p2)
    n = n / np.linalg.norm(n) if np.linalg.norm(n) > 1e-12 else np.array([0.0, 0.0, 1.0])
    d = _unit(n + tilt * _unit(p1 + p2))
    return float(np.degrees(np.arcsin(d[2]))), float(np.degrees(np.arctan2(d[1], d[0])))


def draw_sphere_interpolation(ax, p1, p2, n=6, title=None, labels=("$s$", "$x$", "$y$"), view=None):
    """The handout's "2-angle rotation (unit sphere)" picture: great arc, chord, projections.

    ``p1, p2`` are points of the unit sphere (three quaternion components, the fourth
    zero). ``view=None`` looks at the arc from the front (:func:`view_facing`). Returns a
    :class:`SpherePictureArtist`.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        Axes to set up (cube of half-width 1.1) and draw into.
    p1 : array_like, shape (3,)
        First key (normalised to the unit sphere).
    p2 : array_like, shape (3,)
        Second key (normalised).
    n : int, default: 6
        Number of steps (``n + 1`` points per method).
    title : str, optional
        Axes title.
    labels : tuple of str, default: ("$s$", "$x$", "$y$")
        Axis labels: the three quaternion components shown.
    view : tuple of float, optional
        Camera ``(elev, azim)`` in degrees; None: :func:`view_facing` of the keys.

    Returns
    -------
    SpherePictureArtist
        The picture; ``update(p1, p2)`` moves the keys.
    """
    setup_3d(ax, lim=1.1, labels=labels, title=title, view=view or view_facing(p1, p2))
    return SpherePictureArtist(ax, p1, p2, n)


# --------------------------------------------------------------------------------------
# Marker paths of lerp / nlerp / slerp between two keys (the slerp explorer's picture)
# --------------------------------------------------------------------------------------

def lerp_marker_points(q1, q2, t, marker, shortest=True):
    r"""Where the marker goes under *un-normalised* lerp, used as a rotation ``v -> q v q*``.

    The chord point :math:`c = (1-t) q_1 + t q_2` is not a unit quaternion; the map
    :math:`v \mapsto c\,[0, v]\,\bar c` (what unit-quaternion formulas do with it) rotates
    *and* scales by :math:`\|c\|^2`, so the marker dips inside the sphere.

    Parameters
    ----------
    q1 : array_like, shape (4,)
        First key, a unit quaternion ``[s, x, y, z]``.
    q2 : array_like, shape (4,)
        Second key, a unit quaternion ``[s, x, y, z]``.
    t : float or array_like, shape (...)
        Interpolation parameter(s), 0 at ``q1`` and 1 at ``q2``.
    marker : array_like, shape (3,)
        The point fixed on the object.
    shortest : bool, default: True
        Negate ``q2`` first when ``q1 . q2 < 0`` (the short way round).

    Returns
    -------
    points : ndarray, shape (..., 3)
        The marker moved by :math:`v \mapsto c\,[0, v]\,\bar c`: rotated by
        :math:`c / \|c\|` and scaled by :math:`\|c\|^2` (zero where :math:`c = 0`).
    norm : ndarray, shape (...)
        :math:`\|c\|`, the norm of the chord point.
    """
    q1 = np.asarray(q1, float)
    q2 = np.asarray(q2, float)
    if shortest and float(np.dot(q1, q2)) < 0:
        q2 = -q2
    c = _I.lerp(q1, q2, np.asarray(t, float))
    n = _Q.norm(c)
    ok = (n > 1e-12)[..., None]
    # where the chord passes through 0 (opposite keys, no flip) the map is zero: any rotation times 0
    unit = np.where(ok, c / np.where(ok, n[..., None], 1.0), _Q.identity())
    R = _R.matrix_from_quaternion(unit)
    pts = np.einsum("...ij,j->...i", R, np.asarray(marker, float)) * (n**2)[..., None]
    return pts, n


class InterpolationPathsArtist:
    """Marker paths of lerp, nlerp and slerp between two keys, with evenly spaced ticks in t.

    ``update(q1, q2, t, shortest)`` recomputes the paths; after it the attributes
    ``points`` (method -> marker position at ``t``), ``dot`` (``q1 . q2`` as given),
    ``flipped`` (whether ``q2`` was negated) and ``travel`` (rotation angle travelled by
    slerp from ``t = 0`` to 1, radians) describe the state.

    The marker's sphere (radius ``|marker|``) is drawn as a faint wireframe; each method
    gets a line over ``samples`` values of t, dots at ``ticks - 2`` evenly spaced values
    strictly between the keys, and a big dot at the current ``t``; the keys are stars
    labelled ``q_1``, ``q_2``. lerp uses :func:`lerp_marker_points`, nlerp and slerp
    :func:`kinlab.interpolation.nlerp` and :func:`kinlab.interpolation.slerp` (an nlerp
    through the origin, opposite keys without the flip, gives no line).

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        Axes to draw into (set up by the caller, e.g. :func:`draw_interpolation_paths`).
    q1 : array_like, shape (4,)
        First key, a unit quaternion ``[s, x, y, z]``.
    q2 : array_like, shape (4,)
        Second key, a unit quaternion ``[s, x, y, z]``.
    t : float, default: 0.5
        Current interpolation parameter (the big dots).
    shortest : bool, default: True
        Negate ``q2`` when ``q1 . q2 < 0`` (the short way round).
    marker : array_like, shape (3,), default: (1, 0, 0)
        The point fixed on the object whose image is drawn.
    methods : sequence of str, default: ("lerp", "nlerp", "slerp")
        Which methods to draw (a subset of the default).
    samples : int, default: 61
        Number of values of t in ``[0, 1]`` for each line.
    ticks : int, default: 9
        Number of evenly spaced values of t in ``[0, 1]`` for the dots (the two ends,
        at the keys, are left out).
    wire : int, default: 9
        Density of the sphere's wireframe (``n`` of :func:`kinlab.plotting.draw_sphere`).
    legend : bool, default: True
        Add a legend (upper left) with :meth:`legend_handles`.

    Attributes
    ----------
    points : dict
        ``method -> ndarray, shape (3,)``: the marker at the current ``t``.
    dot : float
        ``q1 . q2`` as given.
    flipped : bool
        Whether ``q2`` was negated.
    travel : float
        Rotation angle travelled by slerp from ``t = 0`` to 1 [rad].
    legend : matplotlib.legend.Legend or None
        The legend, if any.
    """

    def __init__(self, ax, q1, q2, t=0.5, shortest=True, marker=(1.0, 0.0, 0.0),
                 methods=("lerp", "nlerp", "slerp"), samples=61, ticks=9, wire=9, legend=True):
        self.ax = ax
        self.marker = np.asarray(marker, float)
        self.methods = tuple(methods)
        self.samples = np.linspace(0.0, 1.0, samples)
        # evenly spaced t strictly between the keys (the keys have their own stars)
        self.ticks = np.linspace(0.0, 1.0, ticks)[1:-1]
        draw_sphere(ax, radius=float(np.linalg.norm(self.marker)), n=wire, alpha=0.15)
        self.lines, self.tick_pts, self.heads = {}, {}, {}
        line_style = {"lerp": dict(ls="--", lw=2.4), "nlerp": dict(ls="-", lw=5.0, alpha=0.45),
                      "slerp": dict(ls="-", lw=2.0)}
        tick_style = {"lerp": dict(marker="s", ms=5), "nlerp": dict(marker="o", ms=7),
                      "slerp": dict(marker="o", ms=11, mfc="none", mew=2.0)}
        for m in self.methods:
            c = METHOD_COLORS[m]
            (self.lines[m],) = ax.plot([], [], [], color=c, label=_LABELS[m], **line_style[m])
            (self.tick_pts[m],) = ax.plot([], [], [], ls="none", color=c, **tick_style[m])
            (self.heads[m],) = ax.plot([], [], [], "o", color=c, ms=12, mec="k", mew=1.0)
        (self.key_pts,) = ax.plot([], [], [], "k*", ms=15, label="keys", zorder=10)
        self.key_text = [ax.text(0, 0, 0, s, fontsize=14, ha="center", va="center") for s in ("$q_1$", "$q_2$")]
        self.legend = None
        if legend:
            self.legend = ax.legend(handles=self.legend_handles(), loc="upper left", fontsize=11)
        self.update(q1, q2, t, shortest)

    def legend_handles(self, t=None):
        """Legend entries: each method (line and its evenly spaced dots), the keys, and the big dots.

        Parameters
        ----------
        t : float, optional
            Value written in the entry of the big dots (``"position at t = 0.5"``); None:
            ``"position at the current t"``.

        Returns
        -------
        list of matplotlib.lines.Line2D
            Proxy artists, one per method, then the keys and the current position.
        """
        out = []
        for m in self.methods:
            ln, tk = self.lines[m], self.tick_pts[m]
            out.append(Line2D([], [], color=ln.get_color(), ls=ln.get_linestyle(), lw=min(ln.get_linewidth(), 3.0),
                              alpha=ln.get_alpha(), marker=tk.get_marker(), ms=tk.get_markersize(),
                              mfc=tk.get_markerfacecolor(), mec=tk.get_markeredgecolor(), label=_LABELS[m]))
        out.append(Line2D([], [], ls="none", marker="*", color="k", ms=15, label="keys $q_1$, $q_2$"))
        at = "the current t" if t is None else f"t = {t:g}"
        out.append(Line2D([], [], ls="none", marker="o", ms=12, mfc=COLORS["grey"], mec="k", label=f"position at {at}"))
        return out

    def _paths(self, q1, q2, t, shortest):
        out = {}
        for m in self.methods:
            if m == "lerp":
                out[m] = lerp_marker_points(q1, q2, t, self.marker, shortest)[0]
                continue
            f = _I.slerp if m == "slerp" else _I.nlerp
            try:
                q = f(q1, q2, t, shortest=shortest)
            except ValueError:  # nlerp through the origin (opposite keys, no flip)
                out[m] = np.full(np.shape(t) + (3,), np.nan)
                continue
            out[m] = _Q.rotate(q, self.marker, normalize=True)
        return out

    def update(self, q1, q2, t=0.5, shortest=True):
        """Recompute and redraw the paths for new keys, ``t`` or flip choice.

        Parameters
        ----------
        q1 : array_like, shape (4,)
            First key, a unit quaternion ``[s, x, y, z]``.
        q2 : array_like, shape (4,)
            Second key, a unit quaternion ``[s, x, y, z]``.
        t : float, default: 0.5
            Current interpolation parameter.
        shortest : bool, default: True
            Negate ``q2`` when ``q1 . q2 < 0``.

        Returns
        -------
        InterpolationPathsArtist
            ``self``, for chaining (``points``, ``dot``, ``flipped``, ``travel`` updated).
        """
        q1 = np.asarray(q1, float)
        q2 = np.asarray(q2, float)
        self.dot = float(np.dot(q1, q2))
        self.flipped = bool(shortest and self.dot < 0)
        allt = np.concatenate([self.samples, self.ticks, [float(t)]])
        paths = self._paths(q1, q2, allt, shortest)
        ns, nt = len(self.samples), len(self.ticks)
        self.points = {}
        for m in self.methods:
            P = paths[m]
            self.lines[m].set_data_3d(*P[:ns].T)
            self.tick_pts[m].set_data_3d(*P[ns:ns + nt].T)
            self.heads[m].set_data_3d(*P[-1:].T)
            self.points[m] = P[-1]
        ends = _Q.rotate(np.stack([q1, q2]), self.marker, normalize=True)
        self.key_pts.set_data_3d(*ends.T)
        # labels outside the sphere, pushed away from the other key so that they never overlap
        for k, (txt, p) in enumerate(zip(self.key_text, ends)):
            away = p - ends[1 - k]
            away = away / np.linalg.norm(away) if np.linalg.norm(away) > 1e-9 else np.zeros(3)
            lab = 1.22 * p + 0.16 * away
            txt.set_position((lab[0], lab[1]))
            txt.set_3d_properties(lab[2], None)
        qq2 = -q2 if self.flipped else q2
        # slerp travels 2 * Omega of rotation, Omega the S^3 angle between q1 and the q2 used
        self.travel = float(4.0 * np.arctan2(np.linalg.norm(q1 - qq2), np.linalg.norm(q1 + qq2)))
        return self


def view_of_path(points, elevation_bias=10.0):
    """``(elev, azim)`` in degrees of a camera that sees a path on a sphere from the front.

    The camera looks from the direction of the path's mean point (so a short arc sits in
    the middle of the sphere's disc, not on its outline; a whole circle is seen face on,
    along its axis), raised by ``elevation_bias`` degrees so that the sphere's equator
    does not show edge-on.

    Parameters
    ----------
    points : array_like, shape (..., 3)
        Points of the path; rows that are not finite (NaN) are ignored.
    elevation_bias : float, default: 10.0
        Degrees added to the elevation (the result is clipped to ``[-80, 80]``).

    Returns
    -------
    elev : float
        Elevation [deg].
    azim : float
        Azimuth [deg].
    """
    P = np.asarray(points, float).reshape(-1, 3)
    P = P[np.all(np.isfinite(P), axis=-1)]
    d = P.mean(axis=0) if len(P) else np.array([1.0, 1.0, 0.5])
    if np.linalg.norm(d) < 1e-6:                   # a great circle through both poles: its axis
        d = np.cross(P[0], P[len(P) // 3])
    d = d / np.linalg.norm(d)
    elev = float(np.degrees(np.arcsin(np.clip(d[2], -1, 1))))
    azim = float(np.degrees(np.arctan2(d[1], d[0])))
    return float(np.clip(elev + elevation_bias, -80, 80)), azim


def draw_interpolation_paths(ax, q1, q2, t=0.5, shortest=True, marker=(1.0, 0.0, 0.0), title=None,
                             view=(22, 35), **kwargs):
    """Set up a 3-D axes and draw the marker paths of lerp, nlerp and slerp from ``q1`` to ``q2``.

    ``shortest=False`` skips the shortest-path flip, so keys with ``q1 . q2 < 0`` are
    joined the long way round. The lerp path uses :func:`lerp_marker_points` (it leaves the
    sphere). Small dots mark evenly spaced values of ``t`` between the keys; big dots the
    current ``t`` (in the legend too). ``view="path"`` turns the camera to face the slerp
    path (:func:`view_of_path`). Returns an :class:`InterpolationPathsArtist`.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        Axes to set up (cube of half-width ``1.1 |marker|``) and draw into.
    q1 : array_like, shape (4,)
        First key, a unit quaternion ``[s, x, y, z]``.
    q2 : array_like, shape (4,)
        Second key, a unit quaternion ``[s, x, y, z]``.
    t : float, default: 0.5
        Current interpolation parameter (the big dots).
    shortest : bool, default: True
        Negate ``q2`` when ``q1 . q2 < 0``.
    marker : array_like, shape (3,), default: (1, 0, 0)
        The point fixed on the object whose image is drawn.
    title : str, optional
        Axes title.
    view : tuple of float or "path", default: (22, 35)
        Camera ``(elev, azim)`` in degrees, or ``"path"`` to face the slerp path.
    **kwargs
        Passed to :class:`InterpolationPathsArtist` (``methods``, ``samples``, ``ticks``,
        ``wire``, ``legend``).

    Returns
    -------
    InterpolationPathsArtist
        The paths; ``update(q1, q2, t, shortest)`` recomputes them.
    """
    r = float(np.linalg.norm(marker))
    if isinstance(view, str) and view == "path":
        qs = _I.slerp(np.asarray(q1, float), np.asarray(q2, float), np.linspace(0, 1, 25), shortest=shortest)
        view = view_of_path(_Q.rotate(qs, np.asarray(marker, float), normalize=True))
    setup_3d(ax, lim=1.1 * r, title=title, view=view)
    return InterpolationPathsArtist(ax, q1, q2, t, shortest, marker, **kwargs)


# --------------------------------------------------------------------------------------
# Key sequences and poses along a path
# --------------------------------------------------------------------------------------

class KeySequenceArtist:
    """Numbered key markers ``R_k @ marker`` on the sphere; ``update(R_keys)`` moves them.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        Axes to draw into.
    R_keys : array_like, shape (K, 3, 3)
        Key orientations (rotation matrices).
    marker : array_like, shape (3,), default: (1, 0, 0)
        The point fixed on the object.
    color : colour, default: "k"
        Colour of the dots and numbers.
    size : float, default: 13
        Font size of the numbers (the dots are ``0.75 * size`` points).
    labels : sequence of str, optional
        One text per key, written at ``1.13 * R_k @ marker``; default ``"0"``, ``"1"``, ...

    Attributes
    ----------
    positions : ndarray, shape (K, 3)
        The current marker positions ``R_k @ marker``.
    """

    def __init__(self, ax, R_keys, marker=(1.0, 0.0, 0.0), color="k", size=13, labels=None):
        self.ax = ax
        self.marker = np.asarray(marker, float)
        R_keys = np.asarray(R_keys, float)
        n = len(R_keys)
        (self.points,) = ax.plot([], [], [], "o", color=color, ms=size * 0.75, mec="white", mew=1.2,
                                 label="keys", zorder=10)
        labels = [str(k) for k in range(n)] if labels is None else list(labels)
        self.texts = [ax.text(0, 0, 0, s, fontsize=size, fontweight="bold", color=color) for s in labels]
        self.update(R_keys)

    def update(self, R_keys):
        """Move the dots and numbers to new key orientations.

        Parameters
        ----------
        R_keys : array_like, shape (K, 3, 3)
            Key orientations, as many as at construction.

        Returns
        -------
        KeySequenceArtist
            ``self``, for chaining (``positions`` updated).
        """
        P = np.einsum("kij,j->ki", np.asarray(R_keys, float), self.marker)
        self.points.set_data_3d(*P.T)
        for txt, p in zip(self.texts, P):
            q = 1.13 * p
            txt.set_position((q[0], q[1]))
            txt.set_3d_properties(q[2], None)
        self.positions = P
        return self


def draw_key_sequence(ax, R_keys, marker=(1.0, 0.0, 0.0), **kwargs):
    """Draw a sequence of key orientations ``(K, 3, 3)`` as numbered points on the sphere.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        Axes to draw into.
    R_keys : array_like, shape (K, 3, 3)
        Key orientations (rotation matrices).
    marker : array_like, shape (3,), default: (1, 0, 0)
        The point fixed on the object; key ``k`` is drawn at ``R_keys[k] @ marker``.
    **kwargs
        Passed to :class:`KeySequenceArtist` (``color``, ``size``, ``labels``).

    Returns
    -------
    KeySequenceArtist
        The keys; ``update(R_keys)`` moves them.
    """
    return KeySequenceArtist(ax, R_keys, marker, **kwargs)


def pose_grid(paths: Mapping[str, np.ndarray], mesh, column_titles: Optional[Sequence[str]] = None,
              size=None, lim=1.05, view=(22, 35), frame_marker=None, row_colors=None, world_axes=True):
    """Small multiples: one row per method, one column per sample of the path.

    Parameters
    ----------
    paths : mapping name -> array_like, shape (C, 3, 3)
        Rotation matrices at the same C sample times for every row.
    mesh : tuple (faces, colors)
        E.g. :func:`kinlab.plotting.airplane_mesh`.
    column_titles : sequence of C str, optional
        Titles of the top row (e.g. ``"t = 0.25"``).
    size : tuple of float, optional
        Figure ``(width, height)`` in inches; default ``(2.2 C, 2.3 rows + 0.3)``.
    lim : float, default: 1.05
        Half-width of every panel's cube (see :func:`kinlab.plotting.setup_3d`).
    view : tuple of float, default: (22, 35)
        Camera ``(elev, azim)`` in degrees of every panel.
    frame_marker : array_like, shape (3,), optional
        Also draw the point ``R @ frame_marker`` in each panel (in the row's colour).
    row_colors : mapping name -> colour, optional
        Colour of each row's label and marker.
    world_axes : bool, default: True
        Draw the world x, y, z axes faintly in every panel (they label the panels).

    Returns
    -------
    fig : matplotlib.figure.Figure
        The figure (made with :func:`kinlab.plotting.subplots`).
    axes : ndarray of mpl_toolkits.mplot3d.axes3d.Axes3D, shape (rows, C)
        The panels, one row per entry of ``paths``.
    artists : ndarray of MeshArtist, shape (rows, C)
        The posed mesh of each panel (:class:`~kinlab.plotting.spatial.MeshArtist`).
    """
    names = list(paths)
    C = len(next(iter(paths.values())))
    size = size or (2.2 * C, 2.3 * len(names) + 0.3)
    fig, axes = subplots(len(names), C, size=size, subplot_kw={"projection": "3d"}, squeeze=False)
    arts = np.empty(axes.shape, dtype=object)
    for r, name in enumerate(names):
        Rs = np.asarray(paths[name], float)
        for c in range(C):
            ax = axes[r, c]
            setup_3d(ax, lim=lim, view=view, labels=("", "", ""))
            ax.grid(False)
            if world_axes:
                fr = draw_frame(ax, np.eye(3), length=0.95 * lim, lw=1.0, alpha=0.45)
                for txt in fr.texts:
                    txt.set_fontsize(10)
            arts[r, c] = draw_mesh(ax, mesh, Rs[c])
            if frame_marker is not None:
                p = Rs[c] @ np.asarray(frame_marker, float)
                ax.plot([p[0]], [p[1]], [p[2]], "o", color=(row_colors or {}).get(name, "k"), ms=6)
            if r == 0 and column_titles is not None:
                ax.set_title(column_titles[c], fontsize=12)
        axes[r, 0].text2D(-0.08, 0.5, name, transform=axes[r, 0].transAxes, rotation=90,
                          ha="center", va="center", fontsize=13,
                          color=(row_colors or {}).get(name, "k"))
    return fig, axes, arts


class PoseAnimation:
    """An animation of an object posed along one or more paths, rendered as an animated PNG.

    One 3-D panel per path, side by side; each shows the marker's sphere, the world axes
    (faint, labelled inside the panel, so no label is clipped), the keys (optional), the
    object and the marker's trail so far. The static parts are drawn once and every frame
    only redraws what moves (:class:`~kinlab.plotting.blit.BlitRecorder`), so a few dozen
    frames render in about a second. Displaying the object in a notebook shows the
    animation (an APNG: it plays in JupyterLab, in exported HTML and on GitHub, with no
    JavaScript); :meth:`png` returns its bytes and :meth:`frame` one frame as a PIL image.

    Parameters
    ----------
    paths : mapping name -> array_like, shape (F, 3, 3)
        Rotation matrices along each path, the same number of frames F for every path.
    mesh : tuple (faces, colors)
        E.g. :func:`kinlab.plotting.airplane_mesh`.
    marker : array_like, shape (3,), default: (1, 0, 0)
        The point on the object whose trail is drawn.
    t : array_like, shape (F,), optional
        Parameter values, shown above the panels ("t = 0.50", in the titles' font).
    size : (w, h) inches, optional
        Default about 3.2 in per panel.
    dpi : float, optional
        Resolution the frames are drawn at (default
        :data:`~kinlab.plotting.ANIMATION_DPI`, the figures' resolution).
    interval : float, default: 100
        Milliseconds per frame.
    lim : float, default: 1.05
        Half-width of every panel's cube (see :func:`kinlab.plotting.setup_3d`).
    view : tuple of float, default: (22, 35)
        Camera ``(elev, azim)`` in degrees of every panel.
    key_R : array_like, shape (K, 3, 3), optional
        Keys, drawn as numbered points in every panel.
    titles : mapping name -> str, optional
        Panel titles (default the names).
    colors : mapping name -> colour, optional
        Trail colours (default ``METHOD_COLORS``, blue for other names).
    zoom : float, default: 1.0
        Zoom of the 3-D boxes (times 1.15); below 1 leaves more room around them.

    Attributes
    ----------
    figure : matplotlib.figure.Figure
        The figure the frames are drawn on (outside pyplot).
    names : list of str
        The panels' names, in the order of ``paths``.
    n_frames : int
        Number of frames F.

    Raises
    ------
    ValueError
        If the paths do not all have the same number of frames.
    """

    def __init__(self, paths: Mapping[str, np.ndarray], mesh, marker=(1.0, 0.0, 0.0), t=None, size=None,
                 dpi=None, interval=100, lim=1.05, view=(22, 35), key_R=None, titles=None, colors=None,
                 zoom=1.0):
        use_style()
        self.names = list(paths)
        self.paths = {k: np.asarray(v, float) for k, v in paths.items()}
        self.n_frames = len(next(iter(self.paths.values())))
        if any(len(v) != self.n_frames for v in self.paths.values()):
            raise ValueError("every path needs the same number of frames")
        self.t = None if t is None else np.asarray(t, float)
        self.interval = float(interval)
        self.marker = np.asarray(marker, float)
        n = len(self.names)
        size = size or (3.2 * n + 0.2, 3.7 if self.t is not None else 3.4)
        fig = Figure(figsize=size, dpi=dpi or ANIMATION_DPI, layout="none")
        FigureCanvasAgg(fig)
        top = 1.0 - (0.75 if self.t is not None else 0.42) / size[1]
        fig.subplots_adjust(left=0.01, right=0.99, bottom=0.01, top=top, wspace=0.02)
        self.figure = fig
        self._panels = []
        title_size = 14
        for k, name in enumerate(self.names):
            ax = fig.add_subplot(1, n, k + 1, projection="3d")
            setup_3d(ax, lim=lim, view=view, labels=("", "", ""))
            ax.set_title((titles or {}).get(name, name), fontsize=title_size, pad=0)
            ax.set_box_aspect((1, 1, 1), zoom=zoom * 1.15)
            ax.grid(False)
            fr = draw_frame(ax, np.eye(3), length=0.95 * lim, lw=1.0, alpha=0.45)
            for txt in fr.texts:
                txt.set_fontsize(12)
            color = (colors or {}).get(name, METHOD_COLORS.get(name, COLORS["blue"]))
            draw_sphere(ax, radius=float(np.linalg.norm(self.marker)), n=8, alpha=0.12)
            if key_R is not None:
                draw_key_sequence(ax, key_R, self.marker, size=12, color=COLORS["grey"])  # not black: squad is
            trail = np.einsum("fij,j->fi", self.paths[name], self.marker)
            (line,) = ax.plot([], [], [], color=color, lw=2.6)
            (head,) = ax.plot([], [], [], "o", color=color, ms=8, mec="k")
            mesh_art = draw_mesh(ax, mesh, self.paths[name][0])
            self._panels.append((ax, name, trail, line, head, mesh_art))
        # the frame counter in the titles' font, centred above them
        self._label = (fig.text(0.5, 1.0 - 0.06 / size[1], "", ha="center", va="top", fontsize=title_size)
                       if self.t is not None else None)
        self._recorder = BlitRecorder(fig, self._dynamic())

    def _dynamic(self):
        out = []
        for _ax, _, _, line, head, mesh_art in self._panels:
            out += [mesh_art.coll, line, head]
        if self._label is not None:
            out.append(self._label)
        return out

    def _set_frame(self, f):
        for _ax, name, trail, line, head, mesh_art in self._panels:
            line.set_data_3d(*trail[: f + 1].T)
            head.set_data_3d(*trail[f: f + 1].T)
            mesh_art.update(self.paths[name][f])
        if self._label is not None:
            self._label.set_text(f"t = {self.t[f]:.2f}")

    def frame(self, f):
        """Frame ``f`` as a PIL RGB image.

        Parameters
        ----------
        f : int
            Frame index, ``0 <= f < n_frames``.

        Returns
        -------
        PIL.Image.Image
            The rendered frame (RGB).
        """
        self._set_frame(f)
        return self._recorder.frame()

    def png(self, colors=256) -> bytes:
        """The whole animation as an animated PNG (loops forever), frames sharing one palette.

        Parameters
        ----------
        colors : int, default: 256
            Size of the shared palette (see :func:`kinlab.plotting.blit.apng_bytes`).

        Returns
        -------
        bytes
            The APNG file, ``interval`` milliseconds per frame.
        """
        return apng_bytes([self.frame(f) for f in range(self.n_frames)], self.interval, colors=colors)

    def _repr_png_(self):
        return self.png()

    def __repr__(self):
        return f"PoseAnimation({len(self.names)} panels: {', '.join(self.names)}; {self.n_frames} frames)"


def pose_animation(paths: Mapping[str, np.ndarray], mesh, marker=(1.0, 0.0, 0.0), t=None, **kwargs):
    """An object posed along paths, side by side, as a :class:`PoseAnimation` (animated PNG).

    Show it by leaving it at the end of a cell (or ``IPython.display.Image(anim.png())``).

    Parameters
    ----------
    paths : mapping name -> array_like, shape (F, 3, 3)
        Rotation matrices along each path, the same number of frames for every path.
    mesh : tuple (faces, colors)
        E.g. :func:`kinlab.plotting.airplane_mesh`.
    marker : array_like, shape (3,), default: (1, 0, 0)
        The point on the object whose trail is drawn.
    t : array_like, shape (F,), optional
        Parameter values, shown above the panels.
    **kwargs
        Passed to :class:`PoseAnimation` (``size``, ``dpi``, ``interval``, ``lim``, ``view``,
        ``key_R``, ``titles``, ``colors``, ``zoom``).

    Returns
    -------
    PoseAnimation
        The animation (rendered lazily, when shown or by :meth:`PoseAnimation.png`).
    """
    return PoseAnimation(paths, mesh, marker, t, **kwargs)


# --------------------------------------------------------------------------------------
# Profiles along t (angular speed, heights)
# --------------------------------------------------------------------------------------

class ProfileArtist:
    """Lines of several quantities along t; ``update(t, curves)`` moves them.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2-D axes to draw into.
    t : array_like, shape (N,)
        The abscissa shared by every curve.
    curves : mapping name -> array_like, shape (N,)
        One line per entry, labelled with its name.
    colors : mapping name -> colour, optional
        Line colours; default ``METHOD_COLORS`` for method names, else matplotlib's cycle.
    styles : mapping name -> str, optional
        Line styles (default solid).
    keys : float or sequence of float, optional
        Values of t (key times) marked by dotted grey vertical lines.

    Attributes
    ----------
    lines : dict
        ``name -> matplotlib.lines.Line2D``.
    key_lines : list of matplotlib.lines.Line2D
        The vertical lines at the keys.
    """

    def __init__(self, ax, t, curves: Mapping[str, np.ndarray], colors=None, styles=None, keys=None):
        self.ax = ax
        self.lines = {}
        colors = colors or {}
        styles = styles or {}
        for name, y in curves.items():
            c = colors.get(name, METHOD_COLORS.get(name, None))
            (self.lines[name],) = ax.plot(t, y, color=c, ls=styles.get(name, "-"), label=name)
        self.key_lines = []
        if keys is not None:
            for k in np.atleast_1d(keys):
                self.key_lines.append(ax.axvline(k, color=COLORS["grey"], lw=1, ls=":", zorder=0))

    def update(self, t, curves: Mapping[str, np.ndarray]):
        """Replace the data of some or all lines (the key lines stay).

        Parameters
        ----------
        t : array_like, shape (N,)
            New abscissa.
        curves : mapping name -> array_like, shape (N,)
            New values, for names given at construction.

        Returns
        -------
        ProfileArtist
            ``self``, for chaining.
        """
        for name, y in curves.items():
            self.lines[name].set_data(t, y)
        return self


def plot_profiles(ax, t, curves: Mapping[str, np.ndarray], xlabel="t", ylabel="", title=None, keys=None,
                  colors=None, styles=None, legend=True, ylim=None):
    """Plot several curves against ``t`` (one per method), with dotted lines at the key times.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2-D axes to draw into.
    t : array_like, shape (N,)
        The abscissa shared by every curve.
    curves : mapping name -> array_like, shape (N,)
        One line per entry, labelled with its name.
    xlabel : str, default: "t"
        Label of the x axis.
    ylabel : str, default: ""
        Label of the y axis.
    title : str, optional
        Axes title.
    keys : float or sequence of float, optional
        Key times, marked by dotted vertical lines.
    colors : mapping name -> colour, optional
        Line colours (default ``METHOD_COLORS`` for method names).
    styles : mapping name -> str, optional
        Line styles (default solid).
    legend : bool, default: True
        Add a legend (``ax.legend()``).
    ylim : tuple of float, optional
        ``(bottom, top)`` of the y axis.

    Returns
    -------
    ProfileArtist
        The lines; ``update(t, curves)`` moves them.
    """
    art = ProfileArtist(ax, t, curves, colors, styles, keys)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    if ylim is not None:
        ax.set_ylim(*ylim)
    if legend:
        ax.legend()
    return art


def plot_angular_speed(ax, t, speeds: Mapping[str, np.ndarray], keys=None, degrees=True, title=None,
                       per="unit t", **kwargs):
    """Angular speed (rad per unit t, shown in degrees by default) against ``t`` for each method.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2-D axes to draw into.
    t : array_like, shape (N,)
        The abscissa shared by every curve.
    speeds : mapping name -> array_like, shape (N,)
        Angular speed of each method [rad per unit of ``per``].
    keys : float or sequence of float, optional
        Key times, marked by dotted vertical lines.
    degrees : bool, default: True
        Plot in degrees (the speeds are converted from radians).
    title : str, optional
        Axes title (default ``"angular speed along the path"``).
    per : str, default: "unit t"
        Unit of the denominator in the y label (``"angular speed [deg per unit t]"``).
    **kwargs
        Passed to :func:`plot_profiles` (``xlabel``, ``colors``, ``styles``, ``legend``, ``ylim``).

    Returns
    -------
    ProfileArtist
        The lines (of the converted speeds); ``update(t, curves)`` moves them.
    """
    curves = {k: (np.rad2deg(v) if degrees else np.asarray(v)) for k, v in speeds.items()}
    unit = "deg" if degrees else "rad"
    return plot_profiles(ax, t, curves, ylabel=f"angular speed [{unit} per {per}]",
                         title=title or "angular speed along the path", keys=keys, **kwargs)


# --------------------------------------------------------------------------------------
# Keyframed planar chains, floor and wall
# --------------------------------------------------------------------------------------

def draw_chain_strobe(ax, frames, every=10, color=COLORS["blue"], keys: Optional[Dict[int, str]] = None,
                      trail=True, label=None, trail_label=None, alpha_range=(0.18, 0.6), label_point=-1):
    """A stroboscopic picture of a moving chain: ghost poses, the end point's trail, keys bold.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2-D axes to draw into.
    frames : array_like, shape (F, n + 1, 2)
        The chain's points at every frame.
    every : int, default: 10
        Draw one ghost pose every ``every`` frames (frames ``0, every, 2 every, ...``;
        those that are keys are drawn as keys instead).
    color : colour, default: blue
        Colour of the ghost poses and of the trail (the keys are black).
    keys : mapping frame index -> label, optional
        Frames drawn bold (the key poses), each annotated with its label.
    trail : bool, default: True
        Draw the end point's path over all frames (dashed).
    label : str, optional
        Legend label of the key poses (given to the first key only).
    trail_label : str, optional
        Legend label of the trail.
    alpha_range : tuple of float, default: (0.18, 0.6)
        Opacity of the first and of the last ghost pose (linear in between).
    label_point : int, default: -1
        Which point of a key pose its label is written next to (default the end point).

    Returns
    -------
    list of ChainArtist
        The ghost poses, then the key poses (:class:`~kinlab.plotting.chains.ChainArtist`).
    """
    frames = np.asarray(frames, float)
    F = len(frames)
    arts = []
    idx = list(range(0, F, every))
    a0, a1 = alpha_range
    for n, f in enumerate(idx):
        if keys and f in keys:
            continue
        arts.append(ChainArtist(ax, frames[f], color=color, lw=2.0,
                                alpha=a0 + (a1 - a0) * n / max(len(idx) - 1, 1), zorder=2))
    if trail:
        ax.plot(frames[:, -1, 0], frames[:, -1, 1], color=color, lw=2.2, ls="--", label=trail_label, zorder=4)
    for n, (f, lab) in enumerate((keys or {}).items()):
        arts.append(ChainArtist(ax, frames[f], color="k", lw=3.5, zorder=5,
                                label=label if (label and n == 0) else None))
        ax.annotate(lab, frames[f, label_point], xytext=(6, 6), textcoords="offset points", fontsize=12)
    return arts


def draw_floor(ax, y=0.0, xlim=(-1.0, 1.0), depth=0.15, label="floor"):
    """A hatched floor below ``y`` (everything under it is inside the floor).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2-D axes to draw into.
    y : float, default: 0.0
        Height of the floor's surface (a horizontal line is drawn there).
    xlim : tuple of float, default: (-1.0, 1.0)
        ``(left, right)`` extent of the hatched band.
    depth : float, default: 0.15
        Thickness of the hatched band below ``y``.
    label : str, default: "floor"
        Legend label of the band.

    Returns
    -------
    matplotlib.patches.Rectangle
        The hatched band.
    """
    r = Rectangle((xlim[0], y - depth), xlim[1] - xlim[0], depth, facecolor="#e8e0d0", edgecolor="#8a7a5a",
                  hatch="//", lw=1.2, zorder=0, label=label)
    ax.add_patch(r)
    ax.axhline(y, color="#8a7a5a", lw=1.5, zorder=1)
    return r


def draw_wall(ax, x=1.0, ylim=(-1.0, 1.0), depth=0.15, label="wall"):
    """A hatched wall beyond ``x`` (everything at larger x is inside the wall).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2-D axes to draw into.
    x : float, default: 1.0
        Position of the wall's surface (a vertical line is drawn there).
    ylim : tuple of float, default: (-1.0, 1.0)
        ``(bottom, top)`` extent of the hatched band.
    depth : float, default: 0.15
        Thickness of the hatched band beyond ``x``.
    label : str, default: "wall"
        Legend label of the band.

    Returns
    -------
    matplotlib.patches.Rectangle
        The hatched band.
    """
    r = Rectangle((x, ylim[0]), depth, ylim[1] - ylim[0], facecolor="#e4e4ec", edgecolor="#6a6a8a",
                  hatch="\\\\", lw=1.2, zorder=0, label=label)
    ax.add_patch(r)
    ax.axvline(x, color="#6a6a8a", lw=1.5, zorder=1)
    return r


def _legend_below(fig, axes, ncols=4, fontsize=12):
    """One legend under the figure for the labelled artists of ``axes`` (no duplicates)."""
    seen, handles = {}, []
    for ax in axes:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            if lab not in seen:
                seen[lab] = h
                handles.append(h)
    return fig.legend(handles, list(seen), loc="outside lower center", ncols=ncols, fontsize=fontsize)


def keyed_chain_figure(points, t, curves, kind="floor", at=0.0, keys=None, limits=((-0.75, 0.75), (-0.15, 1.0)),
                       ylabel="foot height [cm]", title_left="two keys, joint angles lerped",
                       title_right="the foot between the keys", fill=None, chain_color=COLORS["blue"],
                       curve_colors=None, size=(13.0, 5.6)):
    """A keyframed planar chain against a floor or a wall and the penetration along t.

    The chain (left) is drawn by :func:`draw_chain_strobe` (about 8 ghost poses, the keys
    bold, the end point's path) against a floor or a wall; the curves (right) against
    ``t``, with dotted lines at ``t[0]`` and ``t[-1]`` and a line at 0. One legend below both
    panels, off the data (notebook 09).

    Parameters
    ----------
    points : array_like, shape (F, n + 1, 2)
        The chain's points at every frame (metres), e.g. from
        :func:`kinlab.keyframing.planar_chain_points`.
    t : array_like, shape (F,)
        The parameter (or time) of each frame, the abscissa of the right panel.
    curves : mapping label -> array_like, shape (F,)
        What to plot on the right (e.g. the foot height in cm for each variant).
    kind : {"floor", "wall"}, default: "floor"
        A floor at height ``at`` or a wall at ``x = at`` (metres); anything but
        ``"floor"`` draws a wall (and a square at the shoulder, the origin).
    at : float, default: 0.0
        Height of the floor or x of the wall [m].
    keys : mapping frame index -> label, optional
        Frames drawn bold (default the first and the last).
    limits : tuple of tuple of float, default: ((-0.75, 0.75), (-0.15, 1.0))
        ``((xmin, xmax), (ymin, ymax))`` of the chain panel [m]; the floor spans the
        first, the wall the second.
    ylabel : str, default: "foot height [cm]"
        Label of the y axis on the right.
    title_left : str, default: "two keys, joint angles lerped"
        Title of the chain panel.
    title_right : str, default: "the foot between the keys"
        Title of the curves panel.
    fill : str, optional
        The label of a curve to shade where it is beyond the constraint (below 0 for a
        floor, above 0 for a wall), labelled "inside the floor/wall".
    chain_color : colour, default: blue
        Colour of the ghost poses and of the end point's path.
    curve_colors : mapping label -> colour, optional
        Colours of the curves (and of the shading of ``fill``, vermillion by default).
    size : tuple of float, default: (13.0, 5.6)
        Figure ``(width, height)`` in inches.

    Returns
    -------
    fig : matplotlib.figure.Figure
        The figure (made with pyplot).
    axes : tuple of matplotlib.axes.Axes
        ``(ax_chain, ax_curves)``, the left and the right panel.
    """
    use_style()
    points = np.asarray(points, float)
    F = len(points)
    keys = keys or {0: "key 1", F - 1: "key 2"}
    fig, (ax_l, ax_r) = plt.subplots(1, 2, figsize=size, gridspec_kw={"width_ratios": [1.05, 1]})
    if kind == "floor":
        draw_floor(ax_l, at, limits[0])
        end = "foot"
    else:
        draw_wall(ax_l, at, limits[1])
        ax_l.plot([0], [0], "ks", ms=9, label="shoulder")
        end = "hand"
    draw_chain_strobe(ax_l, points, every=max(F // 8, 1), keys=keys, color=chain_color, label="key poses",
                      trail_label=f"{end} path", label_point=0 if kind == "floor" else -1)
    ax_l.set(xlim=limits[0], ylim=limits[1], aspect="equal", xlabel="x [m]",
             ylabel="height [m]" if kind == "floor" else "y [m]", title=title_left)
    colors = curve_colors or {}
    plot_profiles(ax_r, t, curves, ylabel=ylabel, keys=[t[0], t[-1]], colors=colors, title=title_right, legend=False)
    ax_r.axhline(0, color="#8a7a5a" if kind == "floor" else "#6a6a8a", lw=1.5)
    if fill is not None:
        y = np.asarray(curves[fill], float)
        beyond = y < 0 if kind == "floor" else y > 0
        ax_r.fill_between(t, y, 0, where=beyond, color=colors.get(fill, COLORS["vermillion"]), alpha=0.2,
                          label=f"inside the {kind}")
    _legend_below(fig, (ax_l, ax_r), ncols=4)
    return fig, (ax_l, ax_r)
