"""The bundled real CMU clips: byte-identical to ../shared, with provenance, and loadable."""

from __future__ import annotations

import hashlib
import json
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

from kinlab import mocap
from kinlab.mocap import samples

REPO = Path(__file__).resolve().parents[1]
DATA = REPO / "lib" / "kinlab" / "data" / "cmu"
FILES = sorted(p.name for p in DATA.iterdir() if p.suffix in (".asf", ".amc"))


def _listed_hashes(text):
    return dict((name, h) for h, name in re.findall(r"^([0-9a-f]{64})  (\S+)$", text, re.M))


def test_readme_lists_every_file_with_its_hash_and_the_acknowledgement():
    readme = (DATA / "README.md").read_text()
    listed = _listed_hashes(readme)
    assert sorted(listed) == FILES == sorted(f for name in mocap.CMU_CLIPS for f in mocap.CMU_CLIPS[name][:2])
    for name in FILES:
        assert hashlib.sha256((DATA / name).read_bytes()).hexdigest() == listed[name], name
    for text in (readme, (REPO / "README.md").read_text()):
        assert " ".join(mocap.CMU_ACKNOWLEDGEMENT.split()) in " ".join(text.split())


def test_bundled_files_are_the_shared_files_byte_for_byte(mocap_dir):
    shared = _listed_hashes((mocap_dir / "SOURCES.md").read_text())
    for name in FILES:
        data = (DATA / name).read_bytes()
        assert data == (mocap_dir / name).read_bytes(), name
        assert hashlib.sha256(data).hexdigest() == shared[name]


def test_git_keeps_the_crlf_files_unconverted():
    out = subprocess.run(["git", "check-attr", "text", "--", *[f"lib/kinlab/data/cmu/{f}" for f in FILES]],
                         cwd=REPO, capture_output=True, text=True)
    if out.returncode != 0:
        pytest.skip("not a git checkout")
    assert all(line.endswith("text: unset") for line in out.stdout.strip().splitlines()), out.stdout
    assert b"\r\n" in (DATA / "14.asf").read_bytes() and b"\r\n" not in (DATA / "07.asf").read_bytes()


def test_harder_clips_stay_out_of_the_package(mocap_more_dir):
    inside = {hashlib.sha256(p.read_bytes()).hexdigest() for p in (REPO / "lib").rglob("*") if p.is_file()}
    for p in mocap_more_dir.glob("*.am[c]"):
        assert hashlib.sha256(p.read_bytes()).hexdigest() not in inside, p.name


@pytest.mark.parametrize("name", list(mocap.CMU_CLIPS))
def test_cmu_clip_matches_the_reference_positions(name, mocap_dir):
    skel, motion = mocap.cmu_clip(name)
    asf, amc, _, _, first = mocap.CMU_CLIPS[name]
    assert motion.frame_numbers[0] == first and motion.fps == 120.0
    assert skel == mocap.read_asf(mocap_dir / asf)
    ref = json.loads((mocap_dir / f"{Path(amc).stem}.ref.json").read_text())
    fk = mocap.forward_kinematics(skel, motion)
    for key, joints in ref["frames"].items():
        k = int(key) - 1
        for joint, p in joints.items():
            np.testing.assert_allclose(fk[joint][k], p, atol=1e-6)


def test_cmu_clip_gives_fresh_copies_and_paths():
    _, a = mocap.cmu_clip("09_06")
    a.channels["root"][:] = 0.0
    _, b = mocap.cmu_clip("09_06")
    assert np.abs(b.channels["root"]).max() > 1.0
    asf, amc = mocap.cmu_clip_path("09_06")
    skel = mocap.read_asf(asf)
    assert mocap.read_amc(amc, skel) == b
    assert mocap.cmu_skeleton("09_06") is mocap.cmu_clip("09_06")[0]


def test_unknown_clip_names_the_choices():
    with pytest.raises(ValueError, match="07_05, 09_06, 14_24_f099-120"):
        mocap.cmu_clip("01_01")
    assert samples.data_bytes("cmu/07.asf").startswith(b"#")
