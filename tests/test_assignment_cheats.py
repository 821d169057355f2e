"""Assignment 2 (notebook 10), issue 24: verdicts an instructor can trust (more tests follow)."""

from __future__ import annotations

import ast
import os
import re
import subprocess
import sys
import textwrap
from pathlib import Path

import nbformat
import pytest

from kinlab.tools import student

REPO = Path(__file__).resolve().parents[1]
NB10 = REPO / "notebooks" / "10_yaw_wash.ipynb"
NOTEBOOKS = sorted((REPO / "notebooks").glob("[0-9][0-9]_*.ipynb"))


@pytest.fixture(scope="module")
def edition(tmp_path_factory):
    out = tmp_path_factory.mktemp("edition")
    report = student.student_library(REPO / "lib" / "kinlab", out / "lib" / "kinlab")
    nb = nbformat.read(NB10, as_version=4)
    (out / "notebooks").mkdir()
    nbformat.write(student.student_notebook(nb, NB10.name)[0], out / "notebooks" / NB10.name)
    return out, report


def _provided(source):
    """The names of ``__all__`` in a module's source that are not ``raise NotImplementedError`` stubs."""
    tree = ast.parse(source)
    names = next(ast.literal_eval(n.value) for n in tree.body if isinstance(n, ast.Assign)
                 and getattr(n.targets[0], "id", "") == "__all__")
    defs = {n.name: n for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}

    def stub(node):
        body = [b for b in node.body if not (isinstance(b, ast.Expr) and isinstance(b.value, ast.Constant))]
        return isinstance(node, ast.FunctionDef) and len(body) == 1 and isinstance(body[0], ast.Raise)

    return {n for n in names if not (n in defs and stub(defs[n]))}


def test_the_student_editions_kinlab_heading_holds_what_notebook_10_says(edition):
    out, _ = edition
    shipped = (out / "lib" / "kinlab" / "heading.py").read_text(encoding="utf-8")
    cell0 = nbformat.read(out / "notebooks" / NB10.name, as_version=4).cells[0].source
    said = set(re.findall(r"`H\.(\w+)`", cell0))
    assert _provided(shipped) == said
    assert "empty" not in cell0
    for line in shipped.splitlines():               # nothing of the answers in what stays
        assert "np.cumsum(self.delta_yaw)" not in line and "rotate_xz(-yaw[:-1]" not in line


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_the_student_edition_shows_no_instructors_answer(path):
    nb, _ = student.student_notebook(nbformat.read(path, as_version=4), path.name)
    for i, c in enumerate(nb.cells):
        if c.cell_type == "markdown":
            assert "Instructor's answer" not in c.source, f"{path.name} cell {i}"


def test_each_process_gets_its_own_scratch_folder_removed_at_exit():
    code = textwrap.dedent("""
        from kinlab import notebook as nb
        a = nb.scratch_dir()
        assert a.is_dir() and nb.scratch_dir() == a and a.name.startswith("kinlab-")
        (a / "x.amc").write_text("x")
        print(a)
    """)
    env = dict(os.environ, PYTHONPATH=str(REPO / "lib"))
    folders = []
    for _ in range(2):
        res = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
        assert res.returncode == 0, res.stderr
        folders.append(Path(res.stdout.strip()))
    assert folders[0] != folders[1]
    assert not folders[0].exists() and not folders[1].exists()           # removed when the kernel ended
    nb10 = nbformat.read(NB10, as_version=4)
    code_cells = "\n".join(c.source for c in nb10.cells if c.cell_type == "code")
    assert "gettempdir" not in code_cells and "nb.scratch_dir()" in code_cells
