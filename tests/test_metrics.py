"""Evaluation functions (notebook 11): every metric of the lecture's list, the vectorised
distance matrix against plain per-pair loops, the windowed Kovar-Gleicher alignment
against brute force, transition candidates, foot contacts."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from _mocap_cases import CLIPS, clip_paths
from kinlab import heading as H
from kinlab import metrics as M
from kinlab import mocap
from kinlab import rotations as R
from kinlab.transforms import rotation_y

RNG = np.random.default_rng(11)


@pytest.fixture(scope="module")
def walk():
    return mocap.sample_motion("walk")


@pytest.fixture(scope="module")
def jog():
    return mocap.sample_motion("jog")


def _moved(motion, dyaw=1.9, xz=(30.0, -12.0)):
    w = H.wash(motion)
    return H.reanimate(w, w.start_yaw + dyaw, xz)


# -- joint angles --------------------------------------------------------------------------

def test_joint_angles_match_scipy():
    A = R.random_matrix((50, 7), RNG)
    B = R.random_matrix((50, 7), RNG)
    B[:5] = A[:5]                                         # zero angles
    B[5] = A[5] @ R.matrix_from_axis_angle([0, 0, 1], np.full(7, np.pi - 1e-9))
    ours = M.joint_angles(A, B)
    ref = (Rotation.from_matrix(A.reshape(-1, 3, 3)).inv() * Rotation.from_matrix(B.reshape(-1, 3, 3))).magnitude()
    assert np.abs(ours - ref.reshape(50, 7)).max() < 1e-7
    assert np.abs(ours[:5]).max() < 1e-7
    w = RNG.uniform(0, 2, 7)
    assert np.allclose(M.joint_angle_distance(A, B, w), (w * ours ** 2).sum(-1))
    assert np.allclose(M.joint_angle_distance(A, B), (ours ** 2).sum(-1))


def test_joint_angles_ignore_heading_and_position(walk):
    Ra = M.joint_rotations(walk)
    Rb = M.joint_rotations(_moved(walk))
    assert Ra.shape == (walk.num_frames, len(M.joint_names(walk.skeleton)), 3, 3)
    assert np.abs(M.joint_angle_distance(Ra, Rb)).max() < 1e-20
    assert "root" not in M.joint_names(walk.skeleton)
    # a bent knee is seen, in radians
    bent = walk.copy()
    bent.channels["ltibia"] += 30.0
    th = M.joint_angles(Ra, M.joint_rotations(bent))
    k = M.joint_names(walk.skeleton).index("ltibia")
    assert np.allclose(th[:, k], np.deg2rad(30)) and np.abs(np.delete(th, k, axis=1)).max() < 1e-7


def _subtree_length(skel, name):
    return skel.bones[name].length + sum(_subtree_length(skel, c) for c in skel.children(name))


def test_joint_weights(walk):
    skel = walk.skeleton
    names = M.joint_names(skel)
    for scheme in M.JOINT_WEIGHT_SCHEMES:
        w = M.joint_weights(skel, scheme)
        assert w.shape == (len(names),) and np.isclose(w.mean(), 1) and np.all(w >= 0)
    sub = M.joint_weights(skel, "subtree")
    raw = np.array([_subtree_length(skel, n) for n in names])
    assert np.allclose(sub, raw / raw.mean())
    ln = M.joint_weights(skel, "length")
    raw = np.array([skel.bones[n].length for n in names])
    assert np.allclose(ln, raw / raw.mean())
    i = {n: k for k, n in enumerate(names)}
    assert sub[i["lfemur"]] > sub[i["ltibia"]] > sub[i["lfoot"]] > sub[i["ltoes"]]
    assert sub[i["lowerback"]] == sub.max()          # it carries the whole upper body
    assert np.allclose(M.joint_weights(skel, "uniform"), 1)
    with pytest.raises(ValueError, match="scheme"):
        M.joint_weights(skel, "mass")
    Ra = M.joint_rotations(walk.select(slice(0, 5)))
    Rb = M.joint_rotations(walk.select(slice(50, 55)))
    assert np.allclose(M.weighted_joint_angle_distance(Ra, Rb, skel, "subtree"),
                       M.joint_angle_distance(Ra, Rb, sub))


# -- root ----------------------------------------------------------------------------------

def test_root_features_and_distance(walk):
    f = M.root_features(walk)
    assert f.shape == (walk.num_frames, 3)
    g = M.root_features(_moved(walk))
    assert np.abs(f - g).max() < 1e-9                  # no heading, no floor position in them
    pos, G = H.root_transform(walk)
    assert np.allclose(f[:, 0], pos[:, 1])
    yaw, rest = H.split_yaw(G)
    zero = np.zeros(len(f))
    assert np.allclose(rotation_y(yaw) @ R.matrix_from_euler(np.column_stack([f[:, 2], zero, f[:, 1]]), "zyx"), G)
    a = np.array([10.0, np.deg2rad(179), 0.1])
    b = np.array([12.0, np.deg2rad(-179), 0.3])
    assert np.isclose(M.root_distance(a, b), 4 + np.deg2rad(2) ** 2 + 0.04)
    assert np.isclose(M.root_distance(a, b, (0, 1, 0)), np.deg2rad(2) ** 2)
    with pytest.raises(ValueError, match="three non-negative"):
        M.root_distance(a, b, (1, 1))


# -- point clouds over windows -------------------------------------------------------------

def _brute_force(P, Q, w, n=4001):
    """min over theta on a grid, x0 and z0 exact for each theta, then refined by SciPy."""
    from scipy.optimize import minimize_scalar

    def cost(th):
        Qr = np.einsum("tij,nj->tni", rotation_y(np.atleast_1d(th)), Q)
        t = ((P - Qr) * w[None, :, None]).sum(1) / w.sum()
        t[:, 1] = 0
        D = P[None] - Qr - t[:, None, :]
        return (w[None] * (D ** 2).sum(-1)).sum(-1)

    th = np.linspace(-np.pi, np.pi, n)
    c = cost(th)
    k = int(np.argmin(c))
    res = minimize_scalar(lambda t: float(cost(t)[0]), bracket=(th[k - 1], th[k], th[(k + 1) % n]))
    return min(float(res.fun), float(c.min()))


def test_window_point_clouds(walk):
    fk = mocap.forward_kinematics(walk.skeleton, walk)
    C = M.window_point_clouds(fk, 4)
    J = len(fk.names)
    assert C.shape == (walk.num_frames - 3, 4 * J, 3)
    assert np.array_equal(C[10, :J], fk.positions[10]) and np.array_equal(C[10, 3 * J:], fk.positions[13])
    sub = M.window_point_clouds(fk, 2, joints=["root", "ltoes"])
    assert np.array_equal(sub[5], np.stack([fk["root"][5], fk["ltoes"][5], fk["root"][6], fk["ltoes"][6]]))
    with pytest.raises(ValueError, match="longer than the clip"):
        M.window_point_clouds(fk.positions[:3], 4)
    with pytest.raises(ValueError, match="positive whole number"):
        M.window_point_clouds(fk.positions, 0)


@pytest.mark.parametrize("window", [1, 3, 8])
def test_point_cloud_matrix_equals_per_pair_loop(walk, jog, window):
    fa = mocap.forward_kinematics(walk.skeleton, walk.select(slice(100, 160)))
    fb = mocap.forward_kinematics(jog.skeleton, jog.select(slice(0, 45)))
    u = RNG.uniform(0.2, 2.0, len(fa.names))
    v = RNG.uniform(0.5, 1.5, window)
    D = M.distance_matrix(fa, fb, "point_cloud", window=window, weights=u, frame_weights=v)
    ca, cb = M.window_point_clouds(fa, window), M.window_point_clouds(fb, window)
    w = np.repeat(v, len(u)) * np.tile(u, window)
    loop = np.array([[M.point_cloud_distance(ca[i], cb[j], w) for j in range(len(cb))] for i in range(len(ca))])
    assert D.shape == loop.shape == (60 - window + 1, 45 - window + 1)
    assert np.abs(D - loop).max() < 1e-10 * loop.max()


def test_windowed_alignment_beats_brute_force(walk, jog):
    fa = mocap.forward_kinematics(walk.skeleton, walk)
    fb = mocap.forward_kinematics(jog.skeleton, _moved(jog, 2.8, (-50, 20)))
    k = 6
    ca, cb = M.window_point_clouds(fa, k), M.window_point_clouds(fb, k)
    D = M.distance_matrix(fa, fb, "point_cloud", window=k)
    w = np.ones(ca.shape[1])
    for _ in range(12):
        i, j = RNG.integers(len(ca)), RNG.integers(len(cb))
        bf = _brute_force(ca[i], cb[j], w)
        assert D[i, j] <= bf + 1e-9 * bf
        assert D[i, j] >= bf - 1e-6 * bf            # and it is the minimum, not just some value


def test_point_cloud_ignores_heading_and_floor_position(walk):
    D = M.distance_matrix(walk, _moved(walk), "point_cloud", window=5)
    scale = np.median(D)
    assert np.abs(np.diag(D)).max() < 1e-9 * scale
    assert np.all(D >= 0)
    # but not height: lift the clip by 2 units and each of the 5 x 31 points is 2 off
    lifted = walk.copy()
    lifted.channels["root"][:, 1] += 2.0
    D2 = M.distance_matrix(walk, lifted, "point_cloud", window=5)
    assert np.allclose(np.diag(D2), 5 * 31 * 4.0)


# -- contacts ------------------------------------------------------------------------------

def _phases(c):
    """(start frame, foot) of every contact phase, in time order."""
    starts = [(int(k), f) for f in range(c.shape[1])
              for k in np.flatnonzero(np.diff(np.r_[0, c[:, f].astype(int)]) == 1)]
    return sorted(starts)


def test_contacts_alternate_in_the_sample_walk(walk, jog):
    c = M.foot_contacts(walk)
    assert c.shape == (walk.num_frames, 2) and c.dtype == bool
    feet = [f for _, f in _phases(c)]
    assert len(feet) >= 8
    assert all(a != b for a, b in zip(feet, feet[1:]))          # left, right, left, right ...
    assert c.any(axis=1).all()                                  # walking: always a foot down
    assert 0.02 < c.all(axis=1).mean() < 0.3                    # with short double support
    cj = M.foot_contacts(jog)
    assert not cj.all(axis=1).any()                             # jogging: never both feet down
    assert (~cj.any(axis=1)).mean() > 0.1                       # and flight phases
    fj = [f for _, f in _phases(cj)]
    assert all(a != b for a, b in zip(fj, fj[1:]))
    # thresholds matter: nothing is below 1 mm, everything slower than 1000 m/s and below 10 m
    assert not M.foot_contacts(walk, height=0.001).any()
    assert M.foot_contacts(walk, height=10.0, speed=1000.0).all()


def test_contacts_on_a_real_walk(request):
    asf, amc = clip_paths(request, next(c for c in CLIPS if c[2] == "07_05.amc"))
    skel = mocap.read_asf(asf)
    c = M.foot_contacts(mocap.read_amc(amc, skel))
    feet = [f for _, f in _phases(c)]
    # the first five contacts of CMU 07_05 alternate (R, L, R, L, R); later steps are missed with the floor at
    # y = 0 because the capture's floor rises along the walk (floor="fit" finds them: test_metrics_contacts.py)
    assert len(feet) >= 5 and all(a != b for a, b in zip(feet[:5], feet[1:5]))
    raw = M.foot_contacts(mocap.read_amc(amc, skel), min_duration=0)
    assert len(_phases(raw)) > len(_phases(c))          # without the clean-up, the noise flickers


def test_contact_distance():
    a = np.array([[True, False], [True, True], [False, False]])
    b = np.array([[True, True], [False, False], [False, False]])
    assert np.array_equal(M.contact_distance(a, b), [1, 2, 0])
    assert np.array_equal(M.contact_distance(a[:, None], b[None]), [[1, 1, 1], [0, 2, 2], [2, 0, 0]])


# -- every metric: vectorised matrix == loop over pairs ----------------------------------------

def _per_frame_loop(metric, a, b, window, **opt):
    if metric in ("joint_angles", "weighted_joint_angles"):
        fa, fb = M.joint_rotations(a), M.joint_rotations(b)
        if metric == "joint_angles":
            f = lambda x, y: M.joint_angle_distance(x, y, opt.get("weights"))          # noqa: E731
        else:
            f = lambda x, y: M.weighted_joint_angle_distance(x, y, a.skeleton, opt.get("scheme", "subtree"))  # noqa
    elif metric == "root":
        fa, fb = M.root_features(a), M.root_features(b)
        f = lambda x, y: M.root_distance(x, y, opt.get("weights"))                      # noqa: E731
    else:
        fa, fb = M.foot_contacts(a), M.foot_contacts(b)
        f = M.contact_distance
    Na, Nb = len(fa) - window + 1, len(fb) - window + 1
    out = np.zeros((Na, Nb))
    for i in range(Na):
        for j in range(Nb):
            out[i, j] = sum(float(f(fa[i + t], fb[j + t])) for t in range(window))
    return out


@pytest.mark.parametrize("metric,opt", [("joint_angles", {}), ("joint_angles", {"weights": "random"}),
                                        ("weighted_joint_angles", {}), ("weighted_joint_angles", {"scheme": "length"}),
                                        ("root", {}), ("root", {"weights": (0.5, 2.0, 3.0)}), ("contacts", {})])
@pytest.mark.parametrize("window", [1, 4])
def test_every_metric_matrix_equals_per_pair_loop(walk, jog, metric, opt, window):
    a, b = walk.select(slice(200, 236)), jog.select(slice(30, 58))
    if opt.get("weights") == "random":
        opt = {"weights": RNG.uniform(0, 2, len(M.joint_names(a.skeleton)))}
    D = M.distance_matrix(a, b, metric, window=window, **opt)
    loop = _per_frame_loop(metric, a, b, window, **opt)
    assert D.shape == loop.shape
    assert np.abs(D - loop).max() < 1e-9 * max(1.0, loop.max())


def test_distance_matrix_defaults_and_errors(walk, capsys):
    a = walk.select(slice(0, 40))
    D = M.distance_matrix(a)                          # point cloud, a against itself
    assert D.shape == (40, 40) and np.abs(np.diag(D)).max() < 1e-9 * D.max()
    assert np.allclose(D, D.T, rtol=1e-10, atol=1e-9 * D.max())
    assert capsys.readouterr().err == ""              # small: no progress bar
    D2 = M.distance_matrix(a, progress=True)
    assert np.array_equal(D, D2)
    err = capsys.readouterr().err
    assert "point_cloud 40x40" in err and "100%" in err
    with pytest.raises(ValueError, match="metric must be one of"):
        M.distance_matrix(a, a, "euclid")
    with pytest.raises(TypeError, match="takes the options"):
        M.distance_matrix(a, a, "root", scheme="length")
    with pytest.raises(ValueError, match="longer than the clip"):
        M.distance_matrix(a, a, "root", window=41)
    with pytest.raises(ValueError, match="frame_weights"):
        M.distance_matrix(a, a, "root", window=3, frame_weights=[1, 1])
    with pytest.raises(TypeError, match="needs Motions"):
        M.distance_matrix(np.zeros((5, 31, 3)), None, "joint_angles")


def test_progress_bar_shows_only_for_long_runs(monkeypatch):
    shown = []
    bar = M.tqdm

    def spy(*args, desc=None, **kwargs):
        shown.append(desc)
        return bar(*args, desc=desc, **kwargs)

    monkeypatch.setattr(M, "tqdm", spy)
    P = RNG.normal(size=(50, 4, 3))
    M.distance_matrix(P, P, "point_cloud")
    assert shown == []
    # 30e6 pairs are estimated at more than a second: the bar appears (the work itself is
    # replaced by a stub here; the estimate is what is tested)
    monkeypatch.setattr(M, "_point_cloud_blocks", lambda *args: None)
    big = np.zeros((6000, 2, 3))
    M.distance_matrix(big, big[:5000], "point_cloud")
    assert shown == ["point_cloud 6000x5000"]
    assert 1000 * 1000 * M._seconds_per_pair("point_cloud", 1, 10) < 1.0


# -- transition candidates --------------------------------------------------------------------

def test_transition_candidates_find_known_minima():
    n, m = 120, 90
    i, j = np.mgrid[0:n, 0:m]
    wells = [(20, 30, 1.0), (70, 10, 0.5), (100, 80, 2.0), (50, 60, 4.5)]   # (i, j, depth value)
    D = np.full((n, m), 5.0)
    for a, b, val in wells:
        D = np.minimum(D, val + 0.02 * ((i - a) ** 2 + (j - b) ** 2))
    c = M.transition_candidates(D, threshold=4.0, radius=5)
    assert list(zip(c.i.tolist(), c.j.tolist())) == [(70, 10), (20, 30), (100, 80)]   # best first; 4.5 too high
    assert np.allclose(c.distance, [0.5, 1.0, 2.0]) and len(c) == 3
    assert len(M.transition_candidates(D, threshold=0.9)) == 1
    # a noisy matrix: every candidate is the smallest value in its neighbourhood
    N = RNG.uniform(size=(60, 70))
    c = M.transition_candidates(N, threshold=0.5, radius=3)
    for a, b, d in zip(c.i, c.j, c.distance):
        assert d == N[max(a - 3, 0):a + 4, max(b - 3, 0):b + 4].min() and d < 0.5
    assert np.all(np.diff(c.distance) >= 0)
    brute = [(a, b) for a in range(60) for b in range(70)
             if N[a, b] < 0.5 and N[a, b] == N[max(a - 3, 0):a + 4, max(b - 3, 0):b + 4].min()]
    assert sorted(zip(c.i.tolist(), c.j.tolist())) == sorted(brute)


def test_transition_candidates_plateaus_band_and_nan():
    D = np.ones((30, 30))
    D[10, 10:13] = 0.2                 # a plateau of three equal minima: one candidate
    D[25, 3] = np.nan
    c = M.transition_candidates(D, 0.5, radius=2)
    assert list(zip(c.i, c.j)) == [(10, 10)]
    S = np.abs(np.subtract.outer(np.arange(40), np.arange(40))).astype(float)   # zero diagonal
    S[5, 30] = S[30, 5] = 0.5
    c = M.transition_candidates(S, 1.0, radius=3)
    assert (c.i[0], c.j[0], c.distance[0]) == (0, 0, 0.0)                # the trivial diagonal, one plateau
    c = M.transition_candidates(S, 1.0, radius=3, band=10)
    assert sorted(zip(c.i.tolist(), c.j.tolist())) == [(5, 30), (30, 5)]
    with pytest.raises(ValueError, match="2-D"):
        M.transition_candidates(np.zeros(5), 1.0)
