"""``make check`` in the student edition: your notebooks graded as ``make grade`` grades them.

    make check                                          every notebook in notebooks/
    make check NOTEBOOKS=notebooks/04_matrix_interpolation.ipynb
    make check SEED=12345                               the same extra cases as an earlier run

Each notebook runs headless, top to bottom, in a fresh process, exactly as the instructor's
``make grade`` runs it (:mod:`kinlab.tools.grade`): in a sandbox when bubblewrap is installed
(Linux), with the library functions an exercise replaces switched off, and the checkers run
outside your notebook on your functions. Every checker's verdict is printed. Like ``make
grade``, the checkers also try cases you have not seen, drawn from a seed printed at the end;
``make grade`` draws its own, so a function that is right only on the cases a checker showed
you passes here now and then, never there.

Usage::

    python -m kinlab.tools.check notebooks/*.ipynb [--seed N] [--no-sandbox]
"""

from __future__ import annotations

import argparse
import json
import secrets
import shutil
import sys
import tempfile
from pathlib import Path

from . import grade, sandbox

#: The edition's description of its notebooks as handed out (written by ``make student``).
LAYOUTS = ".kinlab-layouts.json"


def _layouts(notebooks_dir: Path) -> dict:
    path = notebooks_dir / LAYOUTS
    if not path.is_file():
        raise FileNotFoundError(f"{path} is missing: make check runs in the student edition (make student writes it)")
    data = json.loads(path.read_text(encoding="utf-8"))
    return {name: grade.Layout.from_json(d) for name, d in data.items()}


def check(paths, *, seed=None, use_sandbox=None, jobs=None, log=print) -> dict:
    """Grade the student's own notebooks ``paths``; print and return the report of :func:`kinlab.tools.grade.grade`.

    Parameters
    ----------
    paths : sequence of path
        The notebooks (of one edition's ``notebooks/`` folder).
    seed : int, optional
        Seed of the extra cases (default: a new one, printed).
    use_sandbox : bool, optional
        Use bubblewrap (default: when it can start here).
    jobs : int, optional
        Notebooks at once.
    log : callable
        Where the verdicts go (``print``).

    Returns
    -------
    dict
        The report.
    """
    paths = [Path(p).resolve() for p in paths]
    folder = paths[0].parent
    layouts = _layouts(folder)
    names = [p.name for p in paths if p.name in layouts]
    unknown = [p.name for p in paths if p.name not in layouts]
    if unknown:
        log(f"not notebooks of this edition (skipped): {', '.join(unknown)}")
    if seed is None:
        seed = secrets.randbelow(2**31)
    problem = sandbox.sandbox_problem()
    if use_sandbox is None:
        use_sandbox = problem is None
    edition = folder.parent
    with tempfile.TemporaryDirectory(prefix="kinlab-check-") as tmp:
        tmp = Path(tmp)
        (tmp / "submissions" / "you").mkdir(parents=True)
        for p in paths:
            if p.name in names:
                shutil.copy2(p, tmp / "submissions" / "you" / p.name)
        report = grade.grade(tmp / "submissions", tmp / "out", notebooks=names, layouts=layouts, jobs=jobs,
                             lib=edition / "lib", sandbox=use_sandbox, seed=seed, log=None)
    row = report["students"]["you"]
    passed = 0
    for name in names:
        log(f"\n{name}")
        for where, note in report["notes"]["you"]:
            if where == name:
                log(f"  note: {note}")
        for ex in layouts[name].exercises:
            verdict = row[ex.column]
            mark = "✔" if verdict["status"] == "passed" else "…" if verdict["status"] == "not implemented" else "✘"
            passed += verdict["status"] == "passed"
            log(f"  {mark} {ex.checker.removeprefix('check_'):<28} {verdict['status']}")
            if verdict["status"] != "passed":
                log("      " + verdict["message"].replace("\n", "\n      "))
    total = len(report["columns"])
    log(f"\n{passed} of {total} exercise(s) passed. The checkers also tried cases drawn with seed {seed} "
        f"(make check SEED={seed} repeats them; make grade draws its own).")
    if not use_sandbox:
        log(f"(No sandbox here{': ' + problem if problem else ''}. Your notebooks ran as plain processes; the "
            "verdicts are the same.)")
    return report


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("notebooks", nargs="+")
    ap.add_argument("--seed", type=int, default=None)
    ap.add_argument("--no-sandbox", action="store_true")
    ap.add_argument("--jobs", type=int, default=None)
    args = ap.parse_args(argv)
    try:
        report = check(args.notebooks, seed=args.seed, use_sandbox=False if args.no_sandbox else None, jobs=args.jobs)
    except FileNotFoundError as exc:
        print(exc, file=sys.stderr)
        return 2
    return 0 if report is not None else 1


if __name__ == "__main__":
    sys.exit(main())
