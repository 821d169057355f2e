"""kinlab.plotting.planar: 2-D artists move in place; figure functions label what they draw."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

from kinlab import arm
from kinlab import plotting as P
from kinlab.transforms import homogeneous, rotation_2d, transform_points, translation


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def test_polygon_artist_moves_the_same_patch():
    fig, ax = plt.subplots()
    art = P.draw_polygon(ax, P.F_SHAPE)
    patch = art.patch
    art.update(P.F_SHAPE + 1.0)
    assert art.patch is patch and len(ax.patches) == 1
    np.testing.assert_allclose(patch.get_xy()[:-1], P.F_SHAPE + 1.0)


def test_points_artist_moves_markers_and_labels():
    fig, ax = plt.subplots()
    art = P.draw_points(ax, [[0, 0], [1, 1]], labels=["a", "b"])
    art.update([[2, 3], [4, 5]])
    np.testing.assert_allclose(np.c_[art.line.get_data()], [[2, 3], [4, 5]])
    np.testing.assert_allclose(art.texts[1].get_position(), np.array([4, 5]) + art.offsets[1])


def test_frame_and_arrow_artists():
    fig, ax = plt.subplots()
    M = homogeneous(rotation_2d(np.pi / 2), [1.0, 2.0])
    fr = P.draw_frame_2d(ax, M, length=0.5)
    (x0, y0), (x1, y1) = fr.arrows[0].patch._posA_posB
    np.testing.assert_allclose([x0, y0], [1.0, 2.0])
    np.testing.assert_allclose([x1, y1], [1.0, 2.5], atol=1e-12)    # x axis turned to +y
    ar = P.draw_arrow(ax, (0, 0), (1, 0))
    ar.update((1, 1), (0, 2))
    np.testing.assert_allclose(np.array(ar.patch._posA_posB), [[1, 1], [1, 3]])


def test_arm_artist_update_moves_in_place_and_reports_world_points():
    fig, ax = plt.subplots()
    art = P.draw_arm(ax, [0.0, 0.0], 0.0, 0.0, frames=True)
    n_patches, n_lines = len(ax.patches), len(ax.lines)
    A_patch = art.A.patch
    art.update([1.0, -1.0], np.pi / 2, 0.0)
    assert len(ax.patches) == n_patches and len(ax.lines) == n_lines and art.A.patch is A_patch
    np.testing.assert_allclose(art.world["p"], [1.0, -1.0], atol=1e-12)
    np.testing.assert_allclose(art.world["e"], arm.end_effector([1.0, -1.0], np.pi / 2, 0.0), atol=1e-12)
    M_A, M_B = arm.matrices([1.0, -1.0], np.pi / 2, 0.0)
    np.testing.assert_allclose(A_patch.get_xy()[:-1], transform_points(M_A, arm.FOREARM), atol=1e-12)
    assert art.gap < 1e-12 and art.gap_text.get_text() == ""


def test_arm_artist_shows_a_gap():
    fig, ax = plt.subplots()
    M_A, M_B = arm.naive_matrices([0.0, 0.0], 0.5, [2.0, 0.0], 0.0)
    art = P.draw_arm(ax, matrices=(M_A, M_B))
    assert art.gap > 0.1
    assert art.gap_text.get_text() == f"gap {art.gap:.2f}"
    assert len(art.gap_line.get_xdata()) == 2


def test_arm_steps_figure_panels_and_labels():
    T, u, v = np.array([1.0, 0.5]), np.deg2rad(40), np.deg2rad(60)
    fig, axes, steps = P.arm_steps_figure(T, u, v)
    assert len(steps) == 7
    titles = [ax.get_title() for ax in axes[:7]]
    assert titles[0] == "1. start"
    assert titles[1] == r"2. $T(-\mathbf{r})$ on A"
    assert titles[6] == r"7. $T(\mathbf{T})$ on A and B"
    boxes = [t.get_text() for t in axes[6].texts if t.get_text().startswith("A:")]
    assert boxes == [r"A: $T(\mathbf{T}) R(u) T(-\mathbf{p}) T(\mathbf{q}) R(v) T(-\mathbf{r})$" "\n"
                     r"B: $T(\mathbf{T}) R(u) T(-\mathbf{p})$"]
    assert axes[4].get_xlabel() == "x [units]" and axes[4].get_ylabel() == "y [units]"
    assert axes[7].get_legend() is not None


def test_arm_steps_animation_frames_end_at_the_finished_arm():
    T, u, v = np.array([1.0, 0.5]), 0.7, 1.0
    anim = P.arm_steps_animation(T, u, v, frames_per_step=3, hold=1)
    n = len(list(anim.new_frame_seq()))
    assert n == 1 + 6 * 4
    anim._func(n - 1)
    A_patch = anim.scene.arm.A.patch
    M_A = arm.forearm_matrix(T, u, v)
    np.testing.assert_allclose(A_patch.get_xy()[:-1], transform_points(M_A, arm.FOREARM), atol=1e-12)
    # every frame is in the player: checked on the shortest animation of the same steps (one frame each)
    short = P.arm_steps_animation(T, u, v, frames_per_step=1, hold=0)
    m = len(list(short.new_frame_seq()))
    assert m == 6                         # hold=0: no start frame, no held frames
    html = P.animation_html(short)
    assert html.count("data:image/png;base64") == m


def test_arm_poses_figure_titles_and_gap_annotation():
    M_ok = arm.matrices([0, 0], 0.3, 0.4)
    M_bad = arm.naive_matrices([0, 0], 0.9, arm.joint_positions([0, 0], 0.3, 0.4)[1], 0.7)
    fig, axes, arts = P.arm_poses_figure([M_ok, M_bad], ["ok", "bad"], ncols=2)
    assert [ax.get_title() for ax in axes] == ["ok", "bad"]
    assert arts[0].gap < 1e-12 and arts[1].gap > 0.1
    assert fig.legends


def test_overlay_and_workspace_figures():
    v = np.linspace(-2, 2, 9)
    M_A, M_B = arm.matrices([0, 0], 0.0, v)
    fig, ax = P.arm_overlay_figure(M_A, M_B, highlight=v > 1, wall_x=3.0, target=(1, 1), title="wall")
    assert ax.get_title() == "wall" and ax.get_legend() is not None
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert "wall" in labels and "target" in labels
    fig, ax = P.workspace_figure(n=5, example=[(0.3, 1.0)])
    pts = ax.lines[0].get_xydata()
    r = np.linalg.norm(pts, axis=1)
    assert r.max() <= 3.5 + 1e-12 and r.min() >= 0.5 - 1e-12


def test_shape_steps_figure_applies_right_most_first():
    R = homogeneous(rotation_2d(np.pi / 2))
    T = translation([2.0, 0.0])
    fig, axes, finals = P.shape_steps_figure(P.F_SHAPE, [[T, R], [R, T]], ["TR", "RT"], marks=[(0.0, 0.0)])
    np.testing.assert_allclose(finals[0], T @ R)
    np.testing.assert_allclose(finals[1], R @ T)
    # the path of the origin: T R sends it to (2, 0), R T to (0, 2)
    ends = [next(ln for ln in ax.lines if ln.get_gid() == "mark-end").get_xydata()[0] for ax in axes]
    np.testing.assert_allclose(ends[0], [2.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(ends[1], [0.0, 2.0], atol=1e-12)
    assert [ax.get_title() for ax in axes] == ["TR", "RT"]


def test_points_directions_figure_values():
    M = homogeneous(rotation_2d(np.pi / 2), [3.0, 0.0])
    fig, axes, vals = P.points_directions_figure(M, (1.0, 0.0), (1.0, 0.0))
    np.testing.assert_allclose(vals["MP"], [3.0, 1.0], atol=1e-12)
    np.testing.assert_allclose(vals["Md (w=0)"], [0.0, 1.0], atol=1e-12)
    np.testing.assert_allclose(vals["Md (w=1)"], [3.0, 1.0], atol=1e-12)
    assert all(ax.get_legend() is not None for ax in axes)


def test_arm_steps_scene_shows_any_point_of_the_construction():
    fig, ax = plt.subplots()
    T, u, v = np.array([1.0, 0.5]), np.deg2rad(40), np.deg2rad(60)
    scene = P.ArmStepsScene(ax, T, u, v)
    M_A, M_B, k, f = scene.show(3.5)          # step 3 done, half of step 4 (translate A by q)
    assert (k, f) == (3, pytest.approx(0.5))
    np.testing.assert_allclose(M_A, translation(0.5 * arm.q) @ scene.MA[2])
    assert scene.title.get_text() == "step 4: Translate A by q: r meets q, the elbow (50%)"
    assert scene.box.get_text().startswith("after step 3:\nA: $R(v) T(-\\mathbf{r})$")
    np.testing.assert_allclose(scene.ghost.A.patch.get_xy()[:-1], transform_points(scene.MA[2], arm.FOREARM),
                               atol=1e-12)
    scene.show(7.0)
    np.testing.assert_allclose(scene.arm.world["e"], arm.end_effector(T, u, v), atol=1e-12)


def test_arm_steps_png_plays_every_step_and_holds_each():
    import io

    from PIL import Image

    T, u, v = np.array([1.0, 0.5]), 0.7, 1.0
    data = P.arm_steps_png(T, u, v, frames_per_step=2, step_ms=150, hold_ms=900)
    im = Image.open(io.BytesIO(data))
    assert im.n_frames == 1 + 6 * 2
    durations = []
    for k in range(im.n_frames):
        im.seek(k)
        durations.append(im.info["duration"])
    assert durations == [900] + [150, 900] * 6
    assert im.size == (700, 520)                                  # 7 x 5.2 in at 100 dpi


def test_shape_steps_are_numbered_in_the_order_they_act():
    R = homogeneous(rotation_2d(np.pi / 2))
    T = translation([2.0, 0.0])
    S = homogeneous(np.diag([2.0, 1.0]))
    fig, axes, _ = P.shape_steps_figure(P.F_SHAPE, [[T, R, S]], ["TRS"], names=[["T", "R", "S"]])
    labels = [t.get_text() for t in axes[0].texts]
    assert labels == ["1: $S$", "2: $R$", "3: $T$"]                # the right-most acts first
    legend = [t.get_text() for t in fig.legends[0].get_texts()]
    assert legend == ["start", "after each matrix (numbered in order)", "result"]
    fig, axes, _ = P.shape_steps_figure(P.F_SHAPE, [[T, R]], ["TR"], numbers=False)
    assert not axes[0].texts
