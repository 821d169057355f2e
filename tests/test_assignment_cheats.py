"""Assignment 2 (notebook 10), issue 24: verdicts an instructor can trust (more tests follow)."""

from __future__ import annotations

import os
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
