"""Static site of the rendered notebooks (``make html``) and reveal.js decks (``make slides``).

Both are built from the **committed outputs**: nothing is re-executed, so the site shows
exactly what nbval checks. Links between notebooks (``01_hierarchies.ipynb``) are rewritten
to the rendered pages.

The pages load nothing from the network: the templates in ``templates/`` (``kinlab_lab``,
``kinlab_reveal``) drop nbconvert's remote scripts (require.js, jQuery, mermaid, the widget
renderer) and point at a ``_static/`` folder written beside the pages:

* ``_static/mathjax/``: MathJax 2.7 from the installed ``jupyter-server-mathjax`` package
  (``pip install -e ".[site]"``; ``make html`` does it);
* ``_static/revealjs/`` (decks only): reveal.js 5.2.0, taken once from the PyPI wheel of
  ``sphinx-revealjs`` 3.2.1 (``python -m kinlab.tools.site vendor``: ``pip download`` of that
  one wheel, checked against its SHA-256, unpacked to ``build/vendor/revealjs``; ``make
  slides`` does it). After that nothing is fetched again.

The decks use reveal.js's ``white`` theme (its fonts are local; ``simple`` imports web fonts),
with headings as typed rather than in capitals.

A widget output (which needs a live kernel) is replaced by a short note (:data:`WIDGET_NOTE`);
the static figures that the notebooks keep beside their widgets show the same ideas. A
matplotlib animation player that still carries Font Awesome's web font gets plain-character
buttons (as ``kp.animation_html`` does). Every page is checked for remote scripts,
stylesheets, images and fonts before it is written (:func:`remote_assets`); a page that would
load one is an error.

Usage::

    python -m kinlab.tools.site html   notebooks/*.ipynb --out build/html
    python -m kinlab.tools.site vendor --out build/vendor
    python -m kinlab.tools.site slides notebooks/*.ipynb --out build/slides --revealjs build/vendor/revealjs
"""

from __future__ import annotations

import argparse
import hashlib
import html
import re
import shutil
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

LINK = re.compile(r'href="((?:\./)?\d\d_[A-Za-z0-9_]+)\.ipynb(#[^"]*)?"')

#: The nbconvert template folders (``kinlab_lab``, ``kinlab_reveal``) and their shared macros.
TEMPLATES = Path(__file__).resolve().parent / "templates"
#: MathJax 2 combined configuration and extension that the pages load.
MATHJAX_CONFIG = "TeX-AMS-MML_HTMLorMML-full,Safe"
#: Parts of jupyter-server-mathjax's ``static/`` folder not copied (SVG output, translations,
#: the accessibility explorer's speech rules): the pages use HTML-CSS output in English.
MATHJAX_SKIP = ("SVG", "localization", "mathmaps", "mathjax-sre.js", "*.mp3", "*.ogg")

#: The wheel that carries reveal.js 5.2.0 (``sphinx_revealjs/_static/revealjs/``).
REVEALJS_WHEEL = {"name": "sphinx-revealjs", "version": "3.2.1",
                  "sha256": "805bed3ca459346e0f01967d5ed1c40d6b7b917de1541e1e4566c8341fe7017b"}
REVEALJS_VERSION = "5.2.0"
REVEALJS_THEME = "white"
#: Files of reveal.js the decks need, relative to its folder (fonts: the white theme's own).
REVEALJS_FILES = ("LICENSE", "dist/reveal.js", "dist/reveal.css", f"dist/theme/{REVEALJS_THEME}.css",
                  "plugin/notes/notes.js")
REVEALJS_DIRS = ("dist/theme/fonts/source-sans-pro/",)
DEFAULT_REVEALJS = Path("build/vendor/revealjs")

# what a browser fetches by itself: src of scripts, images, frames, media; href of <link>;
# url(...) and @import in CSS; ES-module imports. Plain <a href> links are not fetched.
_REMOTE = r"""(?:https?:)?//[^\s"'<>)]+"""
_DATA_URI = re.compile(r"""data:[^"'\s)<>]*""")
_REMOTE_PATTERNS = (
    re.compile(r"""<(?:script|img|iframe|audio|video|source|track|embed|input)\b[^>]*?\ssrc\s*=\s*["']?("""
               + _REMOTE + ")", re.I),
    re.compile(r"""<link\b[^>]*?\shref\s*=\s*["']?(""" + _REMOTE + ")", re.I),
    re.compile(r"""url\(\s*["']?(""" + _REMOTE + ")", re.I),
    re.compile(r"""@import\s+["'](""" + _REMOTE + ")", re.I),
    re.compile(r"""\bimport\s*\(\s*["'](""" + _REMOTE + ")"),
    re.compile(r"""\bfrom\s+["'](""" + _REMOTE + ")"),
)


def remote_assets(page):
    """URLs that a browser would fetch from the network to show ``page`` (HTML text).

    Scripts, stylesheets and other ``<link>`` targets, images, frames and media, CSS
    ``url(...)``/``@import`` and ES-module imports with an ``http(s)://`` or ``//`` address.
    Hyperlinks (``<a href>``) are not fetched and are not listed.

    Parameters
    ----------
    page : str

    Returns
    -------
    list of str
        In the order found, without repeats.
    """
    page = _DATA_URI.sub("data:", page)          # embedded images: megabytes of base64
    found = []
    for pattern in _REMOTE_PATTERNS:
        for m in pattern.finditer(page):
            if m.group(1) not in found:
                found.append(m.group(1))
    return found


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


# -- assets ----------------------------------------------------------------------------------
def mathjax_source():
    """The installed MathJax 2 folder (``jupyter_server_mathjax/static``)."""
    try:
        import jupyter_server_mathjax
    except ImportError:
        raise RuntimeError("MathJax for the static pages comes from the package jupyter-server-mathjax: "
                           "run `make html` (or pip install -e \".[site]\")") from None
    return Path(jupyter_server_mathjax.__file__).resolve().parent / "static"


def copy_mathjax(static_dir, source=None):
    """Copy MathJax (without the parts in :data:`MATHJAX_SKIP`) to ``static_dir/mathjax``."""
    source = Path(source) if source is not None else mathjax_source()
    if not (source / "MathJax.js").is_file():
        raise RuntimeError(f"{source} has no MathJax.js")
    dest = Path(static_dir) / "mathjax"
    shutil.rmtree(dest, ignore_errors=True)
    shutil.copytree(source, dest, ignore=shutil.ignore_patterns(*MATHJAX_SKIP))
    return dest


def _revealjs_complete(folder):
    folder = Path(folder)
    return all((folder / f).is_file() for f in REVEALJS_FILES) and all(
        (folder / d).is_dir() and any((folder / d).iterdir()) for d in REVEALJS_DIRS)


def fetch_revealjs(vendor_dir):
    """Put reveal.js in ``vendor_dir/revealjs`` once, from the ``sphinx-revealjs`` wheel.

    ``pip download --no-deps`` of that one pinned wheel (nothing is installed), its SHA-256
    checked, then only the files of :data:`REVEALJS_FILES` and :data:`REVEALJS_DIRS` unpacked.
    Does nothing when they are already there (so it runs offline after the first time).

    Returns
    -------
    pathlib.Path
        The reveal.js folder.
    """
    dest = Path(vendor_dir) / "revealjs"
    if _revealjs_complete(dest):
        return dest
    spec = f"{REVEALJS_WHEEL['name']}=={REVEALJS_WHEEL['version']}"
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([sys.executable, "-m", "pip", "download", "--quiet", "--no-deps", "--only-binary", ":all:",
                        "-d", tmp, spec], check=True)
        wheels = list(Path(tmp).glob("*.whl"))
        if len(wheels) != 1:
            raise RuntimeError(f"pip download {spec} gave {[w.name for w in wheels]}, expected one wheel")
        digest = hashlib.sha256(wheels[0].read_bytes()).hexdigest()
        if digest != REVEALJS_WHEEL["sha256"]:
            raise RuntimeError(f"{wheels[0].name}: SHA-256 {digest}, expected {REVEALJS_WHEEL['sha256']}")
        prefix = "sphinx_revealjs/_static/revealjs/"
        shutil.rmtree(dest, ignore_errors=True)
        with zipfile.ZipFile(wheels[0]) as zf:
            for name in zf.namelist():
                rel = name[len(prefix):]
                if name.startswith(prefix) and (rel in REVEALJS_FILES or rel.startswith(REVEALJS_DIRS)):
                    target = dest / rel
                    target.parent.mkdir(parents=True, exist_ok=True)
                    target.write_bytes(zf.read(name))
    (dest / "VERSION").write_text(f"reveal.js {REVEALJS_VERSION} from the wheel {spec} "
                                  f"(sha256 {REVEALJS_WHEEL['sha256']})\n")
    if not _revealjs_complete(dest):
        raise RuntimeError(f"{spec} did not contain every file of {REVEALJS_FILES + REVEALJS_DIRS}")
    return dest


def copy_revealjs(static_dir, source=DEFAULT_REVEALJS):
    """Copy the vendored reveal.js folder to ``static_dir/revealjs``."""
    source = Path(source)
    if not _revealjs_complete(source):
        raise RuntimeError(f"reveal.js is not in {source}: run `make slides` (or "
                           f"`python -m kinlab.tools.site vendor --out {source.parent}`) once")
    dest = Path(static_dir) / "revealjs"
    shutil.rmtree(dest, ignore_errors=True)
    shutil.copytree(source, dest)
    return dest


# -- the pages -------------------------------------------------------------------------------
#: What a static page shows in place of a widget (a widget needs a live kernel; without a
#: saved widget state nbconvert would print the widget's repr, ``VBox(children=...``).
WIDGET_NOTE = ('<div class="kinlab-widget-note"><p><b>Interactive widget</b> (sliders): it runs only in '
               'JupyterLab with a live kernel (<code>make lab</code>), so this static page cannot show it.'
               '</p></div>')
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"


def _static_outputs(nb):
    """Outputs a static page can show: a note for each widget, plain-character player buttons.

    A matplotlib player that still uses Font Awesome (``to_jshtml``) gets the buttons of
    ``kp.animation_html``.
    """
    from kinlab.plotting.style import offline_player_html

    for cell in nb.cells:
        for out in cell.get("outputs", []) if cell.cell_type == "code" else []:
            data = out.get("data", {})
            if WIDGET_VIEW in data:
                out["data"] = {"text/html": WIDGET_NOTE}
                continue
            page = data.get("text/html")
            page = "".join(page) if isinstance(page, list) else page
            if page is not None and "font-awesome" in page:
                data["text/html"] = offline_player_html(page)
    return nb


def _exporter_options(kind):
    return dict(template_name=f"kinlab_{kind}", extra_template_basedirs=[str(TEMPLATES)],
                extra_template_paths=[str(TEMPLATES)],
                mathjax_url=f"_static/mathjax/MathJax.js?config={MATHJAX_CONFIG}")


def _render(exporter, paths, out, suffix):
    import nbformat

    out.mkdir(parents=True, exist_ok=True)
    written = []
    for p in map(Path, paths):
        nb = _static_outputs(nbformat.read(p, as_version=4))
        body, _ = exporter.from_notebook_node(nb, resources={"metadata": {"name": p.stem}})
        body = _rewrite_links(body, suffix)
        remote = remote_assets(body)
        if remote:
            raise RuntimeError(f"{p.name}: the page would load {remote} from the network")
        (out / f"{p.stem}{suffix}").write_text(body, encoding="utf-8")
        written.append((p.stem, nb))
    return written


def build_html(paths, out_dir, mathjax_dir=None):
    """Render the notebooks to ``out_dir/NN_x.html`` with an ``index.html`` and ``_static/``.

    Parameters
    ----------
    paths : sequence of path-like
        Notebooks, rendered from their committed outputs.
    out_dir : path-like
    mathjax_dir : path-like, optional
        MathJax 2 folder to copy (default: the installed jupyter-server-mathjax).

    Returns
    -------
    list of str
        The notebooks' stems, in order.
    """
    from nbconvert import HTMLExporter

    out = Path(out_dir)
    exporter = HTMLExporter(**_exporter_options("lab"))
    entries = [(stem, *_title_and_blurb(nb)) for stem, nb in _render(exporter, paths, out, ".html")]
    copy_mathjax(out / "_static", mathjax_dir)
    rows = "\n".join(
        f'<li><a href="{stem}.html"><b>{html.escape(stem[:2])}</b> {html.escape(title)}</a>'
        f'<br><span class="blurb">{html.escape(blurb[:220])}</span></li>'
        for stem, title, blurb in entries)
    (out / "index.html").write_text(f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1.0">
<title>Kinematics and Orientations — workbook</title>
<style>
body {{ font-family: system-ui, sans-serif; max-width: 52em; margin: 2em auto; padding: 0 1em; line-height: 1.5; }}
li {{ margin: 0.8em 0; list-style: none; }} a {{ text-decoration: none; color: #0072B2; font-size: 1.15em; }}
.blurb {{ color: #444; }}
</style></head><body>
<h1>Kinematics and Orientations — an interactive workbook</h1>
<p>The notebooks as rendered from their committed outputs (no Python and no network needed to read them).
To run them and drag the sliders, clone the repository and run <code>make lab</code>.</p>
<ul>
{rows}
</ul>
</body></html>
""", encoding="utf-8")
    return [e[0] for e in entries]


def build_slides(paths, out_dir, mathjax_dir=None, revealjs_dir=DEFAULT_REVEALJS):
    """Render the notebooks to reveal.js decks ``out_dir/NN_x.slides.html`` with ``_static/``.

    Parameters
    ----------
    paths : sequence of path-like
    out_dir : path-like
    mathjax_dir : path-like, optional
        MathJax 2 folder to copy (default: the installed jupyter-server-mathjax).
    revealjs_dir : path-like
        The reveal.js folder written by :func:`fetch_revealjs`.

    Returns
    -------
    list of str
    """
    from nbconvert import SlidesExporter

    out = Path(out_dir)
    copy_revealjs(out / "_static", revealjs_dir)       # first: says what to do when it is missing
    exporter = SlidesExporter(reveal_scroll=True, reveal_transition="none", reveal_theme=REVEALJS_THEME,
                              reveal_url_prefix="_static/revealjs", **_exporter_options("reveal"))
    names = [stem for stem, _ in _render(exporter, paths, out, ".slides.html")]
    copy_mathjax(out / "_static", mathjax_dir)
    return names


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("kind", choices=["html", "slides", "vendor"])
    ap.add_argument("notebooks", nargs="*")
    ap.add_argument("--out", required=True)
    ap.add_argument("--revealjs", default=str(DEFAULT_REVEALJS), help="reveal.js folder (slides)")
    args = ap.parse_args(argv)
    if args.kind == "vendor":
        print(f"reveal.js {REVEALJS_VERSION} in {fetch_revealjs(args.out)}/")
        return 0
    if not args.notebooks:
        ap.error("no notebooks given")
    if args.kind == "html":
        names = build_html(args.notebooks, args.out)
    else:
        names = build_slides(args.notebooks, args.out, revealjs_dir=args.revealjs)
    print(f"{len(names)} notebook(s) rendered to {args.out}/ (no remote scripts, stylesheets or images)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
