"""Slide metadata for presenting the notebooks with RISE (jupyterlab-rise) and nbconvert.

The slide type of every cell follows one rule, applied by ``make notebooks`` (and checked by
a test), so the decks stay consistent as notebooks change:

* the title cell and every ``## section`` heading start a **slide**;
* a ``### subsection`` heading, and any markdown cell that follows a code cell (a new idea
  after a computation), start a **subslide** (reveal.js: downwards);
* everything else continues the current (sub)slide (``-``).

Notebook metadata ``rise`` turns on scrolling (long slides stay readable on a projector),
no transition, and a plain theme.
"""

from __future__ import annotations

RISE_SETTINGS = {
    "scroll": True,
    "transition": "none",
    "theme": "simple",
    "enable_chalkboard": False,
    "start_slideshow_at": "beginning",
}


def slide_type(cell, index, previous):
    """The rule above, for one cell (``previous`` is the cell before it, or None)."""
    if cell.cell_type == "markdown":
        first = cell.source.lstrip().split("\n", 1)[0]
        if index == 0 or first.startswith("# ") or first.startswith("## "):
            return "slide"
        if first.startswith("### ") or (previous is not None and previous.cell_type == "code"):
            return "subslide"
    return "-"


def assign(nb):
    """Set ``slideshow.slide_type`` on every cell and the ``rise`` settings; returns ``nb``."""
    prev = None
    for i, cell in enumerate(nb.cells):
        cell.metadata["slideshow"] = {"slide_type": slide_type(cell, i, prev)}
        prev = cell
    nb.metadata["rise"] = dict(RISE_SETTINGS)
    return nb
