r"""Quaternion algebra on arrays.

.. rubric:: Conventions

* Hamilton quaternions stored **scalar first**: ``q = [s, x, y, z]`` is
  :math:`s + x\,i + y\,j + z\,k` with :math:`i^2 = j^2 = k^2 = ijk = -1`; this is the
  lecture's ``[s, v]``.
* The product ``multiply(p, q)`` is :math:`pq`. As rotations, ``multiply(q2, q1)``
  applies ``q1`` first, exactly like ``R2 @ R1``.
* A unit quaternion :math:`q = [\cos\frac\theta2, \sin\frac\theta2\,\hat n]` rotates
  vectors by :math:`\theta` about the unit axis :math:`\hat n` (right-handed):
  :math:`v' = q\,[0, v]\,q^{-1}`.
* ``q`` and ``-q`` are the same rotation. Functions that return a rotation quaternion
  say which sign they return; :func:`canonical` picks ``s >= 0``.
* Where a *rotation* is required, a quaternion must be unit to within
  :data:`UNIT_TOLERANCE`; otherwise ``ValueError`` says how far from unit it is. Inside
  the tolerance the formulas used are scale-invariant, so round-off in ``|q|`` never
  leaks into the result. Pass ``normalize=True`` to accept any non-zero quaternion.
* Interop with SciPy (scalar **last**) goes through :func:`to_scipy` / :func:`from_scipy`.
* Every function broadcasts over leading dimensions: ``(..., 4)`` quaternions,
  ``(..., 3)`` vectors.

Examples
--------
>>> import numpy as np
>>> from kinlab import quaternions as Q
>>> qx = np.array([np.cos(np.pi / 4), np.sin(np.pi / 4), 0, 0])   # 90 deg about x
>>> Q.rotate(qx, [0.0, 1.0, 0.0]).round(12)                         # y -> z
array([0., 0., 1.])
>>> Q.multiply([0, 1, 0, 0], [0, 0, 1, 0])                          # i j = k
array([0., 0., 0., 1.])
"""

from __future__ import annotations

import numpy as np

from ._array import as_float, blockwise, check_last

__all__ = [
    "UNIT_TOLERANCE",
    "identity",
    "multiply",
    "multiply_textbook",
    "conjugate",
    "norm",
    "normalize",
    "inverse",
    "dot",
    "rotate",
    "canonical",
    "angle_between",
    "as_quaternion",
    "as_rotation",
    "check_unit",
    "is_unit",
    "exp",
    "log",
    "power",
    "random_quaternion",
    "to_scipy",
    "from_scipy",
]

#: Largest accepted | |q| - 1 | where a unit quaternion (a rotation) is required.
UNIT_TOLERANCE = 1e-6


def _q(q, name="q"):
    return check_last(as_float(q), (4,), name)


def identity(shape=()):
    """The identity rotation ``[1, 0, 0, 0]``, repeated to ``shape + (4,)``.

    Parameters
    ----------
    shape : int or tuple of int, optional
        Leading shape of the result; ``()`` (the default) gives a single quaternion.

    Returns
    -------
    ndarray, shape (*shape, 4)
        Copies of ``[1, 0, 0, 0]`` (scalar first).

    Examples
    --------
    >>> from kinlab import quaternions as Q
    >>> Q.identity()
    array([1., 0., 0., 0.])
    >>> Q.identity(2).shape
    (2, 4)
    """
    out = np.zeros(tuple(np.atleast_1d(shape)) + (4,) if shape != () else (4,))
    out[..., 0] = 1.0
    return out


# Blocks for the product: its kernel writes into the result and keeps one work row, so a
# longer block (16384 quaternions, 512 KiB per operand) costs less per call; 10.0-12.4 ns
# per product here against 11.1-14.2 ns with blocks of 4096.
_MUL_BLOCK = 16384


def _mul_kernel_factory():
    # Cayley-Dickson form: q = a + b j with complex a = s + x i, b = y + z i; then
    # (a1 + b1 j)(a2 + b2 j) = (a1 a2 - b1 conj(b2)) + (a1 b2 + b1 conj(a2)) j.
    # Four complex products instead of sixteen real ones; the result equals, to round-off,
    # the textbook [s1 s2 - v1.v2, s1 v2 + s2 v1 + v1 x v2] of multiply_textbook below
    # (tests/test_textbook_forms.py checks the two against each other; tests/test_quaternions.py
    # checks multiply against SciPy). Every operation writes in place: into the result's two
    # complex columns and one work row reused block after block (one factory per call).
    scratch = {}

    def kernel(p, q, out):
        m = len(p)
        if scratch.get("m") != m:
            scratch.update(m=m, t=np.empty(m, np.complex128))
        t = scratch["t"]
        pc, qc, oc = p.view(np.complex128), q.view(np.complex128), out.view(np.complex128)
        a1, b1, a2, b2 = pc[:, 0], pc[:, 1], qc[:, 0], qc[:, 1]
        np.multiply(a1, a2, out=oc[:, 0])
        np.conjugate(b2, out=t)
        t *= b1
        oc[:, 0] -= t                                 # a1 a2 - b1 conj(b2)
        np.multiply(a1, b2, out=oc[:, 1])
        np.conjugate(a2, out=t)
        t *= b1
        oc[:, 1] += t                                 # a1 b2 + b1 conj(a2)
    return kernel


def multiply(p, q):
    r"""Hamilton product :math:`pq`.

    .. math:: [s_1, v_1]\,[s_2, v_2] = [s_1 s_2 - v_1\cdot v_2,\;
              s_1 v_2 + s_2 v_1 + v_1 \times v_2]

    Not commutative (:math:`pq - qp = [0, 2\,v_1\times v_2]`), associative. For unit
    quaternions, ``multiply(q2, q1)`` is the rotation ``q1`` followed by ``q2``.

    Computed in a fused complex form (two complex numbers per quaternion) for speed;
    :func:`multiply_textbook` is the formula above line by line, and gives the same
    result to round-off.

    Parameters
    ----------
    p, q : array_like, shape (..., 4)
        Any quaternions ``[s, x, y, z]`` (not necessarily unit); leading dimensions
        broadcast.

    Returns
    -------
    ndarray, shape (..., 4)
        The product :math:`pq`, with the broadcast leading shape of ``p`` and ``q``.

    See Also
    --------
    multiply_textbook : The same product, written as the formula.

    Examples
    --------
    >>> from kinlab import quaternions as Q
    >>> Q.multiply([0, 0, 1, 0], [0, 1, 0, 0])          # j i = -k
    array([ 0.,  0.,  0., -1.])
    """
    return blockwise(_mul_kernel_factory(), [_q(p, "p"), _q(q, "q")], [(4,), (4,)], (4,),
                     block=_MUL_BLOCK, into=True)


def multiply_textbook(p, q):
    r"""Hamilton product :math:`pq` written as the textbook formula, one line per part.

    .. math:: [s_1, v_1]\,[s_2, v_2] = [s_1 s_2 - v_1\cdot v_2,\;
              s_1 v_2 + s_2 v_1 + v_1 \times v_2]

    The reference for :func:`multiply`, which computes the same product (to round-off)
    in a faster, less readable form.

    Parameters
    ----------
    p, q : array_like, shape (..., 4)
        Any quaternions ``[s, x, y, z]`` (not necessarily unit); leading dimensions
        broadcast.

    Returns
    -------
    ndarray, shape (..., 4)
        The product :math:`pq`, with the broadcast leading shape of ``p`` and ``q``.

    See Also
    --------
    multiply : The fast form used everywhere else.
    """
    p, q = np.broadcast_arrays(_q(p, "p"), _q(q, "q"))
    s1, v1 = p[..., 0], p[..., 1:]
    s2, v2 = q[..., 0], q[..., 1:]
    s = s1 * s2 - np.einsum("...i,...i->...", v1, v2)                    # s1 s2 - v1 . v2
    v = s1[..., None] * v2 + s2[..., None] * v1 + np.cross(v1, v2)     # s1 v2 + s2 v1 + v1 x v2
    return np.concatenate([s[..., None], v], axis=-1)


def conjugate(q):
    """Conjugate ``[s, -v]``. For a unit quaternion this is the inverse rotation.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Any quaternions ``[s, x, y, z]``.

    Returns
    -------
    ndarray, shape (..., 4)
        ``[s, -x, -y, -z]`` (a new array).
    """
    q = _q(q)
    out = -q
    out[..., 0] = q[..., 0]
    return out


#: Sums of squares inside this open range are computed without overflow or loss to underflow;
#: outside it the components are scaled by their largest magnitude first.
_SAFE_SQUARES = (1e-280, 1e280)


def _scaled(q):
    """``(q / m, m)`` with ``m`` the largest ``|component|`` of each quaternion (1 where it is 0)."""
    m = np.max(np.abs(q), axis=-1)
    m = np.where((m > 0) & np.isfinite(m), m, 1.0)
    return q / m[..., None], m


def _norm2_and_scale(q):
    """``(n2, m)`` with ``|q|^2 = m^2 n2`` and no overflow or underflow in ``n2``.

    The plain sum of squares is used where it is safe (nearly always); quaternions with a
    tiny or huge norm (``1e-200``, ``1e200``) are scaled by their largest component first.
    """
    n2 = np.asarray(np.einsum("...i,...i->...", q, q))
    m = np.ones_like(n2)
    odd = ~((n2 > _SAFE_SQUARES[0]) & (n2 < _SAFE_SQUARES[1]))   # also NaN and inf
    if np.any(odd):
        odd &= np.all(np.isfinite(q), axis=-1)                   # those stay as they are
        qs, ms = _scaled(q[odd])
        n2[odd] = np.einsum("...i,...i->...", qs, qs)
        m[odd] = ms
    return n2, m


def norm(q):
    r"""Norm :math:`\|q\| = \sqrt{s^2 + x^2 + y^2 + z^2}`, shape ``(...)``.

    Accurate for any finite ``q``, however large or small (``norm([1e200, 0, 0, 0])`` is
    ``1e200``, not ``inf``).

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Any quaternions ``[s, x, y, z]``.

    Returns
    -------
    ndarray, shape (...)
        The Euclidean norm of each quaternion (a 0-d array for a single one).
    """
    q = _q(q)
    n2, m = _norm2_and_scale(q)
    return m * np.sqrt(n2)


def _nonfinite(q):
    """``None`` if every quaternion is finite, else ``(where, first bad one)`` for a message."""
    bad = ~np.all(np.isfinite(q), axis=-1)
    if not np.any(bad):
        return None
    k = int(np.argmax(bad.ravel()))
    index = tuple(int(i) for i in np.unravel_index(k, bad.shape))
    where = "" if q.ndim == 1 else f" ({int(np.count_nonzero(bad))} of {bad.size}; the first at index {index})"
    return where, q.reshape(-1, 4)[k].tolist()


def _refuse_nonfinite(q, what):
    found = _nonfinite(q)
    if found:
        raise ValueError(f"cannot {what} a quaternion holding NaN or infinity{found[0]}: {found[1]}")


def normalize(q):
    """``q / |q|``, accurate for any finite non-zero ``q`` (components are scaled first).

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Any finite, non-zero quaternions ``[s, x, y, z]``.

    Returns
    -------
    ndarray, shape (..., 4)
        Unit quaternions, the same sign as ``q``.

    Raises
    ------
    ValueError
        For a zero quaternion (it has no direction) and for NaN or infinite components
        (they have none either).
    """
    q = _q(q)
    _refuse_nonfinite(q, "normalize")
    n2, m = _norm2_and_scale(q)
    if np.any(n2 == 0):
        raise ValueError("cannot normalize a zero quaternion")
    return (q / m[..., None]) / np.sqrt(n2)[..., None]


def inverse(q):
    r"""Inverse :math:`q^{-1} = [s, -v] / \|q\|^2`, so that :math:`q q^{-1} = [1, 0, 0, 0]`.

    Components are scaled first, so tiny and huge quaternions invert without a spurious
    zero or overflow; the result overflows only where it must (``|q| < 1e-308``).

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Any non-zero quaternions ``[s, x, y, z]`` (not necessarily unit).

    Returns
    -------
    ndarray, shape (..., 4)
        :math:`q^{-1}`; for a unit quaternion this equals :func:`conjugate`.

    Raises
    ------
    ValueError
        If any quaternion is zero.
    """
    q = _q(q)
    n2, m = _norm2_and_scale(q)
    if np.any(n2 == 0):
        raise ValueError("a zero quaternion has no inverse")
    return (conjugate(q) / m[..., None]) / (n2 * m)[..., None]


def dot(p, q):
    """Four-dimensional dot product ``p . q`` (for unit quaternions, the cosine of the angle on S^3).

    Parameters
    ----------
    p, q : array_like, shape (..., 4)
        Quaternions; leading dimensions broadcast.

    Returns
    -------
    ndarray, shape (...)
        :math:`s_1 s_2 + x_1 x_2 + y_1 y_2 + z_1 z_2`.
    """
    return np.einsum("...i,...i->...", _q(p, "p"), _q(q, "q"))


def check_unit(q, name="q", tol=UNIT_TOLERANCE):
    """Raise ``ValueError`` unless every quaternion in ``q`` is unit to within ``tol``.

    The message gives the norm of the worst one and how to fix it; a quaternion holding
    NaN or infinity is named as such (its norm would say nothing).

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Quaternions ``[s, x, y, z]`` meant as rotations.
    name : str, optional
        What to call ``q`` in the message.
    tol : float, optional
        Largest accepted ``| |q| - 1 |``; default :data:`UNIT_TOLERANCE`.

    Returns
    -------
    ndarray, shape (..., 4)
        ``q`` as a float array, not normalised.

    Raises
    ------
    ValueError
        If ``q`` does not have shape ``(..., 4)``, holds NaN or infinity, or any
        quaternion is off unit by more than ``tol``.
    """
    q = _q(q, name)
    found = _nonfinite(q)
    if found:
        raise ValueError(f"{name} is not a unit quaternion: it holds NaN or infinity{found[0]}: {found[1]};"
                         " find where the non-finite value came from.")
    n = norm(q)
    bad = np.abs(n - 1.0) > tol
    if np.any(bad | ~np.isfinite(n)):
        worst = n.flat[np.argmax(np.where(np.isfinite(n), np.abs(n - 1.0), np.inf).ravel())]
        count = int(np.count_nonzero(bad | ~np.isfinite(n)))
        where = "" if q.ndim == 1 else f" ({count} of {n.size} are off; worst shown)"
        raise ValueError(
            f"{name} is not a unit quaternion: |{name}| = {worst:.9g}, off by {abs(worst - 1):.3g}"
            f" (tolerance {tol:g}){where}. A rotation needs |q| = 1: normalise it with"
            " kinlab.quaternions.normalize, or pass normalize=True."
        )
    return q


def is_unit(q, tol=UNIT_TOLERANCE):
    """Which quaternions are unit to within ``tol``: ``| |q| - 1 | <= tol``.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Quaternions ``[s, x, y, z]``.
    tol : float, optional
        Largest accepted ``| |q| - 1 |``; default :data:`UNIT_TOLERANCE`.

    Returns
    -------
    ndarray of bool, shape (...)
        ``True`` where the quaternion is unit (``False`` for NaN or infinity).
    """
    return np.abs(norm(q) - 1.0) <= tol


def _rotation_input(q, normalize, name="q"):
    """Validate a quaternion used as a rotation; return it with |q| = 1 exactly-ish."""
    q = _q(q, name)
    if normalize:
        return globals()["normalize"](q)
    check_unit(q, name)
    return q


def as_quaternion(q, name="q"):
    """Quaternions as a float64 array, checked for the shape ``(..., 4)`` (no norm check).

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Quaternions ``[s, x, y, z]``.
    name : str, optional
        The argument's name, for the error message.

    Returns
    -------
    ndarray, shape (..., 4)
        ``q`` as float64.

    Raises
    ------
    ValueError
        If the last dimension of ``q`` is not 4.
    """
    return _q(q, name)


def as_rotation(q, normalize=False, name="q"):
    """Quaternions used as rotations: checked unit (:func:`check_unit`), or normalised.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Quaternions ``[s, x, y, z]``.
    normalize : bool, optional
        Accept any non-zero quaternion and return ``q / |q|``; otherwise ``ValueError``
        unless ``q`` is unit to within :data:`UNIT_TOLERANCE` (and ``q`` is returned as given).
    name : str, optional
        The argument's name, for the error message.

    Returns
    -------
    ndarray, shape (..., 4)
        ``q`` as float64 (unit to within the tolerance), or ``q / |q|``.

    Raises
    ------
    ValueError
        If ``q`` is not of shape ``(..., 4)``, not unit (and ``normalize`` is false),
        zero, or not finite.
    """
    return _rotation_input(q, normalize, name)


def _rotate_kernel(q, v):
    n2 = np.einsum("ij,ij->i", q, q)
    s = q[:, 0]
    u = q[:, 1:]
    # v' = v + 2 s (u x v) + 2 u x (u x v), written for |q| possibly 1 +- round-off:
    # divide by |q|^2 so the result is the rotation of q / |q|.
    c = np.cross(u, v)
    cc = np.cross(u, c)
    f = (2.0 / n2)[:, None]
    return v + f * (s[:, None] * c + cc)


def rotate(q, v, normalize=False):
    r"""Rotate vectors: :math:`v' = q\,[0, v]\,q^{-1}`.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Unit quaternions (``ValueError`` otherwise, unless ``normalize=True``).
    v : array_like, shape (..., 3)
        Vectors; leading dimensions broadcast against those of ``q``.
    normalize : bool, optional
        Accept any non-zero ``q`` and rotate by ``q / |q|``.

    Returns
    -------
    ndarray, shape (..., 3)
        The rotated vectors, with the broadcast leading shape of ``q`` and ``v``.

    Raises
    ------
    ValueError
        If ``q`` is not unit (and ``normalize`` is false) or the shapes are wrong.
    """
    q = _rotation_input(q, normalize)
    v = check_last(as_float(v), (3,), "v")
    return blockwise(_rotate_kernel, [q, v], [(4,), (3,)], (3,))


def canonical(q):
    """The sign of ``q`` with ``s >= 0`` (``q`` and ``-q`` are the same rotation).

    Ties (``s == 0``, a half turn) are broken by making the first non-zero vector
    component positive, so the result is unique.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Quaternions ``[s, x, y, z]`` (any norm; not checked).

    Returns
    -------
    ndarray, shape (..., 4)
        ``q`` or ``-q``, whichever has the first non-zero component positive.

    Examples
    --------
    >>> from kinlab import quaternions as Q
    >>> Q.canonical([-1.0, 0.0, 0.0, 0.0])
    array([ 1., -0., -0., -0.])
    """
    q = _q(q)
    nz = q != 0
    first = np.argmax(nz, axis=-1)
    lead = np.take_along_axis(q, first[..., None], axis=-1)[..., 0]
    sign = np.where(lead < 0, -1.0, 1.0)
    return q * sign[..., None]


def angle_between(q1, q2, normalize=False):
    r"""Rotation angle between two orientations, in ``[0, pi]``.

    Equal to :math:`2\arccos|q_1\cdot q_2|` (the handout's shortest-path test uses
    :math:`q_1\cdot q_2`, the cosine of *half* this angle). Computed as
    :math:`4\arctan(\|q_1 - q_2'\| / \|q_1 + q_2'\|)` with :math:`q_2' = \pm q_2` on
    the near side, which stays accurate for tiny angles where ``arccos`` does not.

    Parameters
    ----------
    q1, q2 : array_like, shape (..., 4)
        Unit quaternions; leading dimensions broadcast.
    normalize : bool, optional
        Accept any non-zero quaternions and compare ``q1 / |q1|`` with ``q2 / |q2|``.

    Returns
    -------
    ndarray, shape (...)
        The angle of the rotation taking one orientation to the other, in radians, in
        ``[0, pi]``.

    Raises
    ------
    ValueError
        If ``q1`` or ``q2`` is not unit (and ``normalize`` is false).
    """
    q1 = _rotation_input(q1, normalize, "q1")
    q2 = _rotation_input(q2, normalize, "q2")
    q1 = q1 / norm(q1)[..., None]
    q2 = q2 / norm(q2)[..., None]
    sign = np.where(np.einsum("...i,...i->...", q1, q2) < 0, -1.0, 1.0)
    q2 = q2 * sign[..., None]
    return 4.0 * np.arctan2(norm(q1 - q2), norm(q1 + q2))


def exp(v):
    r"""Exponential of a pure quaternion :math:`[0, v]`: :math:`[\cos|v|, \sin|v|\,v/|v|]`.

    ``exp(theta / 2 * n)`` is the rotation by ``theta`` about the unit axis ``n``.

    Parameters
    ----------
    v : array_like, shape (..., 3)
        Vector parts of pure quaternions (for a rotation: half the angle in radians
        times the unit axis).

    Returns
    -------
    ndarray, shape (..., 4)
        Unit quaternions ``[s, x, y, z]`` with ``s = cos|v|`` (so ``s`` may be negative
        for ``|v| > pi/2``).

    Examples
    --------
    >>> import numpy as np
    >>> from kinlab import quaternions as Q
    >>> qx = Q.exp([np.pi / 4, 0.0, 0.0])             # 90 deg about x
    >>> qx.round(6)
    array([0.707107, 0.707107, 0.      , 0.      ])
    >>> Q.rotate(qx, [0.0, 1.0, 0.0]).round(12)       # y -> z
    array([0., 0., 1.])
    """
    v = check_last(as_float(v), (3,), "v")
    a = np.sqrt(np.einsum("...i,...i->...", v, v))
    out = np.empty(v.shape[:-1] + (4,))
    out[..., 0] = np.cos(a)
    out[..., 1:] = v * np.sinc(a / np.pi)[..., None]  # sin(a)/a, exact at a = 0
    return out


def log(q, normalize=False):
    r"""Logarithm of a unit quaternion: the vector :math:`v = \frac\theta2\,\hat n`
    with ``exp(v) == q``.

    The vector part's length is in ``[0, pi]``; it is ``<= pi/2`` exactly when
    ``s >= 0`` (use :func:`canonical` first for the shortest representative). For
    ``q = -1`` (a full turn) the direction is undefined and ``[pi, 0, 0]`` is returned.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Unit quaternions ``[s, x, y, z]``.
    normalize : bool, optional
        Accept any non-zero ``q`` and take the logarithm of ``q / |q|``.

    Returns
    -------
    ndarray, shape (..., 3)
        :math:`\frac\theta2\,\hat n`: half the rotation angle (radians) times the unit axis.

    Raises
    ------
    ValueError
        If ``q`` is not unit (and ``normalize`` is false).
    """
    q = _rotation_input(q, normalize)
    v = q[..., 1:]
    vn = np.sqrt(np.einsum("...i,...i->...", v, v))
    a = np.arctan2(vn, q[..., 0])          # half the rotation angle, in [0, pi]
    pos = vn > 0
    out = v * (a / np.where(pos, vn, 1.0))[..., None]
    # q = -1 exactly (a full turn): log is pi * n for any unit n; return pi * x
    full = ~pos & (q[..., 0] < 0)
    if np.any(full):
        out = np.where(full[..., None], np.array([np.pi, 0.0, 0.0]), out)
    return out


def power(q, t, normalize=False):
    r""":math:`q^t = \exp(t \log q)`: the rotation about the same axis by ``t`` times the angle.

    ``q`` is used as given (no sign flip), so ``power(-q, t)`` turns the long way.
    ``t`` broadcasts against the leading dimensions of ``q``.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Unit quaternions ``[s, x, y, z]``.
    t : float or array_like, shape (...)
        Exponents; ``t = 0`` gives the identity, ``t = 1`` gives ``q`` back.
    normalize : bool, optional
        Accept any non-zero ``q`` and use ``q / |q|``.

    Returns
    -------
    ndarray, shape (..., 4)
        Unit quaternions :math:`q^t`.

    Raises
    ------
    ValueError
        If ``q`` is not unit (and ``normalize`` is false).
    """
    q = _rotation_input(q, normalize)
    t = as_float(t)
    return exp(log(q) * t[..., None])


def random_quaternion(shape=(), rng=None):
    """Uniformly distributed random rotations as unit quaternions, ``s >= 0`` (seedable).

    Shoemake's subgroup algorithm: three uniform numbers per rotation.

    Parameters
    ----------
    shape : int or tuple of int, optional
        Leading shape of the result; ``()`` (the default) gives one quaternion.
    rng : numpy.random.Generator or int, optional
        Generator or seed (seeded runs give the same rotations every time); passed to
        ``numpy.random.default_rng``.

    Returns
    -------
    ndarray, shape (*shape, 4)
        Unit quaternions ``[s, x, y, z]``, canonical sign.
    """
    rng = np.random.default_rng(rng)
    shape = (shape,) if np.isscalar(shape) else tuple(shape)
    u1, u2, u3 = rng.random((3,) + shape)
    a, b = np.sqrt(1.0 - u1), np.sqrt(u1)
    q = np.stack(
        [a * np.sin(2 * np.pi * u2), a * np.cos(2 * np.pi * u2),
         b * np.sin(2 * np.pi * u3), b * np.cos(2 * np.pi * u3)], axis=-1)
    return canonical(q)


#: The old name of :func:`random_quaternion`.
random_unit = random_quaternion


def to_scipy(q):
    """Reorder ``[s, x, y, z]`` to SciPy's scalar-last ``[x, y, z, s]``.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Quaternions, scalar first (kinlab's order).

    Returns
    -------
    ndarray, shape (..., 4)
        The same quaternions, scalar last (as ``scipy.spatial.transform.Rotation.from_quat``
        takes them by default).

    See Also
    --------
    from_scipy : The reverse reordering.
    """
    q = _q(q)
    return np.concatenate([q[..., 1:], q[..., :1]], axis=-1)


def from_scipy(xyzw):
    """Reorder SciPy's scalar-last ``[x, y, z, s]`` to kinlab's ``[s, x, y, z]``.

    Parameters
    ----------
    xyzw : array_like, shape (..., 4)
        Quaternions, scalar last (as ``scipy.spatial.transform.Rotation.as_quat`` returns
        them by default).

    Returns
    -------
    ndarray, shape (..., 4)
        The same quaternions, scalar first.

    See Also
    --------
    to_scipy : The reverse reordering.
    """
    q = _q(xyzw, "xyzw")
    return np.concatenate([q[..., 3:], q[..., :3]], axis=-1)
