"""The notebook-10/11 figures draw what they are given (artists checked, not pixels)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from kinlab import metrics as M
from kinlab import plotting as kp


def test_plot_floor_path_arrows_follow_the_heading():
    fig, ax = plt.subplots()
    t = np.linspace(0, 1, 50)
    xz = np.column_stack([t, 2 * t])
    yaw = np.full(50, 0.4)
    ln = kp.plot_floor_path(ax, xz, yaw, label="p", every=10, scale=2.0, units="m", title="T")
    assert np.allclose(ln.get_xdata(), 2 * t) and np.allclose(ln.get_ydata(), 4 * t)
    q = [c for c in ax.collections if hasattr(c, "U")][0]
    assert len(q.U) == 5 and np.allclose(np.arctan2(q.U, q.V), 0.4)
    assert ax.yaxis_inverted() and ax.get_title() == "T" and ax.get_ylabel() == "z [m]"
    plt.close(fig)


def test_plot_distance_matrix_and_candidates():
    D = np.random.default_rng(0).uniform(size=(30, 20))
    c = M.transition_candidates(D, 0.2, radius=2)
    fig, ax = plt.subplots()
    im = kp.plot_distance_matrix(ax, D, candidates=c, fps=10.0, a_name="walk", b_name="jog")
    assert np.array_equal(im.get_array(), D)
    marks = ax.lines[0]
    assert np.allclose(marks.get_xdata(), c.j[:30] / 10.0) and np.allclose(marks.get_ydata(), c.i[:30] / 10.0)
    assert ax.get_xlabel() == "jog [s]" and ax.get_ylabel() == "walk [s]"
    plt.close(fig)


def test_plot_contacts():
    c = np.zeros((40, 2), dtype=bool)
    c[5:15, 0] = True
    c[20:30, 1] = True
    fig, ax = plt.subplots()
    kp.plot_contacts(ax, c, fps=10.0)
    assert len(ax.collections) == 2 and ax.get_xlim() == (0.0, 4.0)
    plt.close(fig)


def test_distance_matrix_true_aspect_marks_and_legends():
    D = np.random.default_rng(1).uniform(size=(48, 12))          # 4 s of one clip against 1 s of another
    c = M.transition_candidates(D, 0.3, radius=2)
    fig, axes = plt.subplots(1, 2)
    im = kp.plot_distance_matrix(axes[0], D, candidates=c, fps=12.0, label="[m²]", colorbar="below", legend="figure")
    assert axes[0].get_aspect() == 1.0                            # one second as long across as down
    x0, x1, y0, y1 = im.get_extent()
    assert np.isclose(abs(y0 - y1) / abs(x1 - x0), 4.0)
    star = [ln for ln in axes[0].lines if ln.get_marker() == "*"][0]
    assert np.allclose(star.get_xdata(), c.j[0] / 12.0) and star.get_markerfacecolor() == "white"
    rings = [ln for ln in axes[0].lines if ln.get_marker() == "o"]
    assert {ln.get_markeredgecolor() for ln in rings} == {"white", kp.COLORS["black"]}   # visible on any colour
    assert len(fig.legends) == 1 and axes[0].get_legend() is None
    cbar = im.colorbar
    assert cbar.orientation == "horizontal" and cbar.ax.get_xlabel() == "[m²]"
    kp.plot_distance_matrix(axes[1], D, candidates=c, equal=False, legend="below")
    assert axes[1].get_aspect() == "auto" and axes[1].get_legend() is not None
    plt.close(fig)
