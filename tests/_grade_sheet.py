"""The problem sheet of the grading tests: five real exercises (notebooks 00, 02, 04) in one notebook.

Built from the instructor's notebooks (the grader's source) and from their student edition
(what students fill in), cell for cell, behind one short set-up cell.
"""

from __future__ import annotations

import textwrap
from pathlib import Path

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

from kinlab.tools import nbgrader_cells, student

REPO = Path(__file__).resolve().parents[1]
SHEET = "90_problem_sheet.ipynb"
PARTS = ("00_start_here.ipynb", "02_transformations.ipynb", "04_matrix_interpolation.ipynb")
EXERCISES = ("rotate_point_2d", "rotation_about_pivot", "rigid_inverse", "nearest_rotation", "polar_time")
COLUMNS = [f"90_problem_sheet:{e}" for e in EXERCISES]
SETUP = ("%matplotlib inline\nimport numpy as np\n\nimport kinlab.notebook as nb\n"
         "from kinlab import transforms as tf\n\nnb.setup()")
#: A worked example handed out as it is (as notebooks 00 and 07 have): it calls a graded checker on a
#: wrong function on purpose. It is not the exercise's check: deleting the real checker cell is "missing".
WORKED_EXAMPLE = ("# A worked example: a wrong function, checked, to show what a failure looks like.\n"
                  "from kinlab.exercises.start import check_rotate_point_2d\n\n"
                  "check_rotate_point_2d(lambda point, angle: point)")


#: The assignment sheet: the seven exercises of notebook 10 behind that notebook's own set-up cell.
YAW_SHEET = "91_yaw_sheet.ipynb"
YAW_PARTS = ("10_yaw_wash.ipynb",)
YAW_EXERCISES = ("heading_of", "yaw_roll_pitch", "wash_clip", "reanimate_root", "root_channels", "write_reanimated",
                 "splice_clips")
YAW_COLUMNS = [f"91_yaw_sheet:{e}" for e in YAW_EXERCISES]


def build_sheet(edition: bool, parts=PARTS):
    """The problem sheet: the instructor's version, or (``edition``) the student edition's.

    ``parts=YAW_PARTS`` gives the assignment sheet instead (notebook 10's set-up cell, no worked example).
    """
    if parts == YAW_PARTS:
        ten = nbformat.read(REPO / "notebooks" / YAW_PARTS[0], as_version=4)
        cells = [new_markdown_cell("# 91 · Assignment sheet\n\nThe seven exercises of notebook 10."),
                 new_code_cell(ten.cells[nbgrader_cells.setup_cell(ten)].source)]
    else:
        cells = [new_markdown_cell("# 90 · Problem sheet\n\nFive exercises from notebooks 00, 02 and 04."),
                 new_code_cell(SETUP), new_code_cell(WORKED_EXAMPLE)]
    for name in parts:
        source = nbformat.read(REPO / "notebooks" / name, as_version=4)
        nb = student.student_notebook(source, name)[0] if edition else source
        for i, j, _ in nbgrader_cells.exercise_cells(source):
            if source.cells[i - 1].cell_type == "markdown":
                cells.append(new_markdown_cell(nb.cells[i - 1].source))
            cells += [new_code_cell(nb.cells[i].source), new_code_cell(nb.cells[j].source)]
    out = new_notebook(cells=cells)
    out.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    return out


def solutions(parts=PARTS):
    """``{exercise: body}``: the instructor's solution lines of each exercise, dedented."""
    out = {}
    for name in parts:
        source = nbformat.read(REPO / "notebooks" / name, as_version=4)
        for i, _, checker in nbgrader_cells.exercise_cells(source):
            _, removed = student.strip_solutions(source.cells[i].source)
            out[checker.removeprefix("check_")] = textwrap.dedent("\n".join(removed))
    return out


def cell_of(nb, exercise, checker=False):
    """Index of the exercise's function cell (``def exercise(``) or of its checker cell (the code cell after it)."""
    for i, c in enumerate(nb.cells):
        if c.cell_type == "code" and f"def {exercise}(" in c.source:
            if not checker:
                return i
            for j in range(i + 1, len(nb.cells)):
                if nb.cells[j].cell_type == "code" and f"check_{exercise}(" in nb.cells[j].source:
                    return j
    if checker:                         # the function was renamed: the first checker call that is not the example
        for i, c in enumerate(nb.cells):
            if c.cell_type == "code" and f"check_{exercise}(" in c.source and c.source != WORKED_EXAMPLE:
                return i
    raise KeyError(exercise)


def fill(nb, exercise, body):
    """Replace the stub of ``exercise`` by ``body`` (the lines inside the function)."""
    c = nb.cells[cell_of(nb, exercise)]
    lines, out = c.source.split("\n"), []
    for line in lines:
        if line.strip() == student.STUB[0]:
            continue
        if line.strip() == student.STUB[1]:
            indent = line[: len(line) - len(line.lstrip())]
            out += [indent + b if b.strip() else "" for b in body.strip("\n").split("\n")]
        else:
            out.append(line)
    c.source = "\n".join(out)
