"""kinlab.plotting.keyframes: every helper draws, reports what it drew, and moves in place."""

import io

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from PIL import Image  # noqa: E402

from kinlab import interpolation as I  # noqa: E402
from kinlab import keyframing as KF  # noqa: E402
from kinlab import plotting as kp  # noqa: E402
from kinlab import quaternions as Q  # noqa: E402
from kinlab import rotations as R  # noqa: E402


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def _ax3d():
    return plt.figure().add_subplot(projection="3d")


def test_circle_picture_spacing_and_update():
    fig, ax = plt.subplots()
    art = kp.draw_circle_interpolation(ax, 0.0, np.pi / 2, n=4, title="circle")
    np.testing.assert_allclose(art.slerp_angles, np.linspace(0, np.pi / 2, 5))
    # nlerp angles: atan2(t, 1 - t) for keys at 0 and 90 degrees
    t = np.linspace(0, 1, 5)
    np.testing.assert_allclose(art.nlerp_angles, np.arctan2(t, 1 - t))
    x, y = art.nlerp_pts.get_data()
    np.testing.assert_allclose(np.hypot(x, y), 1.0)
    x, y = art.lerp_pts.get_data()
    np.testing.assert_allclose(x + y, 1.0)          # on the chord from (1, 0) to (0, 1)
    art.update(0.0, np.pi)
    np.testing.assert_allclose(art.slerp_angles[-1], np.pi)
    assert ax.get_title() == "circle" and ax.get_xlabel()


def test_sphere_picture_points_on_sphere_and_view():
    ax = _ax3d()
    p1, p2 = np.array([0.9, -0.35, 0.25]), np.array([-0.2, 0.85, 0.5])
    art = kp.draw_sphere_interpolation(ax, p1, p2, n=5, title="sphere")
    for line in (art.nlerp_pts, art.slerp_pts, art.arc):
        P = np.array(line.get_data_3d())
        np.testing.assert_allclose(np.linalg.norm(P, axis=0), 1.0, atol=1e-12)
    chord = np.array(art.lerp_pts.get_data_3d())
    assert np.all(np.linalg.norm(chord, axis=0) <= 1 + 1e-12)
    elev, azim = kp.view_facing(p1, p2)
    n = np.cross(p1, p2)
    n /= np.linalg.norm(n)
    d = np.array([np.cos(np.radians(elev)) * np.cos(np.radians(azim)),
                  np.cos(np.radians(elev)) * np.sin(np.radians(azim)), np.sin(np.radians(elev))])
    np.testing.assert_allclose(d, n, atol=1e-12)     # tilt 0: looking along the normal
    assert ax.get_title() == "sphere"


def test_sphere_picture_with_equal_nearly_equal_and_opposite_keys():
    ax = _ax3d()
    p1 = np.array([0.6, 0.0, 0.8])
    art = kp.draw_sphere_interpolation(ax, p1, p1, n=4)           # equal keys: one point, no NaN
    for line in (art.arc, art.slerp_pts, art.nlerp_pts):
        np.testing.assert_allclose(np.array(line.get_data_3d()).T, np.tile(p1, (len(line.get_data_3d()[0]), 1)),
                                   atol=1e-15)
    p2 = np.array([0.6 * np.cos(1e-7), np.sin(1e-7), 0.8 * np.cos(1e-7)])
    art.update(p1, p2)                                            # nearly equal: evenly spaced, on the sphere
    sl = np.array(art.slerp_pts.get_data_3d()).T
    np.testing.assert_allclose(np.linalg.norm(sl, axis=1), 1.0, atol=1e-15)
    np.testing.assert_allclose(np.diff(np.linalg.norm(sl - p1, axis=1)), 1e-7 / 4, rtol=1e-6)
    with pytest.raises(ValueError, match="opposite keys"):
        art.update(p1, -p1)


def test_lerp_marker_points_shrink_by_norm_squared():
    q1 = Q.identity()
    q2 = R.quaternion_from_axis_angle([0, 0, 1.0], np.pi / 2)
    pts, n = kp.lerp_marker_points(q1, q2, np.array([0.0, 0.5, 1.0]), (1.0, 0, 0))
    np.testing.assert_allclose(np.linalg.norm(pts, axis=-1), n**2)
    np.testing.assert_allclose(n[1], np.cos(np.pi / 8))
    np.testing.assert_allclose(pts[[0, 2]], [[1, 0, 0], [0, 1, 0]], atol=1e-12)
    # the shortest-path flip happens before the chord is taken
    _, n_flip = kp.lerp_marker_points(q1, -q2, 0.5, (1.0, 0, 0), shortest=True)
    _, n_long = kp.lerp_marker_points(q1, -q2, 0.5, (1.0, 0, 0), shortest=False)
    assert n_flip == pytest.approx(np.cos(np.pi / 8)) and n_long == pytest.approx(np.sin(np.pi / 8))


def test_interpolation_paths_flip_and_long_way():
    ax = _ax3d()
    q1 = Q.identity()
    q2 = R.quaternion_from_axis_angle([0, 0, 1.0], np.radians(300))   # stored with s < 0
    art = kp.draw_interpolation_paths(ax, q1, q2, t=0.5, shortest=True, title="paths")
    assert art.dot < 0 and art.flipped
    assert np.degrees(art.travel) == pytest.approx(60.0)
    # slerp's marker at t = 1/2 is 30 degrees round from +x (the short way, clockwise about z)
    np.testing.assert_allclose(art.points["slerp"], [np.cos(np.radians(-30)), np.sin(np.radians(-30)), 0],
                               atol=1e-12)
    art.update(q1, q2, t=0.5, shortest=False)
    assert not art.flipped and np.degrees(art.travel) == pytest.approx(300.0)
    np.testing.assert_allclose(art.points["slerp"], [np.cos(np.radians(150)), np.sin(np.radians(150)), 0],
                               atol=1e-12)
    # every sample of nlerp and slerp is on the sphere, lerp inside it
    for m, r in (("slerp", 1.0), ("nlerp", 1.0)):
        P = np.array(art.lines[m].get_data_3d())
        np.testing.assert_allclose(np.linalg.norm(P, axis=0), r, atol=1e-12)
    assert np.all(np.linalg.norm(np.array(art.lines["lerp"].get_data_3d()), axis=0) <= 1 + 1e-12)
    # exactly opposite keys without the flip: nlerp is undefined at t = 1/2, drawn as NaN, no error
    art.update(q1, -q1, t=0.5, shortest=False)
    assert np.isnan(art.points["nlerp"]).all() and np.isfinite(art.points["slerp"]).all()


def test_key_sequence_positions_and_update():
    ax = _ax3d()
    keys = R.matrix_from_euler(np.radians([[0, 0, 0], [0, 0, 90], [0, -90, 0]]), "xyz")
    art = kp.draw_key_sequence(ax, keys, (1.0, 0, 0))
    np.testing.assert_allclose(art.positions, [[1, 0, 0], [0, 1, 0], [0, 0, 1]], atol=1e-12)
    assert [t.get_text() for t in art.texts] == ["0", "1", "2"]
    art.update(keys[::-1])
    np.testing.assert_allclose(art.positions[0], [0, 0, 1], atol=1e-12)


def test_pose_grid_shape_and_titles():
    Rs = R.matrix_from_quaternion(I.slerp(Q.identity(), R.quaternion_from_axis_angle([0, 0, 1.0], 1.0),
                                          np.linspace(0, 1, 3)))
    fig, axes, arts = kp.pose_grid({"a": Rs, "b": Rs}, kp.airplane_mesh(), column_titles=["0", "1/2", "1"],
                                   frame_marker=(1.0, 0, 0), row_colors={"a": "red"})
    assert axes.shape == (2, 3) and arts.shape == (2, 3)
    assert [ax.get_title() for ax in axes[0]] == ["0", "1/2", "1"]
    assert isinstance(arts[1, 2], kp.MeshArtist)


def test_pose_animation_renders_an_animated_png():
    t = np.linspace(0, 1, 4)
    Rs = R.matrix_from_quaternion(I.slerp(Q.identity(), R.quaternion_from_axis_angle([0, 1.0, 0], 2.0), t))
    anim = kp.pose_animation({"slerp": Rs, "other": Rs[::-1]}, kp.f_mesh(), t=t,
                             key_R=Rs[[0, -1]], titles={"slerp": "S"}, colors={"other": "k"})
    assert repr(anim) == "PoseAnimation(2 panels: slerp, other; 4 frames)"
    f0, f3 = np.asarray(anim.frame(0)), np.asarray(anim.frame(3))
    assert f0.shape == f3.shape and np.any(f0 != f3)                 # the object moved
    np.testing.assert_array_equal(np.asarray(anim.frame(0)), f0)     # frames are reproducible
    data = anim.png()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and anim._repr_png_()[:8] == data[:8]
    im = Image.open(io.BytesIO(data))
    assert getattr(im, "n_frames", 1) == 4
    with pytest.raises(ValueError, match="same number of frames"):
        kp.pose_animation({"a": Rs, "b": Rs[:2]}, kp.f_mesh())


def test_profiles_and_angular_speed():
    fig, ax = plt.subplots()
    t = np.linspace(0, 1, 11)
    art = kp.plot_angular_speed(ax, t, {"slerp": np.full(11, np.pi), "nlerp": np.ones(11)}, keys=[0, 1])
    np.testing.assert_allclose(art.lines["slerp"].get_ydata(), 180.0)
    assert ax.get_ylabel() == "angular speed [deg per unit t]" and len(art.key_lines) == 2
    art.update(t, {"slerp": np.zeros(11)})
    np.testing.assert_allclose(art.lines["slerp"].get_ydata(), 0.0)
    fig, ax = plt.subplots()
    art = kp.plot_profiles(ax, t, {"h": t}, ylabel="height", title="T", ylim=(0, 2), colors={"h": "k"},
                           styles={"h": ":"})
    assert ax.get_ylim() == (0, 2) and art.lines["h"].get_linestyle() == ":"


def test_chain_strobe_floor_wall():
    fig, ax = plt.subplots()
    t = np.linspace(0, 1, 21)
    frames = KF.planar_chain_points([1.0, 1.0], np.stack([t, -t], -1))
    arts = kp.draw_chain_strobe(ax, frames, every=5, keys={0: "k0", 20: "k1"}, label="keys", trail_label="trail",
                                label_point=0)
    assert len(arts) == 5  # ghosts at frames 5, 10, 15 and the two keys (0 and 20)
    assert [a.get_text() for a in ax.texts] == ["k0", "k1"]
    chain = kp.draw_chain(ax, frames[3])
    chain.update(frames[7])
    np.testing.assert_allclose(np.array(chain.links.get_data()).T, frames[7])
    floor = kp.draw_floor(ax, 0.0, (-1, 1))
    wall = kp.draw_wall(ax, 0.5, (-1, 1))
    assert floor.get_y() == pytest.approx(-0.15) and wall.get_x() == pytest.approx(0.5)
