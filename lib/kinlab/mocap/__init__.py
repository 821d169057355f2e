"""Motion capture: Acclaim ASF/AMC files, skeletons, clips, forward kinematics.

Conventions (``shared/mocap/CONVENTIONS.md``; the same as CMU's data and mocapPlayer):

* world y is up, right-handed; in the rest pose the character faces +z, its left is +x;
* angles in the files are degrees; lengths are raw ASF units, never scaled implicitly
  (:data:`CMU_METRES_PER_UNIT` = 0.056444 converts CMU data to metres);
* a bone's ``axis ax ay az XYZ`` gives its local frame ``C = R_z R_y R_x``; its AMC values
  follow its ``dof`` order, the first dof applied first (``rx ry rz``: ``M = R_z R_y R_x``);
* the root's channels follow ``order`` (CMU: ``TX TY TZ RX RY RZ``, ``M = R_z R_y R_x``);
* ``G_b = G_parent C_b M_b C_b^-1`` and ``end_b = end_parent + G_b (L_b d_b)``;
* frame numbers are kept as written, 120 fps unless told otherwise, limits never clip.

Reading: :func:`read_asf`, :func:`read_amc` (and :func:`parse_asf`, :func:`parse_amc` for
text in memory); writing: :func:`write_asf`, :func:`write_amc` (:func:`format_asf`,
:func:`format_amc`). Malformed files raise :class:`ParseError`. Kinematics:
:func:`forward_kinematics`, :func:`root_transform`, :func:`forward_kinematics_rerooted`.
Bundled clips: :func:`cmu_clip` (real CMU capture: walk ``"07_05"``, run ``"09_06"``,
standing ``"14_24_f099-120"``) and :func:`sample_skeleton`, :func:`sample_motion`
(synthesised by :mod:`kinlab.mocap.synth`, for controlled motions).
"""

from .amc import format_amc, parse_amc, read_amc, write_amc
from .asf import format_asf, parse_asf, read_asf, write_asf
from .errors import ParseError, TruncatedFileWarning
from .fk import (
    FKResult,
    axis_matrix,
    forward_kinematics,
    forward_kinematics_rerooted,
    local_rotations,
    rerooted_hierarchy,
    rest_pose,
    root_layout,
    root_transform,
)
from .samples import (
    CMU_ACKNOWLEDGEMENT,
    CMU_CLIPS,
    SAMPLE_MOTIONS,
    cmu_clip,
    cmu_clip_path,
    cmu_skeleton,
    sample_motion,
    sample_skeleton,
)
from .skeleton import CMU_METRES_PER_UNIT, Bone, Motion, Root, Skeleton

__all__ = [
    "ParseError",
    "TruncatedFileWarning",
    "Bone",
    "Root",
    "Skeleton",
    "Motion",
    "CMU_METRES_PER_UNIT",
    "read_asf",
    "parse_asf",
    "write_asf",
    "format_asf",
    "read_amc",
    "parse_amc",
    "write_amc",
    "format_amc",
    "FKResult",
    "forward_kinematics",
    "forward_kinematics_rerooted",
    "root_transform",
    "root_layout",
    "rerooted_hierarchy",
    "local_rotations",
    "rest_pose",
    "axis_matrix",
    "sample_skeleton",
    "sample_motion",
    "SAMPLE_MOTIONS",
    "cmu_clip",
    "cmu_skeleton",
    "cmu_clip_path",
    "CMU_CLIPS",
    "CMU_ACKNOWLEDGEMENT",
]
