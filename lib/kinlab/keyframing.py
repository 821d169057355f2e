r"""Keyframing planar chains, and the constraints that break between keys (notebook 09).

A keyframed character stores joint angles at a few key times; the in-betweens come from
interpolating those angles. Constraints that hold at every key, such as a planted foot on
the floor or a hand against a wall, are not constraints of the interpolation, so they
break between keys. This module has what the notebook needs to show it and to fix it:

* :func:`planar_chain_points` forward kinematics of a planar serial chain (from
  :mod:`kinlab.ik`, re-exported);
* :func:`interpolate_keys` piecewise-linear or Catmull-Rom interpolation of key values;
* :func:`two_link_ik` the closed-form two-link solution, used here as a *constraint*
  (put the end point back on the allowed side); the full IK story is notebook 03;
* :func:`enforce_halfplane` the constraint fix: frames whose end point is on the wrong
  side of a line (below a floor, behind a wall) are re-solved with :func:`two_link_ik`.

Conventions: points are ``(x, y)`` with y up; angles are radians, counter-clockwise
positive. Joint angles are relative: the first link's direction is
``base_angle + angles[0]``, each later link turns by its own angle from the previous
link's direction. Everything broadcasts over leading (frame) dimensions.
"""

from __future__ import annotations

import numpy as np

from . import ik as _ik
from ._array import as_float, check_last
from .ik import planar_chain_points

__all__ = [
    "planar_chain_points",
    "interpolate_keys",
    "two_link_ik",
    "enforce_halfplane",
    "signed_distance",
]


def interpolate_keys(key_times, key_values, t, method="linear"):
    """Interpolate key values (joint angles, positions) at times ``t``.

    Parameters
    ----------
    key_times : array_like, shape (K,)
        Strictly increasing, ``K >= 2``.
    key_values : array_like, shape (K, n)
        One row per key.
    t : array_like, shape (...)
        Times; outside the key range the first or last key is held.
    method : {"linear", "catmull-rom"}, default "linear"
        Piecewise linear (what "linear tangents" in an animation package does), or the
        Catmull-Rom cubic (tangents from the neighbouring keys, one-sided at the ends),
        which passes through every key with a continuous first derivative.

    Returns
    -------
    ndarray, shape ``t.shape + (n,)``
        The interpolated values.

    Raises
    ------
    ValueError
        For keys of the wrong shapes, key times that do not increase strictly, or an
        unknown ``method``.
    """
    T = as_float(key_times)
    V = as_float(key_values)
    if T.ndim != 1 or len(T) < 2 or V.ndim != 2 or V.shape[0] != len(T):
        raise ValueError(f"need key_times (K,) with K >= 2 and key_values (K, n); got {T.shape}, {V.shape}")
    if np.any(np.diff(T) <= 0):
        raise ValueError("key_times must be strictly increasing")
    t = np.clip(as_float(t), T[0], T[-1])
    i = np.clip(np.searchsorted(T, t, side="right") - 1, 0, len(T) - 2)
    h = (T[i + 1] - T[i])
    u = ((t - T[i]) / h)[..., None]
    if method == "linear":
        return (1.0 - u) * V[i] + u * V[i + 1]
    if method != "catmull-rom":
        raise ValueError(f"method must be 'linear' or 'catmull-rom', got {method!r}")
    # tangents (per unit time): central differences, one-sided at the ends
    m = np.empty_like(V)
    m[1:-1] = (V[2:] - V[:-2]) / (T[2:] - T[:-2])[:, None]
    m[0] = (V[1] - V[0]) / (T[1] - T[0])
    m[-1] = (V[-1] - V[-2]) / (T[-1] - T[-2])
    u2, u3 = u * u, u * u * u
    h00 = 2 * u3 - 3 * u2 + 1
    h10 = u3 - 2 * u2 + u
    h01 = -2 * u3 + 3 * u2
    h11 = u3 - u2
    hh = h[..., None]
    return h00 * V[i] + h10 * hh * m[i] + h01 * V[i + 1] + h11 * hh * m[i + 1]


def two_link_ik(target, lengths, base=(0.0, 0.0), base_angle=0.0, bend=1.0):
    """:func:`kinlab.ik.two_link` in this module's angle convention, for keyframes.

    Parameters
    ----------
    target : array_like, shape (..., 2)
        Targets for the end of the second link.
    lengths : array_like, shape (2,)
        The two link lengths.
    base : array_like, shape (..., 2), default (0, 0)
        Position of the first joint.
    base_angle : float or array_like, shape (...), default 0.0
        As in :func:`kinlab.ik.planar_chain_points`: the direction of the first link at
        angle 0, radians.
    bend : {1, -1}, default 1
        Sign of the second (knee or elbow) angle: the two mirror-image solutions
        (any positive number counts as 1, anything else as -1).

    Returns
    -------
    ndarray, shape (..., 2)
        Relative angles for ``planar_chain_points(lengths, angles, base, base_angle)``.
        Targets out of reach are clamped to the nearest reachable point, silently (the
        keyframing demos re-solve frames that are already near the constraint).
    """
    l1, l2 = as_float(lengths)
    sol = _ik.two_link(target, l1, l2, base=base, warn=False)
    angles = sol.elbow_down if bend > 0 else sol.elbow_up
    return angles - np.stack([as_float(base_angle), np.zeros_like(as_float(base_angle))], -1)


def signed_distance(points, normal, offset):
    """Signed distance from the line ``x . n = offset``, positive on the allowed side.

    It is ``points . n - offset`` with ``n = normal / |normal|``. A floor at ``y = 0`` is
    ``normal = (0, 1)``, ``offset = 0``; a wall at ``x = w`` with the character at ``x < w``
    is ``normal = (-1, 0)``, ``offset = -w``.

    Parameters
    ----------
    points : array_like, shape (..., 2)
        Points ``(x, y)``.
    normal : array_like, shape (2,)
        Normal of the line, pointing to the allowed side (normalised here).
    offset : float or array_like, shape (...)
        Signed distance of the line from the origin along the unit normal.

    Returns
    -------
    ndarray, shape (...)
        Signed distances, in the points' units.
    """
    n = as_float(normal)
    n = n / np.linalg.norm(n)
    return np.einsum("...i,i->...", as_float(points), n) - as_float(offset)


def enforce_halfplane(angles, lengths, base, normal, offset, base_angle=0.0, bend=1.0):
    """Fix a keyframed two-link chain so that its end point stays on the allowed side of a line.

    Frames whose end point is on the wrong side (``signed_distance < 0``) are moved onto
    the line by re-solving the two joint angles with :func:`two_link_ik` for the end point
    projected onto the line; other frames are untouched. This is the "constraint" fix of
    the lecture's *Problems with interpolation* slide (a planted foot, a hand on a wall).

    Parameters
    ----------
    angles : array_like, shape (..., 2)
        Relative joint angles of every frame, radians.
    lengths : array_like, shape (2,)
        The two link lengths.
    base : array_like, shape (..., 2)
        Position of the first joint in every frame.
    normal : array_like, shape (2,)
        Normal of the line, pointing to the allowed side ``x . n >= offset``
        (see :func:`signed_distance`).
    offset : float
        Offset of the line, as in :func:`signed_distance`.
    base_angle : float, default 0.0
        As in :func:`two_link_ik`.
    bend : {1, -1}, default 1
        As in :func:`two_link_ik`.

    Returns
    -------
    angles : ndarray, shape (..., 2)
        The fixed angles (unchanged where the end point was allowed).
    moved : ndarray of bool, shape (...)
        Which frames were changed.
    """
    angles = check_last(as_float(angles), (2,), "angles")
    pts = planar_chain_points(lengths, angles, base, base_angle)
    end = pts[..., -1, :]
    n = as_float(normal) / np.linalg.norm(as_float(normal))
    dist = signed_distance(end, n, offset)
    moved = dist < 0
    target = end - np.minimum(dist, 0.0)[..., None] * n
    fixed = two_link_ik(target, lengths, np.broadcast_to(as_float(base), target.shape), base_angle,
                        bend=bend)
    return np.where(moved[..., None], fixed, angles), moved
