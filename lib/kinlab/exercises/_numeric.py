"""Small helpers of the topic modules: a guard for hints, and read-only case data.

* :func:`numbers` -- is a student's result an array of real numbers?
  :func:`kinlab.exercises._core.close` answers False for most odd results, but an arbitrary
  object (``object()``, a custom class) sends the core's ``not_numbers`` into endless
  recursion. Hints of notebooks 00-02 and 07-09 call :func:`numbers` first, so that a hint
  never raises whatever a student's function returned.
* :func:`read_only` -- a checker's fixed cases are made once, at import, and used by every
  check: their arrays are made read-only, so that nothing (a hint, a reference, a notebook
  cell that reached them) can change what later verdicts are computed from. The student's
  function gets writable deep copies (:func:`kinlab.exercises._core.call_student`).
"""

from __future__ import annotations

from typing import List, Optional

import numpy as np

from ._core import Case

__all__ = ["numbers", "read_only"]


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


def _freeze(x):
    if isinstance(x, np.ndarray):
        x.setflags(write=False)
    elif isinstance(x, (tuple, list)):
        for v in x:
            _freeze(v)
    elif isinstance(x, dict):
        for v in x.values():
            _freeze(v)
    return x


def read_only(cases: List[Case]) -> List[Case]:
    """Make every array in the arguments of ``cases`` read-only (in place); returns ``cases``.

    Parameters
    ----------
    cases : list of Case
        A checker's fixed cases (shared by every check).

    Returns
    -------
    list of Case
        The same cases: their arrays (also inside tuples, lists and dicts) can no longer be
        written to.
    """
    for case in cases:
        _freeze(case.args)
        _freeze(case.kwargs)
    return cases
