"""ipywidgets explorers built on :mod:`kinlab.plotting`.

Every explorer is an :class:`~kinlab.widgets.base.Explorer`: a matplotlib figure drawn
with Agg into an ``ipywidgets.Image``, a row of controls, and a read-out. Moving a
control calls the explorer's ``update(**values)``, which moves the existing artists
(``set_data``, ``set_verts``) and redraws only those over a background drawn once (each is a
:class:`~kinlab.widgets.base.BlittedExplorer`); nothing is re-plotted. Displaying an explorer
in a notebook shows the widget; ``explorer.figure`` is the figure itself for static use.

Explorers: :class:`ArmExplorer` and :class:`ArmStepsExplorer` (notebook 01, module
:mod:`.arm`), :class:`MocapPlayer` and :class:`TwoLinkIKExplorer` (notebook 03, module
:mod:`.player`), :class:`~kinlab.widgets.gimbal.GimbalExplorer` (notebook 05),
:class:`~kinlab.widgets.slerp.SlerpExplorer` (notebook 08).
"""

from .base import BlittedExplorer, Explorer, angle_slider, float_slider
from .arm import ArmExplorer, ArmStepsExplorer
from .gimbal import *  # noqa: F401,F403
from .gimbal import __all__ as _gimbal_all
from .player import MocapPlayer, TwoLinkIKExplorer
from .slerp import SlerpExplorer, key_quaternion

__all__ = (["Explorer", "BlittedExplorer", "angle_slider", "float_slider", "ArmExplorer", "ArmStepsExplorer",
            "MocapPlayer", "TwoLinkIKExplorer", "SlerpExplorer", "key_quaternion"] + list(_gimbal_all))
