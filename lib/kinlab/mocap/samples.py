"""The bundled clips: real CMU motion capture, and synthetic samples.

* :func:`cmu_clip` reads one of three real clips of the CMU Graphics Lab Motion Capture
  Database (``kinlab/data/cmu``: byte-for-byte copies, provenance in the README there).
  The data used in this project was obtained from mocap.cs.cmu.edu. The database was
  created with funding from NSF EIA-0196217.
* :func:`sample_skeleton` and :func:`sample_motion`: synthetic clips written by
  :mod:`kinlab.mocap.synth`, for controlled motions (a known turn, a walk and a jog on one
  skeleton).
"""

from __future__ import annotations

from functools import lru_cache
from importlib import resources

from .amc import parse_amc
from .asf import parse_asf

__all__ = ["SAMPLE_SKELETON_FILE", "SAMPLE_MOTIONS", "sample_skeleton", "sample_motion", "data_bytes",
           "CMU_CLIPS", "CMU_ACKNOWLEDGEMENT", "cmu_clip", "cmu_skeleton", "cmu_clip_path"]

#: The skeleton file in ``kinlab/data``.
SAMPLE_SKELETON_FILE = "sample.asf"
#: Name -> (file in ``kinlab/data``, description).
SAMPLE_MOTIONS = {
    "walk": ("sample_walk.amc", "a walk along a curving path that turns left by about 120 degrees"),
    "jog": ("sample_jog.amc", "a jog along a gentle right-hand curve"),
}


#: Name -> (skeleton file, motion file, CMU subject and trial, description, first frame number) in
#: ``kinlab/data/cmu``.
CMU_CLIPS = {
    "07_05": ("07.asf", "07_05.amc", "subject 07, trial 05", "slow walk, straight ahead (517 frames, 4.3 s)", 1),
    "09_06": ("09.asf", "09_06.amc", "subject 09, trial 06", "run, straight ahead (141 frames, 1.2 s)", 1),
    "14_24_f099-120": ("14.asf", "14_24_f099-120.amc", "subject 14, trial 24, frames 99-120",
                       "an excerpt of 'direct traffic, wave, point': standing, arms moving (22 frames)", 99),
}

#: The acknowledgement the CMU database asks for.
CMU_ACKNOWLEDGEMENT = ("The data used in this project was obtained from mocap.cs.cmu.edu. "
                       "The database was created with funding from NSF EIA-0196217.")


def data_bytes(filename: str) -> bytes:
    """The bytes of a file in ``kinlab/data`` (``"cmu/07.asf"`` for a CMU file).

    Parameters
    ----------
    filename : str
        The file's path relative to ``kinlab/data``, with ``/`` separators, e.g.
        ``"sample.asf"`` or ``"cmu/07_05.amc"``.

    Returns
    -------
    bytes
        The file's content, undecoded.

    Raises
    ------
    OSError
        If there is no such file (``FileNotFoundError``).
    """
    return resources.files("kinlab").joinpath("data", *filename.split("/")).read_bytes()


def _cmu_name(name):
    if name not in CMU_CLIPS:
        raise ValueError(f"no bundled CMU clip {name!r}; choose one of {', '.join(CMU_CLIPS)}")
    return CMU_CLIPS[name]


def cmu_clip_path(name: str):
    """Paths ``(asf, amc)`` of a bundled CMU clip (to read it as a student reads their own).

    Parameters
    ----------
    name : str
        A key of :data:`CMU_CLIPS`, e.g. ``"07_05"``.

    Returns
    -------
    asf, amc : importlib.resources.abc.Traversable
        The skeleton and motion files in ``kinlab/data/cmu`` (a :class:`pathlib.Path`
        when the package is installed as ordinary files), for
        :func:`~kinlab.mocap.read_asf` and :func:`~kinlab.mocap.read_amc`.

    Raises
    ------
    ValueError
        If ``name`` is not a bundled clip.
    """
    asf, amc = _cmu_name(name)[:2]
    root = resources.files("kinlab").joinpath("data", "cmu")
    return root.joinpath(asf), root.joinpath(amc)


@lru_cache(maxsize=None)
def _cmu_skeleton(asf):
    return parse_asf(data_bytes("cmu/" + asf).decode("utf-8", "surrogateescape"), asf)


@lru_cache(maxsize=None)
def _cmu_motion(name):
    asf, amc = CMU_CLIPS[name][:2]
    return parse_amc(data_bytes("cmu/" + amc), _cmu_skeleton(asf), 120.0, amc)


def cmu_skeleton(name: str):
    """The skeleton (ASF) of a bundled CMU clip, e.g. ``cmu_skeleton("07_05")`` is ``07.asf``.

    Shared by every call: treat it as read-only.

    Parameters
    ----------
    name : str
        A key of :data:`CMU_CLIPS`, e.g. ``"07_05"``.

    Returns
    -------
    Skeleton
        The subject's skeleton, parsed once and cached.

    Raises
    ------
    ValueError
        If ``name`` is not a bundled clip.
    """
    return _cmu_skeleton(_cmu_name(name)[0])


def cmu_clip(name: str):
    """A bundled real CMU clip: ``skeleton, motion = cmu_clip("07_05")``.

    Parameters
    ----------
    name : str
        ``"07_05"`` (a slow walk), ``"09_06"`` (a run) or ``"14_24_f099-120"`` (22 frames
        of a standing subject directing traffic, numbered 99 to 120), see
        :data:`CMU_CLIPS`. Captured at 120 frames per second.

    Returns
    -------
    skeleton : Skeleton
        The subject's ASF (shared between calls: treat it as read-only).
    motion : Motion
        A fresh copy of the clip (changing it does not change later calls), raw file
        units (:data:`~kinlab.mocap.CMU_METRES_PER_UNIT` converts to metres).

    Raises
    ------
    ValueError
        If ``name`` is not a bundled clip.

    Examples
    --------
    >>> skel, walk = cmu_clip("07_05")
    >>> walk.num_frames, walk.fps, skel.name
    (517, 120.0, 'VICON')
    """
    _cmu_name(name)
    return _cmu_skeleton(CMU_CLIPS[name][0]), _cmu_motion(name).copy()


@lru_cache(maxsize=None)
def _skeleton():
    return parse_asf(data_bytes(SAMPLE_SKELETON_FILE).decode("utf-8"), SAMPLE_SKELETON_FILE)


def sample_skeleton():
    """The bundled CMU-like skeleton (31 bones with CMU names, tree and dofs).

    Its numbers come from the body proportions in :mod:`kinlab.mocap.synth`, not from any
    CMU file.

    Returns
    -------
    Skeleton
        The skeleton of ``kinlab/data/sample.asf``, parsed once and shared by every
        call: treat it as read-only.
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
    name : str, optional
        ``"walk"`` (default) or ``"jog"`` (see :data:`SAMPLE_MOTIONS`).

    Returns
    -------
    Motion
        A fresh copy (changing it does not change later calls).

    Raises
    ------
    ValueError
        If ``name`` is not a sample motion.
    """
    if name not in SAMPLE_MOTIONS:
        raise ValueError(f"no sample motion {name!r}; choose one of {', '.join(SAMPLE_MOTIONS)}")
    return _motion(name).copy()
