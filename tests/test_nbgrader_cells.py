"""The nbgrader cell metadata rule (kinlab.tools.nbgrader_cells), on notebooks in memory."""

import copy
from pathlib import Path

import nbformat
import pytest
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

from kinlab.tools import grade, nbgrader_cells, student

REPO = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((REPO / "notebooks").glob("[0-9][0-9]_*.ipynb"))
KEYS = {"grade", "grade_id", "locked", "schema_version", "solution", "task"}


def toy():
    return new_notebook(cells=[
        new_markdown_cell("# Title"),
        new_code_cell("import kinlab.notebook as nb\nnb.setup()"),
        new_code_cell("def f(x):\n    return x\n\ncheck_f(f)"),              # a worked example: not graded
        new_markdown_cell("**Exercise 1.**"),
        new_code_cell("def g(x):\n    ### BEGIN SOLUTION\n    return 2 * x\n    ### END SOLUTION"),
        new_code_cell("from kinlab.exercises import topic as ex\n\nex.check_g(g)"),
        new_markdown_cell("Think: why?\n\n<!-- BEGIN SOLUTION -->\n*Instructor's answer:* because.\n"
                          "<!-- END SOLUTION -->"),
        new_code_cell("def h(x):\n    ### BEGIN SOLUTION\n    return x\n    ### END SOLUTION"),
        new_markdown_cell("a solution without a checker cell after it is not graded"),
        new_code_cell("print(h(1))"),
    ])


def test_roles_of_a_toy_notebook():
    nb = nbgrader_cells.assign(toy())
    meta = {i: c.metadata.get("nbgrader") for i, c in enumerate(nb.cells)}
    assert meta[1] == {"grade": False, "grade_id": "setup", "locked": True, "schema_version": 3,
                       "solution": False, "task": False}
    assert meta[4]["solution"] and not meta[4]["grade"] and not meta[4]["locked"]
    assert meta[4]["grade_id"] == "answer_g"
    assert meta[5] == {"grade": True, "grade_id": "check_g", "locked": True, "points": 1, "schema_version": 3,
                       "solution": False, "task": False}
    assert meta[6]["grade"] and meta[6]["solution"] and meta[6]["points"] == 1 and meta[6]["grade_id"] == "think_1"
    assert all(meta[i] is None for i in (0, 2, 3, 7, 8, 9))
    assert nbgrader_cells.exercise_cells(nb) == [(4, 5, "check_g")]
    assert nbgrader_cells.points(nb) == 1


def test_the_rule_is_idempotent_and_removes_stale_metadata():
    nb = toy()
    nb.cells[0].metadata["nbgrader"] = {"grade": True, "grade_id": "stale", "points": 5}
    once = nbgrader_cells.assign(copy.deepcopy(nb))
    twice = nbgrader_cells.assign(copy.deepcopy(once))
    assert once == twice
    assert "nbgrader" not in once.cells[0].metadata


def test_grade_ids_are_unique():
    nb = toy()
    nb.cells += [new_code_cell("def g2(x):\n    ### BEGIN SOLUTION\n    return x\n    ### END SOLUTION"),
                 new_code_cell("ex.check_g(g2)")]
    ids = [c.metadata["nbgrader"]["grade_id"] for c in nbgrader_cells.assign(nb).cells if "nbgrader" in c.metadata]
    assert len(ids) == len(set(ids)) and "check_g_2" in ids


def test_checker_calls():
    assert nbgrader_cells.checker_calls("check_a(f)\n_ = mod.check_b(f, g)\n# check_c(f)\nprint(check_d(f))\n"
                                        "def check_e(f):\n    pass") == ["check_a", "check_b"]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_rule_on_every_notebook(path):
    """Every exercise of every notebook: an answer cell, then a locked test cell worth one point, and
    the set-up cell locked; the student edition keeps the metadata (nbgrader validates with it)."""
    nb = nbgrader_cells.assign(nbformat.read(path, as_version=4))
    n_solutions = sum(c.source.count(student.BEGIN) for c in nb.cells if c.cell_type == "code")
    exercises = nbgrader_cells.exercise_cells(nb)
    assert len(exercises) == n_solutions, "every solution cell is followed by its checker cell"
    for i, j, checker in exercises:
        assert nb.cells[i].metadata["nbgrader"]["solution"] is True
        assert nb.cells[j].metadata["nbgrader"]["grade_id"] == checker
        assert nb.cells[j].metadata["nbgrader"]["points"] == 1
    assert nb.cells[1].metadata["nbgrader"]["grade_id"] == "setup"
    for c in nb.cells:
        m = c.metadata.get("nbgrader")
        if m:
            assert KEYS <= set(m)
            if m["grade"]:
                assert "points" in m
            if c.cell_type == "markdown":
                assert m["grade"] == m["solution"], "nbgrader: a markdown answer is graded and a solution"
    snb, _ = student.student_notebook(nb, path.name)
    assert [c.metadata.get("nbgrader") for c in snb.cells] == [c.metadata.get("nbgrader") for c in nb.cells]
    assert [e.checker for e in grade.notebook_exercises_of(nb, path.name)] == [x[2] for x in exercises]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_committed_notebooks_follow_the_rule(path):
    """Like the slide rule: `make notebooks` writes the metadata, and the committed notebooks carry it."""
    nb = nbformat.read(path, as_version=4)
    want = nbgrader_cells.assign(copy.deepcopy(nb))
    assert [c.metadata.get("nbgrader") for c in nb.cells] == [c.metadata.get("nbgrader") for c in want.cells], \
        "run `make notebooks` to refresh the nbgrader metadata"
