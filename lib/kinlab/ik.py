r"""Inverse kinematics: analytic two-link IK and iterative IK for planar chains.

Forward kinematics answers "given the joint angles, where is the end effector?"; inverse
kinematics asks the opposite, and is harder: the equations are nonlinear, a target may
have two solutions (the elbow up or down), infinitely many (a redundant chain) or none
(out of reach).

Conventions (as in the rest of kinlab): radians, counter-clockwise positive, x right and
y up. A planar chain has joint angles *relative* to the previous link: link ``k`` points
at ``theta_0 + ... + theta_k`` from the +x axis. For the lecture's arm, ``theta_0`` is the
shoulder angle ``u`` and ``theta_1`` the elbow angle ``v``.

* :func:`two_link` solves a two-link arm in closed form (law of cosines), vectorised over
  targets; both elbow solutions; unreachable targets are clamped to the nearest reachable
  point, flagged, and (by default) warned about.
* :func:`solve_planar_ik` iterates damped least squares (or CCD) for any number of links,
  vectorised over a batch of starts or targets, deterministic.
The exercises of notebook 03 write :func:`planar_chain_points` and the elbow-down case of
:func:`two_link` themselves; their checkers refuse an answer that calls these two
(:func:`kinlab._assignment.refusable`), which work as usual everywhere else.

* :func:`two_bone_ik` places the middle joint of a 3-D two-bone limb (hip-knee-ankle) with
  a pole vector that says where the knee points; :mod:`kinlab.mocap.synth` uses it to plant
  the feet of the sample walk.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from ._array import as_float, check_last
from ._assignment import refusable

__all__ = [
    "UnreachableTargetWarning",
    "TwoLinkSolution",
    "two_link",
    "planar_chain_points",
    "planar_chain_jacobian",
    "IKResult",
    "solve_planar_ik",
    "two_bone_ik",
]


class UnreachableTargetWarning(UserWarning):
    """An IK target is out of reach; the nearest reachable point was used instead."""


@dataclass(frozen=True)
class TwoLinkSolution:
    """Both solutions of a two-link arm for each target (see :func:`two_link`).

    Attributes
    ----------
    elbow_down, elbow_up : ndarray (..., 2)
        ``(shoulder, elbow)`` angles of each solution. *Elbow down* has the elbow angle
        ``>= 0`` (the arm bends counter-clockwise; for a target to the right of the
        shoulder the elbow is below the line from shoulder to target); *elbow up* is its
        mirror image about that line, with the elbow angle ``<= 0``.
    target : ndarray (..., 2)
        The point both solutions reach: the requested target, or the nearest reachable
        point when it was out of reach.
    requested : ndarray (..., 2)
        The targets as given.
    reachable : ndarray of bool (...)
        False where the target was out of reach and was clamped.
    """

    elbow_down: np.ndarray
    elbow_up: np.ndarray
    target: np.ndarray
    requested: np.ndarray
    reachable: np.ndarray

    @property
    def clamp_distance(self) -> np.ndarray:
        """How far the reached point is from the requested target (0 where reachable).

        Returns
        -------
        ndarray, shape (...)
            Distances, in the units of the link lengths.
        """
        return np.linalg.norm(self.requested - self.target, axis=-1)

    def solution(self, elbow: str = "down") -> np.ndarray:
        """The ``(shoulder, elbow)`` angles of one solution: ``"down"`` or ``"up"``.

        Parameters
        ----------
        elbow : {"down", "up"}, default "down"
            Which solution.

        Returns
        -------
        ndarray, shape (..., 2)
            :attr:`elbow_down` or :attr:`elbow_up`, radians.

        Raises
        ------
        ValueError
            For any other ``elbow``.
        """
        if elbow not in ("down", "up"):
            raise ValueError(f"elbow must be 'down' or 'up', got {elbow!r}")
        return self.elbow_down if elbow == "down" else self.elbow_up

    @property
    def status(self):
        """A one-line description per target (a string for a single target).

        Returns
        -------
        str or ndarray of str (object dtype), shape (...)
            ``"reachable"``, or ``"out of reach: ..."`` with the clamp distance.
        """
        def one(ok, d):
            """The description of one target.

            Parameters
            ----------
            ok : bool
                The target was reachable.
            d : float
                Its clamp distance.

            Returns
            -------
            str
                The description.
            """
            return "reachable" if ok else f"out of reach: clamped to the nearest reachable point ({d:.3g} away)"
        ok = np.asarray(self.reachable)
        d = np.asarray(self.clamp_distance)
        if ok.ndim == 0:
            return one(bool(ok), float(d))
        return np.vectorize(one, otypes=[object])(ok, d)


@refusable
def two_link(target, l1, l2, base=(0.0, 0.0), warn=True) -> TwoLinkSolution:
    r"""Analytic IK of a planar two-link arm: both elbow solutions for each target.

    With ``d`` the distance from the base (shoulder) to the target and ``phi`` its
    direction, the law of cosines gives the elbow angle and the shoulder follows:

    .. math::
        \cos v = \frac{d^2 - l_1^2 - l_2^2}{2 l_1 l_2}, \qquad
        u = \varphi - \operatorname{atan2}(l_2 \sin v,\; l_1 + l_2 \cos v)

    with ``v = +acos(...)`` (elbow down) or ``-acos(...)`` (elbow up).

    Parameters
    ----------
    target : array_like, shape (..., 2)
        Targets for the end of the second link.
    l1, l2 : float
        Link lengths (upper arm, forearm), positive.
    base : array_like, shape (2,), default (0, 0)
        Position of the shoulder.
    warn : bool, default True
        Warn with :class:`UnreachableTargetWarning` when a target is out of reach.

    Returns
    -------
    TwoLinkSolution
        Out-of-reach targets (``d > l1 + l2`` or ``d < |l1 - l2|``) are replaced by the
        nearest reachable point, on the same ray from the base, and flagged in
        ``reachable``: the arm then points straight at the target (fully stretched or
        fully folded). At the base itself with ``l1 != l2`` every direction is equally
        near; +x is used. Shoulder angles are wrapped to ``[-pi, pi)``.

    Raises
    ------
    ValueError
        If a link length is not positive and finite, or a target is not finite.

    Warns
    -----
    UnreachableTargetWarning
        With ``warn=True``, when a target is out of reach.

    Examples
    --------
    >>> sol = two_link([2.0, 1.5], 2.0, 1.5)
    >>> planar_chain_points([2.0, 1.5], sol.elbow_down)[-1].round(12)
    array([2. , 1.5])
    >>> bool(two_link([5.0, 0.0], 2.0, 1.5, warn=False).reachable)
    False
    """
    l1 = float(l1)
    l2 = float(l2)
    if not (l1 > 0 and l2 > 0 and np.isfinite(l1) and np.isfinite(l2)):
        raise ValueError(f"link lengths must be positive and finite, got l1={l1}, l2={l2}")
    req = check_last(as_float(target), (2,), "target")
    if not np.all(np.isfinite(req)):
        raise ValueError("target contains NaN or infinity")
    b = check_last(as_float(base), (2,), "base")
    rel = req - b
    d = np.hypot(rel[..., 0], rel[..., 1])
    lo, hi = abs(l1 - l2), l1 + l2
    phi = np.where(d > 0, np.arctan2(rel[..., 1], rel[..., 0]), 0.0)
    # points on the boundary count as reachable (a relative tolerance absorbs round-off)
    tol = 1e-12 * hi
    reachable = (d <= hi + tol) & (d >= lo - tol)
    dc = np.clip(d, lo, hi)
    c = np.clip((dc * dc - l1 * l1 - l2 * l2) / (2 * l1 * l2), -1.0, 1.0)
    v = np.arccos(c)
    out = {}
    for name, vv in (("elbow_down", v), ("elbow_up", -v)):
        u = phi - np.arctan2(l2 * np.sin(vv), l1 + l2 * np.cos(vv))
        u = (u + np.pi) % (2 * np.pi) - np.pi
        out[name] = np.stack([u, vv], axis=-1)
    reached = b + np.stack([dc * np.cos(phi), dc * np.sin(phi)], axis=-1)
    reached = np.where(reachable[..., None], req, reached)
    if warn and not np.all(reachable):
        n = int(np.size(reachable) - np.count_nonzero(reachable))
        what = "the target is" if np.ndim(reachable) == 0 else f"{n} of {np.size(reachable)} targets are"
        warnings.warn(f"{what} out of reach of a {l1:g} + {l2:g} arm (reachable distances {lo:g} to {hi:g}"
                      " from the shoulder); the nearest reachable point on the same ray was used",
                      UnreachableTargetWarning, stacklevel=2)
    return TwoLinkSolution(out["elbow_down"], out["elbow_up"], reached, req, reachable)


@refusable
def planar_chain_points(lengths, angles, base=(0.0, 0.0), base_angle=0.0) -> np.ndarray:
    """Joint positions of a planar serial chain (forward kinematics).

    Parameters
    ----------
    lengths : array_like, shape (n,)
        Link lengths.
    angles : array_like, shape (..., n)
        Relative joint angles (radians, counter-clockwise): link ``k`` points at
        ``base_angle + sum(angles[:k+1])``.
    base : array_like, shape (..., 2), default (0, 0)
        Position of the first joint (a shoulder, a hip); broadcasts against ``angles``.
    base_angle : float or array_like, shape (...), default 0.0
        The direction ``angles[..., 0] = 0`` points to (``-pi/2`` for a leg hanging down).

    Returns
    -------
    ndarray, shape (..., n + 1, 2)
        The base, every joint, and the end effector last.

    Raises
    ------
    ValueError
        If ``lengths`` is not 1-D or ``angles`` does not have one angle per link.

    Examples
    --------
    >>> planar_chain_points([1.0, 1.0], [0.0, np.pi / 2]).round(12)
    array([[0., 0.],
           [1., 0.],
           [1., 1.]])
    """
    L = as_float(lengths)
    th = as_float(angles)
    if th.ndim == 0 or L.ndim != 1 or th.shape[-1] != L.shape[0]:
        raise ValueError(f"need lengths (n,) and angles (..., n), got {L.shape} and {th.shape}")
    b = check_last(as_float(base), (2,), "base")
    a = as_float(base_angle)[..., None] + np.cumsum(th, axis=-1)
    cum = np.cumsum(L[:, None] * np.stack([np.cos(a), np.sin(a)], axis=-1), axis=-2)  # (..., n, 2)
    lead = np.broadcast_shapes(cum.shape[:-2], b.shape[:-1])
    cum = np.broadcast_to(cum, lead + cum.shape[-2:])
    b = np.broadcast_to(b, lead + (2,))[..., None, :]
    return np.concatenate([b, b + cum], axis=-2)


def planar_chain_jacobian(lengths, angles) -> np.ndarray:
    """The end effector's Jacobian ``d(end)/d(angles)``, shape ``(..., 2, n)``.

    Column ``k`` is the end effector's velocity when joint ``k`` turns at 1 rad/s: the
    vector from joint ``k`` to the end, turned by 90 degrees.

    Parameters
    ----------
    lengths : array_like, shape (n,)
        Link lengths.
    angles : array_like, shape (..., n)
        Relative joint angles, radians, as for :func:`planar_chain_points` (base at the
        origin, base angle 0; the Jacobian does not depend on the base position).

    Returns
    -------
    ndarray, shape (..., 2, n)
        The Jacobian, length units per radian.
    """
    P = planar_chain_points(lengths, angles)
    r = P[..., -1:, :] - P[..., :-1, :]                  # (..., n, 2) joint -> end
    return np.stack([-r[..., 1], r[..., 0]], axis=-2)    # (..., 2, n)


@dataclass(frozen=True)
class IKResult:
    """The outcome of :func:`solve_planar_ik` (arrays over the batch dimensions).

    Attributes
    ----------
    angles : ndarray (..., n)
        Final joint angles.
    position : ndarray (..., 2)
        Where the end effector is with those angles.
    error : ndarray (...)
        Distance from the end effector to the target.
    iterations : ndarray of int (...)
        Iterations used (each batch element stops when it converges, or when DLS can make
        no more progress).
    converged : ndarray of bool (...)
        ``error <= tol``.
    history : ndarray (iterations + 1, ...)
        The error before the first and after each iteration (converged elements keep
        their last value).
    """

    angles: np.ndarray
    position: np.ndarray
    error: np.ndarray
    iterations: np.ndarray
    converged: np.ndarray
    history: np.ndarray


def solve_planar_ik(lengths, target, initial=None, method="dls", damping=0.2, tol=1e-6, max_iter=200,
                    max_step=None, base=(0.0, 0.0)) -> IKResult:
    r"""Iterative IK of a planar chain of any length.

    Damped least squares (DLS, Levenberg-Marquardt): with ``e`` the vector from the end
    effector to the target and ``J`` the Jacobian,

    .. math:: \Delta\theta = J^\mathsf{T} (J J^\mathsf{T} + \lambda^2 I)^{-1} e

    which behaves near singular configurations (a stretched arm), where the plain
    pseudo-inverse step blows up. As in Levenberg-Marquardt, a step that does not get
    closer is rejected and the damping increased (and decreased again after a good step),
    so the error never grows; a target out of reach ends with the chain stretched towards
    it. Cyclic coordinate descent (CCD) instead turns one joint at a time, last to first,
    so that the end effector points at the target.

    For a chain with more than two links the answer is not unique (redundancy): the
    solver returns the solution nearest to where it started, so different starts give
    different solutions with the same end point.

    Parameters
    ----------
    lengths : array_like, shape (n,)
        Positive link lengths.
    target : array_like, shape (..., 2)
        Targets for the end effector.
    initial : array_like, shape (..., n), optional
        Starting angles (default all 0). Batch dimensions broadcast with ``target``.
    method : {"dls", "ccd"}, default "dls"
        Damped least squares or cyclic coordinate descent.
    damping : float, default 0.2
        ``lambda`` of DLS, in length units (the smallest damping used).
    tol : float, default 1e-6
        Stop when the end effector is this close to the target.
    max_iter : int, default 200
        Largest number of iterations (CCD: sweeps over the joints).
    max_step : float, optional
        DLS: clamp ``|e|`` to this length per iteration (default a tenth of the chain's
        length), which keeps the linearisation valid for far targets.
    base : array_like, shape (2,), default (0, 0)
        Position of the first joint.

    Returns
    -------
    IKResult
        Final angles, end-effector position, error, iterations, convergence flags and the
        error history, over the broadcast batch dimensions.

    Raises
    ------
    ValueError
        For link lengths that are not positive, wrong shapes, or an unknown ``method``.
    """
    L = as_float(lengths)
    if L.ndim != 1 or L.size < 1 or not np.all(L > 0):
        raise ValueError("lengths must be a 1-D array of positive link lengths")
    n = L.size
    tgt = check_last(as_float(target), (2,), "target")
    th0 = np.zeros(n) if initial is None else check_last(as_float(initial), (n,), "initial")
    lead = np.broadcast_shapes(tgt.shape[:-1], th0.shape[:-1])
    th = np.array(np.broadcast_to(th0, lead + (n,)), dtype=float)
    tgt = np.broadcast_to(tgt, lead + (2,))
    b = check_last(as_float(base), (2,), "base")
    if method not in ("dls", "ccd"):
        raise ValueError(f"method must be 'dls' or 'ccd', got {method!r}")
    step_cap = 0.1 * L.sum() if max_step is None else float(max_step)

    def end_error(theta):
        """The vector from the end effector to the target, and its length.

        Parameters
        ----------
        theta : ndarray, shape (..., n)
            Joint angles.

        Returns
        -------
        e : ndarray, shape (..., 2)
            ``target - end``.
        err : ndarray, shape (...)
            ``|e|``.
        """
        e = tgt - planar_chain_points(L, theta, b)[..., -1, :]
        return e, np.hypot(e[..., 0], e[..., 1])

    e, err = end_error(th)
    history = [err.copy()]
    iters = np.zeros(lead, dtype=int)
    active = err > tol
    lam2 = np.full(lead, float(damping) ** 2)
    lam2_min, lam2_max = lam2.copy(), np.maximum(lam2, 1e-12) * 1e8
    for _ in range(int(max_iter)):
        if not np.any(active):
            break
        if method == "dls":
            norm = np.maximum(err, 1e-300)[..., None]
            e_step = np.where(norm > step_cap, e * (step_cap / norm), e)
            J = planar_chain_jacobian(L, th)                       # (..., 2, n)
            A = J @ np.swapaxes(J, -1, -2) + lam2[..., None, None] * np.eye(2)
            y = np.linalg.solve(A, e_step[..., None])[..., 0]
            trial = th + np.einsum("...in,...i->...n", J, y)
            e_t, err_t = end_error(trial)
            # Levenberg-Marquardt: keep a step only if it gets closer, else damp more
            better = active & (err_t < err)
            th = np.where(better[..., None], trial, th)
            e = np.where(better[..., None], e_t, e)
            err = np.where(better, err_t, err)
            lam2 = np.where(better, np.maximum(lam2 * 0.5, lam2_min), np.minimum(lam2 * 4.0, lam2_max))
            stalled = ~better & (lam2 >= lam2_max)
        else:
            for k in range(n - 1, -1, -1):  # one sweep, last joint first
                P = planar_chain_points(L, th, b)
                to_end = P[..., -1, :] - P[..., k, :]
                to_tgt = tgt - P[..., k, :]
                turn = (np.arctan2(to_tgt[..., 1], to_tgt[..., 0])
                        - np.arctan2(to_end[..., 1], to_end[..., 0]))
                turn = (turn + np.pi) % (2 * np.pi) - np.pi
                th[..., k] = np.where(active, th[..., k] + turn, th[..., k])
            e, err = end_error(th)
            stalled = np.zeros(lead, dtype=bool)
        iters = iters + active
        active = active & (err > tol) & ~stalled
        history.append(err.copy())
    pos = planar_chain_points(L, th, b)[..., -1, :]
    return IKResult(th, pos, err, iters, err <= tol, np.stack(history))


def two_bone_ik(start, target, l1, l2, pole):
    """Middle joint of a 3-D two-bone limb reaching from ``start`` towards ``target``.

    The middle joint (knee, elbow) lies in the plane through ``start`` and ``target``
    that contains the ``pole`` direction, on the pole's side; the two bones then have
    lengths ``l1`` and ``l2`` exactly. A target out of reach is clamped along the same
    line (the limb points at it, stretched or folded).

    Parameters
    ----------
    start, target : array_like, shape (..., 3)
        The limb's root joint (hip, shoulder) and the point the end should reach;
        leading dimensions broadcast.
    l1, l2 : float
        Bone lengths (upper, lower).
    pole : array_like, shape (..., 3)
        Direction the middle joint should point to (must not be parallel to
        ``target - start``).

    Returns
    -------
    mid : ndarray, shape (..., 3)
        The middle joint.
    end : ndarray, shape (..., 3)
        Where the second bone ends (``target`` when reachable).
    reachable : ndarray of bool, shape (...)
        False where the target was out of reach and was clamped.

    Raises
    ------
    ValueError
        If ``pole`` is parallel to ``target - start`` somewhere.
    """
    s = check_last(as_float(start), (3,), "start")
    t = check_last(as_float(target), (3,), "target")
    p = check_last(as_float(pole), (3,), "pole")
    d_vec = t - s
    d = np.linalg.norm(d_vec, axis=-1)
    u = d_vec / np.maximum(d, 1e-300)[..., None]
    n = p - np.einsum("...i,...i->...", p, u)[..., None] * u
    nn = np.linalg.norm(n, axis=-1)
    if np.any(nn < 1e-12):
        raise ValueError("pole is parallel to target - start: the plane of the limb is undefined")
    n = n / nn[..., None]
    lo, hi = abs(l1 - l2), l1 + l2
    reachable = (d <= hi * (1 + 1e-12)) & (d >= lo * (1 - 1e-12))
    dc = np.clip(d, lo, hi)
    cos_a = np.clip((l1 * l1 + dc * dc - l2 * l2) / (2 * l1 * np.maximum(dc, 1e-300)), -1.0, 1.0)
    a = np.arccos(cos_a)
    mid = s + l1 * (np.cos(a)[..., None] * u + np.sin(a)[..., None] * n)
    end = s + dc[..., None] * u
    return mid, end, reachable
