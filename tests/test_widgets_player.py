"""The notebook-03 explorers, driven as a student would drag them (``explorer.set``)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

from kinlab.ik import planar_chain_points, two_link  # noqa: E402
from kinlab.mocap import CMU_METRES_PER_UNIT, sample_motion  # noqa: E402
from kinlab.plotting import to_plot  # noqa: E402
from kinlab.widgets import Explorer, MocapPlayer, TwoLinkIKExplorer  # noqa: E402


@pytest.fixture(scope="module")
def player():
    return MocapPlayer(sample_motion("walk"), scale=CMU_METRES_PER_UNIT, units="m")


def test_player_moves_the_figure_to_the_frame(player):
    assert isinstance(player, Explorer)
    fk = player.fk
    for k in (0, 137, fk.num_frames - 1):
        player.set(frame=k)
        segs = player.stick.segments
        assert np.allclose(segs[:, 1], to_plot(fk.frame(k)[1:] * CMU_METRES_PER_UNIT))
        assert f"frame {fk.frame_numbers[k]} " in player.readout_text
        assert f"t = {k / 120:.3f} s" in player.readout_text
        # the view follows the root
        x0, x1 = player.ax.get_xlim()
        assert np.isclose((x0 + x1) / 2, fk["root"][k, 2] * CMU_METRES_PER_UNIT)
    assert player.last_update_ms > 0


def test_player_widget_has_a_linked_play_button(player):
    import ipywidgets as w

    box = player.widget()
    assert isinstance(box, w.VBox)
    plays = [c for c in box.children[0].children if isinstance(c, w.Play)]
    assert plays and plays[0].max == player.fk.num_frames - 1
    assert player.widget() is box and len(box.children) == 4  # built once
    slider = player.controls["frame"]
    assert slider.max == player.fk.num_frames - 1


def test_ik_explorer_reaches_or_clamps():
    ex = TwoLinkIKExplorer(l1=2.0, l2=1.5)
    ex.set(x=1.0, y=2.0, elbow="down")
    end = np.stack(ex.arm.links.get_data(), -1)[-1]
    assert np.allclose(end, [1.0, 2.0]) and "reachable" in ex.readout_text
    elbow_down = np.stack(ex.arm.links.get_data(), -1)[1]
    ex.set(elbow="up")
    elbow_up = np.stack(ex.arm.links.get_data(), -1)[1]
    assert not np.allclose(elbow_down, elbow_up)
    assert np.allclose(elbow_up, planar_chain_points([2.0, 1.5], two_link([1.0, 2.0], 2.0, 1.5).elbow_up)[1])
    ex.set(x=4.0, y=3.0)
    end = np.stack(ex.arm.links.get_data(), -1)[-1]
    assert np.allclose(end, [2.8, 2.1])  # the nearest reachable point, 3.5 along the ray to (4, 3)
    assert "out of reach" in ex.readout_text and "clamped" in ex.readout_text
    assert np.allclose(np.stack(ex.target.miss.get_data(), -1), [[4.0, 3.0], [2.8, 2.1]])


def test_player_animation_shows_the_same_view(player):
    anim = player.animation(frames=[0, 60, 120])
    ax = anim._fig.axes[0]
    anim._func(1)
    x0, x1 = ax.get_xlim()
    assert np.isclose((x0 + x1) / 2, player.fk["root"][60, 2] * CMU_METRES_PER_UNIT)   # follows the root
    assert np.isclose(x1 - x0, 2 * player.half)                                         # the player's window
    assert (ax.elev, ax.azim) == player.view
    assert "floor grid" in ax.get_title() and "m" in ax.get_title()
    assert "root height" in player.readout_text and " m " in player.readout_text
    anim._draw_was_started = True          # frames drawn by hand above: no "never rendered" warning


def _pixels(fig):
    return np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()


@pytest.mark.parametrize("make, moves", [
    (lambda: MocapPlayer(sample_motion("walk")), [{"frame": 0}, {"frame": 97}, {"frame": 600}]),
    (TwoLinkIKExplorer, [{"x": -3.2, "y": 1.0}, {"x": 0.4, "y": -2.0, "elbow": "up"}, {"x": 3.9, "y": 1.0}]),
])
def test_blitted_frames_equal_a_full_redraw(make, moves):
    # Both redraw only what moves over a background drawn once; the player's window follows the
    # root, so its background must not show the limits, and its artists keep a fixed order.
    ex = make()
    for values in moves:
        ex.set(**values)
        ex.draw()
        blit = _pixels(ex.figure)
        ex.figure.canvas.draw()
        full = _pixels(ex.figure)
        assert np.mean(np.any(blit != full, axis=-1)) < 0.001, values
