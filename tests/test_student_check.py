"""The student edition's own tools: ``make check`` (kinlab.tools.check) and the Makefile's Python guard.

``make check`` runs the student's notebooks the way ``make grade`` runs them and prints each
checker's verdict: the tests build an edition, fill one notebook with the instructor's
solutions, and compare ``make check``'s verdicts (run with the edition's own library) with
``make grade``'s (the instructor's), exercise by exercise.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

from kinlab.tools import grade, nbgrader_cells, student

#: The classroom tier (make test-class): the student edition's make check.
pytestmark = pytest.mark.classroom

REPO = Path(__file__).resolve().parents[1]
NAME = "04_matrix_interpolation.ipynb"


@pytest.fixture(scope="module")
def edition(tmp_path_factory):
    out = tmp_path_factory.mktemp("edition") / "student"
    student.build([REPO / "notebooks" / NAME, REPO / "notebooks" / "00_start_here.ipynb"], out, repo=REPO)
    return out


def _solved(edition):
    """The edition's notebook 04 with the instructor's solutions put in (what a student who did it hands in)."""
    source = nbformat.read(REPO / "notebooks" / NAME, as_version=4)
    nb = nbformat.read(edition / "notebooks" / NAME, as_version=4)
    for i, _, _ in nbgrader_cells.exercise_cells(source):
        nb.cells[i].source = "\n".join(line for line in source.cells[i].source.split("\n")
                                        if line.strip() not in (student.BEGIN, student.END))
    return nb


def _check(edition, *args):
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(edition / "lib")               # the edition's own kinlab, not the repository's
    proc = subprocess.run([sys.executable, "-m", "kinlab.tools.check", *args], cwd=edition, env=env,
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    return proc.stdout


def test_the_edition_describes_its_notebooks_for_make_check(edition):
    import json

    layouts = json.loads((edition / "notebooks" / ".kinlab-layouts.json").read_text(encoding="utf-8"))
    assert layouts[NAME]["exercises"] == ["check_nearest_rotation", "check_polar_time"]
    assert "check:" in (edition / "Makefile").read_text() and "make check" in (edition / "README.md").read_text()


def test_make_check_gives_the_verdicts_of_make_grade(edition, tmp_path):
    nb = _solved(edition)
    polar = next(i for i, c in enumerate(nb.cells) if c.cell_type == "code" and "def polar_time(" in c.source)
    nb.cells[polar].source = "def polar_time(delta, s):\n    return s"               # a wrong one
    nbformat.write(nb, edition / "notebooks" / NAME)
    out = _check(edition, f"notebooks/{NAME}", "--seed", "7")
    assert "✔ nearest_rotation" in out and "✘ polar_time" in out and "you returned s itself" in out
    assert "seed 7" in out and "1 of 2 exercise(s) passed" in out
    # the instructor's make grade on the same file: the same statuses
    (tmp_path / "subs" / "student").mkdir(parents=True)
    shutil.copy2(edition / "notebooks" / NAME, tmp_path / "subs" / "student" / NAME)
    report = grade.grade(tmp_path / "subs", tmp_path / "grades", source=REPO / "notebooks", notebooks=[NAME],
                         jobs=1, log=None)
    row = report["students"]["student"]
    assert [row[c]["status"] for c in report["columns"]] == ["passed", "failed"]


def test_make_check_on_the_edition_as_handed_out_says_not_implemented(edition):
    shutil.copy2(edition / "notebooks" / "00_start_here.ipynb", edition / "notebooks" / "00_copy.ipynb")
    out = _check(edition, "notebooks/00_start_here.ipynb", "notebooks/00_copy.ipynb")
    assert "… rotate_point_2d" in out and "not implemented" in out
    assert "not notebooks of this edition (skipped): 00_copy.ipynb" in out


def _python(version):
    exe = Path(os.environ.get("PYENV_ROOT", Path.home() / ".pyenv")) / "versions"
    found = sorted(exe.glob(f"{version}.*/bin/python{version}"))
    return str(found[-1]) if found else shutil.which(f"python{version}")


def test_the_editions_makefile_refuses_an_old_python_and_a_venv_of_another(edition, tmp_path):
    old = _python("3.9")
    if old is None:
        pytest.skip("no Python 3.9 on this machine")
    folder = tmp_path / "ed"
    shutil.copytree(edition, folder)
    proc = subprocess.run(["make", "-C", str(folder), "check", f"PYTHON={old}"], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode != 0 and "needs Python 3.10 or newer" in proc.stdout + proc.stderr
    assert not (folder / ".venv").exists()
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(folder / ".venv")], check=True, timeout=120)
    other = _python("3.12") or _python("3.13")
    if other is None:
        pytest.skip("no second Python to switch to")
    proc = subprocess.run(["make", "-C", str(folder), "check", f"PYTHON={other}"], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode != 0 and "remove .venv to switch" in proc.stdout + proc.stderr
