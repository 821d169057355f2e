"""kinlab.plotting.blit: frames drawn by blitting equal full redraws; APNGs carry every frame."""

import io

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from PIL import Image

from kinlab import plotting as kp


def _figure():
    fig = Figure(figsize=(4, 3), dpi=100, layout="constrained")
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    ax.set(xlim=(0, 1), ylim=(0, 1), xlabel="x [m]", title="static title")
    (line,) = ax.plot([], [], "o-", color="k")
    label = ax.text(0.5, 0.9, "", ha="center")
    return fig, line, label


def test_blitted_frames_equal_a_full_redraw():
    fig, line, label = _figure()
    rec = kp.BlitRecorder(fig, [line, label])
    for k in range(3):
        line.set_data([0.1, 0.2 + 0.3 * k], [0.5, 0.2 * k])
        label.set_text(f"frame {k}")
        blit = np.asarray(rec.frame())
    fig.canvas.draw()
    full = np.asarray(Image.frombuffer("RGBA", fig.canvas.get_width_height(), bytes(fig.canvas.buffer_rgba()),
                                       "raw", "RGBA", 0, 1).convert("RGB"))
    assert blit.shape == full.shape
    assert np.mean(np.any(blit != full, axis=-1)) < 0.005        # anti-aliasing where artists overlap at most


def test_layout_is_frozen_with_the_dynamic_artists_visible():
    fig, line, label = _figure()
    rec = kp.BlitRecorder(fig, [line, label])
    rec.frame()
    pos = fig.axes[0].get_position().bounds
    label.set_text("a much longer text than before")
    rec.frame()
    assert fig.axes[0].get_position().bounds == pos              # the background stays valid


def test_apng_bytes_has_every_frame_and_the_durations():
    frames = [Image.new("RGB", (20, 10), (k * 40, 0, 255 - k * 40)) for k in range(5)]
    data = kp.apng_bytes(frames, duration=[100, 100, 100, 100, 700])
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    im = Image.open(io.BytesIO(data))
    assert im.n_frames == 5
    im.seek(4)
    assert im.info["duration"] == 700
    assert im.convert("RGB").getpixel((0, 0)) == (160, 0, 95)    # small areas keep their own colour
    with pytest.raises(ValueError, match="at least one frame"):
        kp.apng_bytes([])


def test_record_apng_moves_only_the_dynamic_artists():
    fig, line, label = _figure()

    def set_frame(f):
        line.set_data([0.1, 0.1 + f / 4], [0.5, f / 4])

    png = kp.record_apng(fig, set_frame, 4, [line], duration=120)
    im = Image.open(io.BytesIO(png))
    assert im.n_frames == 4 and im.info["duration"] == 120
    frames = []
    for k in range(4):
        im.seek(k)
        frames.append(np.asarray(im.convert("RGB"), dtype=int))
    assert all(np.abs(frames[0] - f).sum() > 0 for f in frames[1:])       # the line moves
