r"""Evaluation functions between poses and clips (assignment 2).

This module starts with the point-cloud distance of Kovar, Gleicher & Pighin,
"Motion Graphs" (SIGGRAPH 2002): two poses are compared as clouds of joint positions
after the rigid motion that best lines them up *on the floor* — a rotation about the
vertical axis +y and a translation in x and z — because where a character stands and
which way it faces should not make two poses different.

Conventions: y up; positions ``(..., N, 3)``; angles in radians;
``R_y(theta)`` rotates ``(x, z)`` to ``(x cos theta + z sin theta, -x sin theta + z cos theta)``.
"""

from __future__ import annotations

import numpy as np

from ._array import as_float, check_last
from .transforms import rotation_y

__all__ = ["point_cloud_alignment", "point_cloud_distance", "apply_floor_transform"]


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
        \theta = \operatorname{atan2}\Big(\sum_i w_i (x_i z'_i - x'_i z_i) - \tfrac{\bar x \bar z' - \bar x' \bar z}{W},\;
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
    theta, x0, z0 : ndarray, shape (...)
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
    """``R_y(theta) q + (x0, 0, z0)`` for points ``Q (..., N, 3)`` and transforms of shape ``(...)``."""
    Q = check_last(as_float(Q), (3,), "Q")
    R = rotation_y(theta)
    t = np.stack([as_float(x0), np.zeros_like(as_float(x0)), as_float(z0)], -1)
    return np.einsum("...ij,...nj->...ni", R, Q) + t[..., None, :]


def point_cloud_distance(P, Q, weights=None):
    r"""Kovar & Gleicher's distance: :math:`\min_{\theta, x_0, z_0} \sum_i w_i \|p_i - T\,q_i\|^2`.

    Parameters and shapes as :func:`point_cloud_alignment`; returns ``(...)``.
    """
    P = as_float(P)
    theta, x0, z0 = point_cloud_alignment(P, Q, weights)
    D = P - apply_floor_transform(Q, theta, x0, z0)
    w = _weights(np.broadcast_to(P, D.shape), weights)
    return (w * np.einsum("...i,...i->...", D, D)).sum(-1)
