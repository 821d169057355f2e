"""kinlab: the library behind the *Kinematics and Orientations* workbook.

Conventions (the README's conventions card says the same):

* column vectors, ``p' = M @ p``; in ``M1 @ M2 @ M3`` the right-most acts first;
* right-handed axes, active rotations;
* quaternions ``[s, x, y, z]`` (scalar first, Hamilton); ``q2 * q1`` means q1 first;
* radians in code, degrees only where an argument or a file says so;
* Euler sequences as in SciPy: ``"xyz"`` fixed (extrinsic) axes, ``"XYZ"`` moving (intrinsic);
* motion capture is y up, ASF/AMC degrees and raw length units.

Modules: :mod:`~kinlab.transforms`, :mod:`~kinlab.rotations`, :mod:`~kinlab.quaternions`,
:mod:`~kinlab.interpolation` (imported here), and, imported on demand,
``symbolic`` (sympy), ``plotting`` and ``widgets`` (matplotlib, ipywidgets),
``exercises``, ``notebook``, ``hierarchy``, ``arm``, ``ik``, ``mocap``, ``heading``,
``metrics``.
"""

from . import interpolation, quaternions, rotations, transforms

__version__ = "0.1.0"

__all__ = ["transforms", "rotations", "quaternions", "interpolation", "__version__"]
