"""An nbgrader course folder for kinlab notebooks (instructors; nbgrader is not a student's tool).

``make nbgrader-course ASSIGNMENT=ps1 NOTEBOOKS_OF=notebooks/04_matrix_interpolation.ipynb`` (or
``python -m kinlab.tools.nbgrader_course build/course --assignment ps1 notebooks/04_*.ipynb``)
writes::

    build/course/nbgrader_config.py          course id, SQLite gradebook, the stubs of `make student`
    build/course/source/ps1/04_....ipynb     the notebooks, with the nbgrader cell metadata rule applied

Then, in ``build/course`` with nbgrader installed (``make grade-env`` puts it in ``.venv-grade``)::

    nbgrader generate_assignment ps1     # release/ps1: the same notebooks as `make student`
    nbgrader autograde ps1               # submitted/<student>/ps1 -> the gradebook, the same grades as make grade

The configuration makes nbgrader's student version the one of :mod:`kinlab.tools.student`:
its code stub (``# YOUR CODE HERE`` and ``raise NotImplementedError("Exercise: ...")``) and its
markdown stub (*Your answer here.*). nbgrader sets ``NBGRADER_EXECUTION`` while it runs a
notebook, which makes the checkers raise on failure (:class:`kinlab.exercises._core.CheckFailed`),
so a test cell that does not pass scores 0. nbgrader hands out notebooks only: the library the
students' kernels import should be the student edition's (``build/student/lib``, see the README,
"For instructors").
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from . import nbgrader_cells, student

#: Seconds nbgrader gives one cell (notebook 10 checks real capture for a while).
EXECUTE_TIMEOUT = 300


def config_text(root, course_id="kinlab", db_url=None) -> str:
    """The ``nbgrader_config.py`` of a course folder ``root`` (gradebook: ``root/gradebook.db``)."""
    root = Path(root).resolve()
    db_url = db_url or f"sqlite:///{root / 'gradebook.db'}"
    return "\n".join([
        "# nbgrader configuration for kinlab (written by kinlab.tools.nbgrader_course)",
        "c = get_config()",
        f"c.CourseDirectory.root = {str(root)!r}",
        f"c.CourseDirectory.course_id = {course_id!r}",
        f"c.CourseDirectory.db_url = {db_url!r}",
        "# the student version is the one of `make student` (kinlab.tools.student)",
        f"c.ClearSolutions.code_stub = {{'python': {chr(10).join(student.STUB)!r}}}",
        f"c.ClearSolutions.text_stub = {student.MD_STUB!r}",
        "c.ClearSolutions.begin_solution_delimeter = 'BEGIN SOLUTION'",
        "c.ClearSolutions.end_solution_delimeter = 'END SOLUTION'",
        f"c.Execute.timeout = {EXECUTE_TIMEOUT}",
        "c.Execute.interrupt_on_timeout = True",
        "",
    ])


def setup_course(course_dir, notebooks, assignment, *, course_id="kinlab", db_url=None) -> Path:
    """Write ``nbgrader_config.py`` and ``source/<assignment>/`` with the rule applied; returns the folder.

    Parameters
    ----------
    course_dir : path
        The course folder (created when missing; existing sources of ``assignment`` replaced).
    notebooks : sequence of path or (name, nbformat.NotebookNode)
        The instructor's notebooks of the assignment.
    assignment : str
        The assignment's name (nbgrader's folder name, e.g. ``"ps1"``).
    """
    import nbformat

    course_dir = Path(course_dir)
    src = course_dir / "source" / assignment
    src.mkdir(parents=True, exist_ok=True)
    for item in notebooks:
        if isinstance(item, tuple):
            name, nb = item
        else:
            name, nb = Path(item).name, nbformat.read(item, as_version=4)
        nbformat.write(nbgrader_cells.assign(nb), src / name)
    (course_dir / "nbgrader_config.py").write_text(config_text(course_dir, course_id, db_url), encoding="utf-8")
    return course_dir


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("course", help="the course folder, e.g. build/course")
    ap.add_argument("notebooks", nargs="+")
    ap.add_argument("--assignment", required=True)
    ap.add_argument("--course-id", default="kinlab")
    args = ap.parse_args(argv)
    setup_course(args.course, args.notebooks, args.assignment, course_id=args.course_id)
    print(f"wrote {args.course}/nbgrader_config.py and {args.course}/source/{args.assignment}/ "
          f"({len(args.notebooks)} notebook(s)); next: cd {args.course} && nbgrader generate_assignment "
          f"{args.assignment}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
