"""The checker framework behind every exercise (see the package docstring)."""

from __future__ import annotations

import html
from dataclasses import dataclass, field
from typing import Any, Callable, Optional, Sequence

import numpy as np

SEED = 20261212  # one fixed seed: a checker gives the same verdict every run


@dataclass
class Case:
    """One input to try: positional and keyword arguments, and an optional label."""

    args: tuple = ()
    kwargs: dict = field(default_factory=dict)
    label: str = ""

    def __init__(self, *args, label="", **kwargs):
        self.args = args
        self.kwargs = kwargs
        self.label = label

    def describe(self, names: Optional[Sequence[str]] = None) -> str:
        parts = []
        for i, a in enumerate(self.args):
            n = names[i] if names and i < len(names) else None
            parts.append(f"{n} = {_show(a)}" if n else _show(a))
        parts += [f"{k} = {_show(v)}" for k, v in self.kwargs.items()]
        return ", ".join(parts)


def _show(x) -> str:
    if isinstance(x, np.ndarray) or (isinstance(x, (list, tuple)) and x and
                                       all(isinstance(v, (int, float, np.floating)) for v in np.ravel(np.asarray(x, dtype=object)))):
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
    """The verdict of a checker: truthy when passed; prints as a short message."""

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
    """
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


def compare_allclose(expected, got, atol=1e-9, rtol=1e-9) -> Optional[str]:
    """None when ``got`` matches ``expected`` numerically (shape included), else why not."""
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
    """Like :func:`compare_allclose` but angles equal modulo 2 pi count as equal."""
    msg = compare_allclose(expected, got, atol=atol)
    if msg is None or msg.startswith(("expected numbers", "expected shape", "the result")):
        return msg
    d = (np.asarray(got, dtype=float) - np.asarray(expected, dtype=float) + np.pi) % (2 * np.pi) - np.pi
    return None if np.all(np.abs(d) <= atol) else msg


def compare_rotation_quaternion(expected, got, atol=1e-9) -> Optional[str]:
    """Quaternions compared as rotations: ``q`` and ``-q`` are both right."""
    msg = compare_allclose(expected, got, atol=atol)
    if msg is None:
        return None
    alt = compare_allclose(-np.asarray(expected, dtype=float), got, atol=atol)
    return None if alt is None else msg


def check_function(
    student: Callable,
    reference: Callable,
    cases: Sequence[Case],
    *,
    name: Optional[str] = None,
    arg_names: Optional[Sequence[str]] = None,
    compare: Callable[[Any, Any], Optional[str]] = compare_allclose,
    hint: str = "",
    hints: Optional[Callable[[Case, Any, Any], Optional[str]]] = None,
) -> CheckResult:
    """Run ``student`` and ``reference`` on every case and report the first difference.

    Parameters
    ----------
    student, reference : callable
    cases : sequence of Case
    name : str, optional
        The exercise's function name (defaults to ``student.__name__``).
    arg_names : sequence of str, optional
        Names of the positional arguments, used when printing a failing input.
    compare : callable
        ``compare(expected, got) -> None or str``.
    hint : str
        General advice shown with a failure.
    hints : callable, optional
        ``hints(case, expected, got) -> str or None``: a hint for a specific mistake
        (for example "you applied the matrices in the opposite order").
    """
    name = name or getattr(student, "__name__", "your function")
    if not callable(student):
        return CheckResult(name, False, f"✘ {name}: expected a function, got {type(student).__name__}", "error")
    for n, case in enumerate(cases, 1):
        expected = reference(*case.args, **case.kwargs)
        try:
            got = student(*_copy(case.args), **_copy(case.kwargs))
        except NotImplementedError:
            return CheckResult(
                name, False,
                f"… {name}: not implemented yet. Replace the `raise NotImplementedError` line"
                " with your code, run the cell, then run this check again.",
                "not implemented")
        except Exception as exc:  # noqa: BLE001 - report, never a traceback
            where = f"case {n} of {len(cases)}" + (f" ({case.label})" if case.label else "")
            return CheckResult(
                name, False,
                f"✘ {name} raised {type(exc).__name__}: {exc}\n  on {where}: {case.describe(arg_names)}",
                "error")
        why = compare(expected, got)
        if why is not None:
            where = f"case {n} of {len(cases)}" + (f" ({case.label})" if case.label else "")
            lines = [f"✘ {name} is not right yet: {where}", f"  input: {case.describe(arg_names)}",
                     "  " + why.replace("\n", "\n  ")]
            specific = hints(case, expected, got) if hints else None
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


def make_checker(
    reference: Callable,
    *,
    cases: Sequence[Case] = (),
    random_cases: Optional[Callable[[np.random.Generator], Sequence[Case]]] = None,
    name: Optional[str] = None,
    arg_names: Optional[Sequence[str]] = None,
    compare: Callable[[Any, Any], Optional[str]] = compare_allclose,
    hint: str = "",
    hints: Optional[Callable] = None,
    doc: str = "",
) -> Callable[[Callable], CheckResult]:
    """Build a checker ``check(student_function) -> CheckResult`` for one exercise.

    Fixed ``cases`` run first (edge cases belong there), then ``random_cases(rng)`` with
    a fixed seed, so the verdict is reproducible.
    """

    def check(student: Callable) -> CheckResult:
        rng = np.random.default_rng(SEED)
        all_cases = list(cases) + (list(random_cases(rng)) if random_cases else [])
        return check_function(student, reference, all_cases, name=name or getattr(student, "__name__", None),
                              arg_names=arg_names, compare=compare, hint=hint, hints=hints)

    check.__doc__ = doc or f"Check your implementation of {name or 'the exercise'} (run it on fixed and random cases)."
    check.__name__ = f"check_{name}" if name else "check"
    return check
