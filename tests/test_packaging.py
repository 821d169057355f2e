"""The repository's promises: dependency lists in sync, set-up targets, committed notebooks."""

import hashlib
import json
import re
import subprocess
from pathlib import Path

import pytest
import tomllib

REPO = Path(__file__).resolve().parents[1]
CONDA_NAMES = {"numpy-quaternion": "quaternion", "jupyterlab-rise": "jupyterlab_rise"}


def _split(req):
    m = re.match(r"^\s*([A-Za-z0-9_.\-]+)\s*(.*)$", req)
    return m.group(1).lower(), m.group(2).replace(" ", "")


#: Extras only instructors install (``make grade-env``, in .venv-grade): left out of environment.yml on
#: purpose, because repo2docker (Binder, JupyterHub) builds the students' environment from that file.
INSTRUCTOR_EXTRAS = ("grade", "binder")


def pyproject_deps():
    data = tomllib.loads((REPO / "pyproject.toml").read_text())
    reqs = list(data["project"]["dependencies"])
    for name, extra in data["project"]["optional-dependencies"].items():   # every extra but the instructors'
        if name not in INSTRUCTOR_EXTRAS:
            reqs += extra
    out = {}
    for r in reqs:
        name, spec = _split(r)
        out[CONDA_NAMES.get(name, name)] = spec
    return out, data["project"]["requires-python"]


def environment_deps():
    out, python, pip = {}, None, []
    section = None
    for line in (REPO / "environment.yml").read_text().splitlines():
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        if not line.startswith(" "):
            section = line.split(":")[0]
            continue
        if section != "dependencies":
            continue
        item = line.strip()
        if item.startswith("- pip:"):
            section = "pip"
            continue
        name, spec = _split(item[1:].strip())
        if name == "python":
            python = spec
        elif name != "pip":
            out[name] = spec
    for line in (REPO / "environment.yml").read_text().split("- pip:")[1].splitlines():
        if line.strip().startswith("-"):
            pip.append(line.strip()[1:].strip())
    return out, python, pip


def test_environment_yml_matches_pyproject():
    py, requires_python = pyproject_deps()
    env, python, pip = environment_deps()
    assert env == py, (
        f"only in pyproject: {sorted(set(py) - set(env))}; only in environment.yml: "
        f"{sorted(set(env) - set(py))}; different ranges: "
        f"{sorted(k for k in set(py) & set(env) if py[k] != env[k])}")
    assert python == requires_python
    assert pip == ["-e ."]


def test_makefile_targets_and_strict_nbval():
    mk = (REPO / "Makefile").read_text()
    for target in ("lab", "test", "bench", "notebooks"):
        assert re.search(rf"^{target}:", mk, re.M), target
    test_rule = mk.split("\ntest:")[1].split("\n\n")[0]
    for flag in ("--nbval ", "--nbval-current-env", "--nbval-sanitize-with"):
        assert flag in test_rule
    assert "--nbval-lax" not in mk
    assert "notebooks/00_start_here.ipynb" in mk.split("\nlab:")[1].split("\n\n")[0]
    assert "-m venv" in mk


def test_ci_runs_make_test():
    lines = [ln for ln in (REPO / ".ci" / "run").read_text().splitlines() if ln and not ln.startswith("#")]
    assert "make test" in lines


def test_readme_gives_the_two_commands():
    text = (REPO / "README.md").read_text()
    assert "make lab" in text and "make test" in text


def test_nbstripout_filter_keeps_outputs():
    assert "*.ipynb filter=nbstripout" in (REPO / ".gitattributes").read_text()
    mk = (REPO / "Makefile").read_text()
    assert "nbstripout --keep-output --keep-count" in mk


def _notebooks():
    return sorted((REPO / "notebooks").glob("[0-9][0-9]_*.ipynb"))


def test_there_are_notebooks():
    names = [p.name for p in _notebooks()]
    assert "00_start_here.ipynb" in names


@pytest.mark.parametrize("path", _notebooks(), ids=lambda p: p.name)
def test_notebook_committed_with_outputs_and_counts(path):
    nb = json.loads(path.read_text())
    code = [c for c in nb["cells"] if c["cell_type"] == "code" and "".join(c["source"]).strip()]
    counts = [c["execution_count"] for c in code]
    assert None not in counts, "every code cell must be executed (nbval skips cells without a count)"
    assert counts == list(range(1, len(code) + 1)), "counts must come from one restart-and-run"
    for c in code:
        for line in "".join(c["source"]).splitlines():
            assert not re.match(r"\s*#\s*NBVAL_\w+\s+\S", line), f"marker with words is ignored: {line}"
            if re.match(r"\s*#\s*NBVAL_IGNORE_OUTPUT\s*$", line):
                src = "".join(c["source"]).splitlines()
                i = src.index(line)
                assert i + 1 < len(src) and src[i + 1].strip().startswith("#"), \
                    "NBVAL_IGNORE_OUTPUT needs its reason as a comment on the next line"
        assert not any(o.get("output_type") == "error" for o in c["outputs"])
        for o in c["outputs"]:
            view = o.get("data", {}).get("application/vnd.jupyter.widget-view+json")
            if view:
                assert view["model_id"].startswith("kinlab-cell"), "regenerate with `make notebooks`"
    md = [c for c in nb["cells"] if c["cell_type"] == "markdown"]
    assert md and "".join(md[0]["source"]).lstrip().startswith("# "), "first cell is the title"


def test_only_the_three_top_level_cmu_clips_are_committed(mocap_dir):
    """The harder clips of ../shared/mocap/more stay out; the top-level ones only in kinlab/data/cmu."""
    def digest(p):
        return hashlib.sha256(p.read_bytes()).hexdigest()

    more = {digest(p) for p in mocap_dir.glob("more/*.a[sm][fc]")}
    top = {digest(p) for p in mocap_dir.glob("*.a[sm][fc]")}
    files = subprocess.run(["git", "ls-files", "-z"], cwd=REPO, capture_output=True, text=True).stdout.split("\0")
    ours = {f: digest(REPO / f) for f in files if f and (REPO / f).is_file()}
    assert not more & set(ours.values()), "a file from ../shared/mocap/more is committed: tests read ../shared"
    for f, h in ours.items():
        if h in top:
            assert f.startswith("lib/kinlab/data/cmu/"), f"{f} copies a CMU clip outside the bundled data folder"
    assert top <= set(ours.values()), "the three top-level CMU clips are bundled in lib/kinlab/data/cmu"
