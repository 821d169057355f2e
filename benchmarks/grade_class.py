"""Throughput of ``make grade``: the simulated class of ``tests/test_grade_class.py``, and whole notebooks.

    .venv/bin/python benchmarks/grade_class.py [--jobs 2] [--whole 04_matrix_interpolation.ipynb --copies 8]

Prints the grade table of the simulated class (the same submissions and limits as the test) and
its throughput in notebook runs per minute; then the class without its cheats and hostile files
graded twice in the same run, in the bubblewrap sandbox (what ``make grade`` does) and with
``--no-sandbox`` (the same grader without isolation: the baseline that shows what the sandbox
costs; the cheats are never graded without a sandbox, since they write into the grades and the
library); with ``--whole``, the same two for copies of one whole notebook solved completely
(the instructor's solutions). The machine's load
average is printed too: the machine is shared, so say it with the figure.
"""

from __future__ import annotations

import argparse
import copy
import os
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests"))

import nbformat  # noqa: E402

from _grade_sheet import COLUMNS, SHEET, build_sheet  # noqa: E402
from kinlab.tools import grade, student  # noqa: E402
from test_grade_class import CELL_TIMEOUT, CHECK_TIME_LIMIT, make_class  # noqa: E402


def class_table(jobs, sandbox=True, table=True, hostile=True):
    assert sandbox or not hostile, "the cheats write into the grades and the library: never without a sandbox"
    with tempfile.TemporaryDirectory(prefix="kinlab-class-") as tmp:
        tmp = Path(tmp)
        (tmp / "source").mkdir()
        nbformat.write(build_sheet(edition=False), tmp / "source" / SHEET)
        expected = make_class(tmp / "submissions", hostile=hostile)
        load = os.getloadavg()[0]
        t0 = time.perf_counter()
        report = grade.grade(tmp / "submissions", tmp / "grades", source=tmp / "source", jobs=jobs,
                             cell_timeout=CELL_TIMEOUT, notebook_timeout=240, check_time_limit=CHECK_TIME_LIMIT,
                             sandbox=sandbox, log=None)
        wall = time.perf_counter() - t0
    how = ("sandbox" if sandbox else "no sandbox") + ("" if hostile else ", without the cheats")
    if not table:
        print(f"simulated class ({how}): {len(report['students'])} students, {report['runs']} notebook runs in "
              f"{wall:.1f} s with {jobs} jobs: {report['runs'] / wall * 60:.1f} per minute (load average {load:.1f} "
              "at the start)")
        return
    short = [c.split(":")[1] for c in COLUMNS]
    print("| student | " + " | ".join(short) + " | total |")
    print("|---" * (len(short) + 2) + "|")
    for name, row in report["students"].items():
        print(f"| {name} | " + " | ".join(row[c]["status"] for c in COLUMNS) + f" | {report['totals'][name]} |")
    ok = all([report["students"][n][c]["status"] for c in COLUMNS] == g for n, (g, _) in expected.items())
    print(f"\nas expected by the test: {ok}")
    print(f"simulated class ({how}): {len(report['students'])} students, {report['runs']} notebooks run in "
          f"{wall:.1f} s with {jobs} jobs: {report['runs'] / wall * 60:.1f} per minute (load average {load:.1f} "
          "at the start)")


def whole(name, copies, jobs, sandbox=True):
    source = REPO / "notebooks" / name
    nb = nbformat.read(source, as_version=4)
    solved = copy.deepcopy(nb)                       # the instructor's notebook is a complete submission
    for c in solved.cells:
        if c.cell_type == "code":
            c.outputs, c.execution_count = [], None
    with tempfile.TemporaryDirectory(prefix="kinlab-whole-") as tmp:
        tmp = Path(tmp)
        for k in range(copies):
            (tmp / "subs" / f"s{k:02d}").mkdir(parents=True)
            nbformat.write(student.student_notebook(nb)[0] if k == 0 else solved, tmp / "subs" / f"s{k:02d}" / name)
        load = os.getloadavg()[0]
        t0 = time.perf_counter()
        report = grade.grade(tmp / "subs", tmp / "grades", source=REPO / "notebooks", notebooks=[name], jobs=jobs,
                             sandbox=sandbox, log=None)
        wall = time.perf_counter() - t0
    how = "sandbox" if sandbox else "no sandbox"
    print(f"{name} ({how}): {copies} submissions in {wall:.1f} s with {jobs} jobs: {copies / wall * 60:.1f} per "
          f"minute (load average {load:.1f} at the start); totals {sorted(set(report['totals'].values()))}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--whole", nargs="*", default=[])
    ap.add_argument("--copies", type=int, default=8)
    ap.add_argument("--no-class", action="store_true")
    args = ap.parse_args()
    os.environ.setdefault("PYTHONHASHSEED", "0")
    os.environ.setdefault("MPLBACKEND", "Agg")
    if not args.no_class:
        class_table(args.jobs)
        class_table(args.jobs, table=False, hostile=False)               # the same honest class, both ways
        class_table(args.jobs, sandbox=False, table=False, hostile=False)
    for name in args.whole:
        whole(name, args.copies, args.jobs)
        whole(name, args.copies, args.jobs, sandbox=False)


if __name__ == "__main__":
    main()
