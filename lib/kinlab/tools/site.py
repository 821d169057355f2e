"""Static site of the rendered notebooks (``make html``) and reveal.js decks (``make slides``).

Both are built from the **committed outputs**: nothing is re-executed, so the site shows
exactly what nbval checks. Links between notebooks (``01_hierarchies.ipynb``) are rewritten
to the rendered pages. The pages need only a browser; formulas are typeset by MathJax
and the decks use reveal.js, both loaded from a CDN (so they need a network connection;
without one the text and figures still show, formulas as LaTeX source).

Usage::

    python -m kinlab.tools.site html   notebooks/*.ipynb --out build/html
    python -m kinlab.tools.site slides notebooks/*.ipynb --out build/slides
"""

from __future__ import annotations

import argparse
import html
import re
import sys
from pathlib import Path

LINK = re.compile(r'href="((?:\./)?\d\d_[A-Za-z0-9_]+)\.ipynb(#[^"]*)?"')


def _title_and_blurb(nb):
    first = next((c for c in nb.cells if c.cell_type == "markdown"), None)
    if first is None:
        return "untitled", ""
    lines = [ln.strip() for ln in first.source.splitlines()]
    title = next((ln[2:] for ln in lines if ln.startswith("# ")), "untitled")
    blurb = ""
    for ln in lines[1:]:
        if ln and not ln.startswith("#") and not ln.startswith("**"):
            blurb = ln
            break
    return title, blurb


def _rewrite_links(body, suffix):
    return LINK.sub(lambda m: f'href="{m.group(1)}{suffix}{m.group(2) or ""}"', body)


def build_html(paths, out_dir):
    import nbformat
    from nbconvert import HTMLExporter

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    exporter = HTMLExporter(template_name="lab")
    entries = []
    for p in map(Path, paths):
        nb = nbformat.read(p, as_version=4)
        body, _ = exporter.from_notebook_node(nb, resources={"metadata": {"name": p.stem}})
        (out / f"{p.stem}.html").write_text(_rewrite_links(body, ".html"), encoding="utf-8")
        entries.append((p.stem, *_title_and_blurb(nb)))
    rows = "\n".join(
        f'<li><a href="{stem}.html"><b>{html.escape(stem[:2])}</b> {html.escape(title)}</a>'
        f'<br><span class="blurb">{html.escape(blurb[:220])}</span></li>'
        for stem, title, blurb in entries)
    (out / "index.html").write_text(f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<title>Kinematics and Orientations — workbook</title>
<style>
body {{ font-family: system-ui, sans-serif; max-width: 52em; margin: 2em auto; padding: 0 1em; line-height: 1.5; }}
li {{ margin: 0.8em 0; list-style: none; }} a {{ text-decoration: none; color: #0072B2; font-size: 1.15em; }}
.blurb {{ color: #444; }}
</style></head><body>
<h1>Kinematics and Orientations — an interactive workbook</h1>
<p>The notebooks as rendered from their committed outputs (no Python needed to read them). To run them and
drag the sliders, clone the repository and run <code>make lab</code>.</p>
<ul>
{rows}
</ul>
</body></html>
""", encoding="utf-8")
    return [e[0] for e in entries]


def build_slides(paths, out_dir):
    import nbformat
    from nbconvert import SlidesExporter

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    exporter = SlidesExporter(reveal_scroll=True, reveal_transition="none", reveal_theme="simple")
    names = []
    for p in map(Path, paths):
        nb = nbformat.read(p, as_version=4)
        body, _ = exporter.from_notebook_node(nb, resources={"metadata": {"name": p.stem}})
        (out / f"{p.stem}.slides.html").write_text(_rewrite_links(body, ".slides.html"), encoding="utf-8")
        names.append(p.stem)
    return names


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("kind", choices=["html", "slides"])
    ap.add_argument("notebooks", nargs="+")
    ap.add_argument("--out", required=True)
    args = ap.parse_args(argv)
    names = (build_html if args.kind == "html" else build_slides)(args.notebooks, args.out)
    print(f"{len(names)} notebook(s) rendered to {args.out}/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
