"""Matplotlib drawing for the workbook (every figure of the notebooks comes from here).

Submodules, all re-exported here:

* :mod:`.style`   the projector-friendly style, colours, figure helpers
* :mod:`.spatial` 3-D: axes set-up, coordinate frames, meshes (airplane, F), spheres
  and marker paths on them
* :mod:`.trees`   drawing a hierarchy (transform tree, skeleton) as a tree
* :mod:`.skeleton` mocap stick figures (y up), floor, joint trajectories, animations
* :mod:`.chains`  planar chains, reachable regions and targets for the IK figures

Functions return the artists they create so that widgets can move them in place
(``set_data``, ``set_verts``) instead of re-plotting.
"""

from .style import *  # noqa: F401,F403
from .spatial import *  # noqa: F401,F403
from .trees import *  # noqa: F401,F403
from .skeleton import *  # noqa: F401,F403
from .chains import *  # noqa: F401,F403
