"""Fast animated PNGs: draw what stays once, redraw only what moves (notebooks 01 and 08).

``matplotlib.animation`` saves every frame with two full redraws of the figure (axes,
ticks, grid, legend and all), which costs a few tenths of a second per frame. An
animation here usually moves a handful of artists over a fixed background, so
:class:`BlitRecorder` draws the figure once with the moving artists hidden, keeps that
background, and for each frame restores it and draws only the moving artists (what
matplotlib calls blitting). :func:`apng_bytes` then writes the frames as an animated
PNG with one shared palette: it plays in JupyterLab, in nbconvert HTML and on GitHub,
without JavaScript.

Show the result with ``IPython.display.Image(data=png, format="png")``.
"""

from __future__ import annotations

import io
from typing import Sequence, Union

import numpy as np
from PIL import Image

__all__ = ["BlitRecorder", "apng_bytes", "record_apng", "freeze_layout"]


def freeze_layout(fig):
    """Lay ``fig`` out once, as it is now, and keep that layout from then on.

    Animations and widgets move artists, never labels: constrained layout would otherwise
    run again for every frame or redraw (most of the cost of a 3-D figure), and it could
    shift the axes from one frame to the next. The figure needs a canvas (pyplot's, or
    ``FigureCanvasAgg(fig)``).

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure; if it has a layout engine, it is drawn once and the engine removed.

    Returns
    -------
    matplotlib.figure.Figure
        ``fig``.
    """
    if fig.get_layout_engine() is not None:
        fig.canvas.draw()
        fig.set_layout_engine("none")
    return fig


class BlitRecorder:
    """Grab frames of a figure whose only changing parts are ``dynamic`` artists.

    Usage: change the dynamic artists, call :meth:`frame` (a PIL image), :meth:`png` (bytes,
    what a widget shows) or :meth:`draw` (the canvas only), repeat. Widgets, animated PNGs
    and the slerp and arm explorers all draw this way.

    Parameters
    ----------
    figure : matplotlib.figure.Figure
        Drawn with Agg (e.g. :func:`kinlab.plotting.widget_figure`, or ``Figure`` with a
        ``FigureCanvasAgg``). Its layout is computed once, on the first frame, and then
        frozen so that the saved background stays valid.
    dynamic : sequence of matplotlib.artist.Artist
        Everything that moves or changes between frames (lines, patches, texts, 3-D
        collections, titles). Everything else is background.

    Notes
    -----
    The background is captured on the first :meth:`draw` (the dynamic artists hidden
    while it is drawn); artists that are invisible at a frame are skipped. On 3-D axes the
    projection is recomputed before each frame, so the limits or the view may change as
    long as nothing in the background depends on them (no tick labels, no grid).
    """

    def __init__(self, figure, dynamic: Sequence):
        self.figure = figure
        self.dynamic = list(dynamic)
        self._background = None

    def _capture(self):
        canvas = self.figure.canvas
        freeze_layout(self.figure)                   # lay out with everything visible, then keep it
        hidden = [a for a in self.dynamic if a.get_visible()]
        for a in hidden:
            a.set_visible(False)
        canvas.draw()
        self._background = canvas.copy_from_bbox(self.figure.bbox)
        for a in hidden:
            a.set_visible(True)

    def draw(self):
        """Restore the background and draw the dynamic artists as they are now (Agg canvas)."""
        if self._background is None:
            self._capture()
        canvas = self.figure.canvas
        canvas.restore_region(self._background)
        for ax in {id(a.axes): a.axes for a in self.dynamic if getattr(a, "axes", None) is not None}.values():
            if hasattr(ax, "get_proj"):            # 3-D: the projection of the current limits and view,
                ax.M = ax.get_proj()               # as Axes3D.draw computes it before drawing its artists
                ax.invM = np.linalg.inv(ax.M)
        for a in self.dynamic:
            if not a.get_visible():
                continue
            if hasattr(a, "do_3d_projection"):
                a.do_3d_projection()  # Axes3D.draw does this before drawing a 3-D collection
            if getattr(a, "axes", None) is not None:
                a.axes.draw_artist(a)
            else:
                self.figure.draw_artist(a)

    def frame(self):
        """The figure as it is now, as a PIL RGB image (background restored, dynamic artists drawn).

        Returns
        -------
        PIL.Image.Image
            An RGB image of the canvas's physical size in pixels.
        """
        self.draw()
        canvas = self.figure.canvas
        w, h = canvas.get_width_height(physical=True)
        return Image.frombuffer("RGBA", (w, h), bytes(canvas.buffer_rgba()), "raw", "RGBA", 0, 1).convert("RGB")

    def png(self, compress_level=1) -> bytes:
        """The figure as it is now, as PNG bytes (a fast zlib level: what a widget shows).

        Parameters
        ----------
        compress_level : int
            zlib compression level passed to PIL, 0 (none) to 9 (smallest, slowest).

        Returns
        -------
        bytes
            The PNG file.
        """
        buf = io.BytesIO()
        self.frame().save(buf, format="png", compress_level=compress_level)
        return buf.getvalue()


def apng_bytes(frames: Sequence, duration: Union[float, Sequence[float]] = 100, colors: int = 256,
               loop: int = 0) -> bytes:
    """Frames (PIL images of one size) as an animated PNG.

    Parameters
    ----------
    frames : sequence of PIL.Image.Image
        The frames, all of one size.
    duration : float or sequence of float
        Milliseconds per frame, one number or one per frame (hold a frame longer by
        giving it a longer duration rather than repeating it).
    colors : int
        Size of the palette shared by every frame (taken from up to nine frames spread
        over the animation, with a fast octree, which keeps small areas of a colour, such as a marker,
        in their own colour). A palette keeps the file about three times smaller than full
        colour and is plenty for flat-shaded figures.
    loop : int
        0 loops forever.

    Returns
    -------
    bytes
        The APNG file.

    Raises
    ------
    ValueError
        If ``frames`` is empty.
    """
    frames = list(frames)
    if not frames:
        raise ValueError("apng_bytes needs at least one frame")
    picks = [frames[k] for k in sorted(set(np.linspace(0, len(frames) - 1, min(len(frames), 9)).astype(int)))]
    w, h = picks[0].size
    mosaic = Image.new("RGB", (w * len(picks), h))
    for n, im in enumerate(picks):
        mosaic.paste(im, (n * w, 0))
    palette = mosaic.quantize(colors=colors, method=Image.Quantize.FASTOCTREE)
    indexed = [f.quantize(palette=palette, dither=Image.Dither.NONE) for f in frames]
    dur = [int(round(d)) for d in duration] if hasattr(duration, "__len__") else int(round(duration))
    buf = io.BytesIO()
    indexed[0].save(buf, format="PNG", save_all=True, append_images=indexed[1:], duration=dur, loop=loop)
    return buf.getvalue()


def record_apng(figure, set_frame, n_frames, dynamic, duration=100, colors=256) -> bytes:
    """An animated PNG of ``n_frames`` frames: ``set_frame(f)`` moves the ``dynamic`` artists.

    The one loop every animation of the workbook uses: a :class:`BlitRecorder` over the
    figure, ``set_frame(f)`` then a frame, for ``f = 0 .. n_frames - 1``, encoded by
    :func:`apng_bytes` (``duration`` milliseconds per frame, a shared palette of
    ``colors``).

    Parameters
    ----------
    figure : matplotlib.figure.Figure
        A figure drawn with Agg (see :class:`BlitRecorder`).
    set_frame : callable
        ``set_frame(f)`` updates the dynamic artists for frame ``f``; its return value is
        ignored.
    n_frames : int
        Number of frames.
    dynamic : sequence of matplotlib.artist.Artist
        The artists ``set_frame`` changes (everything else is drawn once).
    duration : float or sequence of float
        Milliseconds per frame, one number or one per frame.
    colors : int
        Size of the shared palette.

    Returns
    -------
    bytes
        The APNG file (it loops forever).

    Raises
    ------
    ValueError
        If ``n_frames`` is 0 (no frames to encode).
    """
    rec = BlitRecorder(figure, dynamic)
    frames = []
    for f in range(n_frames):
        set_frame(f)
        frames.append(rec.frame())
    return apng_bytes(frames, duration=duration, colors=colors)
