r"""The bundled sample clips, synthesised: a CMU-like skeleton, a walk and a jog.

Run ``python -m kinlab.mocap.synth`` to rewrite ``kinlab/data/sample.asf``,
``sample_walk.amc`` and ``sample_jog.amc``; ``tests/test_mocap_samples.py`` regenerates
them in memory and compares them byte for byte with the committed files.

.. rubric:: The skeleton

CMU's 31 bone names, tree, dof sets and axis conventions (in every bone's local frame
the y axis points back along the bone, the x axis is the main hinge axis: the left-right
axis for legs and spine), with numbers computed here from body proportions: segment
lengths as fractions of the stature (after Drillis & Contini and Winter's
*Biomechanics and Motor Control of Human Movement*), a slight S-curve of the spine, legs
spread a little and the arms out sideways (a T-pose, as in CMU's calibration pose).
Lengths are raw units of ``1 / 0.45`` inch, so :data:`~kinlab.mocap.CMU_METRES_PER_UNIT`
converts them to metres exactly as for CMU data. The right side is the mirror image of
the left (the mirror ``x -> -x`` maps the left frame ``C`` to ``M C M``).

.. rubric:: The motion

Procedural, the way games animate walkers: the feet are planned first and the legs reach
them by inverse kinematics, so the stance foot never slides.

* A path: the hip centre moves at a constant speed along a heading that turns smoothly;
  the pelvis sways towards the stance foot and tilts, lists and rotates with the phase
  (0 = left heel strike; the right foot is half a cycle later).
* Footprints along the path, a step width apart. On the floor a foot rolls: over the
  heel after heel strike, flat in mid-stance, over the ball with the toes flat, then over
  the toe tip until toe-off (the sole's pitch is a monotone periodic curve of the phase).
  In the air the ankle follows a cubic Hermite curve to the next footprint, lifted for
  toe clearance.
* The hip height is as high as the supporting leg allows with its knee bent by a
  textbook stance-knee curve, so the body rises and falls over the planted foot like an
  inverted pendulum; in the jog's flight phases it follows a ballistic arc.
* Each leg reaches its ankle by two-bone IK (:func:`kinlab.ik.two_bone_ik`, the knee
  towards the toes); thigh, shank and foot rotations become the AMC's Euler angles.
* The spine counter-rotates the thorax, the head keeps looking ahead, the arms swing
  opposite to the legs with the elbows bending more as they swing forward.
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Dict, Tuple

import numpy as np

from ..ik import two_bone_ik
from ..rotations import euler_from_matrix
from ..transforms import rotation_x, rotation_y, rotation_z
from .amc import format_amc
from .asf import format_asf, parse_asf
from .fk import axis_matrix
from .skeleton import CMU_METRES_PER_UNIT, Bone, Motion, Root, Skeleton

__all__ = [
    "STATURE",
    "FPS",
    "GRAVITY",
    "Gait",
    "WALK",
    "JOG",
    "periodic_pchip",
    "make_skeleton",
    "synthesize",
    "sample_texts",
    "write_samples",
]

#: Stature of the synthetic subject in metres.
STATURE = 1.75
#: Frame rate of the sample clips (CMU's capture rate).
FPS = 120.0
#: Gravity in metres per second squared (the jog's flight phases).
GRAVITY = 9.81

_MX = np.diag([-1.0, 1.0, 1.0])  # the left-right mirror


def _units(metres):
    return np.asarray(metres, dtype=float) / CMU_METRES_PER_UNIT


# -- the skeleton ---------------------------------------------------------------------
#: Segment lengths and landmark offsets as fractions of the stature.
PROPORTIONS = {
    "hip_offset": (0.050, -0.055, 0.020),   # root (pelvis centre) -> hip joint centre (left)
    "thigh": 0.245,
    "shank": 0.246,
    "ankle_height": 0.039,                  # ankle joint above the floor, standing
    "ball_height": 0.012,                   # ball joint (metatarsal heads) above the floor
    "ball_forward": 0.071,                  # ankle -> ball, along the foot
    "heel_back": 0.038,                     # ankle -> back of the heel
    "toes": 0.040,                          # ball -> toe tip
    "toe_height": 0.008,                    # toe tip above the floor
    "spine": (0.074, 0.074, 0.074),         # lowerback, upperback, thorax
    "neck": (0.032, 0.032),                 # lowerneck, upperneck
    "head": 0.095,
    "clavicle": (0.100, 0.010, -0.004),     # neck base -> shoulder joint (left)
    "upper_arm": 0.186,
    "forearm": 0.146,                       # split 2:1 into CMU's radius and wrist bones
    "hand": 0.058,
    "fingers": 0.050,
    "thumb": 0.035,
}
#: Rest-pose angles in degrees: spine and neck segments' forward tilt (S-curve), legs
#: spread sideways, feet turned out, the elbow hinge axis tilted (``x`` of humerus/radius).
REST_ANGLES = {
    "spine_tilt": (-4.0, 4.0, 6.0, 14.0, -8.0, -4.0),
    "leg_spread": 3.0,
    "toe_out": 6.0,
    "elbow_axis_tilt": 25.0,
}
#: Joint ranges (degrees) written as ASF limits; anatomical ranges, never used to clip.
LIMITS = {
    "femur": ((-125.0, 30.0), (-45.0, 45.0), (-30.0, 45.0)),
    "tibia": ((-5.0, 150.0),),
    "foot": ((-30.0, 50.0), (-30.0, 30.0)),
    "toes": ((-70.0, 40.0),),
    "spine": ((-30.0, 30.0), (-30.0, 30.0), (-30.0, 30.0)),
    "neck": ((-40.0, 40.0), (-50.0, 50.0), (-40.0, 40.0)),
    "clavicle": ((-20.0, 20.0), (-15.0, 30.0)),
    "humerus": ((-180.0, 90.0), (-90.0, 90.0), (-120.0, 60.0)),
    "radius": ((-5.0, 150.0),),
    "wrist": ((-90.0, 90.0),),
    "hand": ((-80.0, 80.0), (-30.0, 30.0)),
    "fingers": ((-10.0, 90.0),),
    "thumb": ((-30.0, 60.0), (-30.0, 60.0)),
}
DOFS = {
    "femur": ("rx", "ry", "rz"), "tibia": ("rx",), "foot": ("rx", "rz"), "toes": ("rx",),
    "spine": ("rx", "ry", "rz"), "neck": ("rx", "ry", "rz"), "clavicle": ("ry", "rz"),
    "humerus": ("rx", "ry", "rz"), "radius": ("rx",), "wrist": ("ry",), "hand": ("rx", "rz"),
    "fingers": ("rx",), "thumb": ("rx", "rz"),
}
HIERARCHY = {
    "root": ("lhipjoint", "rhipjoint", "lowerback"),
    "lhipjoint": ("lfemur",), "lfemur": ("ltibia",), "ltibia": ("lfoot",), "lfoot": ("ltoes",),
    "rhipjoint": ("rfemur",), "rfemur": ("rtibia",), "rtibia": ("rfoot",), "rfoot": ("rtoes",),
    "lowerback": ("upperback",), "upperback": ("thorax",),
    "thorax": ("lowerneck", "lclavicle", "rclavicle"),
    "lowerneck": ("upperneck",), "upperneck": ("head",),
    "lclavicle": ("lhumerus",), "lhumerus": ("lradius",), "lradius": ("lwrist",),
    "lwrist": ("lhand", "lthumb"), "lhand": ("lfingers",),
    "rclavicle": ("rhumerus",), "rhumerus": ("rradius",), "rradius": ("rwrist",),
    "rwrist": ("rhand", "rthumb"), "rhand": ("rfingers",),
}
_KIND = {"hipjoint": None, "femur": "femur", "tibia": "tibia", "foot": "foot", "toes": "toes",
         "lowerback": "spine", "upperback": "spine", "thorax": "spine", "lowerneck": "neck",
         "upperneck": "neck", "head": "neck", "clavicle": "clavicle", "humerus": "humerus",
         "radius": "radius", "wrist": "wrist", "hand": "hand", "fingers": "fingers", "thumb": "thumb"}


def _unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def _frame(y_along, x_ref=None, z_ref=None):
    """Right-handed frame (columns x, y, z) with y = ``y_along`` and x (or z) nearest the reference."""
    y = _unit(y_along)
    if x_ref is not None:
        x = _unit(np.asarray(x_ref, float) - np.dot(x_ref, y) * y)
        z = np.cross(x, y)
    else:
        z = _unit(np.asarray(z_ref, float) - np.dot(z_ref, y) * y)
        x = np.cross(y, z)
    return np.column_stack([x, y, z])


def _rest_geometry(stature=STATURE):
    """Left-side and centre bones of the rest pose: ``{name: (vector in metres, frame C)}``.

    Vectors go from the bone's start (its parent's end) to its end, in world axes with the
    root (pelvis centre) at the origin; ``C`` is the bone's local frame.
    """
    P = {k: (np.asarray(v) * stature if isinstance(v, tuple) else v * stature) for k, v in PROPORTIONS.items()}
    A = REST_ANGLES
    s = np.deg2rad(A["leg_spread"])
    leg = np.array([np.sin(s), -np.cos(s), 0.0])
    out = {}
    I = np.eye(3)
    out["lhipjoint"] = (P["hip_offset"], I)
    knee_frame = _frame(-leg, x_ref=(1.0, 0, 0))
    out["lfemur"] = (P["thigh"] * leg, knee_frame)
    out["ltibia"] = (P["shank"] * leg, knee_frame)
    turn = rotation_y(np.deg2rad(A["toe_out"]))          # toes turned out, towards +x
    forward = turn @ np.array([0.0, 0.0, 1.0])
    foot_frame = _frame(-forward, x_ref=knee_frame[:, 0])
    drop = P["ankle_height"] - P["ball_height"]
    out["lfoot"] = (turn @ np.array([0.0, -drop, P["ball_forward"]]), foot_frame)
    out["ltoes"] = (P["toes"] * forward + np.array([0.0, P["toe_height"] - P["ball_height"], 0.0]), foot_frame)
    names = ("lowerback", "upperback", "thorax", "lowerneck", "upperneck", "head")
    lengths = tuple(P["spine"]) + tuple(P["neck"]) + (P["head"],)
    for n, L, a in zip(names, lengths, A["spine_tilt"]):
        a = np.deg2rad(a)
        out[n] = (L * np.array([0.0, np.cos(a), np.sin(a)]), I)
    out["lclavicle"] = (P["clavicle"], I)
    b = np.deg2rad(A["elbow_axis_tilt"])
    arm_frame = _frame((-1.0, 0, 0), x_ref=(0.0, -np.cos(b), np.sin(b)))
    out["lhumerus"] = (P["upper_arm"] * np.array([1.0, 0, 0]), arm_frame)
    out["lradius"] = (P["forearm"] * 2 / 3 * np.array([1.0, 0, 0]), arm_frame)
    hand_frame = _frame((-1.0, 0, 0), z_ref=(0.0, 1.0, 0))
    out["lwrist"] = (P["forearm"] / 3 * np.array([1.0, 0, 0]), hand_frame)
    out["lhand"] = (P["hand"] * np.array([1.0, 0, 0]), hand_frame)
    out["lfingers"] = (P["fingers"] * np.array([1.0, 0, 0]), hand_frame)
    thumb = _unit([1.0, 0.0, 1.0])
    out["lthumb"] = (P["thumb"] * thumb, _frame(-thumb, z_ref=(0.0, 1.0, 0)))
    return out


def _clean(x, decimals):
    return np.round(np.asarray(x, dtype=float), decimals) + 0.0  # no -0.0 in the file


def make_skeleton(stature: float = STATURE) -> Skeleton:
    """The CMU-like sample skeleton for a subject of ``stature`` metres.

    The numbers are rounded as CMU's (6 decimals for directions and axes, 5 significant
    places for lengths), so the skeleton is exactly what its ASF text says.

    Parameters
    ----------
    stature : float, optional
        The subject's height in metres (default :data:`STATURE`); every segment length
        is a fixed fraction of it.

    Returns
    -------
    Skeleton
        CMU's 31 bones, tree and dof sets (with limits, the right side mirrored from the
        left), lengths in raw units of ``1 / 0.45`` inch, angles in degrees, ``:name
        kinlab-sample``.
    """
    geo = _rest_geometry(stature)
    bones = []
    order = [n for n in _dfs("root")][1:]
    for bid, n in enumerate(order, 1):
        side = n[0] if n[0] in "lr" and n[1:] in _KIND else ""
        base = n[1:] if side else n
        kind = _KIND[base]
        v, C = geo["l" + base] if side else geo[n]
        if side == "r":
            v = _MX @ v
            C = _MX @ C @ _MX
        L = np.linalg.norm(v)
        direction = _clean(v / L, 6)
        axis = _clean(euler_from_matrix(C, "xyz", degrees=True, warn=False), 6)
        dof = DOFS[kind] if kind else ()
        limits = LIMITS[kind] if kind else ()
        if side == "r":  # mirrored ranges: ry and rz change sign
            limits = tuple((lo, hi) if d == "rx" else (-hi, -lo) for d, (lo, hi) in zip(dof, limits))
        bones.append(Bone(n, direction, float(f"{_units(L):.5g}"), axis, "XYZ", dof, limits, bid))
    doc = ("Synthetic CMU-like skeleton made by kinlab.mocap.synth from body proportions",
           f"(stature {stature:g} m); lengths in units of 1/0.45 inch, as CMU data.",
           "Not captured data.")
    return Skeleton(bones, HIERARCHY, Root(), name="kinlab-sample", version="1.10",
                    units={"mass": 1.0, "length": 0.45, "angle": "deg"}, documentation=doc)


def _dfs(n):
    yield n
    for c in HIERARCHY.get(n, ()):
        yield from _dfs(c)


# -- periodic curves ------------------------------------------------------------------
def periodic_pchip(phases, values) -> Callable[[np.ndarray], np.ndarray]:
    """A smooth periodic curve of period 1 through ``(phase, value)`` keys (monotone cubic).

    Fritsch-Carlson slopes: no overshoot between keys, flat runs stay flat. ``phases`` in
    ``[0, 1)``, increasing. Returns ``f(p)`` for any array of phases.

    Parameters
    ----------
    phases : array_like, shape (K,)
        The key phases, at least 2, strictly increasing within ``[0, 1)``.
    values : array_like, shape (K,)
        The curve's value at each key; after the last key the curve runs back to the
        first value at phase ``phases[0] + 1``.

    Returns
    -------
    callable
        ``f(p)``: takes an array_like of phases of any shape (taken modulo 1) and
        returns an ndarray of the same shape.

    Raises
    ------
    ValueError
        If the phases are not increasing within ``[0, 1)``, fewer than 2, or do not
        match ``values`` in shape.
    """
    x = np.asarray(phases, dtype=float)
    y = np.asarray(values, dtype=float)
    if x.ndim != 1 or x.shape != y.shape or len(x) < 2 or np.any(np.diff(x) <= 0) or x[0] < 0 or x[-1] >= 1:
        raise ValueError("phases must increase within [0, 1) and match values")
    xe = np.concatenate([x[-1:] - 1, x, x[:1] + 1])
    ye = np.concatenate([y[-1:], y, y[:1]])
    h = np.diff(xe)
    d = np.diff(ye) / h
    m = np.zeros_like(ye)
    w1, w2 = 2 * h[1:] + h[:-1], h[1:] + 2 * h[:-1]
    same = d[:-1] * d[1:] > 0
    harmonic = w1 / np.where(same, d[:-1], 1) + w2 / np.where(same, d[1:], 1)
    m[1:-1] = np.where(same, (w1 + w2) / np.where(same, harmonic, 1), 0.0)
    m[0], m[-1] = m[-2], m[1]

    def f(p):
        """The curve at phases ``p``.

        Parameters
        ----------
        p : array_like
            Phases, any shape; only ``p mod 1`` matters.

        Returns
        -------
        ndarray
            The values, same shape as ``p``.
        """
        p = np.mod(np.asarray(p, dtype=float), 1.0)
        i = np.clip(np.searchsorted(xe, p, side="right") - 1, 0, len(xe) - 2)
        hh = h[i]
        t = (p - xe[i]) / hh
        t2, t3 = t * t, t * t * t
        return ((2 * t3 - 3 * t2 + 1) * ye[i] + (t3 - 2 * t2 + t) * hh * m[i]
                + (-2 * t3 + 3 * t2) * ye[i + 1] + (t3 - t2) * hh * m[i + 1])

    return f


# As for kinlab.mocap.Bone: the dataclass's fields are the parameters of its generated
# __init__, which the AST-based numpydoc check cannot see (hence the PR02 ignore).
@dataclass(frozen=True)
class Gait:  # numpydoc ignore=PR02
    """The parameters of one gait (lengths in metres, angles in degrees, times in seconds).

    The gait phase ``p`` runs from 0 (left heel strike) to 1; the right foot is half a
    cycle later. ``pitch`` is the sole's angle to the floor (toes up positive) as
    ``(phase, value)`` keys; on the floor it rolls over the heel while positive, lies flat
    at 0, rolls over the ball while negative. When ``stance < 0.5`` both feet leave the
    floor between steps (a flight phase) and the hip follows a ballistic arc; otherwise it
    is as high as the stance leg allows with its knee bent by ``knee`` (keys over the
    stance), which makes it rise and fall over the planted foot like an inverted pendulum.

    Parameters
    ----------
    name : str
        The gait's name (used in the clip's header and in error messages).
    cycle : float
        Seconds per cycle (two steps).
    stance : float
        Fraction of the cycle a foot is on the floor (below 0.5: a flight phase).
    speed : float
        Speed of the hip centre along the path [m/s].
    placement : float
        Phase at which the hip passes over the planted ankle.
    knee : tuple of (phase, degrees)
        Knee flexion of the supporting leg over the stance, phases in ``[0, stance)``.
    pitch : tuple of (phase, degrees)
        The sole's pitch to the floor over the cycle (toes up positive), phases in
        ``[0, 1)``, for :func:`periodic_pchip`.
    toe_pivot : float, optional
        Pitch at which the sole starts to roll over the toe tip.
    swing_lift : float, optional
        Ankle lift in swing above the smooth toe-off to heel-strike curve [m].
    swing_shape : (float, float), optional
        Exponents ``(a, b)``: the lift is ``~ s^a (1 - s)^b`` over the swing (``s`` from
        0 to 1).
    toe_relax : float, optional
        Fraction of the swing in which the toes straighten.
    step_width : float, optional
        Distance between the feet's centre lines [m].
    sway : float, optional
        Sideways sway of the pelvis towards the stance side [m].
    pelvis_tilt : float, optional
        Mean anterior tilt of the pelvis.
    pelvis_tilt_amp : float, optional
        Amplitude of the tilt, which oscillates twice per cycle.
    obliquity : float, optional
        Pelvic list amplitude (the stance side up).
    pelvis_yaw : float, optional
        Pelvic rotation amplitude (the leading leg's side forward).
    trunk_lean : float, optional
        Forward lean of the trunk.
    thorax_counter : float, optional
        Factor by which the thorax turns against the pelvis.
    arm_swing : float, optional
        Shoulder swing amplitude, opposite to the legs.
    arm_drop : float, optional
        Angle from the T-pose down towards the sides.
    elbow : (float, float), optional
        Elbow flexion ``(mean, amplitude)`` (more when the arm is forward).
    """

    name: str
    cycle: float                    # seconds per cycle (two steps)
    stance: float                   # fraction of the cycle a foot is on the floor
    speed: float                    # along the path
    placement: float                # phase at which the hip passes over the planted ankle
    knee: Tuple[Tuple[float, float], ...]   # knee flexion of the supporting leg over the stance
    pitch: Tuple[Tuple[float, float], ...]
    toe_pivot: float = -25.0        # pitch at which the sole starts to roll over the toe tip
    swing_lift: float = 0.05        # ankle lift in swing above the smooth toe-off to heel-strike curve
    swing_shape: Tuple[float, float] = (1.3, 2.6)   # the lift ~ s^a (1 - s)^b over the swing (0-1)
    toe_relax: float = 0.4          # fraction of the swing in which the toes straighten
    step_width: float = 0.10        # between the feet's centre lines
    sway: float = 0.02              # pelvis towards the stance side
    pelvis_tilt: float = 6.0        # mean anterior tilt
    pelvis_tilt_amp: float = 1.0    # twice per cycle
    obliquity: float = 4.0          # stance side up
    pelvis_yaw: float = 4.0         # the leading leg's side forward
    trunk_lean: float = 2.0
    thorax_counter: float = 1.5     # the thorax turns against the pelvis by this factor
    arm_swing: float = 14.0         # shoulder swing amplitude, opposite to the legs
    arm_drop: float = 80.0          # arms from the T-pose down to the sides
    elbow: Tuple[float, float] = (18.0, 10.0)   # mean, amplitude (more when the arm is forward)


WALK = Gait(
    "walk", cycle=1.1, stance=0.62, speed=1.25, placement=0.24,
    knee=((0.0, 4.0), (0.12, 16.0), (0.3, 6.0), (0.42, 4.0), (0.5, 2.0), (0.61, 0.0)),
    pitch=((0.0, 15.0), (0.04, 6.0), (0.08, 0.0), (0.3, 0.0), (0.4, -6.0), (0.5, -18.0), (0.56, -30.0),
           (0.62, -45.0), (0.7, -35.0), (0.8, -12.0), (0.88, 5.0), (0.95, 14.0)),
    swing_lift=0.08, swing_shape=(1.1, 3.2),
)

JOG = Gait(
    "jog", cycle=0.72, stance=0.38, speed=2.2, placement=0.126,
    knee=((0.0, 20.0), (0.19, 42.0), (0.37, 18.0)),
    pitch=((0.0, 8.0), (0.05, 0.0), (0.14, 0.0), (0.24, -14.0), (0.32, -30.0), (0.38, -42.0), (0.5, -45.0),
           (0.7, -12.0), (0.85, 6.0), (0.93, 10.0)),
    swing_lift=0.16, swing_shape=(1.2, 2.2), toe_pivot=-20.0, step_width=0.08, sway=0.012,
    pelvis_tilt=10.0, pelvis_tilt_amp=2.0, obliquity=5.0, pelvis_yaw=6.0, trunk_lean=8.0,
    thorax_counter=1.6, arm_swing=24.0, arm_drop=72.0, elbow=(85.0, 10.0),
)


def _smoothstep(x):
    x = np.clip(x, 0.0, 1.0)
    return x * x * (3 - 2 * x)


def _min_jerk(x):
    x = np.clip(x, 0.0, 1.0)
    return x * x * x * (10 - 15 * x + 6 * x * x)


def _turn(t, t0, t1, angle):
    """A heading change of ``angle`` (degrees) between ``t0`` and ``t1``, smooth at both ends."""
    return angle * _smoothstep((t - t0) / (t1 - t0))


def _euler_dofs(L, C, dof):
    """AMC values (degrees, dof order) of a bone whose rotation relative to its parent is ``L``."""
    M = np.swapaxes(C, -1, -2) @ L @ C
    rx, ry, rz = np.moveaxis(euler_from_matrix(M, "xyz", degrees=True, warn=False), -1, 0)
    return np.stack([{"rx": rx, "ry": ry, "rz": rz}[d] for d in dof], axis=-1)


def _frames_from(hinge, along):
    """Rotation stacks with columns (hinge, -along, hinge x -along)."""
    y = -along / np.linalg.norm(along, axis=-1, keepdims=True)
    z = np.cross(hinge, y)
    return np.stack([hinge, y, z], axis=-1)


class _Path:
    """The hip centre's ground path: speed along the heading, on a padded time grid."""

    def __init__(self, gait, heading, t_end, start, fps):
        pad = 2 * gait.cycle
        self.tg = np.arange(int(np.floor(-pad * fps)), int(np.ceil((t_end + pad) * fps)) + 1) / fps
        psi = np.deg2rad(heading(self.tg))
        fwd = np.stack([np.sin(psi), np.zeros_like(psi), np.cos(psi)], axis=-1)
        xyz = np.cumsum(gait.speed * fwd, axis=0) / fps
        i0 = int(np.argmin(np.abs(self.tg)))
        self.xyz = xyz - xyz[i0] + np.array([start[0], 0.0, start[1]])
        self.heading = heading

    def at(self, t):
        t = np.asarray(t, dtype=float)
        return np.stack([np.interp(t, self.tg, self.xyz[:, i]) for i in range(3)], axis=-1)


def _foot_geometry():
    """The sole in the foot's own axes (x left, y up, z along the foot), from the ankle, flat."""
    P = {k: (np.asarray(v) * STATURE if isinstance(v, tuple) else v * STATURE) for k, v in PROPORTIONS.items()}
    ha, hb = P["ankle_height"], P["ball_height"]
    return {"ankle_height": ha,
            "heel": np.array([0.0, -ha, -P["heel_back"]]),                 # heel contact, from the ankle
            "ball": np.array([0.0, -(ha - hb), P["ball_forward"]]),        # ball joint, from the ankle
            "toe": np.array([0.0, -hb, P["toes"]])}                        # toe contact, from the ball joint


def _rx(theta, v):
    """``R_x(-theta) v`` for pitch angles ``theta (...)`` (toes up positive) and a vector ``v (3,)``."""
    c, s = np.cos(theta), np.sin(theta)
    return np.stack([np.full_like(theta, v[0]), c * v[1] + s * v[2], -s * v[1] + c * v[2]], axis=-1)


def _stance_pose(gait, geo, pitch, p):
    """Ankle (foot axes, from the flat ankle) and toe extension for a foot on the floor.

    The sole rolls over the heel (pitch > 0), lies flat, rolls over the ball joint with
    the toes flat on the floor (pitch down to ``toe_pivot``), then over the toe tip with
    the toe joint bent at its largest.
    """
    th_t = np.deg2rad(gait.toe_pivot)
    heel, ball, toe = geo["heel"], geo["ball"], geo["toe"]
    on_heel = pitch > 0
    on_toe = pitch < th_t
    a_heel = heel - _rx(pitch, heel)
    a_ball = ball - _rx(pitch, ball)
    a_toe = ball + toe - _rx(pitch - th_t, toe) - _rx(pitch, ball)
    ankle = np.where(on_heel[..., None], a_heel, np.where(on_toe[..., None], a_toe, a_ball))
    ext = np.where(on_heel, 0.0, np.where(on_toe, -th_t, -pitch))
    return ankle, ext


def _foot_track(gait, path, t, offset, side, phase0):
    """Ankle position (m), foot yaw, pitch and toe extension (rad) of one foot over times ``t``.

    ``offset`` is 0 for the left foot, 0.5 for the right; ``side`` +1 left, -1 right. On
    the floor the foot rolls over its footprint (see :func:`_stance_pose`); in the air the
    ankle follows a cubic Hermite curve from toe-off to the next heel strike, matching the
    rolling foot's velocity at both ends, lifted by a bump for toe clearance.
    """
    geo = _foot_geometry()
    T = gait.cycle
    toe_out = side * np.deg2rad(REST_ANGLES["toe_out"])
    pitch_of = periodic_pchip(*zip(*gait.pitch))
    cyc = t / T + phase0 + offset
    k = np.floor(cyc)
    p = cyc - k

    def footprint(kk):
        tm = (kk - phase0 - offset + gait.placement) * T
        psi = np.deg2rad(path.heading(tm))
        lat = np.stack([np.cos(psi), np.zeros_like(psi), -np.sin(psi)], axis=-1)
        A = path.at(tm) + side * gait.step_width / 2 * lat
        A[..., 1] = geo["ankle_height"]
        return A, psi + toe_out

    def world(A, yaw, local):
        return A + np.einsum("...ij,...j->...i", rotation_y(yaw), local)

    def rolling(A, yaw, pp):
        th = np.deg2rad(pitch_of(pp))
        local, ext = _stance_pose(gait, geo, th, pp)
        return world(A, yaw, local), th, ext

    A0, yaw0 = footprint(k)
    A1, yaw1 = footprint(k + 1)
    ankle_st, pitch, ext_st = rolling(A0, yaw0, p)
    # the swing: from toe-off on footprint k to heel strike on footprint k + 1
    sw = 1.0 - gait.stance
    s = np.clip((p - gait.stance) / sw, 0.0, 1.0)
    dp = 1e-4
    full = np.ones_like(p)
    x0, _, ext0 = rolling(A0, yaw0, full * gait.stance)
    v0 = (x0 - rolling(A0, yaw0, full * (gait.stance - dp))[0]) / dp * sw   # d/ds at toe-off
    x1, _, _ = rolling(A1, yaw1, 0.0 * full)
    v1 = (rolling(A1, yaw1, full * dp)[0] - x1) / dp * sw                   # d/ds at heel strike
    s2, s3 = s * s, s * s * s
    h00, h10, h01, h11 = 2 * s3 - 3 * s2 + 1, s3 - 2 * s2 + s, -2 * s3 + 3 * s2, s3 - s2
    ankle_sw = h00[:, None] * x0 + h10[:, None] * v0 + h01[:, None] * x1 + h11[:, None] * v1
    a, b = gait.swing_shape
    bump = s ** a * (1 - s) ** b / ((a / (a + b)) ** a * (b / (a + b)) ** b)
    ankle_sw[:, 1] += gait.swing_lift * bump
    stance = p < gait.stance
    dyaw = (yaw1 - yaw0 + np.pi) % (2 * np.pi) - np.pi
    ankle = np.where(stance[:, None], ankle_st, ankle_sw)
    yaw = np.where(stance, yaw0, yaw0 + dyaw * _min_jerk(s))
    ext = np.where(stance, ext_st, ext0 * (1 - _smoothstep(s / gait.toe_relax)))
    return ankle, yaw, pitch, ext, p


def _softmin(a, b, tau):
    """A smooth minimum, never above ``min(a, b)``."""
    m = np.minimum(a, b)
    return m - tau * np.log(np.exp(-(a - m) / tau) + np.exp(-(b - m) / tau))


def _hip_height(gait, t, feet, hips_xz_dy, lengths):
    """Height of the hip centre (m): as high as the supporting legs allow at the knee angle
    of ``gait.knee``; a ballistic arc while both feet are in the air."""
    knee_of = periodic_pchip(*zip(*((p / gait.stance * 0.999, v) for p, v in gait.knee)))
    need = []
    for s in "lr":
        ankle, p = feet[s]
        hxz, dy = hips_xz_dy[s]
        l1, l2 = lengths[s]
        on = p < gait.stance
        kappa = np.deg2rad(knee_of(np.clip(p / gait.stance * 0.999, 0, 0.999)))
        d = np.sqrt(l1 * l1 + l2 * l2 + 2 * l1 * l2 * np.cos(kappa))
        horiz2 = np.sum((hxz - ankle[:, [0, 2]]) ** 2, axis=-1)
        y = ankle[:, 1] + np.sqrt(np.maximum(d * d - horiz2, 0.0)) - dy
        need.append(np.where(on, y, np.inf))
    both = np.isfinite(need[0]) & np.isfinite(need[1])
    y = np.where(both, _softmin(np.where(both, need[0], 0), np.where(both, need[1], 0), 0.006),
                 np.minimum(need[0], need[1]))
    ground = np.isfinite(y)
    edges = np.flatnonzero(np.diff(ground.astype(int)))
    takeoffs, landings = (edges[0::2], edges[1::2]) if ground[0] else (edges[1::2], edges[2::2])
    for a, b in zip(takeoffs, landings):   # frames a+1 .. b are in the air
        t0, t1 = t[a], t[b + 1]
        tt = t[a + 1:b + 1]
        y[a + 1:b + 1] = y[a] + (y[b + 1] - y[a]) * (tt - t0) / (t1 - t0) + GRAVITY / 2 * (tt - t0) * (t1 - tt)
    if not np.all(np.isfinite(y)):  # a flight phase at the start or the end of the clip
        ok = np.isfinite(y)
        y = np.interp(t, t[ok], y[ok])
    return y


def synthesize(skel: Skeleton, gait: Gait, duration: float, heading: Callable[[np.ndarray], np.ndarray],
               start=(0.0, 0.0), phase0: float = 0.0, fps: float = FPS) -> Motion:
    """A clip of ``gait`` on ``skel``: ``duration`` seconds, heading ``heading(t)`` (degrees).

    The feet are planned first (footprints along the path, rolling over heel and ball on
    the floor, a minimum-jerk swing between footprints); the pelvis follows the path with
    its sway, tilt, list and rotation, as high as the supporting leg's knee angle allows
    (a ballistic arc in flight); the legs reach the feet by two-bone IK
    (:func:`kinlab.ik.two_bone_ik`, knees towards the toes); the arms and spine swing by
    the phase. ``start`` is the hip centre's (x, z) at the first frame, in metres.

    Parameters
    ----------
    skel : Skeleton
        A skeleton with CMU's bone names and dofs (:func:`make_skeleton`).
    gait : Gait
        The gait, e.g. :data:`WALK` or :data:`JOG`.
    duration : float
        Length of the clip in seconds.
    heading : callable
        ``heading(t)``: takes an ndarray of times [s] (also before 0 and after
        ``duration``) and returns the walking direction in degrees, same shape (0 along
        +z, positive turning left, towards +x).
    start : (float, float), optional
        The hip centre's ``(x, z)`` at the first frame [m] (default the origin).
    phase0 : float, optional
        Gait phase of the left foot at ``t = 0`` (0 = left heel strike).
    fps : float, optional
        Frames per second (default :data:`FPS`).

    Returns
    -------
    Motion
        ``round(duration * fps) + 1`` frames numbered from 1, channels in degrees and raw
        ASF length units (root values rounded to 3 decimals, the others to 2), with a
        ``# kinlab sample clip`` comment, ``:FULLY-SPECIFIED`` and ``:DEGREES`` header.

    Raises
    ------
    ValueError
        If a leg cannot reach its planted foot (steps too long for the leg).
    """
    F = int(round(duration * fps)) + 1
    t = np.arange(F) / fps
    path = _Path(gait, heading, t[-1], start, fps)
    d2r = np.deg2rad
    pL = np.mod(t / gait.cycle + phase0, 1.0)
    psi = heading(t)
    tilt = gait.pelvis_tilt + gait.pelvis_tilt_amp * np.cos(4 * np.pi * (pL - gait.placement))
    obliq = gait.obliquity * np.cos(2 * np.pi * (pL - gait.placement))
    yaw = -gait.pelvis_yaw * np.cos(2 * np.pi * pL)
    R_root = rotation_y(d2r(psi + yaw)) @ rotation_x(d2r(tilt)) @ rotation_z(d2r(obliq))
    lat = np.stack([np.cos(d2r(psi)), np.zeros(F), -np.sin(d2r(psi))], axis=-1)
    hip_mid = path.at(t) + (gait.sway * np.cos(2 * np.pi * (pL - gait.placement)))[:, None] * lat
    U = 1.0 / CMU_METRES_PER_UNIT
    off = {s: skel.bones[s + "hipjoint"].offset / U for s in "lr"}      # metres
    off_mid = (off["l"] + off["r"]) / 2
    lengths = {s: (skel.bones[s + "femur"].length / U, skel.bones[s + "tibia"].length / U) for s in "lr"}
    tracks = {s: _foot_track(gait, path, t, offset, sign, phase0) for s, offset, sign in (("l", 0.0, 1.0),
                                                                                      ("r", 0.5, -1.0))}
    rel = {s: R_root @ (off[s] - off_mid) for s in "lr"}                 # hip joints from the hip centre
    hip_mid[:, 1] = _hip_height(gait, t, {s: (tracks[s][0], tracks[s][4]) for s in "lr"},
                                {s: ((hip_mid + rel[s])[:, [0, 2]], rel[s][:, 1]) for s in "lr"}, lengths)
    root = hip_mid - R_root @ off_mid
    C = {n: axis_matrix(skel.bones[n].axis, skel.bones[n].axis_order) for n in skel.bone_names[1:]}
    ch = {"root": np.zeros((F, 6))}
    ch["root"][:, :3] = root * U
    ch["root"][:, 3:] = np.unwrap(euler_from_matrix(R_root, "xyz", degrees=True, warn=False), period=360, axis=0)
    phases = {}
    for s, sign in (("l", 1.0), ("r", -1.0)):
        ankle, fyaw, pitch, ext, p = tracks[s]
        phases[s] = p
        hip = root + R_root @ off[s]
        forward = np.stack([np.sin(fyaw), np.zeros(F), np.cos(fyaw)], axis=-1)
        knee, reached, ok = two_bone_ik(hip, ankle, *lengths[s], forward)
        # in the air a stretched leg may trail its planned path; on the floor the foot must not slip
        slip = ~ok & (p < gait.stance) & (np.linalg.norm(reached - ankle, axis=-1) > 1e-3)
        if np.any(slip):
            raise ValueError(f"{gait.name}: the {s} leg cannot reach its planted foot in {np.count_nonzero(slip)}"
                             " frames; shorten the steps or bend the stance knee more")
        ankle = reached
        u = (ankle - hip) / np.linalg.norm(ankle - hip, axis=-1, keepdims=True)
        n = forward - np.einsum("fi,fi->f", forward, u)[:, None] * u
        hinge = np.cross(n / np.linalg.norm(n, axis=-1, keepdims=True), u)
        G_f = _frames_from(hinge, knee - hip) @ C[s + "femur"].T
        G_t = _frames_from(hinge, ankle - knee) @ C[s + "tibia"].T
        toe_out = sign * d2r(REST_ANGLES["toe_out"])
        G_foot = rotation_y(fyaw) @ rotation_x(-pitch) @ rotation_y(-toe_out)
        ch[s + "femur"] = _euler_dofs(np.swapaxes(R_root, 1, 2) @ G_f, C[s + "femur"], ("rx", "ry", "rz"))
        ch[s + "tibia"] = _euler_dofs(np.swapaxes(G_f, 1, 2) @ G_t, C[s + "tibia"], ("rx",))
        Cf = C[s + "foot"]
        M = Cf.T @ (np.swapaxes(G_t, 1, 2) @ G_foot) @ Cf
        ry_rx_rz = euler_from_matrix(M, "yxz", degrees=True, warn=False)  # roll about the sole's midline first
        ch[s + "foot"] = ry_rx_rz[:, 1:]                                    # ... is not a dof: keep rx, rz
        ch[s + "toes"] = -np.rad2deg(ext)[:, None]
    lean = gait.trunk_lean - tilt
    for n, w in zip(("lowerback", "upperback", "thorax"), (0.4, 0.3, 0.3)):
        ch[n] = np.stack([w * lean, -w * gait.thorax_counter * yaw, -w * obliq], axis=-1)
    nod = np.cos(4 * np.pi * (pL - gait.placement))
    head_yaw = (gait.thorax_counter - 1.0) * yaw
    for n, w in zip(("lowerneck", "upperneck", "head"), (0.4, 0.3, 0.3)):
        ch[n] = np.stack([w * (-gait.trunk_lean + nod), w * head_yaw, np.zeros(F)], axis=-1)
    for s, sign in (("l", 1.0), ("r", -1.0)):
        # each arm swings with the opposite leg: forward when that leg is forward
        swing = -gait.arm_swing * np.cos(2 * np.pi * (phases[s] - 0.05))
        twist = REST_ANGLES["elbow_axis_tilt"] + 10.0
        L = rotation_x(d2r(-swing)) @ rotation_z(d2r(-gait.arm_drop)) @ rotation_x(d2r(twist))
        if s == "r":
            L = _MX @ L @ _MX
        ch[s + "clavicle"] = np.stack([-sign * 0.15 * swing, np.zeros(F)], axis=-1)
        ch[s + "humerus"] = np.unwrap(_euler_dofs(L, C[s + "humerus"], ("rx", "ry", "rz")), period=360, axis=0)
        e_mean, e_amp = gait.elbow
        ch[s + "radius"] = (e_mean + e_amp * swing / gait.arm_swing)[:, None]
        ch[s + "wrist"] = np.full((F, 1), 10.0 * sign)
        ch[s + "hand"] = np.tile([8.0, 0.0], (F, 1))
        ch[s + "fingers"] = np.full((F, 1), 15.0)
        ch[s + "thumb"] = np.tile([10.0, -10.0 * sign], (F, 1))
    rounded = {n: _clean(v, 3 if n == "root" else 2) for n, v in ch.items()}
    header = (f"# kinlab sample clip: a synthetic {gait.name} (kinlab.mocap.synth), {fps:g} fps",
              ":FULLY-SPECIFIED", ":DEGREES")
    return Motion(skel, rounded, np.arange(1, F + 1), fps, header)


# -- the bundled files ----------------------------------------------------------------
def sample_texts() -> Dict[str, str]:
    """``{file name: text}`` of the bundled skeleton and clips, computed from scratch.

    Returns
    -------
    dict of str to str
        ``"sample.asf"`` (:func:`make_skeleton`), ``"sample_walk.amc"`` (5 s of
        :data:`WALK` turning left by 120 degrees) and ``"sample_jog.amc"`` (3 s of
        :data:`JOG` on a right-hand curve), the clips made on the skeleton as written.
    """
    asf = format_asf(make_skeleton())
    skel = parse_asf(asf, "sample.asf")  # the clips are made on the skeleton as written
    walk = synthesize(skel, WALK, 5.0, lambda t: _turn(t, 1.0, 4.2, 120.0), start=(0.0, 0.0), phase0=0.3)
    jog = synthesize(skel, JOG, 3.0, lambda t: 150.0 + _turn(t, 0.4, 2.8, -70.0), start=(0.0, 0.0), phase0=0.1)
    return {"sample.asf": asf, "sample_walk.amc": format_amc(walk), "sample_jog.amc": format_amc(jog)}


def data_dir() -> Path:
    """``kinlab/data`` of this checkout.

    Returns
    -------
    pathlib.Path
        The absolute path of the ``data`` folder next to the ``kinlab.mocap`` package.
    """
    return Path(__file__).resolve().parents[1] / "data"


def write_samples(directory=None) -> Dict[str, int]:
    """Write the bundled files into ``directory`` (default :func:`data_dir`); returns their sizes.

    Parameters
    ----------
    directory : str or path-like, optional
        Where to write (created if missing); existing files of the same names are
        overwritten.

    Returns
    -------
    dict of str to int
        Each file name (as in :func:`sample_texts`) and its size in bytes (UTF-8).
    """
    d = Path(directory) if directory is not None else data_dir()
    d.mkdir(parents=True, exist_ok=True)
    sizes = {}
    for name, text in sample_texts().items():
        data = text.encode("utf-8")
        (d / name).write_bytes(data)
        sizes[name] = len(data)
    return sizes


def main(argv=None):
    """Command line ``python -m kinlab.mocap.synth [--out DIR]``: rewrite the bundled files.

    Parameters
    ----------
    argv : list of str, optional
        The arguments (default ``sys.argv[1:]``).

    Returns
    -------
    int
        The exit status, 0. Each file's name and size are printed.
    """
    ap = argparse.ArgumentParser(description="Rewrite kinlab's bundled sample skeleton and clips.")
    ap.add_argument("--out", help="directory (default: kinlab/data of this checkout)")
    args = ap.parse_args(argv)
    for name, size in write_samples(args.out).items():
        print(f"{name}: {size:,} bytes")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
