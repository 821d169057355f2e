"""The checker framework behind every exercise (see the package docstring)."""

from __future__ import annotations

import contextlib
import functools
import html
import inspect
import json
import os
import signal
import sys
import textwrap
import threading
from dataclasses import dataclass, field
from typing import Any, Callable, Optional, Sequence

import numpy as np

from .._assignment import OwnCodeRequired, forbidden, qualified_name

SEED = 20261212  # one fixed seed: a checker gives the same verdict every run
#: Seconds a student's function may run on one case before the checker stops it.
TIME_LIMIT = 10.0


@dataclass
class Case:
    """One input to try: positional and keyword arguments, and an optional label.

    Parameters
    ----------
    *args
        Positional arguments passed to the student's (and the reference) function.
    label : str, default ""
        Shown with a failure (``case 3 of 10 (at gimbal lock)``).
    **kwargs
        Keyword arguments passed to the student's (and the reference) function.

    Attributes
    ----------
    args : tuple
        The positional arguments.
    kwargs : dict
        The keyword arguments.
    label : str
        The label.
    """

    args: tuple = ()
    kwargs: dict = field(default_factory=dict)
    label: str = ""

    def __init__(self, *args, label="", **kwargs):
        self.args = args
        self.kwargs = kwargs
        self.label = label

    def describe(self, names: Optional[Sequence[str]] = None) -> str:
        """The input as one line of text for a checker's message.

        Parameters
        ----------
        names : sequence of str, optional
            Names of the positional arguments; those named print as ``name = value``.

        Returns
        -------
        str
            ``"angles = [0.5236, 0.6981, 0.8727], seq = 'xyz'"``: values shortened by
            :func:`show`, keyword arguments last.
        """
        parts = []
        for i, a in enumerate(self.args):
            n = names[i] if names and i < len(names) else None
            parts.append(f"{n} = {_show(a)}" if n else _show(a))
        parts += [f"{k} = {_show(v)}" for k, v in self.kwargs.items()]
        return ", ".join(parts)


def _show(x) -> str:
    try:
        return _show_unsafe(x)
    except Exception:  # noqa: BLE001 - a message must never crash
        r = repr(x)
        return r if len(r) <= 80 else r[:77] + "..."


def show(x) -> str:
    """A short text of any value for a checker's message: rounded numbers, long arrays cut.

    Parameters
    ----------
    x : object
        What a student's function returned (or one of its arguments).

    Returns
    -------
    str
        Never raises: falls back to a shortened ``repr``.
    """
    return _show(x)


def _show_unsafe(x) -> str:
    if isinstance(x, np.ndarray) and x.size > 12 and x.ndim > 1:
        return f"an array of shape {x.shape}, starting {_show_unsafe(x[0])} ..."
    numbers = (int, float, np.floating)
    if isinstance(x, np.ndarray) or (isinstance(x, (list, tuple)) and x and
                                     all(isinstance(v, numbers) for v in np.ravel(np.asarray(x, dtype=object)))):
        try:
            a = np.asarray(x, dtype=float)
            s = np.array2string(a + 0.0, precision=4, suppress_small=True, separator=", ")
            return " ".join(s.split())
        except (TypeError, ValueError):
            pass
    if isinstance(x, (float, np.floating)):
        x = float(x)
        if x == 0 or 1e-4 <= abs(x) < 1e6:
            return np.format_float_positional(x, precision=6, trim="0")
        return f"{x:.6g}"
    if callable(x):
        return getattr(x, "__name__", "a function")
    return repr(x)


class CheckResult:
    """The verdict of a checker: truthy when passed; prints as a short message.

    In a notebook it displays as a coloured box (``_repr_html_``); ``repr`` is the message.

    Parameters
    ----------
    name : str
        The exercise's function name.
    passed : bool
        Whether every case passed (the truth value of the result).
    message : str
        The verdict as text, one or more lines.
    status : str
        ``"passed"``, ``"failed"``, ``"error"``, ``"timed out"`` or
        ``"not implemented"``.
    """

    def __init__(self, name: str, passed: bool, message: str, status: str):
        self.name = name
        self.passed = passed
        self.message = message
        self.status = status  # "passed", "failed", "error", "not implemented"

    def __bool__(self):
        return self.passed

    def __repr__(self):
        return self.message

    def _repr_html_(self):
        colour = {"passed": "#1b7a3a", "not implemented": "#7a5b00"}.get(self.status, "#a61b1b")
        body = html.escape(self.message).replace("\n", "<br>")
        return (f'<div style="border-left: 4px solid {colour}; padding: 4px 10px; '
                f'font-family: monospace; white-space: pre-wrap">{body}</div>')


def close(a, b, atol=1e-9, up_to_sign=False, angles=False) -> bool:
    """True when ``a`` and ``b`` are numeric arrays of one shape, finite and equal to ``atol``.

    For hint functions, which test whether a wrong answer is a *known* mistake.
    ``up_to_sign``: ``-b`` counts too (quaternions as rotations); ``angles``: equal
    modulo 2 pi.

    Parameters
    ----------
    a, b : object
        Typically what a student's function returned and a candidate wrong answer; any
        value that is not real numbers gives False.
    atol : float, default 1e-9
        Absolute tolerance, entry by entry.
    up_to_sign : bool, default False
        Also accept ``a == -b``.
    angles : bool, default False
        Compare as angles in radians, modulo 2 pi.

    Returns
    -------
    bool
        True if ``a`` and ``b`` have one shape, ``a`` is finite and they agree to ``atol``.
    """
    if not_numbers(a) is not None or not_numbers(b) is not None:
        return False
    try:
        a = np.asarray(a, dtype=float)
        b = np.asarray(b, dtype=float)
    except (TypeError, ValueError):
        return False
    if a.shape != b.shape or not np.all(np.isfinite(a)):
        return False
    if angles:
        return bool(np.all(np.abs((a - b + np.pi) % (2 * np.pi) - np.pi) <= atol))
    if np.all(np.abs(a - b) <= atol):
        return True
    return bool(up_to_sign and np.all(np.abs(a + b) <= atol))


def not_numbers(got) -> Optional[str]:
    """Why ``got`` is not a real number or array of them (``None`` when it is one).

    Strings (even ``"1.0"``), ``None``, dicts, sympy objects, ragged lists and complex
    numbers are all refused with a sentence that says what came back.

    Parameters
    ----------
    got : object
        What a student's function returned.

    Returns
    -------
    str or None
        None when ``got`` is a real (bool, int or float) number or array of them, else a
        sentence for the student.
    """
    if got is None:
        return "your function returned None: did you forget `return`?"
    if isinstance(got, (str, bytes)):
        return f"expected numbers, got text: {_show(got)} (numbers are not strings)"
    if isinstance(got, (dict, set, frozenset)):
        return f"expected numbers, got a {type(got).__name__}: {_show(got)}"
    if type(got).__module__.split(".")[0] == "sympy":
        return (f"expected NumPy numbers, got a sympy {type(got).__name__}: convert with "
                "np.array(..., dtype=float), or use NumPy functions")
    if callable(got):
        return f"expected numbers, got a function ({_show(got)}): did you forget to call it?"
    try:
        a = np.asarray(got)
    except (TypeError, ValueError):
        return f"expected an array, got a ragged {type(got).__name__} (rows of different lengths): {_show(got)}"
    if a.dtype.kind == "c":
        return "the result is complex; a real number was expected (a square root or arccos of a negative number?)"
    if a.dtype.kind in "USa":
        return f"expected numbers, got text: {_show(got)} (numbers are not strings)"
    if a.dtype.kind == "O":
        bad = next((v for v in a.ravel() if not isinstance(v, (int, float, np.integer, np.floating, bool, np.bool_))),
                   None)
        if bad is got:                 # an object NumPy wraps as itself (a 0-d object array)
            return f"expected numbers, got an object of type {type(got).__name__}: {_show(got)}"
        if bad is not None:
            return not_numbers(bad) or f"expected numbers, got {type(bad).__name__} inside: {_show(got)}"
    if a.dtype.kind not in "biuf" and a.dtype.kind != "O":
        return f"expected numbers, got {a.dtype} values: {_show(got)}"
    return None


def parts_not_numbers(got) -> Optional[str]:
    """:func:`not_numbers` for a result that may be a tuple or list of arrays (a pair, a triple).

    Every part must be real numbers: a complex or text part is a wrong answer even when the
    comparison further on would have converted it (and dropped the imaginary part).

    Parameters
    ----------
    got : object
        What a student's function returned; tuples and lists are checked part by part
        (nested ones too), anything else as by :func:`not_numbers`.

    Returns
    -------
    str or None
        None when every part is real numbers, else a sentence naming the bad part.
    """
    if got is None or not isinstance(got, (tuple, list)):
        return not_numbers(got)
    for i, part in enumerate(got):
        if isinstance(part, (tuple, list)):
            why = parts_not_numbers(part)
        else:
            why = not_numbers(part)
        if why is not None:
            return why if len(got) == 1 else f"part {i + 1} of the result: {why}"
    return None


def compare_allclose(expected, got, atol=1e-9, rtol=1e-9) -> Optional[str]:
    """None when ``got`` matches ``expected`` numerically (shape included), else why not.

    Parameters
    ----------
    expected : array_like
        The reference answer.
    got : object
        What the student's function returned.
    atol, rtol : float, default 1e-9
        Tolerances: entry by entry ``|got - expected| <= atol + rtol * |expected|``.

    Returns
    -------
    str or None
        None when they match; else the reason (not numbers, wrong shape, NaN, or the
        values with the largest difference and its index).
    """
    why = not_numbers(got)
    if why is not None:
        return why
    try:
        g = np.asarray(got, dtype=float)
    except (TypeError, ValueError):
        return f"expected numbers, got {type(got).__name__}: {_show(got)}"
    e = np.asarray(expected, dtype=float)
    if g.shape != e.shape:
        return f"expected shape {e.shape}, got shape {g.shape}"
    if not np.all(np.isfinite(g)):
        return "the result contains NaN or infinity"
    diff = np.abs(g - e)
    tol = atol + rtol * np.abs(e)
    if np.all(diff <= tol):
        return None
    if e.ndim == 0:
        return f"expected {_show(float(e))}, got {_show(float(g))}"
    idx = np.unravel_index(np.argmax(diff - tol), e.shape)
    return (f"expected {_show(e)}\n     got {_show(g)}\n"
            f"(largest difference {diff[idx]:.3g} at index {tuple(int(i) for i in idx)})")


def compare_angles(expected, got, atol=1e-9) -> Optional[str]:
    """Like :func:`compare_allclose` but angles equal modulo 2 pi count as equal.

    Parameters
    ----------
    expected : array_like
        The reference angles, radians.
    got : object
        What the student's function returned.
    atol : float, default 1e-9
        Absolute tolerance on the wrapped difference.

    Returns
    -------
    str or None
        None when they match modulo 2 pi, else the message of :func:`compare_allclose`.
    """
    msg = compare_allclose(expected, got, atol=atol)
    if msg is None or not_numbers(got) is not None or np.shape(got) != np.shape(expected) \
            or not np.all(np.isfinite(np.asarray(got, dtype=float))):
        return msg
    d = (np.asarray(got, dtype=float) - np.asarray(expected, dtype=float) + np.pi) % (2 * np.pi) - np.pi
    return None if np.all(np.abs(d) <= atol) else msg


def compare_rotation_quaternion(expected, got, atol=1e-9) -> Optional[str]:
    """Quaternions compared as rotations: ``q`` and ``-q`` are both right.

    Parameters
    ----------
    expected : array_like, shape (..., 4)
        The reference quaternion(s).
    got : object
        What the student's function returned.
    atol : float, default 1e-9
        Absolute tolerance.

    Returns
    -------
    str or None
        None when ``got`` matches ``expected`` or ``-expected`` (as a whole, not per
        quaternion of a stack), else the message of :func:`compare_allclose` for
        ``expected``.
    """
    msg = compare_allclose(expected, got, atol=atol)
    if msg is None:
        return None
    alt = compare_allclose(-np.asarray(expected, dtype=float), got, atol=atol)
    return None if alt is None else msg


class _TimedOut(BaseException):
    """Raised inside a student's function when its time is up (BaseException: not caught by
    a student's own ``except Exception``)."""


def _time_limit(seconds):
    """Context manager: raise :class:`_TimedOut` after ``seconds`` (main thread, Unix only)."""
    usable = (seconds and hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread())
    if not usable:
        return contextlib.nullcontext()

    @contextlib.contextmanager
    def limit():
        def alarm(signum, frame):
            raise _TimedOut()

        old = signal.signal(signal.SIGALRM, alarm)
        signal.setitimer(signal.ITIMER_REAL, seconds)
        try:
            yield
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, old)

    return limit()


def kinlab_function(fn) -> Optional[str]:
    """The qualified name of ``fn`` when it is one of kinlab's own functions, else None.

    Sees through ``functools.partial`` and decorators.

    Parameters
    ----------
    fn : callable
        The function handed to a checker.

    Returns
    -------
    str or None
        ``"kinlab.rotations.matrix_from_euler"`` and the like, or None.
    """
    while isinstance(fn, functools.partial):
        fn = fn.func
    try:
        fn = inspect.unwrap(fn)
    except ValueError:
        return None
    module = getattr(fn, "__module__", None) or ""
    if module == "kinlab" or module.startswith("kinlab."):
        return qualified_name(fn)
    return None


def refuse_kinlab(student, name) -> Optional[CheckResult]:
    """A failed result when ``student`` is a kinlab function rather than the student's own.

    Parameters
    ----------
    student : callable
        The function handed to a checker.
    name : str
        The exercise's function name, for the message.

    Returns
    -------
    CheckResult or None
        A failed result when ``student`` is one of kinlab's functions
        (:func:`kinlab_function`), else None.
    """
    own = kinlab_function(student)
    if own is None:
        return None
    return CheckResult(name, False, f"✘ {name}: that is kinlab's own {own}; the exercise asks for your own "
                                    "function (write it in the cell above, then pass it here)", "failed")


def call_student(student, args=(), kwargs=None, *, name, where="", forbid=(), time_limit=None):
    """Run the student's function once, safely: ``(value, None)`` or ``(None, CheckResult)``.

    The call is made on copies of array arguments, with :func:`~kinlab._assignment.forbidden`
    guarding the library functions that solve exercises (and those in ``forbid``), and
    stopped after ``time_limit`` seconds (default :data:`TIME_LIMIT`, read at each call).
    Every way it can go wrong becomes a one-line
    :class:`CheckResult`: not implemented yet, calls kinlab's answer, runs too long,
    raised an exception.

    Parameters
    ----------
    student : callable
        The student's function.
    args : tuple, default ()
        Positional arguments (ndarrays among them are copied).
    kwargs : dict, optional
        Keyword arguments (ndarray values are copied).
    name : str
        The exercise's function name, for the messages (keyword-only).
    where : str, default ""
        Which case this is, appended to a failure message.
    forbid : sequence of str, default ()
        Qualified names of refusable library functions the call may not use.
    time_limit : float, optional
        Seconds before the call is stopped (default :data:`TIME_LIMIT`; only in the main
        thread on Unix).

    Returns
    -------
    value : object
        What the student's function returned, or None when it failed.
    failure : CheckResult or None
        None when the call returned, else the failed result (status ``"not implemented"``,
        ``"failed"``, ``"timed out"`` or ``"error"``).
    """
    kwargs = kwargs or {}
    time_limit = TIME_LIMIT if time_limit is None else time_limit
    on = f"\n  on {where}" if where else ""
    try:
        with forbidden(forbid), _time_limit(time_limit):
            return student(*_copy(args), **_copy(kwargs)), None
    except NotImplementedError:
        return None, CheckResult(
            name, False,
            f"… {name}: not implemented yet. Replace the `raise NotImplementedError` line"
            " with your code, run the cell, then run this check again.",
            "not implemented")
    except OwnCodeRequired as exc:
        return None, CheckResult(name, False, f"✘ {name}: {exc}{on}", "failed")
    except _TimedOut:
        return None, CheckResult(name, False, f"✘ {name} was stopped after {time_limit:g} s without returning "
                                              f"(an endless loop, or a loop over far too many items?){on}",
                                 "timed out")
    except RecursionError:
        return None, CheckResult(name, False, f"✘ {name} raised RecursionError: it calls itself without end{on}",
                                 "error")
    except Exception as exc:  # noqa: BLE001 - report, never a traceback
        text = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
        return None, CheckResult(name, False, f"✘ {name} raised {type(exc).__name__}: {text}{on}", "error")


def _safe(fn, *args, default=None):
    """``fn(*args)``, or ``default`` when it raises (hints and comparisons must never crash)."""
    try:
        return fn(*args)
    except Exception:  # noqa: BLE001
        return default


def check_function(
    student: Callable,
    reference: Optional[Callable],
    cases: Sequence[Case],
    *,
    name: Optional[str] = None,
    arg_names: Optional[Sequence[str]] = None,
    compare: Callable[[Any, Any], Optional[str]] = compare_allclose,
    hint: str = "",
    hints: Optional[Callable[[Case, Any, Any], Optional[str]]] = None,
    forbid: Sequence[str] = (),
    time_limit: Optional[float] = None,
    verify: Optional[Callable[[Case, Any], Optional[str]]] = None,
) -> CheckResult:
    """Run ``student`` and ``reference`` on every case and report the first difference.

    Parameters
    ----------
    student : callable
        The student's function; anything not callable gives an ``"error"`` result.
    reference : callable or None
        The reference solution; ``None`` when the answer is checked by its properties
        alone (``verify``): no hidden solution at all.
    cases : sequence of Case
        The inputs, tried in order; the first failure is reported.
    name : str, optional
        The exercise's function name (defaults to ``student.__name__``).
    arg_names : sequence of str, optional
        Names of the positional arguments, used when printing a failing input.
    compare : callable, default compare_allclose
        ``compare(expected, got) -> None or str``.
    hint : str, default ""
        General advice shown with a failure.
    hints : callable, optional
        ``hints(case, expected, got) -> str or None``: a hint for a specific mistake
        (for example "you applied the matrices in the opposite order").
    forbid : sequence of str, default ()
        Qualified names of :func:`~kinlab._assignment.refusable` library functions the
        student's function may not call (every assignment function is refused anyway).
    time_limit : float, optional
        Seconds per case before the student's function is stopped (default
        :data:`TIME_LIMIT`).
    verify : callable, optional
        ``verify(case, got) -> None or str``, used instead of ``compare`` when there is
        no reference: checks what the answer must satisfy (it rebuilds the input, it is
        unchanged by a rigid move, ...). ``hints`` then get ``expected=None``.

    Returns
    -------
    CheckResult
        Whatever the student's function does (returns None, a string, a complex number,
        raises, loops), the result is one clear message, never a traceback.
    """
    name = name or getattr(student, "__name__", "your function")
    if not callable(student):
        return CheckResult(name, False, f"✘ {name}: expected a function, got {type(student).__name__}", "error")
    refused = refuse_kinlab(student, name)
    if refused is not None:
        return refused
    for n, case in enumerate(cases, 1):
        expected = None if reference is None else reference(*case.args, **case.kwargs)
        where = f"case {n} of {len(cases)}" + (f" ({case.label})" if case.label else "")
        got, failed = call_student(student, case.args, case.kwargs, name=name,
                                   where=f"{where}: {case.describe(arg_names)}", forbid=forbid,
                                   time_limit=time_limit)
        if failed is not None:
            return failed
        why = None
        if got is None and (expected is not None or verify is not None):
            why = not_numbers(None)
        elif isinstance(got, (tuple, list)) and any(isinstance(p, (str, bytes, dict, complex)) or p is None
                                                    or np.iscomplexobj(p) for p in got):
            why = parts_not_numbers(got)
        elif not isinstance(got, (tuple, list)) and np.iscomplexobj(got):
            why = not_numbers(got)
        elif verify is not None:
            why = _safe(verify, case, got, default=f"could not check the result: got {_show(got)}")
        if why is None and reference is not None:
            why = _safe(compare, expected, got, default="could not compare the result: "
                        f"expected something like {_show(expected)}, got {_show(got)}")
        if why is not None:
            lines = [f"✘ {name} is not right yet: {where}", f"  input: {case.describe(arg_names)}",
                     "  " + why.replace("\n", "\n  ")]
            specific = _safe(hints, case, expected, got) if hints else None
            if specific:
                lines.append(f"  hint: {specific}")
            elif hint:
                lines.append(f"  hint: {hint}")
            return CheckResult(name, False, "\n".join(lines), "failed")
    return CheckResult(name, True, f"✔ {name} passed all {len(cases)} cases.", "passed")


def _copy(x):
    if isinstance(x, tuple):
        return tuple(np.copy(v) if isinstance(v, np.ndarray) else v for v in x)
    if isinstance(x, dict):
        return {k: (np.copy(v) if isinstance(v, np.ndarray) else v) for k, v in x.items()}
    return x


#: The Returns section of every checker made by :func:`make_checker` (appended to its ``doc``).
CHECKER_RETURNS = """Returns
-------
CheckResult
    Truthy when every fixed and seeded random case passed; prints as the verdict: a
    pass line, or the first failing input with what was expected, what came back and
    a hint. A function that raises, loops or is not written yet gives a result
    that is not passed (one short message), never a traceback.
"""


def make_checker(
    reference: Optional[Callable] = None,
    *,
    cases: Sequence[Case] = (),
    random_cases: Optional[Callable[[np.random.Generator], Sequence[Case]]] = None,
    name: Optional[str] = None,
    arg_names: Optional[Sequence[str]] = None,
    compare: Callable[[Any, Any], Optional[str]] = compare_allclose,
    hint: str = "",
    hints: Optional[Callable] = None,
    doc: str = "",
    forbid: Sequence[str] = (),
    time_limit: Optional[float] = None,
    verify: Optional[Callable] = None,
) -> Callable[[Callable], CheckResult]:
    """Build a checker ``check(student_function) -> CheckResult`` for one exercise.

    Fixed ``cases`` run first (edge cases belong there), then ``random_cases(rng)`` with
    a fixed seed, so the verdict is reproducible. ``forbid``, ``time_limit`` and
    ``verify`` (a property check instead of a ``reference``) as for :func:`check_function`.
    The checker keeps ``reference`` as ``check.reference`` (the tests use it; the
    notebooks never show it).

    Parameters
    ----------
    reference : callable, optional
        The reference solution, called with each case's arguments; None with ``verify``.
    cases : sequence of Case, default ()
        Fixed cases, run first.
    random_cases : callable, optional
        ``random_cases(rng) -> sequence of Case``, called with
        ``numpy.random.default_rng(SEED)`` at each check.
    name : str, optional
        The exercise's function name; the checker is named ``check_<name>``.
    arg_names : sequence of str, optional
        Names of the positional arguments, for the messages.
    compare : callable, default compare_allclose
        ``compare(expected, got) -> None or str``.
    hint : str, default ""
        General advice shown with a failure.
    hints : callable, optional
        ``hints(case, expected, got) -> str or None``, advice for a known mistake.
    doc : str, default ""
        The checker's docstring (a generic one if empty).
    forbid : sequence of str, default ()
        Refusable library functions the student's function may not call.
    time_limit : float, optional
        Seconds per case (default :data:`TIME_LIMIT`).
    verify : callable, optional
        ``verify(case, got) -> None or str``, a property check used instead of a
        reference.

    Returns
    -------
    callable
        ``check(student_function) -> CheckResult`` (see :func:`check_function`), with
        the attributes ``reference`` and ``__doc__`` = ``doc``.
    """

    def check(student: Callable) -> CheckResult:
        """Run ``student`` on the fixed and the seeded random cases.

        Parameters
        ----------
        student : callable
            The student's function.

        Returns
        -------
        CheckResult
            The verdict of :func:`check_function`.
        """
        rng = np.random.default_rng(SEED)
        all_cases = list(cases) + (list(random_cases(rng)) if random_cases else [])
        return check_function(student, reference, all_cases, name=name or getattr(student, "__name__", None),
                              arg_names=arg_names, compare=compare, hint=hint, hints=hints, forbid=forbid,
                              time_limit=time_limit, verify=verify)

    check.reference = reference
    check._kinlab_checker = True     # a checker: grading mode wraps it (see `graded`)

    doc = doc or f"Check your implementation of {name or 'the exercise'} (run it on fixed and random cases)."
    if "Returns\n" not in doc:      # the section every checker shares, written once
        doc = doc.rstrip() + "\n\n" + textwrap.indent(CHECKER_RETURNS, "    ")
    check.__doc__ = doc
    check.__name__ = f"check_{name}" if name else "check"
    return check


# -- grading a class (``make grade``) and nbgrader ------------------------------------------------------
#
# In a notebook a checker prints its verdict and nothing else happens. Two environment variables
# change that for grading, and only then (read once, when this module is imported):
#
# * ``KINLAB_GRADING=<path>``: every checker appends one JSON line to ``<path>`` when it returns:
#   ``{"checker": "check_rigid_inverse", "module": "kinlab.exercises.transformations",
#   "status": "failed", "passed": false, "message": "..."}``. ``checker`` is the checker's own
#   name (the module attribute), so the record names the exercise whatever the student called
#   their function. ``make grade`` (:mod:`kinlab.tools.grade`) grades from these records.
# * ``KINLAB_GRADING_RAISE=1``, or nbgrader's own ``NBGRADER_EXECUTION`` (set by ``nbgrader
#   autograde`` and ``nbgrader validate``): a checker whose verdict is not "passed" raises
#   :class:`CheckFailed` (with the same message), so that nbgrader scores the test cell 0.
#
# ``KINLAB_GRADING_TIME_LIMIT=<seconds>`` replaces :data:`TIME_LIMIT` (a grader may lower it).
# Every ``check_*`` of the ``kinlab.exercises`` modules is wrapped when its module is imported
# (an import hook, installed only in grading mode); nested checker calls record once.

GRADING_ENV = "KINLAB_GRADING"
GRADING_RAISE_ENV = "KINLAB_GRADING_RAISE"
GRADING_TIME_LIMIT_ENV = "KINLAB_GRADING_TIME_LIMIT"
#: nbgrader sets this while it executes a notebook ("autograde" or "validate").
NBGRADER_ENV = "NBGRADER_EXECUTION"


class CheckFailed(AssertionError):
    """A checker's verdict in grading mode when it is not "passed" (nbgrader: the test cell fails).

    ``result`` is the :class:`CheckResult`; the exception's text is its message.

    Parameters
    ----------
    result : CheckResult
        The verdict that was not "passed".
    """

    def __init__(self, result: CheckResult):
        super().__init__(result.message)
        self.result = result


def grading_settings(environ=None) -> dict:
    """What grading mode the environment asks for: ``{"record": path or None, "raise": bool}``.

    Parameters
    ----------
    environ : mapping of str to str, optional
        The environment to read (default ``os.environ``).

    Returns
    -------
    dict
        ``"record"``: the path of ``KINLAB_GRADING`` or None; ``"raise"``: True when
        ``KINLAB_GRADING_RAISE`` is set (not 0/false/no) or nbgrader is executing.
    """
    env = os.environ if environ is None else environ
    flag = env.get(GRADING_RAISE_ENV, "").strip().lower() not in ("", "0", "false", "no")
    return {"record": env.get(GRADING_ENV) or None,
            "raise": flag or env.get(NBGRADER_ENV, "") in ("autograde", "validate")}


_GRADING = grading_settings()
_grading_depth = 0


def _record(checker: str, module: str, result: CheckResult) -> None:
    path = _GRADING["record"]
    if not path:
        return
    line = {"checker": checker, "module": module, "status": result.status, "passed": bool(result.passed),
            "message": result.message}
    with open(path, "a", encoding="utf-8") as fh:     # one line, flushed at once: a later crash keeps it
        fh.write(json.dumps(line, ensure_ascii=False) + "\n")


def graded(check: Callable, checker: Optional[str] = None, module: Optional[str] = None) -> Callable:
    """``check`` wrapped for grading: its verdict is recorded and, in raise mode, a failure raises.

    Only the outermost checker call records (a checker that calls another records once). A
    checker that raises (wrong number of arguments, interrupted) is recorded as "error" (or
    "timed out" for a KeyboardInterrupt: the grader stopping a cell) and the exception goes on.

    Parameters
    ----------
    check : callable
        A checker; one already wrapped is returned as it is.
    checker : str, optional
        Its name in the records (default ``check.__name__``).
    module : str, optional
        Its module in the records (default ``check.__module__``).

    Returns
    -------
    callable
        The wrapped checker (same name and docstring), returning the same result.
    """
    if getattr(check, "_kinlab_graded", False):
        return check
    checker = checker or getattr(check, "__name__", "check")
    module = module or getattr(check, "__module__", "")

    @functools.wraps(check)
    def wrapper(*args, **kwargs):
        """Call the checker, record its verdict and, in raise mode, raise on a failure.

        Parameters
        ----------
        *args, **kwargs
            Passed to the checker.

        Returns
        -------
        CheckResult
            The checker's result (a non-result is replaced by an ``"error"`` result).
        """
        global _grading_depth
        _grading_depth += 1
        try:
            result = check(*args, **kwargs)
        except BaseException as exc:
            if _grading_depth == 1:
                status = "timed out" if isinstance(exc, KeyboardInterrupt) else "error"
                text = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
                _record(checker, module, CheckResult(checker, False, f"✘ {checker} raised {type(exc).__name__}"
                                                                     + (f": {text}" if text else ""), status))
            raise
        finally:
            _grading_depth -= 1
        if _grading_depth == 0:
            if not isinstance(result, CheckResult):
                result = CheckResult(checker, False, f"✘ {checker} returned {_show(result)}, not a verdict", "error")
            _record(checker, module, result)
            if _GRADING["raise"] and not result.passed:
                raise CheckFailed(result)
        return result

    wrapper._kinlab_graded = True
    return wrapper


def wrap_checkers(module) -> list:
    """Wrap every checker of ``module`` (its ``check_*`` names) with :func:`graded`; returns the names.

    A checker is a function built by :func:`make_checker` or defined in the module itself;
    helpers imported from here (``check_function``) are left alone.

    Parameters
    ----------
    module : module
        A module of :mod:`kinlab.exercises`; its attributes are replaced in place.

    Returns
    -------
    list of str
        The names wrapped now (not those wrapped before).
    """
    names = getattr(module, "__all__", None) or [n for n in vars(module) if n.startswith("check_")]
    done = []
    for name in names:
        fn = getattr(module, name, None)
        if not name.startswith("check_") or not callable(fn) or getattr(fn, "_kinlab_graded", False):
            continue
        if getattr(fn, "_kinlab_checker", False) or getattr(fn, "__module__", None) == module.__name__:
            setattr(module, name, graded(fn, name, module.__name__))
            done.append(name)
    return done


class _GradingLoader:
    """Runs a module with its own loader, then wraps its checkers (grading mode only)."""

    def __init__(self, loader):
        self._loader = loader

    def create_module(self, spec):
        return self._loader.create_module(spec)

    def exec_module(self, module):
        self._loader.exec_module(module)
        wrap_checkers(module)

    def __getattr__(self, name):            # get_source, get_filename, ... for tracebacks and inspect
        return getattr(self._loader, name)


class _GradingFinder:
    """A meta-path finder for ``kinlab.exercises.*``: the modules load as usual, then get wrapped."""

    PREFIX = "kinlab.exercises."

    def find_spec(self, fullname, path, target=None):
        if not fullname.startswith(self.PREFIX) or fullname == __name__:
            return None
        for finder in sys.meta_path:
            if finder is self or not hasattr(finder, "find_spec"):
                continue
            spec = finder.find_spec(fullname, path, target)
            if spec is not None:
                if spec.loader is not None and hasattr(spec.loader, "exec_module"):
                    spec.loader = _GradingLoader(spec.loader)
                return spec
        return None


def _start_grading() -> None:
    global TIME_LIMIT
    limit = os.environ.get(GRADING_TIME_LIMIT_ENV)
    if limit:
        TIME_LIMIT = float(limit)
    if not (_GRADING["record"] or _GRADING["raise"]):
        return
    if not any(isinstance(f, _GradingFinder) for f in sys.meta_path):
        sys.meta_path.insert(0, _GradingFinder())
    for name, mod in list(sys.modules.items()):      # any checker module loaded before this one
        if name.startswith(_GradingFinder.PREFIX) and name != __name__ and mod is not None:
            wrap_checkers(mod)


_start_grading()
