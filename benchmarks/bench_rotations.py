"""Rotation core on 10^6 elements: kinlab against SciPy and numpy-quaternion, same run."""

from __future__ import annotations

import numpy as np
import quaternion as npq  # numpy-quaternion
from scipy.spatial.transform import Rotation

from _harness import Bench
from kinlab import interpolation as I
from kinlab import quaternions as Q
from kinlab import rotations as R

N = 10**6


def cases():
    rng = np.random.default_rng(0)
    p = R.random_quaternion(N, rng)
    q = R.random_quaternion(N, rng)
    t = rng.random(N)
    ang = rng.uniform(-np.pi, np.pi, (N, 3))
    rp, rq = Rotation.from_quat(Q.to_scipy(p)), Rotation.from_quat(Q.to_scipy(q))
    np_p, np_q = npq.as_quat_array(p), npq.as_quat_array(q)

    def scipy_slerp():
        # SciPy has no vectorised pairwise slerp: p * exp(t log(p^-1 q)), its own idiom
        return rp * Rotation.from_rotvec((rp.inv() * rq).as_rotvec() * t[:, None])

    return [
        Bench("quaternion product", lambda: Q.multiply(p, q), ("within", 4.0),
              baseline=lambda: np_p * np_q, baseline_name="numpy-quaternion", per=N, unit="ns"),
        Bench("quaternion product", lambda: Q.multiply(p, q), ("speedup", 1.0),
              baseline=lambda: rp * rq, baseline_name="SciPy Rotation *", per=N, unit="ns"),
        Bench("pairwise slerp", lambda: I.slerp(p, q, t), ("speedup", 1.0),
              baseline=scipy_slerp, baseline_name="SciPy (rotvec form)", per=N, unit="ns"),
        Bench("matrix_from_euler 'xyz'", lambda: R.matrix_from_euler(ang, "xyz"), ("speedup", 1.0),
              baseline=lambda: Rotation.from_euler("xyz", ang).as_matrix(),
              baseline_name="SciPy from_euler().as_matrix()", per=N, unit="ns"),
        Bench("matrix_from_euler 'ZXZ'", lambda: R.matrix_from_euler(ang, "ZXZ"), ("speedup", 1.0),
              baseline=lambda: Rotation.from_euler("ZXZ", ang).as_matrix(),
              baseline_name="SciPy from_euler().as_matrix()", per=N, unit="ns"),
        Bench("matrix_from_quaternion", lambda: R.matrix_from_quaternion(p), ("speedup", 2.0),
              baseline=lambda: Rotation.from_quat(Q.to_scipy(p)).as_matrix(),
              baseline_name="SciPy from_quat().as_matrix()", per=N, unit="ns"),
    ]
