"""The three-ring gimbal explorer (notebook 05): three angle sliders, a convention menu.

The rings are :class:`kinlab.plotting.GimbalArtist`; the sliders are in degrees and
named after the written angles (α, β, γ of the convention: ``"xyz"`` means α about x
first, then β about y, then γ about z, all fixed axes). As the middle angle β comes
within ``warn`` degrees of its singular value (±90° for Tait-Bryan orders, 0° or 180°
for proper Euler orders) the inner and outer rings turn red: their axes line up and
α and γ do the same thing.
"""

from __future__ import annotations

import ipywidgets as w
import numpy as np

from ..plotting.blit import freeze_layout
from ..plotting.gimbal import draw_gimbal, gimbal_factors
from ..plotting.style import widget_figure
from ..rotations import EULER_SEQUENCES, matrix_from_euler, parse_euler_sequence
from .base import BlittedExplorer, angle_slider

__all__ = ["GimbalExplorer", "convention_label"]

_NAMES = ("α", "β", "γ")


def convention_label(seq):
    """Menu text for a convention, both ways: ``'xyz: fixed x-y-z = moving Z-Y′-X″'``.

    Parameters
    ----------
    seq : str
        One of the 24 Euler sequences (:data:`kinlab.rotations.EULER_SEQUENCES`): lower
        case fixed axes, upper case moving axes.

    Returns
    -------
    str
        The convention as written, and the same rotation in the other kind of axes.

    Raises
    ------
    ValueError
        For a string that is not an Euler sequence.
    """
    axes, intrinsic, _ = parse_euler_sequence(seq)
    low = seq.lower()
    other = seq[::-1].swapcase()
    if intrinsic:
        return f"{seq}: moving {low[0].upper()}-{low[1].upper()}′-{low[2].upper()}″ = fixed {other}"
    o = other.lower()
    return f"{seq}: fixed {low[0]}-{low[1]}-{low[2]} = moving {o[0].upper()}-{o[1].upper()}′-{o[2].upper()}″"


class GimbalExplorer(BlittedExplorer):
    """Three nested rings with an airplane inside, driven by Euler angles.

    Parameters
    ----------
    seq : str
        Initial convention (any of the 24; default fixed x-y-z, the handout's).
    angles : 3 floats
        Initial angles in **degrees** (α, β, γ in the written order).
    warn : float
        Degrees from the lock at which the lock is highlighted.
    size : (w, h) inches
        Figure size (kept modest: the Agg 3-D draw dominates the update time).
    dpi : int, default 90
        Figure resolution, dots per inch.

    Attributes
    ----------
    artist : kinlab.plotting.GimbalArtist
        The rings and the airplane.
    matrix : ndarray (3, 3)
        The object's rotation after the last update.

    Notes
    -----
    The controls are ``alpha``, ``beta``, ``gamma`` (degrees) and ``seq`` (a dropdown of
    the 24 conventions). ``explorer.set(beta=89, seq="XYZ")`` drives it like a user would.
    """

    def __init__(self, seq="xyz", angles=(0.0, 0.0, 0.0), warn=10.0, size=(5.2, 5.0), dpi=90):
        parse_euler_sequence(seq)
        fig = widget_figure(size=size, dpi=dpi)
        ax = fig.add_subplot(projection="3d")
        self.ax = ax
        self.artist = draw_gimbal(ax, np.deg2rad(angles), seq, warn=np.deg2rad(warn))
        self.matrix = np.eye(3)
        controls = {
            "alpha": angle_slider("α", angles[0]),
            "beta": angle_slider("β", angles[1]),
            "gamma": angle_slider("γ", angles[2]),
            "seq": w.Dropdown(options=[(convention_label(s), s) for s in EULER_SEQUENCES],
                              value=seq, description="convention",
                              style={"description_width": "initial"}),
        }
        self._seq = None
        # Redraw only the rings, the object and the labels over the kept background (the title
        # changes with the convention only: then the background is drawn again).
        # The order is fixed where Axes3D's depth sort put it (lines, then texts, then the one
        # polygon collection above the axes), so a blitted frame is a full redraw pixel for pixel.
        ax.computed_zorder = False
        for a in self.artist.mesh.artists():
            a.set_zorder(max(axis.get_zorder() for axis in (ax.xaxis, ax.yaxis, ax.zaxis)) + 1)
        self.init_blit(self.artist.artists())
        super().__init__(fig, controls)
        freeze_layout(fig)      # constrained layout would cost a third of every redraw

    def _relabel(self, seq):
        low = seq.lower()
        kind = "moving" if seq.isupper() else "fixed"
        for k, name in enumerate(("alpha", "beta", "gamma")):
            self.controls[name].description = f"{_NAMES[k]} about {kind} {low[k]}"
        _, _, proper = parse_euler_sequence(seq)
        b = self.controls["beta"]
        # proper Euler: the middle angle's natural range is [0, 180]; keep [-180, 180]
        b.min, b.max = -180.0, 180.0
        outer = gimbal_factors(seq)[0][1]
        self.ax.set_title(f"{convention_label(seq)}\nouter ring: {_NAMES[outer]}, lock at "
                          + ("β = 0° or 180°" if proper else "β = ±90°"), fontsize=12)

    def update(self, alpha, beta, gamma, seq):
        """Turn the rings to new angles (and relabel them for a new convention).

        Parameters
        ----------
        alpha, beta, gamma : float
            The angles in the written order of ``seq``, degrees.
        seq : str
            The convention.
        """
        if seq != self._seq:
            self._relabel(seq)
            self._seq = seq
            self.invalidate_background()            # the title changed
        ang = np.deg2rad([alpha, beta, gamma])
        self.artist.update(ang, seq)
        self.matrix = matrix_from_euler(ang, seq)
        d = np.rad2deg(self.artist.lock_distance)
        if d < 1e-9:
            state = "<b style='color:#D55E00'>gimbal lock: α and γ turn about the same axis</b>"
        elif self.artist.locked:
            state = "<b style='color:#D55E00'>near gimbal lock: α and γ turn about nearly the same axis</b>"
        else:
            state = "three independent axes"
        self.readout_text = (f"{convention_label(seq)} &nbsp; (α, β, γ) = ({alpha:.0f}°, {beta:.0f}°, "
                             f"{gamma:.0f}°) &nbsp; β is {d:.1f}° from the lock: {state}")
