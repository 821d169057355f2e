"""Build the student edition of the notebooks (``make student``).

Every exercise solution in a code cell sits between the lines ``### BEGIN SOLUTION`` and
``### END SOLUTION``. The student edition replaces those lines, markers included, by a
stub at the same indentation::

    # YOUR CODE HERE
    raise NotImplementedError("Exercise: write your code here")

so the checker in the next cell answers "not implemented yet". In markdown cells the
marked text becomes *Your answer here.* All outputs and execution counts are cleared:
students run the notebooks themselves. Checkers, prose and everything else stay.

Usage::

    python -m kinlab.tools.student notebooks/*.ipynb --out build/student
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

BEGIN = "### BEGIN SOLUTION"
END = "### END SOLUTION"
STUB = ['# YOUR CODE HERE', 'raise NotImplementedError("Exercise: write your code here")']
MD_STUB = "*Your answer here.*"


class SolutionMarkerError(ValueError):
    """Unbalanced or nested solution markers."""


def strip_solutions(source: str, markdown: bool = False, where: str = "") -> tuple[str, list[str]]:
    """Replace every marked solution in ``source``; return the new source and the removed lines."""
    out, removed = [], []
    inside = None
    for line in source.split("\n"):
        stripped = line.strip()
        if stripped == BEGIN:
            if inside is not None:
                raise SolutionMarkerError(f"{where}: nested {BEGIN}")
            inside = line[: len(line) - len(line.lstrip())]
            if markdown:
                out.append(inside + MD_STUB)
            else:
                out.extend(inside + s for s in STUB)
            continue
        if stripped == END:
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
    """A copy of notebook ``nb`` (nbformat node) with solutions stubbed and outputs cleared."""
    import copy

    nb = copy.deepcopy(nb)
    n_solutions = 0
    for i, cell in enumerate(nb.cells):
        src = cell.source
        if BEGIN in src or END in src:
            cell.source, removed = strip_solutions(src, markdown=cell.cell_type == "markdown",
                                                   where=f"{name} cell {i}")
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
        if BEGIN in cell.source:
            _, removed = strip_solutions(cell.source, markdown=cell.cell_type == "markdown", where=f"cell {i}")
            lines += [ln.strip() for ln in removed if len(ln.strip()) > 3 and not ln.strip().startswith("#")]
    return lines


def build(paths, out_dir):
    import nbformat

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    report = {}
    for p in paths:
        p = Path(p)
        nb = nbformat.read(p, as_version=4)
        snb, n = student_notebook(nb, p.name)
        nbformat.write(snb, out_dir / p.name)
        report[p.name] = n
    return report


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("notebooks", nargs="+")
    ap.add_argument("--out", default="build/student")
    args = ap.parse_args(argv)
    report = build(args.notebooks, args.out)
    for name, n in report.items():
        print(f"{name}: {n} solution(s) replaced by stubs")
    print(f"student edition written to {args.out}/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
