"""What the checkers refuse: the library functions that would do an exercise (their ``forbid=``).

The library holds the textbook's answers and stays public; an exercise asks for the student's
own code. For each notebook this module lists every kinlab function (plotting, widgets,
symbolic and mocap included), and the few functions of NumPy and SymPy, that compute one of
its exercises' answers or make it a one-liner: called on the exercise's inputs (converted to
radians, padded with zeros or the lecture's constants, or turned into another representation
by one more library call) it returns the answer, with nothing of the exercise left to do.
Building blocks an exercise names (``tf.rotation_x`` in notebook 05, ``arm.forearm_matrix`` in
01) stay allowed, and so do routes that still need the exercise's own reasoning (a bisection
on the student's own formula, an identity the student derived).

Wrappers that only reach an answer through a refused function (``polar_lerp`` through
``nearest_rotation``) are refused through it anyway (the checker sees calls made inside other
library functions); the ones that return the answer itself are named too, so that the message
names what the student called.

All checkers of a notebook refuse the same list, the union over its exercises: ``make grade``
removes every function that a notebook's checkers refuse from the library of that notebook's
sandbox, so a function refused by one exercise is gone for the whole notebook, and the verdict
in the notebook says so too. The names are resolved when a check runs;
``tests/test_checker_cheats.py`` checks that each one resolves and is refused, that every cheat
found so far is caught, and that no notebook's solution needs any of them.
"""

from __future__ import annotations

__all__ = ["own", "NOTEBOOK_00", "NOTEBOOK_01", "NOTEBOOK_02", "NOTEBOOK_03", "NOTEBOOK_04", "NOTEBOOK_05",
           "NOTEBOOK_06", "NOTEBOOK_07", "NOTEBOOK_08", "NOTEBOOK_09", "NOTEBOOK_11"]


def own(module: str, *names: str) -> tuple:
    """Qualified names of a checker module's own helpers that return an answer (its references).

    The checker refuses any call into its modules anyway; named here, they are also removed
    from the sandbox's library when a class is graded.

    Parameters
    ----------
    module : str
        The checker module's ``__name__``.
    *names : str
        The helpers' names in it.

    Returns
    -------
    tuple of str
        ``module.name`` for each name.
    """
    return tuple(f"{module}.{n}" for n in names)


def _union(*groups) -> tuple:
    """The names of ``groups`` in order, each once."""
    return tuple(dict.fromkeys(name for group in groups for name in group))


#: A rotation matrix from Euler angles, an axis and an angle, a rotation vector or a quaternion.
MATRIX_BUILDERS = (
    "kinlab.rotations.matrix_from_euler",
    "kinlab.rotations.matrix_from_axis_angle",
    "kinlab.rotations.matrix_from_rotation_vector",
    "kinlab.rotations.matrix_from_quaternion",
    "kinlab.rotations.matrix_from_quaternion_textbook",
    "kinlab.symbolic.euler.euler_matrix",
    "kinlab.symbolic.axis_angle.rodrigues_matrix",
    "kinlab.symbolic.axis_angle.rodrigues_from_decomposition",
    "kinlab.symbolic.quaternion.matrix_from_quaternion",
    "kinlab.symbolic.quaternion.sandwich_matrix",
)

#: Functions that return ``matrix_from_euler``'s matrices (or the same rotation as a quaternion).
EULER_WRAPPERS = (
    "kinlab.rotations.quaternion_from_euler",
    "kinlab.interpolation.lerp_euler",
    "kinlab.interpolation.piecewise_lerp_euler",
    "kinlab.mocap.fk.axis_matrix",
    "kinlab.plotting.gimbal.gimbal_ring_poses",
)

#: A vector turned by a quaternion or by an axis and an angle.
VECTOR_ROTATORS = (
    "kinlab.quaternions.rotate",
    "kinlab.symbolic.quaternion.rotate_vector",
    "kinlab.symbolic.axis_angle.rodrigues_rotate",
    "kinlab.plotting.keyframes.lerp_marker_points",
)

#: The axis, the angle or both read off a rotation matrix or a quaternion.
READ_OFF = (
    "kinlab.rotations.axis_angle_from_matrix",
    "kinlab.rotations.rotation_vector_from_matrix",
    "kinlab.rotations.quaternion_from_matrix",
    "kinlab.rotations.axis_angle_from_quaternion",
    "kinlab.rotations.rotation_vector_from_quaternion",
    "kinlab.quaternions.log",
    "kinlab.rotations.angle_between",
    "kinlab.quaternions.angle_between",
)

#: Placements ``T(a) R(angle) T(-b)`` with the points as arguments (the symbolic arm takes any points).
PLACEMENTS = (
    "kinlab.arm.part_matrix",
    "kinlab.symbolic.arm.upper_arm_matrix",
    "kinlab.symbolic.arm.elbow_matrix",
    "kinlab.symbolic.arm.forearm_matrix",
)

#: Notebook 00: R_z from degrees, and a 2-D point turned about the origin.
NOTEBOOK_00 = _union((
    "kinlab.transforms.rotation_x",
    "kinlab.transforms.rotation_y",
    "kinlab.transforms.rotation_z",
    "kinlab.transforms._axis_rotation",
    "kinlab.transforms.rotation_2d",
    "kinlab.arm.rotation",
    "kinlab.rotations.elementary_rotation",
    "kinlab.heading.rotate_xz",
    "kinlab.metrics.apply_floor_transform",
    "kinlab.mocap.synth._rx",
    "kinlab.ik.planar_chain_points",
    "kinlab.symbolic.matrices.rotation_z",
    "kinlab.symbolic.matrices.rotation_2d",
    "kinlab.symbolic.euler.elementary_matrix",
    "kinlab.symbolic.arm.rotation_2d_h",
), PLACEMENTS, MATRIX_BUILDERS, EULER_WRAPPERS, VECTOR_ROTATORS)

#: Notebook 01: the hand's world matrix and its fingertip (``arm.forearm_matrix``, ``arm.rotation``,
#: ``tf.translation`` and ``tf.transform_points`` are the building blocks the exercise names).
NOTEBOOK_01 = _union(PLACEMENTS, ("kinlab.ik.planar_chain_points",))

#: Notebook 02: the rotation about a pivot, the rigid inverse.
#: NumPy's general inverses: Exercise 2 of notebook 02 inverts a rigid transform without one. (Outside
#: kinlab, ``make grade`` stubs them in a copy of NumPy's file that its sandbox mounts over the original.)
NUMPY_INVERSES = ("numpy.linalg.inv", "numpy.linalg.pinv", "numpy.linalg.solve", "numpy.linalg.lstsq",
                  "numpy.linalg.tensorinv", "numpy.linalg.tensorsolve")

NOTEBOOK_02 = _union(("kinlab.transforms.rotation_about_point", "kinlab.transforms.invert_rigid"), PLACEMENTS,
                     NUMPY_INVERSES)

#: Notebook 03: forward kinematics of a chain, the two-link IK (every solver of kinlab.ik and its wrapper).
NOTEBOOK_03 = (
    "kinlab.ik.planar_chain_points",
    "kinlab.ik.two_link",
    "kinlab.ik.two_bone_ik",
    "kinlab.ik.solve_planar_ik",
    "kinlab.keyframing.two_link_ik",
)

#: Notebook 04: the nearest rotation, and the polar lerp it makes (which the re-timing exercise inverts).
NOTEBOOK_04 = ("kinlab.rotations.nearest_rotation", "kinlab.interpolation.polar_lerp")

#: Notebook 05: Euler angles to a matrix (the order of the factors included), and the sign at a lock.
NOTEBOOK_05 = _union((
    "kinlab.rotations.matrix_from_euler",
    "kinlab.symbolic.euler.euler_matrix",
    "kinlab.symbolic.euler.euler_factors",
    "kinlab.symbolic.euler._index_of_written",
    "kinlab.symbolic.euler.gimbal_lock",
    "kinlab.plotting.gimbal.gimbal_factors",
), EULER_WRAPPERS)

#: Notebook 06: Rodrigues' matrix, and composing two axis-angle rotations (building and reading off).
NOTEBOOK_06 = _union(MATRIX_BUILDERS, VECTOR_ROTATORS, READ_OFF)

#: Notebook 07: the quaternion product, and a vector rotated by any non-zero quaternion (with the
#: student's own product and inverse: any route from q to a rotation matrix or a rotated vector).
#: SymPy's quaternions multiply and rotate too (``Quaternion(*p) * Quaternion(*q)``): refused in notebook 07,
#: outside kinlab as NumPy's inverses are in 02.
SYMPY_QUATERNIONS = ("sympy.algebras.quaternion.Quaternion._generic_mul",
                     "sympy.algebras.quaternion.Quaternion.rotate_point",
                     "sympy.algebras.quaternion.Quaternion.to_rotation_matrix",
                     "sympy.algebras.quaternion.Quaternion.inverse")

NOTEBOOK_07 = _union(SYMPY_QUATERNIONS, (
    "kinlab.quaternions.multiply",
    "kinlab.quaternions.multiply_textbook",
    "kinlab.quaternions.inverse",
    "kinlab.symbolic.quaternion.hamilton_product_formula",
    "kinlab.symbolic.quaternion.Quat.__mul__",
    "kinlab.symbolic.quaternion.Quat.inverse",
    "kinlab.rotations.axis_angle_from_quaternion",
    "kinlab.rotations.rotation_vector_from_quaternion",
    "kinlab.rotations.euler_from_quaternion",
    "kinlab.quaternions.log",
), MATRIX_BUILDERS, VECTOR_ROTATORS)

#: Notebook 08: slerp and everything that returns it (piecewise slerp and squad of two keys, powers).
NOTEBOOK_08 = (
    "kinlab.interpolation.slerp",
    "kinlab.interpolation.slerp_naive",
    "kinlab.interpolation.nlerp",
    "kinlab.interpolation.piecewise_slerp",
    "kinlab.interpolation.squad",
    "kinlab.quaternions.power",
    "kinlab.quaternions.log",
    "kinlab.symbolic.quaternion.slerp_weights",
)

#: Notebook 09: a quaternion's axis and angle, and an angle lerped the short way (the wrap, or slerp about z).
NOTEBOOK_09 = _union(READ_OFF, (
    "kinlab.rotations.wrap_angle",
    "kinlab.interpolation.slerp",
    "kinlab.interpolation.piecewise_slerp",
    "kinlab.interpolation.squad",
))

#: Notebook 11: geodesic angles (the velocity distance is new: only its reference computes it).
NOTEBOOK_11 = _union(READ_OFF, (
    "kinlab.metrics.joint_angles",
    "kinlab.metrics.joint_angle_distance",
))
