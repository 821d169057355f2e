"""kinlab.widgets.arm: explorers move artists in place and report the right numbers."""

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

from kinlab import arm
from kinlab.transforms import translation
from kinlab.widgets import ArmExplorer, ArmStepsExplorer


def test_arm_explorer_read_out_matches_forward_kinematics():
    ex = ArmExplorer()
    ex.set(Tx=0.5, Ty=-1.0, u=30.0, v=-45.0)
    expected = arm.end_effector([0.5, -1.0], np.deg2rad(30.0), np.deg2rad(-45.0))
    np.testing.assert_allclose(ex.end_effector, expected, atol=1e-12)
    assert ex.elbow_gap < 1e-12
    assert f"({expected[0]:.3f}, {expected[1]:.3f})" in ex.readout_text
    assert ex.rings[0].get_center() == pytest.approx((0.5, -1.0))


def test_arm_explorer_moves_the_same_artists():
    ex = ArmExplorer()
    ax = ex.figure.axes[0]
    before = (list(ax.patches), list(ax.lines), list(ax.texts))
    patch = ex.arm.A.patch
    ex.set(u=120.0, v=10.0)
    ex.set(Tx=1.0)
    assert (list(ax.patches), list(ax.lines), list(ax.texts)) == before
    assert ex.arm.A.patch is patch
    M_A = arm.forearm_matrix([1.0, 0.0], np.deg2rad(120.0), np.deg2rad(10.0))
    np.testing.assert_allclose(patch.get_xy()[:-1], arm.pose_pieces(M_A, M_A)[0], atol=1e-12)
    assert ex.last_update_ms > 0


def test_blitted_picture_equals_a_full_redraw():
    ex = ArmExplorer()
    ex.set(u=75.0, v=-30.0, Tx=-0.4)
    ex.draw()
    blit = np.asarray(ex.figure.canvas.buffer_rgba()).copy()
    ex.figure.canvas.draw()
    full = np.asarray(ex.figure.canvas.buffer_rgba())
    # the same picture up to anti-aliasing where moving and static artists overlap
    assert np.mean(np.any(blit != full, axis=-1)) < 0.005   # a stale background differs in ~3 %


def test_png_and_widget():
    ex = ArmExplorer()
    png = ex.png()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    box = ex.widget()
    assert len(box.children) == 3
    ex.controls["v"].value = 20.0          # as dragging does: observer updates the image
    assert ex._image.value != png
    assert "end effector" in ex._readout.value


def test_steps_explorer_scrubs_through_the_construction():
    T, u, v = (1.0, 0.5), 40.0, 60.0
    ex = ArmStepsExplorer(T, u, v)
    MA, MB = arm.cumulative_matrices(arm.construction_steps(np.array(T), np.deg2rad(u), np.deg2rad(v)))
    for k in range(1, 8):
        M_A, M_B, done, f = ex.pose(float(k))
        assert done == k and f == 0.0
        np.testing.assert_allclose(M_A, MA[k - 1])
    M_A, M_B, done, f = ex.pose(3.5)     # step 3 done, half of step 4 (translate A by q)
    assert done == 3 and f == pytest.approx(0.5)
    np.testing.assert_allclose(M_A, translation(0.5 * arm.q) @ MA[2])
    np.testing.assert_allclose(M_B, MB[2])
    ex.set(step=4.0)
    assert ex.title.get_text().startswith("step 4:")
    assert "|r - q| = 0.00" in ex.readout_text
    ex.set(step=2.0)
    assert "|r - q| = 0.00" not in ex.readout_text
