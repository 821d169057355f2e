"""The mocap and IK drawing helpers: geometry of what they draw, and in-place updates."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from kinlab import plotting as kp  # noqa: E402
from kinlab.ik import planar_chain_points, two_link  # noqa: E402
from kinlab.mocap import CMU_METRES_PER_UNIT, forward_kinematics, rest_pose, sample_motion, sample_skeleton  # noqa: E402


@pytest.fixture(scope="module")
def fk():
    skel = sample_skeleton()
    return forward_kinematics(skel, sample_motion("walk").select(slice(0, 120)))


@pytest.fixture
def ax3d():
    fig = plt.figure()
    yield fig.add_subplot(projection="3d")
    plt.close(fig)


def test_to_plot_is_a_rotation_with_y_up():
    M = kp.to_plot(np.eye(3))  # rows: where x, y, z go
    assert np.isclose(np.linalg.det(M), 1.0)  # a rotation: no mirror image
    assert np.array_equal(kp.to_plot([0.0, 1.0, 0.0]), [0.0, 0.0, 1.0])  # world y -> matplotlib's vertical


def test_skeleton_artist_draws_and_moves_every_bone(fk, ax3d):
    art = kp.draw_skeleton(ax3d, fk, 0, scale=2.0)
    segs = art.segments
    assert segs.shape == (30, 2, 3)
    j = fk.index("ltibia")
    k = list(np.flatnonzero(np.asarray(fk.parents) >= 0)).index(j)
    assert np.allclose(segs[k], kp.to_plot(2.0 * np.stack([fk["lfemur"][0], fk["ltibia"][0]])))
    art.update(fk.frame(50))
    segs = art.segments
    assert np.allclose(segs[k][1], kp.to_plot(fk["ltibia"][50]))
    x, y, z = art.head.get_data_3d()
    assert np.allclose([x[0], y[0], z[0]], kp.to_plot(fk["head"][50]))
    colours = art.bones.get_colors()
    names = [fk.names[i] for i in np.flatnonzero(np.asarray(fk.parents) >= 0)]
    left = matplotlib.colors.to_rgba(kp.SIDE_COLORS["left"])
    assert np.allclose(colours[names.index("lhumerus")], left)
    assert not np.allclose(colours[names.index("rhumerus")], left)


def test_skeleton_from_an_array_needs_the_tree(fk, ax3d):
    with pytest.raises(ValueError, match="skeleton="):
        kp.draw_skeleton(ax3d, fk.frame(0))
    art = kp.draw_skeleton(ax3d, fk.frame(0), skeleton=fk.skeleton)
    assert len(art.segments) == 30


def test_axes_are_equal_and_show_the_floor(fk, ax3d):
    P = fk.positions * CMU_METRES_PER_UNIT
    floor = kp.setup_skeleton_axes(ax3d, P, units="m", title="walk")
    lims = np.array([ax3d.get_xlim(), ax3d.get_ylim(), ax3d.get_zlim()])
    assert np.allclose(np.diff(lims, axis=1), np.diff(lims, axis=1)[0])  # a cube
    assert lims[2, 0] <= 0.0 < lims[2, 1]                                 # the floor is in view
    Q = kp.to_plot(P.reshape(-1, 3))
    assert np.all(Q.min(0) >= lims[:, 0]) and np.all(Q.max(0) <= lims[:, 1])
    assert ax3d.get_zlabel() == "y, up [m]" and ax3d.get_title() == "walk"
    segs = floor.segments
    assert np.allclose(segs[..., 2], 0.0)  # on the floor


def test_floor_lines_stay_put_in_the_world(ax3d):
    floor = kp.draw_floor_grid(ax3d, (0.3, 0.1), half=1.0, spacing=0.5)
    a = floor.segments
    floor.update((0.45, 0.1))
    b = floor.segments
    def lines_x(s):  # world x of the grid lines that run along z
        along_z = np.isclose(s[:, 0, 1], s[:, 1, 1])
        return sorted(set(np.round(s[along_z, 0, 1], 9)))

    assert lines_x(a) == [-0.5, 0.0, 0.5, 1.0] and lines_x(b) == [-0.5, 0.0, 0.5, 1.0]
    floor.update((0.65, 0.1))
    assert lines_x(floor.segments) == [0.0, 0.5, 1.0, 1.5]


def test_filmstrip_and_trajectory(fk, ax3d):
    arts = kp.draw_filmstrip(ax3d, fk, [0, 40, 80])
    assert len(arts) == 3 and arts[0].bones.get_alpha() < arts[-1].bones.get_alpha()
    path = kp.draw_trajectory(ax3d, fk["ltoes"])
    x, y, z = path.line.get_data_3d()
    assert np.allclose(np.stack([x, y, z], -1), kp.to_plot(fk["ltoes"]))


def test_animation(fk):
    anim = kp.animate_skeleton(fk, frames=[0, 10, 20], trails=["ltoes"], follow=20.0)
    html = anim.to_jshtml()
    assert "<img" in html and html.count("frames[") >= 3


def test_joint_heights_and_top_view(fk):
    fig, (a, b) = plt.subplots(1, 2)
    lines = kp.plot_joint_heights(a, fk, ["ltoes", "rtoes"], scale=CMU_METRES_PER_UNIT, units="m")
    assert np.allclose(lines[0].get_ydata(), fk["ltoes"][:, 1] * CMU_METRES_PER_UNIT)
    assert a.get_ylabel() == "height y [m]"
    kp.plot_top_view(b, fk, ["root", "ltoes"])
    assert b.yaxis_inverted()  # seen from above, z runs down the page (no mirror image)
    plt.close(fig)


def test_planar_chain_artists():
    fig, ax = plt.subplots()
    kp.setup_plane(ax, 4.0, title="arm")
    assert ax.get_xlim() == (-4.0, 4.0) and ax.get_aspect() == 1.0
    sol = two_link([1.0, 2.0], 2.0, 1.5)
    P = planar_chain_points([2.0, 1.5], sol.elbow_down)
    chain = kp.draw_chain(ax, P)
    assert np.allclose(np.stack(chain.links.get_data(), -1), P)
    Q = planar_chain_points([2.0, 1.5], sol.elbow_up)
    chain.update(Q)
    assert np.allclose(np.stack(chain.links.get_data(), -1), Q)
    ring = kp.draw_reach(ax, 2.0, 1.5)
    assert ring.r == 3.5 and np.isclose(ring.width, 3.0)
    tgt = kp.draw_target(ax, [5.0, 0.0], reached=[3.5, 0.0])
    assert np.allclose(np.stack(tgt.miss.get_data(), -1), [[5.0, 0.0], [3.5, 0.0]])
    tgt.update([1.0, 1.0], [1.0, 1.0])
    assert len(tgt.miss.get_xdata()) == 0
    lines = kp.plot_ik_convergence(ax, np.array([[1.0, 2.0], [0.1, 0.5], [1e-9, 0.2]]), labels=["a", "b"])
    assert len(lines) == 2
    plt.close(fig)


def test_rest_pose_figure(ax3d):
    skel = sample_skeleton()
    P = rest_pose(skel).positions[0]
    art = kp.draw_skeleton(ax3d, P, skeleton=skel)
    assert art.segments.shape == (30, 2, 3)


def test_animation_html_uses_jpeg_frames(fk):
    anim = kp.animate_skeleton(fk, frames=[0, 10])
    html = kp.animation_html(anim, frame_format="jpeg")
    assert "data:image/jpeg;base64" in html and "data:image/png" not in html
