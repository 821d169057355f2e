r"""Evaluation functions between poses and clips (assignment 2).

The lecture's list ("Evaluation function?"), one function each, every one vectorised
over frames (leading dimensions in, the same out):

* **joint angles** -- :func:`joint_angles`, :func:`joint_angle_distance`: the geodesic
  angle between the local rotations of each joint, summed in squares;
* **weighted joint angles** -- :func:`joint_weights`, :func:`weighted_joint_angle_distance`:
  the same with weights so that joints that move much of the body count more;
* **root height, roll, pitch** -- :func:`root_features`, :func:`root_distance`;
* **scattered points (Kovar & Gleicher)** -- :func:`point_cloud_alignment`,
  :func:`point_cloud_distance`, over windows of frames with :func:`window_point_clouds`:
  two poses are compared as clouds of joint positions after the rigid motion that best
  lines them up *on the floor* (a rotation about the vertical +y and a translation in x
  and z), because where a character stands and which way it faces should not make two
  poses different;
* **contact state** -- :func:`foot_contacts`, :func:`contact_distance`; on real capture the
  floor is rarely the plane ``y = 0`` exactly, so :func:`fit_floor` estimates it from the
  frames where the feet stand still, and :func:`foot_skate` measures how far a planted
  foot slides (:func:`planted_phases`, :func:`intervals`).

:func:`distance_matrix` evaluates a metric between every window of one clip and every
window of another without a Python loop over pairs, and :func:`transition_candidates`
picks the local minima of such a matrix.

Conventions: y up; positions ``(..., N, 3)`` in the clip's length units; angles in
radians; ``R_y(theta)`` rotates ``(x, z)`` to ``(x cos theta + z sin theta, -x sin theta + z cos theta)``.
Distances are sums of squares (``rad^2``, ``units^2``), as in Kovar & Gleicher.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from tqdm.auto import tqdm

from . import rotations as _R
from ._array import as_float, check_last
from .heading import rest_angles
from .mocap import CMU_METRES_PER_UNIT, FKResult, Motion, forward_kinematics, local_rotations, root_transform
from .transforms import rotation_y

__all__ = ["point_cloud_alignment", "point_cloud_distance", "apply_floor_transform",
           "JOINT_WEIGHT_SCHEMES", "METRICS", "FEET",
           "joint_names", "joint_rotations", "joint_angles", "joint_angle_distance", "joint_weights",
           "weighted_joint_angle_distance", "root_features", "root_distance", "window_point_clouds",
           "intervals", "planted_phases", "FootSkate", "foot_skate", "fit_floor", "floor_height",
           "foot_contacts", "contact_distance", "distance_matrix", "TransitionCandidates",
           "transition_candidates"]


def _weights(P, weights):
    N = P.shape[-2]
    if weights is None:
        return np.ones(P.shape[:-1])
    w = as_float(weights)
    if w.shape[-1] != N:
        raise ValueError(f"weights must have {N} entries (one per point), got shape {w.shape}")
    if np.any(w < 0) or np.any(~np.isfinite(w)):
        raise ValueError("weights must be finite and non-negative")
    if np.any(w.sum(axis=-1) == 0):
        raise ValueError("weights must not all be zero")
    return np.broadcast_to(w, P.shape[:-1])


def point_cloud_alignment(P, Q, weights=None):
    r"""The floor transform that best lines ``Q`` up with ``P`` (closed form, Kovar & Gleicher 2002).

    Minimises :math:`\sum_i w_i \|p_i - (R_y(\theta)\,q_i + (x_0, 0, z_0))\|^2`. With the
    weighted **sums** :math:`\bar x = \sum_i w_i x_i` (not means) and :math:`W = \sum_i w_i`:

    .. math::
        \theta = \operatorname{atan2}\Big(\sum_i w_i (x_i z'_i - x'_i z_i)
                 - \tfrac{\bar x \bar z' - \bar x' \bar z}{W},\;
                 \sum_i w_i (x_i x'_i + z_i z'_i) - \tfrac{\bar x \bar x' + \bar z \bar z'}{W}\Big)

        x_0 = \frac{\bar x - \bar x' \cos\theta - \bar z' \sin\theta}{W},\qquad
        z_0 = \frac{\bar z + \bar x' \sin\theta - \bar z' \cos\theta}{W}

    where :math:`(x_i, z_i)` are from ``P`` and primed ones from ``Q``. The paper writes
    :math:`\theta = \arctan(\text{num}/\text{den})`; that lands on the cost **maximum**
    whenever the denominator is negative, so ``atan2`` is used.

    Parameters
    ----------
    P, Q : array_like, shape (..., N, 3)
        Point clouds (y up), corresponding point by point; leading dimensions broadcast.
    weights : array_like, shape (N,) or (..., N), optional
        Non-negative weights (default 1).

    Returns
    -------
    theta : ndarray, shape (...)
        Rotation about +y, radians (``atan2``: in ``[-pi, pi]``).
    x0, z0 : ndarray, shape (...)
        Translation on the floor, in the clouds' length units.

    Raises
    ------
    ValueError
        If the clouds are not ``(..., N, 3)`` with the same N, or the weights are not N
        finite non-negative numbers that are not all zero.
    """
    P = check_last(as_float(P), (3,), "P")
    Q = check_last(as_float(Q), (3,), "Q")
    if P.shape[-2] != Q.shape[-2]:
        raise ValueError(f"P and Q need the same number of points, got {P.shape[-2]} and {Q.shape[-2]}")
    w = _weights(np.broadcast_to(P, np.broadcast_shapes(P.shape, Q.shape)), weights)
    x, z = P[..., 0], P[..., 2]
    xq, zq = Q[..., 0], Q[..., 2]
    W = w.sum(-1)
    xb, zb = (w * x).sum(-1), (w * z).sum(-1)
    xqb, zqb = (w * xq).sum(-1), (w * zq).sum(-1)
    A = (w * (x * zq - xq * z)).sum(-1) - (xb * zqb - xqb * zb) / W
    B = (w * (x * xq + z * zq)).sum(-1) - (xb * xqb + zb * zqb) / W
    theta = np.arctan2(A, B)
    c, s = np.cos(theta), np.sin(theta)
    x0 = (xb - xqb * c - zqb * s) / W
    z0 = (zb + xqb * s - zqb * c) / W
    return theta, x0, z0


def apply_floor_transform(Q, theta, x0, z0):
    """Move points by floor transforms: ``R_y(theta) q + (x0, 0, z0)``.

    The transform of :func:`point_cloud_alignment`, applied to every point of ``Q``.

    Parameters
    ----------
    Q : array_like, shape (..., N, 3)
        Points (y up).
    theta : array_like, shape (...)
        Rotation about +y, radians.
    x0, z0 : array_like, shape (...)
        Translation on the floor, in the points' length units.

    Returns
    -------
    ndarray, shape (..., N, 3)
        The moved points; leading dimensions broadcast.
    """
    Q = check_last(as_float(Q), (3,), "Q")
    R = rotation_y(theta)
    t = np.stack([as_float(x0), np.zeros_like(as_float(x0)), as_float(z0)], -1)
    return np.einsum("...ij,...nj->...ni", R, Q) + t[..., None, :]


def point_cloud_distance(P, Q, weights=None):
    r"""Kovar & Gleicher's distance: :math:`\min_{\theta, x_0, z_0} \sum_i w_i \|p_i - T\,q_i\|^2`.

    ``T`` is the floor transform (rotation about +y, translation in x and z) of
    :func:`point_cloud_alignment`.

    Parameters
    ----------
    P, Q : array_like, shape (..., N, 3)
        Point clouds (y up), corresponding point by point; leading dimensions broadcast.
    weights : array_like, shape (N,) or (..., N), optional
        Non-negative weights (default 1).

    Returns
    -------
    ndarray, shape (...)
        The weighted sum of squared distances after the alignment (length units squared).
    """
    P = as_float(P)
    theta, x0, z0 = point_cloud_alignment(P, Q, weights)
    D = P - apply_floor_transform(Q, theta, x0, z0)
    w = _weights(np.broadcast_to(P, D.shape), weights)
    return (w * np.einsum("...i,...i->...", D, D)).sum(-1)


# -- joint angles ---------------------------------------------------------------------------

#: The weighting schemes of :func:`joint_weights`.
JOINT_WEIGHT_SCHEMES = ("uniform", "length", "subtree")


def _skeleton_of(x):
    skel = getattr(x, "skeleton", None)
    if skel is None:
        raise TypeError(f"expected a Motion or an FKResult, got {type(x).__name__}")
    return skel


def joint_names(skeleton):
    """The joints the joint-angle metrics compare: every non-root bone with a rotation dof.

    The root is left out on purpose: its rotation holds the heading, which an evaluation
    function must ignore; its height, roll and pitch have their own metric
    (:func:`root_distance`).

    Parameters
    ----------
    skeleton : Skeleton
        The skeleton of a clip (:class:`kinlab.mocap.Skeleton`).

    Returns
    -------
    tuple of str
        Bone names, in the skeleton's dof order.
    """
    return tuple(n for n in skeleton.dof_bones if n != "root" and skeleton.bones[n].rotation_dof)


def joint_rotations(motion, joints=None):
    """Local rotations ``L_b = C_b M_b C_b^-1`` of the joints, shape ``(F, J, 3, 3)``.

    Parameters
    ----------
    motion : Motion
        The clip, with ``F`` frames.
    joints : sequence of str, optional
        The J joints, in this order; default :func:`joint_names`.

    Returns
    -------
    ndarray, shape (F, J, 3, 3)
        Local rotation of each joint in each frame.

    Raises
    ------
    TypeError
        If ``motion`` has no skeleton.
    ValueError
        If a joint has no rotation dof.
    """
    skel = _skeleton_of(motion)
    joints = joint_names(skel) if joints is None else tuple(joints)
    L = local_rotations(skel, motion)
    missing = [n for n in joints if n not in L or L[n] is None]
    if missing:
        raise ValueError(f"joint {missing[0]!r} has no rotation dof (choose from {', '.join(joint_names(skel))})")
    return np.stack([L[n] for n in joints], axis=1)


def joint_angles(Ra, Rb, check=True):
    r"""Per-joint geodesic angle :math:`\angle(R_a^\mathsf{T} R_b) \in [0, \pi]`, shape ``(..., J)``.

    The angle is the size of the one rotation that takes one joint orientation to the
    other, whatever the Euler angles that made them: unlike differences of AMC numbers,
    it does not jump at +-180 deg and does not depend on the dof order.

    Parameters
    ----------
    Ra, Rb : array_like, shape (..., J, 3, 3)
        Rotation stacks (for example two frames of :func:`joint_rotations`); leading
        dimensions broadcast.
    check : bool, default True
        Refuse matrices that are not rotations (``ValueError``, see
        :func:`kinlab.rotations.check_rotation_matrix`; the tolerance, 1e-6, passes
        rotations built by forward kinematics): for a reflection such as
        ``diag(1, 1, -1)`` the formula gives a number that is no angle. ``False`` skips
        the test (for stacks known to be rotations, a little faster).

    Returns
    -------
    ndarray, shape (..., J)
        Radians in ``[0, pi]``.
    """
    Ra = check_last(as_float(Ra), (3, 3), "Ra")
    Rb = check_last(as_float(Rb), (3, 3), "Rb")
    if check:
        _R.check_rotation_matrix(Ra, name="Ra")
        _R.check_rotation_matrix(Rb, name="Rb")
    return _R.angle_between(Ra, Rb, check=False)


def joint_angle_distance(Ra, Rb, weights=None, check=True):
    r"""Sum of squared joint angles, :math:`\sum_j w_j\,\theta_j^2` (``rad^2``), shape ``(...)``.

    Parameters
    ----------
    Ra, Rb : array_like, shape (..., J, 3, 3)
        Rotation stacks; leading dimensions broadcast.
    weights : array_like, shape (J,), optional
        Default 1 for every joint (see :func:`joint_weights` for other choices).
    check : bool, default True
        Refuse matrices that are not rotations, as :func:`joint_angles`.

    Returns
    -------
    ndarray, shape (...)
        Sum of squared joint angles (``rad^2``).

    Raises
    ------
    ValueError
        If the weights are not J finite non-negative numbers, or (with ``check``) a matrix
        is not a rotation.
    """
    th = joint_angles(Ra, Rb, check=check)
    w = _joint_weight_vector(weights, th.shape[-1])
    return np.einsum("...j,j->...", th * th, w)


def _joint_weight_vector(weights, J):
    if weights is None:
        return np.ones(J)
    w = as_float(weights)
    if w.shape != (J,):
        raise ValueError(f"weights must have {J} entries (one per joint), got shape {w.shape}")
    if np.any(w < 0) or np.any(~np.isfinite(w)):
        raise ValueError("weights must be finite and non-negative")
    return w


def joint_weights(skeleton, scheme="subtree", joints=None):
    r"""Per-joint weights for :func:`weighted_joint_angle_distance`, normalised to mean 1.

    Turning a joint by :math:`\theta` moves every point below it by up to :math:`\theta`
    times its distance from the joint, so joints that carry much of the body are
    visually big:

    ``"subtree"`` (default)
        the total length of the bones the joint moves: its own bone and every bone below
        it (a hip moves the whole leg, a toe almost nothing);
    ``"length"``
        the length of the joint's own bone only;
    ``"uniform"``
        1 for every joint (the plain :func:`joint_angle_distance`).

    The weights are scaled to average 1 over the joints, so that the three schemes give
    distances of the same order.

    Parameters
    ----------
    skeleton : Skeleton
        The skeleton whose bone lengths give the weights.
    scheme : {"subtree", "length", "uniform"}, default "subtree"
        The weighting scheme (see :data:`JOINT_WEIGHT_SCHEMES`).
    joints : sequence of str, optional
        The joints to weigh; default :func:`joint_names`.

    Returns
    -------
    ndarray, shape (J,)
        In the order of ``joints`` (default :func:`joint_names`).

    Raises
    ------
    ValueError
        For an unknown ``scheme``, or when every chosen joint has a zero-length bone.
    """
    if scheme not in JOINT_WEIGHT_SCHEMES:
        raise ValueError(f"scheme must be one of {JOINT_WEIGHT_SCHEMES}, got {scheme!r}")
    joints = joint_names(skeleton) if joints is None else tuple(joints)
    if scheme == "uniform":
        return np.ones(len(joints))
    length = {n: float(skeleton.bones[n].length) for n in skeleton.bone_names}
    if scheme == "length":
        w = np.array([length[n] for n in joints])
    else:
        total = dict(length)
        for n in reversed(skeleton.bone_names[1:]):   # children before parents
            p = skeleton.parent(n)
            if p != "root":
                total[p] += total[n]
        w = np.array([total[n] for n in joints])
    if not np.any(w > 0):
        raise ValueError("every chosen joint has a zero-length bone: use scheme='uniform'")
    return w / w.mean()


def weighted_joint_angle_distance(Ra, Rb, skeleton, scheme="subtree", joints=None, check=True):
    """:func:`joint_angle_distance` with the weights of :func:`joint_weights` (``rad^2``).

    Parameters
    ----------
    Ra, Rb : array_like, shape (..., J, 3, 3)
        Rotation stacks of the joints ``joints`` (default :func:`joint_names`), in that order.
    skeleton : Skeleton
        The skeleton whose bone lengths give the weights.
    scheme : {"subtree", "length", "uniform"}, default "subtree"
        The weighting scheme of :func:`joint_weights`.
    joints : sequence of str, optional
        The J joints of ``Ra`` and ``Rb``; default :func:`joint_names`.
    check : bool, default True
        Refuse matrices that are not rotations, as :func:`joint_angles`.

    Returns
    -------
    ndarray, shape (...)
        Weighted sum of squared joint angles (``rad^2``).
    """
    return joint_angle_distance(Ra, Rb, joint_weights(skeleton, scheme, joints), check=check)


# -- root height, roll, pitch -----------------------------------------------------------------

def root_features(motion):
    r"""Root height, pitch and roll of every frame, shape ``(F, 3)``: what stays when the yaw is washed out.

    From the Y-first decomposition :math:`G = R_y(\psi) R_x(\theta) R_z(\phi)` of the
    root's world rotation (:mod:`kinlab.heading`, method ``"yxz"``): column 0 the
    height (world y, length units), column 1 the pitch :math:`\theta`, column 2 the roll
    :math:`\phi` (radians). Position on the floor and heading are deliberately absent,
    and the heading is not even needed: a turn about +y leaves the second row of ``G``
    unchanged, and :math:`\theta = \operatorname{asin}(-G_{12})`,
    :math:`\phi = \operatorname{atan2}(G_{10}, G_{11})` come from that row alone.

    Parameters
    ----------
    motion : Motion or FKResult
        A clip, or its forward kinematics (for example a clip moved rigidly).

    Returns
    -------
    ndarray, shape (F, 3)
        Height (length units), pitch and roll (radians) per frame.

    Raises
    ------
    TypeError
        If ``motion`` is neither a Motion nor an FKResult.
    """
    if isinstance(motion, FKResult):
        pos, G = motion["root"], motion.rotations["root"]
    elif isinstance(motion, Motion):
        pos, G = root_transform(motion.skeleton, motion)
    else:
        raise TypeError(f"root_features needs a Motion or an FKResult, got {type(motion).__name__}")
    return np.column_stack([pos[:, 1], rest_angles(G, "yxz")])


def _root_weight_vector(weights):
    w = as_float((1.0, 1.0, 1.0) if weights is None else weights)
    if w.shape != (3,) or np.any(w < 0) or np.any(~np.isfinite(w)):
        raise ValueError(f"weights must be three non-negative numbers (height, pitch, roll), got {weights!r}")
    return w


def root_distance(fa, fb, weights=None):
    r"""Weighted squared difference of root height, pitch and roll, shape ``(...)``.

    .. math:: w_h (h_a - h_b)^2 + w_\theta\,\operatorname{wrap}(\theta_a - \theta_b)^2
              + w_\phi\,\operatorname{wrap}(\phi_a - \phi_b)^2

    Parameters
    ----------
    fa, fb : array_like, shape (..., 3)
        :func:`root_features` rows (height, pitch, roll).
    weights : (w_h, w_pitch, w_roll), optional
        Default ``(1, 1, 1)``: one length unit of height counts as much as one radian.
        The units differ, so choose them for your data: for CMU's raw units
        (5.6 cm) ``(1, 1, 1)`` makes 5.6 cm of height as bad as 57 deg of tilt;
        ``(1, (0.1 / 0.056444 / np.deg2rad(10)) ** 2, ...)`` makes 10 cm match 10 deg.

    Returns
    -------
    ndarray, shape (...)
        The weighted sum; leading dimensions of ``fa`` and ``fb`` broadcast.

    Raises
    ------
    ValueError
        If the weights are not three finite non-negative numbers.
    """
    fa = check_last(as_float(fa), (3,), "fa")
    fb = check_last(as_float(fb), (3,), "fb")
    w = _root_weight_vector(weights)
    d = fa - fb
    d = np.concatenate([d[..., :1], _R.wrap_angle(d[..., 1:])], axis=-1)
    return np.einsum("...k,k->...", d * d, w)


# -- point clouds over windows ------------------------------------------------------------------

def _positions(clip, joints=None):
    """``(F, J, 3)`` joint positions of a Motion, an FKResult or an array."""
    if isinstance(clip, Motion):
        clip = forward_kinematics(clip.skeleton, clip)
    if isinstance(clip, FKResult):
        if joints is None:
            return clip.positions
        return clip.positions[:, [clip.index(n) for n in joints]]
    P = check_last(as_float(clip), (3,), "positions")
    if P.ndim != 3:
        raise ValueError(f"positions must have shape (F, J, 3), got {P.shape}")
    return P


def window_point_clouds(clip, window, joints=None):
    """The point cloud of every window of ``window`` frames, shape ``(F - window + 1, window * J, 3)``.

    Cloud ``i`` holds the joints of frames ``i, ..., i + window - 1``, frame after frame
    (Kovar & Gleicher compare windows, not single frames, so that the clouds carry the
    motion's direction and speed). ``clip`` is a Motion, an FKResult or ``(F, J, 3)``
    positions; ``joints`` picks some joints by name (default all). Use
    ``np.tile(joint_weights, window)`` as the matching point weights.

    Parameters
    ----------
    clip : Motion, FKResult or array_like, shape (F, J, 3)
        The clip, or its joint positions.
    window : int
        Frames per window, ``1 <= window <= F``.
    joints : sequence of str, optional
        Joint names to keep (not for a positions array); default all.

    Returns
    -------
    ndarray, shape (F - window + 1, window * J, 3)
        One cloud per window, frame after frame.

    Raises
    ------
    ValueError
        If ``window`` is not a whole number in ``[1, F]``.
    """
    P = _positions(clip, joints)
    k = _check_window(window, P.shape[0])
    V = np.lib.stride_tricks.sliding_window_view(P, k, axis=0)     # (F-k+1, J, 3, k)
    return np.ascontiguousarray(V.transpose(0, 3, 1, 2)).reshape(V.shape[0], k * P.shape[1], 3)


def _check_window(window, F):
    k = int(window)
    if k != window or k < 1:
        raise ValueError(f"window must be a positive whole number of frames, got {window!r}")
    if k > F:
        raise ValueError(f"window ({k} frames) is longer than the clip ({F} frames)")
    return k


# -- contact state ----------------------------------------------------------------------------

#: The joints whose END points make each foot's contact: the ball of the foot and the toe tip.
FEET = {"left": ("lfoot", "ltoes"), "right": ("rfoot", "rtoes")}


def _drop_short_runs(c, value, n):
    """Set runs of ``value`` shorter than ``n`` frames (not touching the ends) to ``not value``."""
    x = np.concatenate([[0], (c == value).astype(np.int8), [0]])
    d = np.diff(x)
    start, stop = np.flatnonzero(d == 1), np.flatnonzero(d == -1)
    inner = (start > 0) & (stop < len(c))
    short = (stop - start < n) & inner
    mask = np.zeros(len(c) + 1, dtype=np.int64)
    np.add.at(mask, start[short], 1)
    np.add.at(mask, stop[short], -1)
    out = c.copy()
    out[np.cumsum(mask)[:-1] > 0] = not value
    return out


def intervals(mask, min_length=1):
    """Start and stop frames of every run of ``True`` in a 1-D mask (stop exclusive).

    Parameters
    ----------
    mask : array_like of bool, shape (F,)
        One value per frame.
    min_length : int, default 1
        Shorter runs are left out.

    Returns
    -------
    starts, stops : ndarray of int, shape (n,)
        Run ``r`` covers ``mask[starts[r]:stops[r]]``.

    Raises
    ------
    ValueError
        If ``mask`` is not 1-D.

    Examples
    --------
    >>> intervals([0, 1, 1, 0, 1, 1, 1])
    (array([1, 4]), array([3, 7]))
    """
    m = np.asarray(mask, dtype=bool)
    if m.ndim != 1:
        raise ValueError(f"mask must be 1-D (one value per frame), got shape {m.shape}")
    d = np.diff(np.concatenate([[0], m.astype(np.int8), [0]]))
    starts, stops = np.flatnonzero(d == 1), np.flatnonzero(d == -1)
    keep = stops - starts >= int(min_length)
    return starts[keep], stops[keep]


def _scale(scale):
    return CMU_METRES_PER_UNIT if scale is None else float(scale)


def _fk_of(clip, what):
    if isinstance(clip, Motion):
        clip = forward_kinematics(clip.skeleton, clip)
    if not isinstance(clip, FKResult):
        raise TypeError(f"{what} needs a Motion or an FKResult, got {type(clip).__name__}")
    return clip


def _speeds(P, fps):
    """Speeds ``(..., F)`` of paths ``(..., F, 3)`` by central differences (0 for one frame)."""
    if P.shape[-2] < 2:
        return np.zeros(P.shape[:-1])
    return np.linalg.norm(np.gradient(P, axis=-2), axis=-1) * fps


def planted_phases(clip, joint, speed=0.3, min_duration=0.1, scale=None):
    """Where a joint stands still: runs of frames in which it moves slower than ``speed``.

    The joint's speed (central differences) must stay below ``speed`` for at least
    ``min_duration``; dips above it shorter than 0.05 s (noise) do not end a phase.
    Height is not used, so the test works whatever the floor's height.

    Parameters
    ----------
    clip : Motion or FKResult
        The clip, or its forward kinematics.
    joint : str
        A joint name (the END point of that bone), e.g. ``"ltoes"``, the tip of the left foot.
    speed : float, default 0.3
        Metres per second (after ``scale``).
    min_duration : float, default 0.1
        Seconds.
    scale : float, optional
        Metres per length unit (default :data:`kinlab.mocap.CMU_METRES_PER_UNIT`).

    Returns
    -------
    starts, stops : ndarray of int
        Frame ordinals (0-based, stop exclusive), in time order.
    """
    fk = _fk_of(clip, "planted_phases")
    v = _speeds(fk[joint] * _scale(scale), fk.fps)
    slow = _drop_short_runs(v < speed, False, max(int(round(0.05 * fk.fps)), 1))
    return intervals(slow, max(int(round(min_duration * fk.fps)), 1))


class FootSkate(NamedTuple):
    """How far a joint slides while planted, one entry per planted phase (:func:`foot_skate`).

    Attributes
    ----------
    start, stop : ndarray of int, shape (n,)
        Frames of each phase (stop exclusive).
    slide : ndarray, shape (n,)
        Largest floor distance from the first measured frame, metres.
    height : ndarray, shape (n,)
        Mean height of the joint in the phase, metres.
    """

    start: np.ndarray
    stop: np.ndarray
    slide: np.ndarray
    height: np.ndarray

    def __len__(self):
        return int(self.slide.shape[0])


def foot_skate(clip, joint, speed=0.3, min_duration=0.1, trim=0.1, scale=None):
    """Foot skate: how far a planted joint slides on the floor during each planted phase.

    A planted foot should not move at all. For each phase of :func:`planted_phases`,
    ``trim`` seconds are dropped at both ends (where the foot lands and lifts off), and
    the slide is the largest floor distance (x and z only) from where the joint was in
    the first remaining frame.

    Parameters
    ----------
    clip : Motion or FKResult
        The clip, or its forward kinematics.
    joint : str
        A joint name (the END point of that bone), e.g. ``"ltoes"``.
    speed, min_duration, scale : float
        As for :func:`planted_phases`.
    trim : float, default 0.1
        Seconds left out at each end of a phase.

    Returns
    -------
    FootSkate
        ``start``, ``stop`` (frames of each phase, stop exclusive), ``slide`` (metres) and
        ``height`` (the joint's mean height in the phase, metres): arrays, one entry per
        phase long enough to measure.
    """
    fk = _fk_of(clip, "foot_skate")
    P = fk[joint] * _scale(scale)
    starts, stops = planted_phases(fk, joint, speed, min_duration, scale)
    t = int(round(trim * fk.fps))
    keep = stops - starts - 2 * t >= 2
    starts, stops = starts[keep], stops[keep]
    slide = np.empty(len(starts))
    height = np.empty(len(starts))
    for r, (a, b) in enumerate(zip(starts, stops)):      # a loop over the phases (a few), not frames
        seg = P[a + t:b - t]
        slide[r] = np.linalg.norm(seg[:, [0, 2]] - seg[0, [0, 2]], axis=-1).max()
        height[r] = seg[:, 1].mean()
    return FootSkate(starts, stops, slide, height)


def fit_floor(clip, joints=("lfoot", "ltoes", "rfoot", "rtoes"), speed=0.3, scale=None, min_spread=0.25):
    r"""The floor of a capture, fitted to the frames where the feet stand still.

    Real capture rarely puts the floor exactly at ``y = 0``, or level. Every frame in
    which one of ``joints`` moves slower than ``speed`` is taken as a point on the floor
    (plus a constant: the joint's height above the sole), and a plane
    :math:`y = a + b\,x + c\,z` is fitted by least squares. A slope is fitted only along
    a direction in which those points spread by at least ``min_spread`` (standard
    deviation, metres); otherwise it is 0 (a short clip does not pin a tilt).

    Parameters
    ----------
    clip : Motion or FKResult
        The clip, or its forward kinematics.
    joints : sequence of str, default ("lfoot", "ltoes", "rfoot", "rtoes")
        The joints (END points of those bones) that touch the floor.
    speed : float, default 0.3
        Metres per second.
    scale : float, optional
        Metres per length unit (default CMU's).
    min_spread : float, default 0.25
        Metres.

    Returns
    -------
    ndarray, shape (3,)
        ``(a, b, c)``, metres: the floor is ``y = a + b x + c z`` (see :func:`floor_height`);
        its tilt is ``atan(hypot(b, c))``.

    Raises
    ------
    ValueError
        If fewer than three frames have a joint slower than ``speed``.
    """
    fk = _fk_of(clip, "fit_floor")
    P = np.stack([fk[n] for n in joints]) * _scale(scale)          # (n, F, 3)
    pts = P[_speeds(P, fk.fps) < speed]
    if len(pts) < 3:
        raise ValueError(f"fit_floor: only {len(pts)} frames with a foot slower than {speed} m/s; "
                         "raise speed, or pass the floor yourself")
    cols = [np.ones(len(pts))] + [pts[:, k] - pts[:, k].mean() for k in (0, 2)]
    use = [True] + [bool(pts[:, k].std() >= min_spread) for k in (0, 2)]
    A = np.column_stack([c for c, u in zip(cols, use) if u])
    sol = np.linalg.lstsq(A, pts[:, 1], rcond=None)[0]
    coef = np.zeros(3)
    coef[np.flatnonzero(use)] = sol
    coef[0] -= coef[1] * pts[:, 0].mean() + coef[2] * pts[:, 2].mean()   # back to y = a + b x + c z
    return coef


def floor_height(floor, x, z):
    """Height of the floor ``y = a + b x + c z`` above ``(x, z)``; ``floor`` None means ``y = 0``.

    Parameters
    ----------
    floor : None or array_like, shape (3,)
        The coefficients ``(a, b, c)`` (for example from :func:`fit_floor`), or None.
    x, z : array_like
        Floor coordinates; their shapes broadcast.

    Returns
    -------
    ndarray
        The floor's y above each ``(x, z)``, in the units of ``floor`` (and of x, z).
    """
    if floor is None:
        return np.zeros(np.broadcast_shapes(np.shape(x), np.shape(z)))
    a, b, c = check_last(as_float(floor), (3,), "floor")
    return a + b * np.asarray(x, dtype=float) + c * np.asarray(z, dtype=float)


def foot_contacts(clip, height=0.06, speed=0.5, scale=None, feet=None, min_duration=0.05, floor=None):
    """Which feet touch the floor, shape ``(F, n_feet)`` of bool (default: left, right).

    A foot is in contact in a frame when one of its joints (default :data:`FEET`: the
    ball and the tip of the foot) is both low (less than ``height`` above the floor) and
    slow (speed below ``speed``, by central differences over frames). A swinging foot
    that skims the floor is fast, a foot held still in the air is high: neither counts.
    Real capture is noisy near the thresholds, so gaps in a contact shorter than
    ``min_duration`` are closed first, then contacts shorter than that are dropped.

    Parameters
    ----------
    clip : Motion or FKResult
        The clip, or its forward kinematics.
    height : float
        Metres (after ``scale``) above the floor; default 6 cm.
    speed : float
        Metres per second; default 0.5 m/s.
    scale : float, optional
        Metres per length unit; default :data:`kinlab.mocap.CMU_METRES_PER_UNIT`.
    feet : mapping name -> joints, optional
        Default :data:`FEET`.
    min_duration : float
        Seconds; 0 keeps the raw per-frame test.
    floor : None, "fit" or (a, b, c)
        The floor ``y = a + b x + c z`` in metres: ``None`` is ``y = 0``; ``"fit"``
        estimates it from the clip (:func:`fit_floor`), for captures whose floor is not
        at ``y = 0`` or not level.

    Returns
    -------
    ndarray of bool, shape (F, n_feet)
        One column per foot, in the order of ``feet``.

    Raises
    ------
    TypeError
        If ``clip`` is neither a Motion nor an FKResult.
    ValueError
        If ``floor`` is a string other than ``"fit"``.
    """
    fk = _fk_of(clip, "foot_contacts")
    s = _scale(scale)
    feet = FEET if feet is None else feet
    if isinstance(floor, str):
        if floor != "fit":
            raise ValueError(f"floor must be None, 'fit' or (a, b, c), got {floor!r}")
        floor = fit_floor(fk, tuple(n for joints in feet.values() for n in joints), scale=s)
    out = []
    for joints in feet.values():
        P = np.stack([fk[n] for n in joints]) * s                        # (n, F, 3)
        h = P[..., 1] - floor_height(floor, P[..., 0], P[..., 2])
        c = np.any((h < height) & (_speeds(P, fk.fps) < speed), axis=0)
        n = int(round(min_duration * fk.fps))
        if n > 1:                                   # a loop over the feet, not the frames
            c = _drop_short_runs(_drop_short_runs(c, False, n), True, n)
        out.append(c)
    return np.stack(out, axis=-1)


def contact_distance(ca, cb):
    """Number of feet whose contact state differs.

    Parameters
    ----------
    ca, cb : array_like of bool, shape (..., n_feet)
        Contact states (rows of :func:`foot_contacts`); leading dimensions broadcast.

    Returns
    -------
    ndarray of float, shape (...)
        The count, as a float.

    Raises
    ------
    ValueError
        If the two have different numbers of feet.
    """
    ca = np.asarray(ca, dtype=bool)
    cb = np.asarray(cb, dtype=bool)
    if ca.shape[-1:] != cb.shape[-1:]:
        raise ValueError(f"contact states need the same number of feet, got {ca.shape} and {cb.shape}")
    return np.count_nonzero(ca != cb, axis=-1).astype(float)


# -- distance matrices ----------------------------------------------------------------------

#: The metrics :func:`distance_matrix` knows, with the options each takes.
METRICS = {
    "joint_angles": "joints=None, weights=None: sum over joints of w_j theta_j^2 (rad^2)",
    "weighted_joint_angles": "joints=None, scheme='subtree': joint_angles with joint_weights(skeleton, scheme)",
    "root": "weights=None: root height, pitch and roll (root_distance)",
    "point_cloud": "joints=None, weights=None: Kovar & Gleicher over the window, one alignment per pair",
    "contacts": "height=0.06, speed=0.5, scale=None, min_duration=0.05, floor=None: feet whose contact state "
                "differs (foot_contacts)",
}

def _seconds_per_pair(metric, J, k):
    """Rough cost of one entry of the matrix, measured on a 2-core machine (benchmarks/).

    Used only to decide whether a progress bar is worth showing: deterministic, so the
    same call shows the same output every time.
    """
    if metric in ("joint_angles", "weighted_joint_angles"):
        return 4.5e-9 * J + 2e-9 * k
    if metric == "root":
        return 5e-8 + 2e-9 * k
    if metric == "point_cloud":
        return 4e-8 + 3e-9 * k
    return 1e-8 + 2e-9 * k


def _window_sum(C, k, v, n_rows, n_cols):
    """``sum_t v_t C[t:t+n_rows, t:t+n_cols]``: the per-frame matrix summed along diagonals."""
    out = v[0] * C[:n_rows, :n_cols]
    for t in range(1, k):            # a loop over the window's frames, not over pairs
        out = out + v[t] * C[t:t + n_rows, t:t + n_cols]
    return out


def _pair_joint_angles(fa, fb, w):
    """sum_j w_j theta_j^2 for every pair of frames, from quaternion dot products (GEMMs)."""
    qa, qb = fa, fb                                                   # (na, J, 4), (nb, J, 4)
    d = np.matmul(qa.transpose(1, 0, 2), qb.transpose(1, 2, 0))     # (J, na, nb)
    np.abs(d, out=d)
    np.minimum(d, 1.0, out=d)
    th = np.arccos(d, out=d)
    th *= 2.0
    th *= th
    return np.einsum("jab,j->ab", th, w)


def _pair_root(fa, fb, w):
    d = fa[:, None, :] - fb[None, :, :]
    d[..., 1:] = _R.wrap_angle(d[..., 1:])
    return np.einsum("abk,k->ab", d * d, w)


def _pair_contacts(fa, fb, _):
    return fa @ (1.0 - fb).T + (1.0 - fa) @ fb.T


def _frame_features(clip, metric, options):
    """Per-frame features of one clip and the pair kernel's extra argument."""
    if metric in ("joint_angles", "weighted_joint_angles"):
        if not isinstance(clip, Motion):
            raise TypeError(f"the {metric!r} metric needs Motions, got {type(clip).__name__}")
        joints = options.get("joints")
        Rs = joint_rotations(clip, joints)
        q = _R.quaternion_from_matrix(Rs, check=False)
        if metric == "joint_angles":
            w = _joint_weight_vector(options.get("weights"), Rs.shape[1])
        else:
            w = joint_weights(clip.skeleton, options.get("scheme", "subtree"), joints)
        return q, w
    if metric == "root":
        if not isinstance(clip, Motion):
            raise TypeError(f"the 'root' metric needs Motions, got {type(clip).__name__}")
        return root_features(clip), _root_weight_vector(options.get("weights"))
    if metric == "contacts":
        c = foot_contacts(clip, options.get("height", 0.06), options.get("speed", 0.5), options.get("scale"),
                          min_duration=options.get("min_duration", 0.05), floor=options.get("floor"))
        return c.astype(float), None
    raise AssertionError(metric)  # pragma: no cover


_PAIR = {"joint_angles": _pair_joint_angles, "weighted_joint_angles": _pair_joint_angles, "root": _pair_root,
         "contacts": _pair_contacts}

_OPTIONS = {"joint_angles": {"joints", "weights"}, "weighted_joint_angles": {"joints", "scheme"},
            "root": {"weights"}, "point_cloud": {"joints", "weights"},
            "contacts": {"height", "speed", "scale", "min_duration", "floor"}}


def _point_cloud_setup(clip, options):
    """Per-frame sums for the point-cloud metric: weighted coordinates and their squares."""
    joints = options.get("joints")
    P = _positions(clip, joints)
    u = _joint_weight_vector(options.get("weights"), P.shape[1])
    if not np.any(u > 0):
        raise ValueError("weights must not all be zero")
    return P, u


def distance_matrix(a, b=None, metric="point_cloud", window=1, progress=None, frame_weights=None, **options):
    r"""Distances between every window of clip ``a`` and every window of clip ``b``.

    ``D[i, j]`` compares frames ``i .. i+window-1`` of ``a`` with frames
    ``j .. j+window-1`` of ``b``: for ``"point_cloud"`` as one cloud of
    ``window * J`` points with a single floor alignment (Kovar & Gleicher), for the
    other metrics as the (``frame_weights``-weighted) sum of the per-frame distances.

    No Python loop runs over pairs. The per-frame metrics are a few matrix products
    and element-wise operations per block of rows. The point-cloud metric uses the
    structure of the closed form: with weighted sums :math:`\bar x_i` over window
    :math:`i`, its minimum is

    .. math::
        D_{ij} = E^a_i + E^b_j - 2 Y_{ij} - 2\sqrt{A_{ij}^2 + B_{ij}^2},\qquad
        E_i = \sum w (x^2 + y^2 + z^2) - \frac{\bar x_i^2 + \bar z_i^2}{W}

    with :math:`Y_{ij} = \sum w\, y\, y'`, and :math:`A_{ij}`, :math:`B_{ij}` of
    :func:`point_cloud_alignment`. Every cross term
    :math:`\sum_t v_t \sum_m u_m x_{i+t,m}\, z'_{j+t,m}` is a matrix product over the
    joints (one GEMM per term for all pairs of frames) followed by a sum along the
    diagonals over the ``window`` offsets, so the whole matrix costs a few GEMMs.

    Parameters
    ----------
    a, b : Motion (or FKResult / (F, J, 3) positions for "point_cloud" and FKResult for "contacts")
        ``b`` defaults to ``a``.
    metric : str
        One of :data:`METRICS` (keys), with its options as keyword arguments:
        ``joints``, ``weights`` (joint weights (J,), or (3,) for ``"root"``), ``scheme``,
        ``height``, ``speed``, ``scale``, ``min_duration``, ``floor``.
    window : int
        Frames per window (default 1: single frames).
    progress : bool, optional
        Show a progress bar (``tqdm.auto``: a widget in a notebook, text on stderr
        elsewhere). Default: only when the computation is expected to take more than a
        second (decided from the sizes, so the same call behaves the same every time).
    frame_weights : array_like (window,), optional
        Weights of the window's frames (default 1 each).
    **options
        The options of ``metric`` (see :data:`METRICS`), passed to the per-frame features
        (:func:`joint_rotations`, :func:`joint_weights`, :func:`foot_contacts`) or to the
        point-cloud sums.

    Returns
    -------
    ndarray, shape (Fa - window + 1, Fb - window + 1)
        ``D[i, j]``, in the units of the metric.

    Raises
    ------
    ValueError
        For an unknown metric, a bad window or frame weights, or clips that do not match.
    TypeError
        For an option the metric does not take, or a clip of the wrong type.
    """
    if metric not in METRICS:
        raise ValueError(f"metric must be one of {', '.join(METRICS)}, got {metric!r}")
    bad = set(options) - _OPTIONS[metric]
    if bad:
        raise TypeError(f"metric {metric!r} takes the options {sorted(_OPTIONS[metric])}, "
                        f"not {sorted(bad)[0]!r}")
    b = a if b is None else b
    if metric == "point_cloud":
        Pa, u = _point_cloud_setup(a, options)
        Pb, _ = _point_cloud_setup(b, options)
        if Pa.shape[1] != Pb.shape[1]:
            raise ValueError(f"the clips have different numbers of joints ({Pa.shape[1]} and {Pb.shape[1]})")
        Fa, Fb = Pa.shape[0], Pb.shape[0]
    else:
        fa, extra = _frame_features(a, metric, options)
        fb, _ = _frame_features(b, metric, options)
        if fa.shape[1:] != fb.shape[1:]:
            raise ValueError(f"the clips' features do not match ({fa.shape[1:]} and {fb.shape[1:]}): "
                             "same skeleton and joints needed")
        Fa, Fb = fa.shape[0], fb.shape[0]
    k = _check_window(window, min(Fa, Fb))
    v = np.ones(k) if frame_weights is None else as_float(frame_weights)
    if v.shape != (k,) or np.any(v < 0) or np.any(~np.isfinite(v)):
        raise ValueError(f"frame_weights must be {k} non-negative numbers (one per frame of the window)")
    Na, Nb = Fa - k + 1, Fb - k + 1

    # rows per block: keep the temporaries near 16 MB
    J = fa.shape[1] if metric in ("joint_angles", "weighted_joint_angles") else 1
    rows = int(max(8, min(Na, 2_000_000 // max(Fb * max(J, 4), 1))))
    starts = list(range(0, Na, rows))
    show = (Na * Nb * _seconds_per_pair(metric, J, k) > 1.0) if progress is None else bool(progress)
    bar = tqdm(total=len(starts), desc=f"{metric} {Na}x{Nb}", unit="block") if show else None
    D = np.empty((Na, Nb))
    try:
        if metric == "point_cloud":
            _point_cloud_blocks(Pa, Pb, u, v, k, D, starts, rows, bar)
        else:
            pair = _PAIR[metric]
            for r0 in starts:          # blocks of rows, each vectorised over all pairs
                r1 = min(r0 + rows, Na)
                C = pair(fa[r0:r1 + k - 1], fb, extra)
                D[r0:r1] = _window_sum(C, k, v, r1 - r0, Nb)
                if bar:
                    bar.update(1)
    finally:
        if bar:
            bar.close()
    return D


def _point_cloud_blocks(Pa, Pb, u, v, k, D, starts, rows, bar):
    Na, Nb = D.shape
    W = v.sum() * u.sum()
    # shift each clip on the floor by its own mean: the metric does not change (the
    # alignment absorbs any floor translation) and the sums below lose less to round-off
    def centred(P):
        P = P.copy()
        P[..., [0, 2]] -= np.average(P[..., [0, 2]].reshape(-1, 2), axis=0, weights=np.tile(u, P.shape[0]))
        return P

    Pa, Pb = centred(Pa), centred(Pb)

    def per_frame(P):
        x, y, z = P[..., 0], P[..., 1], P[..., 2]
        sx = x @ u
        sz = z @ u
        e = (x * x + y * y + z * z) @ u
        return sx, sz, e

    sxa, sza, ea = per_frame(Pa)
    sxb, szb, eb = per_frame(Pb)

    def wsum(s, n):          # window sums of a per-frame sequence, weighted by v
        return sum(v[t] * s[t:t + n] for t in range(k))

    Xa, Za, Ea = wsum(sxa, Na), wsum(sza, Na), wsum(ea, Na)
    Xb, Zb, Eb = wsum(sxb, Nb), wsum(szb, Nb), wsum(eb, Nb)
    Ea = Ea - (Xa * Xa + Za * Za) / W
    Eb = Eb - (Xb * Xb + Zb * Zb) / W
    su = np.sqrt(u)
    XZa = np.concatenate([Pa[..., 0] * su, Pa[..., 2] * su], axis=1)           # (Fa, 2J)
    XZb = np.concatenate([Pb[..., 0] * su, Pb[..., 2] * su], axis=1)
    ZXb = np.concatenate([Pb[..., 2] * su, -Pb[..., 0] * su], axis=1)          # (z', -x')
    Ya = Pa[..., 1] * su
    Yb = Pb[..., 1] * su
    for r0 in starts:
        r1 = min(r0 + rows, Na)
        sl = slice(r0, r1 + k - 1)
        B = _window_sum(XZa[sl] @ XZb.T, k, v, r1 - r0, Nb)     # sum w (x x' + z z')
        A = _window_sum(XZa[sl] @ ZXb.T, k, v, r1 - r0, Nb)     # sum w (x z' - x' z)
        Y = _window_sum(Ya[sl] @ Yb.T, k, v, r1 - r0, Nb)       # sum w y y'
        xa, za = Xa[r0:r1, None], Za[r0:r1, None]
        A -= (xa * Zb[None, :] - Xb[None, :] * za) / W
        B -= (xa * Xb[None, :] + za * Zb[None, :]) / W
        blk = Ea[r0:r1, None] + Eb[None, :] - 2.0 * Y - 2.0 * np.sqrt(A * A + B * B)
        np.maximum(blk, 0.0, out=blk)                          # round-off below the true minimum 0
        D[r0:r1] = blk
        if bar:
            bar.update(1)


# -- transition candidates ------------------------------------------------------------------

class TransitionCandidates(NamedTuple):
    """Local minima of a distance matrix, best first: frame ``i`` of ``a`` to frame ``j`` of ``b``.

    Attributes
    ----------
    i, j : ndarray of int, shape (n,)
        Row and column of each candidate.
    distance : ndarray, shape (n,)
        ``D[i, j]``, ascending.
    """

    i: np.ndarray
    j: np.ndarray
    distance: np.ndarray

    def __len__(self):
        return int(self.distance.shape[0])


def _sliding_min(D, r, axis):
    pad = [(0, 0), (0, 0)]
    pad[axis] = (r, r)
    Dp = np.pad(D, pad, constant_values=np.inf)
    return np.lib.stride_tricks.sliding_window_view(Dp, 2 * r + 1, axis=axis).min(axis=-1)


def transition_candidates(D, threshold, radius=5, band=0):
    """Local minima of a distance matrix below ``threshold``: where to cut from one clip to another.

    A pair ``(i, j)`` is a candidate when ``D[i, j] < threshold`` and no entry within
    ``radius`` rows and columns is smaller (2-D non-minimum suppression over a
    ``(2 radius + 1)^2`` neighbourhood). On a plateau of equal minima a candidate is
    dropped when an equal one earlier in row-major order lies in its neighbourhood, so a
    connected plateau (the zero diagonal of a clip against itself) gives one candidate.

    Parameters
    ----------
    D : array_like, shape (Na, Nb)
        A distance matrix (for example from :func:`distance_matrix`); NaN counts as infinite.
    threshold : float
        Only entries below it are candidates.
    radius : int, default 5
        Half-size of the neighbourhood (frames).
    band : int, default 0
        Ignore pairs with ``|i - j| < band`` (use it for a clip against itself, whose
        diagonal is trivially 0).

    Returns
    -------
    TransitionCandidates
        Arrays ``i``, ``j``, ``distance``, sorted by distance (ties by ``i``, then ``j``).

    Raises
    ------
    ValueError
        If ``D`` is not 2-D or ``radius`` is not a non-negative whole number.
    """
    D = as_float(D)
    if D.ndim != 2:
        raise ValueError(f"D must be a 2-D distance matrix, got shape {D.shape}")
    r = int(radius)
    if r != radius or r < 0:
        raise ValueError(f"radius must be a non-negative whole number, got {radius!r}")
    Dc = np.where(np.isnan(D), np.inf, D)
    mn = _sliding_min(_sliding_min(Dc, r, 0), r, 1) if r else Dc
    ok = (Dc <= mn) & (Dc < threshold)
    if band:
        ii, jj = np.indices(D.shape)
        ok &= np.abs(ii - jj) >= band
    i, j = np.nonzero(ok)
    d = Dc[i, j]
    if i.size > 1 and r:
        # plateaus: of candidates with the same value within the neighbourhood keep the
        # first in row-major order (only values that occur more than once are checked)
        vals, inverse, counts = np.unique(d, return_inverse=True, return_counts=True)
        tied = np.flatnonzero(counts[inverse] > 1)                  # row-major, as nonzero() gives
        if tied.size:
            ti, tj, td = i[tied], j[tied], d[tied]
            same = (td[:, None] == td[None, :]) & (np.abs(ti[:, None] - ti[None, :]) <= r) & \
                (np.abs(tj[:, None] - tj[None, :]) <= r)
            drop = np.any(same & np.tri(tied.size, k=-1, dtype=bool), axis=1)
            keep = np.ones(i.size, dtype=bool)
            keep[tied[drop]] = False
            i, j, d = i[keep], j[keep], d[keep]
    order = np.lexsort((j, i, d))
    return TransitionCandidates(i[order], j[order], d[order])
