"""Student edition and slide metadata (issue: classroom features)."""

import ast
import copy
import json
import re
from pathlib import Path

import nbformat
import pytest

from kinlab.tools import slides, student

REPO = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((REPO / "notebooks").glob("[0-9][0-9]_*.ipynb"))


def test_strip_solutions_keeps_indentation_and_code_around():
    src = "def f(x):\n    y = 1\n    ### BEGIN SOLUTION\n    return x + y\n    ### END SOLUTION\n"
    out, removed = student.strip_solutions(src)
    assert out == ("def f(x):\n    y = 1\n    # YOUR CODE HERE\n"
                   '    raise NotImplementedError("Exercise: write your code here")\n')
    assert removed == ["    return x + y"]
    md, _ = student.strip_solutions("Answer:\n### BEGIN SOLUTION\n42\n### END SOLUTION", markdown=True)
    assert md == "Answer:\n*Your answer here.*"


@pytest.mark.parametrize("src", ["### BEGIN SOLUTION\nx", "x\n### END SOLUTION",
                                 "### BEGIN SOLUTION\n### BEGIN SOLUTION\n### END SOLUTION"])
def test_unbalanced_markers_are_errors(src):
    with pytest.raises(student.SolutionMarkerError):
        student.strip_solutions(src, where="nb cell 3")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_student_edition_has_no_solution_text(path):
    nb = nbformat.read(path, as_version=4)
    snb, n = student.student_notebook(nb, path.name)
    text = "\n".join(c.source for c in snb.cells)
    for line in student.solution_lines(nb):
        assert line not in text, f"solution text survives: {line!r}"
    assert student.BEGIN not in text and student.END not in text
    assert text.count("raise NotImplementedError(\"Exercise") >= n
    assert all(c.outputs == [] and c.execution_count is None for c in snb.cells if c.cell_type == "code")


def test_every_notebook_with_exercises_has_a_solution_and_a_checker():
    for path in NOTEBOOKS:
        nb = nbformat.read(path, as_version=4)
        sources = [c.source for c in nb.cells if c.cell_type == "code"]
        n = sum(s.count(student.BEGIN) for s in sources)
        checks = sum(len(re.findall(r"^\s*(?:_ = )?(?:\w+\.)?check_\w+\(", s, re.M)) for s in sources)
        if n:
            assert checks >= n, f"{path.name}: {n} solutions but {checks} checker calls"


@pytest.fixture(scope="module")
def student_edition(tmp_path_factory):
    """The whole student edition (notebooks and the stubbed library), built once."""
    out = tmp_path_factory.mktemp("student") / "edition"
    student.build(NOTEBOOKS, out, repo=REPO)
    return out


@pytest.mark.classroom   # make test-class: every student notebook run
@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_student_edition_runs_top_to_bottom(path, student_edition):
    """Every student notebook runs with the student's library (assignment functions stubbed)."""
    import os

    from nbclient import NotebookClient
    from nbformat.v4 import new_code_cell

    snb = nbformat.read(student_edition / "notebooks" / path.name, as_version=4)
    n = sum(c.source.count(student.STUB[1]) for c in snb.cells if c.cell_type == "code")
    snb.cells.append(new_code_cell("import kinlab\nprint('kinlab from', kinlab.__file__)"))
    client = NotebookClient(snb, timeout=120, kernel_name="python3",
                            resources={"metadata": {"path": str(student_edition / "notebooks")}})
    client.execute(env=dict(os.environ, PYTHONPATH=str(student_edition / "lib")))   # raises if a cell fails
    outputs = json.dumps([c.outputs for c in snb.cells if c.cell_type == "code"])
    assert outputs.count("not implemented yet") >= n
    # the print may arrive as several stream chunks ("kinlab from", " /path..."): join them
    printed = "".join(o.get("text", "") for o in snb.cells[-1].outputs)
    assert f"kinlab from {student_edition / 'lib' / 'kinlab'}" in printed, "the kernel used the instructor's kinlab"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_slide_metadata_follows_the_rule(path):
    nb = nbformat.read(path, as_version=4)
    expected = slides.assign(copy.deepcopy(nb))
    got = [c.metadata.get("slideshow", {}).get("slide_type") for c in nb.cells]
    want = [c.metadata["slideshow"]["slide_type"] for c in expected.cells]
    assert got == want, "run `make notebooks` to refresh slide metadata"
    assert nb.metadata.get("rise") == slides.RISE_SETTINGS
    assert got[0] == "slide"


def test_run_notebooks_clean_is_deterministic():
    from nbformat.v4 import new_code_cell, new_notebook, new_output

    from kinlab.tools.run_notebooks import WIDGET_MIME, clean

    nb = new_notebook()
    c = new_code_cell("print(1)")
    c.execution_count = 1
    c.outputs = [new_output("stream", name="stdout", text="a\n"), new_output("stream", name="stdout", text="b\n"),
                 new_output("display_data", data={WIDGET_MIME: {"model_id": "f00", "version_major": 2,
                                                                "version_minor": 0}, "text/plain": "VBox()"}),
                 new_output("stream", name="stderr", text="warn\n")]
    c.metadata["execution"] = {"iopub.status.busy": "2026-12-12"}
    nb.cells = [c]
    out = clean(nb).cells[0]
    assert [o.output_type for o in out.outputs] == ["stream", "display_data", "stream"]
    assert out.outputs[0].text == "a\nb\n"
    assert out.outputs[1].data[WIDGET_MIME]["model_id"] == "kinlab-cell000-output1"
    assert "execution" not in out.metadata


def test_run_notebooks_clean_names_animations_deterministically():
    from nbformat.v4 import new_code_cell, new_notebook, new_output

    from kinlab.tools.run_notebooks import clean

    uid = "0123456789abcdef0123456789abcdef"
    html = f'<img id="_anim_img{uid}"><script>var anim{uid} = 1;</script>'
    nb = new_notebook()
    c = new_code_cell("anim")
    c.execution_count = 1
    c.outputs = [new_output("display_data", data={"text/html": html, "text/plain": "<HTML>"})]
    nb.cells = [c]
    out = clean(nb).cells[0].outputs[0].data["text/html"]
    assert uid not in out and out.count("kinlab000o0") == 2


TIME_LINE = re.compile(r"^\*\*Time:\*\* about .+ in lecture.*, .+ (for self-study|for the assignment).*\.$", re.M)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_first_cell_says_how_long_it_takes(path):
    nb = nbformat.read(path, as_version=4)
    assert TIME_LINE.search(nb.cells[0].source), "the first cell needs a line '**Time:** about N min in lecture, ...'"


def _kinlab_imports(path):
    """``{(module, name it is bound to)}`` for every ``from kinlab import ...`` / ``import kinlab.x as y``."""
    found = set()
    for cell in nbformat.read(path, as_version=4).cells:
        if cell.cell_type != "code":
            continue
        code = "\n".join(line for line in cell.source.splitlines() if not line.lstrip().startswith(("%", "!")))
        for node in ast.walk(ast.parse(code)):
            if isinstance(node, ast.ImportFrom) and node.module == "kinlab":
                found |= {(f"kinlab.{a.name}", a.asname or a.name) for a in node.names}
            elif isinstance(node, ast.Import):
                found |= {(a.name, a.asname or a.name) for a in node.names if a.name.startswith("kinlab.")}
    return found


def test_notebooks_import_kinlab_one_way():
    """Each kinlab module has one name in every notebook (``rotations as R`` everywhere, never ``rot``)."""
    names = {}
    for path in NOTEBOOKS:
        for module, name in _kinlab_imports(path):
            names.setdefault(module, {}).setdefault(name, []).append(path.name)
    assert names, "no notebook imports kinlab"
    mixed = {m: n for m, n in names.items() if len(n) > 1}
    assert not mixed, f"a kinlab module under several names: {mixed}"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_code_cells_are_short(path):
    nb = nbformat.read(path, as_version=4)
    long = [i for i, c in enumerate(nb.cells) if c.cell_type == "code" and len(c.source.strip().splitlines()) > 15]
    assert not long, f"code cells over 15 lines at {long}: move the boilerplate into kinlab"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_think_questions_have_an_instructors_answer_the_students_do_not_get(path):
    nb = nbformat.read(path, as_version=4)
    questions = [c for c in nb.cells if c.cell_type == "markdown" and re.search(r"\*\*(Exercise \d+ · )?Think[.:]?\*\*",
                                                                                  c.source)]
    for c in questions:
        assert student.MD_BEGIN in c.source and student.MD_END in c.source, c.source[:80]
    snb, _ = student.student_notebook(nb, path.name)
    text = "\n".join(c.source for c in snb.cells)
    assert text.count(student.MD_STUB) >= len(questions) and student.MD_BEGIN not in text


@pytest.mark.parametrize("name", ["05_euler_angles.ipynb", "07_quaternions.ipynb"])
def test_long_notebooks_have_a_core_and_a_going_further_part(name):
    nb = nbformat.read(REPO / "notebooks" / name, as_version=4)
    assert any(c.cell_type == "markdown" and re.search(r"^## Going further", c.source, re.M) for c in nb.cells)
