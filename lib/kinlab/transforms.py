r"""Homogeneous 2-D and 3-D transforms.

The conventions, the same everywhere in kinlab:

* **Column vectors.** A transform acts as ``p' = M @ p``. In a product
  ``M1 @ M2 @ M3 @ p`` the right-most matrix, ``M3``, is applied first.
* **Right-handed axes, active rotations.** ``rotation_z(pi/2)`` turns the point
  ``(1, 0, 0)`` into ``(0, 1, 0)``: it moves the object, counter-clockwise when seen from
  the tip of the axis looking back at the origin.
* **Homogeneous coordinates.** A point has ``w = 1`` and is moved by translations; a
  direction (a vector) has ``w = 0`` and is not.
* **Stacks.** Every function broadcasts over leading batch dimensions: angles ``(...)``
  give matrices ``(..., 3, 3)``; translations ``(..., n)`` give ``(..., n+1, n+1)``.
* Angles are in radians.

Examples
--------
>>> import numpy as np
>>> from kinlab.transforms import translation, rotation_z, homogeneous, transform_points
>>> M = translation([1.0, 0, 0]) @ homogeneous(rotation_z(np.pi / 2))  # rotate, then move
>>> transform_points(M, [1.0, 0, 0]).round(12)
array([1., 1., 0.])
"""

from __future__ import annotations

import numpy as np

from ._array import as_float, check_last

__all__ = [
    "translation",
    "scaling",
    "rotation_x",
    "rotation_y",
    "rotation_z",
    "rotation_2d",
    "homogeneous",
    "split_homogeneous",
    "to_homogeneous",
    "from_homogeneous",
    "transform_points",
    "transform_vectors",
    "invert_rigid",
    "rotation_about_point",
    "compose",
    "is_right_handed",
]


def translation(t):
    r"""Homogeneous translation matrix.

    .. math:: T(t) = \begin{bmatrix} I & t \\ 0 & 1 \end{bmatrix},\qquad
              T(t)\,(x, 1)^\mathsf{T} = (x + t, 1)^\mathsf{T}

    Parameters
    ----------
    t : array_like, shape (..., n) with n = 2 or 3
        Translation vector(s).

    Returns
    -------
    ndarray, shape (..., n+1, n+1)
        The homogeneous translation matrices.

    Raises
    ------
    ValueError
        If the last dimension of ``t`` is not 2 or 3.

    Examples
    --------
    >>> translation([2.0, 3.0])
    array([[1., 0., 2.],
           [0., 1., 3.],
           [0., 0., 1.]])
    """
    t = as_float(t)
    if t.ndim == 0 or t.shape[-1] not in (2, 3):
        raise ValueError(f"t must have shape (..., 2) or (..., 3), got {t.shape}")
    n = t.shape[-1]
    M = np.zeros(t.shape[:-1] + (n + 1, n + 1))
    idx = np.arange(n + 1)
    M[..., idx, idx] = 1.0
    M[..., :n, n] = t
    return M


def scaling(s, dim=None):
    r"""Homogeneous (non-uniform) scaling matrix ``diag(s_1, ..., s_n, 1)``.

    Parameters
    ----------
    s : array_like, shape (..., n) with n = 2 or 3, or a scalar / shape (...) with ``dim``
        Scale factors per axis; a scalar (or a stack of scalars) scales uniformly.
    dim : {2, 3}, optional
        Required when ``s`` holds uniform factors: the dimension n of the space, and ``s``
        then has shape ``(...)``.

    Returns
    -------
    ndarray, shape (..., n+1, n+1)
        The homogeneous scaling matrices.

    Raises
    ------
    ValueError
        If ``dim`` is not 2 or 3, or, without ``dim``, the last dimension of ``s`` is not 2 or 3.

    Examples
    --------
    >>> scaling(2.0, dim=2)
    array([[2., 0., 0.],
           [0., 2., 0.],
           [0., 0., 1.]])
    """
    s = as_float(s)
    if dim is not None:
        if dim not in (2, 3):
            raise ValueError(f"dim must be 2 or 3, got {dim}")
        s = np.repeat(s[..., None], dim, axis=-1)
    elif s.ndim == 0 or s.shape[-1] not in (2, 3):
        raise ValueError(
            f"s must have shape (..., 2) or (..., 3), or pass dim= for uniform scaling; got {s.shape}"
        )
    n = s.shape[-1]
    M = np.zeros(s.shape[:-1] + (n + 1, n + 1))
    idx = np.arange(n)
    M[..., idx, idx] = s
    M[..., n, n] = 1.0
    return M


def _axis_rotation(a, i, j):
    """Rotation by ``a`` in the (i, j) plane: e_i -> cos a e_i + sin a e_j."""
    a = as_float(a)
    c, s = np.cos(a), np.sin(a)
    R = np.zeros(a.shape + (3, 3))
    k = 3 - i - j
    R[..., k, k] = 1.0
    R[..., i, i] = c
    R[..., j, j] = c
    R[..., j, i] = s
    R[..., i, j] = -s
    return R


def rotation_x(a):
    r"""Rotation about the x axis by ``a`` radians (right-handed: y turns towards z).

    .. math:: R_x(a) = \begin{bmatrix}1&0&0\\0&\cos a&-\sin a\\0&\sin a&\cos a\end{bmatrix}

    Parameters
    ----------
    a : array_like, shape (...)
        Angle(s) in radians.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        The rotation matrices (column-vector convention, ``p' = R @ p``).
    """
    return _axis_rotation(a, 1, 2)


def rotation_y(a):
    r"""Rotation about the y axis by ``a`` radians (right-handed: z turns towards x).

    .. math:: R_y(a) = \begin{bmatrix}\cos a&0&\sin a\\0&1&0\\-\sin a&0&\cos a\end{bmatrix}

    Parameters
    ----------
    a : array_like, shape (...)
        Angle(s) in radians.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        The rotation matrices (column-vector convention, ``p' = R @ p``).
    """
    return _axis_rotation(a, 2, 0)


def rotation_z(a):
    r"""Rotation about the z axis by ``a`` radians (right-handed: x turns towards y).

    .. math:: R_z(a) = \begin{bmatrix}\cos a&-\sin a&0\\\sin a&\cos a&0\\0&0&1\end{bmatrix}

    Parameters
    ----------
    a : array_like, shape (...)
        Angle(s) in radians.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        The rotation matrices (column-vector convention, ``p' = R @ p``).
    """
    return _axis_rotation(a, 0, 1)


def rotation_2d(a):
    r"""Planar rotation by ``a`` radians, counter-clockwise.

    .. math:: R(a) = \begin{bmatrix}\cos a&-\sin a\\\sin a&\cos a\end{bmatrix}

    Parameters
    ----------
    a : array_like, shape (...)
        Angle(s) in radians.

    Returns
    -------
    ndarray, shape (..., 2, 2)
        The rotation matrices (column-vector convention, ``p' = R @ p``).
    """
    a = as_float(a)
    c, s = np.cos(a), np.sin(a)
    return np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)


def homogeneous(R, t=None):
    r"""Assemble ``[[R, t], [0, 1]]``.

    Parameters
    ----------
    R : array_like, shape (..., n, n)
        Linear part (rotation, scaling, ...), n = 2 or 3.
    t : array_like, shape (..., n), optional
        Translation; zero when omitted.

    Returns
    -------
    ndarray, shape (..., n+1, n+1)
        Leading dimensions of ``R`` and ``t`` broadcast.

    Raises
    ------
    ValueError
        If ``R`` is not square 2 x 2 or 3 x 3, or ``t`` does not have n components.
    """
    R = as_float(R)
    if R.ndim < 2 or R.shape[-1] != R.shape[-2] or R.shape[-1] not in (2, 3):
        raise ValueError(f"R must have shape (..., 2, 2) or (..., 3, 3), got {R.shape}")
    n = R.shape[-1]
    if t is None:
        t = np.zeros(n)
    t = check_last(as_float(t), (n,), "t")
    lead = np.broadcast_shapes(R.shape[:-2], t.shape[:-1])
    M = np.zeros(lead + (n + 1, n + 1))
    M[..., :n, :n] = R
    M[..., :n, n] = t
    M[..., n, n] = 1.0
    return M


def split_homogeneous(M):
    """Split homogeneous matrices into their linear part and translation.

    The inverse of :func:`homogeneous`; the last row of ``M`` is not checked.

    Parameters
    ----------
    M : array_like, shape (..., n+1, n+1)
        Homogeneous transforms.

    Returns
    -------
    R : ndarray, shape (..., n, n)
        Linear part (a view of ``M`` when it is already a float array).
    t : ndarray, shape (..., n)
        Translation.
    """
    M = as_float(M)
    n = M.shape[-1] - 1
    return M[..., :n, :n], M[..., :n, n]


def to_homogeneous(P, w=1.0):
    """Append the homogeneous coordinate: ``w = 1`` for points, ``w = 0`` for directions.

    Parameters
    ----------
    P : array_like, shape (..., n)
        Points or directions.
    w : float, default 1.0
        The appended coordinate.

    Returns
    -------
    ndarray, shape (..., n+1)
        ``P`` with ``w`` appended along the last axis.
    """
    P = as_float(P)
    return np.concatenate([P, np.full(P.shape[:-1] + (1,), float(w))], axis=-1)


def from_homogeneous(Ph):
    """Divide by ``w`` and drop it: ``(x, y, z, w) -> (x/w, y/w, z/w)``.

    Parameters
    ----------
    Ph : array_like, shape (..., n+1)
        Points in homogeneous coordinates.

    Returns
    -------
    ndarray, shape (..., n)
        The Cartesian points.

    Raises
    ------
    ValueError
        For ``w = 0`` anywhere: a direction is not a point.
    """
    Ph = as_float(Ph)
    w = Ph[..., -1:]
    if np.any(w == 0):
        raise ValueError("w = 0 is a direction, not a point; drop the last coordinate instead")
    return Ph[..., :-1] / w


def transform_points(M, P):
    """Apply homogeneous transforms to points (``w = 1``: translations act).

    Parameters
    ----------
    M : array_like, shape (..., n+1, n+1)
        Homogeneous transforms; the last row is assumed to be ``(0, ..., 0, 1)`` (not checked).
    P : array_like, shape (..., n)
        Points. Leading dimensions broadcast against those of ``M``.

    Returns
    -------
    ndarray, shape (..., n)
        The transformed points ``R @ p + t``.

    Raises
    ------
    ValueError
        If ``P`` does not have n components.
    """
    M = as_float(M)
    P = as_float(P)
    n = M.shape[-1] - 1
    check_last(P, (n,), "P")
    return np.einsum("...ij,...j->...i", M[..., :n, :n], P) + M[..., :n, n]


def transform_vectors(M, V):
    """Apply homogeneous transforms to directions (``w = 0``: translations do not act).

    Parameters
    ----------
    M : array_like, shape (..., n+1, n+1)
        Homogeneous transforms.
    V : array_like, shape (..., n)
        Directions. Leading dimensions broadcast against those of ``M``.

    Returns
    -------
    ndarray, shape (..., n)
        The transformed directions ``R @ v``.

    Raises
    ------
    ValueError
        If ``V`` does not have n components.
    """
    M = as_float(M)
    V = as_float(V)
    n = M.shape[-1] - 1
    check_last(V, (n,), "V")
    return np.einsum("...ij,...j->...i", M[..., :n, :n], V)


def invert_rigid(M):
    r"""Inverse of a rigid transform without a general matrix inverse.

    .. math:: \begin{bmatrix} R & t \\ 0 & 1\end{bmatrix}^{-1}
              = \begin{bmatrix} R^\mathsf{T} & -R^\mathsf{T} t \\ 0 & 1\end{bmatrix}

    Parameters
    ----------
    M : array_like, shape (..., n+1, n+1)
        Rigid transforms (the linear part must be a rotation; this is not checked,
        use :func:`numpy.linalg.inv` for general matrices).

    Returns
    -------
    ndarray, shape (..., n+1, n+1)
        The inverse transforms.
    """
    R, t = split_homogeneous(M)
    Rt = np.swapaxes(R, -1, -2)
    return homogeneous(Rt, -np.einsum("...ij,...j->...i", Rt, t))


def rotation_about_point(R, pivot):
    r"""Rotate about ``pivot`` instead of the origin: :math:`T(c)\,R\,T(-c)`.

    Read right to left: move the pivot to the origin, rotate, move it back.

    Parameters
    ----------
    R : array_like, shape (..., n, n)
        Rotation (n = 2 or 3).
    pivot : array_like, shape (..., n)
        The fixed point c. Leading dimensions broadcast against those of ``R``.

    Returns
    -------
    ndarray, shape (..., n+1, n+1)
        Homogeneous transforms that leave ``pivot`` in place.
    """
    R = as_float(R)
    c = as_float(pivot)
    return homogeneous(R, c - np.einsum("...ij,...j->...i", R, c))


def compose(*Ms):
    """The product ``M1 @ M2 @ ... @ Mk``: applied to a point, ``Mk`` acts first.

    Parameters
    ----------
    *Ms : array_like, shape (..., m, m)
        One or more matrices (homogeneous transforms or linear parts), multiplied with ``@``
        so that leading dimensions broadcast.

    Returns
    -------
    ndarray, shape (..., m, m)
        The product.

    Raises
    ------
    ValueError
        If no matrix is given.
    """
    if not Ms:
        raise ValueError("compose needs at least one matrix")
    out = as_float(Ms[0])
    for M in Ms[1:]:
        out = out @ as_float(M)
    return out


def is_right_handed(axes):
    """True where the columns of ``axes`` form a right-handed frame (det > 0).

    Parameters
    ----------
    axes : array_like, shape (..., 3, 3)
        Frames whose columns are the x, y and z axes.

    Returns
    -------
    bool or ndarray of bool, shape (...)
        ``det(axes) > 0``.
    """
    return np.linalg.det(as_float(axes)) > 0
