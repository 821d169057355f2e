"""Shared test configuration.

* Hypothesis runs derandomised (the same examples every run) with no deadline.
* ``mocap_dir`` / ``mocap_more_dir``: the real CMU clips in ``../shared/mocap`` (never
  copied into the repository). Missing data skips with a reason, except when ``CI`` is
  set: then it is a failure. ``KINLAB_SHARED`` overrides the location of ``shared``.
"""

from __future__ import annotations

import os
from pathlib import Path

import matplotlib
import pytest
from hypothesis import HealthCheck, settings

matplotlib.use("Agg")

settings.register_profile(
    "kinlab",
    derandomize=True,
    deadline=None,
    max_examples=150,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.load_profile("kinlab")

REPO = Path(__file__).resolve().parents[1]
SHARED = Path(os.environ.get("KINLAB_SHARED", REPO.parent / "shared"))


def _require(path: Path, what: str) -> Path:
    if path.is_dir():
        return path
    msg = f"{what} not found at {path} (the real CMU clips live in ../shared, never in the repository)"
    if os.environ.get("CI"):
        pytest.fail(msg + "; CI is set, so this is a failure, not a skip")
    pytest.skip(msg + "; set CI=1 to make this a failure")


@pytest.fixture(scope="session")
def shared_dir() -> Path:
    return _require(SHARED, "../shared")


@pytest.fixture(scope="session")
def mocap_dir() -> Path:
    return _require(SHARED / "mocap", "../shared/mocap")


@pytest.fixture(scope="session")
def mocap_more_dir() -> Path:
    return _require(SHARED / "mocap" / "more", "../shared/mocap/more")
