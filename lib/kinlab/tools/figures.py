"""A contact sheet of every figure in the notebooks (``make figures``).

Writes each image output of the committed notebooks (PNG, JPEG, animated PNG, and every
frame of the ``to_jshtml`` animations) to ``build/figures/<notebook>/cell<NN>_<k>.png``
and one page, ``build/figures/index.html``, that shows them all, named by notebook and
cell, with the markdown sentence just above each figure (what the figure must show).
Looking at it is part of changing a figure: open the page, or the PNG files directly.

Usage::

    python -m kinlab.tools.figures notebooks/*.ipynb --out build/figures
"""

from __future__ import annotations

import argparse
import base64
import html
import re
import sys
from pathlib import Path

import nbformat

# to_jshtml stores each frame as a JS string, its base64 broken into lines ending in "\"
_FRAME = re.compile(r'"data:image/(png|jpeg);base64,([A-Za-z0-9+/=\\\n]+)"')


def _images(output):
    """``[(extension, bytes, kind)]`` of one output: images and animation frames."""
    data = output.get("data", {})
    out = []
    for mime, ext in (("image/png", "png"), ("image/jpeg", "jpg"), ("image/gif", "gif")):
        if mime in data:
            raw = base64.b64decode(data[mime])
            kind = "animated PNG" if mime == "image/png" and b"acTL" in raw[:4096] else "figure"
            out.append((ext, raw, kind))
    page = data.get("text/html", "")
    if isinstance(page, list):
        page = "".join(page)
    frames = _FRAME.findall(page)
    for k, (fmt, b64) in enumerate(frames):
        out.append(("png" if fmt == "png" else "jpg", base64.b64decode(re.sub(r"[\\\n]", "", b64)),
                    f"animation frame {k + 1} of {len(frames)}"))
    return out


def _context(cells, i):
    """The last markdown paragraph before cell ``i`` (what the figure is meant to show)."""
    for j in range(i - 1, -1, -1):
        if cells[j].cell_type == "markdown":
            paras = [p for p in cells[j].source.strip().split("\n\n") if p.strip()]
            return paras[-1][:400] if paras else ""
    return ""


def collect(paths, out_dir, frames_per_animation=4):
    """Write every figure of ``paths`` under ``out_dir``; return ``[(notebook, cell, file, kind, context)]``."""
    out_dir = Path(out_dir)
    rows = []
    for p in map(Path, paths):
        nb = nbformat.read(p, as_version=4)
        folder = out_dir / p.stem
        folder.mkdir(parents=True, exist_ok=True)
        for i, cell in enumerate(nb.cells):
            if cell.cell_type != "code":
                continue
            k = 0
            for output in cell.get("outputs", []):
                imgs = _images(output)
                frames = [x for x in imgs if x[2].startswith("animation frame")]
                keep = [x for x in imgs if x not in frames]
                if frames:
                    step = max(1, len(frames) // frames_per_animation)
                    keep += frames[::step][:frames_per_animation] + ([frames[-1]] if len(frames) > 1 else [])
                for ext, raw, kind in keep:
                    k += 1
                    f = folder / f"cell{i:02d}_{k}.{ext}"
                    f.write_bytes(raw)
                    rows.append((p.stem, i, f.relative_to(out_dir).as_posix(), kind, _context(nb.cells, i)))
    return rows


def write_index(rows, out_dir):
    """The contact sheet ``index.html`` (relative links only: opens from disk, offline)."""
    parts = ["<!doctype html><meta charset='utf-8'><title>kinlab figures</title>",
             "<style>body{font-family:system-ui,sans-serif;margin:1.5em}figure{display:inline-block;"
             "vertical-align:top;width:46%;margin:0 1% 2em}img{max-width:100%;border:1px solid #ccc}"
             "figcaption{font-size:13px;color:#333}h2{border-bottom:2px solid #0072B2;margin-top:2em}</style>",
             f"<h1>Every figure of the workbook ({len(rows)})</h1>"]
    current = None
    for nb, cell, file, kind, context in rows:
        if nb != current:
            parts.append(f"<h2 id='{nb}'>{html.escape(nb)}</h2>")
            current = nb
        parts.append(f"<figure><img src='{file}' loading='lazy'><figcaption><b>{html.escape(nb)}, cell {cell}"
                     f"</b> ({html.escape(kind)})<br>{html.escape(context)}</figcaption></figure>")
    (Path(out_dir) / "index.html").write_text("\n".join(parts), encoding="utf-8")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("notebooks", nargs="+")
    ap.add_argument("--out", default="build/figures")
    args = ap.parse_args(argv)
    rows = collect(args.notebooks, args.out)
    write_index(rows, args.out)
    print(f"{len(rows)} images from {len(args.notebooks)} notebooks: {args.out}/index.html")
    return 0


if __name__ == "__main__":
    sys.exit(main())
