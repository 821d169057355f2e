r"""Interpolating orientations: the methods that fail, and the ones that work.

Every function takes a parameter ``t`` (``k`` or ``u`` on the slides) whose shape
broadcasts against the leading dimensions of the keys: for two keys of shape ``(4,)``,
``slerp(q1, q2, np.linspace(0, 1, 50))`` is a ``(50, 4)`` path; for stacks of keys
``(N, 4)`` and ``t`` of shape ``(N,)`` it is pairwise; ``t[:, None]`` of shape ``(T, 1)``
gives ``(T, N, 4)``. ``t = 0`` gives the first key and
``t = 1`` the second. (The handout's translation formula ``t = k t_1 + (1-k) t_2`` runs
backwards; here it is always ``(1 - t) a + t b``.)

Quaternions are ``[s, x, y, z]``; rotation matrices are ``(..., 3, 3)``; angles radians.

=========================  ==============================================================
function                    what it is
=========================  ==============================================================
:func:`lerp_matrices`       entry-wise lerp of matrices: *not* a rotation in between
:func:`polar_lerp`          that lerp pulled back to the nearest rotation: right path,
                            wrong (non-constant) speed
:func:`lerp_euler`          lerp of Euler angles: a rotation, usually the wrong path
:func:`piecewise_lerp_euler`  the same through a sequence of keys (what naive keyframing does)
:func:`axis_angle_interpolate`  the lecture's axis-angle scheme (unit-axis fix) between
                            rotation matrices: not slerp
:func:`axis_angle_interpolate_pairs`  the same scheme on (axis, angle) pairs
:func:`lerp`, :func:`nlerp`  lerp of quaternions, and lerp then normalise
:func:`slerp`               spherical linear interpolation: the geodesic at constant speed
:func:`slerp_naive`         the slide formula with no guards (NaN for nearly equal keys)
:func:`piecewise_slerp`     slerp key to key: continuous, angular velocity jumps at keys
:func:`squad`               Shoemake's spherical cubic: angular velocity continuous
:func:`angular_velocity`    angular velocity of any sampled path of rotations
:func:`angular_velocity_jumps`  jump of the angular velocity of a path at given times
=========================  ==============================================================
"""

from __future__ import annotations

import numpy as np

from . import quaternions as _Q
from . import rotations as _R
from ._array import as_float, blockwise, check_last

__all__ = [
    "lerp",
    "nlerp",
    "slerp",
    "slerp_naive",
    "lerp_matrices",
    "polar_lerp",
    "lerp_euler",
    "piecewise_lerp_euler",
    "axis_angle_interpolate",
    "axis_angle_interpolate_pairs",
    "piecewise_slerp",
    "squad_controls",
    "squad",
    "angular_velocity",
    "angular_speed",
    "angular_velocity_jumps",
]


def lerp(a, b, t):
    """Linear interpolation ``(1 - t) a + t b`` of vectors.

    For quaternions this is the chord, not a unit quaternion (see :func:`nlerp`).

    Parameters
    ----------
    a, b : array_like, shape (..., n)
        The end points (``t = 0`` gives ``a``, ``t = 1`` gives ``b``).
    t : array_like, shape (...)
        Interpolation parameter; broadcasts against the leading dimensions of the keys.

    Returns
    -------
    ndarray, shape (..., n)
        The interpolated vectors.
    """
    a = as_float(a)
    b = as_float(b)
    t = as_float(t)
    return (1.0 - t[..., None]) * a + t[..., None] * b


def _align(q1, q2, shortest):
    """q2 with its sign flipped where q1 . q2 < 0 (when ``shortest``)."""
    if not shortest:
        return q2
    d = np.einsum("...i,...i->...", q1, q2)
    return np.where((d < 0)[..., None], -q2, q2)


def nlerp(q1, q2, t, shortest=True):
    r"""Normalised lerp: :math:`\frac{(1-t)q_1 + t q_2}{\|(1-t)q_1 + t q_2\|}`.

    Follows the same great arc as slerp but not at constant speed: for keys a
    quaternion angle :math:`\Omega` apart its angular speed is
    :math:`\sin\Omega / |c(t)|^2` times slerp's, lowest at the ends and highest in the
    middle (ratio :math:`\sec^2(\Omega/2)`).

    Parameters
    ----------
    q1, q2 : array_like, shape (..., 4)
        Unit quaternions ``[s, x, y, z]`` (``ValueError`` if not unit).
    t : array_like, shape (...)
        Interpolation parameter; broadcasts against the keys' leading dimensions.
    shortest : bool, default True
        Flip ``q2`` to the near side (``q1 . q2 >= 0``) first, so the path is the short way.

    Returns
    -------
    ndarray, shape (..., 4)
        Unit quaternions.

    Raises
    ------
    ValueError
        When the chord passes through 0 (only possible with ``shortest=False`` and
        opposite keys): there is no direction to normalise.
    """
    q1 = _Q.check_unit(q1, "q1")
    q2 = _Q.check_unit(q2, "q2")
    t = as_float(t)
    q2 = _align(q1, q2, shortest)
    c = (1.0 - t)[..., None] * q1 + t[..., None] * q2
    n = _Q.norm(c)
    if np.any(n < 1e-12):
        raise ValueError("nlerp: the chord between the keys passes through 0 (opposite keys,"
                         " shortest=False); the interpolant is undefined there")
    return c / n[..., None]


def _slerp_kernel_factory(shortest):
    # The textbook formula, as printed, is slerp_naive below; this kernel computes the same
    # interpolant (tests/test_textbook_forms.py compares them where the printed one is
    # accurate) with guards for the edges: flip, atan2 angle, sinc weights.
    def kernel(q1, q2, t):
        d = np.einsum("ij,ij->i", q1, q2)
        if shortest:
            q2 = np.where((d < 0)[:, None], -q2, q2)
        # Omega = angle between q1 and q2 on S^3, accurate for tiny angles (not arccos)
        diff = q1 - q2
        summ = q1 + q2
        om = 2.0 * np.arctan2(np.sqrt(np.einsum("ij,ij->i", diff, diff)),
                              np.sqrt(np.einsum("ij,ij->i", summ, summ)))
        # weights sin((1-t) om)/sin(om) and sin(t om)/sin(om) written with sinc, exact at
        # om = 0 (no 0/0) and exactly (1, 0) / (0, 1) at t = 0 / 1
        den = np.sinc(om / np.pi)
        bad = den < 1e-9  # only reachable with shortest=False and opposite keys
        den = np.where(bad, 1.0, den)
        # divide the weights (not the sum) so that t = 0 returns q1 bit for bit
        w1 = (1.0 - t) * np.sinc((1.0 - t) * om / np.pi) / den
        w2 = t * np.sinc(t * om / np.pi) / den
        out = w1[:, None] * q1 + w2[:, None] * q2
        if np.any(bad):
            # the great circle through q1 and -q1 is not unique: turn through a fixed
            # quaternion perpendicular to q1, the full 360 deg the long way round.
            perp = np.stack([-q1[:, 1], q1[:, 0], -q1[:, 3], q1[:, 2]], -1)
            alt = np.cos(np.pi * t)[:, None] * q1 + np.sin(np.pi * t)[:, None] * perp
            out = np.where(bad[:, None], alt, out)
        return out
    return kernel


def slerp(q1, q2, t, shortest=True):
    r"""Spherical linear interpolation (Shoemake 1985).

    .. math:: \operatorname{slerp}(q_1, q_2; t) = \frac{\sin((1-t)\Omega)}{\sin\Omega}\,q_1
              + \frac{\sin(t\Omega)}{\sin\Omega}\,q_2,\qquad \cos\Omega = q_1\cdot q_2

    The result is a unit quaternion for every ``t`` (no normalisation needed) moving
    along the great arc at the constant rotation speed :math:`2\Omega` per unit ``t``.

    Robust at the edges: ``q2`` is flipped to the near side first (shortest path);
    :math:`\Omega = 2\,\mathrm{atan2}(\|q_1 - q_2\|, \|q_1 + q_2\|)` is accurate for tiny
    angles; the weights are written as :math:`(1-t)\,\mathrm{sinc}((1-t)\Omega) /
    \mathrm{sinc}\,\Omega`, so equal, nearly equal and opposite keys give no NaN.
    ``t = 0`` returns ``q1`` exactly; ``t = 1`` returns ``q2`` or ``-q2`` (the sign on
    the path), the same rotation.

    Parameters
    ----------
    q1, q2 : array_like, shape (..., 4)
        Unit quaternions (``ValueError`` beyond
        :data:`kinlab.quaternions.UNIT_TOLERANCE`; within it they are used as given, so
        the ends stay bit-exact).
    t : array_like, shape (...)
        Broadcasts against the keys' leading dimensions; values outside [0, 1]
        extrapolate along the same great circle.
    shortest : bool, default True
        ``False`` skips the flip: with ``q1 . q2 < 0`` the path goes the long way round.

    Returns
    -------
    ndarray, shape (..., 4)
        Unit quaternions along the great arc.

    Raises
    ------
    ValueError
        If a key is not a unit quaternion.

    Examples
    --------
    >>> import numpy as np
    >>> from kinlab.rotations import quaternion_from_axis_angle as qa
    >>> q = slerp(qa([0, 0, 1], 0.0), qa([0, 0, 1], np.pi / 2), 0.5)
    >>> bool(np.allclose(q, qa([0, 0, 1], np.pi / 4)))
    True
    """
    q1 = _Q.check_unit(q1, "q1")
    q2 = _Q.check_unit(q2, "q2")
    t = as_float(t)
    return blockwise(_slerp_kernel_factory(shortest), [q1, q2, t], [(4,), (4,), ()], (4,))


def slerp_naive(q1, q2, t):
    r"""The slide's slerp formula exactly as printed: no flip, ``arccos``, no guard.

    For teaching only: it returns NaN when the keys are equal or so close that
    ``q1 . q2`` rounds to 1 (``sin(theta) = 0``), and goes the long way when
    ``q1 . q2 < 0``. Use :func:`slerp`.

    Parameters
    ----------
    q1, q2 : array_like, shape (..., 4)
        Quaternions ``[s, x, y, z]`` (not checked for unit length).
    t : array_like, shape (...)
        Interpolation parameter; broadcasts against the keys' leading dimensions.

    Returns
    -------
    ndarray, shape (..., 4)
        The formula's value (NaN where it is 0 / 0).
    """
    q1 = _Q.as_quaternion(q1, "q1")
    q2 = _Q.as_quaternion(q2, "q2")
    t = as_float(t)[..., None]
    with np.errstate(invalid="ignore", divide="ignore"):  # NaN quietly (q1 . q2 may round above 1)
        th = np.arccos(np.einsum("...i,...i->...", q1, q2))[..., None]
        return np.sin((1 - t) * th) / np.sin(th) * q1 + np.sin(t * th) / np.sin(th) * q2


def lerp_matrices(R1, R2, t):
    """Entry-wise lerp ``(1 - t) R1 + t R2`` of matrices ``(..., n, n)``.

    The result is in general **not** a rotation: its determinant and singular values
    change along ``t`` (for two rotations about one axis ``Delta`` apart,
    ``det = 1 - 2t(1-t)(1 - cos Delta)``). Notebook 04 shows the damage.

    Parameters
    ----------
    R1, R2 : array_like, shape (..., n, n)
        The key matrices.
    t : array_like, shape (...)
        Interpolation parameter; broadcasts against the keys' leading dimensions.

    Returns
    -------
    ndarray, shape (..., n, n)
        The entry-wise interpolated matrices.
    """
    R1 = as_float(R1)
    R2 = as_float(R2)
    t = as_float(t)[..., None, None]
    return (1.0 - t) * R1 + t * R2


def polar_lerp(R1, R2, t):
    """Matrix lerp pulled back onto the rotations with :func:`kinlab.rotations.nearest_rotation`.

    For keys less than 180 deg apart this follows the geodesic (its midpoint is the
    geodesic midpoint) but not at constant speed.

    Parameters
    ----------
    R1, R2 : array_like, shape (..., 3, 3)
        Key rotation matrices.
    t : array_like, shape (...)
        Interpolation parameter; broadcasts against the keys' leading dimensions.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        Rotation matrices: the nearest rotation to each interpolated matrix.
    """
    return _R.nearest_rotation(lerp_matrices(R1, R2, t))


def lerp_euler(e1, e2, t, seq, degrees=False):
    """Lerp the three Euler angles, then build the rotations.

    Parameters
    ----------
    e1, e2 : array_like, shape (..., 3)
        Angles in the convention ``seq`` (see :mod:`kinlab.rotations`).
    t : array_like, shape (...)
        Interpolation parameter; broadcasts against the keys' leading dimensions.
    seq : str
        Euler sequence, e.g. ``"xyz"`` (fixed axes) or ``"XYZ"`` (moving axes).
    degrees : bool, default False
        The angles are in degrees (else radians).

    Returns
    -------
    ndarray, shape (..., 3, 3)
        ``matrix_from_euler((1 - t) e1 + t e2, seq)``: each a rotation, but in general
        off the geodesic and at non-constant speed.
    """
    e1 = check_last(as_float(e1), (3,), "e1")
    e2 = check_last(as_float(e2), (3,), "e2")
    t = as_float(t)
    return _R.matrix_from_euler((1.0 - t)[..., None] * e1 + t[..., None] * e2, seq, degrees=degrees)


def piecewise_lerp_euler(key_angles, t, seq, degrees=False):
    """Lerp Euler angles from key to key: keys ``(K, 3)`` reached at ``t = 0, 1, ..., K-1``.

    What a keyframe system that stores Euler angles does with linear tangents. The
    angles are used as given (no wrapping), so a key sequence that crosses +-180 deg
    between keys turns the long way.

    Parameters
    ----------
    key_angles : array_like, shape (K, 3)
        Euler angles of the K >= 2 keys.
    t : array_like, shape (...)
        In ``[0, K-1]`` (clipped).
    seq : str
        Convention (see :mod:`kinlab.rotations`).
    degrees : bool, default False
        The angles are in degrees (else radians).

    Returns
    -------
    ndarray, shape ``t.shape + (3, 3)``
        Rotation matrices.

    Raises
    ------
    ValueError
        If ``key_angles`` is not ``(K, 3)`` with ``K >= 2``, or ``t`` is not finite.
    """
    E = check_last(as_float(key_angles), (3,), "key_angles")
    if E.ndim != 2 or len(E) < 2:
        raise ValueError(f"key_angles must have shape (K, 3) with K >= 2, got {E.shape}")
    i, h = _segments(len(E), np.clip(as_float(t), 0, len(E) - 1))
    return lerp_euler(E[i], E[i + 1], h, seq, degrees=degrees)


def axis_angle_interpolate_pairs(axis1, angle1, axis2, angle2, t):
    r"""The lecture's axis-angle interpolation of (axis, angle) pairs, with the axis normalised.

    .. math:: B = \frac{A_1\times A_2}{\|A_1\times A_2\|},\quad
              \phi = \arccos\frac{A_1\cdot A_2}{|A_1||A_2|},\quad
              A_k = R_B(k\phi)\,A_1,\quad \theta_k = (1-k)\,\theta_1 + k\,\theta_2

    (The handout prints ``theta_1 = (1-k) theta_1 + k theta_2``: an OCR typo.) When the
    axes are parallel the axis stays ``A_1``; when they are opposite the turning axis is
    any perpendicular (a fixed one is used). This is **not** slerp: it agrees with slerp
    only for a common axis and ``|theta_2 - theta_1| <= pi``.

    Parameters
    ----------
    axis1, axis2 : array_like, shape (..., 3)
        Axes (normalised here).
    angle1, angle2 : array_like, shape (...)
        Angles about the axes, radians.
    t : array_like, shape (...)
        Interpolation parameter (``k`` on the slides); broadcasts.

    Returns
    -------
    axis : ndarray, shape (..., 3)
        Unit axes :math:`A_k`.
    angle : ndarray, shape (...)
        Angles :math:`\theta_k`, radians.
    """
    a1 = _R.unit_axis(axis1)
    a2 = _R.unit_axis(axis2)
    t = as_float(t)
    B = np.cross(a1, a2)
    Bn = np.sqrt(np.einsum("...i,...i->...", B, B))
    cosphi = np.clip(np.einsum("...i,...i->...", a1, a2), -1.0, 1.0)
    phi = np.arctan2(Bn, cosphi)  # same as arccos(cos phi), accurate near 0 and pi
    # opposite axes: any perpendicular turns A1 into A2; take one fixed perpendicular
    helper = np.where((np.abs(a1[..., :1]) < 0.9), np.array([1.0, 0, 0]), np.array([0, 1.0, 0]))
    perp = np.cross(a1, helper)
    perp = perp / np.sqrt(np.einsum("...i,...i->...", perp, perp))[..., None]
    Bu = np.where((Bn > 1e-12)[..., None], B / np.where(Bn > 1e-12, Bn, 1.0)[..., None], perp)
    Rk = _R.matrix_from_axis_angle(Bu, t * phi)
    axis = np.einsum("...ij,...j->...i", Rk, a1)
    angle = (1.0 - t) * as_float(angle1) + t * as_float(angle2)
    return axis, angle


def axis_angle_interpolate(R1, R2, t):
    """The lecture's axis-angle interpolation between rotation matrices.

    Both keys are converted with :func:`kinlab.rotations.axis_angle_from_matrix` (angles
    in [0, pi]) and interpolated by :func:`axis_angle_interpolate_pairs`.

    Parameters
    ----------
    R1, R2 : array_like, shape (..., 3, 3)
        Key rotation matrices.
    t : array_like, shape (...)
        Interpolation parameter; broadcasts against the keys' leading dimensions.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        Rotation matrices.
    """
    ax1, th1 = _R.axis_angle_from_matrix(R1)
    ax2, th2 = _R.axis_angle_from_matrix(R2)
    axis, angle = axis_angle_interpolate_pairs(ax1, th1, ax2, th2, t)
    return _R.matrix_from_axis_angle(axis, angle)


#: Old name of :func:`axis_angle_interpolate_pairs` (use that).
interpolate_axis_angle = axis_angle_interpolate_pairs


def _aligned_keys(keys):
    """Keys ``(K, 4)`` with signs chosen so that consecutive keys have ``dot >= 0``."""
    keys = _Q.check_unit(check_last(as_float(keys), (4,), "keys"), "keys")
    if keys.ndim != 2 or len(keys) < 2:
        raise ValueError(f"keys must have shape (K, 4) with K >= 2, got {keys.shape}")
    d = np.einsum("ij,ij->i", keys[1:], keys[:-1])
    signs = np.concatenate([[1.0], np.cumprod(np.where(d < 0, -1.0, 1.0))])
    return keys * signs[:, None]


def _segments(K, t):
    t = as_float(t)
    if not np.all(np.isfinite(t)):
        bad = np.asarray(t)[~np.isfinite(t)].ravel()[0]
        raise ValueError(f"t must be finite (key i is at t = i, 0 <= t <= {K - 1}), got {bad}")
    i = np.clip(np.floor(t).astype(int), 0, K - 2)
    return i, t - i


def piecewise_slerp(keys, t):
    """Slerp from key to key: keys ``(K, 4)`` reached at ``t = 0, 1, ..., K-1``.

    Continuous, but the angular velocity jumps at every interior key.

    Parameters
    ----------
    keys : array_like, shape (K, 4)
        Unit quaternions, ``K >= 2``; signs are aligned first so that consecutive keys
        have a non-negative dot product (the short way between keys).
    t : array_like, shape (...)
        In ``[0, K-1]``; key ``i`` is at ``t = i``. Values outside extrapolate the first
        or last segment.

    Returns
    -------
    ndarray, shape ``t.shape + (4,)``
        Unit quaternions.

    Raises
    ------
    ValueError
        If ``keys`` is not ``(K, 4)`` unit quaternions with ``K >= 2``, or ``t`` is not finite.
    """
    q = _aligned_keys(keys)
    i, h = _segments(len(q), t)
    return slerp(q[i], q[i + 1], h, shortest=False)


def squad_controls(keys):
    r"""Shoemake's inner control points for :func:`squad`.

    .. math:: s_i = q_i \exp\!\Big(-\tfrac14\big(\log(q_i^{-1}q_{i+1}) + \log(q_i^{-1}q_{i-1})\big)\Big),
              \qquad s_0 = q_0,\; s_{K-1} = q_{K-1}

    Parameters
    ----------
    keys : array_like, shape (K, 4)
        Unit quaternions, ``K >= 2``.

    Returns
    -------
    keys : ndarray, shape (K, 4)
        The keys with signs aligned (consecutive dot products non-negative).
    controls : ndarray, shape (K, 4)
        The inner control points :math:`s_i`.

    Raises
    ------
    ValueError
        If ``keys`` is not ``(K, 4)`` unit quaternions with ``K >= 2``.
    """
    q = _aligned_keys(keys)
    qc = _Q.conjugate(q)
    s = q.copy()
    if len(q) > 2:
        lo_next = _Q.log(_Q.multiply(qc[1:-1], q[2:]))
        lo_prev = _Q.log(_Q.multiply(qc[1:-1], q[:-2]))
        s[1:-1] = _Q.multiply(q[1:-1], _Q.exp(-(lo_next + lo_prev) / 4.0))
    return q, s


def squad(keys, t):
    r"""Spherical cubic through key quaternions (Shoemake's *squad*).

    On segment ``i`` (``t`` in ``[i, i+1]``, local ``h = t - i``):

    .. math:: \operatorname{squad}(h) = \operatorname{slerp}\big(\operatorname{slerp}(q_i, q_{i+1}, h),
              \operatorname{slerp}(s_i, s_{i+1}, h),\; 2h(1-h)\big)

    with the controls of :func:`squad_controls`. It passes through every key, and its
    angular velocity is continuous at the interior keys (piecewise slerp's jumps),
    for keys spaced one unit of ``t`` apart.

    Parameters
    ----------
    keys : array_like, shape (K, 4)
        Unit quaternions, ``K >= 2`` (signs are aligned first).
    t : array_like, shape (...)
        In ``[0, K-1]``; key ``i`` is at ``t = i``.

    Returns
    -------
    ndarray, shape ``t.shape + (4,)``
        Unit quaternions.

    Raises
    ------
    ValueError
        If ``keys`` is not ``(K, 4)`` unit quaternions with ``K >= 2``, or ``t`` is not finite.
    """
    q, s = squad_controls(keys)
    i, h = _segments(len(q), t)
    a = slerp(q[i], q[i + 1], h, shortest=False)
    b = slerp(s[i], s[i + 1], h, shortest=False)
    return slerp(a, b, 2.0 * h * (1.0 - h), shortest=False)


def angular_velocity(q, t, frame="world"):
    r"""Angular velocity of a sampled path of rotations, by central differences.

    With :math:`q_k = q(t_k)`, interior samples use
    :math:`\omega_k = 2\log(q_{k+1} q_{k-1}^{-1}) / (t_{k+1} - t_{k-1})` (world frame;
    :math:`q_{k-1}^{-1} q_{k+1}` for the body frame), the ends one-sided differences. The
    relative rotation is taken the short way, so the signs of the samples do not matter.

    Parameters
    ----------
    q : array_like, shape (..., T, 4) or (..., T, 3, 3)
        Unit quaternions or rotation matrices sampled along the path, ``T >= 2``.
    t : array_like, shape (T,)
        Increasing parameter values of the samples.
    frame : {"world", "body"}, default "world"
        Express the angular velocity in world or in body coordinates.

    Returns
    -------
    ndarray, shape (..., T, 3)
        Radians per unit of ``t``.

    Raises
    ------
    ValueError
        For fewer than two samples, ``t`` of the wrong shape or not strictly increasing,
        or an unknown ``frame``.
    """
    q = as_float(q)
    if q.ndim >= 3 and q.shape[-2:] == (3, 3):
        q = _R.quaternion_from_matrix(q)
    q = _Q.check_unit(check_last(q, (4,), "q"), "q")
    t = as_float(t)
    T = q.shape[-2]
    if T < 2 or t.shape != (T,):
        raise ValueError(f"need T >= 2 samples and t of shape (T,); got q {q.shape}, t {t.shape}")
    steps = np.diff(t)
    if not np.all(steps > 0):                      # also NaN and inf
        k = int(np.argmax(~(steps > 0)))
        raise ValueError(f"t must be finite and strictly increasing: t[{k}] = {float(t[k])}, "
                         f"t[{k + 1}] = {float(t[k + 1])} (a repeated or decreasing time gives no velocity)")
    if frame not in ("world", "body"):
        raise ValueError(f"frame must be 'world' or 'body', got {frame!r}")
    ahead = np.concatenate([q[..., 1:, :], q[..., -1:, :]], axis=-2)
    behind = np.concatenate([q[..., :1, :], q[..., :-1, :]], axis=-2)
    dt = np.concatenate([t[1:2] - t[0:1], t[2:] - t[:-2], t[-1:] - t[-2:-1]])
    if frame == "world":
        rel = _Q.multiply(ahead, _Q.conjugate(behind))
    else:
        rel = _Q.multiply(_Q.conjugate(behind), ahead)
    return 2.0 * _Q.log(_Q.canonical(rel), normalize=True) / dt[:, None]


def angular_speed(path, t):
    """Magnitude of :func:`angular_velocity` (rad per unit ``t``), shape ``(..., T)``.

    Parameters
    ----------
    path : array_like, shape (..., T, 4) or (..., T, 3, 3)
        Unit quaternions or rotation matrices sampled along the path, ``T >= 2``.
    t : array_like, shape (T,)
        Increasing parameter values of the samples.

    Returns
    -------
    ndarray, shape (..., T)
        Radians per unit of ``t``.
    """
    w = angular_velocity(path, t)
    return np.sqrt(np.einsum("...i,...i->...", w, w))


def angular_velocity_jumps(path, t, h=1e-5, frame="world"):
    r"""Jump of the angular velocity of a path at the times ``t`` (e.g. at the keys).

    With one-sided differences on either side of each time,

    .. math:: \omega^- = \frac{2}{h}\log\big(q(t)\,q(t-h)^{-1}\big),\qquad
              \omega^+ = \frac{2}{h}\log\big(q(t+h)\,q(t)^{-1}\big)

    (world frame; ``frame="body"`` puts the inverse on the left), the result is
    :math:`\omega^+ - \omega^-`. A path whose angular velocity is continuous at ``t``
    gives a jump of order ``h`` times its angular acceleration; piecewise slerp gives the
    full change of velocity from one segment to the next.

    Parameters
    ----------
    path : callable
        ``path(t) -> (..., 4)`` unit quaternions (or ``(..., 3, 3)`` rotation matrices)
        for times of shape ``(...)``, for example ``lambda t: squad(keys, t)``.
    t : array_like, shape (K,)
        Times at which to measure the jump.
    h : float, default 1e-5
        Step of the one-sided differences.
    frame : {"world", "body"}, default "world"
        Express the angular velocities in world or in body coordinates.

    Returns
    -------
    ndarray, shape (K, 3)
        Radians per unit of ``t``.

    Raises
    ------
    ValueError
        For ``t`` not 1-D, ``h <= 0``, an unknown ``frame``, or ``path`` not returning
        unit quaternions or rotation matrices.
    """
    t = np.atleast_1d(as_float(t))
    if t.ndim != 1:
        raise ValueError(f"t must be a 1-D array of times, got shape {t.shape}")
    if not h > 0:
        raise ValueError(f"h must be positive, got {h}")
    if frame not in ("world", "body"):
        raise ValueError(f"frame must be 'world' or 'body', got {frame!r}")
    q = as_float(path(np.stack([t - h, t, t + h], axis=-1)))
    if q.ndim >= 2 and q.shape[-2:] == (3, 3):
        q = _R.quaternion_from_matrix(q)
    q = _Q.check_unit(check_last(q, (4,), "path(t)"), "path(t)")
    a, b, c = q[:, 0], q[:, 1], q[:, 2]
    if frame == "world":
        before = _Q.multiply(b, _Q.conjugate(a))
        after = _Q.multiply(c, _Q.conjugate(b))
    else:
        before = _Q.multiply(_Q.conjugate(a), b)
        after = _Q.multiply(_Q.conjugate(b), c)
    w_before = 2.0 * _Q.log(_Q.canonical(before), normalize=True) / h
    w_after = 2.0 * _Q.log(_Q.canonical(after), normalize=True) / h
    return w_after - w_before
