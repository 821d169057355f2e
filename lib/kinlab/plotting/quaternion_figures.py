"""Figures of notebooks 07-09: the slerp sphere views, the double cover, the Jacobians of
the rotation parameterisations, interpolation profiles.

Conventions as everywhere: quaternions ``[s, x, y, z]``, column vectors, angles in
radians in the arguments and in degrees on the axes (``"angle [deg]"``). Each function
returns ``(fig, axes, ...)`` with what a notebook cell needs to print the figure's
numbers, and leaves ``plt.show()`` to the cell.
"""

from __future__ import annotations

from typing import Mapping

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.lines import Line2D

from .keyframes import draw_interpolation_paths, draw_key_sequence
from .spatial import draw_path, draw_sphere, setup_3d, sphere_path
from .style import AXIS_COLORS, COLORS, METHOD_COLORS, legend_outside, use_style

__all__ = ["slerp_paths_figure", "double_cover_figure", "singular_values_figure", "nlerp_slerp_profiles_figure",
           "keyed_paths_figure", "angular_velocity_figure"]


def slerp_paths_figure(q1, q2, t=0.5, panels=((True, "with the shortest-path flip"), (False, "no flip: the long way")),
                       marker=(1.0, 0.0, 0.0), size=(13.0, 6.4), suptitle=None):
    """The marker paths of lerp, nlerp and slerp between two keys, one 3-D panel per setting
    of the shortest-path flip, each seen face on (:func:`~kinlab.plotting.view_of_path`).

    Parameters
    ----------
    q1, q2 : array_like, shape (4,)
        Unit quaternions ``[s, x, y, z]``, as given (``q2`` may have ``q1 . q2 < 0``).
    t : float
        The current t, drawn as big dots (and named in the legend).
    panels : sequence of tuple of (bool, str)
        ``(shortest, title)`` of each panel: whether to apply the shortest-path flip.
    marker : array_like, shape (3,)
        The point on the object whose paths are drawn (body coordinates).
    size : tuple of 2 float
        Figure size ``(w, h)`` in inches.
    suptitle : str, optional
        A title over the panels.

    Returns
    -------
    fig : matplotlib.figure.Figure
        The pyplot figure, with one legend below the panels.
    axes : list of mpl_toolkits.mplot3d.axes3d.Axes3D
        One 3-D axes per panel.
    artists : list of kinlab.plotting.InterpolationPathsArtist
        ``artists[k]`` is the :class:`~kinlab.plotting.InterpolationPathsArtist` of panel
        ``k`` (``dot``, ``flipped``, ``travel``, ``points``).
    """
    use_style()
    fig = plt.figure(figsize=size)
    axes, arts = [], []
    for k, (shortest, title) in enumerate(panels):
        ax = fig.add_subplot(1, len(panels), k + 1, projection="3d")
        arts.append(draw_interpolation_paths(ax, q1, q2, t=t, shortest=shortest, marker=marker, title=title,
                                             view="path", legend=False))
        axes.append(ax)
    fig.legend(handles=arts[0].legend_handles(t), loc="outside lower center", ncols=5, fontsize=12)
    if suptitle:
        fig.suptitle(suptitle)
    return fig, axes, arts


def double_cover_figure(theta, q_path, R_path, size=(12.0, 4.4)):
    """Rotations about z by ``theta`` from 0 to 720°: two quaternion components and one
    matrix entry against the angle. The matrix is back to I after 360°, the quaternion
    only after 720° (at 360° it is ``-1``).

    Parameters
    ----------
    theta : array_like, shape (N,)
        Rotation angles (rad), drawn in degrees.
    q_path : ndarray, shape (N, 4)
        The quaternions ``Rot(theta, z)``, ``[s, x, y, z]``.
    R_path : ndarray, shape (N, 3, 3)
        Their matrices.
    size : tuple of 2 float
        Figure size ``(w, h)`` in inches.

    Returns
    -------
    fig : matplotlib.figure.Figure
        The pyplot figure.
    ax : matplotlib.axes.Axes
        Its axes.
    """
    use_style()
    fig, ax = plt.subplots(figsize=size)
    deg = np.rad2deg(np.asarray(theta, float))
    ax.plot(deg, q_path[:, 0], color=COLORS["blue"], label=r"quaternion $s = \cos(\theta/2)$")
    ax.plot(deg, q_path[:, 3], color=COLORS["orange"], label=r"quaternion $z = \sin(\theta/2)$")
    ax.plot(deg, R_path[:, 0, 0], color=COLORS["black"], ls="--", label=r"matrix entry $R_{11} = \cos\theta$")
    for x, text in ((360, "one turn: R = I, q = −1"), (720, "two turns: q = 1")):
        ax.axvline(x, color=COLORS["grey"], lw=1.2, ls=":")
        ax.text(x - 6, 1.1, text, ha="right", va="bottom", fontsize=12, color=COLORS["black"])
    ax.set_ylim(-1.1, 1.35)
    ax.set_xticks(np.arange(0, 721, 90))
    ax.set(xlabel=r"rotation angle $\theta$ about z [deg]", ylabel="value",
           title="One turn brings the matrix back, the quaternion only to −q")
    legend_outside(ax, "right")
    return fig, ax


def singular_values_figure(beta, curves: Mapping[str, np.ndarray], colors: Mapping[str, str] = None,
                           lock=90.0, size=(11.0, 4.6), title=None):
    """The smallest singular value of each parameterisation's Jacobian along a path of
    rotations, against the middle Euler angle ``beta`` (degrees).

    A curve that touches 0 is a parameterisation that loses a direction of motion there
    (gimbal lock); one bounded away from 0 keeps full rank.

    Parameters
    ----------
    beta : array_like, shape (N,)
        The middle Euler angle [deg] of each rotation.
    curves : mapping of str to array_like, shape (N,)
        The smallest singular value along the path, by legend label.
    colors : mapping of str to color, optional
        Colour per label (default: purple, blue, green, orange, vermillion in turn).
    lock : float or None
        Where to mark the lock [deg] (a dashed vertical line).
    size : tuple of 2 float
        Figure size ``(w, h)`` in inches.
    title : str, optional
        Title of the axes (default: a question about losing a direction).

    Returns
    -------
    fig : matplotlib.figure.Figure
        The pyplot figure.
    ax : matplotlib.axes.Axes
        Its axes.
    """
    use_style()
    fig, ax = plt.subplots(figsize=size)
    palette = [COLORS[c] for c in ("purple", "blue", "green", "orange", "vermillion")]
    for k, (name, y) in enumerate(curves.items()):
        ax.plot(beta, y, color=(colors or {}).get(name, palette[k % len(palette)]), lw=2.6, label=name)
    if lock is not None:
        ax.axvline(lock, color=COLORS["vermillion"], lw=1.2, ls="--")
        ax.text(lock + 2, 1.75, "gimbal lock of\nthe Euler angles", color=COLORS["vermillion"], fontsize=12,
                va="bottom")
    ax.set_ylim(bottom=0)
    ax.set(xlabel=r"middle Euler angle $\beta$ of the rotation $(0, \beta, 0)$ [deg]",
           ylabel="smallest singular value", title=title or "How close each parameterisation is to losing a direction")
    legend_outside(ax, "right")
    return fig, ax


def nlerp_slerp_profiles_figure(t, angles: Mapping, speeds: Mapping, styles: Mapping = None, size=(13.0, 5.2)):
    """Where the object is and how fast it turns, along t, for nlerp and slerp.

    Parameters
    ----------
    t : array_like, shape (N,)
        The interpolation parameter.
    angles, speeds : mapping of tuple of (str, str) to array_like, shape (N,)
        By ``(method, label)``: angle turned from key 1 (radians, drawn in degrees) and
        angular speed as a multiple of slerp's; ``method`` picks the colour
        (:data:`~kinlab.plotting.METHOD_COLORS`), ``label`` (e.g. "90° rotation") the
        line style.
    styles : mapping of str to str, optional
        Line style per label (default: solid, dashed, dotted, dash-dotted in the order
        the labels first appear in ``angles``).
    size : tuple of 2 float
        Figure size ``(w, h)`` in inches.

    Returns
    -------
    fig : matplotlib.figure.Figure
        The pyplot figure, with one legend below both panels.
    axes : tuple of 2 matplotlib.axes.Axes
        ``(ax_angle, ax_speed)``.
    """
    use_style()
    fig, (ax_a, ax_w) = plt.subplots(1, 2, figsize=size)
    labels = list(dict.fromkeys(lab for _, lab in angles))
    styles = styles or dict(zip(labels, ("-", "--", ":", "-.")))
    for (method, lab), y in angles.items():
        ax_a.plot(t, np.rad2deg(y), color=METHOD_COLORS[method], ls=styles[lab], label=f"{method}, {lab}")
    for (method, lab), y in speeds.items():
        ax_w.plot(t, y, color=METHOD_COLORS[method], ls=styles[lab])
    ax_a.set(xlabel="t", ylabel="angle turned from key 1 [deg]", title="where the object is")
    ax_w.set(xlabel="t", ylabel="angular speed / slerp's", title="how fast it turns (slerp: constant)")
    fig.legend(*ax_a.get_legend_handles_labels(), loc="outside lower center", ncols=4, fontsize=12)
    return fig, (ax_a, ax_w)


def keyed_paths_figure(t, paths_R: Mapping, keys_R, speeds: Mapping, colors: Mapping, styles: Mapping = None,
                       key_times=None, marker=(1.0, 0.0, 0.0), size=(14.0, 6.2)):
    """More than two keys: the marker's path on the sphere (left) and the angular speed
    along t (right) for each method, one legend for both below.

    Parameters
    ----------
    t : array_like, shape (N,)
        The interpolation parameter.
    paths_R : mapping of str to array_like, shape (N, 3, 3)
        Rotation matrices along each method's path, by method name.
    keys_R : array_like, shape (K, 3, 3)
        The keys, drawn as numbered grey points (black is squad's colour).
    speeds : mapping of str to array_like, shape (N,)
        Angular speed of each method, rad per unit t (drawn in degrees).
    colors : mapping of str to color
        Colour per method name.
    styles : mapping of str to str, optional
        Line style per method name (default solid).
    key_times : array_like, shape (K,), optional
        Dotted vertical lines in the speed plot.
    marker : array_like, shape (3,)
        The point on the object whose path is drawn (body coordinates; default the nose, +x).
    size : tuple of 2 float
        Figure size ``(w, h)`` in inches.

    Returns
    -------
    fig : matplotlib.figure.Figure
        The pyplot figure.
    axes : tuple of (mpl_toolkits.mplot3d.axes3d.Axes3D, matplotlib.axes.Axes)
        ``(ax3d, ax_speed)``.
    """
    use_style()
    styles = styles or {}
    fig = plt.figure(figsize=size)
    ax3 = fig.add_subplot(1, 2, 1, projection="3d")
    ax2 = fig.add_subplot(1, 2, 2)
    setup_3d(ax3, lim=1.1, title="the nose (+x) through the keys")
    draw_sphere(ax3, alpha=0.12)
    for name, Rs in paths_R.items():
        draw_path(ax3, sphere_path(Rs, marker), color=colors[name], label=name, head=False, ls=styles.get(name, "-"))
        ax2.plot(t, np.rad2deg(speeds[name]), color=colors[name], ls=styles.get(name, "-"), label=name)
    draw_key_sequence(ax3, keys_R, marker, color=COLORS["grey"])
    for k in (key_times if key_times is not None else []):
        ax2.axvline(k, color=COLORS["grey"], lw=1, ls=":", zorder=0)
    ax2.set(xlabel="t", ylabel="angular speed [deg per unit t]", title="angular speed (dotted lines: the keys)")
    handles = ax2.get_legend_handles_labels()[0] + [
        Line2D([], [], ls="none", marker="o", color=COLORS["grey"], mec="white", ms=10, label="keys (numbered)")]
    fig.legend(handles=handles, loc="outside lower center", ncols=len(handles), fontsize=12)
    return fig, (ax3, ax2)


def angular_velocity_figure(t, omegas: Mapping, key_times=None, size=(13.0, 4.8)):
    """The three world components of the angular velocity along t, one panel per method.

    Parameters
    ----------
    t : array_like, shape (N,)
        The interpolation parameter.
    omegas : mapping of str to array_like, shape (N, 3)
        World angular velocity of each method, rad per unit t (shown in deg).
    key_times : array_like, shape (K,), optional
        Dotted vertical lines at the keys.
    size : tuple of 2 float
        Figure size ``(w, h)`` in inches.

    Returns
    -------
    fig : matplotlib.figure.Figure
        The pyplot figure.
    axes : ndarray of matplotlib.axes.Axes, shape (M,)
        One panel per method (shared y axis).
    """
    use_style()
    fig, axes = plt.subplots(1, len(omegas), figsize=size, sharey=True, squeeze=False)
    axes = axes[0]
    for ax, (name, w) in zip(axes, omegas.items()):
        w = np.rad2deg(np.asarray(w, float))
        for k, lab in enumerate("xyz"):
            ax.plot(t, w[:, k], color=AXIS_COLORS[k], label=rf"$\omega_{lab}$")
        for k in (key_times if key_times is not None else []):
            ax.axvline(k, color=COLORS["grey"], lw=1, ls=":", zorder=0)
        ax.set(xlabel="t", title=f"{name}: angular velocity (world frame)")
    axes[0].set_ylabel("angular velocity [deg per unit t]")
    legend_outside(axes[-1], "right")
    return fig, axes
