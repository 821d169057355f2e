"""The repository's promises: dependency lists in sync, set-up targets, committed notebooks."""

import ast
import hashlib
import importlib.metadata as md
import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10: the `test` extra installs tomli there
    import tomli as tomllib

import kinlab

REPO = Path(__file__).resolve().parents[1]
CONDA_NAMES = {"numpy-quaternion": "quaternion", "jupyterlab-rise": "jupyterlab_rise",
               "jupyter-core": "jupyter_core"}


def _split(req):
    """``"numpy>=2.1,<2.5"`` -> ``("numpy", ">=2.1,<2.5")``; an environment marker is dropped."""
    m = re.match(r"^\s*([A-Za-z0-9_.\-]+)\s*([^;]*)", req)
    return m.group(1).lower(), m.group(2).replace(" ", "")


#: Extras only instructors install (``make grade-env``, in .venv-grade): left out of the conda files on
#: purpose, because repo2docker (Binder, JupyterHub) builds the students' environment from environment.yml.
INSTRUCTOR_EXTRAS = ("grade", "binder")
#: Tools for tests, browser tests, benchmarks and notebook maintenance: never in what a student installs.
DEVELOPER_TOOLS = ("nbval", "playwright", "nbstripout", "numpy-quaternion", "pytest", "pytest-xdist",
                   "hypothesis", "scipy", "tomli", "jupyter-server-mathjax", "nbgrader", "jupyter-repo2docker")


def _pyproject():
    return tomllib.loads((REPO / "pyproject.toml").read_text(encoding="utf-8"))


def _as_conda(reqs):
    out = {}
    for r in reqs:
        name, spec = _split(r)
        assert out.get(CONDA_NAMES.get(name, name), spec) == spec, f"{name} has two different ranges"
        out[CONDA_NAMES.get(name, name)] = spec
    return out


def pyproject_deps():
    """The students' packages (conda names) and requires-python."""
    data = _pyproject()
    return _as_conda(data["project"]["dependencies"]), data["project"]["requires-python"]


def pyproject_extras():
    """Every extra but the instructors' (conda names)."""
    extras = _pyproject()["project"]["optional-dependencies"]
    return _as_conda([r for name, reqs in extras.items() if name not in INSTRUCTOR_EXTRAS for r in reqs])


def environment_deps(name="environment.yml"):
    """``({package: range}, python range, [pip lines])`` of a conda environment file."""
    out, python, pip = {}, None, []
    section = None
    text = (REPO / name).read_text(encoding="utf-8")
    for line in text.splitlines():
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
        name_, spec = _split(item[1:].strip())
        if name_ == "python":
            python = spec
        elif name_ != "pip":
            out[name_] = spec
    if "- pip:" in text:
        for line in text.split("- pip:")[1].splitlines():
            if line.strip().startswith("-"):
                pip.append(line.strip()[1:].strip())
    return out, python, pip


def _diff(py, env):
    return (f"only in pyproject: {sorted(set(py) - set(env))}; only in the conda file: "
            f"{sorted(set(env) - set(py))}; different ranges: "
            f"{sorted(k for k in set(py) & set(env) if py[k] != env[k])}")


def test_environment_yml_matches_pyproject():
    """environment.yml (students, Binder) is pyproject's dependencies, nothing more."""
    py, requires_python = pyproject_deps()
    env, python, pip = environment_deps()
    assert env == py, _diff(py, env)
    assert python == requires_python
    assert pip == ["-e ."]


def test_environment_dev_yml_matches_the_extras():
    """environment-dev.yml is every extra but the instructors' (markers dropped: conda has none)."""
    py = pyproject_extras()
    env, python, pip = environment_deps("environment-dev.yml")
    assert env == py, _diff(py, env)
    assert python is None and pip == []


def test_what_a_student_installs_has_no_developer_tools():
    students = {_split(r)[0] for r in _pyproject()["project"]["dependencies"]}
    assert not students & set(DEVELOPER_TOOLS), sorted(students & set(DEVELOPER_TOOLS))
    extras = {_split(r)[0] for reqs in _pyproject()["project"]["optional-dependencies"].values() for r in reqs}
    assert {"nbval", "playwright", "nbstripout", "numpy-quaternion"} <= extras


#: Modules of kinlab that are tools of one extra, and may import it (the rest imports only the core).
TOOL_EXTRAS = {"kinlab.tools.run_notebooks": "dev", "kinlab.tools.site": "site"}


def _imports(path):
    """Top-level names of every absolute import in a module (at the top or inside functions)."""
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            yield from (a.name.split(".")[0] for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            yield node.module.split(".")[0]


def _packages_distributions():
    """``{top-level module: [distribution names]}``, as Python 3.11's ``packages_distributions``.

    Python 3.10's version reads only ``top_level.txt``, which wheels built without
    setuptools (numpy, matplotlib) do not have; 3.11 also infers the names from the files.
    """
    found = {}
    for dist in md.distributions():
        tops = (dist.read_text("top_level.txt") or "").split()
        if not tops:
            tops = {f.parts[0] if len(f.parts) > 1 else f.name.split(".")[0] for f in dist.files or ()}
        for top in tops:
            if "." not in top:
                found.setdefault(top, []).append(dist.metadata["Name"])
    return found


def test_every_import_of_kinlab_is_declared():
    """Each third-party module kinlab imports belongs to a declared distribution."""
    data = _pyproject()["project"]
    core = {_split(r)[0] for r in data["dependencies"]}
    extras = {k: {_split(r)[0] for r in v} for k, v in data["optional-dependencies"].items()}
    dists = _packages_distributions()
    missing = []
    for path in sorted((REPO / "lib" / "kinlab").rglob("*.py")):
        module = ".".join(path.relative_to(REPO / "lib").with_suffix("").parts).removesuffix(".__init__")
        allowed = core | extras.get(TOOL_EXTRAS.get(module), set())
        for name in set(_imports(path)):
            if name in sys.stdlib_module_names or name in ("kinlab", "__future__"):
                continue
            owners = {d.lower().replace("_", "-") for d in dists.get(name, [])}
            if not owners & allowed:
                missing.append(f"{module} imports {name} (from {sorted(owners) or 'nothing installed'})")
    assert not missing, missing


def test_one_source_for_the_version():
    project = _pyproject()["project"]
    assert "version" not in project and "version" in project["dynamic"]
    assert _pyproject()["tool"]["setuptools"]["dynamic"]["version"] == {"attr": "kinlab.__version__"}
    assert md.version("kinlab") == kinlab.__version__


def test_make_lab_installs_only_what_students_need():
    mk = (REPO / "Makefile").read_text(encoding="utf-8")
    stamp = re.search(r"^lab: (\S+)", mk, re.M).group(1)
    rule = mk.split(f"\n{stamp}:")[1].split("\n\n")[0]
    installs = [ln.split("install", 1)[1] for ln in rule.splitlines() if "pip install" in ln]
    assert installs[-1].split() == ["--quiet", "-e", "."], installs


def test_readme_says_which_pythons_are_tested_and_how_to_install_without_make():
    text = (REPO / "README.md").read_text(encoding="utf-8")
    tested = text.split("### Tested Python versions")[1].split("\n#")[0]
    for v in ("3.10", "3.11", "3.12", "3.13"):
        assert v in tested
    assert "pip install -e \".[test,dev,site]\"" in text and "python -m pip install -e ." in text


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
