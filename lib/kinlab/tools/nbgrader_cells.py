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

import re

from .student import BEGIN, MD_BEGIN, STUB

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
