import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

from kinlab import plotting as P  # noqa: E402
from kinlab import rotations as R  # noqa: E402
from kinlab.widgets import Explorer, angle_slider  # noqa: E402


def ax3d():
    fig = P.widget_figure((4, 4))
    return fig, fig.add_subplot(projection="3d")


def test_frame_artist_moves_in_place():
    fig, ax = ax3d()
    P.setup_3d(ax, title="frame")
    fa = P.draw_frame(ax, np.eye(3), length=1.0)
    n_lines = len(ax.lines)
    Rz = R.elementary_rotation("z", np.pi / 2)
    fa.update(Rz, origin=(1, 0, 0))
    assert len(ax.lines) == n_lines                      # nothing re-plotted
    x_axis = np.array(fa.lines[0].get_data_3d())[:, 1]   # tip of the x axis
    assert np.allclose(x_axis, [1, 1, 0])


def test_meshes_pose_and_update():
    fig, ax = ax3d()
    faces, colors = P.airplane_mesh()
    assert len(faces) == len(colors) > 5
    m = P.draw_mesh(ax, (faces, colors))
    Ry = R.elementary_rotation("y", 0.3)
    m.update(Ry)
    got = m.coll.get_paths()  # projected 2-D paths exist after a draw
    fig.canvas.draw()
    assert len(m.coll.get_paths()) == len(faces) and got is not None
    assert np.allclose(m._posed(Ry, (0, 0, 0))[0], faces[0] @ Ry.T)
    f_faces, _ = P.f_mesh()
    assert len(f_faces) == 18


def test_sphere_path_and_path_artist():
    Rs = R.matrix_from_axis_angle([1, 0, 0], np.linspace(0, np.pi / 2, 5))
    pts = P.sphere_path(Rs, marker=(0, 0, 1))
    assert pts.shape == (5, 3)
    assert np.allclose(pts[-1], [0, -1, 0])
    fig, ax = ax3d()
    P.draw_sphere(ax)
    pa = P.draw_path(ax, pts, label="slerp")
    pa.update(pts[:3])
    assert np.allclose(np.array(pa.line.get_data_3d())[:, -1], pts[2])
    fig.canvas.draw()


def test_tree_layout_centres_parents():
    children = {"root": ["a", "b"], "a": ["a1", "a2"], "b": []}
    pos = P.tree_layout("root", children)
    assert pos["a1"] == (0.0, 2) and pos["a2"] == (1.0, 2)
    assert pos["a"] == (0.5, 1) and pos["b"] == (2.0, 1)
    assert pos["root"] == (1.25, 0)
    fig = P.widget_figure()
    ax = fig.add_subplot()
    P.draw_tree(ax, "root", children, kinds={"a1": "primitive", "root": "transform"},
                edge_labels={"a": "T(q)"})
    fig.canvas.draw()


class _Dot(Explorer):
    def __init__(self):
        fig = P.widget_figure((3, 3))
        ax = fig.add_subplot()
        (self.dot,) = ax.plot([0], [0], "o")
        ax.set_xlim(-1, 1)
        ax.set_ylim(-1, 1)
        self.calls = 0
        super().__init__(fig, {"a": angle_slider("angle", 0.0)})

    def update(self, a):
        self.calls += 1
        self.dot.set_data([np.cos(np.deg2rad(a))], [np.sin(np.deg2rad(a))])
        self.readout_text = f"angle {a:.0f}"


def test_explorer_updates_artists_and_image():
    e = _Dot()
    assert e.calls == 1
    e.set(a=90.0)
    assert np.allclose(e.dot.get_data(), ([0.0], [1.0]), atol=1e-12)
    assert e.last_update_ms > 0
    box = e.widget()
    png1 = e._image.value
    e.controls["a"].value = 45.0          # as a drag would
    assert e._image.value != png1 and e._readout.value == "angle 45"
    assert len(box.children) == 3


def test_style():
    P.use_style()
    assert matplotlib.rcParams["font.size"] >= 12
    assert set(P.METHOD_COLORS) >= {"slerp", "nlerp", "lerp", "euler", "axis-angle", "squad"}


def test_setup_3d_accepts_explicit_limits():
    fig, ax = ax3d()
    P.setup_3d(ax, lim=[[0, 2], [-1, 1], [0, 1]], ticks=True)
    assert ax.get_xlim() == pytest.approx((0, 2))
