import numpy as np
import pytest

from kinlab import metrics as M
from kinlab.transforms import rotation_y

RNG = np.random.default_rng(14)


def brute_force(P, Q, w):
    """Minimise over theta on a fine grid (x0, z0 solved exactly for each theta)."""
    th = np.linspace(-np.pi, np.pi, 20001)
    best = np.inf
    for chunk in np.array_split(th, 20):
        Qr = np.einsum("tij,nj->tni", rotation_y(chunk), Q)
        W = w.sum()
        t = ((P - Qr) * w[None, :, None]).sum(1) / W
        t[:, 1] = 0.0
        D = P[None] - Qr - t[:, None, :]
        cost = (w[None, :] * (D ** 2).sum(-1)).sum(-1)
        best = min(best, cost.min())
    return best


@pytest.mark.parametrize("trial", range(40))
def test_closed_form_beats_brute_force(trial):
    N = RNG.integers(3, 40)
    P = RNG.normal(size=(N, 3)) * [3, 1, 3]
    th, x0, z0 = RNG.uniform(-np.pi, np.pi), *RNG.normal(size=2) * 5
    Q = np.einsum("ij,nj->ni", rotation_y(-th), P - [x0, 0, z0]) + 0.3 * RNG.normal(size=(N, 3))
    w = RNG.uniform(0.1, 2.0, N)
    ours = M.point_cloud_distance(P, Q, w)
    assert ours <= brute_force(P, Q, w) + 1e-9
    # gradient zero at the solution
    theta, a, b = M.point_cloud_alignment(P, Q, w)

    def cost(t, a, b):
        D = P - M.apply_floor_transform(Q, t, a, b)
        return (w * (D ** 2).sum(-1)).sum()
    h = 1e-6
    for dt, da, db in [(h, 0, 0), (0, h, 0), (0, 0, h)]:
        g = (cost(theta + dt, a + da, b + db) - cost(theta - dt, a - da, b - db)) / (2 * h)
        assert abs(g) < 1e-5 * (1 + ours)


def test_recovers_an_exact_floor_motion():
    P = RNG.normal(size=(31, 3))
    Q = np.einsum("ij,nj->ni", rotation_y(-1.2), P - [2.0, 0, -3.0])
    theta, x0, z0 = M.point_cloud_alignment(P, Q)
    assert np.allclose([theta, x0, z0], [1.2, 2.0, -3.0])
    assert M.point_cloud_distance(P, Q) < 1e-20


def test_atan2_not_arctan():
    # a case with a negative denominator: arctan(num/den) would give the maximum
    P = RNG.normal(size=(10, 3))
    Q = np.einsum("ij,nj->ni", rotation_y(np.pi - 0.2), P)
    theta, *_ = M.point_cloud_alignment(P, Q)
    assert np.isclose(abs(theta), np.pi - 0.2) or np.isclose(theta, -(np.pi - 0.2))
    assert M.point_cloud_distance(P, Q) < 1e-20


def test_vertical_offsets_are_not_aligned_away():
    P = RNG.normal(size=(8, 3))
    assert np.isclose(M.point_cloud_distance(P, P + [0, 1.0, 0]), 8.0)


def test_batches_and_weights_validation():
    P = RNG.normal(size=(5, 4, 12, 3))
    Q = RNG.normal(size=(12, 3))
    d = M.point_cloud_distance(P, Q, np.ones(12))
    assert d.shape == (5, 4)
    assert np.isclose(d[2, 3], M.point_cloud_distance(P[2, 3], Q))
    with pytest.raises(ValueError, match="one per point"):
        M.point_cloud_alignment(P, Q, np.ones(11))
    with pytest.raises(ValueError, match="non-negative"):
        M.point_cloud_alignment(P[0, 0], Q, -np.ones(12))
