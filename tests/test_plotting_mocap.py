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
    sides = np.diff(lims, axis=1)[:, 0]
    box = np.asarray(ax3d.get_box_aspect())
    assert np.allclose(box / box[0], sides / sides[0])                    # one scale on all three axes
    assert not np.allclose(sides, sides[0])                               # tight: not a cube
    assert lims[2, 0] <= 0.0 < lims[2, 1]                                 # the floor is in view
    Q = kp.to_plot(P.reshape(-1, 3))
    assert np.all(Q.min(0) >= lims[:, 0]) and np.all(Q.max(0) <= lims[:, 1])
    assert ax3d.get_zlabel() == "y, up [m]" and ax3d.get_title() == "walk"
    segs = floor.segments
    assert np.allclose(segs[..., 2], 0.0)  # on the floor
    # the same round tick step on every axis, so that the short one gets few labels
    steps = {float(np.diff(a.get_major_locator().tick_values(*lim))[0]) for a, lim in
             zip((ax3d.xaxis, ax3d.yaxis, ax3d.zaxis), lims)}
    assert len(steps) == 1 and steps.pop() in (0.2, 0.5, 1.0)


def test_tight_box_fills_the_view_and_cube_is_still_available(ax3d):
    skel = sample_skeleton()
    P = rest_pose(skel).positions[0] * CMU_METRES_PER_UNIT
    kp.setup_skeleton_axes(ax3d, P, margin=0.05)
    sides = np.diff([ax3d.get_xlim(), ax3d.get_ylim(), ax3d.get_zlim()], axis=1)[:, 0]
    extent = np.ptp(kp.to_plot(P), axis=0)
    # every horizontal side at least min_depth (0.3) of the longest extent, and not much more than needed
    assert np.all(sides[:2] >= 0.3 * extent.max()) and sides[0] < 0.6 * sides[1]
    fig = plt.figure()
    ax = fig.add_subplot(projection="3d")
    kp.setup_skeleton_axes(ax, P, tight=False)
    cube = np.diff([ax.get_xlim(), ax.get_ylim(), ax.get_zlim()], axis=1)[:, 0]
    assert np.allclose(cube, cube[0])
    plt.close(fig)


def test_nice_step():
    assert [kp.nice_step(x) for x in (0.7, 1.0, 0.33, 4.9, 12.0)] == [0.5, 1.0, 0.2, 2.0, 10.0]


def test_mark_points_and_skeleton_legend(fk, ax3d):
    ring = kp.mark_points(ax3d, fk["lfoot"][0], scale=2.0, label="planted")
    x, y, z = ring.get_data_3d()
    assert np.allclose(np.ravel([x, y, z]), kp.to_plot(2.0 * fk["lfoot"][0]))
    assert ring.get_markerfacecolor() == "none"
    leg = kp.skeleton_legend(ax3d, extra=[ring])
    assert [t.get_text() for t in leg.get_texts()] == ["left side", "right side", "spine, head", "planted"]
    fig_leg = kp.skeleton_legend(ax3d, where="figure")
    assert fig_leg in ax3d.figure.legends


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


def test_animation_trail_window_and_frozen_layout(fk):
    anim = kp.animate_skeleton(fk, frames=[0, 30, 60], trails=["ltoes"], follow=20.0, trail_window=0.1, ticks=False)
    engine = anim._fig.get_layout_engine()
    assert engine is None or type(engine).__name__ == "PlaceHolderLayoutEngine"
    anim._func(2)
    line = [ln for ln in anim._fig.axes[0].lines if ln.get_label() == "ltoes"][0]
    x, y, z = line.get_data_3d()
    assert len(x) == 2 * 12 + 1                          # 0.1 s either side of frame 60 at 120 fps
    assert np.allclose(np.stack([x, y, z], -1), kp.to_plot(fk["ltoes"][48:73]))
    png = kp.animation_png(anim)
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and b"acTL" in png[:4096]


def test_joint_heights_and_top_view(fk):
    fig, (a, b) = plt.subplots(1, 2)
    lines = kp.plot_joint_heights(a, fk, ["ltoes", "rtoes", "ltibia", "rtibia"], scale=CMU_METRES_PER_UNIT,
                                  units="m", labels={"ltibia": "left ankle"})
    assert np.allclose(lines[0].get_ydata(), fk["ltoes"][:, 1] * CMU_METRES_PER_UNIT)
    assert a.get_ylabel() == "height y [m]"
    # colour = side, style = joint: all four lines told apart
    looks = {(ln.get_color(), ln.get_linestyle()) for ln in lines}
    assert len(looks) == 4
    assert lines[0].get_color() == lines[2].get_color() and lines[0].get_linestyle() != lines[2].get_linestyle()
    assert lines[0].get_linestyle() == lines[1].get_linestyle()
    assert lines[2].get_label() == "left ankle"
    assert a.get_legend() is not None
    kp.plot_top_view(b, fk, ["root", "ltoes"])
    assert b.yaxis_inverted()  # seen from above, z runs down the page (no mirror image)
    plt.close(fig)
    fig, ax = plt.subplots()
    (ln,) = kp.plot_top_view(ax, fk, ["root"], along="z")
    assert np.allclose(ln.get_xdata(), fk["root"][:, 2]) and np.allclose(ln.get_ydata(), fk["root"][:, 0])
    assert not ax.yaxis_inverted() and ax.get_xlabel() == "z [ASF units]"  # z right, x up: still from above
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


def test_ik_convergence_colours_match_the_chains():
    fig, ax = plt.subplots()
    cols = [kp.COLORS["blue"], kp.COLORS["purple"]]
    lines = kp.plot_ik_convergence(ax, np.array([[1.0, 2.0], [0.1, 0.5]]), labels=["a", "b"], colors=cols,
                                   legend=False)
    assert [ln.get_color() for ln in lines] == cols and ax.get_legend() is None
    plt.close(fig)


def test_top_view_marks_the_origin(fk):
    fig, ax = plt.subplots()
    kp.plot_top_view(ax, fk, ["root"], origin=True, legend="best")
    assert "origin (0, 0)" in [t.get_text() for t in ax.get_legend().get_texts()]
    plt.close(fig)
