r"""Washing out yaw: the heading of a character and the rest of its orientation.

The heading (yaw) is a rotation about the world's vertical axis **+y** (motion capture is
y up; the rest pose faces +z). A root orientation ``R`` is split as

.. math:: R = R_y(\psi)\, R_\text{rest}

where :math:`\psi` is the heading and :math:`R_\text{rest}` the roll and pitch that stay
with the pose. Three definitions are provided (``method=``); use one consistently:

``"yxz"`` (default; ``"euler"`` is accepted as its old name)
    Yaw first, then pitch, then roll: :math:`R = R_y(\psi) R_x(\theta) R_z(\phi)`
    (intrinsic ``"YXZ"``). :math:`\psi` is the direction of the body's forward axis +z
    projected onto the floor. Singular when that axis is vertical
    (:math:`|R_{12}| = 1`: lying prone or supine, mid-somersault); the heading jumps by
    180 deg when the pitch passes 90 deg.
``"yzx"``
    The lecture slide's literal "yaw, roll, pitch": :math:`R = R_y(\psi) R_z(\phi) R_x(\theta)`
    (intrinsic ``"YZX"``). :math:`\psi` is the direction of the body's left axis +x on the
    floor, turned by 90 deg. Singular when that axis is vertical (:math:`|R_{10}| = 1`:
    lying on one side, mid-cartwheel).
``"swing-twist"``
    The twist of the quaternion about +y (:func:`twist_yaw`); the remainder (the swing)
    has a horizontal axis. Undefined when :math:`q_w = q_y = 0` (a half turn about a
    horizontal axis: upside down) and ill-conditioned near it.

Angles are radians; headings are wrapped to ``(-pi, pi]`` by :func:`wrap` (the same
function as :func:`kinlab.rotations.wrap_angle`). The raw AMC
``ry`` is *not* the heading: with CMU's ``M = R_z R_y R_x`` it is the middle Euler angle;
a pure 150 deg heading is stored as ``(rx, ry, rz) = (180, 30, 180)``.

Washing out yaw (assignment 2): :func:`wash` turns a clip into per-frame *changes* of
heading and of floor position, the latter expressed in the previous frame's heading frame,
plus what does not depend on the heading (root height, the remainder rotation, every other
joint). :func:`reanimate_root` and :func:`reanimate` integrate them again from any start
heading and position; :func:`splice` continues one clip with another. With
:math:`\psi_k` the heading of frame :math:`k` and :math:`p_k = (x_k, z_k)` the root on the
floor:

.. math::
    \Delta\psi_k = \operatorname{wrap}(\psi_k - \psi_{k-1}), \qquad
    d_k = R_y(-\psi_{k-1})\,(p_k - p_{k-1})

    \psi'_k = \psi'_{k-1} + \Delta\psi_k, \qquad
    p'_k = p'_{k-1} + R_y(\psi'_{k-1})\, d_k, \qquad
    G'_k = R_y(\psi'_k)\, R_{\text{rest},k}

where ``R_y(psi)`` acts on ``(x, z)`` as ``(x cos psi + z sin psi, -x sin psi + z cos psi)``.
Because the deltas telescope, any yaw definition plays the clip back exactly; the
definition (and its singularities) matters for what you *do* with the deltas.

Students write these functions themselves in notebook 10 (they are marked with
:func:`kinlab._assignment.assignment`): the student edition ships them as stubs, and an
exercise checker refuses an answer that calls them. What the student edition keeps is
what the notebooks give: :class:`WashedMotion` (the container a wash returns; its
:meth:`~WashedMotion.heading` sums the deltas with :func:`integrate_heading`, a stub
there), :func:`wrap`, :func:`twist_yaw`, :func:`swing_twist`, :func:`rest_angles`,
:func:`rotate_xz` and :func:`root_transform` (notebooks 03 and 11 and :mod:`kinlab.metrics`
use them), and :func:`wash_report`, which measures the student's own wash and re-animation.
"""

from __future__ import annotations

import dataclasses
import warnings
from dataclasses import dataclass
from typing import Callable, Optional

import numpy as np

from . import quaternions as _Q
from . import rotations as _R
from ._array import as_float, check_last
from ._assignment import assignment
from .mocap import Motion, forward_kinematics
from .mocap import root_layout as _mocap_root_layout
from .mocap import root_transform as _mocap_root_transform
from .mocap.fk import axis_matrix
from .mocap.skeleton import header_degrees
from .rotations import wrap_angle as wrap
from .transforms import rotation_y

__all__ = ["wrap", "YAW_METHODS", "yaw_of", "twist_yaw", "yaw_roll_pitch", "split_yaw", "swing_twist",
           "rest_angles", "yaw_deltas", "rotate_xz", "heading_deltas", "integrate_heading", "root_transform",
           "root_channels", "WashedMotion", "wash", "reanimate_root", "reanimate", "splice", "WashReport",
           "wash_report"]

#: The yaw definitions (see the module docstring).
YAW_METHODS = ("yxz", "yzx", "swing-twist")


def _method(method):
    if method == "euler":
        return "yxz"
    if method not in YAW_METHODS:
        raise ValueError(f"method must be one of {YAW_METHODS}, got {method!r}")
    return method


# -- the heading of one rotation ----------------------------------------------------------------

def twist_yaw(R):
    r"""Swing-twist heading of rotations ``(..., 3, 3)``: :math:`\psi = 2\operatorname{atan2}(q_y, q_w)`.

    The angle of the twist about +y in ``q = twist * swing`` (:func:`swing_twist`),
    wrapped to ``(-pi, pi]``. Undefined for a half turn about a horizontal axis.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices (not checked).

    Returns
    -------
    ndarray, shape (...)
        Heading in radians, in ``(-pi, pi]``.
    """
    q = _R.quaternion_from_matrix(check_last(as_float(R), (3, 3), "R"), check=False)
    return wrap(2.0 * np.arctan2(q[..., 2], q[..., 0]))


@assignment(10, 1, "the heading of a root matrix")
def yaw_of(R, method="yxz", check=True):
    """Heading angle about +y of rotation matrices ``(..., 3, 3)``; shape ``(...)``.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Root rotations (world from body).
    method : {"yxz", "yzx", "swing-twist"}, default "yxz"
        The yaw definition (module docstring); ``"euler"`` is accepted for ``"yxz"``.
    check : bool, default True
        Refuse matrices that are not rotations (``ValueError``, see
        :func:`kinlab.rotations.check_rotation_matrix`; its tolerance, 1e-6, passes
        the round-off of matrices built from AMC channels): a reflection or a scaled
        matrix would give a plausible angle that is no heading. ``False`` skips the test.

    Returns
    -------
    ndarray, shape (...)
        Radians in ``(-pi, pi]``.

    Raises
    ------
    ValueError
        For an unknown ``method``, a wrong shape, or (with ``check``) a matrix that is
        not a rotation.
    """
    method = _method(method)
    R = check_last(as_float(R), (3, 3), "R")
    if check:
        _R.check_rotation_matrix(R)
    if method == "yxz":
        return np.arctan2(R[..., 0, 2], R[..., 2, 2])
    if method == "yzx":
        return yaw_roll_pitch(R)[0]
    return twist_yaw(R)


@assignment(10, 2, "yaw, roll, pitch: the Y-Z-X decomposition")
def yaw_roll_pitch(R):
    r"""The slide's "yaw, roll, pitch": :math:`R = R_y(\psi)\,R_z(\phi)\,R_x(\theta)`.

    Yaw about the world's vertical axis first (outermost), then roll about the body's
    forward axis, then pitch about its left axis. At the lock (the body's x axis
    vertical, a roll of +-90 deg) only a combination of yaw and pitch is defined: pitch 0
    is chosen, and the angles still rebuild ``R``.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Root rotations (world from body); not checked for being rotations.

    Returns
    -------
    yaw : ndarray, shape (...)
        Heading about the world's +y, radians.
    roll : ndarray, shape (...)
        Rotation about the body's forward axis z, radians in ``[-pi/2, pi/2]``.
    pitch : ndarray, shape (...)
        Rotation about the body's left axis x, radians (0 at the lock).

    Raises
    ------
    ValueError
        If ``R`` does not have shape ``(..., 3, 3)``.
    """
    # psi = atan2(-R20, R00), phi = asin(R10), theta = atan2(-R12, R11); at |R10| = 1 the
    # intrinsic "YZX" decomposition of kinlab.rotations sets the third angle to 0.
    R = check_last(as_float(R), (3, 3), "R")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", _R.GimbalLockWarning)   # the lock is documented above
        a = _R.euler_from_matrix(R, "YZX")
    return a[..., 0], a[..., 1], a[..., 2]


@assignment(10, 3, "washing a whole clip")
def split_yaw(R, method="yxz"):
    r"""Split rotations into heading and remainder: ``R = R_y(yaw) @ rest``.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Root rotations (world from body); checked for being rotations, as in :func:`yaw_of`.
    method : {"yxz", "yzx", "swing-twist"}, default "yxz"
        The yaw definition (module docstring).

    Returns
    -------
    yaw : ndarray, shape (...)
        The heading of :func:`yaw_of`, radians in ``(-pi, pi]``.
    rest : ndarray, shape (..., 3, 3)
        :math:`R_y(-\psi) R`: for ``"yxz"`` it is :math:`R_x(\theta) R_z(\phi)` (its
        forward axis has no sideways component), for ``"yzx"`` :math:`R_z(\phi) R_x(\theta)`,
        for ``"swing-twist"`` a rotation about a horizontal axis.
    """
    yaw = yaw_of(R, method)
    return yaw, rotation_y(-yaw) @ as_float(R)


def swing_twist(q, axis=(0.0, 1.0, 0.0)):
    r"""Twist about ``axis`` and the swing: ``q = twist * swing`` (swing first, then twist).

    The twist is the projection of ``q`` onto rotations about ``axis``:
    :math:`\text{twist} = \text{normalise}([q_w, (q_v\cdot a)\,a])`; the swing is
    :math:`\text{twist}^{-1} q`, a rotation about an axis perpendicular to ``axis``.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Unit quaternions.
    axis : array_like, shape (3,), default (0, 1, 0)
        Twist axis (+y by default); normalised here.

    Returns
    -------
    twist : ndarray, shape (..., 4)
        Unit quaternions ``[s, x, y, z]`` of rotations about ``axis``.
    swing : ndarray, shape (..., 4)
        Unit quaternions of rotations about axes perpendicular to ``axis``.

    Raises
    ------
    ValueError
        Where the twist is undefined (``q_w = 0`` and ``q_v . axis = 0``: a half turn
        about an axis perpendicular to ``axis``).
    """
    q = _Q.check_unit(check_last(as_float(q), (4,), "q"))
    a = np.asarray(axis, dtype=float)
    a = a / np.linalg.norm(a)
    p = np.einsum("...i,i->...", q[..., 1:], a)
    tw = np.concatenate([q[..., :1], p[..., None] * a], axis=-1)
    n = _Q.norm(tw)
    if np.any(n < 1e-12):
        raise ValueError("swing_twist: the twist is undefined for a half turn about an axis"
                         " perpendicular to the twist axis (q_w = 0 and q_v . axis = 0)")
    tw = tw / n[..., None]
    return tw, _Q.multiply(_Q.conjugate(tw), q)


def rest_angles(rest, method="yxz"):
    r"""Yaw-free parameters ``(..., 2)`` (radians) of remainder rotations from :func:`split_yaw`.

    The remainder keeps the same second row as the rotation it came from (a turn about
    +y does not change the y row), so for ``"yxz"`` these angles need no heading at all.

    Parameters
    ----------
    rest : array_like, shape (..., 3, 3)
        Remainder rotations (the ``rest`` of :func:`split_yaw` with the same ``method``).
    method : {"yxz", "swing-twist"}, default "yxz"
        ``"yxz"``: ``(pitch, roll)`` with :math:`R_\text{rest} = R_x(\theta) R_z(\phi)`
        (:math:`\theta = \operatorname{asin}(-R_{12})`, :math:`\phi = \operatorname{atan2}(R_{10}, R_{11})`);
        ``"swing-twist"``: the swing's rotation vector ``(w_x, w_z)`` (its y part is 0).
        For ``"yzx"`` use :func:`yaw_roll_pitch`.

    Returns
    -------
    ndarray, shape (..., 2)
        ``(pitch, roll)`` or ``(w_x, w_z)``, radians.

    Raises
    ------
    ValueError
        For ``method="yzx"`` or an unknown method.
    """
    method = _method(method)
    rest = check_last(as_float(rest), (3, 3), "rest")
    if method == "yxz":
        theta = np.arcsin(np.clip(-rest[..., 1, 2], -1.0, 1.0))
        phi = np.arctan2(rest[..., 1, 0], rest[..., 1, 1])
        return np.stack([theta, phi], axis=-1)
    if method == "yzx":
        raise ValueError("rest_angles: for the 'yzx' decomposition use yaw_roll_pitch (roll, pitch)")
    w = _R.rotation_vector_from_matrix(rest, check=False)
    return w[..., [0, 2]]


# -- washing out yaw: deltas and their integration ------------------------------------------

@assignment(10, 3, "washing a whole clip")
def yaw_deltas(yaw):
    """Frame-to-frame heading changes ``wrap(yaw[k] - yaw[k-1])``, shape ``(..., F-1)``.

    Wrapping matters for anything that operates on the deltas (scaling, filtering):
    an unwrapped step across +-180 deg reads as almost a full turn.

    Parameters
    ----------
    yaw : array_like, shape (..., F)
        Headings of F frames along the last axis, radians (wrapped or not).

    Returns
    -------
    ndarray, shape (..., F-1)
        Entry ``k-1`` is the change from frame ``k-1`` to frame ``k``, radians in
        ``(-pi, pi]``.
    """
    yaw = as_float(yaw)
    return wrap(np.diff(yaw, axis=-1))


def rotate_xz(psi, xz):
    r"""Apply :math:`R_y(\psi)` to floor vectors: ``(x, z) -> (x cos psi + z sin psi, -x sin psi + z cos psi)``.

    Parameters
    ----------
    psi : array_like, shape (...)
        Angles about +y, radians.
    xz : array_like, shape (..., 2)
        Vectors on the floor, ``(x, z)``; leading dimensions broadcast with ``psi``.

    Returns
    -------
    ndarray, shape (..., 2)
        The rotated vectors ``(x, z)``.
    """
    psi = as_float(psi)
    xz = check_last(as_float(xz), (2,), "xz")
    c, s = np.cos(psi), np.sin(psi)
    x, z = xz[..., 0], xz[..., 1]
    return np.stack([c * x + s * z, -s * x + c * z], axis=-1)


@assignment(10, 3, "washing a whole clip")
def heading_deltas(yaw, xz):
    r"""Per-frame heading change and floor step in the previous frame's heading frame.

    .. math:: \Delta\psi_k = \operatorname{wrap}(\psi_k - \psi_{k-1}), \qquad
              d_k = R_y(-\psi_{k-1})\,(p_k - p_{k-1}),\quad k = 1, \dots, F-1

    Parameters
    ----------
    yaw : array_like, shape (F,)
        Heading of every frame, radians (wrapped or not).
    xz : array_like, shape (F, 2)
        Root position on the floor, ``(x, z)``.

    Returns
    -------
    delta_yaw : ndarray, shape (F-1,)
        Wrapped to ``(-pi, pi]``; entry ``k-1`` is the change from frame ``k-1`` to ``k``.
    delta_xz : ndarray, shape (F-1, 2)
        The step ``(sideways, forward)`` as the character saw it at frame ``k-1``: its
        second component is along the heading, its first to the character's left
        (+x in the rest pose).

    Raises
    ------
    ValueError
        If the shapes are not ``(F,)`` and ``(F, 2)``.
    """
    yaw = as_float(yaw)
    xz = check_last(as_float(xz), (2,), "xz")
    if yaw.ndim != 1 or xz.shape != yaw.shape + (2,):
        raise ValueError(f"yaw must have shape (F,) and xz shape (F, 2), got {yaw.shape} and {xz.shape}")
    return yaw_deltas(yaw), rotate_xz(-yaw[:-1], np.diff(xz, axis=0))


@assignment(10, 4, "re-animating a whole clip")
def integrate_heading(delta_yaw, delta_xz, start_yaw=0.0, start_xz=(0.0, 0.0)):
    r"""Undo :func:`heading_deltas` from any start: the re-animation recurrences, without a loop.

    :math:`\psi'_k = \psi'_0 + \sum_{j \le k} \Delta\psi_j` (a cumulative sum) and
    :math:`p'_k = p'_0 + \sum_{j \le k} R_y(\psi'_{j-1})\, d_j` (each step rotated by the
    integrated heading of the frame before it, then a cumulative sum).

    Parameters
    ----------
    delta_yaw : array_like, shape (F-1,)
        Heading changes, radians, as :func:`heading_deltas` returns them.
    delta_xz : array_like, shape (F-1, 2)
        Floor steps in the previous frame's heading frame, as :func:`heading_deltas`
        returns them.
    start_yaw : float, default 0.0
        Heading of the first frame, radians.
    start_xz : array_like, shape (2,), default (0, 0)
        Floor position ``(x, z)`` of the first frame.

    Returns
    -------
    yaw : ndarray, shape (F,)
        Integrated heading, *not* wrapped (it keeps counting turns).
    xz : ndarray, shape (F, 2)
        Integrated floor path ``(x, z)``; ``xz[0]`` is ``start_xz``.

    Raises
    ------
    ValueError
        If the shapes are not ``(F-1,)`` and ``(F-1, 2)``, or ``start_xz`` is not ``(2,)``.
    """
    dy = as_float(delta_yaw)
    dxz = check_last(as_float(delta_xz), (2,), "delta_xz")
    if dy.ndim != 1 or dxz.shape != dy.shape + (2,):
        raise ValueError(f"delta_yaw must have shape (F-1,) and delta_xz shape (F-1, 2), "
                         f"got {dy.shape} and {dxz.shape}")
    start_xz = _floor_point(start_xz)
    yaw = float(start_yaw) + np.concatenate([[0.0], np.cumsum(dy)])
    steps = rotate_xz(yaw[:-1], dxz)
    xz = start_xz + np.concatenate([np.zeros((1, 2)), np.cumsum(steps, axis=0)])
    return yaw, xz


def _floor_point(p):
    p = np.asarray(p, dtype=float)
    if p.shape != (2,):
        raise ValueError(f"start_xz must be a floor position (x, z), got shape {p.shape}")
    return p


# -- the root of a clip ---------------------------------------------------------------------

def _six_channel_layout(skeleton):
    """The root's Euler sequence and columns; refuses roots that a wash cannot write back."""
    seq, rot_cols, trans = _mocap_root_layout(skeleton)
    if any(c is None for c in rot_cols) or len(trans) != 3:
        raise ValueError(f"washing out yaw needs a root with all six channels (TX TY TZ and three rotations), "
                         f"this skeleton's root has 'order {' '.join(skeleton.root.order)}'")
    return seq, rot_cols, [trans["TX"], trans["TY"], trans["TZ"]]


def root_transform(motion):
    """World position ``(F, 3)`` and rotation ``G (F, 3, 3)`` of the root of every frame.

    :func:`kinlab.mocap.root_transform` of ``motion.skeleton`` and ``motion`` (the
    channels in the ASF root's ``order``, ``G = O M`` with ``O`` from ``orientation``;
    CMU: ``M = R_z R_y R_x``), the same as ``forward_kinematics(...)["root"]`` and
    ``.rotations["root"]`` without the other bones.

    Parameters
    ----------
    motion : Motion
        A clip of F frames (its ``skeleton`` gives the root's layout).

    Returns
    -------
    position : ndarray, shape (F, 3)
        Root position in the world, raw length units.
    rotation : ndarray, shape (F, 3, 3)
        Root rotation ``G`` (world from body).

    Raises
    ------
    TypeError
        If ``motion`` is not a :class:`kinlab.mocap.Motion`.
    """
    if not isinstance(motion, Motion):
        raise TypeError(f"motion must be a kinlab.mocap.Motion (from read_amc), got {type(motion).__name__}")
    return _mocap_root_transform(motion.skeleton, motion)


@assignment(10, 5, "back to the root's AMC channels")
def root_channels(skeleton, position, rotation, degrees=True):
    """The AMC root channels ``(F, 6)`` (in the ASF root's ``order``) of world transforms.

    The inverse of :func:`root_transform`: the rotation (after undoing the root's
    ``orientation``) as the three Euler angles of the root's ``order`` (CMU: ``RX RY RZ``,
    ``M = R_z(RZ) R_y(RY) R_x(RX)``), the position minus the root's ``position`` offset,
    each in its column of ``order``. Angles come back wrapped (first and third in
    ``(-180, 180]``, the middle one in ``[-90, 90]``), so they may differ from the numbers
    in a file by whole turns or by the other Euler solution; the matrices agree to
    round-off, including at gimbal lock (``|RY| = 90``, where only a combination of
    ``RX`` and ``RZ`` is defined and ``RZ = 0`` is chosen).

    Parameters
    ----------
    skeleton : Skeleton
        The clip's skeleton; its root's ``order`` gives the Euler sequence and the column of
        each channel, its ``position`` and ``orientation`` the offsets.
    position : array_like, shape (F, 3)
        Root world positions, raw length units.
    rotation : array_like, shape (F, 3, 3)
        Root world rotations ``G``.
    degrees : bool, default True
        Angles in degrees (AMC files) or radians.

    Returns
    -------
    ndarray, shape (F, 6)
        The six root values of every frame, in the columns of the root's ``order``.

    Raises
    ------
    ValueError
        If the root does not have all six channels, or the shapes are wrong.
    """
    # CMU: RY = asin(-M20), RX = atan2(M21, M22), RZ = atan2(M10, M00); at |M20| = 1
    # kinlab.rotations.euler_from_matrix sets the third angle (RZ) to 0.
    seq, rot_cols, trans_cols = _six_channel_layout(skeleton)
    P = check_last(as_float(position), (3,), "position")
    G = check_last(as_float(rotation), (3, 3), "rotation")
    rt = skeleton.root
    M = G if not np.any(rt.orientation != 0) else np.matmul(axis_matrix(rt.orientation, rt.axis, skeleton.degrees).T, G)
    with warnings.catch_warnings():
        # root matrices at gimbal lock are expected (a pitch of 90 deg in a flip): the
        # angles still rebuild the matrix exactly, which is all that is needed here
        warnings.simplefilter("ignore", _R.GimbalLockWarning)
        ang = _R.euler_from_matrix(M, seq, degrees=degrees)
    out = np.empty(P.shape[:-1] + (6,))
    out[..., rot_cols] = ang
    out[..., trans_cols] = P - rt.position
    return out


@dataclass(eq=False)
class WashedMotion:
    """A clip with its heading washed out (what :func:`wash` returns; :func:`reanimate` undoes it).

    Build one from the seven fields below; everything else (skeleton, the other joints'
    channels, frame numbers, frame rate, header) comes from ``motion``. Shapes are
    checked when it is made.

    Attributes
    ----------
    motion : Motion
        The washed clip. Its root channels are not used again; its other channels are
        kept as they are.
    start_yaw : float
        Heading of the first frame, radians.
    start_xz : ndarray, shape (2,)
        Root position ``(x, z)`` on the floor in the first frame (raw ASF units).
    delta_yaw : ndarray, shape (F-1,)
        Heading change from frame ``k-1`` to frame ``k``, radians, wrapped to ``(-pi, pi]``.
    delta_xz : ndarray, shape (F-1, 2)
        The root's floor step from frame ``k-1`` to ``k`` in frame ``k-1``'s heading frame
        (``[1]`` forward along the heading, ``[0]`` to the character's left), raw units.
    height : ndarray, shape (F,)
        Root height (world y), kept absolute, raw units.
    rest : ndarray, shape (F, 3, 3)
        Remainder rotation ``R_y(-psi_k) G_k``: the roll and pitch of the root.
    method : str
        The yaw definition used (module docstring).
    """

    motion: Motion
    start_yaw: float
    start_xz: np.ndarray
    delta_yaw: np.ndarray
    delta_xz: np.ndarray
    height: np.ndarray
    rest: np.ndarray
    method: str = "yxz"

    def __post_init__(self):
        if not isinstance(self.motion, Motion):
            raise TypeError(f"WashedMotion.motion must be the washed Motion, got {type(self.motion).__name__}")
        F = self.motion.num_frames
        if F < 1:
            raise ValueError("the motion has no frames")
        if np.asarray(self.start_yaw).dtype.kind not in "biuf" or np.ndim(self.start_yaw) != 0:
            raise TypeError(f"WashedMotion.start_yaw must be one real angle, got {self.start_yaw!r}")
        self.start_yaw = float(self.start_yaw)
        shapes = {"start_xz": (2,), "delta_yaw": (F - 1,), "delta_xz": (F - 1, 2), "height": (F,),
                  "rest": (F, 3, 3)}
        for name, shape in shapes.items():
            raw = np.asarray(getattr(self, name))
            if raw.dtype.kind not in "biuf":
                raise TypeError(f"WashedMotion.{name} must hold real numbers, got {raw.dtype} values")
            value = raw.astype(float)
            if value.shape != shape:
                raise ValueError(f"WashedMotion.{name} must have shape {shape} for this {F}-frame clip, "
                                 f"got {value.shape}")
            if not np.all(np.isfinite(value)):
                raise ValueError(f"WashedMotion.{name} holds NaN or infinity")
            setattr(self, name, value)
        if not np.isfinite(self.start_yaw):
            raise ValueError("WashedMotion.start_yaw must be a finite angle")
        self.method = _method(self.method)

    @property
    def skeleton(self):
        """The clip's skeleton.

        Returns
        -------
        Skeleton
            ``motion.skeleton``.
        """
        return self.motion.skeleton

    @property
    def channels(self):
        """Every non-root channel ``{name: (F, n)}``, as in the AMC file (degrees).

        Returns
        -------
        dict of str to ndarray
            Bone name to its channels ``(F, n)``, the root left out.
        """
        return {k: v for k, v in self.motion.channels.items() if k != "root"}

    @property
    def frame_numbers(self) -> np.ndarray:
        """The clip's AMC frame numbers ``(F,)``.

        Returns
        -------
        ndarray of int, shape (F,)
            As in :attr:`motion`.
        """
        return self.motion.frame_numbers

    @property
    def fps(self) -> float:
        """The clip's frame rate, frames per second.

        Returns
        -------
        float
            As in :attr:`motion`.
        """
        return self.motion.fps

    @property
    def header(self):
        """The clip's AMC header lines.

        Returns
        -------
        tuple of str
            As in :attr:`motion`.
        """
        return self.motion.header

    @property
    def num_frames(self) -> int:
        """The number of frames F.

        Returns
        -------
        int
            ``len(height)``.
        """
        return int(self.height.shape[0])

    @property
    def rest_angles(self) -> np.ndarray:
        """``(F, 2)`` yaw-free angles of :attr:`rest` in radians.

        Returns
        -------
        ndarray, shape (F, 2)
            :func:`rest_angles` of :attr:`rest` with :attr:`method`; for ``"yzx"`` the
            ``(pitch, roll)`` of :func:`yaw_roll_pitch`.
        """
        if self.method == "yzx":
            _, roll, pitch = yaw_roll_pitch(self.rest)
            return np.stack([pitch, roll], axis=-1)
        return rest_angles(self.rest, self.method)

    @property
    def turn_rate(self) -> np.ndarray:
        """Heading change per second ``(F-1,)``, radians per second.

        Returns
        -------
        ndarray, shape (F-1,)
            ``delta_yaw * fps``.
        """
        return self.delta_yaw * self.fps

    def heading(self, start_yaw=None):
        """The integrated (unwrapped) heading ``(F,)`` from ``start_yaw`` (default: the original).

        The headings of :func:`integrate_heading` (part of notebook 10's Exercise 4: in the
        student edition, and for an answer inside a check, it is not available).

        Parameters
        ----------
        start_yaw : float, optional
            Heading of the first frame, radians; default :attr:`start_yaw`.

        Returns
        -------
        ndarray, shape (F,)
            Radians, not wrapped.
        """
        s = self.start_yaw if start_yaw is None else start_yaw
        return integrate_heading(self.delta_yaw, np.zeros_like(self.delta_xz), s)[0]

    def with_deltas(self, delta_yaw=None, delta_xz=None) -> "WashedMotion":
        """A copy with other deltas (for example a slower turn: ``w.with_deltas(0.5 * w.delta_yaw)``).

        Parameters
        ----------
        delta_yaw : array_like, shape (F-1,), optional
            New heading changes, radians; default: unchanged.
        delta_xz : array_like, shape (F-1, 2), optional
            New floor steps in the heading frame; default: unchanged.

        Returns
        -------
        WashedMotion
            The copy (the other fields shared with this one).

        Raises
        ------
        ValueError
            If a new delta does not keep its shape.
        """
        dy = self.delta_yaw if delta_yaw is None else np.asarray(delta_yaw, dtype=float)
        dxz = self.delta_xz if delta_xz is None else np.asarray(delta_xz, dtype=float)
        if dy.shape != self.delta_yaw.shape or dxz.shape != self.delta_xz.shape:
            raise ValueError(f"deltas must keep their shapes {self.delta_yaw.shape} and {self.delta_xz.shape}")
        return dataclasses.replace(self, delta_yaw=dy, delta_xz=dxz)

    def __repr__(self):
        turn = float(np.rad2deg(self.delta_yaw.sum())) if self.delta_yaw.size else 0.0
        return (f"WashedMotion({self.num_frames} frames, method={self.method!r}, "
                f"start_yaw={np.rad2deg(self.start_yaw):.2f} deg, total turn {turn:+.1f} deg)")


@assignment(10, 3, "washing a whole clip")
def wash(motion, method="yxz") -> WashedMotion:
    """Wash the heading out of a clip: per-frame deltas in the heading frame, the rest kept.

    Parameters
    ----------
    motion : Motion
        A clip whose root has six channels (every CMU file); the root transform is built
        from the ASF root's ``order`` (CMU: ``M = R_z(RZ) R_y(RY) R_x(RX)``).
    method : {"yxz", "yzx", "swing-twist"}, default "yxz"
        The yaw definition (see the module docstring). Playback is exact with each.

    Returns
    -------
    WashedMotion
        The deltas, the start heading and floor position, the heights and the remainder
        rotations of the clip (see :class:`WashedMotion` for the fields and their shapes).

    Raises
    ------
    TypeError
        If ``motion`` is not a :class:`kinlab.mocap.Motion`.
    ValueError
        If the root does not have six channels, or the clip has no frames.

    Examples
    --------
    >>> from kinlab.mocap import cmu_clip
    >>> w = wash(cmu_clip("07_05")[1])
    >>> w.delta_yaw.shape, w.delta_xz.shape, w.rest.shape
    ((516,), (516, 2), (517, 3, 3))
    """
    method = _method(method)
    pos, G = root_transform(motion)
    _six_channel_layout(motion.skeleton)          # refuse roots that cannot be written back
    if motion.num_frames < 1:
        raise ValueError("the motion has no frames")
    yaw, rest = split_yaw(G, method)
    xz = pos[:, [0, 2]]
    dy, dxz = heading_deltas(yaw, xz)
    return WashedMotion(motion, float(wrap(yaw[0])), xz[0].copy(), dy, dxz, pos[:, 1].copy(), rest, method)


@assignment(10, 4, "re-animating a whole clip")
def reanimate_root(washed: WashedMotion, start_yaw=None, start_xz=None):
    r"""The root's world position and rotation re-animated from a start heading and position.

    Parameters
    ----------
    washed : WashedMotion
        A washed clip of F frames (from :func:`wash`).
    start_yaw : float, optional
        Heading of the first frame, radians (default: the original).
    start_xz : array_like, shape (2,), optional
        Root ``(x, z)`` of the first frame (default: the original).

    Returns
    -------
    position : ndarray, shape (F, 3)
        :math:`(x'_k, y_k, z'_k)`: the integrated floor path at the original heights.
    rotation : ndarray, shape (F, 3, 3)
        :math:`G'_k = R_y(\psi'_k)\,R_{\text{rest},k}`.

    Raises
    ------
    TypeError
        If ``washed`` is not a :class:`WashedMotion`.
    """
    if not isinstance(washed, WashedMotion):
        raise TypeError(f"reanimate needs a WashedMotion (from wash), got {type(washed).__name__}")
    y0 = washed.start_yaw if start_yaw is None else float(start_yaw)
    p0 = washed.start_xz if start_xz is None else start_xz
    yaw, xz = integrate_heading(washed.delta_yaw, washed.delta_xz, y0, p0)
    G = np.matmul(rotation_y(yaw), washed.rest)
    pos = np.stack([xz[:, 0], washed.height, xz[:, 1]], axis=-1)
    return pos, G


@assignment(10, 4, "re-animating a whole clip")
def reanimate(washed: WashedMotion, start_yaw=None, start_xz=None) -> Motion:
    r"""Re-animate a washed clip from a start heading and floor position; returns a Motion.

    With the defaults (the original first frame's heading and position) the clip comes
    back: forward kinematics agrees with the original to round-off. Other values move the
    whole clip rigidly: :math:`p' = R_y(\Delta)(p - p_0) + p'_0` and
    :math:`G' = R_y(\Delta) G` with :math:`\Delta = \psi'_0 - \psi_0`; heights, roll and
    pitch and every joint angle are unchanged.

    Parameters
    ----------
    washed : WashedMotion
        A washed clip (from :func:`wash`).
    start_yaw : float, optional
        Heading of the first frame, radians (default: the original).
    start_xz : array_like, shape (2,), optional
        Root ``(x, z)`` of the first frame (default: the original).

    Returns
    -------
    Motion
        Root channels rebuilt from the new matrices in the ASF root's order (see
        :func:`root_channels`: the angles may differ from the file's by wrapping); all
        other channels, the frame numbers, fps and header as in the original.
    """
    pos, G = reanimate_root(washed, start_yaw, start_xz)
    src = washed.motion
    channels = dict(src.channels)
    channels["root"] = root_channels(washed.skeleton, pos, G, degrees=header_degrees(src.header, src.skeleton))
    return Motion(src.skeleton, channels, src.frame_numbers, src.fps, src.header)


@assignment(10, 7, "splicing two clips")
def splice(a, b, method="yxz"):
    r"""Clip ``b`` continued from where clip ``a`` ends, heading and position matched.

    ``b`` is re-animated so that its first frame follows ``a``'s last frame by ``b``'s own
    first step: the heading changes by :math:`\Delta\psi^b_1` and the root moves by
    :math:`R_y(\psi^a_\text{last})\, d^b_1`. So the spliced clip's deltas are ``a``'s, then
    ``b``'s first delta at the join, then ``b``'s: no jump in heading or position and no
    standing-still frame. Heights, roll, pitch and joint angles of both clips are kept
    (a pose jump at the join remains: choosing where to cut is what notebook 11's
    distance matrices are for).

    Parameters
    ----------
    a, b : Motion
        Two clips on the same skeleton, at the same frame rate; ``b`` needs at least
        two frames.
    method : {"yxz", "yzx", "swing-twist"}, default "yxz"
        The yaw definition used for both clips (module docstring).

    Returns
    -------
    Motion
        ``a.num_frames + b.num_frames`` frames, numbered on from ``a``'s first frame
        number, with ``a``'s header.

    Raises
    ------
    TypeError
        If ``a`` or ``b`` is not a Motion.
    ValueError
        If the clips differ in skeleton, frame rate or angle unit, or ``b`` has fewer than
        two frames.
    """
    for name, m in (("a", a), ("b", b)):
        if not isinstance(m, Motion):
            raise TypeError(f"splice: {name} must be a Motion, got {type(m).__name__}")
    if a.skeleton != b.skeleton:
        raise ValueError("splice: the two clips must be on the same skeleton")
    if a.fps != b.fps:
        raise ValueError(f"splice: the clips have different frame rates ({a.fps:g} and {b.fps:g} fps); "
                         "resample one first")
    if b.num_frames < 2:
        raise ValueError("splice: b needs at least two frames (its first step continues a)")
    if a.degrees != b.degrees:
        raise ValueError("splice: one clip stores degrees and the other radians")
    pa, Ga = root_transform(a)
    last_yaw = float(yaw_of(Ga[-1], method))
    wb = wash(b, method)
    yaw0 = last_yaw + wb.delta_yaw[0]
    xz0 = pa[-1, [0, 2]] + rotate_xz(last_yaw, wb.delta_xz[0])
    mb = reanimate(wb, start_yaw=yaw0, start_xz=xz0)
    ch = {k: np.concatenate([a.channels[k], mb.channels[k]]) for k in a.channels}
    fn = a.frame_numbers[0] + np.arange(a.num_frames + b.num_frames)
    return Motion(a.skeleton, ch, fn, a.fps, a.header)


# -- one call for a whole clip ----------------------------------------------------------------

@dataclass(eq=False)
class WashReport:
    """What :func:`wash_report` measured on a clip (angles in radians, lengths in raw units).

    Attributes
    ----------
    frames, seconds : int, float
        Length of the clip.
    total_turn : float
        Integrated heading change from the first to the last frame.
    max_turn_step : float
        Largest ``|delta yaw|`` of one frame (large values mean a singularity was crossed).
    max_ry_vs_yaw : float
        Largest difference between the raw AMC ``RY`` channel and the heading, wrapped.
    round_trip_error : float
        Largest FK joint-position difference after wash and re-animation from the
        original start.
    rigid_error : float
        Largest FK difference between the clip re-animated from ``start_yaw``/``start_xz``
        and the original moved rigidly there.
    start_yaw, start_xz : float, ndarray (2,)
        The new start used for ``moved_root``.
    washed : WashedMotion
        The washed clip.
    raw_ry : ndarray (F,)
        The AMC ``RY`` channel, radians.
    moved_root : (ndarray (F, 3), ndarray (F, 3, 3))
        The root re-animated from the new start.
    heading, moved_heading : ndarray (F,)
        The heading the wash took off every frame (the angle of its heading frame
        ``G rest^T``, unwrapped, from ``washed.start_yaw``), and the same for the root
        re-animated from the new start (from ``start_yaw``), radians.
    """

    frames: int
    seconds: float
    total_turn: float
    max_turn_step: float
    max_ry_vs_yaw: float
    round_trip_error: float
    rigid_error: float
    start_yaw: float
    start_xz: np.ndarray
    washed: WashedMotion
    raw_ry: np.ndarray
    moved_root: tuple
    heading: np.ndarray
    moved_heading: np.ndarray

    def rows(self):
        """``(quantity, value)`` rows: angles in degrees, errors as bounds when at round-off.

        Returns
        -------
        list of tuple of (str, str)
            The rows of the report, ready for :func:`kinlab.notebook.table`.
        """
        d = np.rad2deg

        def err(x):
            """An error as text: ``'< 1e-09 (round-off)'`` below 1e-9, else 3 significant digits.

            Parameters
            ----------
            x : float
                The error.

            Returns
            -------
            str
                The text.
            """
            return "< 1e-09 (round-off)" if x < 1e-9 else f"{x:.3g}"

        return [("frames (seconds)", f"{self.frames} ({self.seconds:.2f} s)"),
                ("yaw method", self.washed.method),
                ("total turn", f"{d(self.total_turn):+.1f}°"),
                ("largest turn in one frame", f"{d(self.max_turn_step):.2f}°"),
                ("largest |raw RY - yaw|", f"{d(self.max_ry_vs_yaw):.1f}°"),
                ("round trip, FK error", err(self.round_trip_error)),
                ("new start, error vs rigid move", err(self.rigid_error))]

    def __str__(self):
        w = max(len(q) for q, _ in self.rows())
        return "\n".join(f"{q:<{w}}  {v}" for q, v in self.rows())


def wash_report(motion, wash_fn: Optional[Callable] = None, reanimate_fn: Optional[Callable] = None,
                start_yaw=None, start_xz=(0.0, 0.0)) -> WashReport:
    """Wash a clip, play it back, move it, and measure everything (the notebook's analysis).

    Parameters
    ----------
    motion : Motion
        A clip whose root has six channels.
    wash_fn : callable, optional
        ``wash_fn(motion) -> WashedMotion`` (the student's own; default :func:`wash`).
    reanimate_fn : callable, optional
        ``reanimate_fn(washed, start_yaw, start_xz) -> (position (F, 3), rotation (F, 3, 3))``
        (the student's own; default :func:`reanimate_root`).
    start_yaw : float, optional
        New heading of the first frame (default: a quarter turn left of the original).
    start_xz : array_like, shape (2,), default (0, 0)
        New floor position of the first frame, raw units.

    Returns
    -------
    WashReport
        The measurements, the washed clip and the moved root.
    """
    wash_fn = wash if wash_fn is None else wash_fn
    root_fn = reanimate_root if reanimate_fn is None else reanimate_fn
    w = wash_fn(motion)
    if start_yaw is None:
        start_yaw = w.start_yaw + np.pi / 2
    start_xz = _floor_point(start_xz)
    skel = motion.skeleton
    _, G = root_transform(motion)
    fk = forward_kinematics(skel, motion)
    back = forward_kinematics(skel, motion, root=root_fn(w, w.start_yaw, w.start_xz))
    moved = root_fn(w, start_yaw, start_xz)
    fk2 = forward_kinematics(skel, motion, root=moved)
    p0 = np.array([w.start_xz[0], 0.0, w.start_xz[1]])
    p1 = np.array([start_xz[0], 0.0, start_xz[1]])
    rigid = np.einsum("ij,fnj->fni", rotation_y(start_yaw - w.start_yaw), fk.positions - p0) + p1
    seq, rot_cols, _ = _six_channel_layout(skel)
    ry = motion.channels["root"][:, rot_cols[seq.index("y")]]
    ry = np.deg2rad(ry) if motion.degrees else ry
    heading = _frame_headings(G, w.rest, w.start_yaw)
    return WashReport(
        frames=motion.num_frames, seconds=motion.duration,
        total_turn=float(heading[-1] - heading[0]),
        max_turn_step=float(np.abs(w.delta_yaw).max()) if w.delta_yaw.size else 0.0,
        max_ry_vs_yaw=float(np.abs(wrap(ry - heading)).max()),
        round_trip_error=float(np.abs(back.positions - fk.positions).max()),
        rigid_error=float(np.abs(fk2.positions - rigid).max()),
        start_yaw=float(start_yaw), start_xz=start_xz, washed=w, raw_ry=ry, moved_root=moved, heading=heading,
        moved_heading=_frame_headings(np.asarray(moved[1], dtype=float), w.rest, start_yaw))


def _frame_headings(G, rest, first):
    """The angles ``(F,)`` of the heading frames ``G rest^T`` (rotations about +y), unwrapped, starting at ``first``.

    :func:`twist_yaw` of a rotation about +y is its angle; no exercise is computed here.
    """
    psi = np.unwrap(twist_yaw(np.matmul(G, np.swapaxes(rest, -1, -2))))
    return psi + 2.0 * np.pi * np.round((float(first) - psi[0]) / (2.0 * np.pi))
