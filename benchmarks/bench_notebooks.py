"""Each notebook's execution time (fresh kernel, run all) and the whole test suite.

Goals: every notebook at most 10 s; ``make test`` (unit tests + strict nbval, install
excluded) at most 3 minutes on this 2-core machine. No baseline: these are budgets.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from _harness import Bench

REPO = Path(__file__).resolve().parents[1]


def _execute(path):
    import nbformat
    from nbclient import NotebookClient

    nb = nbformat.read(path, as_version=4)
    NotebookClient(nb, timeout=300, kernel_name="python3",
                   resources={"metadata": {"path": str(path.parent)}}).execute()


def _make_test():
    env = dict(os.environ, PYTHONHASHSEED="0", MPLBACKEND="Agg")
    cmd = [sys.executable, "-m", "pytest", "-q", "-n", "2", "--dist", "loadscope", "-m", "not classroom", "tests",
           "--nbval", "--nbval-current-env", "--nbval-sanitize-with", "tests/nbval_sanitize.cfg", "notebooks"]
    r = subprocess.run(cmd, cwd=REPO, env=env, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError("the test suite failed:\n" + r.stdout[-2000:])


def cases():
    os.environ.setdefault("PYTHONHASHSEED", "0")
    out = [Bench(f"notebook {p.stem} (run all)", (lambda p=p: _execute(p)), ("max_ms", 10_000),
                 repeat=1, warmup=0, unit="s")
           for p in sorted((REPO / "notebooks").glob("[0-9][0-9]_*.ipynb"))]
    out.append(Bench("make test (unit + strict nbval, 2 workers, install excluded)", _make_test,
                     ("max_ms", 180_000), repeat=1, warmup=0, unit="s"))
    return out
