"""A tiny benchmark harness: medians of repeated runs, each beside its baseline.

Every ``bench_*.py`` module in this folder defines ``cases()`` returning a list of
:class:`Bench`. ``run.py`` times each case and its baseline in the same process, one
after the other, and prints one table. Goals are checked and reported, never asserted
by the test suite (timings depend on the machine).
"""

from __future__ import annotations

import gc
import statistics
import time
from dataclasses import dataclass, field
from typing import Callable, Optional


@dataclass
class Bench:
    """One measured figure.

    ``goal`` is one of
      ("speedup", k)   baseline time / kinlab time >= k
      ("within", k)    kinlab time <= k * baseline time
      ("max_ms", x)    kinlab time <= x milliseconds (baseline optional, for context)
    ``per`` divides times to report per element (``unit='ns'``) or keeps whole-call
    times (``unit='ms'``/``'s'``). ``baseline_scale`` multiplies the measured baseline
    time, for a baseline too slow to run in full (timed on a part of the work and scaled
    up; say so in the case name).
    """

    name: str
    run: Callable[[], object]
    goal: tuple
    baseline: Optional[Callable[[], object]] = None
    baseline_name: str = ""
    per: int = 1
    unit: str = "ms"
    repeat: int = 7
    warmup: int = 1
    note: str = ""
    extra: dict = field(default_factory=dict)
    baseline_scale: float = 1.0


def median_time(f, repeat=7, warmup=1, min_time=0.0):
    """Median wall time (s) of ``repeat`` calls of ``f`` after ``warmup`` calls.

    As :mod:`timeit` does, the garbage collector is off while a call is timed (it is run
    once before the repeats), so a collection of unrelated objects never lands inside a
    measurement.
    """
    for _ in range(warmup):
        f()
    gc.collect()
    times = []
    enabled = gc.isenabled()
    try:
        for _ in range(repeat):
            gc.disable()
            t0 = time.perf_counter()
            f()
            times.append(time.perf_counter() - t0)
            if enabled:
                gc.enable()
    finally:
        if enabled:
            gc.enable()
    return statistics.median(times)


_SCALE = {"ns": 1e9, "us": 1e6, "ms": 1e3, "s": 1.0}


def fmt(t, b):
    s = _SCALE[b.unit] * t / b.per
    if s >= 100:
        return f"{s:,.0f} {b.unit}"
    if s >= 10:
        return f"{s:.1f} {b.unit}"
    return f"{s:.2f} {b.unit}"


def evaluate(b, t, tb):
    kind, k = b.goal
    if kind == "speedup":
        ratio = tb / t
        return ratio >= k, f"{ratio:,.1f}x faster", f">= {k:g}x faster than {b.baseline_name}"
    if kind == "within":
        ratio = t / tb
        return ratio <= k, f"{ratio:.2f}x the time", f"within {k:g}x of {b.baseline_name}"
    if kind == "max_ms":
        ms = t * 1e3
        rel = f"{tb / t:,.1f}x faster" if tb else ""
        goal = f"<= {k / 1000:g} s" if b.unit == "s" else f"<= {k:g} ms"
        return ms <= k, rel, goal
    raise ValueError(kind)
