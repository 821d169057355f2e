"""nbgrader cell metadata for the notebooks, by one rule (applied by ``make notebooks``).

The exercises already follow one layout (CONTRIBUTING.md): the student's function in a code
cell with its solution between ``### BEGIN SOLUTION`` and ``### END SOLUTION``, and right after
it a code cell calling the exercise's checker (``check_x(f)`` or ``module.check_x(f)``). From
that layout the rule gives every cell its nbgrader role (nbgrader's metadata, schema 3):

* an **exercise** cell (code with a solution) is an *autograded answer*: ``solution``,
  ``grade_id`` ``answer_<exercise>`` (``answer_rigid_inverse``);
* the **checker cell** right after it is an *autograded test* worth :data:`POINTS` point(s):
  ``grade``, ``locked``, ``grade_id`` = the checker's name (``check_rigid_inverse``); the
  checker raises in nbgrader (:class:`kinlab.exercises._core.CheckFailed`), so a test cell
  that does not pass scores 0;
* a markdown cell with an instructor's answer (``<!-- BEGIN SOLUTION -->``) is a *manually
  graded answer* worth :data:`POINTS` point(s) (``think_<n>``);
* the **set-up cell** (the imports and ``setup()``, second cell) is *read-only* (``locked``):
  nbgrader restores it before grading, so the checkers are always there;
* every other cell has no nbgrader metadata (the worked examples in notebook 00 call a checker
  on purpose with wrong functions: they are not exercises).

``make grade`` (:mod:`kinlab.tools.grade`) finds the exercises with the same functions, so the
two grade the same cells, one point each: a total is the number of exercises passed.
"""

from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass, field
from pathlib import Path

from .solutions import BEGIN, MD_BEGIN, STUB, student_notebook

#: Points of every autograded test and every manually graded answer.
POINTS = 1
SCHEMA_VERSION = 3
CHECK_CALL = re.compile(r"^\s*(?:_\s*=\s*)?(?:\w+\.)?(check_\w+)\s*\(", re.M)
SETUP_CALL = re.compile(r"^\s*(?:\w+\.)*setup\(", re.M)


def checker_calls(source: str) -> list[str]:
    """The checkers a code cell calls at the start of a line (``check_x(`` or ``mod.check_x(``), in order."""
    return CHECK_CALL.findall(source)


def exercise_cells(nb) -> list[tuple[int, int, str]]:
    """``(exercise cell index, checker cell index, checker name)`` of every exercise, in order.

    An exercise is a code cell with a solution (the instructor's ``### BEGIN SOLUTION``, or the
    student edition's stub in its place) whose next code cell calls a checker (the first one it
    calls). A solution cell without a checker cell after it is not graded.
    """
    out = []
    cells = nb.cells
    for i, cell in enumerate(cells):
        if cell.cell_type != "code" or (BEGIN not in cell.source and STUB[1] not in cell.source):
            continue
        j = next((k for k in range(i + 1, len(cells)) if cells[k].cell_type == "code"), None)
        if j is None:
            continue
        calls = checker_calls(cells[j].source)
        if calls and BEGIN not in cells[j].source:
            out.append((i, j, calls[0]))
    return out


def setup_cell(nb):
    """Index of the set-up cell (the first code cell calling ``setup(``), or None."""
    for i, cell in enumerate(nb.cells):
        if cell.cell_type == "code" and SETUP_CALL.search(cell.source):
            return i
    return None


def _meta(grade_id, *, grade=False, solution=False, locked=False):
    meta = {"grade": grade, "grade_id": grade_id, "locked": locked, "schema_version": SCHEMA_VERSION,
            "solution": solution, "task": False}
    if grade:
        meta["points"] = POINTS
    return meta


def roles(nb) -> dict[int, dict]:
    """``{cell index: nbgrader metadata}`` by the rule above (cells without a role are left out)."""
    out, used = {}, set()

    def unique(name):
        base, n = name, 2
        while name in used:
            name, n = f"{base}_{n}", n + 1
        used.add(name)
        return name

    s = setup_cell(nb)
    if s is not None:
        out[s] = _meta(unique("setup"), locked=True)
    for i, j, checker in exercise_cells(nb):
        out[i] = _meta(unique(f"answer_{checker.removeprefix('check_')}"), solution=True)
        out[j] = _meta(unique(checker), grade=True, locked=True)
    think = 0
    for i, cell in enumerate(nb.cells):
        if cell.cell_type == "markdown" and MD_BEGIN in cell.source:
            think += 1
            out[i] = _meta(unique(f"think_{think}"), grade=True, solution=True)
    return out


def assign(nb):
    """Set (or remove) ``metadata.nbgrader`` on every cell by the rule; returns ``nb``."""
    meta = roles(nb)
    for i, cell in enumerate(nb.cells):
        if i in meta:
            cell.metadata["nbgrader"] = meta[i]
        else:
            cell.metadata.pop("nbgrader", None)
    return nb


def points(nb) -> int:
    """Autograded points of ``nb`` (one per exercise)."""
    return POINTS * len(exercise_cells(nb))


# -- the layout the grader reads: exercises, handed-out cells, checker cells ------------------------------

@dataclass(frozen=True)
class Exercise:
    """One graded exercise: the notebook's file name and the checker's name."""

    notebook: str
    checker: str

    @property
    def column(self) -> str:
        """The CSV column: ``<notebook stem>:<exercise>`` (``04_matrix_interpolation:nearest_rotation``)."""
        return f"{Path(self.notebook).stem}:{self.checker.removeprefix('check_')}"


def cell_sha(text: str) -> str:
    """SHA-256 of a cell's source (how the grader knows a cell that is still as it was handed out)."""
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


@dataclass
class Layout:
    """What the grader knows of one notebook as it was handed out.

    Attributes
    ----------
    name : str
        The file name.
    exercises : list of Exercise
        In order.
    handed_out : list of str
        SHA-256 of every code cell's source as handed out: a cell still like this is the
        instructor's, not the student's.
    checker_cells : dict
        ``{sha of a cell: [checkers]}`` of the cells that are an exercise's checker cell (the
        cell after its solution); other handed-out cells calling a checker are worked examples.
    """

    name: str
    exercises: list
    handed_out: list = field(default_factory=list)
    checker_cells: dict = field(default_factory=dict)

    def to_json(self) -> dict:
        """As plain data (``make student`` writes it for ``make check``)."""
        return {"name": self.name, "exercises": [e.checker for e in self.exercises], "handed_out": self.handed_out,
                "checker_cells": self.checker_cells}

    @classmethod
    def from_json(cls, d) -> "Layout":
        """From :meth:`to_json`'s data."""
        return cls(d["name"], [Exercise(d["name"], c) for c in d["exercises"]], list(d["handed_out"]),
                   {k: list(v) for k, v in d["checker_cells"].items()})


def layout_of(nb, name: str) -> Layout:
    """The layout of a notebook, from the instructor's version (or from the student edition itself).

    Parameters
    ----------
    nb : nbformat.NotebookNode
        The instructor's notebook (solutions marked) or its student edition.
    name : str
        Its file name.

    Returns
    -------
    Layout
        The exercises in order, the handed-out cells and the checker cells.
    """
    edition = nb if nb.metadata.get("kinlab_edition") == "student" else student_notebook(nb, name)[0]
    seen, exercises, checker_cells = set(), [], {}
    for _, j, checker in exercise_cells(edition):
        if checker not in seen:
            seen.add(checker)
            exercises.append(Exercise(name, checker))
        checker_cells.setdefault(cell_sha(edition.cells[j].source), []).append(checker)
    handed = sorted({cell_sha(c.source) for c in edition.cells if c.cell_type == "code"})
    return Layout(name, exercises, handed, checker_cells)
