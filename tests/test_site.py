"""The static site and the slide decks are built from the committed outputs."""

import re
from pathlib import Path

from kinlab.tools import site

REPO = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((REPO / "notebooks").glob("[0-9][0-9]_*.ipynb"))


def test_html_site(tmp_path):
    names = site.build_html(NOTEBOOKS, tmp_path)
    assert names == [p.stem for p in NOTEBOOKS]
    index = (tmp_path / "index.html").read_text()
    for p in NOTEBOOKS:
        assert f'href="{p.stem}.html"' in index
        page = (tmp_path / f"{p.stem}.html").read_text()
        assert not re.search(r'href="\d\d_[A-Za-z0-9_]+\.ipynb', page), "links must point to the rendered pages"
        assert "data:image/png;base64" in page or "<img" in page or p.stem == "00_start_here"
    assert "Kinematics and Orientations" in index


def test_slides(tmp_path):
    names = site.build_slides(NOTEBOOKS[:1], tmp_path)
    deck = (tmp_path / f"{names[0]}.slides.html").read_text()
    assert 'class="reveal"' in deck
    assert deck.count("<section") >= 5
