"""sympy counterparts of the numeric library: derivations the notebooks show and check.

Submodules, re-exported here:

* :mod:`.matrices` translation, scaling and rotation matrices (2-D and 3-D, homogeneous),
  and small helpers (``simplify_matrix``, ``is_zero_matrix``, ``numeric``)
* :mod:`.euler` Euler matrices of the 24 conventions, gimbal lock (``gimbal_lock``), the
  entry Jacobian and the angular-velocity Jacobian with its determinant (notebook 05)
* :mod:`.axis_angle` Rodrigues' formula derived step by step, unit-axis identities (notebook 06)
* :mod:`.arm` the 2-D arm of the lecture: composite matrices of the forearm and the
  upper arm, the seven construction steps, the elbow-attachment difference
* :mod:`.quaternion` quaternion algebra derived from Hamilton's rules (:class:`Quat`), the
  expansion of :math:`q v q^{-1}` into a rotation matrix, the handout's printed matrix
* :mod:`.costs` operation counts of rotation operations from their formulas (notebook 09)

The functions build exactly the matrices of :mod:`kinlab.transforms` (same conventions:
column vectors, right-handed, angles in radians), so a symbolic result can be checked
against the numeric one with :func:`numeric`.
"""

from .matrices import *  # noqa: F401,F403
from .euler import *  # noqa: F401,F403
from .axis_angle import *  # noqa: F401,F403
from .arm import *  # noqa: F401,F403
from .quaternion import *  # noqa: F401,F403
from .costs import *  # noqa: F401,F403
