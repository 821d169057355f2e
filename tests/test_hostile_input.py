"""Hostile input (issue 15): each case gives a clear error or the right answer.

One test (or a few) per bullet of the issue, in its order: AMC round trip of a clip with no
frames, byte-order marks, Motion headers, bone names the writers cannot round-trip, NaN
channels, a cut-off AMC file, quaternions of extreme size (and NaN ones), non-rotations
given to the geodesic angle, the joint-angle metrics and the heading, and the small ones
(``elementary_rotation``, ``parse_asf`` of bytes, NaN times in ``squad``, times that do not
increase in ``angular_velocity``).
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from kinlab import heading as H
from kinlab import interpolation as I
from kinlab import metrics as M
from kinlab import mocap
from kinlab import quaternions as Q
from kinlab import rotations as R
from kinlab.exercises._core import not_numbers
from kinlab.mocap import Bone, Motion, ParseError, Skeleton, TruncatedFileWarning

BOM = b"\xef\xbb\xbf"


@pytest.fixture(scope="module")
def walk():
    """Subject 07's slow walk (the bundled CMU clip) and its raw bytes."""
    asf, amc = mocap.cmu_clip_path("07_05")
    skel = mocap.read_asf(asf)
    return skel, mocap.read_amc(amc, skel), amc.read_bytes(), asf.read_bytes()


# -- a motion of zero frames ---------------------------------------------------------------

def test_zero_frames_round_trip():
    skel = mocap.sample_skeleton()
    empty = Motion.zeros(skel, 0)
    text = mocap.format_amc(empty)
    back = mocap.parse_amc(text, skel)
    assert back == empty and back.num_frames == 0
    assert all(back.channels[n].shape == (0, len(skel.bones[n].dof)) for n in skel.dof_bones)


def test_zero_frames_with_a_comment_header(tmp_path):
    skel = mocap.sample_skeleton()
    m = Motion(skel, Motion.zeros(skel, 0).channels, header=("# nothing yet", ":FULLY-SPECIFIED"))
    mocap.write_amc(m, tmp_path / "empty.amc")
    assert mocap.read_amc(tmp_path / "empty.amc", skel) == m


def test_zero_frames_and_no_header_is_refused_by_the_writer_not_misread():
    skel = mocap.sample_skeleton()
    m = Motion(skel, Motion.zeros(skel, 0).channels, header=())
    with pytest.raises(ValueError, match="empty file"):
        mocap.format_amc(m)
    with pytest.raises(ParseError, match="the file is empty"):  # the reader's side of the same rule
        mocap.parse_amc("", skel)


# -- byte-order marks ------------------------------------------------------------------------

def test_a_utf8_byte_order_mark_is_accepted_by_both_readers(walk, tmp_path):
    skel, motion, amc, asf = walk
    (tmp_path / "bom.asf").write_bytes(BOM + asf)
    (tmp_path / "bom.amc").write_bytes(BOM + amc)
    assert mocap.read_asf(tmp_path / "bom.asf") == skel
    assert mocap.read_amc(tmp_path / "bom.amc", skel) == motion
    assert mocap.parse_asf(BOM.decode() + asf.decode()) == skel   # as text, decoded with the mark
    assert mocap.parse_amc(BOM.decode() + amc.decode(), skel) == motion


def test_utf16_with_a_byte_order_mark_is_decoded(walk):
    skel, motion, amc, asf = walk
    assert mocap.parse_asf(asf.decode().encode("utf-16")) == skel
    assert mocap.parse_amc(amc.decode().encode("utf-16"), skel) == motion
    with pytest.raises(ParseError, match="UTF-16") as info:
        mocap.parse_amc(b"\xff\xfe\x00", skel, path="odd.amc")
    assert info.value.line == 1


# -- Motion.header ---------------------------------------------------------------------------

@pytest.mark.parametrize("line, phrase", [
    ("made by me", "must start with '#'"),
    ("# two\n1", "line break"),
    ("# two\r:DEGREES", "line break"),
])
def test_header_lines_that_would_not_read_back_are_refused(line, phrase):
    skel = mocap.sample_skeleton()
    with pytest.raises(ValueError, match=phrase):
        Motion(skel, Motion.zeros(skel, 2).channels, header=(":FULLY-SPECIFIED", line))


def test_header_as_one_string_is_refused():
    skel = mocap.sample_skeleton()
    with pytest.raises(TypeError, match="sequence of lines"):
        Motion(skel, Motion.zeros(skel, 1).channels, header=":DEGREES")


def test_header_blanks_are_normalised_as_the_reader_does():
    skel = mocap.sample_skeleton()
    m = Motion(skel, Motion.zeros(skel, 2).channels, header=("  # spaced  ", "", ":DEGREES"))
    assert m.header == ("# spaced", ":DEGREES")
    assert mocap.parse_amc(mocap.format_amc(m), skel) == m


_HEADER_CHARS = st.characters(blacklist_categories=("Cs",))


@given(st.lists(st.text(_HEADER_CHARS, max_size=12), max_size=4), st.integers(0, 2))
def test_every_accepted_header_reads_back(lines, frames):
    skel = mocap.sample_skeleton()
    try:
        m = Motion(skel, Motion.zeros(skel, frames).channels, header=lines)
        text = mocap.format_amc(m)
    except ValueError:
        return  # refused with a message: fine
    assert mocap.parse_amc(text, skel) == m


# -- bone names ------------------------------------------------------------------------------

@pytest.mark.parametrize("name", ["#x", ":x", "end", "End", "a,b", "l(x)", "a b", "", "\ud800"])
def test_bone_names_the_writers_cannot_round_trip_are_refused(name):
    with pytest.raises(ValueError, match="bone name"):
        Bone(name, (0, 0, 1), 1.0)


def test_the_asf_reader_refuses_them_with_a_line():
    text = mocap.format_asf(mocap.sample_skeleton()).replace("name lfemur", "name #lfemur")
    with pytest.raises(ParseError, match="starts with '#'") as info:
        mocap.parse_asf(text, "x.asf")
    assert text.splitlines()[info.value.line - 1].strip() == "name #lfemur"


def _chain(name, child="tip"):
    bones = [Bone(name, (0, 1, 0), 1.0, dof=("rx", "rz")), Bone(child, (0, 1, 0), 0.5, dof=("rx",))]
    return Skeleton(bones, {"root": [name], name: [child]})


_NAME_CHARS = st.characters(blacklist_categories=("Cs",), blacklist_characters="\x00")


@given(st.text(_NAME_CHARS, min_size=1, max_size=8))
def test_every_bone_name_bone_accepts_round_trips_through_asf_and_amc(name):
    try:
        skel = _chain(name)
    except ValueError:
        return  # refused with a message: fine
    back = mocap.parse_asf(mocap.format_asf(skel))
    assert back == skel
    m = Motion(skel, {"root": np.arange(12.0).reshape(2, 6), name: [[1.5, -2.0], [0.25, 3.0]], "tip": [4.0, 5.0]})
    assert mocap.parse_amc(mocap.format_amc(m), back) == m


def test_names_that_are_fine_still_work():
    for name in ("lfemur", "Bone_1", "12", "endsite", "ënd", "#"[1:] + "x#"):
        assert mocap.parse_asf(mocap.format_asf(_chain(name))) == _chain(name)


# -- NaN and infinite channels -----------------------------------------------------------------

@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
def test_motion_refuses_nonfinite_channels_and_says_where(value):
    skel = mocap.sample_skeleton()
    ch = {k: v.copy() for k, v in Motion.zeros(skel, 5).channels.items()}
    ch["lfemur"][3, 1] = value
    with pytest.raises(ValueError, match=r"channels\['lfemur'\] holds .* at frame index 3, dof 'ry'"):
        Motion(skel, ch)


# -- a cut-off AMC file ------------------------------------------------------------------------

def _cut_points(amc):
    """Byte offsets inside the last frame and in the middle of the file: after a bone's name, right
    after a frame number, in the middle of a number of a line that then lacks values, in a bone's name.

    (A cut among the digits of the very last number of a frame leaves a complete frame: no reader
    can tell.)
    """
    last = amc.rindex(b"\n517\n") + 1
    mid = amc.index(b"\n259\n") + 1
    return [len(amc) - 9, last + 4, last + 40, mid + 4, mid + 100, mid + 101, mid + 17]


def test_a_cut_off_amc_is_a_clear_error_that_says_how_to_get_the_complete_frames(walk):
    skel, motion, amc, _ = walk
    for cut in _cut_points(amc):
        with pytest.raises(ParseError, match=r"ends in the middle of frame (517|259)") as info:
            mocap.parse_amc(amc[:cut], skel, path="07_05.amc")
        msg = str(info.value)
        assert "truncated='drop'" in msg and ("516 complete frames" in msg or "258 complete frames" in msg), msg


def test_truncated_drop_returns_the_complete_frames_with_a_warning(walk, tmp_path):
    skel, motion, amc, _ = walk
    for cut in _cut_points(amc):
        (tmp_path / "cut.amc").write_bytes(amc[:cut])
        with pytest.warns(TruncatedFileWarning, match="ends in the middle of frame"):
            m = mocap.read_amc(tmp_path / "cut.amc", skel, truncated="drop")
        assert m.num_frames in (516, 258)
        assert m == motion.select(slice(0, m.num_frames))


def test_a_complete_file_does_not_warn_and_other_errors_are_not_called_truncation(walk):
    skel, motion, amc, _ = walk
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert mocap.parse_amc(amc, skel, truncated="drop") == motion
    lines = amc.split(b"\n")
    lines[10] = b"lfemur 1 2"                                   # a short line in frame 1, not at the end
    with pytest.raises(ParseError) as info:
        mocap.parse_amc(b"\n".join(lines), skel, truncated="drop")
    assert "ends in the middle" not in str(info.value)
    bad_last = amc.rstrip(b"\n") + b" 7 8 9"                    # too many values on the last line: no cut
    with pytest.raises(ParseError, match="needs 1 value") as info:
        mocap.parse_amc(bad_last, skel, truncated="drop")
    assert "ends in the middle" not in str(info.value)
    with pytest.raises(ValueError, match="'error' or 'drop'"):
        mocap.parse_amc(amc, skel, truncated="keep")


# -- quaternions of extreme size -----------------------------------------------------------------

@pytest.mark.parametrize("scale", [1e-320, 1e-200, 1e-150, 1.0, 1e150, 1e200, 1e307])
def test_normalize_scales_before_squaring(scale):
    q = np.array([1.0, -2.0, 2.0, 4.0]) * scale
    rtol = 1e-12 if scale > 1e-300 else 1e-3
    np.testing.assert_allclose(Q.normalize(q), np.array([1.0, -2.0, 2.0, 4.0]) / 5.0, rtol=rtol)
    assert np.isclose(Q.norm(q), 5.0 * scale, rtol=1e-12 if scale > 1e-300 else 1e-3)
    np.testing.assert_allclose(R.matrix_from_quaternion(q, normalize=True),
                               R.matrix_from_quaternion(np.array([1.0, -2.0, 2.0, 4.0]) / 5.0), atol=1e-12)


def test_the_issue_s_two_quaternions():
    np.testing.assert_array_equal(Q.normalize([1e200, 0, 0, 0]), [1.0, 0, 0, 0])
    np.testing.assert_array_equal(Q.normalize([1e-200, 0, 0, 0]), [1.0, 0, 0, 0])
    np.testing.assert_allclose(Q.multiply(Q.inverse([1e-200, 0, 1e-200, 0]), [1e-200, 0, 1e-200, 0]), [1, 0, 0, 0])
    with pytest.raises(ValueError, match="zero quaternion"):
        Q.normalize([0.0, 0, 0, 0])


@pytest.mark.parametrize("bad", [[np.nan, 0, 0, 0], [1, np.inf, 0, 0], [[1, 0, 0, 0], [0, 0, -np.inf, 0]]])
def test_nonfinite_quaternions_are_refused_where_normalize_is_asked(bad):
    for f in (Q.normalize, lambda q: R.matrix_from_quaternion(q, normalize=True),
              lambda q: Q.rotate(q, [1.0, 0, 0], normalize=True), lambda q: Q.log(q, normalize=True)):
        with pytest.raises(ValueError, match="NaN or infinity"):
            f(bad)
    with pytest.raises(ValueError, match="not a unit quaternion: it holds NaN or infinity"):
        R.matrix_from_quaternion(bad)                                  # says NaN, not "|q| = nan, off by nan"
    with pytest.raises(ValueError, match="keys is not a unit quaternion: it holds NaN or infinity"):
        Q.check_unit(bad, "keys")


def test_a_nan_quaternion_never_gives_a_nan_matrix():
    for normalize in (False, True):
        with pytest.raises(ValueError, match="NaN or infinity"):
            R.matrix_from_quaternion([np.nan, 0, 0, 0], normalize=normalize)
    many = np.tile([1.0, 0, 0, 0], (5000, 1))                          # the blockwise path: one bad row
    many[4321, 2] = np.nan
    with pytest.raises(ValueError, match=r"1 of 5000; the first at index \(4321,\)"):
        R.matrix_from_quaternion(many)
    with pytest.raises(ValueError, match=r"1 of 5000; the first at index \(4321,\)"):
        R.matrix_from_quaternion(many, normalize=True)
    later = np.tile([1.0, 0, 0, 0], (R._MAT_BLOCK + 50, 1))              # a bad row in a later block
    later[R._MAT_BLOCK + 7, 0] = 1.5
    with pytest.raises(ValueError, match=rf"\|q\| = 1.5, off by 0.5 .*\(1 of {R._MAT_BLOCK + 50} are off"):
        R.matrix_from_quaternion(later)


@given(st.floats(-300, 300), st.lists(st.floats(-1, 1, allow_nan=False), min_size=4, max_size=4))
def test_normalize_matches_the_scaled_formula(e, comps):
    u = np.array(comps)
    if np.max(np.abs(u)) < 1e-3:
        return
    got = Q.normalize(u * 10.0 ** e)
    np.testing.assert_allclose(got, u / np.linalg.norm(u), atol=1e-12)
    assert abs(np.linalg.norm(got) - 1) < 1e-15 * 4


# -- non-rotations in the geodesic angle -----------------------------------------------------------

@pytest.mark.parametrize("M_", [np.diag([1.0, 1.0, -1.0]), 2 * np.eye(3), np.diag([1.0, 0.5, 1.0]),
                                np.full((3, 3), np.nan)])
def test_angle_between_refuses_non_rotations(M_):
    with pytest.raises(ValueError, match="not a rotation matrix"):
        R.angle_between(M_, np.eye(3))
    with pytest.raises(ValueError, match="not a rotation matrix"):
        R.angle_between(np.eye(3), np.stack([np.eye(3), M_]))
    with pytest.raises(ValueError, match="not a rotation matrix"):
        M.joint_angles(M_[None], np.eye(3)[None])
    with pytest.raises(ValueError, match="not a rotation matrix"):
        M.joint_angle_distance(np.eye(3)[None], M_[None])


def test_angle_between_still_measures_rotations_and_can_skip_the_check():
    A = R.matrix_from_axis_angle([0, 0, 1], 0.3)
    assert np.isclose(R.angle_between(np.eye(3), A), 0.3)
    assert R.angle_between(np.diag([1.0, 1.0, -1.0]), np.eye(3), check=False) == 0.0  # the old answer, on request


def test_a_nan_matrix_is_called_nan_not_a_bad_determinant():
    with pytest.raises(ValueError, match=r"R1 is not a rotation matrix: it holds NaN or infinity \(1 of 2 matrices\)"):
        R.angle_between(np.stack([np.eye(3), np.full((3, 3), np.nan)]), np.eye(3))


# -- non-rotations in the joint-angle metrics and the heading -------------------------------------

_NOT_ROTATIONS = [np.diag([1.0, 1.0, -1.0]), -np.eye(3), 2 * np.eye(3), np.diag([1.0, 0.5, 1.0]),
                  R.matrix_from_axis_angle([0, 1, 0], 0.4) + 1e-4, np.full((3, 3), np.inf)]


@pytest.mark.parametrize("M_", _NOT_ROTATIONS)
def test_joint_angle_metrics_refuse_non_rotations_and_name_the_argument(M_):
    skel = mocap.sample_skeleton()
    J = len(M.joint_names(skel))
    good = np.tile(np.eye(3), (J, 1, 1))
    bad = good.copy()
    bad[J // 2] = M_
    for f in (M.joint_angles, M.joint_angle_distance,
              lambda a, b: M.weighted_joint_angle_distance(a, b, skel)):
        with pytest.raises(ValueError, match="Ra is not a rotation matrix"):
            f(bad, good)
        with pytest.raises(ValueError, match="Rb is not a rotation matrix"):
            f(np.stack([good, good]), np.stack([good, bad]))


@pytest.mark.parametrize("M_", _NOT_ROTATIONS)
@pytest.mark.parametrize("method", ["yxz", "yzx", "swing-twist"])
def test_yaw_of_refuses_non_rotations(M_, method):
    with pytest.raises(ValueError, match="R is not a rotation matrix"):
        H.yaw_of(M_, method)
    with pytest.raises(ValueError, match=r"R is not a rotation matrix.*\(1 of 3 matrices"):
        H.yaw_of(np.stack([np.eye(3), M_, np.eye(3)]), method)


def test_the_checks_can_be_skipped_and_give_the_old_numbers():
    flip = np.diag([1.0, 1.0, -1.0])          # a mirror: "plausible" numbers that are no angle
    assert M.joint_angles(flip[None], np.eye(3)[None], check=False)[0] == 0.0
    assert M.joint_angle_distance(flip[None], np.eye(3)[None], check=False) == 0.0
    assert M.weighted_joint_angle_distance(flip[None], np.eye(3)[None], mocap.sample_skeleton(), "uniform",
                                           joints=["lfemur"], check=False) == 0.0
    assert abs(H.yaw_of(flip, check=False)) == np.pi


def test_rotations_with_round_off_and_real_clips_are_never_refused():
    G = R.matrix_from_axis_angle([0.3, 1.0, -0.2], 2.0)
    noisy = G + 1e-9 * np.random.default_rng(0).standard_normal((3, 3))   # far inside the 1e-6 tolerance
    assert np.isclose(H.yaw_of(noisy), H.yaw_of(G, check=False))
    assert np.isclose(M.joint_angles(noisy[None], G[None])[0], 0.0, atol=1e-8)
    skel, motion = mocap.cmu_clip("07_05")
    _, root = mocap.root_transform(skel, motion)
    assert H.yaw_of(root).shape == (motion.num_frames,)
    Ra = M.joint_rotations(motion)
    assert np.all(np.isfinite(M.joint_angle_distance(Ra[:-1], Ra[1:])))
    assert H.wash(motion).num_frames == motion.num_frames


def test_real_cmu_clips_in_shared_pass_the_checks(mocap_dir, mocap_more_dir):
    for d in (mocap_dir, mocap_more_dir):
        for amc in sorted(d.glob("*.amc")):
            asf = d / (amc.name.split("_")[0] + ".asf")
            skel = mocap.read_asf(asf)
            motion = mocap.read_amc(amc, skel)
            _, root = mocap.root_transform(skel, motion)
            for method in ("yxz", "yzx", "swing-twist"):
                H.yaw_of(root, method)
            Ra = M.joint_rotations(motion)
            M.weighted_joint_angle_distance(Ra[:-1], Ra[1:], skel)
            H.split_yaw(root)


# -- the small ones ------------------------------------------------------------------------------

@pytest.mark.parametrize("axis", [-1, 3, "w", "xy", True, 1.5, None])
def test_elementary_rotation_refuses_an_unknown_axis(axis):
    with pytest.raises(ValueError, match="axis must be 'x', 'y', 'z' or 0, 1, 2"):
        R.elementary_rotation(axis, 0.1)


def test_elementary_rotation_axes():
    for name, k in (("x", 0), ("Y", 1), ("z", 2)):
        np.testing.assert_array_equal(R.elementary_rotation(name, 0.4), R.elementary_rotation(k, 0.4))
        np.testing.assert_array_equal(R.elementary_rotation(np.int64(k), 0.4), R.elementary_rotation(k, 0.4))


def test_parse_asf_reads_bytes_and_says_what_is_wrong_with_other_types(walk):
    skel, _, _, asf = walk
    assert mocap.parse_asf(asf) == skel
    assert mocap.parse_asf(bytearray(asf)) == skel
    for wrong in (mocap.cmu_clip_path("07_05")[0], 42, None):
        with pytest.raises(TypeError, match=r"parse_asf takes the text of an ASF file \(str or bytes\)"):
            mocap.parse_asf(wrong)
    with pytest.raises(ParseError, match="read_asf"):
        mocap.parse_asf(str(mocap.cmu_clip_path("07_05")[0]))
    with pytest.raises(ParseError, match="read_amc"):
        mocap.parse_amc(str(mocap.cmu_clip_path("07_05")[1]), skel)
    with pytest.raises(TypeError, match="parse_amc takes the text"):
        mocap.parse_amc(mocap.cmu_clip_path("07_05")[1], skel)


@pytest.mark.parametrize("t", [np.nan, [0.5, np.nan], np.inf, [-np.inf, 1.0]])
def test_squad_and_piecewise_slerp_refuse_nonfinite_times(t):
    keys = R.quaternion_from_axis_angle([[0, 0, 1]] * 3, [0.0, 1.0, 2.0])
    for f in (I.squad, I.piecewise_slerp):
        with pytest.raises(ValueError, match="t must be finite") as info:
            f(keys, t)
        assert "q1" not in str(info.value)


@pytest.mark.parametrize("t", [[0.0, 1.0, 1.0, 2.0], [0.0, 2.0, 1.0, 3.0], [3.0, 2.0, 1.0, 0.0],
                               [0.0, np.nan, 2.0, 3.0]])
def test_angular_velocity_refuses_times_that_do_not_increase(t):
    q = R.quaternion_from_axis_angle([[0, 0, 1]] * 4, [0.0, 0.1, 0.2, 0.3])
    with pytest.raises(ValueError, match="strictly increasing"):
        I.angular_velocity(q, t)


def test_angular_velocity_of_increasing_uneven_times():
    t = np.array([0.0, 0.5, 2.0, 2.5])
    q = R.quaternion_from_axis_angle([[0, 0, 1]] * 4, 0.4 * t)
    np.testing.assert_allclose(I.angular_velocity(q, t), [[0, 0, 0.4]] * 4, atol=1e-12)


# --- found while reviewing: an unknown bone, a bare object --------------------------------

def test_motion_channel_of_an_unknown_bone_names_the_bones():
    skel, motion = mocap.cmu_clip("07_05")
    with pytest.raises(KeyError, match=r"no bone 'lfemr' in skeleton .*bones with channels are: root, lfemur"):
        motion.channel("lfemr", "rx")
    with pytest.raises(KeyError, match=r"bone 'lfemur' has no dof 'tx'"):
        motion.channel("lfemur", "tx")
    np.testing.assert_array_equal(motion.channel("lfemur", "RX"), motion.channels["lfemur"][:, 0])


@pytest.mark.parametrize("got", [object(), [1.0, object()], np.array(object())])
def test_a_checker_refuses_a_bare_object_in_one_sentence(got):
    msg = not_numbers(got)                                # used to recurse without end on object()
    assert msg.startswith("expected numbers, got an object of type object")
