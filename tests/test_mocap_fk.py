"""Forward kinematics of whole clips: references, an independent per-frame oracle,
geometric invariants, re-rooting."""

from __future__ import annotations

import json

import numpy as np
import pytest

from _mocap_cases import CLIP_IDS, CLIPS, REFERENCED, bench_mocap, clip_paths
from kinlab.mocap import (
    Bone,
    Motion,
    Skeleton,
    forward_kinematics,
    forward_kinematics_rerooted,
    read_amc,
    read_asf,
    rerooted_hierarchy,
    rest_pose,
    sample_motion,
    sample_skeleton,
)
from kinlab.rotations import matrix_from_euler


@pytest.fixture(params=CLIPS, ids=CLIP_IDS)
def clip(request):
    asf, amc = clip_paths(request, request.param)
    skel = read_asf(asf)
    return skel, read_amc(amc, skel)


@pytest.mark.parametrize("ref_clip", REFERENCED, ids=[c[2].split(".")[0] for c in REFERENCED])
def test_matches_reference_positions(request, ref_clip):
    asf, amc = clip_paths(request, ref_clip)
    ref = json.loads(amc.with_name(amc.name.replace(".amc", ".ref.json")).read_text())
    skel = read_asf(asf)
    motion = read_amc(amc, skel)
    fk = forward_kinematics(skel, motion)
    assert ref["num_frames"] == motion.num_frames
    assert sorted(ref["joints"]) == sorted(fk.names)
    checked = 0
    for key, joints in ref["frames"].items():
        k = int(key) - 1  # 1-based ordinal in the file
        assert motion.frame_numbers[k] == ref["frame_labels"][key]
        for name, p in joints.items():
            assert np.abs(fk[name][k] - np.array(p)).max() <= 1e-6, (key, name)  # refs rounded to 6 decimals
            checked += 1
    assert checked == 4 * 31


def test_matches_a_per_frame_loop(clip):
    """The benchmark's AMCParser-style loop is an independent oracle (and proves it does equal work)."""
    skel, motion = clip
    plain = bench_mocap().plain_fk(skel, motion.select(slice(0, None, 7)))
    fk = forward_kinematics(skel, motion.select(slice(0, None, 7)))
    for n in fk.names:
        assert np.abs(plain[n] - fk[n]).max() < 1e-9, n


def test_bone_lengths_are_preserved(clip):
    skel, motion = clip
    fk = forward_kinematics(skel, motion)
    for n in fk.names[1:]:
        b = skel.bones[n]
        seg = fk[n] - fk[skel.parent(n)]
        assert np.allclose(np.linalg.norm(seg, axis=1), b.length * np.linalg.norm(b.direction), atol=1e-9)


def test_global_rotations_are_rotations(clip):
    skel, motion = clip
    fk = forward_kinematics(skel, motion)
    for n in fk.names:
        G = fk.rotations[n]
        assert G.shape == (motion.num_frames, 3, 3)
        assert np.abs(G @ np.swapaxes(G, 1, 2) - np.eye(3)).max() < 1e-12
        assert np.allclose(np.linalg.det(G), 1.0)
    root = motion.channels["root"]
    assert np.allclose(fk.rotations["root"], matrix_from_euler(root[:, 3:], "xyz", degrees=True))
    assert np.array_equal(fk["root"], root[:, :3])


def test_rest_pose_is_the_sum_of_bone_vectors(clip):
    skel, _ = clip
    fk = rest_pose(skel)
    for n in fk.names[1:]:
        expected = sum(skel.bones[b].offset for b in skel.chain(n)[1:])
        assert np.allclose(fk[n][0], expected, atol=1e-12)
        assert np.allclose(fk.rotations[n][0], np.eye(3))


def test_fk_result_is_a_mapping():
    skel = sample_skeleton()
    fk = forward_kinematics(skel, sample_motion("walk"))
    assert list(fk) == list(skel.bone_names) and len(fk) == 31
    assert fk.positions.shape == (fk.num_frames, 31, 3)
    assert np.array_equal(fk.positions[:, fk.index("lfoot")], fk["lfoot"])
    assert np.array_equal(fk.frame(5), fk.positions[5])
    assert fk.parents[0] == -1 and fk.names[fk.parents[fk.index("ltibia")]] == "lfemur"
    with pytest.raises(KeyError, match="no joint 'hip'"):
        fk["hip"]


def test_translation_dofs_are_refused():
    skel = Skeleton([Bone("a", (0, 1, 0), 1.0, dof=("tx", "rx"))], {"root": ["a"]})
    with pytest.raises(ValueError, match="translation dof 'tx'"):
        forward_kinematics(skel, Motion.zeros(skel, 2))


def test_motion_must_fit_the_skeleton(mocap_dir):
    skel = read_asf(mocap_dir / "07.asf")
    other = sample_skeleton()
    with pytest.raises(TypeError):
        forward_kinematics(skel, {"root": np.zeros((1, 6))})
    tiny = Skeleton([Bone("lfemur", (0, -1, 0), 1.0, dof=("rx",))], {"root": ["lfemur"]})
    with pytest.raises(ValueError, match="does not fit the skeleton"):
        forward_kinematics(other, Motion.zeros(tiny, 1))


# -- re-rooting ------------------------------------------------------------------------
@pytest.mark.parametrize("new_root", ["ltoes", "rfoot", "head", "lthumb", "lowerback", "rhipjoint"])
def test_rerooting_gives_the_same_world_positions(clip, new_root):
    skel, motion = clip
    motion = motion.select(slice(0, None, 5))
    fk = forward_kinematics(skel, motion)
    re = forward_kinematics_rerooted(skel, motion, new_root, fk[new_root], fk.rotations[new_root])
    scale = np.abs(fk.positions).max()
    assert np.abs(re.positions - fk.positions).max() < 1e-12 * scale * 10
    for n in fk.names:
        assert np.abs(re.rotations[n] - fk.rotations[n]).max() < 1e-12


def test_rerooting_does_not_use_the_root_channels():
    """Only the joint angles enter; the old root follows from the planted bone."""
    skel = sample_skeleton()
    motion = sample_motion("walk").select(slice(0, 40))
    fk = forward_kinematics(skel, motion)
    moved = motion.copy()
    moved.channels["root"][:] = 0.0
    re = forward_kinematics_rerooted(skel, moved, "lfoot", fk["lfoot"], fk.rotations["lfoot"])
    assert np.allclose(re.positions, fk.positions, atol=1e-9)


def test_a_planted_foot_stays_put_when_the_knee_bends():
    """What re-rooting makes easy: with the foot as the root, a knee angle moves the body, not the foot."""
    skel = sample_skeleton()
    motion = sample_motion("walk").select(slice(0, 1))
    bent = motion.copy()
    bent.channels["ltibia"][:] += 30.0
    fk0 = forward_kinematics(skel, motion)
    fk1 = forward_kinematics(skel, bent)
    assert np.linalg.norm(fk1["lfoot"] - fk0["lfoot"]) > 1.0  # rooted at the pelvis, the foot moves
    re = forward_kinematics_rerooted(skel, bent, "lfoot", fk0["lfoot"], fk0.rotations["lfoot"])
    assert np.allclose(re["lfoot"], fk0["lfoot"])
    assert np.linalg.norm(re["root"] - fk0["root"]) > 1.0  # ... rooted at the foot, the pelvis moves


def test_rerooted_hierarchy():
    skel = sample_skeleton()
    tree = rerooted_hierarchy(skel, "ltoes")
    edges = {frozenset((p, c)) for p, cs in tree.items() for c in cs}
    original = {frozenset((skel.parent(n), n)) for n in skel.bone_names[1:]}
    assert edges == original
    assert tree["ltoes"] == ("lfoot",) and tree["lfoot"] == ("ltibia",)
    assert set(tree["root"]) == {"rhipjoint", "lowerback"}
    assert rerooted_hierarchy(skel, "root") == skel.hierarchy
    with pytest.raises(KeyError):
        rerooted_hierarchy(skel, "tail")


def test_column_form_equals_matrix_form(clip):
    """FK applies M's elementary rotations to columns; local_rotations builds C M C^-1 with
    matrix_from_euler. G_b = G_parent L_b must hold for every bone and frame."""
    from kinlab.mocap import local_rotations

    skel, motion = clip
    motion = motion.select(slice(0, None, 11))
    fk = forward_kinematics(skel, motion)
    L = local_rotations(skel, motion)
    for n in skel.bone_names[1:]:
        Gp = fk.rotations[skel.parent(n)]
        expected = Gp if L[n] is None else Gp @ L[n]
        assert np.abs(fk.rotations[n] - expected).max() < 1e-12, n
