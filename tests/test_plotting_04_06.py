"""Figures and animations of notebooks 04-06: the matrix-lerp collapse, the gimbal sweeps at and
away from the lock, the nudges at the lock, the sphere seen along an axis, fast animated PNGs."""

import io

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

from kinlab import plotting as P  # noqa: E402
from kinlab.transforms import rotation_y  # noqa: E402


def apng_frame_count(png):
    from PIL import Image

    return getattr(Image.open(io.BytesIO(png)), "n_frames", 1)


def test_lerp_timeline_holds_the_midpoint():
    t = P.lerp_timeline(hold=3, n=4)
    assert t[0] == 0 and t[-1] == 1 and np.all(np.diff(t) >= 0)
    assert (t == 0.5).sum() == 4 and (t == 1.0).sum() == 4


def test_lerp_collapse_animation_of_the_handout_example():
    anim = P.lerp_collapse_animation(rotation_y(np.pi / 2), rotation_y(-np.pi / 2), t=[0.0, 0.25, 0.5, 1.0])
    np.testing.assert_allclose(anim.det, [1.0, 0.25, 0.0, 1.0], atol=1e-12)
    assert list(anim.rank) == [3, 3, 1, 3]                       # rank 1 halfway: a line
    np.testing.assert_allclose(anim.singular_values[2], [1, 0, 0], atol=1e-12)
    png = anim.png()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and b"acTL" in png[:4096]
    assert apng_frame_count(png) == 4
    w, h = anim.figure.get_size_inches() * anim.figure.dpi
    assert w >= 600 and anim.figure.dpi >= 100                   # about 6 in at 100 dpi
    # the squashed columns lose their labels, the surviving one keeps it
    anim._frame(2)
    assert [t.get_visible() for t in anim.cube.columns.texts] == [False, True, False]
    with pytest.raises(ValueError, match="3x3"):
        P.lerp_collapse_animation(np.eye(2), np.eye(3))


def test_sweep_paths_coincide_at_the_lock_only():
    tip = P.wing_tip()
    first, third = P.sweep_paths("xyz", np.pi / 2, 1.0, tip)
    # at the lock (fixed x-y-z) the first angle does what the third does backwards
    np.testing.assert_allclose(first, third[::-1], atol=1e-12)
    first, third = P.sweep_paths("xyz", np.pi / 4, 1.0, tip)
    assert np.abs(first - third[::-1]).max() > 0.1
    np.testing.assert_allclose(np.linalg.norm(first, axis=-1), np.linalg.norm(tip))


def test_gimbal_sweep_animation():
    anim = P.gimbal_sweep_animation("xyz", n=4, size=(6.0, 3.5))
    assert anim.n_frames == 8 and list(anim.phase) == [0] * 4 + [1] * 4
    assert np.all(anim.angles[:, :4, 2] == 0) and np.all(anim.angles[:, 4:, 0] == 0)
    np.testing.assert_allclose(anim.angles[:, :, 1], [[np.pi / 2] * 8, [np.pi / 4] * 8])
    assert "locked" in anim.figure.axes[0].get_title() and "from the lock" in anim.figure.axes[1].get_title()
    np.testing.assert_allclose(anim.marker, P.wing_tip(0.66))
    png = anim.png()
    assert apng_frame_count(png) >= 6


def test_lock_nudges_same_axis_opposite_sign():
    fig, turns = P.plot_lock_nudges("xyz", base=(0, 90, 0), nudge=30)
    (a1, t1), (a2, t2), (a3, t3) = turns
    assert np.isclose(t1, np.deg2rad(30)) and np.isclose(t2, np.deg2rad(30))
    np.testing.assert_allclose(a1, -a2, atol=1e-12)               # same axis, opposite direction
    np.testing.assert_allclose(np.abs(a1), [0, 0, 1], atol=1e-12)  # world z
    assert a3 is None and t3 == 0.0
    titles = [ax.get_title() for ax in fig.axes]
    assert "−30° about world z" in titles[0] and "+30° about world z" in titles[1]
    assert "no motion" in titles[2]
    matplotlib.pyplot.close(fig)
    fig, _ = P.plot_lock_nudges("XYZ", base=(0, 90, 0), title="moving X-Y-Z")
    assert fig._suptitle.get_text() == "moving X-Y-Z"
    matplotlib.pyplot.close(fig)


def test_view_basis_is_right_handed_and_projects():
    right, up, toward = P.view_basis((2.0, 0, 0), up=(0, 0, 1))
    np.testing.assert_allclose(np.stack([right, up, toward]), [[0, 1, 0], [0, 0, 1], [1, 0, 0]], atol=1e-12)
    rng = np.random.default_rng(1)
    n = rng.normal(size=3)
    B = np.stack(P.view_basis(n, up=n))          # up parallel to the normal: another axis is used
    np.testing.assert_allclose(B @ B.T, np.eye(3), atol=1e-12)
    assert np.isclose(np.linalg.det(B), 1.0)
    xy, depth = P.project_view([[0, 0.6, 0.8], [1, 0, 0]], (1, 0, 0))
    np.testing.assert_allclose(xy, [[0.6, 0.8], [0, 0]])
    np.testing.assert_allclose(depth, [0, 1])


def test_sphere_paths_view_crops_to_the_paths():
    fig, ax = P.subplots()
    a = np.linspace(0, np.pi / 4, 20)
    arc = np.stack([np.zeros_like(a), np.sin(a), -np.cos(a)], -1)   # a great circle about x
    out = P.plot_sphere_paths_view(ax, {"slerp": (arc, {"color": "b"})}, normal=(1, 0, 0),
                                   points=[(arc[0], "s", "start")], margin=0.05, axis_names=("y", "z"))
    np.testing.assert_allclose(np.hypot(*out["slerp"]["xy"].T), 1.0)    # on the outline
    np.testing.assert_allclose(out["slerp"]["depth"], 0.0, atol=1e-12)
    assert np.isclose(ax.get_xlim()[0], -0.05) and np.isclose(ax.get_ylim()[0], -1.05)
    assert ax.get_xlim()[1] < 0.8 and ax.get_ylim()[1] < -0.6           # the blank part is cropped
    assert ax.get_xlabel() == "y"
    matplotlib.pyplot.close(fig)


def test_ghost_mesh_one_colour():
    faces, colors = P.ghost_mesh(P.airplane_mesh())
    assert len(faces) == len(colors) and len(set(colors)) == 1


