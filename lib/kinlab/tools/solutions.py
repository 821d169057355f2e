"""Solutions in the instructor's notebooks: their markers, and the student edition's stubs in their place.

Every exercise solution in a code cell sits between the lines ``### BEGIN SOLUTION`` and
``### END SOLUTION``; the student edition replaces those lines, markers included, by a stub
at the same indentation (:data:`STUB`). In markdown cells the instructor's answers to "Think"
questions sit between ``<!-- BEGIN SOLUTION -->`` and ``<!-- END SOLUTION -->`` and become
*Your answer here.* (:data:`MD_STUB`). :mod:`kinlab.tools.student` builds the edition with
these; :mod:`kinlab.tools.nbgrader_cells` finds the exercises by them.
"""

from __future__ import annotations

import copy

BEGIN = "### BEGIN SOLUTION"
END = "### END SOLUTION"
#: In markdown cells (answers to "Think" questions) the markers are HTML comments, which
#: do not show in the rendered instructor notebook.
MD_BEGIN = "<!-- BEGIN SOLUTION -->"
MD_END = "<!-- END SOLUTION -->"
STUB = ['# YOUR CODE HERE', 'raise NotImplementedError("Exercise: write your code here")']
MD_STUB = "*Your answer here.*"


class SolutionMarkerError(ValueError):
    """Unbalanced or nested solution markers."""


def strip_solutions(source: str, markdown: bool = False, where: str = "") -> tuple[str, list[str]]:
    """Replace every marked solution in ``source``; return the new source and the removed lines."""
    out, removed = [], []
    inside = None
    begins, ends = ((BEGIN, MD_BEGIN), (END, MD_END)) if markdown else ((BEGIN,), (END,))
    for line in source.split("\n"):
        stripped = line.strip()
        if stripped in begins:
            if inside is not None:
                raise SolutionMarkerError(f"{where}: nested {BEGIN}")
            inside = line[: len(line) - len(line.lstrip())]
            if markdown:
                out.append(inside + MD_STUB)
            else:
                out.extend(inside + s for s in STUB)
            continue
        if stripped in ends:
            if inside is None:
                raise SolutionMarkerError(f"{where}: {END} without {BEGIN}")
            inside = None
            continue
        if inside is not None:
            removed.append(line)
        else:
            out.append(line)
    if inside is not None:
        raise SolutionMarkerError(f"{where}: {BEGIN} without {END}")
    return "\n".join(out), removed


def student_notebook(nb, name=""):
    """A copy of notebook ``nb`` (nbformat node) with solutions stubbed and outputs cleared.

    Returns the copy and the number of code solutions stubbed (each checker then says
    "not implemented yet"); markdown answers are stubbed too but not counted.
    """
    nb = copy.deepcopy(nb)
    n_solutions = 0
    for i, cell in enumerate(nb.cells):
        src = cell.source
        if any(m in src for m in (BEGIN, END, MD_BEGIN, MD_END)):
            cell.source, removed = strip_solutions(src, markdown=cell.cell_type == "markdown",
                                                   where=f"{name} cell {i}")
            if cell.cell_type == "code":
                n_solutions += src.count(BEGIN)
        if cell.cell_type == "code":
            cell.outputs = []
            cell.execution_count = None
    nb.metadata["kinlab_edition"] = "student"
    return nb, n_solutions


def solution_lines(nb):
    """The non-trivial lines of every marked solution in ``nb`` (for tests)."""
    lines = []
    for i, cell in enumerate(nb.cells):
        if BEGIN in cell.source or MD_BEGIN in cell.source:
            _, removed = strip_solutions(cell.source, markdown=cell.cell_type == "markdown", where=f"cell {i}")
            lines += [ln.strip() for ln in removed if len(ln.strip()) > 3 and not ln.strip().startswith("#")]
    return lines
