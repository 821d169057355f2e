"""Re-execute notebooks in place, the same way every time (``make notebooks``).

Each notebook gets a fresh kernel (a restart), all cells run in order with a per-cell
timeout, the outputs and execution counts are written back together with the slide
metadata of :mod:`kinlab.tools.slides` and the nbgrader cell metadata of
:mod:`kinlab.tools.nbgrader_cells` (both by rule), and volatile metadata
(timings, widget state) is dropped exactly as the git filter
``nbstripout --keep-output --keep-count`` would. The environment is pinned
(``PYTHONHASHSEED=0``, the Agg backend) so that text outputs are reproducible and
nbval can compare them.

Usage::

    python -m kinlab.tools.run_notebooks notebooks/00_start_here.ipynb [...]
"""

from __future__ import annotations

import argparse
import os
import re
import sys
import time
from pathlib import Path

CELL_TIMEOUT = 120


WIDGET_MIME = "application/vnd.jupyter.widget-view+json"
ANIM_ID = re.compile(r"_anim_img([0-9a-f]{32})")
#: also dropped by the git filter (see the Makefile): timings and saved widget state
EXTRA_KEYS = ["cell.metadata.execution", "metadata.widgets"]


def clean(nb):
    """Make a freshly executed notebook byte-stable, keeping outputs and counts.

    * volatile metadata is dropped exactly as the git filter does (nbstripout);
    * consecutive stream outputs are merged (how the kernel chunks stdout is timing);
    * widget views point to model ids that change every run and whose state is not
      saved; they are renumbered deterministically (the text fallback stays);
    * matplotlib animations (``to_jshtml``) name their elements after a random uuid,
      replaced by a name derived from the cell.

    Only timings (cells marked ``NBVAL_IGNORE_OUTPUT`` for that reason) still differ
    from run to run.
    """
    from nbstripout import strip_output

    nb = strip_output(nb, keep_output=True, keep_count=True, keep_id=False, extra_keys=EXTRA_KEYS)
    for i, cell in enumerate(nb.cells):
        if cell.cell_type != "code":
            continue
        merged = []
        for out in cell.outputs:
            prev = merged[-1] if merged else None
            if (out.output_type == "stream" and prev is not None and prev.output_type == "stream"
                    and prev.name == out.name):
                prev.text = prev.text + out.text
            else:
                merged.append(out)
        cell.outputs = merged
        for j, out in enumerate(cell.outputs):
            view = out.get("data", {}).get(WIDGET_MIME)
            if view is not None:
                view["model_id"] = f"kinlab-cell{i:03d}-output{j}"
            html = out.get("data", {}).get("text/html")
            if html is not None:
                text = "".join(html) if isinstance(html, list) else html
                found = ANIM_ID.search(text)
                if found:   # matplotlib's to_jshtml names its elements after a random uuid
                    out["data"]["text/html"] = text.replace(found.group(1), f"kinlab{i:03d}o{j}")
    return nb


def run(path, timeout=CELL_TIMEOUT):
    import nbformat
    from nbclient import NotebookClient

    from . import nbgrader_cells
    from .slides import assign

    path = Path(path)
    nb = nbgrader_cells.assign(assign(nbformat.read(path, as_version=4)))
    client = NotebookClient(
        nb,
        timeout=timeout,
        kernel_name="python3",
        resources={"metadata": {"path": str(path.parent.resolve())}},
        record_timing=False,
        store_widget_state=False,
    )
    t0 = time.perf_counter()
    client.execute()
    elapsed = time.perf_counter() - t0
    nb = clean(nb)
    nbformat.write(nb, path)
    return elapsed


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("notebooks", nargs="+")
    parser.add_argument("--timeout", type=int, default=CELL_TIMEOUT)
    args = parser.parse_args(argv)
    os.environ["PYTHONHASHSEED"] = "0"
    os.environ["MPLBACKEND"] = "Agg"
    os.environ.setdefault("PYDEVD_DISABLE_FILE_VALIDATION", "1")
    for p in args.notebooks:
        elapsed = run(p, args.timeout)
        print(f"{p}: executed in {elapsed:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
