r"""Rotation matrices, Euler angles, axis-angle, rotation vectors and quaternions.

.. rubric:: Conventions (stated once; every docstring below follows them)

* Column vectors, right-handed axes, active rotations: ``v' = R @ v``; in ``R2 @ R1``
  the rotation ``R1`` acts first.
* Quaternions are ``[s, x, y, z]`` (scalar first). ``q`` and ``-q`` are the same rotation;
  each function that returns a quaternion says which sign. :func:`quaternion_from_matrix`,
  :func:`quaternion_from_euler` and :func:`random_quaternion` return the canonical sign,
  ``s >= 0`` (:func:`kinlab.quaternions.canonical`). :func:`quaternion_from_axis_angle`
  and :func:`quaternion_from_rotation_vector` return the formula's sign,
  ``s = cos(angle / 2)``, which is negative for angles beyond ``pi``: the angle and the
  angle plus a full turn give ``q`` and ``-q`` (the double cover).
* Angles are radians unless an argument says ``degrees=True``.
* **Euler sequences** use SciPy's spelling. Three letters from ``x, y, z`` with no axis
  repeated back to back: 6 Tait-Bryan orders (``"xyz"``, ...) and 6 proper Euler orders
  (``"zxz"``, ...).

  - lower case = **fixed** (extrinsic, world) axes, applied in the order written::

        matrix_from_euler([a, b, c], "xyz") == R_z(c) @ R_y(b) @ R_x(a)

  - upper case = **moving** (intrinsic, body) axes, applied in the order written::

        matrix_from_euler([a, b, c], "XYZ") == R_x(a) @ R_y(b) @ R_z(c)

  so ``"XYZ"`` with angles ``(a, b, c)`` and ``"zyx"`` with ``(c, b, a)`` are the same
  matrix: rotations about moving axes equal rotations about fixed axes taken in the
  reverse order. (The handout's equation ``R_x R_y R_z = R_z R_y R_x`` is not this
  statement and is false; see notebook 05.)
* Ranges returned by :func:`euler_from_matrix`: first and third angle in ``(-pi, pi]``
  (:func:`wrap_angle`, the range of ``atan2``), middle angle in ``[-pi/2, pi/2]``
  (Tait-Bryan) or ``[0, pi]`` (proper Euler), as SciPy.
* **Gimbal lock.** When the middle angle is at ``+-pi/2`` (Tait-Bryan) or ``0, pi``
  (proper Euler), the first and third axes line up and only a combination of the first
  and third angles is defined. :func:`euler_from_matrix` then sets the **third angle to
  0** (as SciPy does) and gives the first angle the whole combination, and it warns with
  :class:`GimbalLockWarning` when the middle angle is within ``GIMBAL_LOCK_WARN`` rad of
  the lock. In every case the returned angles rebuild the input matrix to round-off.

Examples
--------
>>> import numpy as np
>>> from kinlab.rotations import matrix_from_euler, euler_from_matrix
>>> R = matrix_from_euler([0.1, 0.2, 0.3], "xyz")
>>> euler_from_matrix(R, "xyz").round(12)
array([0.1, 0.2, 0.3])
>>> np.allclose(matrix_from_euler([0.3, 0.2, 0.1], "ZYX"), R)
True
"""

from __future__ import annotations

import warnings

import numpy as np

from . import quaternions as _Q
from ._array import as_float, blockwise, check_last
from ._assignment import refusable
from .quaternions import random_quaternion
from .transforms import rotation_x, rotation_y, rotation_z

__all__ = [
    "EULER_SEQUENCES",
    "GIMBAL_LOCK_WARN",
    "GimbalLockWarning",
    "parse_euler_sequence",
    "describe_euler",
    "equivalent_euler",
    "elementary_rotation",
    "matrix_from_euler",
    "euler_from_matrix",
    "quaternion_from_euler",
    "euler_from_quaternion",
    "matrix_from_axis_angle",
    "axis_angle_from_matrix",
    "matrix_from_quaternion",
    "matrix_from_quaternion_textbook",
    "quaternion_from_matrix",
    "quaternion_from_axis_angle",
    "axis_angle_from_quaternion",
    "matrix_from_rotation_vector",
    "rotation_vector_from_matrix",
    "quaternion_from_rotation_vector",
    "rotation_vector_from_quaternion",
    "unit_axis",
    "angle_between",
    "orthonormality_error",
    "is_rotation_matrix",
    "check_rotation_matrix",
    "nearest_rotation",
    "random_quaternion",
    "random_matrix",
    "wrap_angle",
]

#: All 24 Euler conventions: 12 fixed-axis (lower case) and 12 moving-axis (upper case).
EULER_SEQUENCES = tuple(
    s
    for case in (str.lower, str.upper)
    for s in map(case, ["xyz", "yzx", "zxy", "xzy", "yxz", "zyx",
                        "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"])
)

#: A GimbalLockWarning is raised when the middle angle is this close (rad) to the lock.
GIMBAL_LOCK_WARN = 1e-7
# Below this |cos(middle)| (or |sin(middle)|) the lock is numerically exact and the third
# angle is set to 0; the rebuild error of that choice is at most about 2e-12.
_LOCK_EXACT = 1e-12

_AXES = {"x": 0, "y": 1, "z": 2}


class GimbalLockWarning(UserWarning):
    """Euler angles were extracted at (or within round-off of) gimbal lock."""


def wrap_angle(a):
    """Wrap angles (radians) to ``(-pi, pi]``, the range of ``atan2``: kinlab's one angle wrap.

    Angles already in the range come back unchanged, bit for bit; the others move by whole
    turns (``-pi`` becomes ``pi``). Euler angles (:func:`euler_from_matrix`), headings
    (:mod:`kinlab.heading`, where it is also ``wrap``) and angle differences all use it.

    Parameters
    ----------
    a : array_like, shape (...)
        Angles in radians.

    Returns
    -------
    ndarray, shape (...)
        In ``(-pi, pi]``, equal to ``a`` modulo ``2 pi``.
    """
    a = as_float(a)
    inside = (a > -np.pi) & (a <= np.pi)
    return np.where(inside, a, np.pi - np.mod(np.pi - a, 2 * np.pi))


def parse_euler_sequence(seq):
    """Check an Euler sequence and describe it.

    Parameters
    ----------
    seq : str
        Three letters from ``xyz``, all lower case (fixed axes) or all upper case (moving
        axes), e.g. ``"xyz"`` or ``"ZXZ"``.

    Returns
    -------
    axes : tuple of int
        The axes (0 = x, 1 = y, 2 = z) in the order written.
    intrinsic : bool
        True for moving (upper case) axes.
    proper : bool
        True for proper Euler sequences (first axis = third axis).

    Raises
    ------
    ValueError
        For anything but three letters of one case from ``xyz`` without an axis
        repeated back to back.
    """
    if not isinstance(seq, str) or len(seq) != 3 or not (seq.islower() or seq.isupper()):
        raise ValueError(
            f"Euler sequence must be 3 letters, all lower case (fixed axes) or all upper case"
            f" (moving axes), e.g. 'xyz' or 'ZXZ'; got {seq!r}"
        )
    low = seq.lower()
    if any(c not in _AXES for c in low):
        raise ValueError(f"Euler sequence may only use x, y, z; got {seq!r}")
    if low[0] == low[1] or low[1] == low[2]:
        raise ValueError(
            f"Euler sequence {seq!r} repeats an axis back to back: two rotations about the"
            " same axis are one rotation, and the three angles could not reach every orientation"
        )
    axes = tuple(_AXES[c] for c in low)
    return axes, seq.isupper(), axes[0] == axes[2]


def equivalent_euler(seq):
    """The other spelling of the same matrices: ``"xyz" <-> "ZYX"`` (angles reversed).

    Rotations about moving axes equal rotations about fixed axes taken in the reverse
    order, so ``matrix_from_euler(a, seq)`` equals
    ``matrix_from_euler(a[::-1], equivalent_euler(seq))``.

    Parameters
    ----------
    seq : str
        An Euler sequence (see :func:`parse_euler_sequence`).

    Returns
    -------
    str
        ``seq`` reversed with its case swapped.

    Raises
    ------
    ValueError
        If ``seq`` is not a valid Euler sequence.

    Examples
    --------
    >>> equivalent_euler("xyz")
    'ZYX'
    >>> equivalent_euler("ZXZ")
    'zxz'
    """
    parse_euler_sequence(seq)
    return seq[::-1].swapcase()


def describe_euler(seq):
    """A one-line description of an Euler convention, with its matrix product.

    Parameters
    ----------
    seq : str
        An Euler sequence (see :func:`parse_euler_sequence`).

    Returns
    -------
    str
        Fixed or moving axes, extrinsic or intrinsic (and whether proper Euler), the
        product ``R = ...`` for angles ``(a, b, c)``, and the equivalent spelling
        (:func:`equivalent_euler`).

    Raises
    ------
    ValueError
        If ``seq`` is not a valid Euler sequence.

    Examples
    --------
    >>> describe_euler("xyz")
    "fixed axes x, y, z (extrinsic): R = R_z(c) R_y(b) R_x(a); same matrix as 'ZYX' with the angles reversed"
    """
    axes, intrinsic, proper = parse_euler_sequence(seq)
    n = [c.lower() for c in seq]
    kind = "proper Euler, " if proper else ""
    if intrinsic:
        prod = f"R_{n[0]}(a) R_{n[1]}(b) R_{n[2]}(c)"
        head = f"moving axes {n[0]}, {n[1]}', {n[2]}'' ({kind}intrinsic)"
    else:
        prod = f"R_{n[2]}(c) R_{n[1]}(b) R_{n[0]}(a)"
        head = f"fixed axes {n[0]}, {n[1]}, {n[2]} ({kind}extrinsic)"
    return f"{head}: R = {prod}; same matrix as {equivalent_euler(seq)!r} with the angles reversed"


def elementary_rotation(axis, angle):
    """Rotation about one coordinate axis: ``axis`` is ``'x'``, ``'y'``, ``'z'`` or 0, 1, 2.

    Parameters
    ----------
    axis : {'x', 'y', 'z', 0, 1, 2}
        The coordinate axis (letters in either case).
    angle : array_like, shape (...)
        Angles in radians, right-handed about the axis.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        :func:`kinlab.transforms.rotation_x`, ``rotation_y`` or ``rotation_z`` of ``angle``.

    Raises
    ------
    ValueError
        For any other ``axis`` (``True`` and ``False`` are refused, not taken as 1 and 0).
    """
    if isinstance(axis, str) and axis.lower() in _AXES:
        i = _AXES[axis.lower()]
    elif not isinstance(axis, (str, bool, np.bool_)) and isinstance(axis, (int, np.integer)) and 0 <= axis <= 2:
        i = int(axis)
    else:
        raise ValueError(f"axis must be 'x', 'y', 'z' or 0, 1, 2, got {axis!r}")
    return (rotation_x, rotation_y, rotation_z)[i](angle)


def _canonical_frame(seq):
    """Reduce a convention to the canonical extrinsic 'xyz' or 'xyx'.

    Returns ``(perm, eps, proper, intrinsic)``: for the extrinsic axes (i, j, k) actually
    applied, ``perm`` maps the canonical axes (0, 1, 2) to (i, j, l) and
    ``R[perm[r], perm[c]] = C[r, c]`` where ``C`` is the canonical matrix built with the
    angles multiplied by ``eps`` (the permutation's parity, since P R_x(t) P^T =
    R_{P x}(det(P) t)).
    """
    axes, intrinsic, proper = parse_euler_sequence(seq)
    i, j, k = axes[::-1] if intrinsic else axes
    l = 3 - i - j if proper else k
    perm = (i, j, l)
    eps = 1.0 if (j - i) % 3 == 1 else -1.0  # (i, j, l) cyclic <=> even permutation
    return perm, eps, proper, intrinsic


def _euler_kernel_factory(perm, eps, proper):
    p = perm

    def kernel(ang):
        a, b, c = ang[:, 0], ang[:, 1], ang[:, 2]
        ca, cb, cc = np.cos(a), np.cos(b), np.cos(c)
        sa, sb, sc = eps * np.sin(a), eps * np.sin(b), eps * np.sin(c)
        out = np.empty((len(a), 3, 3))
        if proper:  # C = R_x(c) R_y(b) R_x(a)
            ccca = cc * ca
            scsa = sc * sa
            C = ((cb, sb * sa, sb * ca),
                 (sc * sb, ccca - sc * cb * sa, -cc * sa - sc * cb * ca),
                 (-cc * sb, sc * ca + cc * cb * sa, -scsa + ccca * cb))
        else:       # C = R_z(c) R_y(b) R_x(a)
            sbcc = sb * cc
            sbsc = sb * sc
            C = ((cb * cc, sa * sbcc - ca * sc, ca * sbcc + sa * sc),
                 (cb * sc, sa * sbsc + ca * cc, ca * sbsc - sa * cc),
                 (-sb, sa * cb, ca * cb))
        for r in range(3):
            for col in range(3):
                out[:, p[r], p[col]] = C[r][col]
        return out

    return kernel


def matrix_from_euler(angles, seq, degrees=False):
    """Rotation matrices from Euler angles in any of the 24 conventions.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        The three angles in the order of ``seq``.
    seq : str
        Lower case = fixed (extrinsic) axes, upper case = moving (intrinsic) axes; see
        the module docstring. ``matrix_from_euler(a, "xyz") == R_z(a[2]) R_y(a[1]) R_x(a[0])``.
    degrees : bool, optional
        Angles in degrees (default radians).

    Returns
    -------
    ndarray, shape (..., 3, 3)
        Rotation matrices (column vectors: ``v' = R @ v``).

    Raises
    ------
    ValueError
        If ``seq`` is not a valid Euler sequence or ``angles`` is not ``(..., 3)``.

    Examples
    --------
    >>> from kinlab.transforms import rotation_x, rotation_z
    >>> R = matrix_from_euler([90, 0, 90], "xyz", degrees=True)
    >>> bool(np.allclose(R, rotation_z(np.pi / 2) @ rotation_x(np.pi / 2)))
    True
    """
    perm, eps, proper, intrinsic = _canonical_frame(seq)
    ang = check_last(as_float(angles), (3,), "angles")
    if degrees:
        ang = np.deg2rad(ang)
    if intrinsic:
        ang = ang[..., ::-1]
    return blockwise(_euler_kernel_factory(perm, eps, proper), [ang], [(3,)], (3, 3))


def _extract_canonical(C, proper, zero_first):
    """Angles (a, b, c) of the canonical C = R_x|z(c) R_y(b) R_x(a); see module docs."""
    C00, C01, C02 = C[..., 0, 0], C[..., 0, 1], C[..., 0, 2]
    C10, C11, C12 = C[..., 1, 0], C[..., 1, 1], C[..., 1, 2]
    C20, C21, C22 = C[..., 2, 0], C[..., 2, 1], C[..., 2, 2]
    if proper:
        sin_b = np.hypot(C01, C02)
        b = np.arctan2(sin_b, C00)
        off = sin_b            # distance-like measure from the lock (b = 0 or pi)
        a = np.arctan2(C01, C02)
        ca, sa = np.cos(a), np.sin(a)
        c = np.arctan2(C21 * ca - C22 * sa, C11 * ca - C12 * sa)
        # exact lock: R = R_y(b) R_x(a)  (c = 0)  or  R = R_x(c) R_y(b)  (a = 0)
        a_lock = np.arctan2(-C12, C11)
        c_lock = np.arctan2(C21, C11)
    else:
        cos_b = np.hypot(C00, C10)
        b = np.arctan2(-C20, cos_b)
        off = cos_b
        a = np.arctan2(C21, C22)
        ca, sa = np.cos(a), np.sin(a)
        c = np.arctan2(C02 * sa - C01 * ca, C11 * ca - C12 * sa)
        a_lock = np.arctan2(-C12, C11)   # R = R_y(b) R_x(a)
        c_lock = np.arctan2(-C01, C11)   # R = R_z(c) R_y(b)
    exact = off < _LOCK_EXACT
    if zero_first:
        a = np.where(exact, 0.0, a)
        c = np.where(exact, c_lock, c)
    else:
        a = np.where(exact, a_lock, a)
        c = np.where(exact, 0.0, c)
    return a, b, c, off


@refusable
def euler_from_matrix(R, seq, degrees=False, warn=True, check=True):
    """Euler angles of rotation matrices, in any of the 24 conventions.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices.
    seq : str
        Convention (see the module docstring).
    degrees : bool, optional
        Return degrees (default radians).
    warn : bool, optional
        Emit :class:`GimbalLockWarning` for matrices at or near gimbal lock.
    check : bool, optional
        Refuse matrices that are not rotations (see :func:`check_rotation_matrix`).

    Returns
    -------
    ndarray, shape (..., 3)
        First and third angle in ``(-pi, pi]``; middle angle in ``[-pi/2, pi/2]``
        (Tait-Bryan) or ``[0, pi]`` (proper Euler). At gimbal lock the third angle is 0.
        ``matrix_from_euler(euler_from_matrix(R, seq), seq)`` equals ``R`` to round-off
        everywhere, at and near the lock included.

    Raises
    ------
    ValueError
        If ``seq`` is not a valid Euler sequence, or (with ``check=True``) ``R`` is not a
        stack of rotation matrices.

    Warns
    -----
    GimbalLockWarning
        With ``warn=True``, where the middle angle is within :data:`GIMBAL_LOCK_WARN` rad
        of the lock.

    Examples
    --------
    >>> euler_from_matrix(matrix_from_euler([10, 20, 30], "ZXZ", degrees=True), "ZXZ",
    ...                   degrees=True).round(9)
    array([10., 20., 30.])
    """
    perm, eps, proper, intrinsic = _canonical_frame(seq)
    R = as_float(R)
    if check:
        check_rotation_matrix(R)
    else:
        check_last(R, (3, 3), "R")
    p = np.array(perm)
    C = R[..., p[:, None], p[None, :]]
    # the user's third angle is the canonical c (extrinsic) or a (intrinsic, reversed)
    a, b, c, off = _extract_canonical(C, proper, zero_first=intrinsic)
    ang = np.stack([a, b, c], axis=-1) * eps
    if proper and eps < 0:
        # bring the middle angle back to [0, pi]: (a, b, c) ~ (a + pi, -b, c + pi)
        ang = ang * np.array([1.0, -1.0, 1.0]) + np.array([np.pi, 0.0, np.pi])
        lock = off < _LOCK_EXACT
        # keep the documented choice "third angle = 0" at an exact lock
        fix = 2 if not intrinsic else 0
        ang[..., fix] = np.where(lock, 0.0, ang[..., fix])
        ang[..., 2 - fix] = np.where(lock, ang[..., 2 - fix] - np.pi, ang[..., 2 - fix])
    ang[..., 0] = wrap_angle(ang[..., 0])
    ang[..., 2] = wrap_angle(ang[..., 2])
    if intrinsic:
        ang = ang[..., ::-1]
    if warn:
        near = off < np.sin(GIMBAL_LOCK_WARN)
        if np.any(near):
            n = int(np.count_nonzero(near))
            where = "at gimbal lock" if np.size(near) == 1 else f"at gimbal lock in {n} of {np.size(near)} cases"
            lockval = "0 or 180 deg" if proper else "+-90 deg"
            warnings.warn(
                f"Euler angles {seq!r} {where}: the middle angle is within {GIMBAL_LOCK_WARN:g} rad of"
                f" {lockval}, where the first and third axes line up and only their combination is"
                " defined. Where the lock is exact the third angle is set to 0 and the first carries"
                " the combination; the angles still rebuild the matrix exactly.",
                GimbalLockWarning,
                stacklevel=2,
            )
    return np.rad2deg(ang) if degrees else ang


def quaternion_from_euler(angles, seq, degrees=False):
    """Unit quaternions ``(..., 4)`` (``s >= 0``) from Euler angles ``(..., 3)``.

    Same conventions as :func:`matrix_from_euler`: the quaternion of that matrix. Built as
    the product of the three elementary quaternions ``[cos(t/2), sin(t/2) e_axis]``.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        The three angles in the order of ``seq``.
    seq : str
        Lower case = fixed (extrinsic) axes, upper case = moving (intrinsic) axes.
    degrees : bool, optional
        Angles in degrees (default radians).

    Returns
    -------
    ndarray, shape (..., 4)
        Unit quaternions ``[s, x, y, z]``, canonical sign (:func:`kinlab.quaternions.canonical`).

    Raises
    ------
    ValueError
        If ``seq`` is not a valid Euler sequence or ``angles`` is not ``(..., 3)``.
    """
    axes, intrinsic, _ = parse_euler_sequence(seq)
    ang = check_last(as_float(angles), (3,), "angles")
    if degrees:
        ang = np.deg2rad(ang)
    qs = []
    for n, ax in enumerate(axes):
        h = ang[..., n] / 2
        e = np.zeros(h.shape + (4,))
        e[..., 0] = np.cos(h)
        e[..., 1 + ax] = np.sin(h)
        qs.append(e)
    q = qs[0]
    for e in qs[1:]:
        q = _Q.multiply(q, e) if intrinsic else _Q.multiply(e, q)
    return _Q.canonical(q)


@refusable
def euler_from_quaternion(q, seq, degrees=False, warn=True, normalize=False):
    """Euler angles ``(..., 3)`` of unit quaternions ``(..., 4)``; see :func:`euler_from_matrix`.

    The angles of :func:`matrix_from_quaternion` of ``q`` (same ranges and gimbal-lock
    choice as :func:`euler_from_matrix`); ``q`` and ``-q`` give the same angles.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Unit quaternions ``[s, x, y, z]`` (``ValueError`` otherwise, unless ``normalize=True``).
    seq : str
        Convention (see the module docstring).
    degrees : bool, optional
        Return degrees (default radians).
    warn : bool, optional
        Emit :class:`GimbalLockWarning` for rotations at or near gimbal lock.
    normalize : bool, optional
        Accept any non-zero quaternion (the rotation of ``q / |q|``).

    Returns
    -------
    ndarray, shape (..., 3)
        First and third angle in ``(-pi, pi]``; middle angle in ``[-pi/2, pi/2]``
        (Tait-Bryan) or ``[0, pi]`` (proper Euler).

    Raises
    ------
    ValueError
        If ``seq`` is not a valid Euler sequence or ``q`` is not unit (and ``normalize``
        is false).

    Warns
    -----
    GimbalLockWarning
        With ``warn=True``, at or near gimbal lock.
    """
    return euler_from_matrix(matrix_from_quaternion(q, normalize=normalize), seq,
                             degrees=degrees, warn=warn, check=False)


def _unit_axis(axis, angle=None):
    axis = check_last(as_float(axis), (3,), "axis")
    n = np.sqrt(np.einsum("...i,...i->...", axis, axis))
    zero = n == 0
    if np.any(zero):
        shape = np.broadcast_shapes(zero.shape, np.shape(angle)) if angle is not None else None
        if angle is None or np.any(np.broadcast_to(zero, shape) & (np.broadcast_to(as_float(angle), shape) != 0)):
            raise ValueError("axis has zero length: a rotation axis needs a direction")
    return axis / np.where(zero, 1.0, n)[..., None]


def unit_axis(axis, angle=None):
    """Rotation axes scaled to unit length.

    Parameters
    ----------
    axis : array_like, shape (..., 3)
        Rotation axes, any non-zero length.
    angle : array_like, shape (...), optional
        The angles that go with the axes: a zero axis is accepted where its angle is 0
        (no rotation needs no direction) and returned as zeros.

    Returns
    -------
    ndarray, shape (..., 3)
        ``axis / |axis|`` (zeros for an accepted zero axis); the shape of ``axis``.

    Raises
    ------
    ValueError
        For a zero axis (with a non-zero angle, when ``angle`` is given).
    """
    return _unit_axis(axis, angle)


def matrix_from_axis_angle(axis, angle):
    r"""Rodrigues' formula: rotation by ``angle`` about ``axis``.

    .. math:: R = I + \sin\theta\,[n]_\times + (1 - \cos\theta)\,[n]_\times^2

    Parameters
    ----------
    axis : array_like, shape (..., 3)
        Rotation axes; normalised here (a zero axis raises ``ValueError`` unless the
        angle is 0).
    angle : array_like, shape (...)
        Angles in radians (right-handed about the axis); broadcasts against the leading
        dimensions of ``axis``.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        Rotation matrices, with the broadcast leading shape of ``axis`` and ``angle``.

    Raises
    ------
    ValueError
        For a zero axis with a non-zero angle, or ``axis`` not of shape ``(..., 3)``.
    """
    angle = as_float(angle)
    n = _unit_axis(axis, angle)
    lead = np.broadcast_shapes(n.shape[:-1], angle.shape)
    n = np.broadcast_to(n, lead + (3,))
    th = np.broadcast_to(angle, lead)
    K = np.zeros(lead + (3, 3))
    K[..., 0, 1], K[..., 0, 2] = -n[..., 2], n[..., 1]
    K[..., 1, 0], K[..., 1, 2] = n[..., 2], -n[..., 0]
    K[..., 2, 0], K[..., 2, 1] = -n[..., 1], n[..., 0]
    s = np.sin(th)[..., None, None]
    c1 = (1.0 - np.cos(th))[..., None, None]
    return np.eye(3) + s * K + c1 * (K @ K)


class _NotUnit(Exception):
    """Raised inside a block; the caller reports on the whole input."""


# The fast kernel below evaluates the same entries as matrix_from_quaternion_textbook
# (the printed 3 x 3 formula), scaled by f = 2 / |q|^2 so that round-off in |q| never
# makes R non-orthonormal. Per block, every product is one contiguous row (long, SIMD-friendly
# ufunc loops, no temporaries), the nine entries are written as rows of T in row-major
# order, and one transposing copy puts each (3, 3) matrix contiguously into the result.
#   D = x x, y y, z z      C = x y, y z, x z      S = s z, s x, s y      (each times f)
#   R00, R11, R22 = 1 - (sum of the other two D)   R01, R12 = C - S (first two)
#   R10, R21 = C + S (first two)                   R02, R20 = x z f +- s y f
# Blocks of 16384 (T is 1.2 MB: in L2) measured fastest here; the kernel calls no BLAS, so
# the block size never triggers OpenBLAS threads.
_MAT_BLOCK = 16384


def _mat_kernel_factory(check):
    # Accept |q|^2 within [lo, hi] on the fly; anything else (NaN included, as min and max
    # propagate it) goes to _Q.check_unit through _NotUnit for the message.
    lo, hi = 1.0 - 2 * _Q.UNIT_TOLERANCE, 1.0 + 2 * _Q.UNIT_TOLERANCE
    scratch = {}   # this call's work arrays, reused block after block (one factory per call)

    def kernel(q, out):
        m = len(q)
        if scratch.get("m") != m:
            scratch.update(m=m, qt=np.empty((4, m)), f=np.empty(m), P=np.empty((11, m)),
                           T=np.empty((9, m)))
        qt, f, P, T = (scratch[k] for k in ("qt", "f", "P", "T"))
        np.copyto(qt, q.T)                            # s, x, y, z as contiguous rows
        s, x, y, z = qt
        D, C, S = P[0:5], P[5:8], P[8:11]
        np.multiply(qt[1:], qt[1:], out=D[:3])        # x x, y y, z z
        np.multiply(s, s, out=f)
        f += D[0]
        f += D[1]
        f += D[2]                                     # |q|^2
        if check and m and not (f.min() >= lo and f.max() <= hi):
            raise _NotUnit
        np.divide(2.0, f, out=f)                      # f = 2 / |q|^2
        np.multiply(qt[1:3], qt[2:4], out=C[:2])      # x y, y z
        np.multiply(x, z, out=C[2])                   # x z
        np.multiply(s, qt[3:0:-2], out=S[:2])         # s z, s x
        np.multiply(s, y, out=S[2])                   # s y
        P[:3] *= f
        P[5:] *= f                                    # every product times f
        np.copyto(D[3:], D[:2])                       # D = xx, yy, zz, xx, yy: pairs are slices
        np.add(D[1:4], D[2:5], out=T[0::4])           # (y y + z z) f, (z z + x x) f, (x x + y y) f
        np.subtract(1.0, T[0::4], out=T[0::4])        # R00, R11, R22
        np.subtract(C[:2], S[:2], out=T[1:6:4])       # R01 = (x y - s z) f, R12 = (y z - s x) f
        np.add(C[:2], S[:2], out=T[3::4])             # R10 = (x y + s z) f, R21 = (y z + s x) f
        np.add(C[2], S[2], out=T[2])                  # R02 = (x z + s y) f
        np.subtract(C[2], S[2], out=T[6])             # R20 = (x z - s y) f
        np.copyto(out.reshape(m, 9), T.T)             # T's columns are the ravelled matrices
    return kernel


def matrix_from_quaternion(q, normalize=False):
    r"""Rotation matrices of unit quaternions ``q = [s, a, b, c]`` (column vectors).

    .. math:: R = \begin{bmatrix}
        1-2b^2-2c^2 & 2ab-2sc & 2ac+2sb\\
        2ab+2sc & 1-2a^2-2c^2 & 2bc-2sa\\
        2ac-2sb & 2bc+2sa & 1-2a^2-2b^2\end{bmatrix}

    (The handout prints the transpose, with a typo in entry (2, 3); notebook 07.)

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Unit quaternions: ``ValueError`` if ``| |q| - 1 |`` exceeds
        :data:`kinlab.quaternions.UNIT_TOLERANCE`, unless ``normalize=True``. The formula
        used divides by ``|q|^2``, so the result is orthonormal to round-off.
    normalize : bool, optional
        Accept any non-zero quaternion (the rotation of ``q / |q|``).

    Returns
    -------
    ndarray, shape (..., 3, 3)
        Rotation matrices (column vectors: ``R @ v`` equals
        :func:`kinlab.quaternions.rotate` of ``v``); ``q`` and ``-q`` give the same matrix.

    Raises
    ------
    ValueError
        If ``q`` is not of shape ``(..., 4)``, or not unit (and ``normalize`` is false), or
        zero or not finite (with ``normalize=True``).

    Notes
    -----
    The entries are computed by a fast kernel (products as contiguous rows, combined row
    by row, then one transposing copy); :func:`matrix_from_quaternion_textbook` is the
    printed formula line by line, and gives the same matrices to round-off for ``|q| = 1``.
    """
    q = check_last(as_float(q), (4,), "q")
    if normalize:
        q = _Q.normalize(q)
    try:
        return blockwise(_mat_kernel_factory(not normalize), [q], [(4,)], (3, 3),
                         block=_MAT_BLOCK, into=True)
    except _NotUnit:
        _Q.check_unit(q)  # raises with the worst norm over the whole input
        # both tests agree except within round-off of the tolerance: accept
        return blockwise(_mat_kernel_factory(False), [q], [(4,)], (3, 3),
                         block=_MAT_BLOCK, into=True)


def matrix_from_quaternion_textbook(q, normalize=False):
    r"""Rotation matrices of unit quaternions ``q = [s, a, b, c]``, the formula as printed.

    .. math:: R = \begin{bmatrix}
        1-2b^2-2c^2 & 2ab-2sc & 2ac+2sb\\
        2ab+2sc & 1-2a^2-2c^2 & 2bc-2sa\\
        2ac-2sb & 2bc+2sa & 1-2a^2-2b^2\end{bmatrix}

    The reference for :func:`matrix_from_quaternion`, which computes the same matrices
    faster. The formula holds for ``|q| = 1`` only: inside
    :data:`kinlab.quaternions.UNIT_TOLERANCE` it is off by about ``| |q|^2 - 1 |`` (the
    fast kernel divides by ``|q|^2`` instead).

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Unit quaternions (``ValueError`` otherwise, unless ``normalize=True``).
    normalize : bool, optional
        Accept any non-zero quaternion (the rotation of ``q / |q|``).

    Returns
    -------
    ndarray, shape (..., 3, 3)
        Rotation matrices (column vectors).

    Raises
    ------
    ValueError
        If ``q`` is not of shape ``(..., 4)``, or not unit (and ``normalize`` is false).
    """
    s, a, b, c = np.moveaxis(_Q.as_rotation(q, normalize), -1, 0)
    R = np.array([[1 - 2*b**2 - 2*c**2, 2*a*b - 2*s*c, 2*a*c + 2*s*b],
                  [2*a*b + 2*s*c, 1 - 2*a**2 - 2*c**2, 2*b*c - 2*s*a],
                  [2*a*c - 2*s*b, 2*b*c + 2*s*a, 1 - 2*a**2 - 2*b**2]])
    return np.moveaxis(R, (0, 1), (-2, -1))


def _quat_from_matrix_kernel(R):
    R00, R01, R02 = R[:, 0, 0], R[:, 0, 1], R[:, 0, 2]
    R10, R11, R12 = R[:, 1, 0], R[:, 1, 1], R[:, 1, 2]
    R20, R21, R22 = R[:, 2, 0], R[:, 2, 1], R[:, 2, 2]
    tr = R00 + R11 + R22
    # Shepperd (1978): 4 q_m q for the largest of q_m^2 in {s, x, y, z}; each candidate is
    # proportional to q, and the one with the largest diagonal term is well conditioned.
    K = np.empty((4, len(tr), 4))
    K[0] = np.stack([1 + tr, R21 - R12, R02 - R20, R10 - R01], -1)
    K[1] = np.stack([R21 - R12, 1 + R00 - R11 - R22, R01 + R10, R02 + R20], -1)
    K[2] = np.stack([R02 - R20, R01 + R10, 1 - R00 + R11 - R22, R12 + R21], -1)
    K[3] = np.stack([R10 - R01, R02 + R20, R12 + R21, 1 - R00 - R11 + R22], -1)
    pick = np.argmax(np.stack([tr, R00, R11, R22], -1), axis=-1)
    q = K[pick, np.arange(len(tr))]
    q /= np.sqrt(np.einsum("ij,ij->i", q, q))[:, None]
    return q


def quaternion_from_matrix(R, check=True):
    """Unit quaternions (``s >= 0``) of rotation matrices, by Shepperd's method.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices.
    check : bool, optional
        Refuse non-rotations (see :func:`check_rotation_matrix`). With ``check=False``
        any ``(..., 3, 3)`` input is accepted, and the result means nothing for a
        matrix that is not a rotation.

    Returns
    -------
    ndarray, shape (..., 4)
        Unit quaternions ``[s, x, y, z]``. Canonical sign: ``s >= 0``, and for half turns
        (``s = 0``) the first non-zero vector component positive.

    Raises
    ------
    ValueError
        If ``R`` is not of shape ``(..., 3, 3)``, or (with ``check=True``) not a rotation.
    """
    R = as_float(R)
    if check:
        check_rotation_matrix(R)
    else:
        check_last(R, (3, 3), "R")
    return _Q.canonical(blockwise(_quat_from_matrix_kernel, [R], [(3, 3)], (4,)))


def quaternion_from_axis_angle(axis, angle):
    r"""``[cos(theta/2), sin(theta/2) n]`` for the unit axis ``n`` (``axis`` is normalised).

    Returns the quaternion as the formula gives it (``s < 0`` for ``|angle| > pi``), so
    ``angle`` and ``angle + 2 pi`` give ``q`` and ``-q``: the double cover.

    Parameters
    ----------
    axis : array_like, shape (..., 3)
        Rotation axes, any non-zero length (a zero axis is accepted only with angle 0).
    angle : array_like, shape (...)
        Angles in radians, right-handed about the axis; broadcasts against the leading
        dimensions of ``axis``.

    Returns
    -------
    ndarray, shape (..., 4)
        Unit quaternions ``[s, x, y, z]``, with the broadcast leading shape.

    Raises
    ------
    ValueError
        For a zero axis with a non-zero angle, or ``axis`` not of shape ``(..., 3)``.
    """
    angle = as_float(angle)
    n = _unit_axis(axis, angle)
    h = angle / 2
    lead = np.broadcast_shapes(n.shape[:-1], angle.shape)
    out = np.empty(lead + (4,))
    out[..., 0] = np.cos(h)
    out[..., 1:] = np.sin(h)[..., None] * n
    return out


def axis_angle_from_quaternion(q, normalize=False):
    """Axis and angle of unit quaternions.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Unit quaternions ``[s, x, y, z]`` (``ValueError`` otherwise, unless
        ``normalize=True``); ``q`` and ``-q`` give the same result.
    normalize : bool, optional
        Accept any non-zero quaternion (the rotation of ``q / |q|``).

    Returns
    -------
    axis : ndarray, shape (..., 3)
        Unit axis. At angle 0 the axis is undefined and ``[1, 0, 0]`` is returned; at
        angle pi both ``n`` and ``-n`` are valid and the one whose first non-zero
        component is positive is returned.
    angle : ndarray, shape (...)
        In radians, in ``[0, pi]``.

    Raises
    ------
    ValueError
        If ``q`` is not unit (and ``normalize`` is false).
    """
    q = _Q.as_rotation(q, normalize)
    q = q / _Q.norm(q)[..., None]
    # a half turn computed in floating point has |s| ~ 1e-17 of either sign; treat it
    # as exactly 0 so the documented choice of axis sign applies
    q = np.where((np.abs(q[..., 0]) < 1e-14)[..., None], q * np.array([0.0, 1, 1, 1]), q)
    q = _Q.canonical(q)
    v = q[..., 1:]
    vn = np.sqrt(np.einsum("...i,...i->...", v, v))
    angle = 2.0 * np.arctan2(vn, q[..., 0])
    zero = vn == 0
    axis = np.where(zero[..., None], np.array([1.0, 0.0, 0.0]), v / np.where(zero, 1.0, vn)[..., None])
    return axis, angle


def axis_angle_from_matrix(R, check=True):
    """Axis ``(..., 3)`` and angle ``(...)`` in ``[0, pi]`` of rotation matrices.

    The axis is the eigenvector with eigenvalue 1 and ``cos(angle) = (trace - 1) / 2``;
    computed through :func:`quaternion_from_matrix` for accuracy near 0 and pi. See
    :func:`axis_angle_from_quaternion` for the axis returned at 0 and pi.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices.
    check : bool, optional
        Refuse non-rotations (see :func:`check_rotation_matrix`).

    Returns
    -------
    axis : ndarray, shape (..., 3)
        Unit axes.
    angle : ndarray, shape (...)
        In radians, in ``[0, pi]``.

    Raises
    ------
    ValueError
        If ``R`` is not of shape ``(..., 3, 3)``, or (with ``check=True``) not a rotation.
    """
    return axis_angle_from_quaternion(quaternion_from_matrix(R, check=check))


def quaternion_from_rotation_vector(r):
    """Unit quaternions of rotation vectors ``r = angle * axis`` (the exponential map).

    ``exp(r / 2) = [cos(|r| / 2), sin(|r| / 2) r / |r|]``: the formula's sign, so ``s < 0``
    for ``|r| > pi`` (as :func:`quaternion_from_axis_angle`).

    Parameters
    ----------
    r : array_like, shape (..., 3)
        Rotation vectors (radians).

    Returns
    -------
    ndarray, shape (..., 4)
        Unit quaternions ``[s, x, y, z]`` with ``s = cos(|r| / 2)``.
    """
    return _Q.exp(check_last(as_float(r), (3,), "r") / 2.0)


def rotation_vector_from_quaternion(q, normalize=False):
    """Rotation vectors ``angle * axis`` of unit quaternions, angle in ``[0, pi]`` (the log map).

    ``2 log(q)`` of the canonical sign of ``q``, so ``q`` and ``-q`` give the same vector.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Unit quaternions ``[s, x, y, z]`` (``ValueError`` otherwise, unless
        ``normalize=True``).
    normalize : bool, optional
        Accept any non-zero quaternion (the rotation of ``q / |q|``).

    Returns
    -------
    ndarray, shape (..., 3)
        Rotation vectors (radians), of length in ``[0, pi]``.

    Raises
    ------
    ValueError
        If ``q`` is not unit (and ``normalize`` is false).
    """
    q = _Q.as_rotation(q, normalize)
    return 2.0 * _Q.log(_Q.canonical(q / _Q.norm(q)[..., None]))


def matrix_from_rotation_vector(r):
    """Rotation matrices ``(..., 3, 3)`` of rotation vectors ``(..., 3)``.

    Through :func:`quaternion_from_rotation_vector` and :func:`matrix_from_quaternion`.

    Parameters
    ----------
    r : array_like, shape (..., 3)
        Rotation vectors ``angle * axis`` (radians).

    Returns
    -------
    ndarray, shape (..., 3, 3)
        Rotation matrices (column vectors).
    """
    return matrix_from_quaternion(quaternion_from_rotation_vector(r))


def rotation_vector_from_matrix(R, check=True):
    """Rotation vectors ``(..., 3)`` of rotation matrices (angle in ``[0, pi]``).

    Through :func:`quaternion_from_matrix` and :func:`rotation_vector_from_quaternion`.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices.
    check : bool, optional
        Refuse non-rotations (see :func:`check_rotation_matrix`).

    Returns
    -------
    ndarray, shape (..., 3)
        Rotation vectors ``angle * axis`` (radians), of length in ``[0, pi]``.

    Raises
    ------
    ValueError
        If ``R`` is not of shape ``(..., 3, 3)``, or (with ``check=True``) not a rotation.
    """
    return rotation_vector_from_quaternion(quaternion_from_matrix(R, check=check))


def angle_between(R1, R2, check=True):
    r"""Geodesic angle in ``[0, pi]`` between rotation matrices: the angle of :math:`R_1^\mathsf{T} R_2`.

    Uses :math:`\theta = \operatorname{atan2}(\tfrac12\|\mathrm{vee}(A - A^\mathsf{T})\|,
    \tfrac12(\operatorname{tr}A - 1))`, accurate at both ends, instead of the
    ``arccos`` of the trace alone.

    Parameters
    ----------
    R1, R2 : array_like, shape (..., 3, 3)
        Rotation matrices; leading dimensions broadcast.
    check : bool, optional
        Refuse matrices that are not rotations (``ValueError``, see
        :func:`check_rotation_matrix`): for a reflection or a squashed matrix the formula
        gives a number that is no angle (``diag(1, 1, -1)`` would be 0 from ``I``).

    Returns
    -------
    ndarray, shape (...)
        Angles in radians, in ``[0, pi]``.

    Raises
    ------
    ValueError
        If ``R1`` or ``R2`` is not of shape ``(..., 3, 3)``, or (with ``check=True``) not
        a rotation.
    """
    R1 = check_last(as_float(R1), (3, 3), "R1")
    R2 = check_last(as_float(R2), (3, 3), "R2")
    if check:
        check_rotation_matrix(R1, name="R1")
        check_rotation_matrix(R2, name="R2")
    A = np.swapaxes(R1, -1, -2) @ R2
    w = np.stack([A[..., 2, 1] - A[..., 1, 2], A[..., 0, 2] - A[..., 2, 0],
                  A[..., 1, 0] - A[..., 0, 1]], -1)
    s = 0.5 * np.sqrt(np.einsum("...i,...i->...", w, w))
    c = 0.5 * (A[..., 0, 0] + A[..., 1, 1] + A[..., 2, 2] - 1.0)
    return np.arctan2(s, c)


def orthonormality_error(M):
    r"""Largest entry of :math:`|M^\mathsf{T} M - I|` (0 for a rotation).

    Measures only orthonormality: a reflection (determinant -1) also scores 0.

    Parameters
    ----------
    M : array_like, shape (..., 3, 3)
        Any matrices.

    Returns
    -------
    ndarray, shape (...)
        The largest absolute entry of ``M.T @ M - I`` for each matrix.
    """
    M = check_last(as_float(M), (3, 3), "M")
    E = np.swapaxes(M, -1, -2) @ M - np.eye(3)
    return np.abs(E).max(axis=(-1, -2))


def is_rotation_matrix(R, tol=1e-6):
    """Which matrices are rotations: orthonormal to within ``tol`` and determinant +1.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Any matrices.
    tol : float, optional
        Largest accepted entry of ``|R^T R - I|`` (:func:`orthonormality_error`).

    Returns
    -------
    ndarray of bool, shape (...)
        ``True`` for rotations (``False`` for reflections and for NaN or infinity).

    Raises
    ------
    ValueError
        If ``R`` is not of shape ``(..., 3, 3)``.
    """
    R = check_last(as_float(R), (3, 3), "R")
    return (orthonormality_error(R) <= tol) & (np.linalg.det(R) > 0)


def check_rotation_matrix(R, tol=1e-6, name="R"):
    """Raise ``ValueError`` unless every matrix in ``R`` is a rotation (see :func:`is_rotation_matrix`).

    The message gives the worst orthonormality error and determinant, and the fix; a
    matrix holding NaN or infinity is named as such.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Matrices meant as rotations.
    tol : float, optional
        Largest accepted entry of ``|R^T R - I|``.
    name : str, optional
        What to call ``R`` in the message.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        ``R`` as a float array.

    Raises
    ------
    ValueError
        If ``R`` is not of shape ``(..., 3, 3)``, holds NaN or infinity, or any matrix is
        not a rotation.
    """
    R = check_last(as_float(R), (3, 3), name)
    nonfinite = ~np.all(np.isfinite(R), axis=(-1, -2))
    if np.any(nonfinite):
        where = "" if R.ndim == 2 else f" ({int(np.count_nonzero(nonfinite))} of {nonfinite.size} matrices)"
        raise ValueError(f"{name} is not a rotation matrix: it holds NaN or infinity{where};"
                         " find where the non-finite value came from.")
    err = orthonormality_error(R)
    det = np.linalg.det(R)
    bad = ~((err <= tol) & (det > 0))
    if np.any(bad):
        k = int(np.argmax(np.where(bad, err + (det <= 0), -1.0).ravel()))
        count = int(np.count_nonzero(bad))
        where = "" if R.ndim == 2 else f" ({count} of {bad.size} matrices; worst shown)"
        raise ValueError(
            f"{name} is not a rotation matrix: max |R^T R - I| = {err.flat[k]:.3g}, det = {det.flat[k]:.6g}"
            f" (need orthonormal columns and det = +1, tolerance {tol:g}){where}."
            " kinlab.rotations.nearest_rotation gives the closest rotation."
        )
    return R


def nearest_rotation(M):
    r"""The rotation closest to ``M`` in the Frobenius norm (the polar factor), via the SVD.

    :math:`M = U \Sigma V^\mathsf{T} \Rightarrow R = U\,\mathrm{diag}(1, 1, \det UV^\mathsf{T})\,V^\mathsf{T}`.
    For a matrix of rank 1 or 0 (such as the halfway lerp of two rotations 180 deg
    apart) the answer is not unique; a ``RuntimeWarning`` says so and one of them is
    returned.

    Parameters
    ----------
    M : array_like, shape (..., 3, 3)
        Any matrices (e.g. a drifted or interpolated rotation).

    Returns
    -------
    ndarray, shape (..., 3, 3)
        Rotation matrices (determinant +1).

    Warns
    -----
    RuntimeWarning
        If some matrix has rank < 2, so that its nearest rotation is not unique.
    """
    M = check_last(as_float(M), (3, 3), "M")
    U, S, Vt = np.linalg.svd(M)
    if np.any(S[..., 1] <= 1e-12 * np.maximum(S[..., 0], 1e-300)):
        warnings.warn("nearest_rotation: the matrix has rank < 2, so its nearest rotation is"
                      " not unique; one of them is returned", RuntimeWarning, stacklevel=2)
    d = np.sign(np.linalg.det(U @ Vt))
    d = np.where(d == 0, 1.0, d)
    U = U.copy()
    U[..., :, 2] *= d[..., None]
    return U @ Vt


def random_matrix(shape=(), rng=None):
    """Uniformly distributed random rotation matrices (seedable).

    The matrices of :func:`random_quaternion` with the same ``shape`` and ``rng``.

    Parameters
    ----------
    shape : int or tuple of int, optional
        Leading shape of the result; ``()`` (the default) gives one matrix.
    rng : numpy.random.Generator or int, optional
        Generator or seed, as for :func:`random_quaternion`.

    Returns
    -------
    ndarray, shape (*shape, 3, 3)
        Rotation matrices.
    """
    return matrix_from_quaternion(random_quaternion(shape, rng))


#: Old name of :func:`random_matrix` (use that).
random_matrices = random_matrix
