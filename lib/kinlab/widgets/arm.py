"""Explorers for the lecture's 2-D arm (notebook 01).

* :class:`ArmExplorer`: sliders for the knobs ``T_x, T_y, u, v``; the arm, its shoulder
  and elbow frames, the reachable ring, and a read-out of the end effector and of the
  elbow gap (always 0: the hierarchy keeps the elbow attached).
* :class:`ArmStepsExplorer`: one slider that scrubs through the seven construction
  steps (``3.5`` = step 3 done, step 4 half done).

Both move existing artists (``set_xy``, ``set_data``, ``set_positions``, ``set_text``)
and redraw by *blitting*: the static part of the figure (axes, ticks, grid, legend) is
rendered once and cached; an update restores it and draws only the moving artists.
``explorer.figure`` stays an ordinary figure (``savefig`` draws everything).
"""

from __future__ import annotations

import html

import numpy as np
from matplotlib.patches import Circle

from .. import arm as _arm
from ..plotting.planar import ArmArtist, ArmStepsScene, setup_2d
from ..plotting.style import COLORS, widget_figure
from .base import BlittedExplorer, angle_slider, float_slider

__all__ = ["ArmExplorer", "ArmStepsExplorer"]


class ArmExplorer(BlittedExplorer):
    """Drag the knobs of the two-link arm and read off where its hand end goes.

    Parameters
    ----------
    T : (2,) float
        Initial shoulder position.
    u, v : float
        Initial shoulder and elbow angles **in degrees** (widgets show degrees).
    size : (w, h) inches
        Figure size.
    dpi : int, default 100
        Figure resolution, dots per inch.
    reach : bool, default True
        Draw the ring the hand end can reach (radii |L1 - L2| and L1 + L2 about T).

    Attributes
    ----------
    end_effector : ndarray (2,)
        World position of A's hand end e after the last update.
    elbow_gap : float
        ``|M_A r - M_B q|`` after the last update (0 up to round-off).

    Examples
    --------
    >>> ex = ArmExplorer()
    >>> ex.set(u=90.0, v=0.0).end_effector.round(6)
    array([0. , 3.5])
    """

    T_RANGE = 1.5

    def __init__(self, T=(0.0, 0.0), u=30.0, v=45.0, size=(7.4, 6.2), dpi=100, reach=True):
        fig = widget_figure(size=size, dpi=dpi)
        ax = fig.add_subplot()
        lim = _arm.UPPER_LENGTH + _arm.FOREARM_LENGTH + self.T_RANGE + 0.4
        setup_2d(ax, (-lim, lim), (-lim, lim), title="The arm: A's elbow r stays on B's q")
        self.ax = ax
        self.rings = []
        if reach:
            for rad, ls in [(_arm.UPPER_LENGTH + _arm.FOREARM_LENGTH, "-"),
                            (abs(_arm.UPPER_LENGTH - _arm.FOREARM_LENGTH), "--")]:
                c = Circle((0, 0), rad, fill=False, ec=COLORS["green"], lw=1.5, ls=ls, alpha=0.7, zorder=1)
                ax.add_patch(c)
                self.rings.append(c)
            self.rings[0].set_label("reach of e")
        self.arm = ArmArtist(ax, frames=True)
        self.text = ax.text(0.02, 0.98, "", transform=ax.transAxes, ha="left", va="top", fontsize=12,
                            zorder=9, bbox=dict(fc="white", ec=COLORS["grey"], alpha=0.9))
        ax.legend(loc="lower right", fontsize=10)
        self.end_effector = np.zeros(2)
        self.elbow_gap = 0.0
        controls = {
            "Tx": float_slider("shoulder T_x", T[0], -self.T_RANGE, self.T_RANGE, 0.05),
            "Ty": float_slider("shoulder T_y", T[1], -self.T_RANGE, self.T_RANGE, 0.05),
            "u": angle_slider("shoulder u (°)", u),
            "v": angle_slider("elbow v (°)", v),
        }
        self.init_blit(self.arm.artists() + self.rings + [self.text])
        super().__init__(fig, controls)

    def update(self, Tx, Ty, u, v):
        """Move the arm, rings and texts to new knob values.

        Parameters
        ----------
        Tx, Ty : float
            Shoulder position.
        u, v : float
            Shoulder and elbow angles, degrees.
        """
        T = np.array([Tx, Ty], float)
        self.arm.update(T, np.deg2rad(u), np.deg2rad(v))
        for c in self.rings:
            c.set_center((Tx, Ty))
        e = self.arm.world["e"]
        self.end_effector = e
        self.elbow_gap = self.arm.gap
        gap = "< 1e-12" if self.elbow_gap < 1e-12 else f"{self.elbow_gap:.2e}"
        self.text.set_text(f"end effector e = ({e[0]:+.2f}, {e[1]:+.2f})\n"
                           rf"elbow gap $|M_A\,r - M_B\,q|$ {gap}")
        self.readout_text = (f"<b>end effector</b> M<sub>A</sub> e = ({e[0]:.3f}, {e[1]:.3f}) &nbsp;·&nbsp; "
                             f"distance from the shoulder {np.linalg.norm(e - T):.3f} &nbsp;·&nbsp; "
                             f"elbow gap {html.escape(gap)}")


class ArmStepsExplorer(BlittedExplorer):
    """Scrub through the seven construction steps with one slider.

    The slider value ``x`` in [1, 7] means: steps 1..floor(x) done, and the fraction
    ``x - floor(x)`` of the next step. The box shows the accumulated matrices of A and B.

    Parameters
    ----------
    T : (2,) float
        Shoulder position of the finished arm.
    u, v : float
        Shoulder and elbow angles of the finished arm, **degrees**.
    size : (w, h) inches
        Figure size.
    dpi : int, default 100
        Figure resolution, dots per inch.
    """

    def __init__(self, T=(1.0, 0.5), u=40.0, v=60.0, size=(7.4, 5.6), dpi=100):
        fig = widget_figure(size=size, dpi=dpi)
        # the picture is plotting.ArmStepsScene, the same as plotting.arm_steps_png's frames
        self.scene = ArmStepsScene(fig.add_subplot(), np.asarray(T, float), np.deg2rad(u), np.deg2rad(v))
        self.ax = self.scene.ax
        self.steps, self.MA, self.MB = self.scene.steps, self.scene.MA, self.scene.MB
        self.title, self.box = self.scene.title, self.scene.box
        self.arm, self.ghost = self.scene.arm, self.scene.ghost
        self.scene.show(float(len(self.steps)))      # lay out with the longest texts in place
        controls = {"step": float_slider("step", 1.0, 1.0, float(len(self.steps)), 0.05, fmt=".2f")}
        self.init_blit(self.scene.dynamic)
        super().__init__(fig, controls, readout=True, columns=1)

    def pose(self, x):
        """``(M_A, M_B, k, f)`` at slider value ``x``: k steps done, fraction f of step k+1.

        Parameters
        ----------
        x : float
            Slider value in ``[1, 7]`` (clipped to that range).

        Returns
        -------
        tuple
            ``(M_A, M_B, k, f)`` as :meth:`kinlab.plotting.planar.ArmStepsScene.pose` gives
            them: the two accumulated 3 x 3 homogeneous matrices, the number of finished
            steps and the fraction of the next.
        """
        return self.scene.pose(x)

    def update(self, step):
        """Show the construction at a slider value.

        Parameters
        ----------
        step : float
            Slider value in ``[1, 7]`` (see :meth:`pose`).
        """
        self.scene.show(step)
        w = self.arm.world
        self.readout_text = (f"r at ({w['r'][0]:.2f}, {w['r'][1]:.2f}), q at ({w['q'][0]:.2f}, {w['q'][1]:.2f}), "
                             f"|r - q| = {np.linalg.norm(w['r'] - w['q']):.2f}")
