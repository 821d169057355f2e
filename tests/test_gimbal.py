"""The gimbal (plotting.gimbal), the cube (plotting.cube) and the gimbal explorer."""

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

from kinlab import plotting as P  # noqa: E402
from kinlab import rotations as R  # noqa: E402
from kinlab.interpolation import lerp_matrices  # noqa: E402
from kinlab.transforms import rotation_x, rotation_y  # noqa: E402

SEQS = R.EULER_SEQUENCES


def _ax3d(size=(4, 4)):
    fig = P.widget_figure(size=size)
    return fig, fig.add_subplot(projection="3d")


def test_gimbal_factors():
    assert P.gimbal_factors("xyz") == [(2, 2), (1, 1), (0, 0)]
    assert P.gimbal_factors("XYZ") == [(0, 0), (1, 1), (2, 2)]
    assert P.gimbal_factors("zxz") == [(2, 2), (0, 1), (2, 0)]


@pytest.mark.parametrize("seq", SEQS)
def test_ring_poses_compose_to_the_euler_matrix(seq):
    rng = np.random.default_rng(5)
    ang = rng.uniform(-np.pi, np.pi, (4, 3))
    poses = P.gimbal_ring_poses(ang, seq)
    assert poses.shape == (4, 3, 3, 3)
    np.testing.assert_allclose(poses[:, 2], R.matrix_from_euler(ang, seq), atol=1e-13)
    fac = P.gimbal_factors(seq)
    (p, i1), (q, i2), _ = fac
    np.testing.assert_allclose(poses[:, 0], R.elementary_rotation(p, ang[:, i1]), atol=1e-13)
    np.testing.assert_allclose(poses[:, 1], poses[:, 0] @ R.elementary_rotation(q, ang[:, i2]), atol=1e-13)


@pytest.mark.parametrize("seq", SEQS)
def test_geometry_axes_align_exactly_at_the_lock(seq):
    _, _, proper = R.parse_euler_sequence(seq)
    locks = (0.0, np.pi) if proper else (-np.pi / 2, np.pi / 2)
    for m in locks:
        g = P.gimbal_geometry([0.4, m, -0.7], seq)
        outer, inner = g["axes"][0], g["axes"][2]
        assert abs(abs(outer @ inner) - 1) < 1e-12
        assert P.gimbal_lock_distance(m, seq) < 1e-7
    g = P.gimbal_geometry([0.4, 0.6 if not proper else 1.2, -0.7], seq)
    cosang = abs(g["axes"][0] @ g["axes"][2])
    d = P.gimbal_lock_distance(0.6 if not proper else 1.2, seq)
    # the lock distance is the angle between the inner and the outer pivot axis
    assert np.isclose(np.arccos(np.clip(cosang, 0, 1)), d)
    assert d > 0.3


def test_geometry_rings_are_circles_containing_their_axles():
    g = P.gimbal_geometry([0.3, -0.5, 1.1], "xyz", radii=(1.0, 0.8, 0.6), n=50)
    assert g["rings"].shape == (3, 50, 3)
    for k, rad in enumerate((1.0, 0.8, 0.6)):
        np.testing.assert_allclose(np.linalg.norm(g["rings"][k], axis=-1), rad)
        # each ring passes through its own pivot axis (the pins)
        pin = rad * g["axes"][k]
        assert np.min(np.linalg.norm(g["rings"][k] - pin, axis=-1)) < 1e-12
    # the middle ring is pinned on the outer ring (its axle ends on the outer ring)
    np.testing.assert_allclose(np.linalg.norm(g["axles"][1][1]), 1.0)
    with pytest.raises(ValueError):
        P.gimbal_geometry([0, 0], "xyz")
    with pytest.raises(ValueError):
        P.gimbal_ring_poses([0, 0], "xyz")


def test_lock_distance_values():
    np.testing.assert_allclose(P.gimbal_lock_distance(np.deg2rad([0, 45, 80, 90, -90]), "xyz"),
                               np.deg2rad([90, 45, 10, 0, 0]), atol=1e-7)
    np.testing.assert_allclose(P.gimbal_lock_distance(np.deg2rad([0, 30, 90, 180]), "ZXZ"),
                               np.deg2rad([0, 30, 90, 0]), atol=1e-7)


def test_gimbal_artist_update_moves_artists_in_place():
    fig, ax = _ax3d()
    art = P.draw_gimbal(ax, [0.0, 0.0, 0.0], "XYZ")
    fig.canvas.draw()
    n_lines, n_colls = len(ax.lines), len(ax.collections)
    before = [np.array(r.get_data_3d()).copy() for r in art.rings]
    paths_before = [p.vertices.copy() for p in art.mesh.coll.get_paths()]
    ring_ids = [id(r) for r in art.rings]
    art.update(np.deg2rad([30.0, 40.0, 50.0]))
    fig.canvas.draw()
    assert [id(r) for r in art.rings] == ring_ids
    assert len(ax.lines) == n_lines and len(ax.collections) == n_colls
    after = [np.array(r.get_data_3d()) for r in art.rings]
    for b, a in zip(before, after):
        assert np.abs(a - b).max() > 0.1
    assert not art.locked
    assert art.rings[0].get_color() == P.RING_COLORS[0]
    paths_after = [p.vertices for p in art.mesh.coll.get_paths()]
    assert max(np.abs(a - b).max() for a, b in zip(paths_after, paths_before)) > 1e-3


def test_gimbal_artist_highlights_the_lock():
    fig, ax = _ax3d()
    art = P.draw_gimbal(ax, [0.0, 0.0, 0.0], "xyz", warn=np.deg2rad(10))
    art.update(np.deg2rad([20.0, 85.0, 10.0]))
    assert art.locked and np.isclose(np.rad2deg(art.lock_distance), 5.0)
    assert art.rings[0].get_color() == P.LOCK_COLOR and art.rings[2].get_color() == P.LOCK_COLOR
    assert art.rings[1].get_color() == P.RING_COLORS[1]
    assert "GIMBAL LOCK" in art.status.get_text()
    art.update(np.deg2rad([20.0, 60.0, 10.0]))
    assert not art.locked and art.rings[0].get_color() == P.RING_COLORS[0]
    art.update(np.deg2rad([20.0, 0.0, 10.0]), seq="ZXZ")   # proper Euler locks at 0
    assert art.locked and art.seq == "ZXZ"
    assert art.labels[0].get_text() == "α (z)"
    with pytest.raises(ValueError):
        art.update([0, 0, 0], seq="xxz")


def test_cube_mesh_and_linear_map():
    faces, colors = P.cube_mesh(2.0)
    assert len(faces) == 6 and len(colors) == 6
    V = np.concatenate(faces)
    np.testing.assert_allclose(np.abs(V), 1.0)
    assert P.cube_edges(2.0).shape == (12, 2, 3)
    np.testing.assert_allclose(np.linalg.norm(P.cube_edges(2.0)[:, 1] - P.cube_edges(2.0)[:, 0], axis=-1), 2.0)
    fig, ax = _ax3d()
    M = lerp_matrices(rotation_x(np.pi / 2), rotation_y(np.pi / 2), 0.5)
    art = P.draw_linear_map(ax, np.eye(3))
    fig.canvas.draw()
    art.update(M)
    # the cube's vertices are the unit cube's mapped by M
    posed = art.cube._posed(M, (0, 0, 0))
    np.testing.assert_allclose(np.concatenate(posed), np.concatenate(faces) @ M.T / 2.0)
    tip = np.array(art.columns.lines[0].get_data_3d())[:, 1]
    np.testing.assert_allclose(tip, M[:, 0])
    fig.canvas.draw()
    with pytest.raises(ValueError):
        art.update(np.eye(2))


def test_gimbal_explorer_blits_a_full_redraw_and_redraws_the_title_for_a_new_convention():
    from kinlab.widgets import GimbalExplorer

    e = GimbalExplorer()
    for values in ({"alpha": 30.0, "beta": 20.0, "gamma": -40.0}, {"beta": 90.0},       # lock highlighted
                   {"seq": "ZXZ", "beta": 0.0}, {"seq": "YXZ", "alpha": -120.0, "beta": 45.0, "gamma": 170.0}):
        e.set(**values)
        e.draw()
        blit = np.asarray(e.figure.canvas.buffer_rgba())[..., :3].copy()
        e.figure.canvas.draw()
        full = np.asarray(e.figure.canvas.buffer_rgba())[..., :3]
        # a background kept from another convention shows the old title: about 1 % of the pixels
        assert np.mean(np.any(blit != full, axis=-1)) < 0.002, values


def test_gimbal_explorer_set_drives_update():
    from kinlab.widgets import GimbalExplorer, convention_label

    e = GimbalExplorer(seq="xyz", angles=(10, 20, 30))
    np.testing.assert_allclose(e.matrix, R.matrix_from_euler([10, 20, 30], "xyz", degrees=True))
    ring0 = np.array(e.artist.rings[0].get_data_3d()).copy()
    e.set(gamma=80.0)
    assert np.abs(np.array(e.artist.rings[0].get_data_3d()) - ring0).max() > 0.1
    assert np.isfinite(e.last_update_ms)
    assert "three independent axes" in e.readout_text
    e.set(beta=90.0)
    assert e.artist.locked and "gimbal lock" in e.readout_text
    e.set(beta=85.0)
    assert "near gimbal lock" in e.readout_text
    e.set(seq="ZYZ", beta=45.0)
    assert not e.artist.locked
    assert e.controls["alpha"].description == "α about moving z"
    np.testing.assert_allclose(e.matrix, R.matrix_from_euler([10, 45, 80], "ZYZ", degrees=True))
    assert "ZYZ" in e.ax.get_title()
    # the widget: an Image that changes when a slider moves, like a user dragging
    box = e.widget()
    img = e._image
    png0 = img.value
    e.controls["alpha"].value = -60.0
    assert img.value != png0 and e._readout.value == e.readout_text
    assert box is e.widget()
    assert convention_label("xyz") == "xyz: fixed x-y-z = moving Z-Y′-X″"
    assert convention_label("XYZ") == "XYZ: moving X-Y′-Z″ = fixed zyx"
    with pytest.raises(ValueError):
        GimbalExplorer(seq="xy")
