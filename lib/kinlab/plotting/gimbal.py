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

import numpy as np

from ..rotations import elementary_rotation, matrix_from_euler, parse_euler_sequence
from .spatial import airplane_mesh, draw_mesh
from .style import COLORS

__all__ = [
    "RING_COLORS",
    "LOCK_COLOR",
    "gimbal_factors",
    "gimbal_ring_poses",
    "gimbal_lock_distance",
    "gimbal_geometry",
    "GimbalArtist",
    "draw_gimbal",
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
    """
    _, _, proper = parse_euler_sequence(seq)
    b = np.asarray(middle, dtype=float)
    x = np.abs(np.sin(b)) if proper else np.abs(np.cos(b))
    return np.arcsin(np.clip(x, 0.0, 1.0))


def _third_axis(i, j):
    return 3 - i - j


def gimbal_geometry(angles, seq, radii=(1.0, 0.82, 0.64), n=97):
    """Points of the rings and their pivot axles for one set of angles.

    Returns
    -------
    dict
        ``rings``: ``(3, n, 3)`` closed circles (outer, middle, inner);
        ``axles``: ``(3, 2, 3)`` segments of each ring's pivot axis, from the ring
        outside it (the outer ring's axle reaches a fixed stand at ``1.25 r_outer``);
        ``axes``: ``(3, 3)`` the three pivot directions in world coordinates;
        ``poses``: ``(3, 3, 3)``; ``matrix``: the object's rotation ``M``.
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
    angles : (3,) radians
    seq : str
        Any of the 24 conventions.
    radii : 3 floats
        Outer, middle and inner ring.
    mesh : (faces, colors), optional
        The object (default :func:`kinlab.plotting.airplane_mesh` sized to the inner ring).
    warn : float
        Distance (rad) from the lock within which the lock is highlighted.
    n : int
        Points per ring.
    ring_width : float
        Line width of the rings.

    Attributes
    ----------
    rings, axles : lists of 3 Line3D (outer, middle, inner)
    labels : list of 3 Text3D, the angle driving each ring at the tip of its axle
    status : Text (2-D, top of the axes): distance from the lock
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
        """Pose the rings and the object for ``angles`` (radians) in ``seq`` (default: unchanged)."""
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
            self.status.set_text(f"GIMBAL LOCK: inner and outer axes {d:.1f}° apart")
            self.status.set_color(LOCK_COLOR)
        else:
            self.status.set_text(f"middle angle {d:.1f}° from gimbal lock")
            self.status.set_color(COLORS["black"])
        return self


def draw_gimbal(ax, angles=(0.0, 0.0, 0.0), seq="XYZ", lim=1.15, title=None, **kwargs):
    """Set up ``ax`` (equal, axis-free 3-D view) and draw a :class:`GimbalArtist` on it."""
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
