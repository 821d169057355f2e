"""Reading and writing ASF/AMC: every real clip, round trips, line ends, dof orders."""

from __future__ import annotations

import numpy as np
import pytest

from _mocap_cases import CLIP_IDS, CLIPS, bench_mocap, clip_paths
from kinlab.mocap import (
    Bone,
    Motion,
    ParseError,
    Root,
    Skeleton,
    format_amc,
    format_asf,
    forward_kinematics,
    parse_amc,
    parse_asf,
    read_amc,
    read_asf,
    sample_motion,
    sample_skeleton,
    write_amc,
    write_asf,
)
from kinlab.mocap import amc as amc_module
from kinlab.transforms import rotation_x, rotation_y, rotation_z

CMU_TREE = {
    "root": ("lhipjoint", "rhipjoint", "lowerback"),
    "lhipjoint": ("lfemur",), "lfemur": ("ltibia",), "ltibia": ("lfoot",), "lfoot": ("ltoes",),
    "rhipjoint": ("rfemur",), "rfemur": ("rtibia",), "rtibia": ("rfoot",), "rfoot": ("rtoes",),
    "lowerback": ("upperback",), "upperback": ("thorax",),
    "thorax": ("lowerneck", "lclavicle", "rclavicle"),
    "lowerneck": ("upperneck",), "upperneck": ("head",),
    "lclavicle": ("lhumerus",), "lhumerus": ("lradius",), "lradius": ("lwrist",),
    "lwrist": ("lhand", "lthumb"), "lhand": ("lfingers",),
    "rclavicle": ("rhumerus",), "rhumerus": ("rradius",), "rradius": ("rwrist",),
    "rwrist": ("rhand", "rthumb"), "rhand": ("rfingers",),
}


@pytest.fixture(params=CLIPS, ids=CLIP_IDS)
def clip(request):
    asf, amc = clip_paths(request, request.param)
    return request.param, asf, amc


def _oracle_values(path):
    """Every bone line's tokens as floats, straight from the text (an independent reader)."""
    B = bench_mocap()
    return B.plain_read_amc(path)


def test_every_clip_reads(clip):
    (_, _, _, frames, first, _), asf, amc = clip
    skel = read_asf(asf)
    motion = read_amc(amc, skel)
    assert len(skel.bone_names) == 31 and skel.bone_names[0] == "root"
    assert skel.hierarchy == CMU_TREE
    seen = {"root"}
    for n in skel.bone_names[1:]:
        assert skel.parent(n) in seen  # parents before children
        seen.add(n)
    assert motion.num_frames == frames
    assert motion.frame_numbers[0] == first
    assert np.array_equal(motion.frame_numbers, np.arange(first, first + frames))
    assert motion.fps == 120.0
    assert motion.skeleton is skel
    assert skel.units == {"mass": 1.0, "length": 0.45, "angle": "deg"}
    assert skel.num_knobs == 62  # 56 bone dofs + 6 root channels
    assert set(motion.channels) == set(skel.dof_bones)
    for n, a in motion.channels.items():
        assert a.shape == (frames, len(skel.bones[n].dof)) and a.dtype == np.float64


def test_values_are_the_files_numbers(clip):
    """Every channel value equals float() of the file's token: no clipping, no wrapping."""
    _, asf, amc = clip
    skel = read_asf(asf)
    motion = read_amc(amc, skel)
    frames, values = _oracle_values(amc)
    assert np.array_equal(motion.frame_numbers, frames)
    assert set(values) == set(motion.channels)
    for n, a in values.items():
        assert np.array_equal(motion.channels[n], a), n


def test_bone_definitions_are_the_files(mocap_dir):
    skel = read_asf(mocap_dir / "07.asf")
    b = skel.bones["lfoot"]
    assert b.id == 4
    assert b.direction.tolist() == [0.079671, -0.218894, 0.972491]
    assert b.length == 2.00008
    assert b.axis.tolist() == [-90.0, 7.62852e-016, 20.0]  # the Windows exponent
    assert b.axis_order == "XYZ"
    assert b.dof == ("rx", "rz")
    assert b.limits == ((-45.0, 90.0), (-70.0, 20.0))
    assert skel.bones["lhipjoint"].dof == () and skel.bones["lhipjoint"].limits == ()
    assert skel.root == Root(("TX", "TY", "TZ", "RX", "RY", "RZ"), "XYZ", (0, 0, 0), (0, 0, 0))
    assert skel.bones["root"].dof == ("tx", "ty", "tz", "rx", "ry", "rz")
    assert skel.name == "VICON" and skel.version == "1.10"
    assert skel.documentation[0].startswith(".ast/.asf automatically generated")


def test_limits_are_kept_not_applied(mocap_more_dir):
    """The backflip breaks its limits by hundreds of degrees; the values stay as written."""
    skel = read_asf(mocap_more_dir / "87.asf")
    motion = read_amc(mocap_more_dir / "87_backflip.amc", skel)
    assert np.abs(motion.channels["rthumb"]).max() > 800
    assert np.abs(motion.channels["root"][:, 3:]).max() > 540
    lo, hi = np.array(skel.bones["rthumb"].limits).T
    assert np.any((motion.channels["rthumb"] < lo) | (motion.channels["rthumb"] > hi))


def test_fast_and_careful_passes_agree(clip):
    _, asf, amc = clip
    skel = read_asf(asf)
    lines = amc.read_bytes().splitlines()
    h = amc_module._header_end(lines)
    fast = amc_module._parse_fast(lines, h, skel)
    assert fast is not None, "the fast pass should take every real clip"
    frames, channels = amc_module._parse_careful(list(map(bytes.split, lines)), h, skel, amc)
    assert np.array_equal(fast[0], frames)
    for n in channels:
        assert np.array_equal(fast[1][n], channels[n])


def test_round_trip_is_lossless(clip, tmp_path):
    _, asf, amc = clip
    skel = read_asf(asf)
    motion = read_amc(amc, skel)
    write_asf(skel, tmp_path / "x.asf")
    write_amc(motion, tmp_path / "x.amc")
    skel2 = read_asf(tmp_path / "x.asf")
    motion2 = read_amc(tmp_path / "x.amc", skel2)
    assert skel2 == skel
    assert motion2 == Motion(skel2, motion.channels, motion.frame_numbers, motion.fps, motion.header)
    assert np.array_equal(motion2.frame_numbers, motion.frame_numbers)
    for n in motion.channels:
        assert np.array_equal(motion2.channels[n], motion.channels[n])
    # writing again gives the same bytes (the written form is a fixed point)
    assert format_asf(skel2) == format_asf(skel)
    assert format_amc(motion2) == format_amc(motion)


def test_units_and_header_are_kept(mocap_dir, tmp_path):
    skel = read_asf(mocap_dir / "14.asf")
    motion = read_amc(mocap_dir / "14_24_f099-120.amc", skel)
    assert motion.header == ("#!OML:ASF F:\\VICON\\USERDATA\\INSTALL\\rory3\\rory3.ASF",
                             ":FULLY-SPECIFIED", ":DEGREES")
    text = format_asf(skel)
    assert ":units\n  mass 1.0\n  length 0.45\n  angle deg\n" in text
    assert format_amc(motion).startswith(
        "#!OML:ASF F:\\VICON\\USERDATA\\INSTALL\\rory3\\rory3.ASF\n:FULLY-SPECIFIED\n:DEGREES\n99\nroot ")


@pytest.mark.parametrize("ending", ["\n", "\r\n", "\r"], ids=["LF", "CRLF", "CR"])
def test_line_endings(clip, ending):
    (_, _, _, _, _, native), asf, amc = clip
    skel = read_asf(asf)
    motion = read_amc(amc, skel)
    asf_text = asf.read_bytes().decode().replace("\r\n", "\n").replace("\n", ending)
    amc_text = amc.read_bytes().replace(b"\r\n", b"\n").replace(b"\n", ending.encode())
    skel2 = parse_asf(asf_text, asf.name)
    assert skel2 == skel
    assert parse_amc(amc_text, skel2, path=amc.name) == Motion(skel2, motion.channels, motion.frame_numbers,
                                                               motion.fps, motion.header)


def test_crlf_native_files_are_crlf(mocap_dir):
    """The premise of the line-ending tests: 14.asf really is CRLF and 07.asf LF."""
    assert b"\r\n" in (mocap_dir / "14.asf").read_bytes()
    assert b"\r" not in (mocap_dir / "07.asf").read_bytes()


def test_fps_default_and_set(mocap_dir):
    skel = read_asf(mocap_dir / "09.asf")
    assert read_amc(mocap_dir / "09_06.amc", skel).fps == 120.0
    m = read_amc(mocap_dir / "09_06.amc", skel, fps=60)
    assert m.fps == 60.0 and m.duration == pytest.approx(140 / 60)
    with pytest.raises(ValueError, match="fps"):
        read_amc(mocap_dir / "09_06.amc", skel, fps=0)


def test_frame_numbers_may_start_anywhere():
    skel = sample_skeleton()
    motion = sample_motion("walk").select(slice(0, 5))
    for first in (0, 7, 100_000, -3):
        m = Motion(skel, motion.channels, np.arange(first, first + 5), header=motion.header)
        back = parse_amc(format_amc(m), skel)
        assert back.frame_numbers.tolist() == list(range(first, first + 5))
        assert back == m


def test_fast_pass_with_irregular_spacing():
    """Tabs, double and trailing blanks: the fast pass splits line by line, same values."""
    skel = sample_skeleton()
    motion = sample_motion("walk").select(slice(0, 6))
    text = format_amc(motion).encode()
    messy = text.replace(b" ", b" \t ", 40).replace(b"\n", b"  \n", 30)
    lines = messy.splitlines()
    h = amc_module._header_end(lines)
    assert amc_module._parse_fast(lines, h, skel) is not None
    back = parse_amc(messy, skel)
    assert np.array_equal(back.frame_numbers, motion.frame_numbers)
    assert all(np.array_equal(back.channels[n], motion.channels[n]) for n in motion.channels)


def test_bones_may_change_order_between_frames():
    """Legal but irregular: the careful pass reads it, with the same values."""
    skel = sample_skeleton()
    motion = sample_motion("walk").select(slice(0, 3))
    lines = format_amc(motion).splitlines()
    per = 1 + len(skel.dof_bones)
    h = len(motion.header)
    frame2 = lines[h + per:h + 2 * per]
    lines[h + per:h + 2 * per] = [frame2[0]] + frame2[1:][::-1]
    back = parse_amc("\n".join(lines) + "\n", skel)
    assert back == motion


def test_blank_lines_and_comments_between_frames():
    skel = sample_skeleton()
    motion = sample_motion("walk").select(slice(0, 3))
    text = format_amc(motion).replace("\n2\n", "\n\n# a comment\n   \n2\n")
    assert parse_amc(text, skel) == motion


def _tiny_skeleton(dof_a=("rx", "ry", "rz"), dof_b=("rz", "rx"), order=("TX", "TY", "TZ", "RX", "RY", "RZ"),
                   axis=(10.0, -20.0, 30.0)):
    bones = [Bone("a", (0, 1, 0), 2.0, axis, "XYZ", dof_a),
             Bone("b", (1, 0, 0), 1.5, (0, 0, 0), "XYZ", dof_b)]
    return Skeleton(bones, {"root": ["a"], "a": ["b"]}, Root(order))


def test_dof_order_comes_from_the_file():
    """``dof rz rx``: the values are (rz, rx) and rz is applied first: M = R_x R_z."""
    skel = _tiny_skeleton()
    rng = np.random.default_rng(5)
    ch = {"root": rng.uniform(-90, 90, (4, 6)), "a": rng.uniform(-90, 90, (4, 3)), "b": rng.uniform(-90, 90, (4, 2))}
    m = Motion(skel, ch)
    fk = forward_kinematics(skel, m)
    d = np.deg2rad
    for k in range(4):
        rx, ry, rz = d(ch["root"][k, 3:])
        G0 = rotation_z(rz) @ rotation_y(ry) @ rotation_x(rx)
        C = rotation_z(d(30)) @ rotation_y(d(-20)) @ rotation_x(d(10))
        ax, ay, az = d(ch["a"][k])
        Ga = G0 @ C @ rotation_z(az) @ rotation_y(ay) @ rotation_x(ax) @ C.T
        bz, bx = d(ch["b"][k])
        Gb = Ga @ rotation_x(bx) @ rotation_z(bz)
        assert np.allclose(fk.rotations["root"][k], G0, atol=1e-14)
        assert np.allclose(fk.rotations["a"][k], Ga, atol=1e-14)
        assert np.allclose(fk.rotations["b"][k], Gb, atol=1e-14)
        ea = ch["root"][k, :3] + Ga @ np.array([0, 2.0, 0])
        assert np.allclose(fk["a"][k], ea) and np.allclose(fk["b"][k], ea + Gb @ np.array([1.5, 0, 0]))
    # the same rotations written in the canonical order give the same FK
    skel2 = _tiny_skeleton(dof_b=("rx", "rz"))
    fk2 = forward_kinematics(skel2, Motion(skel2, {**ch, "b": ch["b"][:, ::-1]}))
    assert not np.allclose(fk2["b"], fk["b"])  # R_z R_x differs from R_x R_z ...
    skel3 = _tiny_skeleton(dof_a=("rz", "ry", "rx"))
    fk3 = forward_kinematics(skel3, Motion(skel3, {**ch, "a": ch["a"][:, ::-1]}))
    assert not np.allclose(fk3["a"], fk["a"])  # ... and the order of three rotations matters


def test_root_order_comes_from_the_file():
    """``order RZ RY RX TX TY TZ``: values in that order, rz applied first: R = R_x R_y R_z."""
    skel = _tiny_skeleton(order=("RZ", "RY", "RX", "TX", "TY", "TZ"))
    ch = {"root": np.array([[30.0, -40.0, 50.0, 1.0, 2.0, 3.0]]), "a": np.zeros((1, 3)), "b": np.zeros((1, 2))}
    fk = forward_kinematics(skel, Motion(skel, ch))
    d = np.deg2rad
    assert np.allclose(fk.rotations["root"][0], rotation_x(d(50)) @ rotation_y(d(-40)) @ rotation_z(d(30)))
    assert np.allclose(fk["root"][0], [1, 2, 3])
    text = format_asf(skel)
    assert "order RZ RY RX TX TY TZ" in text and parse_asf(text) == skel


def test_root_offsets():
    skel = Skeleton([Bone("a", (0, 1, 0), 2.0)], {"root": ["a"]},
                    Root(position=(1, 2, 3), orientation=(0, 90, 0)))
    fk = forward_kinematics(skel, Motion(skel, {"root": [[10.0, 0, 0, 0, 0, 0]]}))
    assert np.allclose(fk["root"][0], [11, 2, 3])
    assert np.allclose(fk.rotations["root"][0], rotation_y(np.pi / 2))


def test_radians_from_the_units():
    text = format_asf(_tiny_skeleton(axis=(0.0, 0.0, 0.0))).replace("angle deg", "angle rad")
    assert "angle rad" in text
    skel = parse_asf(text)
    assert not skel.degrees
    m = parse_amc(":FULLY-SPECIFIED\n:DEGREES\n1\nroot 0 0 0 0 0 0\na 1.5707963267948966 0 0\nb 0 0\n", skel)
    assert m.degrees
    fk = forward_kinematics(skel, m)  # :DEGREES in the AMC wins
    assert np.allclose(fk["a"][0], [0, 2 * np.cos(np.deg2rad(np.pi / 2)), 2 * np.sin(np.deg2rad(np.pi / 2))])
    m2 = parse_amc("1\nroot 0 0 0 0 0 0\na 1.5707963267948966 0 0\nb 0 0\n", skel)
    assert not m2.degrees and np.allclose(forward_kinematics(skel, m2)["a"][0], [0, 0, 2])


def test_motion_from_arrays_checks_its_input():
    skel = sample_skeleton()
    good = {k: np.zeros((4, len(skel.bones[k].dof))) for k in skel.dof_bones}
    m = Motion.from_arrays(skel, good, fps=30)
    assert m.num_frames == 4 and m.fps == 30 and m.frame_numbers.tolist() == [1, 2, 3, 4]
    with pytest.raises(ValueError, match="lacks 'lfemur'"):
        Motion(skel, {k: v for k, v in good.items() if k != "lfemur"})
    with pytest.raises(ValueError, match="has no dof"):
        Motion(skel, {**good, "lhipjoint": np.zeros((4, 1))})
    with pytest.raises(ValueError, match=r"shape \(F, 3\)"):
        Motion(skel, {**good, "lfemur": np.zeros((4, 2))})
    with pytest.raises(ValueError, match="frames"):
        Motion(skel, {**good, "lfemur": np.zeros((5, 3))})
    with pytest.raises(ValueError, match="frame_numbers"):
        Motion(skel, good, frame_numbers=[1, 2, 3])
    with pytest.raises(ValueError, match="NaN"):
        format_amc(Motion(skel, {**good, "ltibia": np.full((4, 1), np.nan)}))
    assert Motion(skel, {**good, "ltibia": np.zeros(4)}).channels["ltibia"].shape == (4, 1)


def test_motion_helpers():
    m = sample_motion("walk")
    sub = m.select(slice(10, 20))
    assert sub.num_frames == 10 and sub.frame_numbers[0] == m.frame_numbers[10]
    assert np.array_equal(m.channel("ltibia", "rx"), m.channels["ltibia"][:, 0])
    assert np.array_equal(m.channel("root", "TY"), m.channels["root"][:, 1])
    with pytest.raises(KeyError, match="no dof 'ry'"):
        m.channel("ltibia", "ry")
    c = m.copy()
    c.channels["lfemur"][:] = 0
    assert not np.all(m.channels["lfemur"] == 0)
    assert np.allclose(m.times[:3], [0, 1 / 120, 2 / 120])


def test_parse_error_is_a_value_error():
    with pytest.raises(ValueError) as info:
        parse_asf("", "empty.asf")
    assert isinstance(info.value, ParseError)
    assert info.value.path == "empty.asf" and info.value.line == 1
    assert str(info.value).startswith("empty.asf, line 1: ")
