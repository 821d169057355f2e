r"""Checkers for notebook 10: assignment 2, the yaw wash, written by the student.

The student builds the whole pipeline; each checker runs it on the bundled real CMU clips
(:func:`kinlab.mocap.cmu_clip`: the 07_05 walk, the 09_06 run, the 14_24 excerpt) and on
the synthetic sample walk (a known 117 deg turn), and on those clips moved and turned.

1. :func:`check_heading_of` - ``heading_of(M) -> psi``
2. :func:`check_yaw_roll_pitch` - ``yaw_roll_pitch(M) -> (yaw, roll, pitch)``, ``M = R_y R_z R_x``
3. :func:`check_wash_clip` - ``wash_clip(motion) -> WashedMotion``
4. :func:`check_reanimate_root` - ``reanimate_root(washed, start_yaw, start_xz) -> (position, rotation)``
5. :func:`check_root_channels` - ``root_channels(skeleton, position, rotation) -> (F, 6)`` AMC values
6. :func:`check_write_reanimated` - ``write_reanimated(motion, start_yaw, start_xz, path) -> (motion, error)``
7. :func:`check_splice_clips` - ``splice_clips(a, b) -> Motion``

No checker holds a solution, and nothing in this module computes what a student writes
(a hint tests a transformed answer: "the property holds for ``-psi``"). Each checker
verifies what a right answer must satisfy:

* a heading ``psi`` turns the body's forward axis onto the floor direction it faces:
  ``R_y(-psi) M`` has a forward axis with no sideways part;
* angles rebuild the matrix they came from;
* a washed clip explains the clip: with :math:`H_k = G_k R_{\text{rest},k}^{\mathsf T}` (its
  heading frame) a rotation about +y, :math:`R_y(\Delta\psi_k) = H_k H_{k-1}^{\mathsf T}`
  with :math:`|\Delta\psi_k| \le \pi`, each step :math:`p_k - p_{k-1} = H_{k-1} d_k`, and
  moving the clip rigidly leaves the deltas unchanged;
* a re-animation from the original start gives the clip back (forward kinematics of every
  joint), from another start a rigid motion of it (a turn about +y and a shift on the
  floor) that starts at the requested heading and position, and with edited deltas a clip
  whose deltas are the edited ones;
* a written ``.amc`` reads back as that rigid motion, with the clip's header and frame
  numbers, and the error reported is the one measured; a splice starts with the first clip,
  has its header and numbers its frames on from its first, and its deltas are the first
  clip's, the second clip's first step at the join, then the second clip's.

What an answer may use: each checker has a ``forbid`` tuple, the qualified names of the
library functions that would do its exercise (every :mod:`kinlab.heading` function the
student writes, and per exercise :func:`kinlab.rotations.euler_from_matrix` and the other
routes from a matrix to angles). An answer that runs their code, however it reaches it,
fails; ``make grade`` removes them from the library of the sandbox the student's code runs in.

The student's function always gets copies: the checkers' clips are cached read-only and
every verdict is computed from them, never from what the function was handed. The moved
clips the checkers publish are AMC files in ``kinlab/exercises/data`` (see
:data:`MOVED_CLIPS`), read by the student's edition too. Conventions as in
:mod:`kinlab.heading`: radians, y up, ``R_y(psi)`` acts on ``(x, z)`` as
``(x cos psi + z sin psi, -x sin psi + z cos psi)``.
"""

from __future__ import annotations

import copy
import dataclasses
import itertools
import warnings
from functools import lru_cache
from pathlib import Path

import numpy as np

from .. import mocap
from .._assignment import ASSIGNMENT_FUNCTIONS, instructor_only
from ..heading import WashedMotion
from ..rotations import GimbalLockWarning, euler_from_matrix, matrix_from_euler, random_matrix
from ..transforms import rotation_x, rotation_y, rotation_z
from ._core import (
    Case,
    CheckResult,
    call_student,
    check_function,
    close,
    extra_rng,
    low_precision,
    not_numbers,
    refuse_kinlab,
    scratch,
    show,
)

__all__ = ["check_heading_of", "check_yaw_roll_pitch", "check_wash_clip", "check_reanimate_root",
           "check_root_channels", "check_write_reanimated", "check_splice_clips"]

TOL = 1e-9
#: Angles rebuilt into a matrix: a little looser than TOL (asin near +-1 loses digits).
REBUILD_TOL = 1e-8
_D = np.deg2rad


def _deg(x):
    return f"{np.rad2deg(float(x)):.2f} deg"


# -- what an answer may not use ------------------------------------------------------------------------

#: kinlab.heading's own versions of what the student writes (every ``@assignment`` function): refused in
#: every exercise, also when reached past their guard (``H.yaw_of.__wrapped__``).
_HEADING_ANSWERS = tuple(sorted(q for q in ASSIGNMENT_FUNCTIONS if q.startswith("kinlab.heading.")))
#: The library's ways from a rotation matrix to Euler angles (and so to a heading), with their private kernel.
_EULER = ("kinlab.rotations.euler_from_matrix", "kinlab.rotations.euler_from_quaternion",
          "kinlab.rotations._extract_canonical")
#: ... and the floor alignment of two point clouds, which is a heading when the clouds are an axis and +z.
_ANGLES = _EULER + ("kinlab.metrics.point_cloud_alignment",)

#: ``exercise function -> the qualified names its checker refuses`` (the checker's ``forbid``).
FORBID = {"heading_of": _HEADING_ANSWERS + _ANGLES, "yaw_roll_pitch": _HEADING_ANSWERS + _ANGLES,
          "wash_clip": _HEADING_ANSWERS + _ANGLES, "reanimate_root": _HEADING_ANSWERS,
          "root_channels": _HEADING_ANSWERS + _EULER, "write_reanimated": _HEADING_ANSWERS + _ANGLES,
          "splice_clips": _HEADING_ANSWERS + _ANGLES}

_ARGS = {"wash_clip": ["motion"], "reanimate_root": ["washed", "start_yaw", "start_xz"],
         "write_reanimated": ["motion", "start_yaw", "start_xz", "path"], "splice_clips": ["a", "b"]}


def _refusing(exercise):
    """Give a checker its ``forbid`` tuple (what ``make grade`` takes out of the sandbox's library)."""
    def mark(check):
        check.forbid = FORBID[exercise]
        return check
    return mark


def _call(student, exercise, args, where):
    """The student's function of ``exercise`` on copies of ``args``: ``(value, None)`` or ``(None, failure)``."""
    return call_student(student, args, name=exercise, where=where, forbid=FORBID[exercise],
                        arg_names=_ARGS[exercise])


# -- float32: say so rather than show numbers that look equal --------------------------------------------

def _float32_only(a) -> bool:
    """Whether a column of ``a`` (its non-integer values, at least 8) has float32's precision and no more."""
    try:
        a = np.asarray(a, dtype=np.float64)
    except (TypeError, ValueError):
        return False
    if a.size == 0:
        return False
    for col in a.reshape(len(a), -1).T if a.ndim > 1 else [a]:
        col = col[np.isfinite(col) & (col != np.round(col))]
        if col.size >= 8 and np.all(col.astype(np.float32).astype(np.float64) == col):
            return True
    return False


def _precision(got, root_rows=slice(None)):
    """``"float32"`` (or the dtype) when a result holds low-precision numbers, else None.

    Arrays of a low dtype are seen by :func:`kinlab.exercises._core.low_precision`; a
    :class:`WashedMotion` or a :class:`kinlab.mocap.Motion` stores float64, so there the
    values tell: every computed value exactly a float32 (``root_rows`` of a motion's root).
    """
    low = low_precision(got)
    if low:
        return low
    if isinstance(got, (tuple, list)):
        return next((p for p in (_precision(g, root_rows) for g in got[:4]) if p), None)
    if isinstance(got, WashedMotion):
        parts = (got.delta_yaw, got.delta_xz, got.height, got.rest)
    elif isinstance(got, mocap.Motion) and "root" in got.channels:
        parts = (got.channels["root"][root_rows],)
    else:
        return None
    return "float32" if any(_float32_only(p) for p in parts) else None


def _failed(name, where, why, hint=None, got=None, root_rows=slice(None)):
    """The failed result: where, what is wrong (after a float64 note for low-precision results), a hint."""
    try:
        low = _precision(got, root_rows) if got is not None else None
    except Exception:  # noqa: BLE001 - a note on precision must never break a verdict
        low = None
    if low:
        why = (f"your result is {low} (about {7 if '32' in low else 3} significant digits); the checker compares to "
               f"about 1e-9, so compute in float64, NumPy's default (drop the dtype={low} or .astype({low}))\n" + why)
    lines = [f"✘ {name} is not right yet: {where}", "  " + why.replace("\n", "\n  ")]
    if hint:
        lines.append(f"  hint: {hint}")
    return CheckResult(name, False, "\n".join(lines), "failed")


# -- the clips the checkers use ------------------------------------------------------------------

_DATA = Path(__file__).resolve().parent / "data"

#: The moved clips the checkers publish: ``AMC file -> (bundled clip, frames, turn about +y [deg], floor shift)``.
#: :func:`_moved` (instructor's edition only) made them; they are committed in ``kinlab/exercises/data`` and
#: read on the clip's own skeleton (CMU ``07.asf``, bundled as ``kinlab/data/cmu/07.asf``) by both editions.
MOVED_CLIPS = {
    "07_05_f001-300_turned174.amc": ("07_05", slice(0, 300), 174.0, (-80.0, 40.0)),
    "07_05_f301-517_turned-70.amc": ("07_05", slice(300, 517), -70.0, (150.0, 90.0)),
}


@instructor_only
def _moved(motion, turn, shift):
    """``motion`` turned by ``turn`` about +y (through the origin) and shifted by ``shift`` on the floor.

    The root channels are rebuilt in the root's order with the library's general Euler
    decomposition (the inverse of :func:`kinlab.mocap.root_transform`): what exercises 6
    and 7 ask for, so the student's edition does not have it (the published moved clips
    are data files, :data:`MOVED_CLIPS`; the grader's extra clips are made with this).
    """
    skel = motion.skeleton
    pos, G = mocap.root_transform(skel, motion)
    A = rotation_y(turn)
    pos2 = pos @ A.T + np.array([shift[0], 0.0, shift[1]])
    seq, rot_cols, trans = mocap.root_layout(skel)
    ch = dict(motion.channels)
    root = np.array(ch["root"], dtype=float)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", GimbalLockWarning)
        root[:, rot_cols] = euler_from_matrix(A @ G, seq, degrees=motion.degrees)
    for t, i in trans.items():
        root[:, i] = pos2[:, "XYZ".index(t[1])] - skel.root.position["XYZ".index(t[1])]
    ch["root"] = root
    return mocap.Motion(skel, ch, motion.frame_numbers, motion.fps, motion.header)


def _half_turned(motion, shift, header=None):
    """``motion`` turned by exactly 180 deg about +y (through the origin) and shifted by ``shift`` on the floor.

    For a root ``M = R_z(RZ) R_y(RY) R_x(RX)`` without an orientation offset,
    ``R_y(180) = R_z(180) R_x(180)`` gives the turned root as ``(RX + 180, -RY, 180 - RZ)``:
    no angle is taken out of a matrix. ``header`` replaces the clip's header lines.
    """
    skel = motion.skeleton
    seq, rot_cols, trans = mocap.root_layout(skel)
    if seq != "xyz" or None in rot_cols or len(trans) != 3 or np.any(skel.root.orientation != 0):
        raise ValueError("_half_turned needs a root M = R_z R_y R_x with six channels and no orientation offset")
    half = 180.0 if motion.degrees else np.pi
    root = np.array(motion.channels["root"], dtype=float)
    rx, ry, rz = rot_cols
    root[:, rx] += half
    root[:, ry] *= -1.0
    root[:, rz] = half - root[:, rz]
    p = skel.root.position
    for axis, s in (("TX", shift[0]), ("TZ", shift[1])):
        k = "XYZ".index(axis[1])
        root[:, trans[axis]] = -(root[:, trans[axis]] + p[k]) + s - p[k]
    return mocap.Motion(skel, dict(motion.channels, root=root), motion.frame_numbers, motion.fps,
                        motion.header if header is None else header)


def _frozen(motion):
    """``motion`` with read-only arrays, its skeleton's too (the checkers' cache: a student only gets copies)."""
    for a in motion.channels.values():
        a.setflags(write=False)
    motion.frame_numbers.setflags(write=False)
    for part in (motion.skeleton.root, *motion.skeleton.bones.values()):
        for value in vars(part).values():
            if isinstance(value, np.ndarray):
                value.setflags(write=False)
    return motion


@lru_cache(maxsize=None)
def _bundled(name):
    """A bundled clip on a private copy of its skeleton (the notebook's ``skel`` is another object), read-only."""
    if name in mocap.SAMPLE_MOTIONS:
        skel, motion = _sample_skeleton(), mocap.sample_motion(name)
    else:
        skel, motion = mocap.cmu_clip(name)
        skel = copy.deepcopy(skel)
    return _frozen(mocap.Motion(skel, motion.channels, motion.frame_numbers, motion.fps, motion.header))


@lru_cache(maxsize=None)
def _sample_skeleton():
    return copy.deepcopy(mocap.sample_skeleton())


@lru_cache(maxsize=None)
def _published(file_name):
    """A moved clip of :data:`MOVED_CLIPS`, read from its file on its clip's skeleton (read-only)."""
    clip = MOVED_CLIPS[file_name][0]
    return _frozen(mocap.read_amc(_DATA / file_name, _bundled(clip).skeleton))


@lru_cache(maxsize=None)
def _clips():
    """``((label, motion), ...)``: real clips, the synthetic turn, and a moved copy (cached, read-only)."""
    out = (("CMU 07_05, a real walk (first 2.5 s)", _bundled("07_05").select(slice(0, 300))),
           ("CMU 09_06, a real run", _bundled("09_06")),
           ("CMU 14_24 frames 99-120, standing", _bundled("14_24_f099-120")),
           ("the synthetic walk that turns left by 117 deg", _bundled("walk").select(slice(0, 601, 2))),
           ("CMU 07_05 turned to face about 175 deg (its heading crosses +-180)",
            _published("07_05_f001-300_turned174.amc")))
    return tuple((label, _frozen(m)) for label, m in out)


def _graders_moved(salt, clips):
    """Extra ``(label, motion)`` for ``make grade``: each clip turned and shifted at random (None in a notebook).

    In the student's edition :func:`_moved` is a stub: there are no extra clips then.
    """
    rng = extra_rng(salt)
    if rng is None:
        return []
    out = []
    for label, m in clips:
        turn, shift = rng.uniform(-np.pi, np.pi), rng.uniform(-200.0, 200.0, 2)
        try:
            out.append((f"{label}, turned by {_deg(turn)} and moved (drawn by the grader)", _moved(m, turn, shift)))
        except NotImplementedError:
            return []
    return out


def _fk(motion, root=None):
    return mocap.forward_kinematics(motion.skeleton, motion, root=root)


def _root(motion):
    return mocap.root_transform(motion.skeleton, motion)


# -- 1. the heading of a root matrix -------------------------------------------------------------

def _heading_property(M, psi, atol=TOL):
    """Why ``psi`` is not the heading of ``M`` (None when it is)."""
    why = not_numbers(psi)
    if why:
        return why
    M = np.asarray(M, dtype=float)
    psi = np.asarray(psi, dtype=float)
    if psi.shape != M.shape[:-2]:
        return f"expected {'one angle' if M.ndim == 2 else f'shape {M.shape[:-2]}'}, got shape {psi.shape}"
    if not np.all(np.isfinite(psi)):
        return "the result contains NaN or infinity"
    f = np.einsum("...ij,...j->...i", rotation_y(-psi) @ M, [0.0, 0.0, 1.0])
    bad = (np.abs(f[..., 0]) > atol) | (f[..., 2] <= 0)
    if np.any(bad):
        k = np.unravel_index(np.argmax(bad), bad.shape) if bad.ndim else ()
        forward = np.einsum("...ij,j->...i", M, [0.0, 0.0, 1.0])[k]
        return (f"got psi = {_deg(psi[k])}; turning M back by it leaves the body's forward axis pointing along "
                f"{show(f[k])} instead of straight ahead (0, y, +z)" + (f" at index {k}" if k else "") +
                f"\n(the body's forward axis M[:, 2] is {show(forward)})")
    return None


def _heading_hints(case, expected, got):
    """A hint for a known mistake, found by a property of the answer transformed (degrees, sign, ...)."""
    (M,) = case.args
    M = np.asarray(M, dtype=float)
    if M.ndim != 2:
        return "make it work on stacks too: index with M[..., i, j] so that leading dimensions are kept"
    if np.iscomplexobj(got):
        return None
    try:
        g = float(np.asarray(got, dtype=float))
    except (TypeError, ValueError):
        return None

    def heading(psi, atol=TOL):
        return _heading_property(M, psi, atol) is None

    if abs(np.sin(g) + M[2, 0]) < 1e-9 and np.cos(g) >= 0:        # sin(ry) = -M[2, 0], |ry| <= 90 deg
        return ("that is the AMC ry, the middle angle of R_z R_y R_x: a character turned 150 deg stores "
                "(180, 30, 180). Start from the definition: where does the body's forward axis point on the floor?")
    if abs(g) < np.pi / 2 and heading(g + np.pi):
        return "np.arctan(a / b) only returns -90..90 deg and cannot tell forwards from backwards: use np.arctan2"
    if heading(np.pi / 2 - g):
        return "the angle is measured from +z towards +x: check which argument of np.arctan2 is which"
    if heading(-g):
        return "the sign is flipped: R_y(+psi) turns +z towards +x"
    if heading(np.deg2rad(g), 1e-6):
        return "return radians, not degrees"
    left = rotation_y(-g) @ M @ np.array([1.0, 0.0, 0.0])               # the body's left axis, turned back by g
    if abs(left[2]) < 1e-9 and left[0] > 0:
        return ("that is where the body's left axis (+x) points, turned by 90 deg: the heading follows the "
                "forward axis, the two differ once the body rolls and pitches")
    return None


def _random_rotations(rng, n):
    return [M for M in random_matrix(n, rng) if abs(M[1, 2]) < 0.99]


def _heading_cases():
    out = [Case(rotation_y(_D(150.0)), label="a pure 150 deg turn, stored in AMC as (180, 30, 180)"),
           Case(matrix_from_euler([180.0, 30.0, 180.0], "xyz", degrees=True),
                label="the AMC numbers (rx, ry, rz) = (180, 30, 180): M = Rz Ry Rx"),
           Case(rotation_y(_D(40)) @ rotation_x(_D(20)) @ rotation_z(_D(10)), label="yaw 40, pitch 20, roll 10 deg"),
           Case(rotation_y(_D(-120.0)), label="facing back and to the right"),
           Case(rotation_y(_D(100)) @ rotation_z(_D(60)) @ rotation_x(_D(50)),
                label="turned 100 deg, then rolled 60 and pitched 50 deg (Y-Z-X)")]
    for label, m in _clips()[:2]:
        _, G = _root(m)
        out.append(Case(G[len(G) // 2], label=f"a frame of {label}"))
    _, G = _root(_clips()[4][1])
    out.append(Case(G[::50], label="a stack of frames: shape (6, 3, 3) -> (6,)"))
    out += [Case(M, label="a random rotation") for M in _random_rotations(np.random.default_rng(101), 6)]
    rng = extra_rng("check_heading_of")
    if rng is not None:                                     # make grade: rotations no student has seen
        out += [Case(M, label="a random rotation drawn by the grader") for M in _random_rotations(rng, 8)]
    return out


@_refusing("heading_of")
def check_heading_of(heading_of):
    """Check ``heading_of(M) -> psi`` (radians) for a root rotation ``M (3, 3)`` or a stack ``(..., 3, 3)``.

    No reference answer: ``psi`` is right when :math:`R_y(-\\psi) M` has a forward axis
    (its third column) with no sideways part, pointing ahead (x = 0, z > 0). Any angle
    equal modulo 2 pi passes. Cases: pure turns, the AMC numbers (180, 30, 180), rolled
    and pitched roots, frames of the bundled CMU clips, a stack and random rotations.

    Parameters
    ----------
    heading_of : callable
        The student's function ``heading_of(M)``: ``M`` an ndarray, shape (3, 3) or
        (..., 3, 3), a root rotation (column vectors, y up); it must return the heading
        in radians, a float for one matrix or an ndarray, shape (...), for a stack. It
        may not call kinlab's own heading functions, :func:`kinlab.rotations.euler_from_matrix`,
        :func:`kinlab.rotations.euler_from_quaternion` or
        :func:`kinlab.metrics.point_cloud_alignment` (``check_heading_of.forbid``).

    Returns
    -------
    CheckResult
        Truthy when every case passed; prints as the verdict: a pass line, or the first
        failing case with what is wrong and a hint. ``status`` is ``"passed"``,
        ``"failed"``, ``"error"``, ``"timed out"`` or ``"not implemented"``. A wrong,
        raising or looping function gives a result that is not passed, never an exception.
    """
    return check_function(heading_of, None, _heading_cases(), name="heading_of", arg_names=["M"],
                          verify=lambda case, got: _heading_property(case.args[0], got),
                          hints=_heading_hints, forbid=check_heading_of.forbid,
                          hint="the heading is the angle about +y from +z to the body's forward axis M[:, 2] "
                               "seen from above")


# -- 2. yaw, roll, pitch (Y-Z-X) ----------------------------------------------------------------

def _arrays(got, parts, what):
    """Check a tuple answer ``got`` part by part: ``parts`` is ``[(name, shape), ...]``.

    Returns the arrays, or ``None`` and one line saying what is wrong with which part.
    """
    if got is None:
        return None, not_numbers(None)
    if not isinstance(got, (tuple, list)) or len(got) != len(parts):
        return None, f"return {what}, got {show(got)}"
    out = []
    for (name, shape), g in zip(parts, got):
        why = not_numbers(g)
        if why:
            return None, f"{name}: {why}"
        a = np.asarray(g, dtype=float)
        if a.shape != shape:
            return None, f"{name}: expected shape {shape}, got {a.shape}"
        if not np.all(np.isfinite(a)):
            return None, f"{name} contains NaN or infinity"
        out.append(a)
    return out, None


def _triple(got, shape):
    return _arrays(got, [("yaw", shape), ("roll", shape), ("pitch", shape)], "three things (yaw, roll, pitch)")


def _yrp_verify(case, got):
    M = np.asarray(case.args[0], dtype=float)
    arrays, why = _triple(got, M.shape[:-2])
    if why:
        return why
    yaw, roll, pitch = arrays
    rebuilt = rotation_y(yaw) @ rotation_z(roll) @ rotation_x(pitch)
    err = np.abs(rebuilt - M).max()
    if err > REBUILD_TOL:
        return (f"R_y(yaw) R_z(roll) R_x(pitch) does not rebuild M (off by {err:.3g}); "
                f"got yaw {_deg(np.ravel(yaw)[0])}, "
                f"roll {_deg(np.ravel(roll)[0])}, pitch {_deg(np.ravel(pitch)[0])}")
    if np.any(np.abs(roll) > np.pi / 2 + 1e-12):
        return "roll must be in [-90, 90] deg (choose the solution with cos(roll) >= 0)"
    return None


#: ``1 - |sin|`` of the middle angle: below the first, the lock (to round-off); up to the second, near it
#: (where "your lock test is too loose" is the hint; the published near case is 1e-4 deg away, 1.5e-12).
_NEAR_LOCK = (1e-14, 1e-6)


def _yrp_hints(case, expected, got):
    M = np.asarray(case.args[0], dtype=float)
    if M.ndim == 2 and 1 - abs(M[1, 0]) < _NEAR_LOCK[0]:
        return ("this is the lock of Y-Z-X: the body's x axis is vertical (roll +-90 deg), so yaw and pitch turn "
                "about the same axis and only their sum (or difference) is defined. Choose pitch = 0 and find "
                "the yaw that rebuilds M")
    try:
        if any(np.iscomplexobj(g) for g in got):
            return None
        y, a, b = (np.asarray(g, dtype=float) for g in got)
        if M.ndim == 2 and _NEAR_LOCK[0] < 1 - abs(M[1, 0]) < _NEAR_LOCK[1] and np.abs(b).max() < 1e-12:
            return ("this M is near the lock but not at it (roll is 90 deg less 1e-4 deg): your lock test is too "
                    "loose, so it takes M for the lock and sets pitch = 0. Only where |sin(roll)| is 1 to "
                    "round-off are yaw and pitch undefined: make the test that tight")
        if np.abs(rotation_y(y) @ rotation_x(a) @ rotation_z(b) - M).max() < 1e-9:
            return "that is yaw, pitch, roll (M = R_y R_x R_z); the slide's order rolls (about z) before pitching"
        if np.abs(rotation_y(_D(y)) @ rotation_z(_D(a)) @ rotation_x(_D(b)) - M).max() < 1e-6:
            return "return radians, not degrees"
    except Exception:  # noqa: BLE001 - a hint is optional
        return None
    return None


_RZ90 = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])      # exact: no 6e-17 for cos 90 deg
_RY90 = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])


def _yrp_cases():
    out = [Case(rotation_y(_D(30)) @ rotation_z(_D(20)) @ rotation_x(_D(10)), label="yaw 30, roll 20, pitch 10 deg"),
           Case(rotation_y(_D(150.0)), label="a pure 150 deg turn"),
           Case(rotation_y(_D(-100)) @ rotation_z(_D(-35)) @ rotation_x(_D(160)), label="pitched past 90 deg"),
           Case(rotation_y(_D(40)) @ _RZ90 @ rotation_x(_D(25)), label="rolled onto the side: roll = 90 deg exactly"),
           Case(rotation_y(_D(-70)) @ _RZ90.T @ rotation_x(_D(-30)), label="roll = -90 deg exactly"),
           Case(rotation_y(_D(10)) @ rotation_z(_D(90 - 1e-4)) @ rotation_x(_D(5)), label="1e-4 deg from the lock")]
    _, G = _root(_clips()[1][1])
    out.append(Case(G[::20], label="frames of the real run: a stack (8, 3, 3)"))
    out += [Case(M, label="a random rotation") for M in random_matrix(6, np.random.default_rng(102))]
    rng = extra_rng("check_yaw_roll_pitch")
    if rng is not None:
        out += [Case(M, label="a random rotation drawn by the grader") for M in random_matrix(8, rng)]
    return out


@_refusing("yaw_roll_pitch")
def check_yaw_roll_pitch(yaw_roll_pitch):
    """Check ``yaw_roll_pitch(M) -> (yaw, roll, pitch)`` with ``M = R_y(yaw) R_z(roll) R_x(pitch)``.

    No reference answer: the angles are right when they rebuild ``M`` (to 1e-8) and
    ``roll`` is in [-pi/2, pi/2]. Cases include the lock (roll exactly +-90 deg, where any
    yaw and pitch that rebuild ``M`` pass), a point 1e-4 deg from it, a stack of frames
    of a real run and random rotations.

    Parameters
    ----------
    yaw_roll_pitch : callable
        The student's function ``yaw_roll_pitch(M)``: ``M`` an ndarray, shape (3, 3) or
        (..., 3, 3); it must return the three angles ``(yaw, roll, pitch)`` in radians,
        each a float or an ndarray, shape (...) (``M``'s leading shape). It may not call
        :func:`kinlab.rotations.euler_from_matrix` or the other functions of
        ``check_yaw_roll_pitch.forbid``.

    Returns
    -------
    CheckResult
        Truthy when every case passed; prints as the verdict: a pass line, or the first
        failing case with what is wrong and a hint. ``status`` is ``"passed"``,
        ``"failed"``, ``"error"``, ``"timed out"`` or ``"not implemented"``. A wrong,
        raising or looping function gives a result that is not passed, never an exception.
    """
    return check_function(yaw_roll_pitch, None, _yrp_cases(), name="yaw_roll_pitch", arg_names=["M"],
                          verify=_yrp_verify, hints=_yrp_hints, forbid=check_yaw_roll_pitch.forbid,
                          hint="write out R_y(yaw) R_z(roll) R_x(pitch) (sympy helps) and find entries that hold "
                               "one angle alone, or two angles as a sine/cosine pair")


# -- shared: what a washed clip must satisfy ----------------------------------------------------------

def _frames_of(W):
    """Why ``W`` is not a WashedMotion (None when it is one)."""
    if W is None:
        return not_numbers(None)
    if not isinstance(W, WashedMotion):
        return (f"return a kinlab.heading.WashedMotion(motion, start_yaw, start_xz, delta_yaw, delta_xz, height, "
                f"rest), got {show(W)}")
    return None


def _y_deviation(H):
    """How far each ``H (..., 3, 3)`` is from a rotation about +y (its y row and column must be e_y)."""
    off = np.abs(H[..., [0, 1, 1, 2], [1, 0, 2, 1]]).max(axis=-1)
    return np.maximum(off, np.abs(H[..., 1, 1] - 1))


def _turned_out(H, d):
    """Floor steps ``d (F, 2)`` turned out of the frames ``H (F, 3, 3)``: ``H (d_x, 0, d_z)`` on the floor."""
    d3 = np.stack([d[:, 0], np.zeros(len(d)), d[:, 1]], axis=-1)
    return np.einsum("fij,fj->fi", H, d3)[:, [0, 2]]


def _explains(pos, G, W, what="the clip"):
    """Why ``W``'s start, deltas, height and rest do not describe the root ``(pos, G)`` (None when they do)."""
    why = _frames_of(W)
    if why:
        return why
    F = len(pos)
    if W.num_frames != F:
        return f"{what} has {F} frames, the washed clip {W.num_frames}"
    Hf = G @ np.swapaxes(W.rest, -1, -2)                      # heading frames: G = H rest
    dev = _y_deviation(Hf)
    if dev.max() > 1e-8:
        k = int(np.argmax(dev))
        return (f"rest is not the root rotation with only a turn about +y taken off: G @ rest.T should be a "
                f"rotation about +y, but frame {k} is off by {dev[k]:.3g}")
    if W.method == "yxz":
        side = np.abs(W.rest[:, 0, 2])
        if side.max() > 1e-8 or np.any(W.rest[:, 2, 2] <= 0):
            k = int(np.argmax(side + (W.rest[:, 2, 2] <= 0)))
            return (f"rest still holds some heading: its forward axis rest[:, 2] should point straight ahead "
                    f"(x = 0, z > 0), frame {k} has {show(W.rest[k, :, 2])}")
    if np.abs(Hf[0] - rotation_y(W.start_yaw)).max() > 1e-8:
        return f"start_yaw = {_deg(W.start_yaw)} is not the heading of the first frame"
    if np.abs(W.start_xz - pos[0, [0, 2]]).max() > TOL * max(1.0, np.abs(pos).max()):
        return f"start_xz = {show(W.start_xz)} is not the first frame's floor position {show(pos[0, [0, 2]])}"
    if np.abs(W.height - pos[:, 1]).max() > 1e-9 * max(1.0, np.abs(pos).max()):
        return "height is not the root's world y of every frame"
    if F < 2:
        return None
    turn = Hf[1:] @ np.swapaxes(Hf[:-1], -1, -2)              # R_y(delta yaw_k)
    dev = np.abs(turn - rotation_y(W.delta_yaw)).max(axis=(1, 2))
    if dev.max() > 1e-8:
        k = int(np.argmax(dev))
        return (f"delta_yaw[{k}] = {_deg(W.delta_yaw[k])} is not the turn from frame {k} to frame {k + 1} "
                f"(off by {dev[k]:.3g} in the rotation)")
    if np.abs(W.delta_yaw).max() > np.pi + 1e-12:
        k = int(np.argmax(np.abs(W.delta_yaw)))
        return (f"delta_yaw[{k}] = {_deg(W.delta_yaw[k])}: the right turn, but not wrapped to (-180, 180] deg, "
                "so anything that scales or filters the deltas breaks")
    step = pos[1:, [0, 2]] - pos[:-1, [0, 2]]
    world = _turned_out(Hf[:-1], W.delta_xz)                  # H_{k-1} (d_x, 0, d_z) must be the world step
    dev = np.abs(world - step).max(axis=1)
    if dev.max() > 1e-8 * max(1.0, np.abs(step).max()):
        k = int(np.argmax(dev))
        return (f"delta_xz[{k}] = {show(W.delta_xz[k])} turned out of frame {k}'s heading frame gives the step "
                f"{show(world[k])}, but the root moved by {show(step[k])}")
    return None


def _wash_hints(motion, W):
    """A hint for a known mistake: which transformed ``delta_xz`` (or ``rest``) would explain the clip."""
    if not isinstance(W, WashedMotion) or W.num_frames < 2 or W.num_frames != motion.num_frames:
        return None
    pos, G = _root(motion)
    step = np.diff(pos[:, [0, 2]], axis=0)
    tol = 1e-6 * max(1.0, np.abs(step).max())
    Hf = G @ np.swapaxes(W.rest, -1, -2)                       # the heading frames the answer took off

    def explains(H, d):
        return np.abs(_turned_out(H, d) - step).max() < tol

    if close(W.delta_xz, step, 1e-6):
        return ("those are world-frame steps: express each one in the previous frame's heading frame (what the "
                "character would call forwards and to its left), or a new start heading cannot turn them")
    if _y_deviation(Hf).max() < 1e-6:
        if explains(Hf[1:], W.delta_xz):
            return "use the heading of the previous frame, k-1, for the step from k-1 to k"
        if explains(np.swapaxes(Hf[:-1], -1, -2), W.delta_xz):
            return "rotated the wrong way: into the heading frame means undoing the heading, R_y(-psi)"
        if explains(Hf[:-1], W.delta_xz[:, ::-1]) or close(W.delta_xz, step[:, ::-1], 1e-6):
            return "the columns are swapped: keep the order (x, z)"
    if close(W.rest, G, 1e-9):
        return "rest is the whole root rotation: take the heading off, rest = R_y(-psi) G"
    return None


def _call_wash(wash_clip, motion, where):
    return _call(wash_clip, "wash_clip", (motion,), where)


@_refusing("wash_clip")
def check_wash_clip(wash_clip):
    """Check ``wash_clip(motion) -> WashedMotion`` on real and synthetic clips, moved and turned.

    No reference answer: the washed clip must explain the clip (see the module
    docstring: ``rest`` takes only a turn about +y off the root rotation, ``start_yaw``
    and ``start_xz`` are the first frame's, ``height`` the root's world y, ``delta_yaw``
    the turns wrapped to (-pi, pi], ``delta_xz`` the floor steps in the previous frame's
    heading frame), and washing the clip turned by 180 deg and shifted must give the same
    deltas, heights and rest.

    Parameters
    ----------
    wash_clip : callable
        The student's function ``wash_clip(motion)``: ``motion`` a
        :class:`kinlab.mocap.Motion`; it must return a
        :class:`kinlab.heading.WashedMotion` of it (angles in radians, lengths in the
        clip's raw ASF units). It may not call the functions of ``check_wash_clip.forbid``.

    Returns
    -------
    CheckResult
        Truthy when every case passed; prints as the verdict: a pass line, or the first
        failing case with what is wrong and a hint. ``status`` is ``"passed"``,
        ``"failed"``, ``"error"``, ``"timed out"`` or ``"not implemented"``. A wrong,
        raising or looping function gives a result that is not passed, never an exception.
    """
    name = "wash_clip"
    refused = refuse_kinlab(wash_clip, name)
    if refused is not None:
        return refused
    cases = list(_clips())
    cases += _graders_moved("check_wash_clip", cases)
    for n, (label, motion) in enumerate(cases, 1):
        where = f"case {n} of {len(cases)} ({label})"
        W, failed = _call_wash(wash_clip, motion, where)
        if failed is not None:
            return failed
        why = _explains(*_root(motion), W)
        if why is None and W.num_frames > 1:
            moved = _half_turned(motion, (37.0, -55.0))
            where += ", turned by 180 deg and moved"
            W2, failed = _call_wash(wash_clip, moved, where)
            if failed is not None:
                return failed
            why = _explains(*_root(moved), W2)
            if why is not None:
                motion, W = moved, W2                 # report (and hint) on the clip that failed
            else:
                d = max(np.abs(W2.delta_yaw - W.delta_yaw).max(), np.abs(W2.delta_xz - W.delta_xz).max(),
                        np.abs(W2.height - W.height).max(), np.abs(W2.rest - W.rest).max())
                if d > 1e-8:
                    why = (f"moving the clip rigidly (a 180 deg turn about +y and a shift on the floor) changed your "
                           f"deltas, height or rest by {d:.3g}: they must describe the motion, not where it happens")
        if why is not None:
            return _failed(name, where, why, _wash_hints(motion, W), got=W)
    return CheckResult(name, True, f"✔ {name} passed on all {len(cases)} clips (and each moved and turned).", "passed")


# -- 4. re-animation -------------------------------------------------------------------------------------

def _root_pair(got, F):
    return _arrays(got, [("position", (F, 3)), ("rotation", (F, 3, 3))],
                   "a pair (position (F, 3), rotation (F, 3, 3))")


def _rigid_check(motion, root, start_yaw, start_xz, what):
    """Why ``root = (pos', G')`` is not ``motion`` moved rigidly to start at ``start_yaw``, ``start_xz``."""
    pos, G = _root(motion)
    pos2, G2 = root
    A = G2[0] @ G[0].T
    if _y_deviation(A) > 1e-8:
        return f"{what}: the first frame's rotation differs from the original by more than a turn about +y"
    f = rotation_y(-start_yaw) @ G2[0] @ np.array([0.0, 0.0, 1.0])
    if abs(f[0]) > 1e-8 or f[2] <= 0:
        return (f"{what}: the first frame faces elsewhere, not the requested start_yaw {_deg(start_yaw)}: turned back "
                f"by start_yaw, its forward axis points along {show(f)} instead of straight ahead (0, y, +z)")
    target0 = np.array([start_xz[0], pos[0, 1], start_xz[1]])
    if np.abs(pos2[0] - target0).max() > TOL * max(1.0, np.abs(target0).max()):
        return f"{what}: the first frame's root is at {show(pos2[0])}, expected {show(target0)} (start_xz, same height)"
    fk = _fk(motion)
    fk2 = _fk(motion, root=(pos2, G2))
    rigid = (fk.positions - pos[0]) @ A.T + target0
    err = np.abs(fk2.positions - rigid)
    if err.max() > 1e-8 * max(1.0, np.abs(rigid).max()):
        k, j = np.unravel_index(np.argmax(err.max(axis=-1)), err.shape[:2])
        return (f"{what}: the clip is not the original moved rigidly (one turn about +y, one shift on the floor): "
                f"joint {fk.names[j]!r} of frame {k} is {err[k, j].max():.3g} units off")
    return None


def _reanimate_hints(motion, W, got, start_yaw, start_xz):
    try:
        pos, G = _root(motion)
        pos2, G2 = (np.asarray(g, dtype=float) for g in got)
    except Exception:  # noqa: BLE001
        return None
    if close(pos2, pos, 1e-6) and close(G2, G, 1e-6):
        return "that is the original root: start the integration from start_yaw and start_xz"
    world = pos.copy()                                          # world-frame steps added from the new start
    world[:, [0, 2]] += np.asarray(start_xz, dtype=float) - pos[0, [0, 2]]
    if close(pos2, world, 1e-6):
        return ("the path keeps the original directions (a moonwalk): turn each step by the new heading of the "
                "frame before it, psi'_{k-1}, before adding it")
    return None


def _needs_wash_clip(name, student, wash_clip):
    """The result to give when the checker lacks the student's wash_clip, or is handed kinlab's own."""
    if wash_clip is None:
        return CheckResult(name, False, f"✘ {name}: pass your wash_clip of Exercise 3 too: "
                                        f"check_{name}({name}, wash_clip)", "error")
    for fn, n in ((student, name), (wash_clip, "wash_clip")):
        refused = refuse_kinlab(fn, n)
        if refused is not None:
            return refused
    return None


@_refusing("reanimate_root")
def check_reanimate_root(reanimate_root, wash_clip=None):
    """Check ``reanimate_root(washed, start_yaw, start_xz) -> (position (F, 3), rotation (F, 3, 3))``.

    ``wash_clip`` is the student's function of Exercise 3: the checker washes each clip
    with it and re-animates the result from the original start, from a new start, and
    with edited deltas.

    No reference answer: from the original start, forward kinematics must give the clip
    back; from a new start, the clip moved rigidly (one turn about +y, one shift on the
    floor) so that it starts at that heading and floor position; with edited deltas, a
    root whose washed deltas are the edited ones.

    Parameters
    ----------
    reanimate_root : callable
        The student's function ``reanimate_root(washed, start_yaw, start_xz)``:
        ``washed`` a :class:`kinlab.heading.WashedMotion` of ``F`` frames, ``start_yaw``
        the first frame's heading (float, radians), ``start_xz`` its floor position
        (ndarray, shape (2,), raw units); it must return ``(position, rotation)``, the
        root's world position, ndarray, shape (F, 3), and rotation, ndarray, shape
        (F, 3, 3). It may not call the functions of ``check_reanimate_root.forbid``.
    wash_clip : callable, optional
        The student's ``wash_clip`` of Exercise 3, already passing :func:`check_wash_clip`.
        Required: without it (or when it is kinlab's own function) the result is a
        failure that asks for it.

    Returns
    -------
    CheckResult
        Truthy when every case passed; prints as the verdict: a pass line, or the first
        failing case with what is wrong and a hint. ``status`` is ``"passed"``,
        ``"failed"``, ``"error"``, ``"timed out"`` or ``"not implemented"``. A wrong,
        raising or looping function gives a result that is not passed, never an exception.
    """
    name = "reanimate_root"
    refused = _needs_wash_clip(name, reanimate_root, wash_clip)
    if refused is not None:
        return refused
    cases = list(_clips())
    starts = [(_D(90.0), (0.0, 0.0)), (_D(-150.0), (120.0, -35.0)), (_D(200.0), (-10.0, 60.0)),
              (_D(45.0), (5.0, 5.0)), (_D(0.0), (0.0, 0.0))]
    extra = _graders_moved("check_reanimate_root", cases)
    rng = extra_rng("check_reanimate_root starts")
    if extra and rng is not None:
        cases += extra
        starts += [(rng.uniform(-2 * np.pi, 2 * np.pi), tuple(rng.uniform(-150.0, 150.0, 2))) for _ in extra]
    for n, ((label, motion), (y1, p1)) in enumerate(zip(cases, starts), 1):
        where = f"case {n} of {len(cases)} ({label})"
        W, failed = _call_wash(wash_clip, motion, where)
        if failed is not None:
            return failed
        why = _explains(*_root(motion), W)
        if why is not None:
            return CheckResult(name, False, f"✘ {name}: check_wash_clip(wash_clip) must pass first ({where}: {why})",
                               "failed")
        F = motion.num_frames
        trials = [("from the clip's own start", "back", W, W.start_yaw, W.start_xz),
                  (f"from a new start (heading {_deg(y1)}, floor position {p1})", "rigid", W, y1, np.array(p1))]
        if F > 2:
            edited = W.with_deltas(0.5 * W.delta_yaw, W.delta_xz * [1.0, 0.8])
            trials.append(("with edited deltas (half the turn rate, 80 % of the forward steps)", "edited", edited, y1,
                           np.array(p1)))
        for what, kind, Wt, y, p in trials:
            got, failed = _call(reanimate_root, name, (Wt, y, p), f"{where}, {what}")
            if failed is not None:
                return failed
            root, why = _root_pair(got, F)
            if why is None:
                if kind == "back":
                    fk, fk2 = _fk(motion), _fk(motion, root=root)
                    err = np.abs(fk2.positions - fk.positions).max()
                    if err > 1e-8 * max(1.0, np.abs(fk.positions).max()):
                        why = f"{what}: forward kinematics differs from the original clip by {err:.3g} units"
                elif kind == "rigid":
                    why = _rigid_check(motion, root, y, p, what)
                else:
                    why = _explains(*root, _with_start(Wt, y, p), what)
                    if why is not None:
                        why = f"{what}: the result does not follow the deltas it was given: {why}"
            if why is not None:
                hint = _reanimate_hints(motion, Wt, got, y, p) if root is not None else None
                return _failed(name, where, why, hint, got=got)
    return CheckResult(name, True, f"✔ {name} passed on all {len(cases)} clips: the original back, a rigid move "
                                   "from a new start, and edited deltas followed.", "passed")


def _with_start(W, start_yaw, start_xz):
    """``W`` with another start (what an edited re-animation must then satisfy)."""
    return dataclasses.replace(W, start_yaw=float(start_yaw), start_xz=np.asarray(start_xz, dtype=float))


# -- 5. back to the AMC root channels -----------------------------------------------------------------------

def _skeleton_with_order(skel, order):
    root = mocap.Root(order, skel.root.axis, skel.root.position, skel.root.orientation)
    return mocap.Skeleton([skel.bones[n] for n in skel.file_order], skel.hierarchy, root=root, units=skel.units,
                          name=skel.name)


def _read_root(skel, a):
    """``(position, rotation)`` that the AMC root values ``a (F, 6)`` stand for on ``skel``."""
    ch = {n: np.zeros((len(a), len(skel.bones[n].dof))) for n in skel.dof_bones}
    ch["root"] = a
    return mocap.root_transform(skel, mocap.Motion(skel, ch))


def _rebuild_errors(skel, a, pos, G):
    """Per frame: how far the root values ``a`` are from ``(pos, G)`` (rotation, position)."""
    pos2, G2 = _read_root(skel, a)
    return np.abs(G2 - G).max(axis=(1, 2)), np.abs(pos2 - pos).max(axis=1)


def _rebuilds(skel, a, pos, G):
    e_rot, e_pos = _rebuild_errors(skel, a, pos, G)
    return e_rot.max() <= REBUILD_TOL and e_pos.max() <= TOL * max(1.0, np.abs(pos).max())


def _channels_verify(case, got):
    skel, pos, G = case.args
    F = len(pos)
    why = not_numbers(got)
    if why:
        return why
    a = np.asarray(got, dtype=float)
    if a.shape != (F, 6):
        return f"expected shape ({F}, 6): one row per frame, the six values in the order {' '.join(skel.root.order)}"
    if not np.all(np.isfinite(a)):
        k = int(np.argmax(~np.all(np.isfinite(a), axis=1)))
        return f"row {k} contains NaN or infinity: {show(a[k])}"
    e_rot, e_pos = _rebuild_errors(skel, a, pos, G)
    if e_rot.max() > REBUILD_TOL or e_pos.max() > TOL * max(1.0, np.abs(pos).max()):
        k = int(np.argmax(e_rot + e_pos))
        return (f"reading your values back as the AMC root (order {' '.join(skel.root.order)}, M = Rz Ry Rx, "
                f"degrees) gives a rotation off by {e_rot[k]:.3g} and a position off by {e_pos[k]:.3g} at frame {k}: "
                f"your row {show(a[k])}")
    return None


#: Every order of six columns but the given one (for "the right values in the wrong columns").
_OTHER_ORDERS = np.array(list(itertools.permutations(range(6)))[1:])


def _reordered(skel, a, pos, G):
    """Whether another order of the columns of ``a (F, 6)`` would give ``(pos, G)`` back (all 719 tried at once)."""
    F = len(a)
    tried = np.swapaxes(a[:, _OTHER_ORDERS], 0, 1).reshape(-1, 6)          # (719 F, 6): each order's F rows
    pos2, G2 = _read_root(skel, tried)
    e_rot = np.abs(G2 - np.tile(G, (len(_OTHER_ORDERS), 1, 1))).max(axis=(1, 2)).reshape(-1, F)
    e_pos = np.abs(pos2 - np.tile(pos, (len(_OTHER_ORDERS), 1))).max(axis=1).reshape(-1, F)
    ok = (e_rot.max(axis=1) <= REBUILD_TOL) & (e_pos.max(axis=1) <= TOL * max(1.0, np.abs(pos).max()))
    return bool(ok.any())


def _channels_hints(case, expected, got):
    skel, pos, G = case.args
    if np.iscomplexobj(got):
        return None
    a = np.asarray(got, dtype=float)
    if a.shape != (len(pos), 6):
        return None
    a = np.where(np.isfinite(a), a, 0.0)
    e_rot, e_pos = _rebuild_errors(skel, a, pos, G)
    k = int(np.argmax(e_rot + e_pos))
    if e_rot[k] > REBUILD_TOL:
        off = 1 - abs(G[k, 2, 0])
        rz = [i for i, t in enumerate(skel.root.order) if t == "RZ"]
        if off < _NEAR_LOCK[0]:
            return ("at RY = +-90 deg (|M[2, 0]| = 1) RX and RZ turn about the same axis and only their difference "
                    "(or sum) is defined: choose RZ = 0 and find RX from the entries that remain")
        if _NEAR_LOCK[0] < off < _NEAR_LOCK[1] and rz and abs(a[k, rz[0]]) < 1e-12:
            return (f"frame {k} is near the lock but not at it (RY is 90 deg less 1e-4 deg): your lock test is too "
                    "loose, so it takes this root for the lock and sets RZ = 0. Only where |M[2, 0]| is 1 to "
                    "round-off are RX and RZ undefined: make the test that tight")
    rot_cols = [i for i, t in enumerate(skel.root.order) if t[0] == "R"]
    in_degrees = a.copy()
    in_degrees[:, rot_cols] = np.rad2deg(a[:, rot_cols])
    if _rebuilds(skel, in_degrees, pos, G):
        return "AMC angles are degrees"
    if _reordered(skel, a, pos, G):
        return "put each value in the column the skeleton's root order says (skeleton.root.order)"
    return None


def _channels_cases():
    out = []
    walk_label, walk = _clips()[0]
    skel = walk.skeleton
    pos, G = _root(walk)
    out.append(Case(skel, pos[::25], G[::25], label="frames of CMU 07_05 (order TX TY TZ RX RY RZ)"))
    p2, G2 = _root(_clips()[4][1])
    out.append(Case(skel, p2[::25], G2[::25], label="the walk turned to face about 175 deg"))
    lock = np.stack([rotation_z(_D(0.0)) @ _RY90 @ rotation_x(_D(30.0)),          # RY = +-90 deg exactly
                     rotation_z(_D(50.0)) @ _RY90.T @ rotation_x(_D(-20.0)),
                     _RY90,
                     matrix_from_euler([10.0, 90.0 - 1e-4, 5.0], "xyz", degrees=True)])
    out.append(Case(skel, np.tile([1.0, 17.0, -3.0], (4, 1)), lock,
                    label="a root pitched to RY = +-90 deg: the lock |M[2, 0]| = 1 (and 1e-4 deg from it)"))
    other = _skeleton_with_order(skel, ("RX", "RY", "RZ", "TX", "TY", "TZ"))
    out.append(Case(other, pos[::40], G[::40], label="a root whose order line is RX RY RZ TX TY TZ"))
    rng = np.random.default_rng(103)
    out.append(Case(skel, rng.normal(size=(8, 3)) * 20, random_matrix(8, rng), label="random rotations"))
    rng = extra_rng("check_root_channels")
    if rng is not None:
        out.append(Case(skel, rng.normal(size=(12, 3)) * 50, random_matrix(12, rng),
                        label="random rotations drawn by the grader"))
        out.append(Case(other, rng.normal(size=(6, 3)) * 50, random_matrix(6, rng),
                        label="random rotations drawn by the grader, order RX RY RZ TX TY TZ"))
    return out


@_refusing("root_channels")
def check_root_channels(root_channels):
    """Check ``root_channels(skeleton, position, rotation) -> (F, 6)`` AMC root values in the root's order.

    No reference answer: the values are right when, read back as the AMC root channels
    (:func:`kinlab.mocap.root_transform`), they give ``position`` and ``rotation`` again
    (rotation to 1e-8). Cases include roots at the lock ``RY = +-90 deg`` and a skeleton
    whose root order is ``RX RY RZ TX TY TZ``.

    Parameters
    ----------
    root_channels : callable
        The student's function ``root_channels(skeleton, position, rotation)``:
        ``skeleton`` a :class:`kinlab.mocap.Skeleton`, ``position`` an ndarray, shape
        (F, 3) (root world position, raw units), ``rotation`` an ndarray, shape
        (F, 3, 3) (``M = R_z(RZ) R_y(RY) R_x(RX)``); it must return an ndarray, shape
        (F, 6), the six root values per frame in the order ``skeleton.root.order``, angles
        in degrees. It may not call :func:`kinlab.rotations.euler_from_matrix`,
        :func:`kinlab.rotations.euler_from_quaternion` or the other functions of
        ``check_root_channels.forbid``.

    Returns
    -------
    CheckResult
        Truthy when every case passed; prints as the verdict: a pass line, or the first
        failing case with what is wrong and a hint. ``status`` is ``"passed"``,
        ``"failed"``, ``"error"``, ``"timed out"`` or ``"not implemented"``. A wrong,
        raising or looping function gives a result that is not passed, never an exception.
    """
    return check_function(root_channels, None, _channels_cases(), name="root_channels",
                          arg_names=["skeleton", "position", "rotation"], verify=_channels_verify,
                          hints=_channels_hints, forbid=check_root_channels.forbid,
                          hint="M = R_z(RZ) R_y(RY) R_x(RX): find the entry that holds RY alone, then two pairs "
                               "of entries that hold (sin, cos) of RX and of RZ")


# -- 6. writing the .amc, reading it back -------------------------------------------------------------------

#: The new start of the near-lock case: a quarter turn less 1e-7 rad.
_NEAR_LOCK_START = np.pi / 2 - 1e-7


@lru_cache(maxsize=None)
def _near_lock_clip():
    """CMU 14_24 frames 99-120 with its root rolled level and facing 30 deg: ``(motion, heading of frame 0)``.

    The root channels are ``(RX, 30 deg + e_k, 0)`` with the real pitch ``RX`` and
    ``-4e-7 <= e_k <= 0`` rad: with ``RZ = 0``, ``M = R_y(RY) R_x(RX)``, so the heading is
    ``RY`` itself (known without taking it out of a matrix). Moved to start facing
    :data:`_NEAR_LOCK_START`, every frame has ``RY`` within 5e-7 rad of 90 deg: asin of
    ``-M[2, 0]`` there loses half its digits, and the file is about 1e-8 units off (not 0).
    """
    stand = _bundled("14_24_f099-120")
    seq, (rx, ry, rz), _ = mocap.root_layout(stand.skeleton)
    root = np.array(stand.channels["root"], dtype=float)
    k = np.arange(stand.num_frames)
    root[:, ry] = np.rad2deg(_D(30.0) - 2e-7 * (1.0 - np.cos(k)))
    root[:, rz] = 0.0
    m = mocap.Motion(stand.skeleton, dict(stand.channels, root=root), stand.frame_numbers, stand.fps, stand.header)
    return _frozen(m), float(_D(root[0, ry]))


def _write_cases():
    """``(label, motion, start_yaw, start_xz, heading of frame 0 or None)`` of Exercise 6."""
    clips = _clips()
    lock, psi0 = _near_lock_clip()
    out = [(*clips[0], _D(90.0), (0.0, 0.0), None), (*clips[1], _D(-120.0), (40.0, -25.0), None),
           (*clips[2], _D(180.0), (-5.0, 12.0), None),
           ("CMU 14_24 frames 99-120 rolled level, moved to face 90 deg less 1e-7 rad: RY is that near its lock, "
            "so the file is not exact", lock, _NEAR_LOCK_START, (20.0, -30.0), psi0)]
    rng = extra_rng("check_write_reanimated")
    if rng is not None:
        for label, m in _graders_moved("check_write_reanimated clips", clips[:2]):
            out.append((label, m, rng.uniform(-np.pi, np.pi), tuple(rng.uniform(-150.0, 150.0, 2)), None))
    return out


def _measured_error(motion, back, start_yaw, start_xz, psi0=None):
    """The largest FK difference between ``back`` and ``motion`` moved rigidly to the new start (raw units).

    The turn is ``start_yaw - psi0`` when the first frame's heading ``psi0`` is known, else
    the one between the first frames of ``back`` and ``motion`` (the same to round-off
    away from a lock).
    """
    pos, G = _root(motion)
    if psi0 is None:
        A = _root(back)[1][0] @ G[0].T
    else:
        A = rotation_y(start_yaw - psi0)
    target0 = np.array([start_xz[0], pos[0, 1], start_xz[1]])
    rigid = (_fk(motion).positions - pos[0]) @ A.T + target0
    return float(np.abs(_fk(back).positions - rigid).max()), max(1.0, float(np.abs(rigid).max()))


def _write_verdict(motion, got, file, start_yaw, start_xz, psi0):
    """``(why, hint, back)``: what is wrong with the answer ``got`` and the ``file`` it wrote (why None: right)."""
    if got is None:
        return not_numbers(None), None, None
    if not isinstance(got, (tuple, list)) or len(got) != 2:
        return f"return a pair (the motion read back, the largest FK error), got {show(got)}", None, None
    if file is None:
        return "no file was written at the path given (or not a plain file)", None, None
    try:
        back = mocap.read_amc(file, motion.skeleton)
    except (mocap.ParseError, OSError, ValueError) as exc:
        return f"the file does not read as an AMC file of this skeleton: {exc}", None, None
    m_got, e_got = got
    if not isinstance(m_got, mocap.Motion) or m_got != back:
        return "the motion you return is not what the file holds (return what read_amc gives back)", None, back
    if back.header != motion.header:
        return (f"the file's header lines are {show(list(back.header))}, the clip's are {show(list(motion.header))}: "
                "write the clip's own header (motion.header)"), None, back
    if back.num_frames != motion.num_frames or not np.array_equal(back.frame_numbers, motion.frame_numbers):
        return (f"the file must hold the same frames, with the clip's own frame numbers "
                f"({motion.frame_numbers[0]} to {motion.frame_numbers[-1]})"), None, back
    why = _rigid_check(motion, _root(back), start_yaw, start_xz, "the file")
    if why is not None:
        return why, None, back
    for bone in motion.channels:
        if bone != "root" and not np.array_equal(back.channels[bone], motion.channels[bone]):
            return f"the file changed the channels of {bone!r}: only the root moves", None, back
    nope = not_numbers(e_got)
    if nope or np.ndim(e_got) != 0:
        return f"the error must be one number: {nope or show(e_got)}", None, back
    measured, scale = _measured_error(motion, back, start_yaw, start_xz, psi0)
    if abs(float(e_got) - measured) > 0.05 * measured + 1e-12 * scale:
        return (f"you report a largest FK error of {float(e_got):.3g}, the file's clip is {measured:.3g} from the "
                "rigidly moved original"), ("measure it: the largest difference, over every joint of every frame, "
                                           "between forward kinematics of what you read back and the original "
                                           "moved rigidly, p' = R_y(delta)(p - p_0) + p'_0; near RY = +-90 deg the "
                                           "file is not exact"), back
    return None, None, back


@_refusing("write_reanimated")
def check_write_reanimated(write_reanimated):
    """Check ``write_reanimated(motion, start_yaw, start_xz, path) -> (motion_read_back, max_error)``.

    The checker reads the file itself and checks that it holds the clip moved rigidly to
    the requested start, with the clip's header, frame numbers and every non-root
    channel, and that the returned error is the one measured (to 5 %). One case moves a
    clip to within 1e-7 rad of the lock ``RY = 90 deg``, where the file cannot be exact
    and the error is clearly not 0; another is numbered from frame 99.

    Parameters
    ----------
    write_reanimated : callable
        The student's function ``write_reanimated(motion, start_yaw, start_xz, path)``:
        ``motion`` a :class:`kinlab.mocap.Motion`, ``start_yaw`` a float (radians),
        ``start_xz`` an ndarray, shape (2,), ``path`` a str; it must write the clip moved
        to that start as an ``.amc`` file at ``path`` and return the pair ``(motion read
        back with read_amc, largest forward-kinematics error as one float)``. It may not
        call the functions of ``check_write_reanimated.forbid``.

    Returns
    -------
    CheckResult
        Truthy when every case passed; prints as the verdict: a pass line, or the first
        failing case with what is wrong and a hint. ``status`` is ``"passed"``,
        ``"failed"``, ``"error"``, ``"timed out"`` or ``"not implemented"``. A wrong,
        raising or looping function gives a result that is not passed, never an exception.
    """
    name = "write_reanimated"
    refused = refuse_kinlab(write_reanimated, name)
    if refused is not None:
        return refused
    cases = _write_cases()
    with scratch(write_reanimated) as files:
        for n, (label, motion, y, p, psi0) in enumerate(cases, 1):
            path = files.path(f"case{n}.amc")
            where = f"case {n} of {len(cases)} ({label}, new start {_deg(y)} at {show(np.array(p))})"
            got, failed = _call(write_reanimated, name, (motion, y, np.array(p), path), where)
            if failed is not None:
                return failed
            why, hint, back = _write_verdict(motion, got, files.fetch(path), y, p, psi0)
            if why is not None:
                return _failed(name, where, why, hint, got=(got, back))
    return CheckResult(name, True, f"✔ {name} passed: {len(cases)} files written, read back, and each the "
                                   "rigidly moved original with the error you measured.", "passed")


# -- 7. splicing ------------------------------------------------------------------------------------

@lru_cache(maxsize=None)
def _splice_cases():
    """``((label, a, b), ...)`` of Exercise 7 (cached, read-only)."""
    walk, run, stand = _bundled("07_05"), _bundled("09_06"), _bundled("14_24_f099-120")
    later = _published("07_05_f301-517_turned-70.amc")
    again = _half_turned(stand, (60.0, -45.0), header=(":FULLY-SPECIFIED", ":DEGREES"))
    out = (("the synthetic walk, then the synthetic jog (one skeleton)",
            _bundled("walk").select(slice(0, 300)), _bundled("jog").select(slice(0, 200))),
           ("CMU 07_05 frames 1-200, then frames 301-517 captured elsewhere and turned by -70 deg",
            walk.select(slice(0, 200)), later),
           ("CMU 09_06, first half then second half", run.select(slice(0, 70)), run.select(slice(70, None))),
           ("CMU 14_24 frames 99-120, then the same frames turned round, with another header",
            stand, again))
    return tuple((label, _frozen(a), _frozen(b)) for label, a, b in out)


def _splice_verdict(got, a, b, S, A, B):
    """``(why, hint)``: what is wrong with the splice ``got`` of ``a`` and ``b``, washed ``S``, ``A``, ``B``."""
    Fa = a.num_frames
    want_yaw = np.concatenate([A.delta_yaw, B.delta_yaw[:1], B.delta_yaw])
    want_xz = np.concatenate([A.delta_xz, B.delta_xz[:1], B.delta_xz])
    ey, exz = np.abs(S.delta_yaw - want_yaw), np.abs(S.delta_xz - want_xz).max(axis=1)
    if ey.max() > 1e-8 or exz.max() > 1e-8:
        k = int(np.argmax(ey + exz))
        part = "the join" if k == Fa - 1 else ("clip a" if k < Fa - 1 else "clip b")
        why = (f"the deltas at frame {k} -> {k + 1} ({part}) are turn {_deg(S.delta_yaw[k])}, step "
               f"{show(S.delta_xz[k])}; expected turn {_deg(want_yaw[k])}, step {show(want_xz[k])}")
        hint = None
        if k == Fa - 1:
            hint = ("b must continue from a's last frame by b's own first step: start b's re-animation at a's "
                    "last heading plus b's first delta yaw, and a's last position plus that first step "
                    "turned by a's last heading")
        return why, hint
    if max(np.abs(S.height[Fa:] - B.height).max(), np.abs(S.rest[Fa:] - B.rest).max()) > 1e-8:
        return "b's heights or roll and pitch changed: only its heading and floor position may", None
    for bone in a.channels:
        if bone != "root" and not np.array_equal(got.channels[bone][Fa:], b.channels[bone]):
            return f"the channels of {bone!r} in the second part are not b's", None
    return None, None


@_refusing("splice_clips")
def check_splice_clips(splice_clips, wash_clip=None):
    """Check ``splice_clips(a, b) -> Motion``: ``b`` continues where ``a`` ends.

    ``wash_clip`` is the student's function of Exercise 3: the spliced clip's deltas must
    be ``a``'s, then ``b``'s first step at the join, then ``b``'s.

    The spliced clip must also have ``F_a + F_b`` frames numbered on from ``a``'s first
    (one case starts at frame 99), have ``a``'s header, start with ``a`` unchanged, and
    keep ``b``'s heights, roll and pitch and its other joints' channels.

    Parameters
    ----------
    splice_clips : callable
        The student's function ``splice_clips(a, b)``: ``a``, ``b`` two
        :class:`kinlab.mocap.Motion` of one skeleton; it must return a
        :class:`kinlab.mocap.Motion`, ``b`` continuing where ``a`` ends. It may not call
        the functions of ``check_splice_clips.forbid``.
    wash_clip : callable, optional
        The student's ``wash_clip`` of Exercise 3, already passing :func:`check_wash_clip`.
        Required: without it (or when it is kinlab's own function) the result is a
        failure that asks for it.

    Returns
    -------
    CheckResult
        Truthy when every case passed; prints as the verdict: a pass line, or the first
        failing case with what is wrong and a hint. ``status`` is ``"passed"``,
        ``"failed"``, ``"error"``, ``"timed out"`` or ``"not implemented"``. A wrong,
        raising or looping function gives a result that is not passed, never an exception.
    """
    name = "splice_clips"
    refused = _needs_wash_clip(name, splice_clips, wash_clip)
    if refused is not None:
        return refused
    cases = list(_splice_cases())
    for k, (label, a, b) in enumerate(cases[1:3]):           # make grade: b turned and moved at random
        cases += [(f"{lb}: b", a, mb) for lb, mb in _graders_moved(f"check_splice_clips {k}", [(label, b)])]
    for n, (label, a, b) in enumerate(cases, 1):
        where = f"case {n} of {len(cases)} ({label})"
        got, failed = _call(splice_clips, name, (a, b), where)
        if failed is not None:
            return failed
        why, hint = None, None
        Fa, Fb = a.num_frames, b.num_frames
        if got is None:
            why = not_numbers(None)
        elif not isinstance(got, mocap.Motion):
            why = f"return a kinlab.mocap.Motion, got {show(got)}"
        elif got.num_frames != Fa + Fb:
            why = f"expected {Fa} + {Fb} = {Fa + Fb} frames, got {got.num_frames}"
        elif not np.array_equal(got.frame_numbers, a.frame_numbers[0] + np.arange(Fa + Fb)):
            why = (f"number the frames on from a's first frame ({a.frame_numbers[0]}, {a.frame_numbers[0] + 1}, ...), "
                   f"got {got.frame_numbers[0]}, {got.frame_numbers[1]}, ...")
        elif got.header != a.header:
            why = f"the spliced clip's header lines are {show(list(got.header))}: keep a's, {show(list(a.header))}"
        else:
            fk, fka = _fk(got), _fk(a)
            if np.abs(fk.positions[:Fa] - fka.positions).max() > 1e-9 * max(1.0, np.abs(fka.positions).max()):
                why = "the first part is not clip a as it was"
        if why is None:
            washed = {}
            for key, clip in (("spliced", got), ("a", a), ("b", b)):
                W, failed = _call_wash(wash_clip, clip, f"{where}: washing {key}")
                if failed is not None:
                    return failed
                if _explains(*_root(clip), W) is not None:
                    return CheckResult(name, False, f"✘ {name}: check_wash_clip(wash_clip) must pass first", "failed")
                washed[key] = W
            why, hint = _splice_verdict(got, a, b, washed["spliced"], washed["a"], washed["b"])
        if why is not None:
            return _failed(name, where, why, hint, got=got, root_rows=slice(Fa, None))
    return CheckResult(name, True, f"✔ {name} passed on all {len(cases)} splices.", "passed")
