"""The checker framework behind every exercise (see the package docstring)."""

from __future__ import annotations

import contextlib
import copy
import functools
import html
import inspect
import os
import signal
import stat
import sys
import tempfile
import textwrap
import threading
import zlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Optional, Sequence

import numpy as np

from .._assignment import ASSIGNMENT_FUNCTIONS, OwnCodeRequired, forbidden, qualified_name, resolve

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
    if getattr(type(x), "_kinlab_foreign", False):
        return x.text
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
    if getattr(type(got), "_kinlab_foreign", False):      # what a remote student returned that is not data
        return got.why()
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


class StudentTimedOut(BaseException):
    """Raised inside a student's function when its time is up (a BaseException: a student's own
    ``except Exception`` does not catch it); a remote student's proxy raises it too."""


_TimedOut = StudentTimedOut          # the name the checkers of this package use


class StudentRaised(Exception):
    """A remote student's function raised: the type's name and the first line of its message.

    Parameters
    ----------
    type_name : str
        The name of the exception's type in the student's process (``"ZeroDivisionError"``).
    message : str
        The first line of its message.
    """

    def __init__(self, type_name: str, message: str = ""):
        super().__init__(message)
        self.type_name = type_name
        self.message = message


class StudentLost(Exception):
    """A remote student's process ended (or broke its channel) while running the function.

    Parameters
    ----------
    reason : str
        What happened, one sentence for the student.
    """


def is_remote(student) -> bool:
    """Whether ``student`` is a function in another process (a grading sandbox), called by proxy.

    Parameters
    ----------
    student : object
        What a checker was given.

    Returns
    -------
    bool
        True for the grader's proxies (they have ``_kinlab_remote = True`` and a
        ``remote_call`` method), False for everything else.
    """
    return getattr(type(student), "_kinlab_remote", False) is True


def _time_limit(seconds):
    """Context manager: raise :class:`StudentTimedOut` after ``seconds`` (main thread, Unix only)."""
    usable = (seconds and hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread())
    if not usable:
        return contextlib.nullcontext()

    @contextlib.contextmanager
    def limit():
        def alarm(signum, frame):
            raise StudentTimedOut()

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

    Sees through ``functools.partial`` and decorators; for a remote student, the module and
    name its process reported.

    Parameters
    ----------
    fn : callable
        The function handed to a checker.

    Returns
    -------
    str or None
        ``"kinlab.rotations.matrix_from_euler"`` and the like, or None.
    """
    if is_remote(fn):
        module, qual = getattr(fn, "remote_module", "") or "", getattr(fn, "remote_qualname", "") or "?"
        return f"{module}.{qual}" if module == "kinlab" or module.startswith("kinlab.") else None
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


# -- what a student's function may not call ----------------------------------------------------------
#
# A checker names, in ``forbid``, the library functions that would do its exercise. While it runs
# the student's function in this process, a profile hook watches every Python call: running the
# code of a named function (however it was reached: an alias, a wrapper's ``__wrapped__``, a
# partial, another library function that calls it, a new thread) or any code of the checker
# modules themselves (their references and private helpers) makes the answer a failure that says
# so. In a notebook this is advice the student's own code could switch off (``sys.setprofile``);
# when a class is graded (``make grade``) the student's code runs in a sandbox whose library has
# those functions removed from its source, which no code in there can undo.

#: Modules of this package whose code a student's function may not run (every topic module).
_CHECKER_PACKAGE = __name__.rsplit(".", 1)[0]
_LRU_WRAPPER = type(functools.lru_cache(maxsize=None)(len))


@functools.lru_cache(maxsize=None)
def _code_of(qualname: str):
    """The code object behind the qualified name of a function (None if it does not resolve)."""
    obj = resolve(qualname)
    try:
        obj = inspect.unwrap(obj) if obj is not None else None
    except ValueError:
        return None
    return getattr(obj, "__code__", None)


def _checker_code(frame) -> Optional[str]:
    module = frame.f_globals.get("__name__") or ""
    if module.startswith(_CHECKER_PACKAGE + ".") and module != __name__:
        return f"{module}.{frame.f_code.co_name}"
    return None


@contextlib.contextmanager
def _watching(names: Sequence[str], functions: Sequence[Callable] = ()):
    """Within the block, record the first call into the code of ``names``, ``functions`` or the checker modules."""
    codes = {}                        # by identity: a student's code equal to a reference's is not the reference's
    for q in names:
        code = _code_of(q)
        if code is not None:
            codes[id(code)] = (code, q)
    for fn in functions:
        try:
            code = getattr(inspect.unwrap(fn), "__code__", None)
        except ValueError:
            code = None
        if code is not None:
            codes.setdefault(id(code), (code, qualified_name(inspect.unwrap(fn))))
    seen: list = []

    def hook(frame, event, arg):
        if seen:
            return
        if event == "call":
            entry = codes.get(id(frame.f_code))
            q = entry[1] if entry is not None and entry[0] is frame.f_code else _checker_code(frame)
            if q is not None:
                seen.append(q)
        elif event == "c_call" and type(arg) is _LRU_WRAPPER:      # a cached checker helper runs no Python code
            module = getattr(arg, "__module__", "") or ""
            if module.startswith(_CHECKER_PACKAGE + ".") and module != __name__:
                seen.append(f"{module}.{getattr(arg, '__qualname__', '?')}")

    old = sys.getprofile()
    sys.setprofile(hook)
    threading.setprofile(hook)
    try:
        yield seen
    finally:
        sys.setprofile(old)
        threading.setprofile(None)


def _refused_message(qual: str) -> str:
    where = ASSIGNMENT_FUNCTIONS.get(qual, "")
    if qual.startswith(_CHECKER_PACKAGE + "."):
        return f"your function calls {qual}, the checker's own code: the exercise asks for your own code"
    return str(OwnCodeRequired(qual, where))


# -- copies in, pristine data kept: a function that changes its argument is told so --------------------

def _same(a, b) -> bool:
    """Whether ``a`` (what the checker kept) and ``b`` (the student's copy after the call) are equal."""
    if isinstance(a, np.ndarray):
        if not isinstance(b, np.ndarray) or a.shape != b.shape or a.dtype != b.dtype:
            return False
        return bool(np.array_equal(a, b, equal_nan=a.dtype.kind in "fc"))
    if isinstance(a, (tuple, list)):
        return type(a) is type(b) and len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if isinstance(a, dict):
        return isinstance(b, dict) and a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    if isinstance(a, (float, np.floating)) and isinstance(b, (float, np.floating)) and np.isnan(a) and np.isnan(b):
        return True
    if hasattr(a, "__dict__") and not isinstance(a, type) and type(a).__eq__ is object.__eq__:
        return type(a) is type(b) and _same(vars(a), vars(b))
    try:
        return bool(a == b)
    except Exception:  # noqa: BLE001 - an object that cannot compare has changed as far as we know
        return False


def _changed_arguments(args, kwargs, given, names=None) -> list:
    """Names (or positions) of the arguments the student's function changed in place."""
    out = []
    for i, (a, g) in enumerate(zip(args, given[0])):
        if not _same(a, g):
            out.append(names[i] if names and i < len(names) else f"number {i + 1}")
    out += [k for k in kwargs if not _same(kwargs[k], given[1].get(k))]
    return out


def changed_message(name: str, which: Sequence[str], on: str = "") -> str:
    """The failure text for a function that changed its arguments in place.

    Parameters
    ----------
    name : str
        The exercise's function name.
    which : sequence of str
        The arguments that changed (names, or ``"number 2"``).
    on : str, default ""
        Where (``"\\n  on case 3 of 8: ..."``), appended.

    Returns
    -------
    str
        One sentence and the remedy.
    """
    what = ", ".join(f"`{w}`" if not w.startswith("number") else w for w in which)
    plural = "s" if len(which) > 1 else ""
    return (f"✘ {name} changed its argument{plural} {what} in place: a function must leave what it is given as it "
            f"was (the caller still needs it). Work on a copy (`M = np.array(M, dtype=float)`, `motion.copy()`), "
            f"or build new arrays instead of assigning into the input{on}")


def call_student(student, args=(), kwargs=None, *, name, where="", forbid=(), time_limit=None, arg_names=None,
                 watch=()):
    """Run the student's function once, safely: ``(value, None)`` or ``(None, CheckResult)``.

    The student's function gets deep copies of the arguments; the checker keeps the
    originals, so nothing the function does to its arguments changes what it is judged
    against, and a function that changes them in place is told so (a failure). Calls into
    the library functions named in ``forbid``, into the checker modules, and into the
    assignment functions are refused; the call is stopped after ``time_limit`` seconds
    (default :data:`TIME_LIMIT`, read at each call). A remote student (a grading sandbox's
    proxy, :func:`is_remote`) is called through its proxy, with the same outcomes. Every way
    it can go wrong becomes a one-line :class:`CheckResult`: not implemented yet, calls
    kinlab's answer, changes its argument, runs too long, raised an exception.

    Parameters
    ----------
    student : callable
        The student's function.
    args : tuple, default ()
        Positional arguments (the function gets deep copies).
    kwargs : dict, optional
        Keyword arguments (deep copies too).
    name : str
        The exercise's function name, for the messages (keyword-only).
    where : str, default ""
        Which case this is, appended to a failure message.
    forbid : sequence of str, default ()
        Qualified names of library functions the call may not run.
    time_limit : float, optional
        Seconds before the call is stopped (default :data:`TIME_LIMIT`; in this process only
        in the main thread on Unix).
    arg_names : sequence of str, optional
        Names of the positional arguments, for the "changed its argument" message.
    watch : sequence of callable, default ()
        More functions whose code the call may not run (a checker's reference).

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
    seen: list = []
    changed: list = []
    try:
        if is_remote(student):
            value, changed = student.remote_call(args, kwargs, time_limit=time_limit, arg_names=arg_names)
        else:
            given = copy.deepcopy((tuple(args), dict(kwargs)))
            with forbidden(forbid), _time_limit(time_limit), _watching(tuple(forbid), watch) as seen:
                value = plain_value(student(*given[0], **given[1]))
            if not seen:
                changed = _changed_arguments(args, kwargs, given, arg_names)
    except NotImplementedError:
        return None, CheckResult(
            name, False,
            f"… {name}: not implemented yet. Replace the `raise NotImplementedError` line"
            " with your code, run the cell, then run this check again.",
            "not implemented")
    except OwnCodeRequired as exc:
        return None, CheckResult(name, False, f"✘ {name}: {exc}{on}", "failed")
    except StudentTimedOut:
        return None, CheckResult(name, False, f"✘ {name} was stopped after {time_limit:g} s without returning "
                                              f"(an endless loop, or a loop over far too many items?){on}",
                                 "timed out")
    except RecursionError:
        return None, CheckResult(name, False, f"✘ {name} raised RecursionError: it calls itself without end{on}",
                                 "error")
    except StudentLost as exc:
        return None, CheckResult(name, False, f"✘ {name}: {exc}{on}", "error")
    except StudentRaised as exc:
        return None, CheckResult(name, False, f"✘ {name} raised {exc.type_name}: {exc.message}{on}", "error")
    except Exception as exc:  # noqa: BLE001 - report, never a traceback
        if seen:
            return None, CheckResult(name, False, f"✘ {name}: {_refused_message(seen[0])}{on}", "failed")
        text = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
        return None, CheckResult(name, False, f"✘ {name} raised {type(exc).__name__}: {text}{on}", "error")
    if seen:
        return None, CheckResult(name, False, f"✘ {name}: {_refused_message(seen[0])}{on}", "failed")
    if changed:
        return None, CheckResult(name, False, changed_message(name, changed, on), "failed")
    return value, None


@contextlib.contextmanager
def time_limit(seconds: Optional[float]):
    """Within the block, a checker gives a student's function ``seconds`` per case (None: unchanged).

    Parameters
    ----------
    seconds : float or None
        The limit (``make grade --check-time-limit``); :data:`TIME_LIMIT` again afterwards.

    Yields
    ------
    None
        The block runs with the limit.
    """
    global TIME_LIMIT
    old = TIME_LIMIT
    if seconds:
        TIME_LIMIT = float(seconds)
    try:
        yield
    finally:
        TIME_LIMIT = old


# -- extra cases: what make grade (and make check) try beyond the published ones ------------------------

_EXTRA = {"seed": None}


@contextlib.contextmanager
def extra_cases(seed: Optional[int]):
    """Within the block, checkers also try cases drawn from ``seed`` (None: only the published ones).

    ``make grade`` draws them from a seed the students do not know, so that an answer cannot
    be a table of the published cases' answers; ``make check`` from a seed it prints.

    Parameters
    ----------
    seed : int or None
        The seed of the extra cases.

    Yields
    ------
    None
        The block runs with the extra cases switched on.
    """
    old = _EXTRA["seed"]
    _EXTRA["seed"] = seed
    try:
        yield
    finally:
        _EXTRA["seed"] = old


def extra_rng(salt: str) -> Optional[np.random.Generator]:
    """The generator of a checker's extra cases (None in a notebook, where there are none).

    Parameters
    ----------
    salt : str
        The checker's name: each checker draws its own cases.

    Returns
    -------
    numpy.random.Generator or None
        Seeded from the block's seed and ``salt``, or None outside :func:`extra_cases`.
    """
    if _EXTRA["seed"] is None:
        return None
    return np.random.default_rng([int(_EXTRA["seed"]) & 0xFFFFFFFF, zlib.crc32(salt.encode())])


# -- files a student's function writes --------------------------------------------------------------------

#: Largest file a checker reads back from a student's function (bytes).
MAX_FILE_BYTES = 64 * 2**20


class LocalScratch:
    """A temporary folder where a student's function in this process writes its files.

    Parameters
    ----------
    folder : path
        The folder (made and removed by :func:`scratch`).
    """

    def __init__(self, folder):
        self.folder = Path(folder)

    def path(self, name: str) -> str:
        """The path to hand the student's function for a file called ``name``.

        Parameters
        ----------
        name : str
            A plain file name.

        Returns
        -------
        str
            The path inside the folder.
        """
        return str(self.folder / name)

    def fetch(self, path: str) -> Optional[Path]:
        """The file the function wrote at ``path``, if it is a regular file of at most :data:`MAX_FILE_BYTES`.

        Parameters
        ----------
        path : str
            A path given by :meth:`path`.

        Returns
        -------
        pathlib.Path or None
            The file to read, or None when nothing (or a link, a folder, a huge file) is there.
        """
        p = Path(path)
        try:
            st = os.lstat(p)
        except OSError:
            return None
        if not stat.S_ISREG(st.st_mode) or st.st_size > MAX_FILE_BYTES:
            return None
        return p


@contextlib.contextmanager
def scratch(student):
    """A folder for the files a student's function writes, and a way to read them back.

    For a function in this process a temporary folder; for a remote student (a grading
    sandbox) a folder inside its sandbox, whose files the proxy fetches.

    Parameters
    ----------
    student : callable
        The student's function (or a grader's proxy).

    Yields
    ------
    LocalScratch or the proxy's scratch
        ``path(name) -> str`` to hand the function, ``fetch(path) -> Path or None`` to read
        what it wrote (a regular file, not a link, of a sane size).
    """
    if is_remote(student):
        with student.scratch() as sc:
            yield sc
    else:
        with tempfile.TemporaryDirectory(prefix="kinlab-check-") as tmp:
            yield LocalScratch(tmp)


def _complex(x) -> bool:
    """``np.iscomplexobj(x)``, or True when that cannot even be asked (a ragged list: not numbers either)."""
    try:
        return bool(np.iscomplexobj(x))
    except Exception:  # noqa: BLE001 - ragged or odd objects are judged by parts_not_numbers
        return True


def plain_value(x):
    """What a student's function returned, with array-like objects (``__array__``) made arrays.

    A checker compares plain data; an object that only turns into an array when asked could run
    any code then, outside the watch of :func:`call_student`, so it is asked inside it (and, in
    a grading sandbox, inside the student's process).

    Parameters
    ----------
    x : object
        A returned value; tuples and lists are looked into (one level, up to 64 parts).

    Returns
    -------
    object
        ``x``, or ``np.asarray(x)`` for an array-like that is not an ndarray, number or text.
    """
    if type(x) in (tuple, list) and len(x) <= 64:
        return type(x)(plain_value(v) for v in x)
    if isinstance(x, (np.ndarray, np.generic, int, float, complex, str, bytes, type(None))) or isinstance(x, type):
        return x
    if hasattr(type(x), "__array__"):
        try:
            return np.asarray(x)
        except Exception:  # noqa: BLE001 - a broken __array__: the object is judged as it is
            return x
    return x


def low_precision(got) -> Optional[str]:
    """``"float32"`` (or ``"float16"``, ``"complex64"``) when a result, or a part of it, has fewer digits than float64.

    Parameters
    ----------
    got : object
        What a student's function returned (tuples and lists are looked into).

    Returns
    -------
    str or None
        The first low-precision dtype found, or None.
    """
    if isinstance(got, (tuple, list)):
        for part in got[:16]:
            low = low_precision(part)
            if low:
                return low
        return None
    dtype = getattr(got, "dtype", None)
    if isinstance(dtype, np.dtype) and dtype in (np.float16, np.float32, np.complex64):
        return str(dtype)
    return None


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
        what = getattr(student, "type_name", None) or type(student).__name__   # a grader's stand-in says its type
        return CheckResult(name, False, f"✘ {name}: expected a function, got {what}", "error")
    refused = refuse_kinlab(student, name)
    if refused is not None:
        return refused
    for n, case in enumerate(cases, 1):
        expected = None if reference is None else reference(*case.args, **case.kwargs)
        where = f"case {n} of {len(cases)}" + (f" ({case.label})" if case.label else "")
        got, failed = call_student(student, case.args, case.kwargs, name=name,
                                   where=f"{where}: {case.describe(arg_names)}", forbid=forbid,
                                   time_limit=time_limit, arg_names=arg_names,
                                   watch=(reference,) if reference is not None else ())
        if failed is not None:
            return failed
        why = None
        if got is None and (expected is not None or verify is not None):
            why = not_numbers(None)
        elif isinstance(got, (tuple, list)) and any(isinstance(p, (str, bytes, dict, complex)) or p is None
                                                    or _complex(p) for p in got):
            why = parts_not_numbers(got)
        elif not isinstance(got, (tuple, list)) and _complex(got):
            why = not_numbers(got)
        elif verify is not None:
            why = _safe(verify, case, got, default=f"could not check the result: got {_show(got)}")
        if why is None and reference is not None:
            why = _safe(compare, expected, got, default="could not compare the result: "
                        f"expected something like {_show(expected)}, got {_show(got)}")
        if why is not None:
            low = low_precision(got)
            if low:
                why = (f"your result is {low} (about {7 if '32' in low else 3} significant digits); the checker "
                       "compares to about 1e-9, so compute in float64, NumPy's default (drop the "
                       f"dtype={low} or .astype({low}))\n" + why)
            lines = [f"✘ {name} is not right yet: {where}", f"  input: {case.describe(arg_names)}",
                     "  " + why.replace("\n", "\n  ")]
            specific = _safe(hints, case, expected, got) if hints else None
            if specific:
                lines.append(f"  hint: {specific}")
            elif hint:
                lines.append(f"  hint: {hint}")
            return CheckResult(name, False, "\n".join(lines), "failed")
    return CheckResult(name, True, f"✔ {name} passed all {len(cases)} cases.", "passed")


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
        extra = extra_rng(check.__name__) if random_cases else None
        if extra is not None:               # make grade / make check: cases no student has seen
            all_cases += [Case(*c.args, label=(c.label + ", " if c.label else "") + "drawn by the grader", **c.kwargs)
                          for c in random_cases(extra)]
        return check_function(student, reference, all_cases, name=name or getattr(student, "__name__", None),
                              arg_names=arg_names, compare=compare, hint=hint, hints=hints, forbid=forbid,
                              time_limit=time_limit, verify=verify)

    check.reference = reference
    check.forbid = tuple(forbid)     # what the grader removes from the sandbox's library (make grade)
    check._kinlab_checker = True     # a checker: grading mode wraps it (see `graded`)

    doc = doc or f"Check your implementation of {name or 'the exercise'} (run it on fixed and random cases)."
    if "Returns\n" not in doc:      # the section every checker shares, written once
        doc = doc.rstrip() + "\n\n" + textwrap.indent(CHECKER_RETURNS, "    ")
    check.__doc__ = doc
    check.__name__ = f"check_{name}" if name else "check"
    return check


# -- nbgrader -----------------------------------------------------------------------------------------
#
# ``make grade`` (:mod:`kinlab.tools.grade`) runs every checker in the grader's own process, on
# the student's function in a sandbox: nothing here takes part in it. nbgrader's ``autograde``
# runs the notebook in the student's kernel instead, and scores a test cell 0 when it raises;
# for it (and for ``KINLAB_GRADING_RAISE=1``) a checker whose verdict is not "passed" raises
# :class:`CheckFailed` with the same message. Every ``check_*`` of the ``kinlab.exercises``
# modules is wrapped when its module is imported (an import hook, installed only then). That
# verdict is computed in the student's own kernel, so a student's code can forge it: grades
# that must be trusted come from ``make grade`` (README, "What an instructor can rely on").
#
# ``KINLAB_GRADING_TIME_LIMIT=<seconds>`` replaces :data:`TIME_LIMIT`.

GRADING_RAISE_ENV = "KINLAB_GRADING_RAISE"
GRADING_TIME_LIMIT_ENV = "KINLAB_GRADING_TIME_LIMIT"
#: nbgrader sets this while it executes a notebook ("autograde" or "validate").
NBGRADER_ENV = "NBGRADER_EXECUTION"


class CheckFailed(AssertionError):
    """A checker's verdict under nbgrader when it is not "passed" (the test cell fails).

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
    """Whether the environment asks checkers to raise on a failure: ``{"raise": bool}``.

    Parameters
    ----------
    environ : mapping of str to str, optional
        The environment to read (default ``os.environ``).

    Returns
    -------
    dict
        ``"raise"``: True when ``KINLAB_GRADING_RAISE`` is set (not 0/false/no) or nbgrader
        is executing.
    """
    env = os.environ if environ is None else environ
    flag = env.get(GRADING_RAISE_ENV, "").strip().lower() not in ("", "0", "false", "no")
    return {"raise": flag or env.get(NBGRADER_ENV, "") in ("autograde", "validate")}


_GRADING = grading_settings()
_grading_depth = 0


def graded(check: Callable, checker: Optional[str] = None, module: Optional[str] = None) -> Callable:
    """``check`` wrapped for nbgrader: a verdict that is not "passed" raises :class:`CheckFailed`.

    Only the outermost checker call raises (a checker that calls another raises once).

    Parameters
    ----------
    check : callable
        A checker; one already wrapped is returned as it is.
    checker : str, optional
        Its name (default ``check.__name__``).
    module : str, optional
        Its module (default ``check.__module__``).

    Returns
    -------
    callable
        The wrapped checker (same name and docstring), returning the same result.
    """
    if getattr(check, "_kinlab_graded", False):
        return check
    checker = checker or getattr(check, "__name__", "check")

    @functools.wraps(check)
    def wrapper(*args, **kwargs):
        """Call the checker and, in raise mode, raise on a verdict that is not "passed".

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
        finally:
            _grading_depth -= 1
        if _grading_depth == 0:
            if not isinstance(result, CheckResult):
                result = CheckResult(checker, False, f"✘ {checker} returned {_show(result)}, not a verdict", "error")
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
    """Runs a module with its own loader, then wraps its checkers (raise mode only)."""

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
    if not _GRADING["raise"]:
        return
    if not any(isinstance(f, _GradingFinder) for f in sys.meta_path):
        sys.meta_path.insert(0, _GradingFinder())
    for name, mod in list(sys.modules.items()):      # any checker module loaded before this one
        if name.startswith(_GradingFinder.PREFIX) and name != __name__ and mod is not None:
            wrap_checkers(mod)


_start_grading()
