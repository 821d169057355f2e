"""Binder / JupyterHub: what repo2docker builds from this repository installs kinlab.

repo2docker's conda buildpack reads the top-level ``environment.yml``. Because its pip section
has a local path (``-e .``), repo2docker copies the whole checkout into the image *before* it
runs ``mamba env update --file environment.yml`` in the repository's folder (its working
directory), so pip installs kinlab from the checkout; no ``postBuild`` is needed, and a
``binder/`` folder would only hide the top-level file. ``jupyter-repo2docker --no-build --debug``
prints the Dockerfile without Docker; it lives in the instructors' environment (``make
grade-env``), without which this test skips (fails with ``CI`` set).
"""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
GRADE_BIN = Path(os.environ.get("KINLAB_GRADE_VENV", REPO / ".venv-grade")) / "bin"


@pytest.fixture(scope="module")
def dockerfile():
    r2d = GRADE_BIN / "jupyter-repo2docker"
    unavailable = GRADE_BIN.parent / "NBGRADER-UNAVAILABLE"
    if unavailable.is_file():
        pytest.skip("the instructors' tools could not be installed: "
                    + unavailable.read_text(encoding="utf-8").strip()[-400:])
    if not r2d.is_file():
        msg = f"no jupyter-repo2docker in {GRADE_BIN} (make grade-env installs it; make test does too)"
        if os.environ.get("CI"):
            pytest.fail(msg + "; CI is set, so this is a failure, not a skip")
        pytest.skip(msg)
    proc = subprocess.run([str(r2d), "--no-build", "--debug", "--user-id", "1000", "--user-name", "jovyan",
                           str(REPO)], capture_output=True, text=True, timeout=300, cwd=REPO)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return (proc.stdout + proc.stderr).splitlines()


def _index(lines, *needles):
    for i, line in enumerate(lines):
        if all(n in line for n in needles):
            return i
    raise AssertionError(f"no line with {needles} in the Dockerfile")


@pytest.mark.classroom   # make test-class: repo2docker
def test_repo2docker_copies_the_checkout_before_installing_the_environment(dockerfile):
    workdir = _index(dockerfile, "WORKDIR ${REPO_DIR}")
    copy = _index(dockerfile, "COPY", "src/ ${REPO_DIR}/")
    update = _index(dockerfile, "env update", '--file "environment.yml"')
    assert workdir < copy < update, "the repository must be in the image (and the working directory) before pip runs"


def test_environment_installs_kinlab_from_the_checkout():
    lines = (REPO / "environment.yml").read_text(encoding="utf-8").splitlines()
    pip = lines.index("  - pip:")
    assert "      - -e ." in lines[pip + 1:], "pip's -e . installs kinlab (editable) from the repository folder"


def test_local_environments_stay_out_of_the_image():
    ignored = (REPO / ".dockerignore").read_text(encoding="utf-8").split()
    for path in (".venv/", ".venv-grade/", "build/"):
        assert path in ignored
