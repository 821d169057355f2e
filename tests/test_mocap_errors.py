"""Malformed ASF/AMC input: a ParseError naming the file, the line and what was expected.

Each case edits one line of a valid file (the bundled sample, and real CMU files with
their own line ends) and checks the error's line, its file name and its message.
"""

from __future__ import annotations

import re

import pytest

from kinlab.mocap import (
    ParseError,
    format_amc,
    format_asf,
    parse_amc,
    parse_asf,
    read_amc,
    read_asf,
    sample_motion,
    sample_skeleton,
)


def _lines(text):
    return text.replace("\r\n", "\n").split("\n")


def _find(lines, pattern, start=0):
    """Index of the first line (from ``start``) whose stripped text matches ``pattern``."""
    rx = re.compile(pattern)
    for k in range(start, len(lines)):
        if rx.match(lines[k].strip()):
            return k
    raise AssertionError(f"no line matches {pattern!r}")


def _expect(fn, text, line, *phrases, name):
    with pytest.raises(ParseError) as info:
        fn(text)
    err = info.value
    assert isinstance(err, ValueError)
    msg = str(err)
    assert err.line == line, msg
    assert msg.startswith(f"{name}, line {line}: "), msg
    assert err.path.endswith(name)
    for p in phrases:
        assert p in msg, msg
    return err


@pytest.fixture(params=["sample", "cmu-14-crlf"])
def files(request):
    """(asf text, amc text, line end, asf name, amc name) of a valid pair."""
    if request.param == "sample":
        return format_asf(sample_skeleton()), format_amc(sample_motion("walk").select(slice(0, 4))), "\n", \
            "sample.asf", "sample_walk.amc"
    d = request.getfixturevalue("mocap_dir")
    return (d / "14.asf").read_bytes().decode(), (d / "14_24_f099-120.amc").read_bytes().decode(), "\r\n", \
        "14.asf", "14_24_f099-120.amc"


# -- AMC ------------------------------------------------------------------------------
def _amc_case(files, edit):
    asf, amc, eol, asf_name, amc_name = files
    skel = parse_asf(asf, asf_name)
    lines = _lines(amc)
    line = edit(lines)
    return skel, eol.join(lines), line, amc_name


def _run_amc(files, edit, *phrases):
    skel, text, line, name = _amc_case(files, edit)
    return _expect(lambda t: parse_amc(t, skel, path="data/" + name), text, line, *phrases, name=name)


def _bone_line(lines, bone, frame=1):
    k = -1
    for _ in range(frame):
        k = _find(lines, rf"{bone}\b", k + 1)
    return k


def test_amc_too_few_values(files):
    def edit(lines):
        k = _bone_line(lines, "lfemur")
        lines[k] = " ".join(lines[k].split()[:-1])
        return k + 1
    _run_amc(files, edit, "bone 'lfemur' needs 3 values (rx ry rz), got 2")


def test_amc_too_many_values(files):
    def edit(lines):
        k = _bone_line(lines, "ltibia", 2)
        lines[k] += " 1.5"
        return k + 1
    _run_amc(files, edit, "bone 'ltibia' needs 1 value (rx), got 2")


def test_amc_no_values(files):
    def edit(lines):
        k = _bone_line(lines, "lfoot")
        lines[k] = "lfoot"
        return k + 1
    _run_amc(files, edit, "bone 'lfoot' needs 2 values (rx rz), got 0")


def test_amc_root_needs_six(files):
    def edit(lines):
        k = _bone_line(lines, "root", 3)
        lines[k] = "root 1 2 3 4 5"
        return k + 1
    _run_amc(files, edit, "bone 'root' needs 6 values (tx ty tz rx ry rz), got 5")


@pytest.mark.parametrize("token, what", [
    ("nan", "is not a finite number"), ("-inf", "is not a finite number"), ("Infinity", "is not a finite number"),
    ("1e999", "is not a finite number"), ("abc", "expected a number, got 'abc'"),
    ("1.2.3", "expected a number"), ("1_0", "expected a number, got '1_0'"), ("0x10", "expected a number"),
    ("--1", "expected a number"), ("", None)])
def test_amc_value_not_a_finite_number(files, token, what):
    def edit(lines):
        k = _bone_line(lines, "lhumerus", 2)
        t = lines[k].split()
        t[2] = token
        lines[k] = " ".join(t)
        return k + 1
    if what is None:  # an empty token is one value too few
        _run_amc(files, edit, "bone 'lhumerus' needs 3 values (rx ry rz), got 2")
    else:
        _run_amc(files, edit, "bone 'lhumerus' ry: ", what)


def test_amc_unknown_bone(files):
    def edit(lines):
        k = _bone_line(lines, "rtoes", 2)
        lines[k] = lines[k].replace("rtoes", "rtoe")
        return k + 1
    _run_amc(files, edit, "unknown bone 'rtoe'")


def test_amc_bone_without_dof(files):
    def edit(lines):
        k = _bone_line(lines, "lfemur")
        lines.insert(k, "lhipjoint 1 2 3")
        return k + 1
    _run_amc(files, edit, "bone 'lhipjoint' has no dof")


def test_amc_same_bone_twice(files):
    def edit(lines):
        k = _bone_line(lines, "thorax", 2)
        lines.insert(k + 3, lines[k])
        return k + 4
    err = _run_amc(files, edit, "bone 'thorax' appears twice in frame")
    assert "first on line" in str(err)


def test_amc_bone_missing_from_a_frame(files):
    def edit(lines):
        f = _find(lines, r"\d+$")
        f = _find(lines, r"\d+$", f + 1)  # the second frame
        k = _bone_line(lines, "head", 2)
        del lines[k]
        return f + 1
    _run_amc(files, edit, "has no line for bone 'head'")


def test_amc_bone_before_the_first_frame(files):
    def edit(lines):
        f = _find(lines, r"\d+$")
        del lines[f]
        return f + 1
    _run_amc(files, edit, "expected a frame number (an integer) before the first bone line")


def test_amc_keyword_after_frames(files):
    def edit(lines):
        k = _bone_line(lines, "lhand", 2)
        lines.insert(k, ":DEGREES")
        return k + 1
    _run_amc(files, edit, "keyword ':DEGREES' after the first frame")


def test_amc_bad_frame_number(files):
    def edit(lines):
        f = _find(lines, r"\d+$")
        f = _find(lines, r"\d+$", f + 1)
        lines[f] = lines[f] + ".5"
        return f + 1
    _run_amc(files, edit, "expected a frame number (an integer) or a bone line")


def test_amc_empty_file(files):
    asf, _, _, asf_name, _ = files
    skel = parse_asf(asf, asf_name)
    for text in ("", "\n", "   \r\n\t\n"):
        _expect(lambda t: parse_amc(t, skel, path="x.amc"), text, max(1, len(text.splitlines())),
                "the file is empty", name="x.amc")


def test_amc_no_frames_is_a_motion_of_zero_frames(files):
    """A header and no frame is what format_amc writes for an empty motion: it reads back, not an error."""
    asf, _, _, asf_name, _ = files
    skel = parse_asf(asf, asf_name)
    m = parse_amc("# header only\n:FULLY-SPECIFIED\n:DEGREES\n", skel, path="x.amc")
    assert m.num_frames == 0 and m.header == ("# header only", ":FULLY-SPECIFIED", ":DEGREES")
    assert all(m.channels[n].shape == (0, len(skel.bones[n].dof)) for n in skel.dof_bones)


def test_amc_read_names_the_file(tmp_path):
    skel = sample_skeleton()
    p = tmp_path / "broken.amc"
    p.write_text(":DEGREES\n1\nroot 1 2 3\n")
    with pytest.raises(ParseError) as info:
        read_amc(p, skel)
    assert info.value.path == str(p) and info.value.line == 3
    assert str(info.value).startswith("broken.amc, line 3: bone 'root' needs 6 values")


# -- ASF ------------------------------------------------------------------------------
def _run_asf(files, edit, *phrases):
    asf, _, eol, name, _ = files
    lines = _lines(asf)
    line = edit(lines)
    return _expect(lambda t: parse_asf(t, "some/dir/" + name), eol.join(lines), line, *phrases, name=name)


def _field(lines, bone, field):
    k = _find(lines, rf"name {bone}$")
    return _find(lines, rf"{field}\b", k)


def test_asf_direction_too_few_values(files):
    def edit(lines):
        k = _field(lines, "ltibia", "direction")
        lines[k] = " ".join(lines[k].split()[:-1])
        return k + 1
    _run_asf(files, edit, "bone 'ltibia' direction needs 3 numbers, got 2")


def test_asf_direction_too_many_values(files):
    def edit(lines):
        k = _field(lines, "head", "direction")
        lines[k] += " 0.5"
        return k + 1
    _run_asf(files, edit, "bone 'head' direction needs 3 numbers, got 4")


def test_asf_axis_needs_an_order(files):
    def edit(lines):
        k = _field(lines, "lradius", "axis")
        lines[k] = " ".join(lines[k].split()[:-1])
        return k + 1
    _run_asf(files, edit, "bone 'lradius' axis needs 3 angles and an order")


@pytest.mark.parametrize("token, what", [("nan", "not a finite number"), ("1e400", "not a finite number"),
                                         ("x1", "expected a number, got 'x1'")])
def test_asf_value_not_a_finite_number(files, token, what):
    def edit(lines):
        k = _field(lines, "lfemur", "length")
        lines[k] = "length " + token
        return k + 1
    _run_asf(files, edit, "bone 'lfemur' length", what)


def test_asf_limits_count(files):
    def edit(lines):
        k = _field(lines, "lhumerus", "limits")
        del lines[k + 1]
        return k + 2  # the last limits line read
    _run_asf(files, edit, "bone 'lhumerus' needs 3 limit pairs (one per dof rx ry rz), got 2")


def test_asf_unknown_dof(files):
    def edit(lines):
        k = _field(lines, "lwrist", "dof")
        lines[k] = "dof ry rw"
        return k + 1
    _run_asf(files, edit, "bone 'lwrist': unknown dof 'rw'")


def test_asf_duplicate_bone(files):
    def edit(lines):
        k = _find(lines, r"name rhumerus$")
        lines[k] = "name lhumerus"
        return k + 1
    _run_asf(files, edit, "bone 'lhumerus' is defined twice (first on line")


def test_asf_bone_without_end(files):
    def edit(lines):
        k = _field(lines, "lfemur", "end")
        del lines[k]
        return k + 1  # the next 'begin'
    _run_asf(files, edit, "'begin' inside the bone block that starts on line")


def test_asf_bone_without_name(files):
    def edit(lines):
        k = _find(lines, r"name upperback$")
        del lines[k]
        return _find(lines, r"end$", k) + 1
    _run_asf(files, edit, "has no 'name' field")


def test_asf_hierarchy_names_an_undefined_bone(files):
    def edit(lines):
        k = _find(lines, r"lfemur ltibia$")
        lines[k] = lines[k].replace("ltibia", "ltibiaa")
        return k + 1
    _run_asf(files, edit, "hierarchy names an undefined bone 'ltibiaa'")


def test_asf_hierarchy_undefined_parent(files):
    def edit(lines):
        k = _find(lines, r"upperback thorax$")
        lines[k] = "upperbak thorax"
        return k + 1
    _run_asf(files, edit, "hierarchy names an undefined bone 'upperbak'")


def test_asf_bone_with_two_parents(files):
    def edit(lines):
        k = _find(lines, r"lhand lfingers$")
        lines[k] = "lhand lfingers lthumb"
        return k + 1
    _run_asf(files, edit, "bone 'lthumb' already has the parent 'lwrist'")


def test_asf_bone_missing_from_hierarchy(files):
    def edit(lines):
        k = _find(lines, r"rhand rfingers$")
        del lines[k]
        return _find(lines, r"end$", k) + 1
    _run_asf(files, edit, "bone 'rfingers'", "does not appear in ':hierarchy'")


@pytest.mark.parametrize("section", [":root", ":bonedata", ":hierarchy"])
def test_asf_missing_section(files, section):
    def edit(lines):
        if section == ":hierarchy":
            k = _find(lines, r":hierarchy")
            del lines[k:]
        elif section == ":bonedata":
            a, b = _find(lines, r":bonedata"), _find(lines, r":hierarchy")
            del lines[a:b]
            return _find(lines, r":hierarchy") + 1  # the hierarchy comes too early
        else:
            a, b = _find(lines, r":root"), _find(lines, r":bonedata")
            del lines[a:b]
            return _find(lines, r":bonedata") + 1
        return len(lines)
    if section == ":hierarchy":
        _run_asf(files, edit, "no ':hierarchy' section")
    elif section == ":bonedata":
        _run_asf(files, edit, "':hierarchy' before ':bonedata'")
    else:
        _run_asf(files, edit, "':bonedata' before ':root'")


def test_asf_missing_section_at_the_end(files):
    asf, _, eol, name, _ = files
    lines = _lines(asf)
    a = _find(lines, r":bonedata")
    text = eol.join(lines[:a])  # :root present, no bones, no hierarchy
    _expect(lambda t: parse_asf(t, name), text, len(_lines(text)), "no ':bonedata' section", name=name)


def test_asf_root_order_unknown_channel(files):
    def edit(lines):
        k = _find(lines, r"order\b")
        lines[k] = "order TX TY TZ RX RY RW"
        return k + 1
    _run_asf(files, edit, "root order: unknown channel 'RW'")


def test_asf_section_twice(files):
    def edit(lines):
        k = _find(lines, r":name")
        lines.insert(k + 1, ":name again")
        return k + 2
    _run_asf(files, edit, "section ':name' appears twice")


def test_asf_unknown_sections_are_ignored(files):
    asf, _, eol, name, _ = files
    lines = _lines(asf)
    k = _find(lines, r":root")
    lines[k:k] = [":vendor-extension", "  anything 1 2 3", "  more text"]
    assert parse_asf(eol.join(lines), name) == parse_asf(asf, name)


@pytest.mark.parametrize("text", ["", "\n\n", "# only a comment\n", "  # indented comment\r\n"])
def test_asf_empty_file(text):
    n = max(1, len(_lines(text)) - (1 if text.endswith("\n") else 0))
    _expect(lambda t: parse_asf(t, "x.asf"), text, n, "the file is empty", name="x.asf")


def test_asf_read_names_the_file(tmp_path):
    p = tmp_path / "bad.asf"
    p.write_text(":version 1.10\n:root\n  order TX TY\n  position 0 0\n")
    with pytest.raises(ParseError) as info:
        read_asf(p)
    assert info.value.line == 4 and info.value.path == str(p)
    assert str(info.value) == "bad.asf, line 4: root position needs 3 numbers, got 2"


def test_amc_frame_number_too_large(files):
    """Found by the fuzzer: a frame number beyond int64 used to raise OverflowError."""
    def edit(lines):
        f = _find(lines, r"\d+$")
        f = _find(lines, r"\d+$", f + 1)
        lines[f] = "99999999999999999999999"
        return f + 1
    _run_amc(files, edit, "frame number 99999999999999999999999 is too large")
