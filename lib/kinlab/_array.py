"""Array plumbing shared by the numeric modules (not part of the public API).

Every numeric function in kinlab takes stacks: leading batch dimensions in, the same
leading dimensions out. The helpers here broadcast the leading dimensions of several
inputs, flatten them, and evaluate a kernel written for flat ``(n, ...)`` arrays.

Large stacks are evaluated block by block (``BLOCK`` elements at a time). This is not a
loop over frames in the sense of per-frame Python logic: each block is one vectorised
NumPy evaluation, and blocking keeps the temporaries in the CPU cache, which makes
element-wise formulas on 10^6 quaternions 2-3 times faster than one huge evaluation.
"""

from __future__ import annotations

import numpy as np

__all__ = ["as_float", "check_last", "blockwise", "BLOCK"]

#: Elements per block in :func:`blockwise` (4096 quaternions = 128 KiB per operand).
BLOCK = 4096


def as_float(x, name="array"):
    """Return ``x`` as a float64 ndarray (no copy when it already is one).

    Parameters
    ----------
    x : array_like
        Numbers.
    name : str, default "array"
        Not used (kept for the callers that pass it).

    Returns
    -------
    ndarray of float64
        ``x`` itself when it already is one.
    """
    a = np.asarray(x, dtype=np.float64)
    return a


def check_last(a, shape, name):
    """Raise ``ValueError`` unless the trailing dimensions of ``a`` equal ``shape``.

    Parameters
    ----------
    a : ndarray
        The array to check.
    shape : sequence of int
        The required trailing shape.
    name : str
        The argument's name, for the message.

    Returns
    -------
    ndarray
        ``a`` itself.

    Raises
    ------
    ValueError
        If ``a.shape`` does not end with ``shape``.
    """
    shape = tuple(shape)
    k = len(shape)
    if a.ndim < k or tuple(a.shape[a.ndim - k:]) != shape:
        want = "(..., " + ", ".join(str(s) for s in shape) + ")"
        raise ValueError(f"{name} must have shape {want}, got {a.shape}")
    return a


def blockwise(kernel, arrays, cores, out_core, block=BLOCK, into=False):
    """Evaluate ``kernel`` over the broadcast leading dimensions of ``arrays``.

    Parameters
    ----------
    kernel : callable
        ``kernel(*flat) -> (n, *out_core)`` for inputs of shape ``(n, *core_i)``; with
        ``into=True``, ``kernel(*flat, out=o)`` writes its result into ``o`` instead.
    arrays : sequence of ndarray
        The inputs, each of shape ``(..., *core_i)``.
    cores : sequence of tuple
        The trailing (core) shape of each input.
    out_core : tuple
        The trailing shape of the result.
    block : int, default BLOCK
        Block length for large inputs.
    into : bool
        Hand the kernel each block's slice of the result, ``o`` of shape
        ``(m, *out_core)`` (C-contiguous, ``m <= block``), to fill: no copy of a returned
        block, no temporary result array.

    Returns
    -------
    ndarray, shape ``(*lead, *out_core)``
        ``lead`` is the broadcast of the inputs' leading dimensions.
    """
    leads = [a.shape[: a.ndim - len(c)] for a, c in zip(arrays, cores)]
    lead = np.broadcast_shapes(*leads)
    n = int(np.prod(lead, dtype=np.int64))
    flat = []
    for a, c in zip(arrays, cores):
        b = np.broadcast_to(a, lead + tuple(c)).reshape((n,) + tuple(c))
        flat.append(np.ascontiguousarray(b))
    if n <= block and not into:
        out = kernel(*flat)
        return out.reshape(lead + tuple(out_core))
    out = np.empty((n,) + tuple(out_core))
    for i in range(0, n, block):
        if into:
            kernel(*(f[i:i + block] for f in flat), out=out[i:i + block])
        else:
            out[i:i + block] = kernel(*(f[i:i + block] for f in flat))
    return out.reshape(lead + tuple(out_core))
