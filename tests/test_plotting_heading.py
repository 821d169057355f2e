"""Figures of notebook 10 and the animation helpers: what each draws, units, offline players."""

from __future__ import annotations

import io
import re

import matplotlib
import numpy as np
import pytest
from PIL import Image

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.animation import FuncAnimation  # noqa: E402

from kinlab import heading as H  # noqa: E402
from kinlab import mocap  # noqa: E402
from kinlab import notebook as nb  # noqa: E402
from kinlab import plotting as kp  # noqa: E402

U = mocap.CMU_METRES_PER_UNIT


@pytest.fixture(scope="module")
def walk():
    skel, m = mocap.cmu_clip("07_05")
    return skel, m.select(slice(0, 120))


def _tiny_animation(n=4):
    fig, ax = plt.subplots(figsize=(6, 4))
    (line,) = ax.plot([0, 1], [0, 0])
    ax.set(xlabel="x [m]", ylabel="y [m]")
    anim = FuncAnimation(fig, lambda i: line.set_ydata([0, i]), frames=n, interval=250)
    plt.close(fig)
    return anim


def test_animation_png_plays_without_a_script():
    data = kp.animation_png(_tiny_animation(5))
    im = Image.open(io.BytesIO(data))
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and b"acTL" in data[:4096]        # an animated PNG
    assert im.n_frames == 5 and im.size == (600, 400) and im.info["duration"] == 250
    frames = []
    for k in range(im.n_frames):
        im.seek(k)
        frames.append(np.asarray(im.convert("RGB")).copy())
    assert not np.array_equal(frames[0], frames[-1])                            # it moves


def test_animation_html_needs_no_web_font():
    html = kp.animation_html(_tiny_animation())
    assert "font-awesome" not in html and not re.search(r"https?://", html)
    assert "fa-" not in html and "&#x25B6;" in html                            # play drawn as a character


def test_ry_fold_marks_the_peak():
    t = np.linspace(0, 5, 200)
    heading = np.linspace(0, 120, 200)
    ry = np.where(heading < 90, heading, 180 - heading)
    fig, axes = kp.subplots(2, 1)
    t_peak = kp.plot_ry_fold(axes, t, heading, np.zeros(200), ry, np.zeros(200))
    assert abs(t_peak - t[np.argmax(ry)]) < 1e-12
    assert axes[0].get_ylabel() == "angle [deg]" and axes[1].get_xlabel() == "time [s]"
    assert "$RY$" in axes[0].get_title() and axes[0].get_legend() is not None
    plt.close(fig)


def test_reanimation_top_view_keeps_shared_starts_visible(walk):
    skel, m = walk
    pos, G = mocap.root_transform(skel, m)
    yaw = H.twist_yaw(G)
    fig, ax = kp.subplots()
    kp.plot_reanimation_top_view(ax, [("a", pos, yaw, {}), ("b", pos, yaw, {}), ("c", pos + 500, yaw, {})], scale=U)
    dots = [ln for ln in ax.lines if ln.get_marker() == "o" and len(ln.get_xdata()) == 1]
    sizes = [d.get_markersize() for d in dots]
    assert sizes[:3] == [14, 9, 14]                         # b's start is a ring inside a's; c's has its own
    assert ax.yaxis_inverted() and ax.get_xlabel() == "x [m]"
    plt.close(fig)


def test_two_clips_animation(walk):
    skel, m = walk
    fk = mocap.forward_kinematics(skel, m)
    anim = kp.animate_two_clips(fk, fk.moved(1.0, (20.0, 0.0)), frames=range(0, 120, 40), scale=U, title="t")
    im = Image.open(io.BytesIO(kp.animation_png(anim)))
    assert im.n_frames == 3 and im.size[0] >= 600


def test_heading_sweeps_and_step_frames():
    x = np.linspace(0, 360, 73)
    fig, (a, b, c) = kp.subplots(1, 3)
    kp.plot_heading_sweeps(a, x, {"jumps": np.where(x < 180, 0.5, -2.6)}, singular=(180,), true=30)
    ys = a.lines[0].get_ydata()
    assert np.isnan(ys).sum() == 1                          # no vertical line drawn at the jump
    kp.plot_step_frames((b, c), x[1:], np.ones((72, 2)), np.zeros((72, 2)))
    assert b.get_ylabel() == "root velocity [m/s]" and c.get_legend() is not None
    plt.close(fig)


def test_uses_your_skips_only_unfinished_work(capsys):
    with nb.uses_your("Exercise 9"):
        raise NotImplementedError
    assert "Exercise 9: not implemented yet" in capsys.readouterr().out
    with nb.uses_your("Exercise 9"):
        undefined_name  # noqa: B018, F821 - after a skip, a missing result is expected
    assert "not implemented yet" in capsys.readouterr().out
    with pytest.raises(ZeroDivisionError):
        with nb.uses_your("Exercise 9"):
            _ = 1 / 0
