"""ipywidgets explorers built on :mod:`kinlab.plotting`.

Every explorer is an :class:`~kinlab.widgets.base.Explorer`: a matplotlib figure drawn
with Agg into an ``ipywidgets.Image``, a row of controls, and a read-out. Moving a
control calls the explorer's ``update(**values)``, which moves the existing artists
(``set_data``, ``set_verts``) and redraws; nothing is re-plotted. Displaying an explorer
in a notebook shows the widget; ``explorer.figure`` is the figure itself for static use.
"""

from .base import Explorer, angle_slider, float_slider
from .player import MocapPlayer, TwoLinkIKExplorer

__all__ = ["Explorer", "angle_slider", "float_slider", "MocapPlayer", "TwoLinkIKExplorer"]
