r"""Washing out yaw: the heading of a character and the rest of its orientation.

The heading (yaw) is a rotation about the world's vertical axis **+y** (motion capture is
y up). A root orientation ``R`` is split as

.. math:: R = R_y(\psi)\, R_\text{rest}

where :math:`\psi` is the heading and :math:`R_\text{rest}` the roll and pitch that stay
with the pose. Two definitions are provided; use one consistently:

``"euler"`` (default)
    The Y-first Euler decomposition :math:`R = R_y(\psi) R_x(\theta) R_z(\phi)` (intrinsic
    ``"YXZ"``): :math:`\psi = \operatorname{atan2}(R_{02}, R_{22})`, the direction of the
    body's forward axis +z projected onto the floor. Singular when the body z axis is
    vertical (:math:`|R_{12}| = 1`, lying prone or supine): the heading is then undefined,
    and it jumps by 180 deg when the pitch passes 90 deg.
``"swing-twist"``
    The twist of the quaternion about +y: :math:`\psi = 2\operatorname{atan2}(q_y, q_w)`;
    the remainder (the swing) has a horizontal axis. Undefined when
    :math:`q_w = q_y = 0` (a 180 deg tilt about a horizontal axis: upside down) and
    ill-conditioned near it.

Angles are radians; headings are wrapped to ``(-pi, pi]`` by :func:`wrap`.
Note that the raw AMC ``ry`` is *not* the heading: with CMU's ``M = R_z R_y R_x`` it is
the middle Euler angle; a pure 150 deg heading is stored as ``(rx, ry, rz) = (180, 30, 180)``.
"""

from __future__ import annotations

import numpy as np

from . import quaternions as _Q
from . import rotations as _R
from ._array import as_float, check_last
from .transforms import rotation_y

__all__ = ["wrap", "yaw_of", "split_yaw", "swing_twist", "yaw_deltas", "YAW_METHODS"]

YAW_METHODS = ("euler", "swing-twist")


def wrap(a):
    """Wrap angles (radians) to ``(-pi, pi]`` (``atan2(sin a, cos a)``, with -pi sent to pi)."""
    a = as_float(a)
    r = np.arctan2(np.sin(a), np.cos(a))
    return np.where(r <= -np.pi, r + 2 * np.pi, r)


def _check_method(method):
    if method not in YAW_METHODS:
        raise ValueError(f"method must be one of {YAW_METHODS}, got {method!r}")


def yaw_of(R, method="euler"):
    """Heading angle about +y of rotation matrices ``(..., 3, 3)``; shape ``(...)``.

    See the module docstring for the two definitions and where each is singular.
    """
    _check_method(method)
    R = check_last(as_float(R), (3, 3), "R")
    if method == "euler":
        return np.arctan2(R[..., 0, 2], R[..., 2, 2])
    q = _R.quaternion_from_matrix(R, check=False)
    return wrap(2.0 * np.arctan2(q[..., 2], q[..., 0]))


def split_yaw(R, method="euler"):
    r"""Split rotations into heading and remainder: ``R = R_y(yaw) @ rest``.

    Returns
    -------
    yaw : ndarray, shape (...)
    rest : ndarray, shape (..., 3, 3)
        :math:`R_y(-\psi) R`: for ``"euler"`` it is :math:`R_x(\theta) R_z(\phi)` (its
        forward axis has no sideways component); for ``"swing-twist"`` a rotation about
        a horizontal axis.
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
    axis : array_like, shape (3,)
        Unit twist axis (+y by default).

    Returns
    -------
    twist, swing : ndarray, shape (..., 4)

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


def yaw_deltas(yaw):
    """Frame-to-frame heading changes ``wrap(yaw[k] - yaw[k-1])``, shape ``(..., F-1)``.

    Wrapping matters for anything that operates on the deltas (scaling, filtering):
    an unwrapped step across +-180 deg reads as almost a full turn.
    """
    yaw = as_float(yaw)
    return wrap(np.diff(yaw, axis=-1))
