"""Build the student edition (``make student``): notebooks and library without the answers.

The edition is a folder a class can be handed (``build/student/``)::

    README.md  Makefile  pyproject.toml  environment.yml
    notebooks/   every notebook, solutions stubbed, outputs cleared
    lib/kinlab/  the library, with the assignment functions stubbed

*Notebooks.* Every exercise solution in a code cell sits between the lines
``### BEGIN SOLUTION`` and ``### END SOLUTION``. The student edition replaces those lines,
markers included, by a stub at the same indentation::

    # YOUR CODE HERE
    raise NotImplementedError("Exercise: write your code here")

so the checker in the next cell answers "not implemented yet". In markdown cells the
instructor's answers to "Think" questions sit between ``<!-- BEGIN SOLUTION -->`` and
``<!-- END SOLUTION -->`` (invisible when rendered) and become *Your answer here.*
All outputs and execution counts are cleared: students run the notebooks themselves.
Checkers, prose and everything else stay.

*Library.* The functions that a student writes in an exercise (the yaw wash of
assignment 2) are marked in the source with ``@assignment(notebook, exercise, what)``
(:mod:`kinlab._assignment`). Their bodies, after the docstring, are replaced by::

    raise NotImplementedError("kinlab.heading.wash is yours to write: notebook 10, Exercise 3 (...)")

so nothing in the student's copy computes the assignment.

Usage::

    python -m kinlab.tools.student notebooks/*.ipynb --out build/student
"""

from __future__ import annotations

import argparse
import ast
import json
import shutil
import sys
from pathlib import Path

import nbformat

from .nbgrader_cells import layout_of
from .solutions import (  # noqa: F401 - the edition's markers and stubs, used here and by the tests
    BEGIN,
    END,
    MD_BEGIN,
    MD_END,
    MD_STUB,
    STUB,
    SolutionMarkerError,
    solution_lines,
    strip_solutions,
    student_notebook,
)

#: Files of the repository copied into the edition as they are.
COPIED = ("pyproject.toml", "environment.yml")


# -- the library ------------------------------------------------------------------------------

def _assignment_mark(node):
    """``(notebook, exercise, what)`` of an ``@assignment(...)`` decorator on ``node``, ``"instructor"`` for
    ``@instructor_only``, else None."""
    for dec in node.decorator_list:
        f = dec.func if isinstance(dec, ast.Call) else dec
        name = f.id if isinstance(f, ast.Name) else f.attr if isinstance(f, ast.Attribute) else None
        if name == "assignment" and isinstance(dec, ast.Call):
            return tuple(ast.literal_eval(a) for a in dec.args)
        if name == "instructor_only":
            return "instructor"
    return None


def stub_assignments(source: str, module: str) -> tuple[str, list[str], list[str]]:
    """Replace the body of every ``@assignment`` function of a module by a stub.

    Parameters
    ----------
    source : str
        The module's source.
    module : str
        Its dotted name (``"kinlab.heading"``), for the messages.

    Returns
    -------
    source : str
        The stubbed source (docstrings and signatures kept).
    removed : list of str
        The lines taken out.
    names : list of str
        The qualified names of the stubbed functions.
    """
    tree = ast.parse(source)
    lines = source.split("\n")
    edits, names = [], []
    for node in ast.walk(tree):
        if not isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            continue
        mark = _assignment_mark(node)
        if mark is None:
            continue
        body = node.body
        doc = isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) \
            and isinstance(body[0].value.value, str)
        first = body[1] if doc and len(body) > 1 else body[0]
        indent = lines[first.lineno - 1][: len(lines[first.lineno - 1]) - len(lines[first.lineno - 1].lstrip())]
        if doc:
            start = body[0].end_lineno            # everything after the docstring, comments included
        else:
            start = first.lineno - 1
            while start - 1 >= node.lineno and lines[start - 1].strip().startswith("#"):
                start -= 1
        end = node.end_lineno
        qual = f"{module}.{node.name}"
        if mark == "instructor":
            msg = f"{qual} is in the instructor's edition only"
        else:
            notebook, exercise, what = mark
            msg = f"{qual} is yours to write: notebook {notebook:02d}, Exercise {exercise} ({what})"
        edits.append((start, end, [f"{indent}raise NotImplementedError({msg!r})"]))
        names.append(qual)
    removed = []
    for start, end, new in sorted(edits, reverse=True):
        removed = lines[start:end] + removed
        lines[start:end] = new
    return "\n".join(lines), removed, sorted(names)


def student_library(src_dir, out_dir):
    """Copy the ``kinlab`` package from ``src_dir`` to ``out_dir`` with assignments stubbed.

    Returns
    -------
    dict
        ``{qualified name: removed lines}`` of every stubbed function's module.
    """
    src_dir, out_dir = Path(src_dir), Path(out_dir)
    if out_dir.exists():
        shutil.rmtree(out_dir)
    shutil.copytree(src_dir, out_dir, ignore=shutil.ignore_patterns("__pycache__", "*.pyc", "*.egg-info"))
    report = {}
    for path in sorted(out_dir.rglob("*.py")):
        text = path.read_text(encoding="utf-8")
        if "@assignment(" not in text and "@instructor_only" not in text:
            continue
        module = ".".join(("kinlab",) + path.relative_to(out_dir).with_suffix("").parts).removesuffix(".__init__")
        new, removed, names = stub_assignments(text, module)
        if names:
            path.write_text(new, encoding="utf-8")
            report[module] = (names, removed)
    return report


STUDENT_README = """\
# kinlab: Kinematics and Orientations, student edition

An interactive Jupyter workbook for the unit *Kinematics and Orientations*, and the `kinlab`
library behind it. Set up and open it with one command (Python 3.10 or newer and `make`):

    make lab

or, without `make`:

    python -m venv .venv && .venv/bin/python -m pip install -e .
    .venv/bin/jupyter lab notebooks/00_start_here.ipynb

Work through `notebooks/` in order. Every exercise has a cell for your code (it starts as
`raise NotImplementedError`) and a checker cell below it that says what is still wrong. In
notebook 10 (assignment 2) you write the yaw wash yourself: the functions of `kinlab.heading`
that the exercises ask for are stubs in this edition.

Before you hand in, or without a browser, `make check` runs your notebooks headless the way
your instructor's `make grade` does and prints every checker's verdict (`make check
NOTEBOOKS=notebooks/04_matrix_interpolation.ipynb` for one). Your functions are checked outside
your notebook, with the library functions an exercise asks you to write yourself switched off,
and on extra cases you have not seen: what passes there passes when graded.

The data used in this project was obtained from mocap.cs.cmu.edu.
The database was created with funding from NSF EIA-0196217.
"""

STUDENT_MAKEFILE = """\
# kinlab, student edition: every target creates .venv when missing.
#   make lab     open JupyterLab on the first notebook
#   make check   run your notebooks headless and print every checker's verdict, as make grade does
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.kinlab-installed
LAB_FLAGS := $(if $(filter 0,$(shell id -u 2>/dev/null)),--allow-root,)
NOTEBOOKS ?= $(sort $(wildcard notebooks/[0-9][0-9]_*.ipynb))

.PHONY: lab check

# `make lab PYTHON=python3.X` with a .venv of another Python would use the old one: say so instead.
ifeq ($(origin PYTHON),command line)
ifneq ($(wildcard $(BIN)/python),)
PY_WANT := $(shell $(PYTHON) -c 'import sys; print("%d.%d" % sys.version_info[:2])' 2>/dev/null)
PY_HAVE := $(shell $(BIN)/python -c 'import sys; print("%d.%d" % sys.version_info[:2])' 2>/dev/null)
ifeq ($(PY_WANT),)
$(error PYTHON=$(PYTHON) does not run)
endif
ifneq ($(PY_WANT),$(PY_HAVE))
$(error $(VENV) runs Python $(PY_HAVE) but PYTHON=$(PYTHON) is Python $(PY_WANT): remove $(VENV) to switch)
endif
endif
endif

lab: $(STAMP)
\t$(BIN)/jupyter lab $(LAB_FLAGS) notebooks/00_start_here.ipynb

check: $(STAMP)
\t$(BIN)/python -m kinlab.tools.check $(NOTEBOOKS) $(if $(SEED),--seed $(SEED),)

# Python >= 3.10 (pyproject.toml's requires-python), checked before a venv is made with it.
$(STAMP): pyproject.toml
\t@test -x $(BIN)/python || { \\
\t  $(PYTHON) -c 'import sys; sys.exit(sys.version_info < (3, 10))' 2>/dev/null || { \\
\t    echo "kinlab needs Python 3.10 or newer; PYTHON=$(PYTHON) is: $$($(PYTHON) --version 2>&1)"; exit 1; }; \\
\t  $(PYTHON) -m venv $(VENV); }
\t$(BIN)/python -m pip install --quiet --upgrade pip
\t$(BIN)/python -m pip install --quiet -e .
\t@touch $(STAMP)
"""


def build(paths, out_dir, repo=None):
    """Write the student edition of the notebooks ``paths`` (and the library) to ``out_dir``.

    Parameters
    ----------
    paths : sequence of path
        The instructor's notebooks.
    out_dir : path
        The edition's folder (replaced when it exists).
    repo : path, optional
        The repository holding ``lib/kinlab`` and the files of :data:`COPIED` (default:
        the one this module is installed from).

    Returns
    -------
    dict
        ``{notebook name: number of solutions stubbed}`` and ``"library"``:
        ``{module: stubbed function names}``.
    """
    out_dir = Path(out_dir)
    if repo is None:
        here = Path(__file__).resolve().parents[3]
        repo = Path.cwd() if (Path.cwd() / "lib" / "kinlab").is_dir() else here
    repo = Path(repo)
    if not (repo / "lib" / "kinlab").is_dir():
        raise FileNotFoundError(f"no lib/kinlab in {repo}: run this from the kinlab repository")
    if out_dir.exists():
        shutil.rmtree(out_dir)
    (out_dir / "notebooks").mkdir(parents=True)
    report = {}
    for p in paths:
        p = Path(p)
        nb = nbformat.read(p, as_version=4)
        snb, n = student_notebook(nb, p.name)
        nbformat.write(snb, out_dir / "notebooks" / p.name)
        report[p.name] = n
    layouts = {}
    for p in paths:
        layouts[Path(p).name] = layout_of(nbformat.read(p, as_version=4), Path(p).name).to_json()
    (out_dir / "notebooks" / ".kinlab-layouts.json").write_text(json.dumps(layouts, indent=1), encoding="utf-8")
    lib = student_library(repo / "lib" / "kinlab", out_dir / "lib" / "kinlab")
    report["library"] = {m: names for m, (names, _) in lib.items()}
    for name in COPIED:
        if (repo / name).exists():
            shutil.copy2(repo / name, out_dir / name)
    (out_dir / "README.md").write_text(STUDENT_README, encoding="utf-8")
    (out_dir / "Makefile").write_text(STUDENT_MAKEFILE, encoding="utf-8")
    return report


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("notebooks", nargs="+")
    ap.add_argument("--out", default="build/student")
    args = ap.parse_args(argv)
    report = build(args.notebooks, args.out)
    lib = report.pop("library")
    for name, n in report.items():
        print(f"notebooks/{name}: {n} solution(s) replaced by stubs")
    for module, names in lib.items():
        print(f"lib/{module.replace('.', '/')}.py: {len(names)} assignment function(s) stubbed: "
              + ", ".join(n.rsplit(".", 1)[1] for n in names))
    print(f"student edition written to {args.out}/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
