"""Run every benchmark (``make bench``) and print one table.

    python benchmarks/run.py [--only SUBSTRING] [--markdown FILE]
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import platform
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from _harness import evaluate, fmt, median_time  # noqa: E402


def machine():
    cpu = platform.processor() or platform.machine()
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    import numpy

    return (f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()},"
            f" NumPy {numpy.__version__}")


def load_cases(only=None):
    for path in sorted(HERE.glob("bench_*.py")):
        spec = importlib.util.spec_from_file_location(path.stem, path)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        for b in mod.cases():
            if only is None or only.lower() in b.name.lower():
                yield b


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--only")
    ap.add_argument("--markdown")
    args = ap.parse_args(argv)
    rows = []
    header = "| benchmark | kinlab | baseline | baseline time | ratio | goal | met |"
    print(f"Machine: {machine()}\n")
    print(header)
    print("|---|---|---|---|---|---|---|")
    for b in load_cases(args.only):
        t = median_time(b.run, repeat=b.repeat, warmup=b.warmup)
        tb = median_time(b.baseline, repeat=b.repeat, warmup=b.warmup) * b.baseline_scale if b.baseline else None
        ok, ratio, goal = evaluate(b, t, tb)
        row = (f"| {b.name} | {fmt(t, b)} | {b.baseline_name or '-'} | "
               f"{fmt(tb, b) if tb else '-'} | {ratio} | {goal} | {'yes' if ok else 'NO'} |")
        print(row, flush=True)
        rows.append(row)
    if args.markdown:
        Path(args.markdown).write_text(
            f"Machine: {machine()}\n\n{header}\n|---|---|---|---|---|---|---|\n" + "\n".join(rows) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
