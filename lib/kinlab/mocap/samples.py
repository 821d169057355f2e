"""The bundled sample clips (package data written by :mod:`kinlab.mocap.synth`)."""

from __future__ import annotations

from functools import lru_cache
from importlib import resources

from .amc import parse_amc
from .asf import parse_asf

__all__ = ["SAMPLE_SKELETON_FILE", "SAMPLE_MOTIONS", "sample_skeleton", "sample_motion", "data_bytes"]

#: The skeleton file in ``kinlab/data``.
SAMPLE_SKELETON_FILE = "sample.asf"
#: Name -> (file in ``kinlab/data``, description).
SAMPLE_MOTIONS = {
    "walk": ("sample_walk.amc", "a walk along a curving path that turns left by about 120 degrees"),
    "jog": ("sample_jog.amc", "a jog along a gentle right-hand curve"),
}


def data_bytes(filename: str) -> bytes:
    """The bytes of a file in ``kinlab/data``."""
    return resources.files("kinlab").joinpath("data", filename).read_bytes()


@lru_cache(maxsize=None)
def _skeleton():
    return parse_asf(data_bytes(SAMPLE_SKELETON_FILE).decode("utf-8"), SAMPLE_SKELETON_FILE)


def sample_skeleton():
    """The bundled CMU-like skeleton (31 bones with CMU names, tree and dofs).

    Its numbers come from the body proportions in :mod:`kinlab.mocap.synth`, not from any
    CMU file. Returns a :class:`~kinlab.mocap.Skeleton` (shared by every call: treat it
    as read-only).
    """
    return _skeleton()


@lru_cache(maxsize=None)
def _motion(name):
    fn, _ = SAMPLE_MOTIONS[name]
    return parse_amc(data_bytes(fn), _skeleton(), 120.0, fn)


def sample_motion(name: str = "walk"):
    """A bundled clip on :func:`sample_skeleton`, 120 fps.

    Parameters
    ----------
    name : str
        ``"walk"`` or ``"jog"`` (see :data:`SAMPLE_MOTIONS`).

    Returns
    -------
    Motion
        A fresh copy (changing it does not change later calls).
    """
    if name not in SAMPLE_MOTIONS:
        raise ValueError(f"no sample motion {name!r}; choose one of {', '.join(SAMPLE_MOTIONS)}")
    return _motion(name).copy()
