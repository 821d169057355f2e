"""Explorers for notebook 03: a mocap clip player and a two-link IK target explorer."""

from __future__ import annotations

import ipywidgets as w
import numpy as np
from matplotlib.ticker import MultipleLocator

from ..ik import planar_chain_points, two_link
from ..mocap import forward_kinematics
from ..plotting import (
    COLORS,
    SIDE_COLORS,
    animate_skeleton,
    draw_chain,
    draw_reach,
    draw_skeleton,
    draw_target,
    draw_trajectory,
    setup_plane,
    setup_skeleton_axes,
    to_plot,
    widget_figure,
)
from ..plotting.blit import freeze_layout
from .base import BlittedExplorer, float_slider

__all__ = ["MocapPlayer", "TwoLinkIKExplorer"]


def _nice(x):
    """The 1-2-5 number nearest below ``x`` (grid spacings)."""
    e = 10.0 ** np.floor(np.log10(x))
    return float(max(m * e for m in (1, 2, 5) if m * e <= x))


class MocapPlayer(BlittedExplorer):
    """Scrub through (or play) a motion-capture clip as a 3-D stick figure.

    Controls: a frame slider and a play button linked to it (in the browser). The view
    follows the character, with the floor grid passing underneath; the paths of
    ``trails`` (default: both toe tips) are drawn for half a second either side. The read-out gives the
    frame number, the time and the heights of the root and the toe tips. For a page
    without a live kernel, :meth:`animation` draws the same view as an animation.

    Parameters
    ----------
    motion : Motion
        The clip (its skeleton is used).
    fk : FKResult, optional
        Precomputed :func:`kinlab.mocap.forward_kinematics` of ``motion``.
    scale : float
        Multiplies positions (``CMU_METRES_PER_UNIT`` gives metres).
    units : str
        Axis labels.
    half : float, optional
        Half-width of the view that follows the root (default: about one body height).
    trails : sequence of joint names
        Joints whose paths are drawn (default both toe tips).
    step : int
        Frames per tick of the play button.
    size : (w, h) in inches
        Figure size.
    view : (elevation, azimuth), default (12, -60)
        Camera angles in degrees, as for :meth:`mpl_toolkits.mplot3d.axes3d.Axes3D.view_init`.
    """

    def __init__(self, motion, fk=None, scale=1.0, units="ASF units", half=None, trails=("ltoes", "rtoes"),
                 step=2, size=(5.6, 5.0), view=(12, -60)):
        self.motion = motion
        self.fk = forward_kinematics(motion.skeleton, motion) if fk is None else fk
        self.scale = float(scale)
        self.units = units
        self.view = tuple(view)
        self.P = self.fk.positions * self.scale
        self.num_frames = self.fk.num_frames
        height = float(np.ptp(self.P[..., 1])) if self.num_frames else 1.0
        self.half = 0.65 * height if half is None else float(half)
        fig = widget_figure(size)
        ax = fig.add_subplot(projection="3d")
        self.ax = ax
        spacing = _nice(self.half / 4)
        self.spacing = spacing
        # no tick labels: the window moves every frame and re-laying-out ~30 labels would
        # triple the redraw time; the floor grid gives the scale instead
        self.floor = setup_skeleton_axes(ax, self._window(0), margin=0.0, units=units, view=view,
                                         spacing=spacing, ticks=False, tight=False)
        ax.set_title(f"{motion.num_frames} frames at {motion.fps:g} fps; floor grid {spacing:g} {units}",
                     fontsize=11)
        self.stick = draw_skeleton(ax, self.fk, 0, scale=self.scale, axlim_clip=True)
        self.trail_names = tuple(trails)
        self.trails = [draw_trajectory(ax, self.P[:1, self.fk.index(n)], head=False, lw=1.2,
                                       color=SIDE_COLORS[self.fk.skeleton.side(n)]) for n in self.trail_names]
        self.step = int(step)
        frame = w.IntSlider(value=0, min=0, max=max(self.num_frames - 1, 0), step=1, description="frame",
                            continuous_update=True, style={"description_width": "initial"},
                            layout=w.Layout(width="95%"))
        self.play = w.Play(value=0, min=0, max=max(self.num_frames - 1, 0), step=self.step,
                           interval=int(round(1000.0 * self.step / motion.fps)), description="play")
        w.jslink((self.play, "value"), (frame, "value"))
        # Drawn once: panes, axis labels, title; so nothing there may show the moving limits (no
        # ticks, no pane grid: the floor grid moves with the world). Redrawn every frame, in a fixed
        # order rather than matplotlib's depth sort (which drew the floor over the feet and hid the
        # joint dots under the bones): floor, trails, bones, joints and head.
        for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
            axis.set_ticks([])
        ax.computed_zorder = False
        layers = [self.floor.artists(), [a for t in self.trails for a in t.artists()],
                  [self.stick.bones], [a for a in self.stick.artists() if a is not self.stick.bones]]
        for z, artists in enumerate(layers, start=1):
            for a in artists:
                a.set_zorder(z)
        self.init_blit([a for artists in layers for a in artists])
        super().__init__(fig, {"frame": frame}, columns=1)
        freeze_layout(fig)

    def _window(self, k):
        r = self.P[k, 0]
        h = self.half
        return np.array([[r[0] - h, 0.0, r[2] - h], [r[0] + h, 2 * h, r[2] + h]])

    def update(self, frame=0):
        """Show one frame: the stick figure, the view window, the trails and the read-out.

        Parameters
        ----------
        frame : int, default 0
            Frame ordinal (0-based; clipped to the clip).
        """
        k = int(np.clip(frame, 0, self.num_frames - 1))
        self.stick.update(self.P[k])
        Q = to_plot(self._window(k))
        self.ax.set_xlim(Q[0, 0], Q[1, 0])
        self.ax.set_ylim(Q[0, 1], Q[1, 1])
        r = self.P[k, 0]
        self.floor.update((r[0], r[2]))
        fk = self.fk
        span = slice(max(k - int(fk.fps / 2), 0), k + int(fk.fps / 2) + 1)
        for n, path in zip(self.trail_names, self.trails):
            path.update(to_plot(self.P[span, fk.index(n)]))
        lf = self.P[k, fk.index("ltoes"), 1] if "ltoes" in fk.names else float("nan")
        rf = self.P[k, fk.index("rtoes"), 1] if "rtoes" in fk.names else float("nan")
        u = self.units
        self.readout_text = (f"frame {fk.frame_numbers[k]} &nbsp; t = {k / fk.fps:.3f} s &nbsp; "
                             f"root height {r[1]:.3f} {u} &nbsp; toe tips: left {lf:.3f} {u}, right {rf:.3f} {u}")

    def animation(self, frames=None, title=None, size=(6.0, 5.4)):
        """The player's view as an animation, for pages without a live kernel.

        The same camera, window following the root, floor grid and toe-tip trails (half
        a second either side), drawn by :func:`kinlab.plotting.animate_skeleton`; show it
        with ``IPython.display.Image(data=kp.animation_png(anim), format="png")``.

        Parameters
        ----------
        frames : sequence of int, optional
            Frame ordinals (default every 8th frame of the clip).
        title : str, optional
            Above the grid spacing, which is always shown (the axes have no tick labels).
        size : (w, h) in inches
            Figure size.

        Returns
        -------
        matplotlib.animation.FuncAnimation
            The animation (see :func:`kinlab.plotting.animate_skeleton`).
        """
        frames = range(0, self.num_frames, 8) if frames is None else frames
        return animate_skeleton(self.fk, frames=frames, scale=self.scale, size=size, units=self.units,
                                trails=self.trail_names, follow=self.half, view=self.view, ticks=False,
                                spacing=self.spacing, trail_window=0.5,
                                title=(f"{title}\n" if title else "") + f"floor grid {self.spacing:g} {self.units}")

    def widget(self):
        """The explorer's layout with the play button above it.

        Returns
        -------
        ipywidgets.VBox
            The layout of :meth:`Explorer.widget`, the play button first.
        """
        fresh = self._box is None
        box = super().widget()
        if fresh:
            box.children = (w.HBox([self.play]),) + tuple(box.children)
        return box


class TwoLinkIKExplorer(BlittedExplorer):
    """Drag a target; a two-link arm reaches it by analytic IK (:func:`kinlab.ik.two_link`).

    Controls: target x and y, and the elbow solution (down or up). The reachable ring is
    shaded; a target outside it is clamped to the nearest reachable point, drawn dashed,
    and the read-out says so.

    Parameters
    ----------
    l1, l2 : float
        Upper arm and forearm lengths (notebook 01's arm: 2.0 and 1.5).
    target : (x, y)
        Initial target.
    lim : float
        Half-width of the view.
    size : (w, h) in inches
        Figure size.
    """

    def __init__(self, l1=2.0, l2=1.5, target=(2.0, 1.5), lim=4.0, size=(5.2, 5.2)):
        self.l1, self.l2 = float(l1), float(l2)
        fig = widget_figure(size)
        ax = fig.add_subplot()
        setup_plane(ax, lim, title=f"Two-link IK, l1 = {self.l1:g}, l2 = {self.l2:g}")
        draw_reach(ax, self.l1, self.l2)
        start = planar_chain_points([self.l1, self.l2], [0.0, 0.0])
        self.other = draw_chain(ax, start, color=COLORS["grey"], lw=3, alpha=0.5, ls="--", end=False,
                                label="other solution")
        self.arm = draw_chain(ax, start, color=COLORS["blue"], label="arm")
        self.target = draw_target(ax, target)
        ax.legend(loc="lower left", fontsize=10)
        for axis in (ax.xaxis, ax.yaxis):  # five labelled ticks per axis: each label costs a redraw
            axis.set_major_locator(MultipleLocator(_nice(lim / 2)))
        controls = {
            "x": float_slider("target x", target[0], -lim, lim, 0.05),
            "y": float_slider("target y", target[1], -lim, lim, 0.05),
            "elbow": w.ToggleButtons(options=["down", "up"], value="down", description="elbow"),
        }
        self.init_blit([*self.other.artists(), *self.arm.artists(), *self.target.artists()])  # drawn in this order
        super().__init__(fig, controls, columns=3)
        freeze_layout(fig)

    def update(self, x=2.0, y=1.5, elbow="down"):
        """Solve for a target and move the arm, the other solution and the target marker.

        Parameters
        ----------
        x, y : float
            The target (the shoulder is at the origin).
        elbow : {"down", "up"}
            The solution drawn as the arm; the other is drawn dashed.
        """
        sol = two_link([x, y], self.l1, self.l2, warn=False)
        L = [self.l1, self.l2]
        mine = sol.solution(elbow)
        other = sol.solution("up" if elbow == "down" else "down")
        self.arm.update(planar_chain_points(L, mine))
        self.other.update(planar_chain_points(L, other))
        self.target.update((x, y), sol.target)
        u, v = np.degrees(mine)
        status = ("reachable" if bool(sol.reachable) else
                  f"<b>out of reach</b>: clamped to the nearest reachable point ({float(sol.clamp_distance):.2f} away)")
        self.readout_text = (f"shoulder u = {u:.1f}°, elbow v = {v:.1f}° (elbow {elbow}) &nbsp; "
                             f"distance {np.hypot(x, y):.2f} &nbsp; {status}")
