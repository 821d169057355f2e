"""Grade a whole class: ``make grade SUBMISSIONS=dir`` (or ``python -m kinlab.tools.grade dir``).

Every submitted notebook (the student edition, filled in) runs top to bottom in a fresh kernel,
several at once (``--jobs``, default: the number of cores), each with a time limit per cell and
per notebook. The grades come from the checkers themselves: the kernel runs with
``KINLAB_GRADING=<file>`` so that every checker appends its verdict (status and message, under
the checker's own name) to that file (:func:`kinlab.exercises._core.graded`); no printed text
is parsed.

Layout::

    SUBMISSIONS/<student>/.../<NN_name>.ipynb      one folder per student (nbgrader's
                                                   submitted/<student>/<assignment>/ works too)
    build/grades/grades.csv                        one row per student, one column per exercise
    build/grades/grades.json                       the same with every message
    build/grades/feedback/<student>.html           one page per student: each checker's message
    build/grades/work/<student>/<notebook>/        the executed notebook and the raw records

The exercises are those of the instructor's notebooks (``--source``, default ``notebooks/``),
found by the rule of :mod:`kinlab.tools.nbgrader_cells`: a solution cell, then the cell that
calls its checker. The assignment is every notebook that at least one student handed in, or
``--notebooks``. Each exercise gets one of :data:`STATUSES`:

* the checker's own verdict when it ran: ``passed``, ``failed``, ``not implemented``,
  ``error`` (the function raised), ``timed out`` (the checker stopped it);
* ``error`` when the checker cell raised before the checker ran (a renamed or deleted
  function, a cell moved above its function, an import that fails) or when the kernel died
  before it (``os._exit``, a crash);
* ``timed out`` when the checker cell ran past the cell limit, or the notebook was stopped
  before it (a cell that would not stop, the notebook limit);
* ``missing`` when the checker cell is not in the notebook, or the notebook was not submitted.

The total is the number of exercises passed (one point each, as in the nbgrader metadata). The
same submissions give the same files (no timings in them).
"""

from __future__ import annotations

import argparse
import csv
import html
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

from . import nbgrader_cells

STATUSES = ("passed", "failed", "not implemented", "error", "timed out", "missing")
#: Seconds one cell may run (a checker stops a student's function after 10 s per case itself).
CELL_TIMEOUT = 120
#: Seconds one notebook may run, all cells together.
NOTEBOOK_TIMEOUT = 600
#: Seconds a kernel gets to answer again after an interrupt, before it is shut down.
RECOVER_TIMEOUT = 5
#: Kernel starts tried before a notebook is graded "no kernel".
KERNEL_START_ATTEMPTS = 3
#: Environment of every grading kernel (as ``make notebooks``: stable text, no GUI backend).
KERNEL_ENV = {"PYTHONHASHSEED": "0", "MPLBACKEND": "Agg", "PYDEVD_DISABLE_FILE_VALIDATION": "1"}


@dataclass(frozen=True)
class Exercise:
    """One graded exercise: the notebook's file name and the checker's name."""

    notebook: str
    checker: str

    @property
    def column(self) -> str:
        """The CSV column: ``<notebook stem>:<exercise>`` (``04_matrix_interpolation:nearest_rotation``)."""
        return f"{Path(self.notebook).stem}:{self.checker.removeprefix('check_')}"


def notebook_exercises(path) -> list[Exercise]:
    """The exercises of one instructor notebook (a file), in order."""
    import nbformat

    return notebook_exercises_of(nbformat.read(path, as_version=4), Path(path).name)


def notebook_exercises_of(nb, name) -> list[Exercise]:
    """The exercises of the instructor notebook ``nb`` (file name ``name``), in order."""
    seen, out = set(), []
    for _, _, checker in nbgrader_cells.exercise_cells(nb):
        if checker not in seen:
            seen.add(checker)
            out.append(Exercise(name, checker))
    return out


def find_submissions(root) -> dict[str, dict[str, Path]]:
    """``{student: {notebook file name: path}}``: one folder per student, notebooks anywhere inside.

    Checkpoint copies (``.ipynb_checkpoints``) are ignored; of two files with one name the
    first in sorted order is taken.
    """
    root = Path(root)
    if not root.is_dir():
        raise FileNotFoundError(f"no submissions folder {root}")
    out = {}
    for folder in sorted(p for p in root.iterdir() if p.is_dir() and not p.name.startswith(".")):
        found = {}
        for nb in sorted(folder.rglob("*.ipynb")):
            if ".ipynb_checkpoints" in nb.parts:
                continue
            found.setdefault(nb.name, nb)
        out[folder.name] = found
    return out


# -- running one notebook (in a worker process) ------------------------------------------------------

def _first_line(cell) -> str:
    lines = [ln for ln in cell.source.splitlines() if ln.strip()]
    line = lines[0].strip() if lines else ""
    return line if len(line) <= 60 else line[:57] + "..."


def _error_of(cell):
    for out in cell.get("outputs", []):
        if out.get("output_type") == "error":
            value = str(out.get("evalue", "")).strip().splitlines()
            return f"{out.get('ename', 'Error')}: {value[0]}" if value else str(out.get("ename", "Error"))
    return None


def _responsive(client, seconds) -> bool:
    """Whether the kernel answers a trivial request within ``seconds`` (after an interrupt)."""
    import queue

    from jupyter_core.utils import run_sync

    async def probe():
        msg_id = client.kc.execute("pass", store_history=False)
        deadline = time.monotonic() + seconds
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                return False
            try:
                msg = await client.kc.get_shell_msg(timeout=left)
            except (queue.Empty, TimeoutError):
                return False
            if msg.get("parent_header", {}).get("msg_id") == msg_id:
                return True

    try:
        return bool(run_sync(probe)())
    except Exception:  # noqa: BLE001 - a dead or broken kernel is just not responsive
        return False


def execute(path, job_dir, *, cell_timeout=CELL_TIMEOUT, notebook_timeout=NOTEBOOK_TIMEOUT, env=None) -> dict:
    """Run one submitted notebook cell by cell in a fresh kernel; write and return what happened.

    Parameters
    ----------
    path : path
        The submitted notebook.
    job_dir : path
        An empty folder: the kernel's working directory, ``checks.jsonl`` (the checkers'
        records, written by the kernel), ``cells.json`` (the outcome of every code cell,
        rewritten after each cell) and ``executed.ipynb``.
    cell_timeout, notebook_timeout : float
        Seconds per cell and for the whole notebook.
    env : dict, optional
        Extra environment of the kernel.

    Returns
    -------
    dict
        ``{"status": "completed" | "kernel died" | "stopped" | "unreadable" | "no kernel",
        "message": str, "cells": [{"index", "first_line", "outcome", "error", "checks"}]}``
        with ``outcome`` one of "ok", "error", "timed out", "kernel died", "not run", and
        ``checks`` the line numbers of ``checks.jsonl`` the cell wrote. ``index`` counts from 0;
        the messages count cells from 1, as a reader of the notebook would.
    """
    import nbformat
    from nbclient import NotebookClient
    from nbclient.exceptions import CellTimeoutError, DeadKernelError

    job_dir = Path(job_dir)
    job_dir.mkdir(parents=True, exist_ok=True)
    records = job_dir / "checks.jsonl"
    records.write_text("", encoding="utf-8")
    result = {"status": "completed", "message": "", "cells": []}

    def save():
        (job_dir / "cells.json").write_text(json.dumps(result, indent=1, ensure_ascii=False), encoding="utf-8")

    def n_records():
        return len(records.read_text(encoding="utf-8").splitlines())

    try:
        nb = nbformat.read(path, as_version=4)
        if not isinstance(nb.get("cells"), list):
            raise ValueError("no list of cells")
    except Exception as exc:  # noqa: BLE001 - any broken file is graded, never a crash
        result.update(status="unreadable", message=f"the file is not a readable notebook ({type(exc).__name__}: "
                                                   f"{str(exc).strip().splitlines()[0] if str(exc).strip() else ''})")
        save()
        return result
    kernel_env = dict(os.environ)
    for key in ("NBGRADER_EXECUTION", "KINLAB_GRADING_RAISE"):
        kernel_env.pop(key, None)
    kernel_env.update(KERNEL_ENV)
    kernel_env.update(env or {})
    kernel_env["KINLAB_GRADING"] = str(records.resolve())
    # A kernel that does not start (a busy machine: "Kernel died before replying to kernel_info")
    # is tried again; nothing of the student's has run then, so nothing is graded twice.
    for attempt in range(1, KERNEL_START_ATTEMPTS + 1):
        client = NotebookClient(nb, timeout=int(cell_timeout), kernel_name="python3", allow_errors=True,
                                interrupt_on_timeout=False, record_timing=False, startup_timeout=120,
                                shutdown_kernel="immediate",     # every record is on disk already
                                resources={"metadata": {"path": str(job_dir.resolve())}})
        deadline = time.monotonic() + notebook_timeout
        try:
            with client.setup_kernel(env=kernel_env):
                for i, cell in enumerate(nb.cells):
                    if cell.get("cell_type") != "code" or not cell.source.strip():
                        continue
                    entry = {"index": i, "first_line": _first_line(cell), "outcome": "not run", "error": None,
                             "checks": []}
                    result["cells"].append(entry)
                    if result["status"] != "completed":
                        continue
                    left = deadline - time.monotonic()
                    if left < 1:
                        result.update(status="stopped", message=f"the notebook ran past its limit of "
                                                                f"{notebook_timeout:g} s before cell {i + 1}")
                        continue
                    limit = max(1, int(min(cell_timeout, left)))
                    client.timeout = limit
                    before = n_records()
                    try:
                        client.execute_cell(cell, i)
                        entry["error"] = _error_of(cell)
                        entry["outcome"] = "error" if entry["error"] else "ok"
                    except CellTimeoutError:
                        entry.update(outcome="timed out", error=f"ran past the time limit of {limit} s")
                        client.km.interrupt_kernel()
                        if not _responsive(client, RECOVER_TIMEOUT):
                            result.update(status="stopped",
                                          message=f"cell {i + 1} ({entry['first_line']}) ran past the time limit "
                                                  f"of {limit} s and did not stop when interrupted: the kernel was "
                                                  "shut down")
                            client.km.shutdown_kernel(now=True)
                    except DeadKernelError:
                        entry.update(outcome="kernel died", error="the kernel died")
                        result.update(status="kernel died",
                                      message=f"the kernel died in cell {i + 1} ({entry['first_line']}): "
                                              "it called os._exit, "
                                              "crashed, or ran out of memory; the cells after it did not run")
                    entry["checks"] = list(range(before, n_records()))
                    save()
        except Exception as exc:  # noqa: BLE001 - a kernel that would not start, a broken channel
            if not result["cells"]:
                if attempt < KERNEL_START_ATTEMPTS:     # the machine's fault, not the student's: again
                    time.sleep(1.0)
                    continue
                result.update(status="no kernel", message=f"the kernel did not start in {attempt} attempts "
                                                          f"({type(exc).__name__}: {exc})")
            elif result["status"] == "completed":
                result.update(status="kernel died", message=f"the kernel stopped answering ({type(exc).__name__})")
        break
    try:
        nbformat.write(nb, job_dir / "executed.ipynb")
    except Exception:  # noqa: BLE001 - the executed copy is for the instructor's eyes only
        pass
    save()
    return result


# -- from what happened to grades ----------------------------------------------------------------------

def _records(job_dir) -> list[dict]:
    path = Path(job_dir) / "checks.jsonl"
    out = []
    if path.is_file():
        for line in path.read_text(encoding="utf-8").splitlines():
            try:
                out.append(json.loads(line))
            except json.JSONDecodeError:
                continue        # a line cut short by a dying kernel
    return out


def notebook_grades(exercises, submitted, run, records) -> dict[str, dict]:
    """The status and message of every exercise of one notebook.

    Parameters
    ----------
    exercises : list of Exercise
    submitted : nbformat.NotebookNode or None
        The notebook as handed in (None when it was not handed in or does not read).
    run : dict or None
        What :func:`execute` returned (None: not handed in).
    records : list of dict
        The checkers' records, in the order they were written.

    Returns
    -------
    dict
        ``{checker: {"status": ..., "message": ...}}``.
    """
    out = {}
    last = {}
    for rec in records:
        last[rec.get("checker")] = rec
    for ex in exercises:
        if run is None:
            out[ex.checker] = {"status": "missing", "message": "notebook not handed in"}
            continue
        if run["status"] in ("unreadable", "no kernel"):
            out[ex.checker] = {"status": "error", "message": run["message"]}
            continue
        rec = last.get(ex.checker)
        if rec is not None:
            status = rec.get("status") if rec.get("status") in STATUSES else "error"
            out[ex.checker] = {"status": status, "message": str(rec.get("message", ""))}
            continue
        ran = {c["index"]: c for c in run["cells"]}
        calling = [i for i, c in enumerate(submitted.cells)
                   if c.get("cell_type") == "code" and ex.checker in nbgrader_cells.checker_calls(c.source)]
        if not calling:
            out[ex.checker] = {"status": "missing",
                               "message": f"no cell calls {ex.checker}: the checker cell was deleted or changed"}
            continue
        i = calling[-1]
        cell = ran.get(i) or {"index": i, "first_line": _first_line(submitted.cells[i]), "outcome": "not run",
                              "error": None}
        where = f"the checker cell ({cell['first_line']})"
        if cell["outcome"] == "error":
            msg = f"{where} raised {cell['error']}"
            if cell["error"].startswith("NameError"):
                msg += " (was a function renamed, its cell deleted, or the cells run out of order?)"
            out[ex.checker] = {"status": "error", "message": msg}
        elif cell["outcome"] == "timed out":
            out[ex.checker] = {"status": "timed out", "message": f"{where} {cell['error']}"}
        elif cell["outcome"] == "kernel died":
            out[ex.checker] = {"status": "error", "message": run["message"]}
        elif cell["outcome"] == "not run":
            status = "timed out" if run["status"] == "stopped" else "error"
            out[ex.checker] = {"status": status, "message": f"not run: {run['message']}"}
        else:
            out[ex.checker] = {"status": "missing", "message": f"{where} ran but never called {ex.checker}"}
    return out


# -- the whole class ---------------------------------------------------------------------------------

class Worker:
    """A worker process that runs :func:`execute` for one notebook after another.

    Importing nbclient costs seconds of CPU (jsonschema's format checkers), so each worker
    imports it once and serves many notebooks. A worker that does not answer in time (a
    notebook that hangs the client itself) is killed with its process group and replaced;
    the notebook it was running is graded from what it had written.
    """

    def __init__(self, log_path=None):
        self.proc = None
        self.log_path = log_path

    def _start(self):
        cmd = [sys.executable, "-m", "kinlab.tools.grade", "--serve"]
        err = open(self.log_path, "a", encoding="utf-8") if self.log_path else subprocess.DEVNULL
        try:
            self.proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=err,
                                         text=True, bufsize=1, start_new_session=True)
        finally:
            if self.log_path:
                err.close()

    def stop(self):
        if self.proc is not None and self.proc.poll() is None:
            try:
                os.killpg(self.proc.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            self.proc.wait()
        self.proc = None

    def run(self, path, job_dir, cell_timeout, notebook_timeout, env) -> bool:
        """Run one notebook; False when the worker had to be killed or died."""
        import selectors

        if self.proc is None or self.proc.poll() is not None:
            self._start()
        job = {"path": str(path), "job": str(job_dir), "cell_timeout": cell_timeout,
               "notebook_timeout": notebook_timeout, "env": env}
        try:
            self.proc.stdin.write(json.dumps(job) + "\n")
            self.proc.stdin.flush()
        except (BrokenPipeError, OSError):
            self.stop()
            return False
        deadline = time.monotonic() + notebook_timeout + 2 * RECOVER_TIMEOUT + 180
        sel = selectors.DefaultSelector()
        sel.register(self.proc.stdout, selectors.EVENT_READ)
        try:
            while True:
                left = deadline - time.monotonic()
                if left <= 0 or not sel.select(timeout=left):
                    self.stop()
                    return False
                line = self.proc.stdout.readline()
                if not line:                       # the worker died
                    self.stop()
                    return False
                if line.rstrip("\n").endswith(f"{_DONE} {job_dir}"):
                    return True
        finally:
            sel.close()


_DONE = "KINLAB-GRADE-DONE"


def serve():
    """The worker's loop (``--serve``): one JSON job per line on stdin, a done line on stdout.

    The answers go out on a copy of stdout; file descriptor 1 itself is pointed at stderr (the
    worker's log), so whatever a kernel or a student's ``os.system`` prints there cannot get
    mixed into them.
    """
    answers = os.fdopen(os.dup(1), "w", buffering=1)
    os.dup2(2, 1)
    sys.stdout = sys.stderr
    for line in sys.stdin:
        if not line.strip():
            continue
        job = json.loads(line)
        try:
            execute(job["path"], job["job"], cell_timeout=job["cell_timeout"],
                    notebook_timeout=job["notebook_timeout"], env=job["env"])
        except Exception as exc:  # noqa: BLE001 - keep serving; the parent grades from cells.json
            print(f"worker: {type(exc).__name__}: {exc}", file=sys.stderr)
        answers.write(f"{_DONE} {job['job']}\n")
        answers.flush()


def _run_job(worker, path, job_dir, cell_timeout, notebook_timeout, env):
    """Run one notebook on ``worker``; what happened (a worker that hung or died is graded too)."""
    job_dir = Path(job_dir)
    if job_dir.exists():
        shutil.rmtree(job_dir)
    job_dir.mkdir(parents=True)
    finished = worker.run(path, job_dir, cell_timeout, notebook_timeout, env)
    cells = job_dir / "cells.json"
    run = None
    if cells.is_file():
        try:
            run = json.loads(cells.read_text(encoding="utf-8"))
        except json.JSONDecodeError:
            run = None
    if run is None:
        run = {"status": "no kernel", "message": "the grader's worker stopped before the notebook ran", "cells": []}
    elif not finished and run["status"] == "completed":
        run.update(status="stopped", message="the grader's worker was stopped (the notebook ran past its limit)")
    return run


def grade(submissions, out_dir="build/grades", *, source="notebooks", notebooks=None, jobs=None,
          cell_timeout=CELL_TIMEOUT, notebook_timeout=NOTEBOOK_TIMEOUT, check_time_limit=None, lib=None,
          log=print) -> dict:
    """Grade every student of ``submissions``; write the CSV, the JSON and the feedback pages.

    Parameters
    ----------
    submissions : path
        One folder per student (see the module docstring).
    out_dir : path
        Where ``grades.csv``, ``grades.json``, ``feedback/`` and ``work/`` go (those are replaced).
    source : path
        The instructor's notebooks, whose exercises are graded.
    notebooks : list of str, optional
        File names of the assigned notebooks (default: every source notebook someone handed in).
    jobs : int, optional
        Notebooks run at once (default: the number of cores).
    cell_timeout, notebook_timeout : float
        Seconds per cell and per notebook.
    check_time_limit : float, optional
        Seconds a checker gives a student's function per case (default: the checkers' own 10 s).
    lib : path, optional
        A folder put first on the kernels' ``PYTHONPATH`` (e.g. ``build/student/lib``, the
        library as the students have it).
    log : callable
        Progress messages (``print``; ``None`` for silence).

    Returns
    -------
    dict
        ``{"columns": [...], "students": {student: {column: {"status", "message"}}},
        "totals": {student: int}, "elapsed": seconds, "runs": number of notebooks run}``.
    """
    import nbformat

    log = log or (lambda *a, **k: None)
    out_dir, source = Path(out_dir), Path(source)
    found = find_submissions(submissions)
    sources = {p.name: p for p in sorted(source.glob("*.ipynb"))}
    if notebooks:
        names = [Path(n).name for n in notebooks]
        unknown = [n for n in names if n not in sources]
        if unknown:
            raise FileNotFoundError(f"not in {source}: {', '.join(unknown)}")
    else:
        names = sorted({n for nbs in found.values() for n in nbs if n in sources})
    exercises = {n: notebook_exercises(sources[n]) for n in names}
    columns = [ex.column for n in names for ex in exercises[n]]
    env = {}
    if check_time_limit:
        env["KINLAB_GRADING_TIME_LIMIT"] = str(check_time_limit)
    if lib:
        paths = [str(Path(lib).resolve())] + [p for p in [os.environ.get("PYTHONPATH")] if p]
        env["PYTHONPATH"] = os.pathsep.join(paths)
    for sub in ("work", "feedback"):
        if (out_dir / sub).exists():
            shutil.rmtree(out_dir / sub)
    (out_dir / "feedback").mkdir(parents=True)
    todo = [(s, n, found[s][n]) for s in found for n in names if n in found[s]]
    jobs = max(1, int(jobs or os.cpu_count() or 1))
    log(f"grading {len(found)} students, {len(names)} notebook(s), {len(columns)} exercise(s): "
        f"{len(todo)} notebooks to run, {jobs} at a time")
    t0 = time.perf_counter()

    import queue

    workers = queue.Queue()
    (out_dir / "work").mkdir(parents=True, exist_ok=True)
    for k in range(min(jobs, max(1, len(todo)))):
        workers.put(Worker(out_dir / "work" / f"worker-{k + 1}.log"))

    def job(item):
        s, n, path = item
        worker = workers.get()
        try:
            return item, _run_job(worker, path, out_dir / "work" / s / Path(n).stem, cell_timeout,
                                  notebook_timeout, env)
        finally:
            workers.put(worker)

    runs = {}
    try:
        with ThreadPoolExecutor(max_workers=jobs) as pool:
            for k, ((s, n, _), run) in enumerate(pool.map(job, todo), 1):
                runs[s, n] = run
                log(f"  [{k}/{len(todo)}] {s}/{n}: {run['status']}")
    finally:
        while not workers.empty():
            workers.get().stop()
    elapsed = time.perf_counter() - t0
    students, totals, notes = {}, {}, {}
    for s in found:
        row, notes[s] = {}, []
        for n in names:
            run = runs.get((s, n))
            submitted = None
            if run is not None and run["status"] not in ("unreadable",):
                try:
                    submitted = nbformat.read(found[s][n], as_version=4)
                except Exception:  # noqa: BLE001
                    run = {"status": "unreadable", "message": "the file is not a readable notebook", "cells": []}
            recs = _records(out_dir / "work" / s / Path(n).stem) if run is not None else []
            per = notebook_grades(exercises[n], submitted, run, recs)
            for ex in exercises[n]:
                row[ex.column] = per[ex.checker]
            if run is not None:
                if run["status"] != "completed":
                    notes[s].append((n, run["message"]))
                for c in run["cells"]:              # (a kernel's death is in the run's message)
                    if c["outcome"] in ("error", "timed out"):
                        notes[s].append((n, f"cell {c['index'] + 1} ({c['first_line']}): {c['error']}"))
        extra = sorted(set(found[s]) - set(names))
        if extra:
            notes[s].append(("", "not graded (not part of this assignment): " + ", ".join(extra)))
        students[s] = row
        totals[s] = sum(row[c]["status"] == "passed" for c in columns)
    report = {"columns": columns, "students": students, "totals": totals, "notes": notes,
              "elapsed": elapsed, "runs": len(todo)}
    write_csv(report, out_dir / "grades.csv")
    (out_dir / "grades.json").write_text(json.dumps({k: report[k] for k in ("columns", "students", "totals", "notes")},
                                                    indent=1, ensure_ascii=False), encoding="utf-8")
    for s in students:
        (out_dir / "feedback" / f"{s}.html").write_text(feedback_page(s, report, exercises, names), encoding="utf-8")
    log(summary(report))
    rate = len(todo) / elapsed * 60 if elapsed > 0 else float("inf")
    log(f"{len(todo)} notebooks graded in {elapsed:.1f} s with {jobs} jobs: {rate:.1f} per minute")
    log(f"wrote {out_dir / 'grades.csv'} and {len(students)} feedback pages in {out_dir / 'feedback'}/")
    return report


def write_csv(report, path) -> None:
    """``grades.csv``: ``student``, one column per exercise (its status), ``total`` (exercises passed)."""
    with open(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(["student"] + report["columns"] + ["total"])
        for s, row in report["students"].items():
            w.writerow([s] + [row[c]["status"] for c in report["columns"]] + [report["totals"][s]])


def summary(report) -> str:
    """A text table: how many students got each status on each exercise."""
    cols = report["columns"]
    width = max([len(c) for c in cols] + [8])
    lines = [f"{'exercise':<{width}}  " + "  ".join(f"{s:>15}" for s in STATUSES)]
    for c in cols:
        counts = [sum(row[c]["status"] == s for row in report["students"].values()) for s in STATUSES]
        lines.append(f"{c:<{width}}  " + "  ".join(f"{n:>15}" for n in counts))
    return "\n".join(lines)


_STYLE = """body { font-family: sans-serif; max-width: 60em; margin: 2em auto; line-height: 1.4 }
table { border-collapse: collapse; width: 100% } td, th { border: 1px solid #ccc; padding: 4px 8px;
vertical-align: top; text-align: left } pre { margin: 0; white-space: pre-wrap; font-size: 90% }
.passed { background: #e6f4ea } .failed, .error, .timed-out { background: #fdecea }
.not-implemented, .missing { background: #fff4d6 }"""


def feedback_page(student, report, exercises, names) -> str:
    """One student's feedback: for every exercise the result and the checker's message (HTML)."""
    row, esc = report["students"][student], html.escape
    total, n = report["totals"][student], len(report["columns"])
    parts = [f"<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>Feedback: {esc(student)}</title>"
             f"<style>{_STYLE}</style></head><body>",
             f"<h1>Feedback for {esc(student)}</h1>",
             f"<p><strong>{total} of {n}</strong> exercise(s) passed (one point each).</p>"]
    for name in names:
        parts.append(f"<h2>{esc(name)}</h2>")
        for where, note in report["notes"][student]:
            if where == name:
                parts.append(f"<p>{esc(note)}</p>")
        parts.append("<table><tr><th>exercise</th><th>result</th><th>what the checker said</th></tr>")
        for ex in exercises[name]:
            g = row[ex.column]
            parts.append(f"<tr class=\"{g['status'].replace(' ', '-')}\"><td>{esc(ex.checker.removeprefix('check_'))}"
                         f"</td><td>{esc(g['status'])}</td><td><pre>{esc(g['message'])}</pre></td></tr>")
        parts.append("</table>")
    for where, note in report["notes"][student]:
        if where == "":
            parts.append(f"<p>{esc(note)}</p>")
    parts.append("</body></html>\n")
    return "\n".join(parts)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("submissions", nargs="?", help="one folder per student")
    ap.add_argument("--out", default="build/grades")
    ap.add_argument("--source", default="notebooks", help="the instructor's notebooks")
    ap.add_argument("--notebooks", nargs="*", help="file names of the assigned notebooks (default: all handed in)")
    ap.add_argument("--jobs", type=int, default=None, help="notebooks at once (default: the number of cores)")
    ap.add_argument("--cell-timeout", type=float, default=CELL_TIMEOUT)
    ap.add_argument("--notebook-timeout", type=float, default=NOTEBOOK_TIMEOUT)
    ap.add_argument("--check-time-limit", type=float, default=None,
                    help="seconds per case a checker gives a student's function (default 10)")
    ap.add_argument("--lib", default=None, help="put this folder first on the kernels' PYTHONPATH")
    ap.add_argument("--serve", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.serve:
        serve()
        return 0
    if not args.submissions:
        ap.error("give the submissions folder (make grade SUBMISSIONS=dir)")
    grade(args.submissions, args.out, source=args.source, notebooks=args.notebooks, jobs=args.jobs,
          cell_timeout=args.cell_timeout, notebook_timeout=args.notebook_timeout,
          check_time_limit=args.check_time_limit, lib=args.lib)
    return 0


if __name__ == "__main__":
    sys.exit(main())
