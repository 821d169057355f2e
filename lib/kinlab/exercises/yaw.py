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

No checker holds a solution. Each verifies what a right answer must satisfy:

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
* a written ``.amc`` reads back as that rigid motion; a splice starts with the first clip,
  and its deltas are the first clip's, the second clip's first step at the join, then the
  second clip's.

Calling the library's own :mod:`kinlab.heading` functions (or, in exercise 5,
:func:`kinlab.rotations.euler_from_matrix`) from an answer is refused: the exercises ask
for the student's own code. Conventions as in :mod:`kinlab.heading`: radians, y up,
``R_y(psi)`` acts on ``(x, z)`` as ``(x cos psi + z sin psi, -x sin psi + z cos psi)``.
"""

from __future__ import annotations

import dataclasses
import tempfile
import warnings
from functools import lru_cache
from pathlib import Path

import numpy as np

from .. import mocap
from ..heading import WashedMotion, rotate_xz
from ..rotations import GimbalLockWarning, euler_from_matrix, matrix_from_euler, random_matrix
from ..transforms import rotation_x, rotation_y, rotation_z
from ._core import Case, CheckResult, call_student, check_function, close, not_numbers, refuse_kinlab, show

__all__ = ["check_heading_of", "check_yaw_roll_pitch", "check_wash_clip", "check_reanimate_root",
           "check_root_channels", "check_write_reanimated", "check_splice_clips"]

TOL = 1e-9
#: Angles rebuilt into a matrix: a little looser than TOL (asin near +-1 loses digits).
REBUILD_TOL = 1e-8
_D = np.deg2rad


def _deg(x):
    return f"{np.rad2deg(float(x)):.2f} deg"


# -- the clips the checkers use ------------------------------------------------------------------

def _moved(motion, turn, shift):
    """``motion`` turned by ``turn`` about +y (through the origin) and shifted by ``shift`` on the floor.

    The root channels are rebuilt in the root's order with the library's general Euler
    decomposition (the inverse of :func:`kinlab.mocap.root_transform`).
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


@lru_cache(maxsize=None)
def _clips():
    """``[(label, motion)]``: real clips, the synthetic turn, and moved copies (cached, read-only)."""
    _, walk = mocap.cmu_clip("07_05")
    _, run = mocap.cmu_clip("09_06")
    _, stand = mocap.cmu_clip("14_24_f099-120")
    turn = mocap.sample_motion("walk")
    return [
        ("CMU 07_05, a real walk (first 2.5 s)", walk.select(slice(0, 300))),
        ("CMU 09_06, a real run", run),
        ("CMU 14_24 frames 99-120, standing", stand),
        ("the synthetic walk that turns left by 117 deg", turn.select(slice(0, 601, 2))),
        ("CMU 07_05 turned to face about 175 deg (its heading crosses +-180)", _moved(walk.select(slice(0, 300)),
                                                                                       _D(174.0), (-80.0, 40.0))),
    ]


def _fk(motion, root=None):
    return mocap.forward_kinematics(motion.skeleton, motion, root=root)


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
    (M,) = case.args
    M = np.asarray(M)
    if M.ndim != 2:
        return "make it work on stacks too: index with M[..., i, j] so that leading dimensions are kept"
    fx, fz = M[0, 2], M[2, 2]
    if close(got, np.arcsin(np.clip(-M[2, 0], -1, 1)), angles=True):
        return ("that is the AMC ry, the middle angle of R_z R_y R_x: a character turned 150 deg stores "
                "(180, 30, 180). Start from the definition: where does the body's forward axis point on the floor?")
    if close(got, np.arctan(fx / fz), angles=True):
        return "np.arctan(a / b) only returns -90..90 deg and cannot tell forwards from backwards: use np.arctan2"
    if close(got, np.arctan2(fz, fx), angles=True):
        return "the angle is measured from +z towards +x: check which argument of np.arctan2 is which"
    if close(got, -np.arctan2(fx, fz), angles=True):
        return "the sign is flipped: R_y(+psi) turns +z towards +x"
    if close(got, np.rad2deg(np.arctan2(fx, fz)), 1e-6, angles=True):
        return "return radians, not degrees"
    if close(got, np.arctan2(-M[2, 0], M[0, 0]), angles=True):
        return ("that is where the body's left axis (+x) points, turned by 90 deg: the heading follows the "
                "forward axis, the two differ once the body rolls and pitches")
    return None


def _heading_cases():
    out = [Case(rotation_y(_D(150.0)), label="a pure 150 deg turn, stored in AMC as (180, 30, 180)"),
           Case(matrix_from_euler([180.0, 30.0, 180.0], "xyz", degrees=True),
                label="the AMC numbers (rx, ry, rz) = (180, 30, 180): M = Rz Ry Rx"),
           Case(rotation_y(_D(40)) @ rotation_x(_D(20)) @ rotation_z(_D(10)), label="yaw 40, pitch 20, roll 10 deg"),
           Case(rotation_y(_D(-120.0)), label="facing back and to the right"),
           Case(rotation_y(_D(100)) @ rotation_z(_D(60)) @ rotation_x(_D(50)),
                label="turned 100 deg, then rolled 60 and pitched 50 deg (Y-Z-X)")]
    for label, m in _clips()[:2]:
        _, G = mocap.root_transform(m.skeleton, m)
        out.append(Case(G[len(G) // 2], label=f"a frame of {label}"))
    _, G = mocap.root_transform(_clips()[4][1].skeleton, _clips()[4][1])
    out.append(Case(G[::50], label="a stack of frames: shape (6, 3, 3) -> (6,)"))
    rng = np.random.default_rng(101)
    out += [Case(M, label="a random rotation") for M in random_matrix(6, rng)
            if abs(M[1, 2]) < 0.99]
    return out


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
        may not call kinlab's own heading functions.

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
                          hints=_heading_hints,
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


def _yrp_hints(case, expected, got):
    M = np.asarray(case.args[0], dtype=float)
    if M.ndim == 2 and abs(abs(M[1, 0]) - 1) < 1e-9:
        return ("this is the lock of Y-Z-X: the body's x axis is vertical (roll +-90 deg), so yaw and pitch turn "
                "about the same axis and only their sum (or difference) is defined. Choose pitch = 0 and find "
                "the yaw that rebuilds M")
    try:
        y, a, b = (np.asarray(g, dtype=float) for g in got)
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
    _, G = mocap.root_transform(_clips()[1][1].skeleton, _clips()[1][1])
    out.append(Case(G[::20], label="frames of the real run: a stack (8, 3, 3)"))
    out += [Case(M, label="a random rotation") for M in random_matrix(6, np.random.default_rng(102))]
    return out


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
        each a float or an ndarray, shape (...) (``M``'s leading shape).

    Returns
    -------
    CheckResult
        Truthy when every case passed; prints as the verdict: a pass line, or the first
        failing case with what is wrong and a hint. ``status`` is ``"passed"``,
        ``"failed"``, ``"error"``, ``"timed out"`` or ``"not implemented"``. A wrong,
        raising or looping function gives a result that is not passed, never an exception.
    """
    return check_function(yaw_roll_pitch, None, _yrp_cases(), name="yaw_roll_pitch", arg_names=["M"],
                          verify=_yrp_verify, hints=_yrp_hints,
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
    # H_{k-1} applied to (d_x, 0, d_z), on the floor, must be the world step
    d3 = np.stack([W.delta_xz[:, 0], np.zeros(F - 1), W.delta_xz[:, 1]], axis=-1)
    world = np.einsum("fij,fj->fi", Hf[:-1], d3)[:, [0, 2]]
    dev = np.abs(world - step).max(axis=1)
    if dev.max() > 1e-8 * max(1.0, np.abs(step).max()):
        k = int(np.argmax(dev))
        return (f"delta_xz[{k}] = {show(W.delta_xz[k])} turned out of frame {k}'s heading frame gives the step "
                f"{show(world[k])}, but the root moved by {show(step[k])}")
    return None


def _wash_hints(motion, W):
    if not isinstance(W, WashedMotion) or W.num_frames < 2:
        return None
    pos, G = mocap.root_transform(motion.skeleton, motion)
    step = np.diff(pos[:, [0, 2]], axis=0)
    Hf = G @ np.swapaxes(W.rest, -1, -2)
    yaw = np.arctan2(Hf[:, 0, 2], Hf[:, 2, 2])                 # the heading frames' angles
    if close(W.delta_xz, step, 1e-6):
        return ("those are world-frame steps: express each one in the previous frame's heading frame (what the "
                "character would call forwards and to its left), or a new start heading cannot turn them")
    if close(W.delta_xz, rotate_xz(-yaw[1:], step), 1e-6):
        return "use the heading of the previous frame, k-1, for the step from k-1 to k"
    if close(W.delta_xz, rotate_xz(yaw[:-1], step), 1e-6):
        return "rotated the wrong way: into the heading frame means undoing the heading, R_y(-psi)"
    if close(W.delta_xz, step[:, ::-1], 1e-6) or close(W.delta_xz, rotate_xz(-yaw[:-1], step)[:, ::-1], 1e-6):
        return "the columns are swapped: keep the order (x, z)"
    if close(W.rest, G, 1e-9):
        return "rest is the whole root rotation: take the heading off, rest = R_y(-psi) G"
    return None


def _wash_cases():
    return [Case(m, label=label) for label, m in _clips()]


def _call_wash(wash_clip, motion, where):
    return call_student(wash_clip, (motion,), name="wash_clip", where=where)


def check_wash_clip(wash_clip):
    """Check ``wash_clip(motion) -> WashedMotion`` on real and synthetic clips, moved and turned.

    No reference answer: the washed clip must explain the clip (see the module
    docstring: ``rest`` takes only a turn about +y off the root rotation, ``start_yaw``
    and ``start_xz`` are the first frame's, ``height`` the root's world y, ``delta_yaw``
    the turns wrapped to (-pi, pi], ``delta_xz`` the floor steps in the previous frame's
    heading frame), and washing the clip turned by 120 deg and shifted must give the same
    deltas, heights and rest.

    Parameters
    ----------
    wash_clip : callable
        The student's function ``wash_clip(motion)``: ``motion`` a
        :class:`kinlab.mocap.Motion`; it must return a
        :class:`kinlab.heading.WashedMotion` of it (angles in radians, lengths in the
        clip's raw ASF units).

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
    cases = _wash_cases()
    for n, case in enumerate(cases, 1):
        (motion,) = case.args
        where = f"case {n} of {len(cases)} ({case.label})"
        W, failed = _call_wash(wash_clip, motion, where)
        if failed is not None:
            return failed
        pos, G = mocap.root_transform(motion.skeleton, motion)
        why = _explains(pos, G, W)
        if why is None and W.motion.num_frames == motion.num_frames and W.num_frames > 1:
            moved = _moved(motion, 2.1, (37.0, -55.0))
            where += ", turned by 120 deg and moved"
            W2, failed = _call_wash(wash_clip, moved, where)
            if failed is not None:
                return failed
            why = _explains(*mocap.root_transform(moved.skeleton, moved), W2)
            if why is not None:
                motion, W = moved, W2                 # report (and hint) on the clip that failed
            elif _frames_of(W2) is None:
                d = max(np.abs(W2.delta_yaw - W.delta_yaw).max(), np.abs(W2.delta_xz - W.delta_xz).max(),
                        np.abs(W2.height - W.height).max(), np.abs(W2.rest - W.rest).max())
                if d > 1e-8:
                    why = (f"moving the clip rigidly (a 120 deg turn about +y and a shift on the floor) changed your "
                           f"deltas, height or rest by {d:.3g}: they must describe the motion, not where it happens")
            else:
                why = _frames_of(W2)
        if why is not None:
            lines = [f"✘ {name} is not right yet: {where}", "  " + why.replace("\n", "\n  ")]
            hint = _wash_hints(motion, W)
            if hint:
                lines.append(f"  hint: {hint}")
            return CheckResult(name, False, "\n".join(lines), "failed")
    return CheckResult(name, True, f"✔ {name} passed on all {len(cases)} clips (and each moved and turned).", "passed")


# -- 4. re-animation -------------------------------------------------------------------------------------

def _root_pair(got, F):
    return _arrays(got, [("position", (F, 3)), ("rotation", (F, 3, 3))],
                   "a pair (position (F, 3), rotation (F, 3, 3))")


def _rigid_check(motion, root, start_yaw, start_xz, what):
    """Why ``root = (pos', G')`` is not ``motion`` moved rigidly to start at ``start_yaw``, ``start_xz``."""
    pos, G = mocap.root_transform(motion.skeleton, motion)
    pos2, G2 = root
    A = G2[0] @ G[0].T
    if _y_deviation(A) > 1e-8:
        return f"{what}: the first frame's rotation differs from the original by more than a turn about +y"
    f = rotation_y(-start_yaw) @ G2[0] @ np.array([0.0, 0.0, 1.0])
    if abs(f[0]) > 1e-8 or f[2] <= 0:
        got = np.arctan2((G2[0] @ [0, 0, 1.0])[0], (G2[0] @ [0, 0, 1.0])[2])
        return f"{what}: the first frame faces {_deg(got)}, not the requested start_yaw {_deg(start_yaw)}"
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
        pos, G = mocap.root_transform(motion.skeleton, motion)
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
        (F, 3, 3).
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
    cases = _wash_cases()
    starts = [(_D(90.0), (0.0, 0.0)), (_D(-150.0), (120.0, -35.0)), (_D(200.0), (-10.0, 60.0)),
              (_D(45.0), (5.0, 5.0)), (_D(0.0), (0.0, 0.0))]
    for n, (case, (y1, p1)) in enumerate(zip(cases, starts), 1):
        (motion,) = case.args
        where = f"case {n} of {len(cases)} ({case.label})"
        W, failed = _call_wash(wash_clip, motion, where)
        if failed is not None:
            return failed
        pos, G = mocap.root_transform(motion.skeleton, motion)
        why = _explains(pos, G, W)
        if why is not None:
            return CheckResult(name, False, f"✘ {name}: check_wash_clip(wash_clip) must pass first ({where}: {why})",
                               "failed")
        F = motion.num_frames
        trials = [("from the clip's own start", W, W.start_yaw, W.start_xz),
                  (f"from a new start (heading {_deg(y1)}, floor position {p1})", W, y1, np.array(p1))]
        if F > 2:
            edited = W.with_deltas(0.5 * W.delta_yaw, W.delta_xz * [1.0, 0.8])
            trials.append(("with edited deltas (half the turn rate, 80 % of the forward steps)", edited, y1,
                           np.array(p1)))
        for what, Wt, y, p in trials:
            got, failed = call_student(reanimate_root, (Wt, y, p), name=name, where=f"{where}, {what}")
            if failed is not None:
                return failed
            root, why = _root_pair(got, F)
            if why is None:
                if Wt is W and what.startswith("from the clip"):
                    fk, fk2 = _fk(motion), _fk(motion, root=root)
                    err = np.abs(fk2.positions - fk.positions).max()
                    if err > 1e-8 * max(1.0, np.abs(fk.positions).max()):
                        why = f"{what}: forward kinematics differs from the original clip by {err:.3g} units"
                elif Wt is W:
                    why = _rigid_check(motion, root, y, p, what)
                else:
                    why = _explains(*root, _with_start(Wt, y, p), what)
                    if why is not None:
                        why = f"{what}: the result does not follow the deltas it was given: {why}"
            if why is not None:
                lines = [f"✘ {name} is not right yet: {where}", "  " + why.replace("\n", "\n  ")]
                hint = _reanimate_hints(motion, Wt, got, y, p) if root is not None else None
                if hint:
                    lines.append(f"  hint: {hint}")
                return CheckResult(name, False, "\n".join(lines), "failed")
    return CheckResult(name, True, f"✔ {name} passed on all {len(cases)} clips: the original back, a rigid move "
                                   "from a new start, and edited deltas followed.", "passed")


def _with_start(W, start_yaw, start_xz):
    """``W`` with another start (what an edited re-animation must then satisfy)."""
    return dataclasses.replace(W, start_yaw=float(start_yaw), start_xz=np.asarray(start_xz, dtype=float))


# -- 5. back to the AMC root channels -----------------------------------------------------------------------

_EULER = ("kinlab.rotations.euler_from_matrix", "kinlab.rotations.euler_from_quaternion")


def _skeleton_with_order(skel, order):
    root = mocap.Root(order, skel.root.axis, skel.root.position, skel.root.orientation)
    return mocap.Skeleton([skel.bones[n] for n in skel.file_order], skel.hierarchy, root=root, units=skel.units,
                          name=skel.name)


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
    ch = {n: np.zeros((F, len(skel.bones[n].dof))) for n in skel.dof_bones}
    ch["root"] = a
    pos2, G2 = mocap.root_transform(skel, mocap.Motion(skel, ch))
    e_pos, e_rot = np.abs(pos2 - pos).max(axis=1), np.abs(G2 - G).max(axis=(1, 2))
    if e_rot.max() > REBUILD_TOL or e_pos.max() > TOL * max(1.0, np.abs(pos).max()):
        k = int(np.argmax(e_rot + e_pos))
        return (f"reading your values back as the AMC root (order {' '.join(skel.root.order)}, M = Rz Ry Rx, "
                f"degrees) gives a rotation off by {e_rot[k]:.3g} and a position off by {e_pos[k]:.3g} at frame {k}: "
                f"your row {show(a[k])}")
    return None


def _channels_hints(case, expected, got):
    skel, pos, G = case.args
    a = np.asarray(got, dtype=float)
    if a.shape != (len(pos), 6):
        return None
    ch = {n: np.zeros((len(pos), len(skel.bones[n].dof))) for n in skel.dof_bones}
    ch["root"] = np.where(np.isfinite(a), a, 0.0)
    _, G2 = mocap.root_transform(skel, mocap.Motion(skel, ch))
    k = int(np.argmax(np.abs(G2 - G).max(axis=(1, 2)) + ~np.all(np.isfinite(a), axis=1)))
    if abs(abs(G[k, 2, 0]) - 1) < 1e-9:
        return ("at RY = +-90 deg (|M[2, 0]| = 1) RX and RZ turn about the same axis and only their difference "
                "(or sum) is defined: choose RZ = 0 and find RX from the entries that remain")
    rot_cols = [i for i, t in enumerate(skel.root.order) if t[0] == "R"]
    if np.abs(a[:, rot_cols]).max() <= np.pi + 1e-9 and np.abs(G - np.eye(3)).max() > 0.1:
        return "AMC angles are degrees"
    return "put each value in the column the skeleton's root order says (skeleton.root.order)"


def _channels_cases():
    out = []
    walk_label, walk = _clips()[0]
    skel = walk.skeleton
    pos, G = mocap.root_transform(skel, walk)
    out.append(Case(skel, pos[::25], G[::25], label="frames of CMU 07_05 (order TX TY TZ RX RY RZ)"))
    moved = _clips()[4][1]
    p2, G2 = mocap.root_transform(skel, moved)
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
    return out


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
        in degrees. It may not call :func:`kinlab.rotations.euler_from_matrix` or
        :func:`kinlab.rotations.euler_from_quaternion`.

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
                          hints=_channels_hints, forbid=_EULER,
                          hint="M = R_z(RZ) R_y(RY) R_x(RX): find the entry that holds RY alone, then two pairs "
                               "of entries that hold (sin, cos) of RX and of RZ")


# -- 6. writing the .amc, reading it back -------------------------------------------------------------------

def check_write_reanimated(write_reanimated):
    """Check ``write_reanimated(motion, start_yaw, start_xz, path) -> (motion_read_back, max_error)``.

    The checker reads the file itself and checks that it holds the clip moved rigidly to
    the requested start, and that the returned error is the one measured.

    Three clips are written into a temporary directory; the file must read with
    :func:`kinlab.mocap.read_amc`, keep the clip's frame numbers and every non-root
    channel, and the reported error must match the measured one to 1 %.

    Parameters
    ----------
    write_reanimated : callable
        The student's function ``write_reanimated(motion, start_yaw, start_xz, path)``:
        ``motion`` a :class:`kinlab.mocap.Motion`, ``start_yaw`` a float (radians),
        ``start_xz`` an ndarray, shape (2,), ``path`` a str; it must write the clip moved
        to that start as an ``.amc`` file at ``path`` and return the pair ``(motion read
        back with read_amc, largest forward-kinematics error as one float)``.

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
    clips = _clips()
    cases = [(clips[0], _D(90.0), (0.0, 0.0)), (clips[1], _D(-120.0), (40.0, -25.0)),
             (clips[2], _D(180.0), (-5.0, 12.0))]
    with tempfile.TemporaryDirectory(prefix="kinlab-amc-") as tmp:
        for n, ((label, motion), y, p) in enumerate(cases, 1):
            path = Path(tmp) / f"case{n}.amc"
            where = f"case {n} of {len(cases)} ({label}, new start {_deg(y)} at {p})"
            got, failed = call_student(write_reanimated, (motion, y, np.array(p), str(path)), name=name, where=where)
            if failed is not None:
                return failed
            why = None
            if got is None:
                why = not_numbers(None)
            elif not isinstance(got, (tuple, list)) or len(got) != 2:
                why = f"return a pair (the motion read back, the largest FK error), got {show(got)}"
            elif not path.is_file():
                why = "no file was written at the path given"
            if why is None:
                try:
                    back = mocap.read_amc(path, motion.skeleton)
                except (mocap.ParseError, OSError, ValueError) as exc:
                    why = f"the file does not read as an AMC file of this skeleton: {exc}"
            if why is None:
                m_got, e_got = got
                if not isinstance(m_got, mocap.Motion) or m_got != back:
                    why = "the motion you return is not what the file holds (return what read_amc gives back)"
                elif back.num_frames != motion.num_frames or not np.array_equal(back.frame_numbers,
                                                                                  motion.frame_numbers):
                    why = "the file must hold the same frames, with the clip's own frame numbers"
                else:
                    why = _rigid_check(motion, mocap.root_transform(back.skeleton, back), y, p, "the file")
                    for bone in motion.channels:
                        if why is None and bone != "root" and not np.array_equal(back.channels[bone],
                                                                                  motion.channels[bone]):
                            why = f"the file changed the channels of {bone!r}: only the root moves"
                if why is None:
                    nope = not_numbers(e_got)
                    if nope or np.ndim(e_got) != 0:
                        why = f"the error must be one number: {nope or show(e_got)}"
                    else:
                        pos, G = mocap.root_transform(motion.skeleton, motion)
                        pb, Gb = mocap.root_transform(back.skeleton, back)
                        A = Gb[0] @ G[0].T
                        rigid = (_fk(motion).positions - pos[0]) @ A.T + pb[0]
                        measured = float(np.abs(_fk(back).positions - rigid).max())
                        if abs(float(e_got) - measured) > 1e-9 + 0.01 * measured:
                            why = (f"you report a largest FK error of {float(e_got):.3g}, the file's clip is "
                                   f"{measured:.3g} from the rigidly moved original")
            if why is not None:
                return CheckResult(name, False, f"✘ {name} is not right yet: {where}\n  " + why.replace("\n", "\n  "),
                                   "failed")
    return CheckResult(name, True, f"✔ {name} passed: {len(cases)} files written, read back, and each the "
                                   "rigidly moved original.", "passed")


# -- 7. splicing ------------------------------------------------------------------------------------

def _splice_cases():
    walk_label, walk = _clips()[0]
    _, full_walk = mocap.cmu_clip("07_05")
    _, run = mocap.cmu_clip("09_06")
    later = _moved(full_walk.select(slice(300, 517)), _D(-70.0), (150.0, 90.0))
    return [("the synthetic walk, then the synthetic jog (one skeleton)",
             mocap.sample_motion("walk").select(slice(0, 300)), mocap.sample_motion("jog").select(slice(0, 200))),
            ("CMU 07_05 frames 1-200, then frames 301-517 captured elsewhere and turned by -70 deg",
             full_walk.select(slice(0, 200)), later),
            ("CMU 09_06, first half then second half", run.select(slice(0, 70)), run.select(slice(70, None)))]


def check_splice_clips(splice_clips, wash_clip=None):
    """Check ``splice_clips(a, b) -> Motion``: ``b`` continues where ``a`` ends.

    ``wash_clip`` is the student's function of Exercise 3: the spliced clip's deltas must
    be ``a``'s, then ``b``'s first step at the join, then ``b``'s.

    The spliced clip must also have ``F_a + F_b`` frames numbered on from ``a``'s first,
    start with ``a`` unchanged, and keep ``b``'s heights, roll and pitch and its other
    joints' channels.

    Parameters
    ----------
    splice_clips : callable
        The student's function ``splice_clips(a, b)``: ``a``, ``b`` two
        :class:`kinlab.mocap.Motion` of one skeleton; it must return a
        :class:`kinlab.mocap.Motion`, ``b`` continuing where ``a`` ends.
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
    cases = _splice_cases()
    for n, (label, a, b) in enumerate(cases, 1):
        where = f"case {n} of {len(cases)} ({label})"
        got, failed = call_student(splice_clips, (a, b), name=name, where=where)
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
            why = f"number the frames on from a's first frame ({a.frame_numbers[0]}, {a.frame_numbers[0] + 1}, ...)"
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
                pos, G = mocap.root_transform(clip.skeleton, clip)
                if _explains(pos, G, W) is not None:
                    return CheckResult(name, False, f"✘ {name}: check_wash_clip(wash_clip) must pass first", "failed")
                washed[key] = W
            S, A, B = washed["spliced"], washed["a"], washed["b"]
            want_yaw = np.concatenate([A.delta_yaw, B.delta_yaw[:1], B.delta_yaw])
            want_xz = np.concatenate([A.delta_xz, B.delta_xz[:1], B.delta_xz])
            ey, exz = np.abs(S.delta_yaw - want_yaw), np.abs(S.delta_xz - want_xz).max(axis=1)
            if ey.max() > 1e-8 or exz.max() > 1e-8:
                k = int(np.argmax(ey + exz))
                part = "the join" if k == Fa - 1 else ("clip a" if k < Fa - 1 else "clip b")
                why = (f"the deltas at frame {k} -> {k + 1} ({part}) are turn {_deg(S.delta_yaw[k])}, step "
                       f"{show(S.delta_xz[k])}; expected turn {_deg(want_yaw[k])}, step {show(want_xz[k])}")
                if k == Fa - 1:
                    hint = ("b must continue from a's last frame by b's own first step: start b's re-animation at a's "
                            "last heading plus b's first delta yaw, and a's last position plus that first step "
                            "turned by a's last heading")
            elif max(np.abs(S.height[Fa:] - B.height).max(), np.abs(S.rest[Fa:] - B.rest).max()) > 1e-8:
                why = "b's heights or roll and pitch changed: only its heading and floor position may"
            else:
                for bone in a.channels:
                    if bone != "root" and not np.array_equal(got.channels[bone][Fa:], b.channels[bone]):
                        why = f"the channels of {bone!r} in the second part are not b's"
                        break
        if why is not None:
            lines = [f"✘ {name} is not right yet: {where}", "  " + why.replace("\n", "\n  ")]
            if hint:
                lines.append(f"  hint: {hint}")
            return CheckResult(name, False, "\n".join(lines), "failed")
    return CheckResult(name, True, f"✔ {name} passed on all {len(cases)} splices.", "passed")
