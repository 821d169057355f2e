"""A guard for hint functions: is a student's result an array of real numbers?

:func:`kinlab.exercises._core.close` answers False for most odd results, but an arbitrary
object (``object()``, a custom class) sends the core's ``not_numbers`` into endless
recursion. Hints of notebooks 00-02 and 07-09 call :func:`numbers` first, so that a hint
never raises whatever a student's function returned.
"""

from __future__ import annotations

from typing import Optional

import numpy as np

__all__ = ["numbers"]


def numbers(got) -> Optional[np.ndarray]:
    """``got`` as a float array when it is real numbers (any shape), else ``None``; never raises.

    Parameters
    ----------
    got : object
        What a student's function returned.

    Returns
    -------
    ndarray or None
        ``np.asarray(got)`` as float (same shape) when its dtype is bool, int or float;
        None for None, text, dicts, sets, callables, ragged or object arrays.
    """
    if got is None or isinstance(got, (str, bytes, dict, set, frozenset)) or callable(got):
        return None
    try:
        a = np.asarray(got)
    except Exception:  # noqa: BLE001 - ragged lists and odd objects
        return None
    if a.dtype.kind not in "biuf":
        return None
    try:
        return a.astype(float)
    except Exception:  # noqa: BLE001
        return None
