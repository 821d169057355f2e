"""Checkers for notebook 11 (evaluation functions).

* :func:`check_geodesic_angles` - ``geodesic_angles(Ra, Rb) -> theta``: the per-joint
  rotation angle between two stacks of rotation matrices ``(..., 3, 3)``, in ``[0, pi]``,
  found from the trace (the student derives how).
* :func:`check_velocity_distance` - ``velocity_distance(A, B, fps) -> d``: a new evaluation
  function, velocities compared after the Kovar-Gleicher alignment of the positions:
  ``sum |v_a - R_y(theta) v_b|^2`` over the window's frame differences and joints, with
  ``theta`` the angle that lines the positions of ``B`` up with those of ``A``. Its
  reference is not printed in the notebook.

Both refuse :func:`kinlab.rotations.angle_between`, :func:`kinlab.metrics.joint_angles` and every
function that reads an angle off a rotation (:data:`kinlab.exercises._forbid.NOTEBOOK_11`);
:func:`kinlab.metrics.point_cloud_alignment` is the building block of the second.
"""

from __future__ import annotations

import numpy as np

from ..metrics import apply_floor_transform, point_cloud_alignment, point_cloud_distance
from ..mocap import CMU_METRES_PER_UNIT, cmu_clip, forward_kinematics
from ..rotations import angle_between, matrix_from_axis_angle, random_matrix
from ..transforms import rotation_y
from ._core import Case, close, compare_allclose, make_checker
from ._forbid import NOTEBOOK_11, own
from ._numeric import read_only

__all__ = ["check_geodesic_angles", "check_velocity_distance"]

_FORBID = NOTEBOOK_11 + own(__name__, "_velocity_reference")


def _as(x):
    try:
        return np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        return None


# -- 1. geodesic angles ----------------------------------------------------------------------

def _geo_hints(case, expected, got):
    Ra, Rb = case.args
    g = _as(got)
    if g is None:
        return "return an array of angles, one per rotation pair"
    if g.shape == expected.shape and np.isnan(g).any():
        return ("NaN: round-off can push (trace - 1) / 2 a hair above 1 for equal rotations; "
                "clip it to [-1, 1] before np.arccos")
    if close(g, angle_between(np.swapaxes(Ra, -1, -2), Rb), atol=1e-7):
        return "that is the angle of Ra @ Rb; the rotation from Ra to Rb is Ra.T @ Rb"
    if close(g, np.rad2deg(expected), 1e-5):
        return "return radians, not degrees"
    tr = np.trace(np.swapaxes(Ra, -1, -2) @ Rb, axis1=-2, axis2=-1)
    if close(g, np.arccos(np.clip(tr / 3, -1, 1)), atol=1e-7):
        return ("the trace of a rotation by theta is not 3 cos(theta): work it out for R_z(theta), "
                "whose axis stays fixed (the trace does not depend on the axis)")
    if close(g, np.arccos(np.clip((tr - 1) / 2, -1, 1)) / 2, atol=1e-7) or close(g, 2 * expected, atol=1e-7):
        return "off by a factor 2: solve the trace of R_z(theta) for theta itself"
    if g.shape != expected.shape:
        return "one angle per pair: sum over the matrix indices only, keep the leading dimensions"
    return None


def _geo_random(rng):
    A = random_matrix((4, 5), rng)
    B = random_matrix((4, 5), rng)
    small = A @ matrix_from_axis_angle(rng.normal(size=(4, 5, 3)), rng.uniform(0, 1e-3, (4, 5)))
    return [Case(A, B, label="random rotations, 4 x 5 joints"), Case(A, small, label="tiny differences")]


def _equal_pairs():
    R = random_matrix(40, np.random.default_rng(7))
    return Case(R, R.copy(), label="equal rotations: the angle is 0")


check_geodesic_angles = make_checker(
    angle_between,
    cases=read_only([Case(np.eye(3), rotation_y(0.5), label="0.5 rad about y"),
                     Case(rotation_y(np.array([0.3, -2.0])), rotation_y(np.array([0.1, 2.0])),
                          label="across 180 deg: the angle is 4 - 2 pi, not 4"),
                     Case(np.eye(3), matrix_from_axis_angle([1.0, 1.0, 0.0], np.pi), label="a half turn: pi"),
                     _equal_pairs()]),
    random_cases=_geo_random,
    name="geodesic_angles",
    arg_names=["Ra", "Rb"],
    compare=lambda e, g: compare_allclose(e, g, atol=1e-7),
    hint=("the angle of the relative rotation Ra^T Rb, from its trace (the trace is the same in every "
          "basis, so compute it for a rotation about z); every pair along the leading dimensions"),
    hints=_geo_hints,
    forbid=_FORBID,
    doc="""Check ``geodesic_angles(Ra, Rb)`` -> the rotation angle between ``Ra`` and ``Rb``, shape (...), radians.

    Parameters
    ----------
    student : callable
        Your ``geodesic_angles(Ra, Rb)``: ``Ra``, ``Rb`` ndarrays of rotation matrices of
        one shape (..., 3, 3). It must return the angle of each relative rotation
        ``Ra^T Rb`` in [0, pi], radians, shape (...), to 1e-7, from the trace
        (:func:`kinlab.rotations.angle_between`, :func:`kinlab.metrics.joint_angles` and the
        other functions that read an angle off a rotation are refused).
    """,
)


# -- 2. a velocity-aware distance --------------------------------------------------------------

def _velocity_reference(A, B, fps):
    theta = point_cloud_alignment(A.reshape(-1, 3), B.reshape(-1, 3))[0]
    va = np.diff(A, axis=0) * fps
    vb = np.diff(B, axis=0) * fps @ rotation_y(theta).T
    return float(((va - vb) ** 2).sum())


def _velocity_hints(case, expected, got):
    A, B, fps = case.args
    g = _as(got)
    if g is None or g.shape != ():
        return "return one number: the sum over frames and joints"
    g = float(g)
    theta, x0, z0 = point_cloud_alignment(A.reshape(-1, 3), B.reshape(-1, 3))
    va, vb = np.diff(A, axis=0) * fps, np.diff(B, axis=0) * fps

    def d(vb_moved, a=va):
        return float(((a - vb_moved) ** 2).sum())

    def near(x):
        return np.isclose(g, x, rtol=1e-7, atol=1e-9) and not np.isclose(expected, x, rtol=1e-7, atol=1e-9)

    if near(d(vb)):
        return ("B's velocities are compared as captured, but B faces another way: turn them by the angle "
                "that lines B's positions up with A's")
    if near(d(vb @ rotation_y(theta))):
        return "turned the wrong way round: theta turns B onto A, so apply R_y(theta) to B's velocities"
    if near(expected / fps ** 2):
        return "these are displacements per frame; velocities are per second (multiply by fps)"
    if near(d(apply_floor_transform(vb, theta, x0, z0))):
        return ("velocities are directions (w = 0): the floor shift (x0, z0) moves points, not velocities; "
                "only the rotation applies")
    if near(float(point_cloud_distance(va.reshape(-1, 3), vb.reshape(-1, 3)))):
        return ("that aligns the velocities by their own best floor move: the shift it allows subtracts the "
                "mean velocity, so two clips at different speeds could look alike; use the rotation found "
                "from the positions")
    if near(float(point_cloud_distance(A.reshape(-1, 3), B.reshape(-1, 3)))):
        return "that is the distance between the positions; compare the velocities (frame differences)"
    if near(expected / va[..., 0].size):
        return "a sum over frames and joints, not a mean"
    return None


def _window(rng, k, J):
    """A random window of joint positions (k, J, 3) that moves: a drift plus wobble, y up, metres."""
    base = rng.normal(size=(J, 3)) * [0.3, 0.5, 0.3] + [0.0, 1.0, 0.0]
    drift = rng.normal(size=3) * [1.0, 0.05, 1.0]
    t = np.arange(k)[:, None, None] / 120.0
    return base + drift * t + 0.01 * rng.normal(size=(k, J, 3))


def _moved(P, angle, dx, dz):
    return P @ rotation_y(angle).T + np.array([dx, 0.0, dz])


def _velocity_cases():
    rng = np.random.default_rng(5)
    A = _window(rng, 8, 6)
    out = [Case(A, _moved(A, 2.0, 3.0, -1.0), 120.0, label="B is A turned by 2 rad and moved: distance 0"),
           Case(A, _moved(_window(rng, 8, 6), 2.6, -4.0, 2.0), 120.0,
                label="another window, facing the other way (the alignment turns by more than 90 deg)")]
    try:                                             # real capture: a walk against a run (metres)
        walk = forward_kinematics(*cmu_clip("07_05"))
        run = forward_kinematics(*cmu_clip("09_06"))
        for i, j in ((100, 40), (300, 90)):
            out.append(Case(walk.positions[i:i + 10] * CMU_METRES_PER_UNIT, run.positions[j:j + 10] *
                            CMU_METRES_PER_UNIT, 120.0, label=f"CMU walk frames {i}-{i + 9} vs run frames {j}-{j + 9}"))
    except Exception:  # noqa: BLE001 - without the bundled data the random cases still check
        pass
    return out


def _velocity_random(rng):
    out = []
    for _ in range(6):
        k, J = int(rng.integers(2, 12)), int(rng.integers(3, 12))
        A = _window(rng, k, J)
        B = _moved(_window(rng, k, J), rng.uniform(-np.pi, np.pi), *rng.normal(size=2) * 3)
        out.append(Case(A, B, float(rng.choice([30.0, 60.0, 120.0]))))
    return out


check_velocity_distance = make_checker(
    _velocity_reference,
    cases=read_only(_velocity_cases()),
    random_cases=_velocity_random,
    name="velocity_distance",
    arg_names=["A", "B", "fps"],
    compare=lambda e, g: compare_allclose(e, g, atol=1e-9, rtol=1e-7),
    hint=("velocities by differences of frames (per second); B's turned by the rotation of the Kovar-Gleicher "
          "alignment of the positions; then the sum of the squared differences"),
    hints=_velocity_hints,
    forbid=_FORBID,
    doc="""Check ``velocity_distance(A, B, fps)`` -> sum ``|v_a - R_y(theta) v_b|^2`` with theta from the positions.

    Parameters
    ----------
    student : callable
        Your ``velocity_distance(A, B, fps)``: ``A``, ``B`` ndarrays, shape (k, J, 3),
        windows of k frames of J joint positions (y up, metres in the real cases), ``fps``
        the frame rate (float). It must return one float: the sum over the k - 1 frame
        differences and the joints of the squared difference of the velocities (per
        second), ``B``'s turned by the angle ``theta`` of the Kovar-Gleicher alignment of
        the positions (:func:`kinlab.metrics.point_cloud_alignment`).
    """,
)
