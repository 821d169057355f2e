"""Style, colours and figure helpers shared by every figure.

The rules every figure follows (projector first):

* sizes in inches at 100 dpi: about 6-13 in wide, fonts of 12-15 pt (:func:`use_style`);
* units in square brackets in axis labels: ``"time [s]"``, ``"angle [deg]"``, ``"x [m]"``;
* math in titles and labels as mathtext (``r"$R_x(90°)$"``), never a literal underscore;
* one colour per interpolation method in every notebook (:data:`METHOD_COLORS`, no two
  methods share one), Okabe-Ito colours (:data:`COLORS`);
* legends outside the data or where they cover nothing (``loc="best"`` is not enough
  when curves fill the box: use :func:`legend_outside`);
* animations at the figures' resolution (dpi >= 100, about 6 in wide), as a player that
  works offline (:func:`animation_html`) or an animated PNG that plays anywhere, even on
  a static page without JavaScript (:func:`animation_png`).
"""

from __future__ import annotations

import re
import warnings

import matplotlib as mpl
import matplotlib.pyplot as plt
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from PIL import Image

from .blit import BlitRecorder, apng_bytes, freeze_layout

__all__ = ["COLORS", "AXIS_COLORS", "METHOD_COLORS", "use_style", "subplots", "widget_figure", "animation_html",
           "animation_png", "legend_outside", "offline_player_html", "ANIMATION_DPI"]

#: Okabe-Ito colours (distinguishable with colour-blindness and on a projector).
COLORS = {
    "blue": "#0072B2",
    "orange": "#E69F00",
    "green": "#009E73",
    "vermillion": "#D55E00",
    "purple": "#CC79A7",
    "sky": "#56B4E9",
    "yellow": "#F0E442",
    "black": "#000000",
    "grey": "#7f7f7f",
    "brown": "#8C510A",
}

#: x, y, z axes of a frame: red-ish, green, blue (the usual RGB = XYZ).
AXIS_COLORS = (COLORS["vermillion"], COLORS["green"], COLORS["blue"])

#: One colour per interpolation method, the same in every notebook.
METHOD_COLORS = {
    "slerp": COLORS["blue"],
    "nlerp": COLORS["orange"],
    "lerp": COLORS["vermillion"],
    "euler": COLORS["purple"],
    "axis-angle": COLORS["green"],
    "polar": COLORS["sky"],
    "squad": COLORS["black"],
    "piecewise": COLORS["brown"],
}

#: Resolution of animation frames (the same as the static figures).
ANIMATION_DPI = 100

_RC = {
    "figure.figsize": (8.0, 4.5),
    "figure.dpi": 100,
    "savefig.dpi": 100,
    "font.size": 13,
    "axes.titlesize": 15,
    "axes.labelsize": 14,
    "xtick.labelsize": 12,
    "ytick.labelsize": 12,
    "legend.fontsize": 12,
    "legend.framealpha": 0.9,
    "lines.linewidth": 2.2,
    "lines.markersize": 7,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "figure.constrained_layout.use": True,
    "axes.prop_cycle": mpl.cycler(color=[COLORS[c] for c in
                                         ("blue", "orange", "green", "vermillion", "purple", "sky", "black")]),
}


#: matplotlib before 3.11 (the newest release for Python 3.10) cannot fit constrained layout
#: around some 3-D axes and says so on stderr at every draw, then draws the figure with its
#: plain layout; 3.11 lays the same figures out. The message says nothing a student can act on.
_OLD_3D_LAYOUT = "constrained_layout not applied because axes sizes collapsed to zero"


def use_style():
    """Apply the workbook style: large fonts and thick lines that read on a projector.

    On matplotlib older than 3.11 (Python 3.10) it also silences that version's warning
    that constrained layout gave up on a figure of 3-D axes (the figure is drawn anyway).
    """
    mpl.rcParams.update(_RC)
    if _mpl_version() < (3, 11):
        warnings.filterwarnings("ignore", message=_OLD_3D_LAYOUT, category=UserWarning)


def _mpl_version():
    return tuple(int(p) for p in re.findall(r"\d+", mpl.__version__)[:2])


def subplots(nrows=1, ncols=1, size=None, **kwargs):
    """``plt.subplots`` in the workbook style; ``size=(w, h)`` in inches.

    Use it for static figures in notebooks (shown by the inline backend at the end
    of the cell).

    Parameters
    ----------
    nrows, ncols : int
        Grid of axes.
    size : tuple of 2 float, optional
        Figure size ``(w, h)`` in inches (default: the style's 8 x 4.5).
    **kwargs
        Passed to :func:`matplotlib.pyplot.subplots` (``sharex``, ``subplot_kw``, ...).

    Returns
    -------
    fig : matplotlib.figure.Figure
        The new pyplot figure.
    ax : matplotlib.axes.Axes or ndarray of matplotlib.axes.Axes
        The axes, as :func:`matplotlib.pyplot.subplots` returns them.
    """
    use_style()
    return plt.subplots(nrows, ncols, figsize=size, **kwargs)


def widget_figure(size=(7.0, 4.5), dpi=100):
    """A figure outside pyplot, drawn with Agg, for widgets (never shown inline twice).

    Parameters
    ----------
    size : tuple of 2 float
        Figure size ``(w, h)`` in inches.
    dpi : int
        Resolution.

    Returns
    -------
    matplotlib.figure.Figure
        A constrained-layout figure with an Agg canvas, in the workbook style.
    """
    use_style()
    fig = Figure(figsize=size, dpi=dpi, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def legend_outside(ax, where="right", **kwargs):
    """Put the legend of ``ax`` outside the axes (``"right"`` or ``"below"``), off the data.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes whose legend to draw.
    where : {"right", "below"}
        Right of the axes, top aligned; anything but ``"right"`` puts it below the axes,
        centred, in ``ncol`` columns (default 3).
    **kwargs
        Passed to :meth:`matplotlib.axes.Axes.legend`.

    Returns
    -------
    matplotlib.legend.Legend
        The legend.
    """
    if where == "right":
        return ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, **kwargs)
    return ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.18), ncol=kwargs.pop("ncol", 3),
                     borderaxespad=0.0, **kwargs)


#: Font Awesome icon of each button of matplotlib's player -> characters that DejaVu (and
#: every common font) has, so that the player needs no web font (offline, static pages).
_PLAYER_ICONS = {
    "fa-minus": "&minus;", "fa-plus": "+", "fa-fast-backward": "|&#x25C0;&#x25C0;",
    "fa-step-backward": "&#x25C0;|", "fa-play fa-flip-horizontal": "&#x25C0;", "fa-pause": "&#x275A;&#x275A;",
    "fa-play": "&#x25B6;", "fa-step-forward": "|&#x25B6;", "fa-fast-forward": "&#x25B6;&#x25B6;|",
}


def _freeze_layout(anim):
    freeze_layout(anim._fig)


def offline_player_html(html):
    """matplotlib's ``to_jshtml`` player without its web font: the buttons drawn with characters.

    Parameters
    ----------
    html : str
        The player's HTML (``anim.to_jshtml()``, or a page that holds one).

    Returns
    -------
    str
        The same HTML without the Font Awesome stylesheet link, each icon ``<i>``
        replaced by characters, and a ``<style>`` for the buttons in front.
    """
    html = re.sub(r"<link[^>]*font-awesome[^>]*>", "", html)

    def icon(m):
        """The characters for one matched ``<i class="...">`` icon.

        Parameters
        ----------
        m : re.Match
            The match; group 1 is the icon's class attribute.

        Returns
        -------
        str
            Its replacement from ``_PLAYER_ICONS`` (the class itself if unknown).
        """
        cls = " ".join(c for c in m.group(1).split() if c != "fa")
        return _PLAYER_ICONS.get(cls, cls)

    html = re.sub(r'<i class="([^"]*)"></i>', icon, html)
    style = ("<style>.animation .anim-buttons button{font-family:system-ui,'DejaVu Sans',sans-serif;"
             "font-size:15px;min-width:2.4em;}</style>")
    return style + html


def animation_html(anim, frame_format="png", default_mode="once", embed_limit_mb=40.0):
    """A matplotlib animation as self-contained HTML (show it with ``IPython.display.HTML``).

    The player is matplotlib's ``to_jshtml``, made to work offline: its buttons are drawn
    with plain characters instead of a web font. Frames are embedded at the figure's own
    dpi (not ``savefig.dpi``); ``frame_format="jpeg"`` keeps long animations (mocap clips)
    small. ``default_mode`` is ``"once"``, ``"loop"`` or ``"reflect"``.

    Parameters
    ----------
    anim : matplotlib.animation.Animation
        The animation (its figure's layout is frozen, see :func:`freeze_layout`).
    frame_format : {"png", "jpeg"}
        Image format of the embedded frames.
    default_mode : {"once", "loop", "reflect"}
        What the player does at the end.
    embed_limit_mb : float
        Size limit of the embedded frames, in MB (``animation.embed_limit``).

    Returns
    -------
    str
        HTML with the frames, the player and its script.
    """
    _freeze_layout(anim)
    with mpl.rc_context({"animation.frame_format": frame_format, "savefig.dpi": "figure",
                         "animation.embed_limit": embed_limit_mb}):
        return offline_player_html(anim.to_jshtml(default_mode=default_mode))


def animation_png(anim, fps=None):
    """A matplotlib animation as an animated PNG (APNG): plays in any browser, no script needed.

    Shown with ``IPython.display.Image(data=..., format="png")`` it plays in JupyterLab,
    in an nbconvert page and in GitHub's notebook view alike (none of which runs the
    player's JavaScript in every case). Frames are drawn at the figure's own dpi and
    encoded by :func:`kinlab.plotting.blit.apng_bytes` (one shared palette). When the
    animation lists the artists it moves (``anim.dynamic``, as the workbook's animations
    do), only those are redrawn for each frame (:class:`~kinlab.plotting.blit.BlitRecorder`);
    otherwise the whole figure is.

    Parameters
    ----------
    anim : matplotlib.animation.FuncAnimation
        Drawn frame by frame with its own function (its figure may already be closed).
    fps : float, optional
        Frames per second (default: from the animation's ``interval``). It loops forever.

    Returns
    -------
    bytes
        The APNG file.
    """
    fig = anim._fig
    fps = fps or 1000.0 / getattr(anim, "_interval", 200)
    canvas = FigureCanvasAgg(fig)         # the figure may be closed (not shown as a still image)
    dynamic = getattr(anim, "dynamic", None)
    rec = BlitRecorder(fig, dynamic) if dynamic else None
    if rec is None:
        _freeze_layout(anim)
    frames = []
    for frame in anim.new_frame_seq():
        anim._func(frame, *anim._args)    # what FuncAnimation does to draw a frame
        if rec is not None:
            frames.append(rec.frame())
        else:
            canvas.draw()
            frames.append(Image.frombuffer("RGBA", canvas.get_width_height(), canvas.buffer_rgba()).convert("RGB"))
    return apng_bytes(frames, duration=1000.0 / fps)
