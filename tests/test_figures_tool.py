"""make figures: every image and animation frame of the notebooks, in one contact sheet."""

from __future__ import annotations

import base64

import matplotlib
import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook, new_output

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.animation import FuncAnimation  # noqa: E402

from kinlab import plotting as kp  # noqa: E402
from kinlab.tools import figures  # noqa: E402


def test_contact_sheet_has_every_figure_and_frame(tmp_path):
    fig, ax = plt.subplots(figsize=(3, 2))
    (ln,) = ax.plot([0, 1], [0, 1])
    anim = FuncAnimation(fig, lambda i: ln.set_ydata([0, i]), frames=6)
    plt.close(fig)
    png = base64.b64encode(kp.animation_png(anim)).decode()
    html = kp.animation_html(anim)
    nb = new_notebook(cells=[new_markdown_cell("The arm after step 3 is bent at the elbow."),
                             new_code_cell("fig", outputs=[new_output("display_data", data={"image/png": png})]),
                             new_code_cell("anim", outputs=[new_output("display_data", data={"text/html": html})])])
    path = tmp_path / "01_test.ipynb"
    nbformat.write(nb, path)
    rows = figures.collect([path], tmp_path / "out", frames_per_animation=2)
    figures.write_index(rows, tmp_path / "out")
    kinds = [r[3] for r in rows]
    assert kinds[0] == "animated PNG" and rows[0][4] == "The arm after step 3 is bent at the elbow."
    assert sum(k.startswith("animation frame") for k in kinds) == 3          # 2 sampled + the last
    page = (tmp_path / "out" / "index.html").read_text()
    assert page.count("<img") == len(rows) and "01_test, cell 1" in page and "http" not in page
    assert all((tmp_path / "out" / r[2]).stat().st_size > 100 for r in rows)
