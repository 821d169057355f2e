"""The static site (``make html``) and the decks (``make slides``) in Chromium, network cut off.

Every request that is not ``file://``, ``data:``, ``blob:``, ``about:`` or to this machine is
aborted and recorded, and each test asserts that there was none (not just that the page
survived). Also checked: formulas typeset by MathJax with no TeX source or MathJax error left
in the rendered text, every image decoded, no missing local file, no script error, widget
outputs shown as a note, the matplotlib player's buttons there and the player advancing, the
animated PNG decoding, reveal.js running. ``make test-browser`` builds the pages first.
"""

from __future__ import annotations

import base64
import json
import re
import warnings
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SITE = REPO / "build" / "html"
DECKS = REPO / "build" / "slides"
SHOTS = REPO / "build" / "browser"
NOTEBOOKS = sorted((REPO / "notebooks").glob("[0-9][0-9]_*.ipynb"))
LOCAL = ("file://", "data:", "blob:", "about:", "http://127.0.0.1", "http://localhost", "http://[::1]")
WIDGET_MIME = "application/vnd.jupyter.widget-view+json"
IGNORED_MISSING = "/_static/mathjax/fonts/HTML-CSS/TeX/otf/"

MATHJAX_DONE = "() => new Promise(r => window.MathJax ? MathJax.Hub.Queue(() => r(true)) : r(false))"
# TeX source or a MathJax error that a reader would see in the rendered text
RAW_TEX = r"\$[^$\n]{1,80}\$|\\begin\{|\\frac|\\mathbf|\\left[(\[]|\\sqrt"
PAGE_STATE = """(rawTex) => {
  const text = Array.from(document.querySelectorAll(
      '.jp-RenderedMarkdown, .jp-RenderedLatex, .jp-RenderedHTMLCommon'))
      .filter(e => e.getClientRects().length > 0)       // shown (a deck shows one slide at a time)
      .map(e => e.innerText).join('\\n');
  return {
    math: document.querySelectorAll('.MathJax, .MathJax_CHTML, mjx-container').length,
    mathErrors: document.querySelectorAll('.MathJax_Error, .merror').length,
    rawTex: (text.match(new RegExp(rawTex, 'g')) || []).slice(0, 5),
    images: document.images.length,
    broken: Array.from(document.images).filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.src.slice(0, 60)),
    notes: document.querySelectorAll('.kinlab-widget-note').length,
    body: document.body.innerText,
  };
}"""


def _notebook(stem):
    return json.loads((REPO / "notebooks" / f"{stem}.ipynb").read_text())


def _count_widgets(nb):
    return sum(WIDGET_MIME in o.get("data", {}) for c in nb["cells"] if c["cell_type"] == "code"
               for o in c.get("outputs", []))


def _has_math(nb):
    md = "".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "markdown")
    latex = any("text/latex" in o.get("data", {}) for c in nb["cells"] if c["cell_type"] == "code"
                for o in c.get("outputs", []))
    return latex or re.search(r"\$[^$]+\$", md) is not None


@pytest.fixture(scope="module")
def built():
    """The pages from `make html` / `make slides` (built here when missing)."""
    from kinlab.tools import site

    if not (SITE / "index.html").exists():
        site.build_html(NOTEBOOKS, SITE)
    if not list(DECKS.glob("*.slides.html")):
        site.build_slides(NOTEBOOKS, DECKS)
    return SITE, DECKS


class Offline:
    """A page whose non-local requests are aborted and recorded."""

    def __init__(self, browser):
        self.page = browser.new_page()
        self.blocked, self.missing, self.errors = [], [], []
        self.page.route("**/*", self._route)
        self.page.on("request", lambda r: r.url.startswith(LOCAL) or self._block(r.url))
        self.page.on("websocket", lambda ws: self._block(ws.url))
        # any failed request is a missing file, except two that MathJax makes by design: its font
        # probe (about:blank), and the TeX fonts that the hidden MathML for screen readers names
        # for \mathbb & co (jupyter-server-mathjax ships the STIX-Web fonts the formulas use)
        self.page.on("requestfailed", lambda r: r.url.startswith("about:") or IGNORED_MISSING in r.url
                     or self.missing.append(r.url[:120]))
        self.page.on("pageerror", lambda e: self.errors.append(str(e)[:300]))

    def _block(self, url):
        if url not in self.blocked:
            self.blocked.append(url)

    def _route(self, route):
        url = route.request.url
        if url.startswith(LOCAL):
            route.continue_()
        else:
            self._block(url)
            route.abort()

    def open(self, path):
        self.page.goto(path.as_uri())
        self.page.wait_for_load_state("load")
        return self.page.evaluate(MATHJAX_DONE)

    def assert_clean(self, name):
        assert self.blocked == [], f"{name} asked the network for {self.blocked}"
        assert self.missing == [], f"{name}: local files failed to load: {self.missing}"
        assert self.errors == [], f"{name}: script errors {self.errors}"


@pytest.fixture
def offline(browser):
    page = Offline(browser)
    yield page
    page.page.close()


def test_index_offline(built, offline):
    site_dir, _ = built
    offline.open(site_dir / "index.html")
    links = offline.page.eval_on_selector_all("a[href$='.html']", "els => els.map(a => a.getAttribute('href'))")
    assert links == [f"{p.stem}.html" for p in NOTEBOOKS]
    offline.page.click(f"a[href='{links[0]}']")
    offline.page.wait_for_load_state("load")
    assert offline.page.url.endswith(links[0]) and offline.page.inner_text("h1").strip()
    offline.assert_clean("index.html")


@pytest.mark.parametrize("stem", [p.stem for p in NOTEBOOKS])
def test_page_offline(built, offline, stem):
    site_dir, _ = built
    assert offline.open(site_dir / f"{stem}.html"), "MathJax did not load"
    state = offline.page.evaluate(PAGE_STATE, RAW_TEX)
    nb = _notebook(stem)
    if _has_math(nb):
        assert state["math"] > 0, "no formula was typeset"
    assert state["mathErrors"] == 0, "MathJax could not typeset a formula"
    assert state["rawTex"] == [], f"TeX source left in the page: {state['rawTex']}"
    assert state["broken"] == [], f"images that did not load: {state['broken']}"
    assert state["notes"] == _count_widgets(nb), "each widget output is replaced by a note"
    assert "Error displaying widget" not in state["body"] and "VBox(children" not in state["body"]
    offline.page.screenshot(path=str(SHOTS / f"static-{stem}.png"))
    offline.assert_clean(f"{stem}.html")
    print(f"{stem}.html offline: {state['math']} formulas, {state['images']} images, {state['notes']} widget notes",
          flush=True)


# a button label drawn in the fallback "missing glyph" box looks like a private-use character
MISSING_GLYPHS = """(btns) => {
  const c = document.createElement('canvas'); c.width = 60; c.height = 40;
  const g = c.getContext('2d');
  const ink = (s, font) => { g.clearRect(0, 0, 60, 40); g.font = font; g.fillText(s, 5, 30);
                             return c.toDataURL(); };
  return btns.map(b => {
    const font = getComputedStyle(b).fontSize + ' ' + getComputedStyle(b).fontFamily;
    const tofu = ink('\\uE000', font);
    return Array.from(b.textContent.trim()).filter(ch => !'|\\uFE0E'.includes(ch) && ink(ch, font) === tofu);
  });
}"""


def _player_page(site_dir):
    """A page with a matplotlib player: the first notebook page that has one, else one written here.

    The notebooks now show their animations as animated PNGs; ``kp.animation_html`` (and
    ``site.py``'s rewrite of any ``to_jshtml`` player) must still work offline, so when no
    page has a player, the arm-construction animation of notebook 01 is put on a page of its own.
    """
    for p in sorted(site_dir.glob("[0-9]*.html")):
        if "anim-buttons" in p.read_text():
            return p
    import matplotlib

    matplotlib.use("Agg")
    import numpy as np

    import kinlab.plotting as kp

    anim = kp.arm_steps_animation(np.array([1.0, 0.5]), np.deg2rad(40.0), np.deg2rad(60.0), frames_per_step=2)
    page = SHOTS / "player.html"
    SHOTS.mkdir(parents=True, exist_ok=True)
    page.write_text(f"<!DOCTYPE html><html><body>{kp.animation_html(anim)}</body></html>")
    return page


def test_animation_player_advances_offline(built, offline):
    site_dir, _ = built
    page = _player_page(site_dir)
    stems = [page.stem]
    offline.open(page)
    player = offline.page.locator(".animation").first
    player.scroll_into_view_if_needed()
    frame = player.locator("img").first
    buttons = player.locator(".anim-buttons button")
    labels = [t.strip() for t in buttons.all_inner_texts()]
    assert len(labels) >= 7 and all(labels), f"player buttons without a label: {labels}"
    assert all(buttons.nth(i).bounding_box()["width"] > 10 for i in range(buttons.count()))
    missing = offline.page.evaluate(MISSING_GLYPHS, buttons.element_handles())
    if any(missing):
        warnings.warn(f"player buttons drawn as missing-glyph boxes in this browser's fonts: "
                      f"{[(lab, m) for lab, m in zip(labels, missing) if m]}", stacklevel=1)
    first = frame.get_attribute("src")
    player.locator("button[onclick$='next_frame()']").click()
    offline.page.wait_for_function("([img, src]) => img.src !== src", arg=[frame.element_handle(), first])
    stepped = frame.get_attribute("src")
    player.locator("button[onclick$='play_animation()']").click()
    offline.page.wait_for_function("([img, src]) => img.src !== src", arg=[frame.element_handle(), stepped])
    player.locator("button[onclick$='pause_animation()']").click()
    player.screenshot(path=str(SHOTS / f"static-{stems[0]}-player.png"))
    offline.assert_clean(f"{stems[0]}.html player")
    print(f"{stems[0]}.html: the player steps and plays offline; buttons {labels}", flush=True)


def _is_animated_png(data):
    """An ``acTL`` chunk before the first ``IDAT``, walking the chunks (a palette comes first)."""
    at = 8
    while at + 8 <= len(data):
        length, kind = int.from_bytes(data[at:at + 4], "big"), data[at + 4:at + 8]
        if kind == b"acTL":
            return True
        if kind in (b"IDAT", b"IEND"):
            return False
        at += 12 + length
    return False


def _animated_pngs(page_file):
    """How many embedded PNGs of a page are animated."""
    found = re.findall(r'src="data:image/png;base64,([A-Za-z0-9+/=]+)"', page_file.read_text())
    return sum(_is_animated_png(base64.b64decode(b64)) for b64 in found)


def test_animated_png_decodes(built, offline):
    site_dir, _ = built
    found = {p.stem: n for p in sorted(site_dir.glob("[0-9]*.html")) if (n := _animated_pngs(p))}
    assert found, "no page has an animated PNG (notebook 10 had one)"
    for stem in found:
        offline.open(site_dir / f"{stem}.html")
        assert offline.page.evaluate("() => Promise.all(Array.from(document.images).map(i => i.decode()))"
                                     ".then(() => Array.from(document.images).every(i => i.naturalWidth > 0))")
    offline.assert_clean("pages with animated PNGs")
    print(f"animated PNGs decode offline: {found}", flush=True)


# sub-slides of the shown slide that are taller than the deck but do not scroll
CUT_OFF = """() => {
  const h = document.querySelector('.reveal').clientHeight * 0.95;
  return Array.from(document.querySelectorAll('section.present > section.present'))
      .filter(s => s.scrollHeight > h && !['auto', 'scroll'].includes(getComputedStyle(s).overflowY)).length;
}"""

# decks: widgets (00), the player and a skeleton (03), formulas (07), the animated PNG (10);
# every other deck is checked for remote assets as text when `make slides` writes it
DECK_STEMS = [p.stem for p in NOTEBOOKS if p.stem[:2] in ("00", "03", "07", "10")]


@pytest.mark.parametrize("stem", DECK_STEMS)
def test_deck_offline(built, offline, stem):
    _, deck_dir = built
    assert offline.open(deck_dir / f"{stem}.slides.html"), "MathJax did not load"
    offline.page.wait_for_function("() => window.Reveal && Reveal.isReady()", timeout=20_000)
    total = offline.page.evaluate("() => Reveal.getTotalSlides()")
    assert total >= 5
    first = offline.page.evaluate("() => Reveal.getCurrentSlide().querySelectorAll('.MathJax').length")
    offline.page.keyboard.press("ArrowRight")
    offline.page.wait_for_function("() => Reveal.getIndices().h === 1")
    state = offline.page.evaluate(PAGE_STATE, RAW_TEX)
    nb = _notebook(stem)
    if stem.startswith("07"):
        assert first > 0, "the title slide's formulas were not typeset"
    if _has_math(nb):
        assert state["math"] > 0
    assert state["mathErrors"] == 0 and state["rawTex"] == [], state["rawTex"]
    assert state["broken"] == [], f"images that did not load: {state['broken']}"
    assert state["notes"] == _count_widgets(nb)
    assert offline.page.evaluate(CUT_OFF) == 0, "a slide taller than the deck is cut off instead of scrolling"
    offline.page.screenshot(path=str(SHOTS / f"deck-{stem}.png"))
    offline.assert_clean(f"{stem}.slides.html")
    print(f"{stem}.slides.html offline: {total} slides, {state['math']} formulas, {state['images']} images",
          flush=True)
