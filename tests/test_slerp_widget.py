"""kinlab.widgets.slerp.SlerpExplorer: driven with set(), as a slider drag would."""

import io

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")
from PIL import Image  # noqa: E402

from kinlab import rotations as R  # noqa: E402
from kinlab.widgets import Explorer, SlerpExplorer, key_quaternion  # noqa: E402


def _pixels(e):
    return np.asarray(Image.open(io.BytesIO(e.png())).convert("RGB"), dtype=int)


def test_key_quaternion_keeps_the_formula_sign():
    q = key_quaternion(300.0, 0.0, 90.0)
    np.testing.assert_allclose(q, [np.cos(np.radians(150)), 0, 0, np.sin(np.radians(150))], atol=1e-15)
    assert q[0] < 0
    np.testing.assert_allclose(key_quaternion(-60.0, 0.0, 90.0), -q, atol=1e-15)
    np.testing.assert_allclose(key_quaternion(90.0, 90.0, 0.0), R.quaternion_from_axis_angle([0, 1, 0], np.pi / 2),
                               atol=1e-15)


def test_explorer_is_an_explorer_with_the_controls():
    e = SlerpExplorer()
    assert isinstance(e, Explorer)
    assert set(e.controls) == {"angle1", "azimuth1", "elevation1", "angle2", "azimuth2", "elevation2", "t", "no_flip"}
    box = e.widget()
    assert box.children[1].value[:8] == b"\x89PNG\r\n\x1a\n"
    assert "q1 =" in box.children[2].value


def test_flip_and_long_way_60_vs_300():
    e = SlerpExplorer(angle1=0.0, elevation1=90.0, angle2=300.0, azimuth2=0.0, elevation2=90.0, t=0.5)
    st = e.state
    assert st["dot"] < 0 and st["flipped"]
    assert np.degrees(st["travel"]) == pytest.approx(60.0)
    assert np.degrees(st["slerp_angle"]) == pytest.approx(30.0)
    assert "flipped to −q2" in e.readout_text
    e.set(no_flip=True)
    st = e.state
    assert not st["flipped"] and np.degrees(st["travel"]) == pytest.approx(300.0)
    assert np.degrees(st["slerp_angle"]) == pytest.approx(150.0)
    assert "the long way round" in e.readout_text


def test_t_moves_along_and_lerp_leaves_the_sphere():
    e = SlerpExplorer(angle1=0.0, elevation1=90.0, angle2=120.0, t=0.0)
    assert e.state["slerp_angle"] == pytest.approx(0.0, abs=1e-12)
    assert e.state["lerp_norm"] == pytest.approx(1.0)
    e.set(t=0.5)
    assert np.degrees(e.state["slerp_angle"]) == pytest.approx(e.state["travel"] * 90 / np.pi)
    # |lerp(1/2)| = cos(Omega / 2) with Omega the S^3 angle between the keys (a quarter of the travel)
    assert e.state["lerp_norm"] == pytest.approx(np.cos(e.state["travel"] / 4))
    # nlerp is half way in rotation too at t = 1/2 (same midpoint), not elsewhere
    assert e.state["nlerp_angle"] == pytest.approx(e.state["slerp_angle"])
    e.set(t=0.25)
    assert e.state["nlerp_angle"] < e.state["slerp_angle"]


def test_speed_panel_is_relative_to_slerp():
    e = SlerpExplorer(angle1=0.0, elevation1=90.0, angle2=170.0, azimuth2=0.0, elevation2=90.0)
    sl = e.speed_lines["slerp"].get_ydata()
    nl = e.speed_lines["nlerp"].get_ydata()
    np.testing.assert_allclose(sl, 1.0, rtol=1e-6)
    om = np.radians(170) / 2                     # the arc on S^3
    t = e.samples
    chord2 = 1 - 2 * t * (1 - t) * (1 - np.cos(om))
    np.testing.assert_allclose(nl[1:-1], (np.sin(om) / (om * chord2))[1:-1], rtol=2e-3)
    assert nl[30] / (np.sin(om) / om) == pytest.approx(1 / np.cos(om / 2) ** 2, rel=1e-3)   # mid / end


def test_edge_cases_do_not_raise():
    e = SlerpExplorer(angle1=40.0, azimuth1=10.0, elevation1=20.0,
                      angle2=40.0, azimuth2=10.0, elevation2=20.0)     # equal keys
    assert e.state["travel"] == pytest.approx(0.0, abs=1e-12)
    assert np.all(np.isnan(e.speed_lines["slerp"].get_ydata()))   # no speed ratio for a standing object
    e.set(angle1=0.0, angle2=360.0, no_flip=True, t=0.5)   # q and -q without the flip: 360 deg round
    assert np.degrees(e.state["travel"]) == pytest.approx(360.0)
    assert np.isnan(e.state["nlerp_angle"])                # nlerp through 0 at t = 1/2: undefined, shown as NaN
    e.set(no_flip=False)
    assert e.state["travel"] == pytest.approx(0.0, abs=1e-12)


def test_redraw_moves_pixels_and_is_reproducible():
    e = SlerpExplorer(angle1=0.0, elevation1=90.0, angle2=150.0, t=0.2)
    a = _pixels(e)
    e.set(t=0.8)
    b = _pixels(e)
    assert np.any(a != b)
    assert np.isfinite(e.last_update_ms) and e.last_update_ms > 0
    e.set(t=0.2)
    np.testing.assert_array_equal(_pixels(e), a)            # the static background is restored exactly


def test_blit_matches_a_full_draw_closely():
    e = SlerpExplorer(angle1=0.0, elevation1=90.0, angle2=150.0, t=0.6)
    blit = _pixels(e)
    buf = io.BytesIO()
    e.figure.savefig(buf, format="png", dpi=e.figure.dpi)  # a full draw of the same figure
    full = np.asarray(Image.open(buf).convert("RGB"), dtype=int)
    assert full.shape == blit.shape
    # the only differences are where moving artists overlap the static ones (drawing order)
    assert np.mean(np.any(full != blit, axis=-1)) < 0.02
