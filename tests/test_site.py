"""The static site and the slide decks: built from the committed outputs, loading nothing remote."""

import re
from pathlib import Path

import nbformat
import pytest

from kinlab.tools import site

REPO = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((REPO / "notebooks").glob("[0-9][0-9]_*.ipynb"))
WIDGET_MIME = "application/vnd.jupyter.widget-view+json"
# every address the page itself points at for a browser to fetch (not <a href> links)
LOCAL_REF = re.compile(r'<(?:script|img)\b[^>]*?\ssrc="(?!data:)([^"]+)"|<link\b[^>]*?\shref="([^"]+)"')


@pytest.fixture(scope="module")
def fake_assets(tmp_path_factory):
    """Stand-ins for MathJax and reveal.js with the files the templates point at."""
    root = tmp_path_factory.mktemp("assets")
    (root / "mathjax" / "config").mkdir(parents=True)
    (root / "mathjax" / "MathJax.js").write_text("/* MathJax stand-in */")
    for rel in site.REVEALJS_FILES:
        (root / "revealjs" / rel).parent.mkdir(parents=True, exist_ok=True)
        (root / "revealjs" / rel).write_text("/* reveal.js stand-in */")
    for rel in site.REVEALJS_DIRS:
        (root / "revealjs" / rel).mkdir(parents=True, exist_ok=True)
        (root / "revealjs" / rel / "font.woff").write_bytes(b"")
    return root


def _has_widget(path):
    nb = nbformat.read(path, as_version=4)
    return any(WIDGET_MIME in o.get("data", {}) for c in nb.cells if c.cell_type == "code" for o in c.outputs)


def _assert_offline(page, out, name):
    assert site.remote_assets(page) == [], f"{name} loads something from the network"
    for m in LOCAL_REF.finditer(page):
        ref = (m.group(1) or m.group(2)).split("?")[0]
        assert (out / ref).is_file(), f"{name} points at {ref}, which is not in {out}"
    assert "require.js" not in page and "require.min.js" not in page and "mermaid" not in page
    assert "font-awesome" not in page and '<i class="fa' not in page, "a player needs a web font"
    assert 'MathJax.Hub.Config' in page and f"_static/mathjax/MathJax.js?config={site.MATHJAX_CONFIG}" in page


@pytest.mark.classroom   # make test-class: the whole site built
def test_html_site(tmp_path, fake_assets):
    names = site.build_html(NOTEBOOKS, tmp_path, mathjax_dir=fake_assets / "mathjax")
    assert names == [p.stem for p in NOTEBOOKS]
    index = (tmp_path / "index.html").read_text()
    assert "Kinematics and Orientations" in index and site.remote_assets(index) == []
    assert (tmp_path / "_static" / "mathjax" / "MathJax.js").is_file()
    for p in NOTEBOOKS:
        assert f'href="{p.stem}.html"' in index
        page = (tmp_path / f"{p.stem}.html").read_text()
        assert not re.search(r'href="\d\d_[A-Za-z0-9_]+\.ipynb', page), "links must point to the rendered pages"
        assert "data:image/png;base64" in page or "<img" in page or p.stem == "00_start_here"
        _assert_offline(page, tmp_path, p.name)
        # a widget needs a kernel: the page says so instead of leaving an empty (or error) box
        assert WIDGET_MIME not in page
        assert (site.WIDGET_NOTE in page) == _has_widget(p) and "VBox(children" not in page, p.name


@pytest.mark.classroom   # make test-class: the decks built
def test_slides(tmp_path, fake_assets):
    chosen = [p for p in NOTEBOOKS if p.stem[:2] in ("00", "07")]
    names = site.build_slides(chosen, tmp_path, mathjax_dir=fake_assets / "mathjax",
                              revealjs_dir=fake_assets / "revealjs")
    assert names == [p.stem for p in chosen]
    for p in chosen:
        deck = (tmp_path / f"{p.stem}.slides.html").read_text()
        assert 'class="reveal"' in deck and deck.count("<section") >= 5
        _assert_offline(deck, tmp_path, p.name)
        assert "Reveal.initialize" in deck and "require(" not in deck and "jquery" not in deck.lower()
        assert f"_static/revealjs/dist/theme/{site.REVEALJS_THEME}.css" in deck
        assert WIDGET_MIME not in deck and (site.WIDGET_NOTE in deck) == _has_widget(p)


def test_remote_assets_finds_what_a_browser_would_fetch():
    page = ('<script src="https://cdn.example/a.js"></script>'
            '<link rel="stylesheet" href="//cdn.example/b.css">'
            '<style>@import url(http://fonts.example/c.css); .x { background: url("https://e.example/d.png") }</style>'
            '<script type="module">const m = await import("https://esm.example/e.mjs");</script>'
            "<img alt='x' src='https://img.example/f.png'>"
            '<a href="https://mocap.cs.cmu.edu">a link is only followed when clicked</a>'
            '<img src="data:image/png;base64,iVBORw0KGgo//8=">'
            '<script src="_static/mathjax/MathJax.js?config=x"></script>')
    assert site.remote_assets(page) == ["https://cdn.example/a.js", "https://img.example/f.png",
                                        "//cdn.example/b.css", "http://fonts.example/c.css",
                                        "https://e.example/d.png", "https://esm.example/e.mjs"]
    assert site.remote_assets('<p>see https://example.org</p><a href="https://example.org">x</a>') == []


def _notebook(tmp_path, cells, name="01_tiny.ipynb"):
    nb = nbformat.v4.new_notebook(cells=cells)
    path = tmp_path / name
    nbformat.write(nb, path)
    return path


def test_a_remote_image_in_a_notebook_is_refused(tmp_path, fake_assets):
    path = _notebook(tmp_path, [nbformat.v4.new_markdown_cell("# Tiny\n\n![logo](https://example.org/logo.png)")])
    with pytest.raises(RuntimeError, match=r"01_tiny.ipynb: the page would load \['https://example.org/logo.png'\]"):
        site.build_html([path], tmp_path / "out", mathjax_dir=fake_assets / "mathjax")


def test_font_awesome_player_gets_plain_buttons(tmp_path, fake_assets):
    import matplotlib.pyplot as plt
    from matplotlib.animation import FuncAnimation

    fig, ax = plt.subplots(figsize=(1, 1), dpi=20)
    (line,) = ax.plot([0, 1], [0, 1])
    anim = FuncAnimation(fig, lambda i: line.set_ydata([0, i]), frames=2)
    player = anim.to_jshtml()                  # matplotlib's own player: Font Awesome icons
    plt.close(fig)
    assert "font-awesome" in player
    code = nbformat.v4.new_code_cell("anim", execution_count=1, outputs=[nbformat.v4.new_output(
        "execute_result", data={"text/html": player, "text/plain": "<IPython.core.display.HTML object>"},
        execution_count=1)])
    path = _notebook(tmp_path, [nbformat.v4.new_markdown_cell("# Tiny"), code])
    site.build_html([path], tmp_path / "out", mathjax_dir=fake_assets / "mathjax")
    page = (tmp_path / "out" / "01_tiny.html").read_text()
    assert "font-awesome" not in page and '<i class="fa' not in page
    assert "\u25b6" in page or "&#x25B6;" in page, "the play button is a plain character"


def test_missing_revealjs_says_what_to_run(tmp_path):
    with pytest.raises(RuntimeError, match="make slides"):
        site.build_slides(NOTEBOOKS[:1], tmp_path / "out", revealjs_dir=tmp_path / "nowhere")


def test_vendor_does_not_fetch_again(tmp_path, fake_assets, monkeypatch):
    import shutil

    shutil.copytree(fake_assets / "revealjs", tmp_path / "revealjs")

    def no_network(*args, **kwargs):
        raise AssertionError("fetched although reveal.js is already there")

    monkeypatch.setattr(site.subprocess, "run", no_network)
    assert site.fetch_revealjs(tmp_path) == tmp_path / "revealjs"


def test_templates_are_package_data():
    try:
        import tomllib
    except ModuleNotFoundError:  # Python 3.10: the `test` extra installs tomli there
        import tomli as tomllib

    data = tomllib.loads((REPO / "pyproject.toml").read_text())["tool"]["setuptools"]["package-data"]["kinlab"]
    shipped = {p for pattern in data for p in (REPO / "lib" / "kinlab").glob(pattern)}
    templates = {p for p in site.TEMPLATES.rglob("*") if p.is_file()}
    assert templates and templates <= shipped, sorted(map(str, templates - shipped))


def test_real_mathjax_is_copied_without_the_unused_parts(tmp_path):
    pytest.importorskip("jupyter_server_mathjax")
    dest = site.copy_mathjax(tmp_path)
    for rel in ("MathJax.js", "config/TeX-AMS-MML_HTMLorMML-full.js", "config/Safe.js", "extensions/Safe.js",
                "jax/output/HTML-CSS/fonts/STIX-Web/fontdata.js", "jax/element/mml/optable/BasicLatin.js"):
        assert (dest / rel).is_file(), rel
    assert list((dest / "fonts" / "HTML-CSS" / "STIX-Web" / "woff").glob("*.woff"))
    assert not (dest / "jax" / "output" / "SVG").exists() and not (dest / "localization").exists()
