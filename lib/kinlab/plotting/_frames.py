"""Fast animated PNGs: draw the still parts of a figure once, then only what moves.

matplotlib's writers re-draw the whole figure for every frame (3-D panes, ticks, layout),
which costs a large fraction of a second per frame for a 3-D figure. :func:`render_apng`
draws the figure once without its moving artists, keeps that picture, and for every
frame pastes it back and draws only the moving artists on top (blitting), then writes
all frames as one animated PNG with a shared palette. The result is the same file
format as :func:`kinlab.plotting.animation_png` (an APNG that plays anywhere).
"""

from __future__ import annotations

import io

__all__ = ["render_frames", "render_apng", "apng_frame_count"]


def _draw_moving(fig, artists):
    for a in artists:
        if hasattr(a, "do_3d_projection"):
            a.do_3d_projection()  # Axes3D.draw would do this before drawing a 3-D collection
        if a.axes is None:
            fig.draw_artist(a)
        else:
            a.axes.draw_artist(a)


def render_frames(fig, set_frame, n_frames, moving):
    """Frames of an animation as PIL RGB images, drawing only the ``moving`` artists each time.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        With an Agg canvas. Its layout is frozen after the first draw.
    set_frame : callable
        ``set_frame(f)`` moves the artists to frame ``f``.
    n_frames : int
    moving : sequence of Artist
        Everything ``set_frame`` changes (lines, collections, texts). Drawn on top of the
        still picture, in this order.
    """
    from PIL import Image

    canvas = fig.canvas
    set_frame(0)
    canvas.draw()                       # lay the figure out with everything in it, then freeze
    fig.set_layout_engine("none")
    for a in moving:
        a.set_visible(False)
    canvas.draw()
    background = canvas.copy_from_bbox(fig.bbox)
    for a in moving:
        a.set_visible(True)
    w, h = canvas.get_width_height(physical=True)
    frames = []
    for f in range(n_frames):
        set_frame(f)
        canvas.restore_region(background)
        _draw_moving(fig, moving)
        frames.append(Image.frombuffer("RGBA", (w, h), bytes(canvas.buffer_rgba()), "raw", "RGBA", 0, 1)
                      .convert("RGB"))
    return frames


def render_apng(fig, set_frame, n_frames, moving, interval=150, colors=160):
    """An animated PNG (bytes, loops forever) of ``n_frames`` frames; see :func:`render_frames`.

    ``interval`` is milliseconds per frame. The frames share one palette of ``colors``
    colours taken from the first, middle and last frames (about three times smaller than
    full colour); ``colors=None`` keeps full colour.
    """
    from PIL import Image

    frames = render_frames(fig, set_frame, n_frames, moving)
    if colors:
        picks = [frames[0], frames[len(frames) // 2], frames[-1]]
        w, h = picks[0].size
        mosaic = Image.new("RGB", (w * len(picks), h))
        for n, im in enumerate(picks):
            mosaic.paste(im, (n * w, 0))
        palette = mosaic.quantize(colors=colors, method=Image.Quantize.MEDIANCUT)
        frames = [f.quantize(palette=palette, dither=Image.Dither.NONE) for f in frames]
    buf = io.BytesIO()
    frames[0].save(buf, format="PNG", save_all=True, append_images=frames[1:], duration=int(interval), loop=0)
    return buf.getvalue()


def apng_frame_count(png):
    """Number of frames stored in an animated PNG (1 for a still PNG)."""
    from PIL import Image

    im = Image.open(io.BytesIO(png))
    return getattr(im, "n_frames", 1)

