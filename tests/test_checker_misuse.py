"""Every checker, given any student function, answers in one clear line and never passes a wrong
answer: the same list of misuses for all of them (results that are not numbers, None, complex
numbers, numbers as strings, exceptions, endless loops, kinlab's own functions)."""

from __future__ import annotations

import importlib
import pkgutil
import re
from pathlib import Path

import nbformat
import numpy as np
import pytest
import sympy

import kinlab.exercises as EX
from kinlab import rotations
from kinlab.exercises import _core
from test_assignment import notebook_solutions


def all_checkers():
    out = []
    for info in pkgutil.iter_modules(EX.__path__):
        if info.name.startswith("_"):
            continue
        mod = importlib.import_module(f"kinlab.exercises.{info.name}")
        for name in getattr(mod, "__all__", []):
            if name.startswith("check_") and callable(getattr(mod, name)):
                out.append((f"{info.name}.{name}", getattr(mod, name)))
    return out


CHECKERS = all_checkers()
NOTEBOOKS = sorted((Path(__file__).resolve().parents[1] / "notebooks").glob("[0-9][0-9]_*.ipynb"))
CALL = re.compile(r"(check_\w+)\((\w+)((?:, \w+)*)\)")


@pytest.fixture(scope="module")
def solutions():
    """``checker name -> (right function, extra arguments)`` from the notebooks' own solution cells.

    A notebook calls ``check_x(x)`` (or ``check_x(x, wash_clip)``) after the exercise cell that
    defines ``x``: that is a right answer, whatever form the checker's reference returns.
    """
    out = {}
    for path in NOTEBOOKS:
        nb = nbformat.read(path, as_version=4)
        if not any("### BEGIN SOLUTION" in c.source for c in nb.cells if c.cell_type == "code"):
            continue
        ns = notebook_solutions(path)
        solved = {n for c in nb.cells if c.cell_type == "code" and "### BEGIN SOLUTION" in c.source
                  for n in re.findall(r"^def (\w+)", c.source, re.M)}
        for c in nb.cells:
            for name, fn, extra in CALL.findall(c.source) if c.cell_type == "code" else ():
                names = re.findall(r"\w+", extra)
                if fn in ns and all(e in ns for e in names) and (name not in out or fn in solved):
                    if name in out and out[name][2]:
                        continue                     # keep the first exercise solution
                    out[name] = (ns[fn], tuple(ns[e] for e in names), fn in solved)
    return out


@pytest.fixture
def short_time_limit(monkeypatch):
    """The endless loop is stopped after 0.3 s, not 10 s (the right answers keep the real limit:
    on a loaded machine writing and reading back an AMC file can take longer than 0.3 s)."""
    monkeypatch.setattr(_core, "TIME_LIMIT", 0.3)


def _run(check, f, solutions):
    return check(f, *solutions.get(check.__name__, (None, (), False))[1])


def test_every_checker_is_used_by_a_notebook_with_its_solution(solutions):
    assert len(CHECKERS) >= 25
    for qual, check in CHECKERS:
        assert check.__name__ in solutions, f"{qual}: no notebook solves this exercise"


def _complex(x):
    if isinstance(x, tuple):
        return tuple(_complex(v) for v in x)
    if isinstance(x, (int, float, np.ndarray, np.number)):
        return np.asarray(x) + 5j
    return x


def _as_text(x):
    if isinstance(x, tuple):
        return tuple(_as_text(v) for v in x)
    if isinstance(x, (int, float, np.number)):
        return str(float(x))
    if isinstance(x, np.ndarray):
        return np.asarray(x).astype(str)
    return x


def _loop(*args, **kwargs):
    while True:
        pass


def _raise(*args, **kwargs):
    raise ValueError("boom")


#: misuse -> (student function, phrases one of which the message must contain; () = any clear failure)
MISUSES = {
    "a string": (lambda *a, **k: "todo", ()),
    "None": (lambda *a, **k: None, ("did you forget `return`",)),
    "a dict": (lambda *a, **k: {}, ()),
    "a ragged list": (lambda *a, **k: [[1.0, 2.0], [3.0]], ()),
    "a sympy Matrix": (lambda *a, **k: sympy.Matrix([[1, 0], [0, 1]]), ()),
    "an exception": (_raise, ("raised ValueError: boom",)),
    "an endless loop": (_loop, ("stopped after 0.3 s",)),
    "kinlab's own function": (rotations.matrix_from_euler, ("kinlab's own kinlab.rotations.matrix_from_euler",)),
}


@pytest.mark.usefixtures("short_time_limit")
@pytest.mark.parametrize("misuse", list(MISUSES))
@pytest.mark.parametrize("qual, check", CHECKERS, ids=[q for q, _ in CHECKERS])
def test_a_misuse_gets_one_clear_line(qual, check, misuse, solutions):
    f, phrases = MISUSES[misuse]
    res = _run(check, f, solutions)
    assert isinstance(res, _core.CheckResult) and not res, f"{qual} passed {misuse}"
    text = repr(res)
    first = text.splitlines()[0]
    assert first.startswith("✘") and res.status in ("failed", "error", "timed out"), text
    assert "Traceback" not in text and len(text.splitlines()) >= 1
    assert not phrases or any(p in text for p in phrases), f"{qual}, {misuse}: {text}"


@pytest.mark.parametrize("qual, check", CHECKERS, ids=[q for q, _ in CHECKERS])
def test_a_right_answer_made_complex_or_text_fails(qual, check, solutions):
    right = solutions[check.__name__][0]
    assert _run(check, lambda *a, **k: right(*a, **k), solutions), f"{qual}: the right answer must pass"
    for wrong, phrase in ((lambda *a, **k: _complex(right(*a, **k)), "complex"),
                          (lambda *a, **k: _as_text(right(*a, **k)), "str")):
        res = _run(check, wrong, solutions)
        if check.__name__ in ("check_wash_clip", "check_write_reanimated", "check_splice_clips"):
            continue                                 # these return objects (a WashedMotion, a Motion), not numbers
        assert not res and (phrase in repr(res) or phrase == "str" and "text" in repr(res)), f"{qual}: {res!r}"
