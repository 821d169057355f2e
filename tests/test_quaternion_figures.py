"""kinlab.plotting.quaternion_figures and .conventions: each figure draws what its caption says,
labels its units in brackets, and keeps its legend off the data."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from kinlab import interpolation as I  # noqa: E402
from kinlab import plotting as kp  # noqa: E402
from kinlab import quaternions as Q  # noqa: E402
from kinlab import rotations as R  # noqa: E402
from kinlab import transforms as T  # noqa: E402
from kinlab.widgets import key_quaternion  # noqa: E402


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def test_turned_frame_figure_shows_the_turn_seen_down_z():
    fig, (ax3, ax), Rz = kp.turned_frame_figure(30)
    np.testing.assert_allclose(Rz, T.rotation_z(np.deg2rad(30)))
    texts = [t.get_text() for t in ax.texts]
    assert texts.count("30°") == 2 and "x′" in texts and "y′" in texts and any("z = z′" in t for t in texts)
    assert "30°" in [t.get_text() for t in ax3.texts]            # the arc in the 3-D view is labelled too


def test_view_of_path_faces_the_mean_point():
    P = np.array([[1.0, 0, 0], [0.0, 1, 0]])
    elev, azim = kp.view_of_path(P, elevation_bias=0.0)
    assert elev == pytest.approx(0.0) and azim == pytest.approx(45.0)
    # a whole circle about z: looking down its axis (capped at 80 degrees)
    a = np.linspace(0, 2 * np.pi, 13)[:-1]
    elev, _ = kp.view_of_path(np.stack([np.cos(a), np.sin(a), np.full_like(a, 0.3)], -1))
    assert elev == pytest.approx(80.0)


def test_slerp_paths_figure_with_and_without_the_flip():
    q1, q2 = key_quaternion(30, 0, 60), key_quaternion(300, 0, 75)
    fig, axes, arts = kp.slerp_paths_figure(q1, q2, t=0.4)
    assert [a.flipped for a in arts] == [True, False]
    assert arts[0].dot < 0
    assert np.degrees(arts[0].travel) + np.degrees(arts[1].travel) == pytest.approx(360.0)
    labels = [t.get_text() for t in fig.legends[0].get_texts()]
    assert labels == ["lerp", "nlerp", "slerp", "keys $q_1$, $q_2$", "position at t = 0.4"]
    # the big dots are where the methods are at t = 0.4
    np.testing.assert_allclose(arts[0].points["slerp"], Q.rotate(I.slerp(q1, q2, 0.4), [1.0, 0, 0]), atol=1e-12)
    # ticks only between the keys (the keys have stars)
    assert len(arts[0].tick_pts["slerp"].get_data_3d()[0]) == 7


def test_double_cover_and_singular_value_figures():
    th = np.deg2rad(np.linspace(0, 720, 73))
    q = R.quaternion_from_axis_angle([0, 0, 1.0], th)
    fig, ax = kp.double_cover_figure(th, q, R.matrix_from_quaternion(q))
    assert ax.get_xlabel().endswith("[deg]") and len(ax.lines) == 5 and ax.get_legend() is not None
    beta = np.linspace(0, 180, 7)
    fig, ax = kp.singular_values_figure(beta, {"a": np.abs(np.cos(np.deg2rad(beta))), "b": np.full(7, 2.0)})
    assert ax.get_ylim()[0] == 0 and [t.get_text() for t in ax.get_legend().get_texts()] == ["a", "b"]
    assert ax.get_legend().get_bbox_to_anchor().x0 > ax.bbox.x1 - 1     # outside, right of the axes


def test_profile_and_keyed_path_figures():
    t = np.linspace(0, 1, 11)
    fig, (a, w) = kp.nlerp_slerp_profiles_figure(t, {("nlerp", "90°"): t, ("slerp", "90°"): t},
                                                 {("nlerp", "90°"): 1 + t, ("slerp", "90°"): np.ones(11)})
    assert a.get_ylabel() == "angle turned from key 1 [deg]" and len(fig.legends) == 1
    assert a.lines[0].get_color() == kp.METHOD_COLORS["nlerp"]
    keys = R.quaternion_from_euler(np.deg2rad([[0, 0, 0], [0, 30, 60], [40, 0, 90]]), "xyz")
    tt = np.linspace(0, 2, 21)
    paths = {"piecewise slerp": I.piecewise_slerp(keys, tt), "squad": I.squad(keys, tt)}
    colors = {"piecewise slerp": kp.METHOD_COLORS["piecewise"], "squad": kp.METHOD_COLORS["squad"]}
    fig, (ax3, ax2) = kp.keyed_paths_figure(tt, {k: R.matrix_from_quaternion(v) for k, v in paths.items()},
                                            R.matrix_from_quaternion(keys),
                                            {k: I.angular_speed(v, tt) for k, v in paths.items()}, colors,
                                            key_times=[0, 1, 2])
    assert ax2.get_ylabel() == "angular speed [deg per unit t]"
    assert [t.get_text() for t in fig.legends[0].get_texts()] == ["piecewise slerp", "squad", "keys (numbered)"]
    fig, axes = kp.angular_velocity_figure(tt, {k: I.angular_velocity(v, tt) for k, v in paths.items()}, [0, 1, 2])
    assert len(axes) == 2 and axes[0].get_ylabel() == "angular velocity [deg per unit t]"


def test_keyed_chain_figure_legend_below_and_fill():
    t = np.linspace(0, 1, 21)
    pts = np.stack([np.zeros((21, 2)), np.stack([0.1 * t, 0.5 + 0 * t], -1),
                    np.stack([0.2 * t, -0.05 * np.sin(np.pi * t)], -1)], 1)
    y = -5 * np.sin(np.pi * t)
    fig, (ax_l, ax_r) = kp.keyed_chain_figure(pts, t, {"foot height": y}, kind="floor", fill="foot height")
    labels = [x.get_text() for x in fig.legends[0].get_texts()]
    assert {"floor", "foot path", "key poses", "foot height", "inside the floor"} <= set(labels)
    assert ax_l.get_legend() is None and ax_r.get_legend() is None
    assert ax_l.get_xlabel() == "x [m]" and ax_r.get_ylabel() == "foot height [cm]"
