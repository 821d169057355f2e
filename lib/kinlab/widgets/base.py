"""The explorer framework shared by every widget."""

from __future__ import annotations

import io
import time
from typing import Dict

import ipywidgets as w
from IPython.display import display

from ..plotting.blit import BlitRecorder

__all__ = ["BlittedExplorer", "Explorer", "angle_slider", "float_slider"]


def angle_slider(description, value=0.0, min=-180.0, max=180.0, step=1.0, **kwargs):
    """A slider in degrees (widgets show degrees; the library works in radians).

    Parameters
    ----------
    description : str
        The label shown next to the slider.
    value : float, default 0.0
        Initial value, degrees.
    min, max : float, default -180.0, 180.0
        Range, degrees.
    step : float, default 1.0
        Step, degrees.
    **kwargs
        Passed to :class:`ipywidgets.FloatSlider` (for example ``layout``).

    Returns
    -------
    ipywidgets.FloatSlider
        Read out with no decimals, updating continuously while dragged.
    """
    return w.FloatSlider(value=value, min=min, max=max, step=step, description=description,
                         readout_format=".0f", continuous_update=True,
                         style={"description_width": "initial"}, **kwargs)


def float_slider(description, value=0.0, min=0.0, max=1.0, step=0.01, fmt=".2f", **kwargs):
    """A plain float slider with the workbook's defaults.

    Parameters
    ----------
    description : str
        The label shown next to the slider.
    value : float, default 0.0
        Initial value.
    min, max : float, default 0.0, 1.0
        Range.
    step : float, default 0.01
        Step.
    fmt : str, default ".2f"
        Format of the read-out next to the slider.
    **kwargs
        Passed to :class:`ipywidgets.FloatSlider` (for example ``layout``).

    Returns
    -------
    ipywidgets.FloatSlider
        Updating continuously while dragged.
    """
    return w.FloatSlider(value=value, min=min, max=max, step=step, description=description,
                         readout_format=fmt, continuous_update=True,
                         style={"description_width": "initial"}, **kwargs)


class Explorer:
    """Base class: a figure, controls, a read-out, and an in-place ``update``.

    Subclasses build their figure and artists in ``__init__`` (calling
    ``super().__init__(fig, controls)`` at the end) and implement
    ``update(**values)``, which moves artists and may set ``self.readout_text``.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure, drawn with Agg.
    controls : dict of str to ipywidgets widget
        The controls, by the names ``update`` takes; each must have a ``value``.
    readout : bool, default True
        Show an HTML read-out (``readout_text``) below the figure.
    columns : int, default 2
        Columns of the grid the controls are laid out in.

    Attributes
    ----------
    figure : matplotlib.figure.Figure
        Drawn with Agg; shown in the widget as a PNG image.
    controls : dict of name -> ipywidgets widget
        Their ``value`` s are passed to ``update`` by name.
    last_update_ms : float
        Time of the last update plus redraw (callback, Agg draw, PNG), for the
        benchmarks.
    """

    def __init__(self, fig, controls: Dict[str, object], readout: bool = True, columns: int = 2):
        self.figure = fig
        self.controls = dict(controls)
        self.readout_text = ""
        self.last_update_ms = float("nan")
        self._columns = columns
        self._image = None
        self._readout = None
        self._box = None
        self._want_readout = readout
        for c in self.controls.values():
            c.observe(self._on_change, names="value")
        self.update(**self.values())

    # -- to implement -------------------------------------------------------------
    def update(self, **values):  # pragma: no cover - abstract
        """Move the artists for new control values (subclasses implement it).

        Parameters
        ----------
        **values
            One keyword argument per control, by its name in :attr:`controls`.
        """
        raise NotImplementedError

    # -- machinery ----------------------------------------------------------------
    def values(self):
        """The current value of every control.

        Returns
        -------
        dict of str to object
            Control name to its ``value``.
        """
        return {k: c.value for k, c in self.controls.items()}

    def set(self, **values):
        """Set control values programmatically (as dragging would), then redraw once.

        Parameters
        ----------
        **values
            New values, by control name; controls not named keep theirs.

        Returns
        -------
        Explorer
            ``self``, so that calls chain (``ex.set(u=90).end_effector``).
        """
        for c in self.controls.values():
            c.unobserve(self._on_change, names="value")
        try:
            for k, v in values.items():
                self.controls[k].value = v
        finally:
            for c in self.controls.values():
                c.observe(self._on_change, names="value")
        self._on_change(None)
        return self

    def draw(self):
        """Agg draw of the figure (no PNG encoding)."""
        self.figure.canvas.draw()

    def png(self) -> bytes:
        """The current picture as PNG.

        Returns
        -------
        bytes
            The figure saved as PNG.
        """
        buf = io.BytesIO()
        self.figure.savefig(buf, format="png")
        return buf.getvalue()

    def _on_change(self, _change):
        t0 = time.perf_counter()
        self.update(**self.values())
        if self._image is not None:
            self._image.value = self.png()
            if self._readout is not None:
                self._readout.value = self.readout_text
        else:
            self.draw()
        self.last_update_ms = (time.perf_counter() - t0) * 1e3

    def widget(self):
        """The ipywidgets layout: controls on top, figure, read-out below.

        Built on the first call; later calls return the same widget.

        Returns
        -------
        ipywidgets.VBox
            The layout.
        """
        if self._box is None:
            self._image = w.Image(value=self.png(), format="png", layout=w.Layout(max_width="100%"))
            rows = list(self.controls.values())
            grid = w.GridBox(rows, layout=w.Layout(
                grid_template_columns=" ".join(["1fr"] * self._columns), grid_gap="2px 12px"))
            parts = [grid, self._image]
            if self._want_readout:
                self._readout = w.HTML(value=self.readout_text)
                parts.append(self._readout)
            self._box = w.VBox(parts)
        return self._box

    def _ipython_display_(self):
        display(self.widget())


class BlittedExplorer(Explorer):
    """An :class:`Explorer` that redraws only its moving artists over a cached background.

    A subclass calls :meth:`init_blit` with every artist that its ``update`` changes (before
    the first draw); everything else (axes, ticks, labels, legends, titles) is drawn once
    and kept (:class:`kinlab.plotting.BlitRecorder`), until :meth:`invalidate_background`
    after a change to one of them. On 3-D axes the limits may change between frames (the
    projection is recomputed before each draw), as long as the background does not show
    them (no ticks, no pane grid).

    Attributes
    ----------
    png_compress_level : int
        zlib level of :meth:`png` (1 or 2 are the fastest here).
    """

    png_compress_level = 2

    def init_blit(self, dynamic):
        """Name the moving artists: they are drawn in z-order over the kept background.

        Parameters
        ----------
        dynamic : iterable of matplotlib.artist.Artist
            Every artist :meth:`update` changes.
        """
        self._dynamic = sorted(dynamic, key=lambda a: a.get_zorder())
        self._blit = None

    def invalidate_background(self):
        """Draw the background again at the next draw (after a change to something static)."""
        self._blit = None

    def _recorder(self):
        if self._blit is None:
            self._blit = BlitRecorder(self.figure, self._dynamic)
        return self._blit

    def draw(self):
        """Restore the cached static background and draw the moving artists (Agg)."""
        self._recorder().draw()

    def png(self) -> bytes:
        """The current picture as PNG (blit draw, then encode the Agg buffer).

        Returns
        -------
        bytes
            The PNG data.
        """
        return self._recorder().png(compress_level=self.png_compress_level)
