"""Matplotlib drawing for the workbook (every figure of the notebooks comes from here).

Submodules, all re-exported here:

* :mod:`.style`   the projector-friendly style, colours, figure helpers
* :mod:`.spatial` 3-D: axes set-up, coordinate frames, meshes (airplane, F), spheres
  and marker paths on them
* :mod:`.trees`   drawing a hierarchy (transform tree, skeleton) as a tree
* :mod:`.gimbal`  a three-ring gimbal with an object inside, the lock highlighted (notebook 05)
* :mod:`.cube`    a cube mapped by any 3x3 matrix: matrix lerp shrinking and shearing (notebook 04)
* :mod:`.planar`  2-D: polygons, points, frames, arrows, the lecture's arm and its
  construction steps, shapes under composed transforms
* :mod:`.keyframes` interpolation pictures: the handout's circle and sphere, lerp / nlerp /
  slerp marker paths, key sequences, poses along a path (small multiples, animations),
  angular-speed profiles, keyframed planar chains with floor and wall
* :mod:`.skeleton` mocap stick figures (y up), floor, joint trajectories, animations
* :mod:`.chains`  planar chains, reachable regions and targets for the IK figures
* :mod:`.heading` root paths with heading arrows, headings over time, the wash overview (notebook 10)
* :mod:`.metrics` distance matrices with transition candidates, foot contacts (notebook 11)
* :mod:`.conventions` the conventions card's figures (notebook 00)
* :mod:`.quaternion_figures` figures of notebooks 07-09: the double cover, Jacobians,
  speed profiles, the slerp sphere views
* :mod:`.blit` fast animated PNGs: the static part drawn once, only what moves redrawn

Functions return the artists they create so that widgets can move them in place
(``set_data``, ``set_verts``) instead of re-plotting.
"""

from .style import *  # noqa: F401,F403
from .spatial import *  # noqa: F401,F403
from .trees import *  # noqa: F401,F403
from .gimbal import *  # noqa: F401,F403
from .cube import *  # noqa: F401,F403
from .planar import *  # noqa: F401,F403
from .keyframes import *  # noqa: F401,F403
from .skeleton import *  # noqa: F401,F403
from .chains import *  # noqa: F401,F403
from .heading import *  # noqa: F401,F403
from .metrics import *  # noqa: F401,F403
from .conventions import *  # noqa: F401,F403
from .quaternion_figures import *  # noqa: F401,F403
from .blit import *  # noqa: F401,F403
