"""The slerp explorer (notebook 08): two keys, a t slider, lerp / nlerp / slerp side by side.

Each key is a rotation given by an angle and an axis (azimuth and elevation, degrees),
turned into the handout's ``Rot = [cos(angle/2), sin(angle/2) n]`` *as written*: angles
beyond ±180° give the quaternion with ``s < 0``, the "other" one of the pair ``q, -q``.
The left panel shows where a marker on the object (its nose, ``+x``) goes on the sphere
under each method, with dots at evenly spaced ``t``; the right panels show the angular
speed along ``t`` and the length ``|q(t)|`` (lerp leaves the unit sphere). The toggle
"no shortest-path flip" skips the flip of ``q2`` when ``q1 . q2 < 0``: the paths then go
the long way round.
"""

from __future__ import annotations

import ipywidgets as w
import numpy as np

from .. import interpolation as _I
from .. import quaternions as _Q
from .. import rotations as _R
from ..plotting.keyframes import InterpolationPathsArtist, lerp_marker_points, view_of_path
from ..plotting.spatial import setup_3d
from ..plotting.style import COLORS, METHOD_COLORS, widget_figure
from .base import BlittedExplorer, angle_slider, float_slider

__all__ = ["SlerpExplorer", "key_quaternion"]


def key_quaternion(angle_deg, azimuth_deg, elevation_deg):
    """The key ``[cos(a/2), sin(a/2) n]`` for an angle and an axis direction, all in degrees.

    ``n = (cos(el) cos(az), cos(el) sin(az), sin(el))``. The sign is the formula's (no
    canonical ``s >= 0``), so ``angle`` and ``angle - 360`` give ``q`` and ``-q``.

    Parameters
    ----------
    angle_deg : float
        Rotation angle, degrees.
    azimuth_deg : float
        Azimuth of the axis in the x-y plane from +x, degrees.
    elevation_deg : float
        Elevation of the axis above the x-y plane, degrees.

    Returns
    -------
    ndarray, shape (4,)
        Unit quaternion ``[s, x, y, z]``.
    """
    az, el = np.deg2rad(azimuth_deg), np.deg2rad(elevation_deg)
    n = np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
    return _R.quaternion_from_axis_angle(n, np.deg2rad(angle_deg))


class SlerpExplorer(BlittedExplorer):
    """Interpolating between two key orientations with lerp, nlerp and slerp.

    Controls (names for :meth:`set`): ``angle1, azimuth1, elevation1`` and ``angle2,
    azimuth2, elevation2`` (degrees) for the keys, ``t`` in [0, 1], and ``no_flip``
    (skip the shortest-path flip).

    After each update, ``state`` holds the numbers shown in the read-out: the keys, their
    dot product, whether ``q2`` was flipped, the rotation angle slerp travels, and at the
    current ``t`` the angle turned from key 1 by nlerp and slerp and ``|lerp(t)|``.

    Parameters
    ----------
    angle1, azimuth1, elevation1 : float
        Key 1: angle, axis azimuth and axis elevation, degrees (see :func:`key_quaternion`).
    angle2, azimuth2, elevation2 : float
        Key 2, the same way.
    t : float, default 0.5
        Initial interpolation parameter in ``[0, 1]``.
    no_flip : bool, default False
        Initially skip the shortest-path flip.
    samples : int, default 61
        Number of evenly spaced ``t`` at which the paths and curves are sampled.
    size : (w, h) inches
        Figure size.
    dpi : int, default 90
        Figure resolution, dots per inch.
    """

    def __init__(self, angle1=30.0, azimuth1=0.0, elevation1=60.0, angle2=150.0, azimuth2=30.0,
                 elevation2=40.0, t=0.5, no_flip=False, samples=61, size=(10.5, 5.2), dpi=90):
        self.samples = np.linspace(0.0, 1.0, samples)
        fig = widget_figure(size=size, dpi=dpi)
        gs = fig.add_gridspec(2, 2, width_ratios=[1.25, 1.0], height_ratios=[1.6, 1.0])
        ax3 = fig.add_subplot(gs[:, 0], projection="3d")
        q1 = key_quaternion(angle1, azimuth1, elevation1)
        q2 = key_quaternion(angle2, azimuth2, elevation2)
        # the camera faces the first path (the same view as plotting.slerp_paths_figure)
        first = _I.slerp(q1, q2, np.linspace(0, 1, 25), shortest=not no_flip)
        setup_3d(ax3, lim=1.1, title="marker (the nose, +x) on the sphere",
                 view=view_of_path(_Q.rotate(first, np.array([1.0, 0.0, 0.0]), normalize=True)))
        self.paths = InterpolationPathsArtist(ax3, q1, q2, t, not no_flip, marker=(1.0, 0.0, 0.0),
                                              samples=samples, ticks=9, wire=8)
        axs = fig.add_subplot(gs[0, 1])
        axn = fig.add_subplot(gs[1, 1], sharex=axs)
        self.speed_lines = {}
        for m, ls in (("nlerp", "-"), ("slerp", "--")):
            (self.speed_lines[m],) = axs.plot(self.samples, np.ones_like(self.samples),
                                              color=METHOD_COLORS[m], ls=ls, label=m)
        axs.set_ylim(0.0, 2.2)
        axs.set_ylabel("speed / slerp's")
        axs.set_title("angular speed along t (lerp: as nlerp)")
        axs.legend(loc="lower center", fontsize=10, ncols=2)
        (self.norm_line,) = axn.plot(self.samples, np.ones_like(self.samples), color=METHOD_COLORS["lerp"],
                                     ls="--", label="lerp")
        axn.axhline(1.0, color=METHOD_COLORS["slerp"], lw=1.5, label="nlerp, slerp")
        axn.set_ylim(-0.05, 1.15)
        axn.set_xlim(0, 1)
        axn.set_xlabel("t")
        axn.set_ylabel("|q(t)|")
        axn.legend(loc="lower left", fontsize=10, ncols=2)
        self.t_lines = [axs.axvline(t, color=COLORS["black"], lw=1), axn.axvline(t, color=COLORS["black"], lw=1)]
        self.ax_speed, self.ax_norm, self.ax_sphere = axs, axn, ax3
        controls = {
            "angle1": angle_slider("key 1 angle (°)", angle1, -360, 360),
            "angle2": angle_slider("key 2 angle (°)", angle2, -360, 360),
            "azimuth1": angle_slider("key 1 axis azimuth (°)", azimuth1),
            "azimuth2": angle_slider("key 2 axis azimuth (°)", azimuth2),
            "elevation1": angle_slider("key 1 axis elevation (°)", elevation1, -90, 90),
            "elevation2": angle_slider("key 2 axis elevation (°)", elevation2, -90, 90),
            "t": float_slider("t", t, 0.0, 1.0, 0.01),
            "no_flip": w.Checkbox(value=no_flip, description="no shortest-path flip"),
        }
        self.state = {}
        self.init_blit(self._dynamic_artists())
        super().__init__(fig, controls)

    # -- fast redraw: the sphere, axes and legends are drawn once ----------------------
    png_compress_level = 1

    def _dynamic_artists(self):
        p = self.paths
        return [*p.lines.values(), *p.tick_pts.values(), *p.heads.values(), p.key_pts, *p.key_text,
                *self.speed_lines.values(), self.norm_line, *self.t_lines]

    def update(self, angle1, azimuth1, elevation1, angle2, azimuth2, elevation2, t, no_flip):
        """Redraw the paths, the curves and the read-out for new keys and ``t``; set :attr:`state`.

        Parameters
        ----------
        angle1, azimuth1, elevation1 : float
            Key 1, degrees.
        angle2, azimuth2, elevation2 : float
            Key 2, degrees.
        t : float
            Interpolation parameter in ``[0, 1]``.
        no_flip : bool
            Skip the shortest-path flip.
        """
        q1 = key_quaternion(angle1, azimuth1, elevation1)
        q2 = key_quaternion(angle2, azimuth2, elevation2)
        shortest = not no_flip
        self.paths.update(q1, q2, t, shortest)
        ts = self.samples
        qs_path = _I.slerp(q1, q2, ts, shortest=shortest)
        w_slerp = _I.angular_speed(qs_path, ts)
        ref = float(np.median(w_slerp))  # slerp's constant speed (the travelled angle)
        try:
            w_nlerp = _I.angular_speed(_I.nlerp(q1, q2, ts, shortest=shortest), ts)
        except ValueError:  # opposite keys without the flip: the chord passes through 0
            w_nlerp = np.full_like(ts, np.nan)
        scale = 1.0 / ref if ref > 1e-9 else np.nan  # equal keys: nothing moves, no ratio
        self.speed_lines["slerp"].set_ydata(w_slerp * scale)
        self.speed_lines["nlerp"].set_ydata(w_nlerp * scale)
        norms = lerp_marker_points(q1, q2, ts, (1.0, 0.0, 0.0), shortest)[1]
        self.norm_line.set_ydata(norms)
        for ln in self.t_lines:
            ln.set_xdata([t, t])
        qs = _I.slerp(q1, q2, t, shortest=shortest)
        try:
            qn_t = _I.nlerp(q1, q2, t, shortest=shortest)
            nl = float(_Q.angle_between(q1, qn_t))
        except ValueError:
            nl = float("nan")
        lerp_norm = float(lerp_marker_points(q1, q2, t, (1.0, 0.0, 0.0), shortest)[1])
        self.state = dict(q1=q1, q2=q2, dot=self.paths.dot, flipped=self.paths.flipped,
                          travel=self.paths.travel, slerp_angle=float(_Q.angle_between(q1, qs)),
                          nlerp_angle=nl, lerp_norm=lerp_norm, t=float(t), shortest=shortest)
        def _f(q):   # a quaternion as text, three decimals with signs
            return "[" + ", ".join(f"{v:+.3f}" for v in q) + "]"
        if self.paths.dot < 0 and shortest:
            way = "q1·q2 < 0: q2 is flipped to −q2 (the short way)"
        elif self.paths.dot < 0:
            way = "q1·q2 < 0 and no flip: <b>the long way round</b>"
        else:
            way = "q1·q2 ≥ 0: no flip needed"
        self.readout_text = (
            f"q1 = {_f(q1)} &nbsp; q2 = {_f(q2)} &nbsp; q1·q2 = {self.paths.dot:+.3f}<br>"
            f"{way}; slerp turns {np.rad2deg(self.paths.travel):.1f}° in all, at a constant"
            f" {np.rad2deg(ref):.1f}° per unit t<br>"
            f"at t = {t:.2f}: turned from key 1 by slerp {np.rad2deg(self.state['slerp_angle']):.1f}°, "
            f"by nlerp {np.rad2deg(nl):.1f}° &nbsp; |lerp(t)| = {lerp_norm:.3f}")
