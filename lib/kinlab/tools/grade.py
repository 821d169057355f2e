"""Grade a whole class: ``make grade SUBMISSIONS=dir`` (or ``python -m kinlab.tools.grade dir``).

Every submitted notebook (the student edition, filled in) runs top to bottom **in a sandbox**
(:mod:`kinlab.tools.sandbox`: bubblewrap, no network, no view of anything but the students'
library and a private temporary folder, limits on memory, CPU, files and processes), several
at once (``--jobs``, default: the number of cores), with a time limit per cell and per
notebook. The **verdicts are computed here, in the grader's own processes**: when the run
reaches an exercise's checker cell, the grader evaluates the cell's arguments in the sandbox
(``wash_clip``), runs the instructor's checker itself, and calls the student's function in the
sandbox through a proxy with the checker's inputs, taking back only the returned values as data
(:mod:`kinlab.tools.wire`). Nothing the student's code prints, writes, patches or forks is read
as a verdict; a student's checker call is never run in the student's process.

What the student's function may use is enforced there too: in the sandbox's copy of the
students' library (:func:`sandbox_library`) every function that a checker of the notebook
names in its ``forbid`` list has its body replaced by ``raise OwnCodeRequired`` (so do the
library functions that call it), and ``kinlab.exercises`` holds no checker, reference or
helper, only the data the exercises hand out. No code in the sandbox can bring them back.
Checkers also try cases drawn from a seed the students do not know (``--seed``; by default
derived from the instructor's notebooks), so an answer cannot be a table of the published
cases' answers.

Layout::

    SUBMISSIONS/<student>/.../<NN_name>.ipynb      one folder per student (nbgrader's
                                                   submitted/<student>/<assignment>/ works too)
    OUT/grades.csv                                 one row per student, one column per exercise
    OUT/grades.json                                the same with every message and note
    OUT/feedback/<student>.html                    one page per student: each checker's message
    OUT/work/<student>/<notebook>/result.json      what happened, cell by cell (the instructor's)
    OUT/earlier/<n>/                               the grades of an earlier run into OUT, kept

The exercises are those of the instructor's notebooks (``--source``, default ``notebooks/``),
found by the rule of :mod:`kinlab.tools.nbgrader_cells`: a solution cell, then the cell that
calls its checker. The assignment is every notebook that at least one student handed in, or
``--notebooks``. Each exercise gets one of :data:`STATUSES`:

* the checker's own verdict when it ran: ``passed``, ``failed``, ``not implemented``,
  ``error`` (the function raised), ``timed out`` (the checker stopped it);
* ``error`` when the checker cell could not run the checker (a renamed or deleted function,
  a cell moved above its function) or when the kernel died before it;
* ``timed out`` when the notebook was stopped before the checker cell (a cell that would not
  stop when interrupted, the notebook limit);
* ``missing`` when no cell calls the checker (the checker cell was deleted: a worked example
  that calls the same checker with a function handed out as it was does not count), or the
  notebook was not submitted.

The total is the number of exercises passed (one point each, as in the nbgrader metadata). The
same submissions give the same files (no timings in them).
"""

from __future__ import annotations

import argparse
import ast
import csv
import hashlib
import html
import importlib
import inspect
import json
import os
import pkgutil
import queue
import re
import shutil
import signal
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

from . import student
from .nbgrader_cells import Exercise, Layout, cell_sha, layout_of  # noqa: F401 - Exercise and Layout: the grader's API

STATUSES = ("passed", "failed", "not implemented", "error", "timed out", "missing")
#: Seconds one cell may run; a checker cell may run this long in all (its function gets 10 s per case).
CELL_TIMEOUT = 120
#: Seconds one notebook may run, all cells together.
NOTEBOOK_TIMEOUT = 600
#: Sandbox starts tried before a notebook is graded "no kernel".
KERNEL_START_ATTEMPTS = 3
#: Folders of the submissions folder that are never a student (reported, not graded).
NOT_STUDENTS = (".ipynb_checkpoints", ".git", "__pycache__")


def notebook_exercises(path) -> list[Exercise]:
    """The exercises of one instructor notebook (a file), in order."""
    import nbformat

    return notebook_exercises_of(nbformat.read(path, as_version=4), Path(path).name)


def notebook_exercises_of(nb, name) -> list[Exercise]:
    """The exercises of the instructor notebook ``nb`` (file name ``name``), in order."""
    return layout_of(nb, name).exercises


# -- the submissions -----------------------------------------------------------------------------------

@dataclass
class Found:
    """What one student handed in: ``{notebook name: path}``, and what the grader noticed."""

    notebooks: dict = field(default_factory=dict)
    notes: list = field(default_factory=list)


def find_submissions(root) -> tuple[dict, list]:
    """``({student: Found}, [skipped folders])``: one folder per student, notebooks anywhere inside.

    Symbolic links are never followed (a link is reported, not graded); checkpoint copies
    (``.ipynb_checkpoints``) are ignored; a folder whose name starts with a dot is a student
    like any other, except those in :data:`NOT_STUDENTS` (reported as skipped). Of two copies
    of one notebook (``draft/`` and ``final/``) the newest is graded and both are reported.

    Parameters
    ----------
    root : path
        The submissions folder.

    Returns
    -------
    students : dict
        ``{student: Found}``.
    skipped : list of str
        Entries of ``root`` that are not graded, each with the reason.
    """
    root = Path(root)
    if not root.is_dir():
        raise FileNotFoundError(f"no submissions folder {root}")
    out, skipped = {}, []
    for entry in sorted(root.iterdir(), key=lambda p: p.name):
        if entry.is_symlink():
            skipped.append(f"{entry.name}: a symbolic link, not followed")
            continue
        if not entry.is_dir():
            if entry.suffix == ".ipynb":
                skipped.append(f"{entry.name}: a notebook outside any student's folder")
            continue
        if entry.name in NOT_STUDENTS:
            skipped.append(f"{entry.name}: not a student's folder")
            continue
        found = Found()
        copies = {}
        for dirpath, dirnames, filenames in os.walk(entry, followlinks=False):
            here = Path(dirpath)
            for d in sorted(dirnames):
                if (here / d).is_symlink():
                    found.notes.append(f"{(here / d).relative_to(entry)}/: a symbolic link, not followed")
            dirnames[:] = sorted(d for d in dirnames if d != ".ipynb_checkpoints" and not (here / d).is_symlink())
            for f in sorted(filenames):
                if not f.endswith(".ipynb"):
                    continue
                p = here / f
                if p.is_symlink():
                    found.notes.append(f"{p.relative_to(entry)}: a symbolic link, not graded")
                    continue
                if p.is_file():
                    copies.setdefault(f, []).append(p)
        for name, paths in sorted(copies.items()):
            newest = max(paths, key=lambda p: (p.stat().st_mtime, str(p)))
            found.notebooks[name] = newest
            if len(paths) > 1:
                listed = ", ".join(str(p.relative_to(entry)) for p in paths)
                found.notes.append(f"{len(paths)} copies of {name} handed in ({listed}): graded "
                                   f"{newest.relative_to(entry)}, the newest")
        out[entry.name] = found
    return out, skipped


# -- the library the sandbox sees ----------------------------------------------------------------------

def _resolve(qualname: str):
    """The function behind a qualified name (imported as the grader has it), unwrapped; None if there is none."""
    from kinlab._assignment import resolve

    obj = resolve(qualname)
    try:
        obj = inspect.unwrap(obj) if obj is not None else None
    except ValueError:
        return None
    return obj if inspect.isfunction(obj) else None


def _defining(qualname: str):
    """``(source file, qualname inside it, first line)`` of the function behind ``qualname``, or None."""
    fn = _resolve(qualname)
    if fn is None or "<" in fn.__qualname__:
        return None
    try:
        path = inspect.getsourcefile(fn)
    except TypeError:
        return None
    if not path:
        return None
    return Path(path).resolve(), fn.__qualname__, fn.__code__.co_firstlineno


def _stub_functions(source: str, names: dict) -> tuple[str, list]:
    """Replace the bodies of the functions ``{qualname in module: refused name}`` by ``raise OwnCodeRequired``."""
    from kinlab._assignment import ASSIGNMENT_FUNCTIONS

    tree = ast.parse(source)
    lines = source.split("\n")
    edits, done = [], []

    def visit(body, prefix):
        for node in body:
            if isinstance(node, ast.ClassDef):
                visit(node.body, prefix + node.name + ".")
            elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and prefix + node.name in names \
                    and prefix + node.name not in done:
                first = node.body[0]
                indent = " " * first.col_offset
                refused = names[prefix + node.name]
                where = ASSIGNMENT_FUNCTIONS.get(refused, "")
                new = [f"{indent}from kinlab._assignment import OwnCodeRequired as _Refused",
                       f"{indent}raise _Refused({refused!r}, {where!r})"]
                edits.append((first.lineno - 1, node.end_lineno, new))
                done.append(prefix + node.name)

    visit(tree.body, "")
    for start, end, new in sorted(edits, reverse=True):
        lines[start:end] = new
    return "\n".join(lines), done


_STUB_SOURCE = '''"""Stand-ins for the checkers: while a notebook is graded they run in the grader."""

import json
from pathlib import Path


class _Later:
    def __init__(self, name):
        self.name = name
        self.passed = False
        self.status = "checked by the grader"
        self.message = f"{name}: while your notebook is graded, the grader runs this check itself"

    def __bool__(self):
        return False

    def __repr__(self):
        return self.message


def checker(name):
    def check(*args, **kwargs):
        return _Later(name)

    check.__name__ = name
    return check


def data(module):
    from kinlab.tools import wire

    values = json.loads((Path(__file__).parent / "_data.json").read_text(encoding="utf-8"))[module]
    return {k: wire.decode(v) for k, v in values.items()}
'''


def _exercise_stubs(folder: Path) -> None:
    """Write ``kinlab/exercises`` for the sandbox: every checker a stub, the modules' data kept, no other code."""
    import kinlab.exercises as package

    from . import wire

    shutil.rmtree(folder)
    folder.mkdir()
    data, names = {}, {}
    for info in pkgutil.iter_modules(package.__path__):
        if info.name.startswith("_"):
            continue
        mod = importlib.import_module(f"kinlab.exercises.{info.name}")
        names[info.name] = sorted(n for n in dir(mod) if n.startswith("check_") and callable(getattr(mod, n)))
        values = {}
        for n, v in vars(mod).items():
            if n.startswith("_") or callable(v) or inspect.ismodule(v) or n == "annotations":
                continue
            encoded = wire.encode(v)
            if "foreign" not in json.dumps(encoded):
                values[n] = encoded
        data[info.name] = values
    (folder / "_data.json").write_text(json.dumps(data), encoding="utf-8")
    (folder / "_stub.py").write_text(_STUB_SOURCE, encoding="utf-8")
    exported = []
    for modname, checkers in names.items():
        body = ['"""While a notebook is graded its checkers run in the grader: this module only names them."""',
                "from ._stub import checker as _checker, data as _data", ""]
        body += [f"{c} = _checker({c!r})" for c in checkers]
        body += ["", f"globals().update(_data({modname!r}))", ""]
        (folder / f"{modname}.py").write_text("\n".join(body), encoding="utf-8")
        exported += [(modname, c) for c in checkers if hasattr(package, c)]
    init = ['"""While a notebook is graded its checkers run in the grader, not here."""']
    init += [f"from .{m} import {c}" for m, c in exported]
    init += [f"from . import {m}" for m in names]
    (folder / "__init__.py").write_text("\n".join(init) + "\n", encoding="utf-8")


def notebook_forbid(layout: Layout, checkers: dict) -> tuple:
    """The library functions refused in a notebook's sandbox.

    The ``forbid`` of every checker of the notebook, and each checker's reference when it is
    a function of the library (``kinlab.quaternions.multiply``): the answer itself.
    """
    from kinlab._assignment import qualified_name

    out = []
    for ex in layout.exercises:
        check = checkers.get(ex.checker)
        names = list(getattr(check, "forbid", ()) or ())
        ref = getattr(check, "reference", None)
        if ref is not None:
            try:
                ref = inspect.unwrap(ref)
            except ValueError:
                ref = None
            module = getattr(ref, "__module__", "") or ""
            if module.startswith("kinlab.") and not module.startswith("kinlab.exercises") and "<" not in \
                    getattr(ref, "__qualname__", "<"):
                names.append(qualified_name(ref))
        for q in names:
            if q not in out:
                out.append(q)
    return tuple(out)


def sandbox_library(base: Path, out: Path, forbid) -> dict:
    """The students' library as a notebook's sandbox sees it, written to ``out/kinlab``.

    A copy of the student edition's ``kinlab`` (``base``) where ``kinlab.exercises`` holds only
    stand-ins for its checkers and its data, and every function of ``forbid`` raises
    :class:`kinlab._assignment.OwnCodeRequired` (a refused name that is not a function is
    reported, not ignored). A refused function of another package (``numpy.linalg.inv``) is
    stubbed in a copy of its file under ``out/overlays/``, which the sandbox mounts over the
    original (``out/overlays.json``; without a sandbox the agent stubs it in its own process).

    Parameters
    ----------
    base : path
        A folder holding the student edition's ``kinlab`` package.
    out : path
        The folder to write (replaced).
    forbid : iterable of str
        Qualified names of the functions to refuse.

    Returns
    -------
    dict
        ``{"refused": [names stubbed], "unknown": [names not found]}``.
    """
    base, out = Path(base), Path(out)
    if out.exists():
        shutil.rmtree(out)
    shutil.copytree(base / "kinlab", out / "kinlab", ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    _exercise_stubs(out / "kinlab" / "exercises")
    import kinlab

    package = Path(kinlab.__file__).resolve().parent
    by_file, unknown, overlays = {}, [], {}
    for q in forbid:
        if q.startswith("kinlab.exercises."):
            continue                               # the sandbox's kinlab.exercises holds no checker code at all
        where = _defining(q)
        if where is None:
            unknown.append(q)
            continue
        path, qual, _ = where
        if path.is_relative_to(package):
            target = out / "kinlab" / path.relative_to(package)
        else:                                       # a package outside kinlab (numpy.linalg.inv): a stubbed copy
            if path not in overlays:
                overlays[path] = out / "overlays" / f"{len(overlays) + 1}" / path.name
                overlays[path].parent.mkdir(parents=True)
                shutil.copy2(path, overlays[path])
            target = overlays[path]
        by_file.setdefault(target, {})[qual] = q
    refused = []
    for path, names in by_file.items():
        text, done = _stub_functions(path.read_text(encoding="utf-8"), names)
        path.write_text(text, encoding="utf-8")
        refused += [names[d] for d in done]
        unknown += [names[n] for n in names if n not in done]
    (out / "overlays.json").write_text(json.dumps(
        {"bind": [[str(copy), str(original)] for original, copy in overlays.items()],
         "outside": sorted(q for q in refused if not q.startswith("kinlab."))}, indent=1), encoding="utf-8")
    for p in sorted(out.rglob("*"), reverse=True):
        p.chmod(0o555 if p.is_dir() else 0o444)
    out.chmod(0o555)
    return {"refused": sorted(refused), "unknown": sorted(unknown)}


def checker_registry() -> dict:
    """``{checker name: checker}`` of every ``check_*`` of the ``kinlab.exercises`` modules (the instructor's)."""
    import kinlab.exercises as package

    out = {}
    for info in pkgutil.iter_modules(package.__path__):
        if info.name.startswith("_"):
            continue
        mod = importlib.import_module(f"kinlab.exercises.{info.name}")
        for n in dir(mod):
            fn = getattr(mod, n)
            if n.startswith("check_") and callable(fn) and (getattr(fn, "_kinlab_checker", False)
                                                            or getattr(fn, "__module__", None) == mod.__name__):
                out.setdefault(n, fn)
    return out


# -- one notebook, in a worker process -------------------------------------------------------------------

def _first_line(source: str) -> str:
    lines = [ln for ln in source.splitlines() if ln.strip()]
    line = lines[0].strip() if lines else ""
    return line if len(line) <= 60 else line[:57] + "..."


def check_calls(source: str, graded) -> Optional[list]:
    """The checker calls of a cell that the grader runs itself: ``[(checker, node)]``, or None when it does not parse.

    A call counts when it is a whole top-level statement (``check_x(f)``, ``mod.check_x(f)``,
    ``_ = check_x(f)``, ``result = check_x(f)``) of a graded checker.
    """
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return None
    out = []
    for stmt in tree.body:
        value = stmt.value if isinstance(stmt, (ast.Expr, ast.Assign, ast.AnnAssign)) else None
        if not isinstance(value, ast.Call):
            continue
        f = value.func
        name = f.id if isinstance(f, ast.Name) else f.attr if isinstance(f, ast.Attribute) else None
        if name in graded:
            out.append((name, stmt))
    return out


def _without(source: str, nodes) -> str:
    """``source`` with the statements ``nodes`` replaced by ``pass`` (the rest of the cell still runs)."""
    lines = source.split("\n")
    for node in sorted(nodes, key=lambda n: (n.lineno, n.col_offset), reverse=True):
        a, b = node.lineno - 1, node.end_lineno - 1
        head, tail = lines[a][: node.col_offset], lines[b][node.end_col_offset:]
        lines[a: b + 1] = [head + "pass" + tail]
    return "\n".join(lines)


def _call_args(source: str, stmt) -> tuple[list, dict]:
    value = stmt.value
    args = [ast.get_source_segment(source, a) for a in value.args]
    kwargs = {k.arg: ast.get_source_segment(source, k.value) for k in value.keywords if k.arg}
    return args, kwargs


class _Resolved:
    """What a checker cell's argument turned out to be when it is not callable (a number, a string, ...)."""

    def __init__(self, type_name, text):
        self.type_name = type_name
        self.text = text

    def __repr__(self):
        return self.text


def run_notebook(path, layout: Layout, lib, *, spec=None, checkers=None, cell_timeout=CELL_TIMEOUT,
                 notebook_timeout=NOTEBOOK_TIMEOUT, check_time_limit=None, seed=None, exercises=None) -> dict:
    """Run one submitted notebook in a sandbox and grade its exercises; what happened.

    Parameters
    ----------
    path : path
        The submitted notebook.
    layout : Layout
        The notebook as handed out.
    lib : path
        The folder with the sandbox's ``kinlab`` (:func:`sandbox_library`).
    spec : kinlab.tools.sandbox.SandboxSpec, optional
        How sandboxes are made (default: bubblewrap with the default limits).
    checkers : dict, optional
        ``{name: checker}`` (default :func:`checker_registry`).
    cell_timeout, notebook_timeout : float
        Seconds per cell (a checker cell: for the whole check) and for the whole notebook.
    check_time_limit : float, optional
        Seconds a checker gives the student's function per case (default the checkers' 10 s).
    seed : int, optional
        Seed of the checkers' extra cases.
    exercises : sequence of str, optional
        The checkers to run (default: all of ``layout``'s); the other exercises' checker cells
        are still the grader's (not run in the sandbox) but give no verdict, and the run ends
        after the last cell that calls one of ``exercises``.

    Returns
    -------
    dict
        ``{"status": "completed" | "kernel died" | "stopped" | "unreadable" | "no kernel",
        "message": str, "cells": [{"index", "first_line", "outcome", "error", "student"}],
        "verdicts": {checker: {"status", "message", "cell"}}, "calls": {checker: [cell indexes]},
        "output": the end of what the notebook printed}``. ``index`` counts from 0; messages
        count cells from 1, as a reader of the notebook would.
    """
    import nbformat

    import kinlab.exercises as ex

    from . import sandbox

    spec = spec or sandbox.SandboxSpec()
    checkers = checkers if checkers is not None else checker_registry()
    result = {"status": "completed", "message": "", "cells": [], "verdicts": {}, "calls": {}, "output": ""}
    try:
        nb = nbformat.read(path, as_version=4)
        if not isinstance(nb.get("cells"), list):
            raise ValueError("no list of cells")
    except Exception as exc:  # noqa: BLE001 - any broken file is graded, never a crash
        text = str(exc).strip().splitlines()
        result.update(status="unreadable", message=f"the file is not a readable notebook ({type(exc).__name__}"
                                                   f"{': ' + text[0][:200] if text else ''})")
        return result
    graded = {e.checker for e in layout.exercises}
    handed = set(layout.handed_out)
    plan = {}                                   # cell index -> the checker calls the grader runs there
    for i, cell in enumerate(nb.cells):
        if cell.get("cell_type") != "code" or not str(cell.get("source", "")).strip():
            continue
        source, sha = str(cell.source), cell_sha(str(cell.source))
        calls = check_calls(source, graded)
        if calls and sha in handed and sha not in layout.checker_cells:
            calls = []                          # a worked example, handed out as it is: not the exercise's check
        if calls:
            plan[i] = calls
            for name, _ in calls:
                result["calls"].setdefault(name, []).append(i)
    wanted = set(exercises) if exercises is not None else graded
    last = max([i for i, calls in plan.items() if any(n in wanted for n, _ in calls)], default=-1)
    if exercises is not None:
        result["calls"] = {k: v for k, v in result["calls"].items() if k in wanted}
    session = None
    for attempt in range(1, KERNEL_START_ATTEMPTS + 1):
        session = sandbox.Session(spec, lib)
        try:
            session.start()
            break
        except ex.StudentLost as exc:
            session.stop()
            session = None
            if attempt == KERNEL_START_ATTEMPTS:
                result.update(status="no kernel", message=f"the kernel did not start in {attempt} attempts ({exc})")
                return result
            time.sleep(1.0)
    deadline = time.monotonic() + notebook_timeout
    limit_block = ex.time_limit(check_time_limit)
    limit_block.__enter__()
    try:
        for i, cell in enumerate(nb.cells):
            if cell.get("cell_type") != "code" or not str(cell.get("source", "")).strip():
                continue
            if exercises is not None and i > last:
                break                               # nothing of this group's after here
            source = str(cell.source)
            sha = cell_sha(source)
            entry = {"index": i, "first_line": _first_line(source), "outcome": "not run", "error": None,
                     "student": sha not in handed}
            result["cells"].append(entry)
            if result["status"] != "completed":
                continue
            left = deadline - time.monotonic()
            if left < 1:
                result.update(status="stopped", message=f"the notebook ran past its limit of {notebook_timeout:g} s "
                                                        f"before cell {i + 1}")
                continue
            limit = max(1.0, min(cell_timeout, left))
            calls = plan.get(i)
            if calls:
                rest = _without(source, [node for _, node in calls])
                if any(not isinstance(s, ast.Pass) for s in ast.parse(rest).body):
                    _run(session, rest, limit, entry)
                else:
                    entry.update(outcome="ok")
                t_end = time.monotonic() + limit
                for name, node in calls:
                    if name not in wanted:
                        continue                    # another group's exercise: graded in its own sandbox
                    verdict = _check(session, source, node, name, checkers, t_end, seed, cell_timeout=limit)
                    verdict["cell"] = i
                    result["verdicts"][name] = verdict
                    if session.dead is not None:
                        break
            else:
                _run(session, source, limit, entry)
            if session.dead is not None and result["status"] == "completed":
                if "did not stop when interrupted" in session.dead:
                    result.update(status="stopped", message=f"cell {i + 1} ({entry['first_line']}) ran past the time "
                                                            f"limit of {limit:g} s and {session.dead}")
                    if entry["outcome"] in ("not run", "ok"):
                        entry.update(outcome="timed out", error=f"ran past the time limit of {limit:g} s")
                else:
                    result.update(status="kernel died", message=f"the kernel died in cell {i + 1} "
                                                                f"({entry['first_line']}): {session.dead}; the cells "
                                                                "after it did not run")
                    entry.update(outcome="kernel died", error=session.dead)
    finally:
        limit_block.__exit__(None, None, None)
        result["output"] = session.output_tail()[-4000:] if session is not None else ""
        if session is not None:
            session.stop()
    return result


def _run(session, source, limit, entry):
    answer = session.run_cell(source, limit)
    outcome = answer.get("outcome")
    if outcome == "ok":
        entry.update(outcome="ok")
    elif outcome == "error":
        entry.update(outcome="error", error=str(answer.get("error", "an error"))[:300])
    elif outcome in ("timed out", "interrupted"):
        entry.update(outcome="timed out", error=f"ran past the time limit of {limit:g} s and was interrupted")
    elif outcome == "lost":
        pass                                    # the caller says how the kernel was lost
    else:
        entry.update(outcome="error", error=f"the sandbox answered {outcome!r}")


def _check(session, source, node, name, checkers, t_end, seed, cell_timeout):
    """Run the instructor's checker ``name`` here, on the function(s) the cell names, in the sandbox."""
    import kinlab.exercises as ex

    where = f"the checker cell ({_first_line(source)})"
    check = checkers.get(name)
    if check is None:
        return {"status": "error", "message": f"{name} is not a checker of this library"}
    arg_src, kw_src = _call_args(source, node)
    session.deadline = t_end
    values = []
    for expr in list(arg_src) + list(kw_src.values()):
        answer = session.resolve(expr, max(1.0, t_end - time.monotonic()))
        outcome = answer.get("outcome")
        if outcome == "ok":
            if answer.get("callable"):
                values.append(session.function(expr, answer))
            else:
                values.append(_Resolved(str(answer.get("type", "object")), str(answer.get("repr", ""))))
            continue
        if outcome == "error":
            msg = f"{where} raised {answer.get('error')}"
            if str(answer.get("error", "")).startswith("NameError"):
                msg += " (was a function renamed, its cell deleted, or the cells run out of order?)"
            return {"status": "error", "message": msg}
        if outcome == "lost":
            return {"status": "error", "message": f"{where}: {answer.get('why')}"}
        return {"status": "timed out", "message": f"{where}: evaluating {expr} ran past the time limit"}
    args, kwargs = values[: len(arg_src)], dict(zip(kw_src, values[len(arg_src):]))
    try:
        with ex.extra_cases(seed):
            verdict = check(*args, **kwargs)
    except TypeError as exc:
        return {"status": "error", "message": f"{where} raised TypeError: {exc}"}
    except Exception as exc:  # noqa: BLE001 - the checker could not finish on what the function returned
        return {"status": "error", "message": f"✘ {name} could not finish: {type(exc).__name__}: {exc}"}
    if time.monotonic() > t_end + 1 and not getattr(verdict, "passed", False):
        return {"status": "timed out", "message": f"{where} ran past the time limit of {cell_timeout:g} s"}
    if not isinstance(verdict, ex.CheckResult):
        return {"status": "error", "message": f"{name} gave no verdict"}
    status = verdict.status if verdict.status in STATUSES else "error"
    return {"status": status, "message": verdict.message}


# -- from what happened to grades ----------------------------------------------------------------------

def exercise_groups(layout: Layout, checkers: dict, base, folder, source=None, *, spec=None, log=print) -> list:
    """The sandboxes a notebook needs: ``[(checkers, library folder, sandbox_library info)]``.

    One sandbox refuses the union of its exercises' ``forbid`` lists. The workbook's notebooks
    need one each (every checker of a notebook refuses the same functions). A notebook that mixes
    exercises of several notebooks (a problem sheet) may need more: with ``source`` (the
    instructor's notebook) the grader first grades it in a sandbox that refuses the union, and
    every exercise whose own solution is refused there (another exercise refuses a function it
    builds on, as notebook 00 refuses ``tf.rotation_2d`` and 02 builds with it) moves to a
    sandbox of its own group; each student's notebook then runs once per group.
    """
    pending, out = [[e.checker for e in layout.exercises]], []
    while pending:
        group = pending.pop(0)
        lib = Path(folder) / str(len(out) + 1)
        info = sandbox_library(base, lib, notebook_forbid(Layout(layout.name, [Exercise(layout.name, c)
                                                                                for c in group]), checkers))
        if source is None or len(group) == 1 and not out and not pending:
            out.append((group, lib, info))
            continue
        run = run_notebook(source, layout, lib, spec=spec, checkers=checkers, exercises=group)
        refused = [c for c in group if run["verdicts"].get(c, {}).get("status") == "failed"
                   and "your function calls" in run["verdicts"][c].get("message", "")]
        for c in group:
            v = run["verdicts"].get(c)
            if (c not in refused or len(group) == 1) and (v is None or v["status"] != "passed"):
                log(f"  {layout.name}: the instructor's own solution of {c} does not pass: "
                    f"{(v or {}).get('message', 'no verdict')[:200]}")
        if refused and len(refused) < len(group):
            keep = [c for c in group if c not in refused]
            shutil.rmtree(lib)
            pending[:0] = [keep, refused]
            continue
        if refused and len(refused) > 1:        # all of them refused: one sandbox each
            shutil.rmtree(lib)
            pending[:0] = [[c] for c in refused]
            continue
        out.append((group, lib, info))
    if len(out) > 1:
        log(f"  {layout.name}: {len(out)} sandboxes per submission (its exercises refuse functions others build on): "
            + "; ".join(", ".join(c.removeprefix("check_") for c in g) for g, _, _ in out))
    return out


def _merge_runs(groups, runs) -> dict:
    """One notebook's runs, one per exercise group, as one run (cells and status of the first)."""
    if len(runs) == 1:
        return runs[0]
    merged = dict(runs[0], verdicts={}, calls={}, group_status={})
    for group, run in zip(groups, runs):
        for c in group:
            if c in run.get("verdicts", {}):
                merged["verdicts"][c] = run["verdicts"][c]
            if c in run.get("calls", {}):
                merged["calls"][c] = run["calls"][c]
            merged["group_status"][c] = (run["status"], run["message"])
    return merged


def notebook_grades(layout: Layout, run) -> dict:
    """The status and message of every exercise of one notebook.

    Parameters
    ----------
    layout : Layout
        The notebook as handed out.
    run : dict or None
        What :func:`run_notebook` returned (None: not handed in).

    Returns
    -------
    dict
        ``{checker: {"status": ..., "message": ...}}``.
    """
    out = {}
    for ex in layout.exercises:
        if run is None:
            out[ex.checker] = {"status": "missing", "message": "notebook not handed in"}
            continue
        if run["status"] in ("unreadable", "no kernel"):
            out[ex.checker] = {"status": "error", "message": run["message"]}
            continue
        verdict = run["verdicts"].get(ex.checker)
        if verdict is not None:
            out[ex.checker] = {"status": verdict["status"], "message": verdict["message"]}
            continue
        calls = run["calls"].get(ex.checker)
        if not calls:
            out[ex.checker] = {"status": "missing",
                               "message": f"no cell calls {ex.checker}: the checker cell was deleted or changed"}
            continue
        run_status, run_message = run.get("group_status", {}).get(ex.checker, (run["status"], run["message"]))
        status = "timed out" if run_status == "stopped" else "error"
        out[ex.checker] = {"status": status, "message": f"not run: {run_message}"}
    return out


def _notes_of(run, name) -> list:
    notes = []
    if run["status"] not in ("completed",):
        notes.append((name, run["message"]))
    quiet = 0
    for c in run.get("cells", []):
        if c["outcome"] in ("error", "timed out"):
            if c["student"] or c["outcome"] == "timed out":
                notes.append((name, f"cell {c['index'] + 1} ({c['first_line']}): {c['error']}"))
            else:
                quiet += 1
    if quiet:
        notes.append((name, f"{quiet} cell(s) handed out as they were raised an error while graded (the library "
                            "functions the exercises replace are switched off then); they do not count"))
    return notes


# -- the whole class ---------------------------------------------------------------------------------

class Worker:
    """A worker process that grades one notebook after another (:func:`run_notebook`).

    Importing the checkers and the notebook reader costs seconds, so each worker does it once
    and serves many notebooks. A worker that does not answer in time is killed with its
    process group (and so every sandbox it started) and replaced; its notebook is graded from
    what it had written.
    """

    def __init__(self, log_path=None):
        self.proc = None
        self.log_path = log_path

    def _start(self):
        cmd = [sys.executable, "-m", "kinlab.tools.grade", "--serve"]
        err = open(self.log_path, "a", encoding="utf-8") if self.log_path else subprocess.DEVNULL
        try:
            self.proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=err,
                                         text=True, bufsize=1, start_new_session=True)
        finally:
            if self.log_path:
                err.close()

    def stop(self):
        if self.proc is not None and self.proc.poll() is None:
            try:
                os.killpg(self.proc.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            self.proc.wait()
        self.proc = None

    def run(self, job: dict, seconds: float) -> bool:
        """Run one job; False when the worker had to be killed or died."""
        import selectors

        if self.proc is None or self.proc.poll() is not None:
            self._start()
        try:
            self.proc.stdin.write(json.dumps(job) + "\n")
            self.proc.stdin.flush()
        except (BrokenPipeError, OSError):
            self.stop()
            return False
        deadline = time.monotonic() + seconds
        sel = selectors.DefaultSelector()
        sel.register(self.proc.stdout, selectors.EVENT_READ)
        try:
            while True:
                left = deadline - time.monotonic()
                if left <= 0 or not sel.select(timeout=left):
                    self.stop()
                    return False
                line = self.proc.stdout.readline()
                if not line:
                    self.stop()
                    return False
                if line.rstrip("\n").endswith(f"{_DONE} {job['job']}"):
                    return True
        finally:
            sel.close()


_DONE = "KINLAB-GRADE-DONE"


def serve():
    """The worker's loop (``--serve``): one JSON job per line on stdin, a done line on stdout."""
    from . import sandbox

    answers = os.fdopen(os.dup(1), "w", buffering=1)
    os.dup2(2, 1)
    sys.stdout = sys.stderr
    checkers = checker_registry()
    specs = {}
    for line in sys.stdin:
        if not line.strip():
            continue
        job = json.loads(line)
        key = (job["sandbox"], tuple(sorted(job["limits"].items())))
        if key not in specs:
            specs[key] = sandbox.SandboxSpec(job["sandbox"], sandbox.Limits(**job["limits"]))
        try:
            run = run_notebook(job["path"], Layout.from_json(job["layout"]), job["lib"], spec=specs[key],
                               checkers=checkers, cell_timeout=job["cell_timeout"],
                               notebook_timeout=job["notebook_timeout"], check_time_limit=job["check_time_limit"],
                               seed=job["seed"], exercises=job.get("exercises"))
        except Exception as exc:  # noqa: BLE001 - keep serving; this notebook is graded from what is known
            run = {"status": "no kernel", "message": f"the grader failed on this notebook ({type(exc).__name__}: "
                                                     f"{exc})", "cells": [], "verdicts": {}, "calls": {}}
            print(f"worker: {type(exc).__name__}: {exc}", file=sys.stderr)
        Path(job["job"], "result.json").write_text(json.dumps(run, indent=1, ensure_ascii=False), encoding="utf-8")
        answers.write(f"{_DONE} {job['job']}\n")
        answers.flush()


def _run_job(worker, job, seconds):
    job_dir = Path(job["job"])
    if job_dir.exists():
        shutil.rmtree(job_dir)
    job_dir.mkdir(parents=True)
    finished = worker.run(job, seconds)
    path = job_dir / "result.json"
    run = None
    if path.is_file():
        try:
            run = json.loads(path.read_text(encoding="utf-8"))
        except json.JSONDecodeError:
            run = None
    if run is None:
        why = "the grader's worker was stopped (the notebook ran past its limit)" if not finished else \
            "the grader's worker stopped before the notebook ran"
        run = {"status": "stopped" if not finished else "no kernel", "message": why, "cells": [], "verdicts": {},
               "calls": {}}
    return run


def default_seed(paths) -> int:
    """The seed of the extra cases: from the bytes of the instructor's notebooks (which students never see)."""
    h = hashlib.sha256(b"kinlab grading seed")
    for p in sorted(str(x) for x in paths):
        h.update(Path(p).read_bytes())
    return int.from_bytes(h.digest()[:4], "big")


class Refused(SystemExit):
    """``make grade`` will not grade: no sandbox can start (and ``--no-sandbox`` was not given)."""


def _keep_earlier(out_dir: Path, log) -> None:
    """Move the grades of an earlier run into ``out_dir/earlier/<n>/`` (never delete them)."""
    old = [n for n in ("grades.csv", "grades.json", "feedback", "work") if (out_dir / n).exists()]
    if not old:
        return
    n = 1
    while (out_dir / "earlier" / str(n)).exists():
        n += 1
    dest = out_dir / "earlier" / str(n)
    dest.mkdir(parents=True)
    for name in old:
        shutil.move(str(out_dir / name), str(dest / name))
    log(f"the earlier grades in {out_dir} are kept in {dest}/")


def _sanitiser(paths):
    """A function that takes the grader's own paths out of a message (feedback shows no instructor's path)."""
    import tempfile

    roots = sorted({str(Path(p).resolve()) for p in paths if p} | {str(p) for p in paths if p}, key=len, reverse=True)
    fetched = re.escape(str(Path(tempfile.gettempdir()).resolve())) + r"/kinlab-fetch-[^/\s]+/\d+/"
    pattern = re.compile("|".join([fetched] + [re.escape(r) + r"/?" for r in roots]))

    def clean(text):
        return pattern.sub(lambda m: "" if m.group(0).startswith(tempfile.gettempdir()) and "kinlab-fetch-" in
                           m.group(0) else "…/", text) if isinstance(text, str) else text

    return clean


def grade(submissions, out_dir="build/grades", *, source="notebooks", notebooks=None, jobs=None,
          cell_timeout=CELL_TIMEOUT, notebook_timeout=NOTEBOOK_TIMEOUT, check_time_limit=None, lib=None,
          sandbox=True, seed=None, layouts=None, limits=None, log=print) -> dict:
    """Grade every student of ``submissions``; write the CSV, the JSON and the feedback pages.

    Parameters
    ----------
    submissions : path
        One folder per student (see the module docstring).
    out_dir : path
        Where ``grades.csv``, ``grades.json``, ``feedback/`` and ``work/`` go; the grades of an
        earlier run there are moved to ``earlier/<n>/``.
    source : path
        The instructor's notebooks, whose exercises are graded.
    notebooks : list of str, optional
        File names of the assigned notebooks (default: every source notebook someone handed in).
    jobs : int, optional
        Notebooks run at once (default: the number of cores).
    cell_timeout, notebook_timeout : float
        Seconds per cell and per notebook.
    check_time_limit : float, optional
        Seconds a checker gives a student's function per case (default: the checkers' own 10 s).
    lib : path, optional
        A folder holding the student edition's ``kinlab`` (default: made from this library by
        ``make student``'s rule).
    sandbox : bool, default True
        Run each submission in a bubblewrap sandbox; when none can start, refuse
        (:class:`Refused`) unless this is False (``--no-sandbox``).
    seed : int, optional
        Seed of the checkers' extra cases (default :func:`default_seed` of the source notebooks).
    layouts : dict, optional
        ``{notebook name: Layout}`` instead of reading them from ``source`` (``make check``).
    limits : kinlab.tools.sandbox.Limits, optional
        Per-submission limits (memory, CPU, files, processes).
    log : callable
        Progress messages (``print``; ``None`` for silence).

    Returns
    -------
    dict
        ``{"columns": [...], "students": {student: {column: {"status", "message"}}},
        "totals": {student: int}, "notes": {student: [(notebook, note)]}, "skipped": [...],
        "elapsed": seconds, "runs": number of notebooks run, "sandbox": bool}``.
    """
    import nbformat

    from . import sandbox as sb

    log = log or (lambda *a, **k: None)
    out_dir, source = Path(out_dir), Path(source)
    if sandbox:
        problem = sb.sandbox_problem()
        if problem:
            raise Refused(f"make grade will not grade without a sandbox: {problem}. To grade anyway, with each "
                          "submission able to read and write what you can, pass --no-sandbox.")
    found, skipped = find_submissions(submissions)
    if layouts is None:
        sources = {p.name: p for p in sorted(source.glob("*.ipynb"))}
        if notebooks:
            names = [Path(n).name for n in notebooks]
            unknown = [n for n in names if n not in sources]
            if unknown:
                raise FileNotFoundError(f"not in {source}: {', '.join(unknown)}")
        else:
            names = sorted({n for f in found.values() for n in f.notebooks if n in sources})
        layouts = {n: layout_of(nbformat.read(sources[n], as_version=4), n) for n in names}
        if seed is None:
            seed = default_seed([sources[n] for n in names])
    else:
        names = [Path(n).name for n in notebooks] if notebooks else sorted(layouts)
    columns = [ex.column for n in names for ex in layouts[n].exercises]
    out_dir.mkdir(parents=True, exist_ok=True)
    _keep_earlier(out_dir, log)
    (out_dir / "feedback").mkdir(parents=True)
    (out_dir / "work").mkdir(parents=True)
    # the students' library, and each notebook's sandbox view of it
    checkers = checker_registry()
    libs_dir = out_dir / "work" / "sandbox-lib"
    if lib is None:
        base = out_dir / "work" / "student-lib"
        student.student_library(Path(__file__).resolve().parents[1], base / "kinlab")
    else:
        base = Path(lib)
    jobs = max(1, int(jobs or os.cpu_count() or 1))
    limits = limits or sb.Limits()
    spec = sb.SandboxSpec(bool(sandbox), limits)
    groups, refused = {}, {}
    for n in names:
        src = None if source is None else source / n
        groups[n] = exercise_groups(layouts[n], checkers, base, libs_dir / Path(n).stem,
                                    src if src is not None and src.is_file() else None, spec=spec, log=log)
        refused[n] = sorted({q for _, _, info in groups[n] for q in info["refused"]})
    todo = [(s, n, found[s].notebooks[n], k) for s in found for n in names if n in found[s].notebooks
            for k in range(len(groups[n]))]
    log(f"grading {len(found)} students, {len(names)} notebook(s), {len(columns)} exercise(s): "
        f"{len(todo)} notebook runs, {jobs} at a time, " + ("each in a sandbox" if sandbox else "WITHOUT a sandbox"))
    t0 = time.perf_counter()
    workers = queue.Queue()
    for k in range(min(jobs, max(1, len(todo)))):
        workers.put(Worker(out_dir / "work" / f"worker-{k + 1}.log"))
    limits_json = {k: getattr(limits, k) for k in ("memory_mb", "cpu_seconds", "file_mb", "tmp_mb", "processes")}

    def job(item):
        s, n, path, k = item
        exercises, group_lib, _ = groups[n][k]
        worker = workers.get()
        where = out_dir / "work" / s / Path(n).stem / (str(k + 1) if len(groups[n]) > 1 else "")
        spec = {"path": str(path), "job": str(where), "layout": layouts[n].to_json(), "lib": str(group_lib),
                "cell_timeout": cell_timeout, "notebook_timeout": notebook_timeout,
                "check_time_limit": check_time_limit, "seed": seed, "sandbox": bool(sandbox), "limits": limits_json,
                "exercises": exercises if len(groups[n]) > 1 else None}
        try:
            return item, _run_job(worker, spec, notebook_timeout + 240)
        finally:
            workers.put(worker)

    parts = {}
    try:
        with ThreadPoolExecutor(max_workers=jobs) as pool:
            for k, ((s, n, _, g), run) in enumerate(pool.map(job, todo), 1):
                parts.setdefault((s, n), {})[g] = run
                log(f"  [{k}/{len(todo)}] {s}/{n}" + (f" (part {g + 1})" if len(groups[n]) > 1 else "")
                    + f": {run['status']}")
    finally:
        while not workers.empty():
            workers.get().stop()
    runs = {key: _merge_runs([groups[key[1]][g][0] for g in sorted(got)], [got[g] for g in sorted(got)])
            for key, got in parts.items()}
    elapsed = time.perf_counter() - t0
    clean = _sanitiser([Path(__file__).resolve().parents[3], out_dir, source, Path(submissions), sys.prefix,
                        sys.base_prefix, Path.home()])
    students, totals, notes = {}, {}, {}
    for s in found:
        row, notes[s] = {}, []
        for n in names:
            run = runs.get((s, n))
            per = notebook_grades(layouts[n], run)
            for ex in layouts[n].exercises:
                row[ex.column] = {"status": per[ex.checker]["status"], "message": clean(per[ex.checker]["message"])}
            if run is not None:
                notes[s] += [(w, clean(t)) for w, t in _notes_of(run, n)]
        notes[s] += [("", clean(t)) for t in found[s].notes]
        extra = sorted(set(found[s].notebooks) - set(names))
        if extra:
            notes[s].append(("", "not graded (not part of this assignment): " + ", ".join(extra)))
        students[s] = row
        totals[s] = sum(row[c]["status"] == "passed" for c in columns)
    report = {"columns": columns, "students": students, "totals": totals, "notes": notes, "skipped": skipped,
              "elapsed": elapsed, "runs": len(todo), "sandbox": bool(sandbox), "refused": refused}
    write_csv(report, out_dir / "grades.csv")
    (out_dir / "grades.json").write_text(json.dumps({k: report[k] for k in ("columns", "students", "totals", "notes",
                                                                            "skipped", "sandbox", "refused")},
                                                    indent=1, ensure_ascii=False), encoding="utf-8")
    for s in students:
        (out_dir / "feedback" / f"{_file_name(s)}.html").write_text(feedback_page(s, report, layouts, names),
                                                                     encoding="utf-8")
    log(summary(report))
    for item in skipped:
        log(f"not graded: {item}")
    rate = len(todo) / elapsed * 60 if elapsed > 0 else float("inf")
    log(f"{len(todo)} notebooks graded in {elapsed:.1f} s with {jobs} jobs: {rate:.1f} per minute")
    log(f"wrote {out_dir / 'grades.csv'} and {len(students)} feedback pages in {out_dir / 'feedback'}/")
    return report




def _file_name(student_name: str) -> str:
    return re.sub(r"[^\w.-]", "_", student_name) or "_"


def csv_cell(text) -> str:
    """A CSV cell a spreadsheet shows as text: one that starts with ``= + - @`` (or a tab, a return) gets a ``'``."""
    text = str(text)
    return "'" + text if text[:1] in ("=", "+", "-", "@", "\t", "\r") else text


def write_csv(report, path) -> None:
    """``grades.csv``: ``student``, one column per exercise (its status), ``total`` (exercises passed), ``notes``."""
    with open(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(["student"] + report["columns"] + ["total", "notes"])
        for s, row in report["students"].items():
            notes = " | ".join((f"{n}: " if n else "") + t for n, t in report["notes"].get(s, ()))
            w.writerow([csv_cell(s)] + [row[c]["status"] for c in report["columns"]] + [report["totals"][s],
                                                                                          csv_cell(notes)])


def summary(report) -> str:
    """A text table: how many students got each status on each exercise."""
    cols = report["columns"]
    width = max([len(c) for c in cols] + [8])
    lines = [f"{'exercise':<{width}}  " + "  ".join(f"{s:>15}" for s in STATUSES)]
    for c in cols:
        counts = [sum(row[c]["status"] == s for row in report["students"].values()) for s in STATUSES]
        lines.append(f"{c:<{width}}  " + "  ".join(f"{n:>15}" for n in counts))
    return "\n".join(lines)


_STYLE = """body { font-family: sans-serif; max-width: 60em; margin: 2em auto; line-height: 1.4 }
table { border-collapse: collapse; width: 100% } td, th { border: 1px solid #ccc; padding: 4px 8px;
vertical-align: top; text-align: left } pre { margin: 0; white-space: pre-wrap; font-size: 90% }
.passed { background: #e6f4ea } .failed, .error, .timed-out { background: #fdecea }
.not-implemented, .missing { background: #fff4d6 }"""


def feedback_page(student_name, report, layouts, names) -> str:
    """One student's feedback: for every exercise the result and the checker's message (HTML)."""
    row, esc = report["students"][student_name], html.escape
    total, n = report["totals"][student_name], len(report["columns"])
    parts = [f"<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>Feedback: {esc(student_name)}"
             f"</title><style>{_STYLE}</style></head><body><main>",
             f"<h1>Feedback for {esc(student_name)}</h1>",
             f"<p><strong>{total} of {n}</strong> exercise(s) passed (one point each).</p>"]
    for name in names:
        parts.append(f"<h2>{esc(name)}</h2>")
        for where, note in report["notes"][student_name]:
            if where == name:
                parts.append(f"<p>{esc(note)}</p>")
        parts.append("<table><tr><th>exercise</th><th>result</th><th>what the checker said</th></tr>")
        for ex in layouts[name].exercises:
            g = row[ex.column]
            parts.append(f"<tr class=\"{g['status'].replace(' ', '-')}\"><td>{esc(ex.checker.removeprefix('check_'))}"
                         f"</td><td>{esc(g['status'])}</td><td><pre>{esc(g['message'])}</pre></td></tr>")
        parts.append("</table>")
    for where, note in report["notes"][student_name]:
        if where == "":
            parts.append(f"<p>{esc(note)}</p>")
    parts.append("</main></body></html>\n")
    return "\n".join(parts)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("submissions", nargs="?", help="one folder per student")
    ap.add_argument("--out", default="build/grades")
    ap.add_argument("--source", default="notebooks", help="the instructor's notebooks")
    ap.add_argument("--notebooks", nargs="*", help="file names of the assigned notebooks (default: all handed in)")
    ap.add_argument("--jobs", type=int, default=None, help="notebooks at once (default: the number of cores)")
    ap.add_argument("--cell-timeout", type=float, default=CELL_TIMEOUT)
    ap.add_argument("--notebook-timeout", type=float, default=NOTEBOOK_TIMEOUT)
    ap.add_argument("--check-time-limit", type=float, default=None,
                    help="seconds per case a checker gives a student's function (default 10)")
    ap.add_argument("--lib", default=None, help="a folder holding the student edition's kinlab "
                                                "(default: made from this library)")
    ap.add_argument("--no-sandbox", action="store_true",
                    help="grade without a sandbox (each submission can read and write what you can)")
    ap.add_argument("--seed", type=int, default=None, help="seed of the checkers' extra cases")
    ap.add_argument("--memory-mb", type=int, default=4096, help="memory per process of a submission (MiB)")
    ap.add_argument("--serve", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.serve:
        serve()
        return 0
    if not args.submissions:
        ap.error("give the submissions folder (make grade SUBMISSIONS=dir)")
    from .sandbox import Limits

    try:
        grade(args.submissions, args.out, source=args.source, notebooks=args.notebooks, jobs=args.jobs,
              cell_timeout=args.cell_timeout, notebook_timeout=args.notebook_timeout,
              check_time_limit=args.check_time_limit, lib=args.lib, sandbox=not args.no_sandbox, seed=args.seed,
              limits=Limits(memory_mb=args.memory_mb))
    except Refused as exc:
        print(exc, file=sys.stderr)
        return 3
    return 0


if __name__ == "__main__":
    sys.exit(main())
