"""Drawing a hierarchy as a tree: transform trees (notebook 01) and skeletons (03)."""

from __future__ import annotations

from typing import Mapping, Optional, Sequence

from matplotlib.patches import Patch

from .style import COLORS

__all__ = ["tree_layout", "draw_tree", "draw_hierarchy", "NODE_STYLES"]

#: Box styles by node kind: inner nodes are transforms, leaves primitives (the lecture's tree).
NODE_STYLES = {
    "transform": dict(boxstyle="round,pad=0.35", fc="#dcecf7", ec=COLORS["blue"], lw=1.5),
    "primitive": dict(boxstyle="square,pad=0.35", fc="#fbe6c7", ec=COLORS["orange"], lw=1.5),
    "joint": dict(boxstyle="round,pad=0.3", fc="#e3f4ec", ec=COLORS["green"], lw=1.3),
    None: dict(boxstyle="round,pad=0.3", fc="white", ec=COLORS["grey"], lw=1.2),
}


def tree_layout(root: str, children: Mapping[str, Sequence[str]]):
    """Positions ``{node: (x, depth)}``: leaves one unit apart, parents centred over children.

    Parameters
    ----------
    root : str
        The root node.
    children : mapping of str to sequence of str
        The children of each node, in drawing order (left to right); leaves may be
        missing from it.

    Returns
    -------
    dict of str to tuple of (float, int)
        ``(x, depth)`` of every node reachable from ``root``: leaves at ``x = 0, 1, 2, ...``
        in depth-first order, the root at depth 0.
    """
    pos = {}
    next_x = [0.0]

    def place(n, d):
        """Place node ``n`` at depth ``d`` after its subtree (post-order), into ``pos``.

        Parameters
        ----------
        n : str
            The node.
        d : int
            Its depth.
        """
        kids = list(children.get(n, ()))
        if not kids:
            pos[n] = (next_x[0], d)
            next_x[0] += 1.0
            return
        for k in kids:
            place(k, d + 1)
        pos[n] = ((pos[kids[0]][0] + pos[kids[-1]][0]) / 2.0, d)

    place(root, 0)
    return pos


def draw_tree(ax, root: str, children: Mapping[str, Sequence[str]], labels: Optional[Mapping[str, str]] = None,
              kinds: Optional[Mapping[str, str]] = None, fontsize=12, edge_labels: Optional[Mapping[str, str]] = None,
              x_gap=1.0, y_gap=1.0):
    """Draw a tree top-down (root at the top) and return the node positions.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes to draw into (its axis is turned off and its limits fit the tree).
    root : str
        The root node.
    children : mapping of str to sequence of str
        The children of each node, left to right.
    labels : mapping of str to str, optional
        Text of each node's box (defaults to the node name).
    kinds : mapping of str to str, optional
        Box style of each node: ``"transform"``, ``"primitive"``, ``"joint"`` or ``None``
        (see :data:`NODE_STYLES`).
    fontsize : float
        Font size of the node labels (edge labels are 2 pt smaller).
    edge_labels : mapping of str to str, optional
        Text written on the edge from each child's parent, by child.
    x_gap, y_gap : float
        Horizontal distance between neighbouring leaves, vertical distance between levels.

    Returns
    -------
    dict of str to tuple of (float, float)
        ``{node: (x, y)}``, the positions of the boxes in data coordinates (``y = -depth
        * y_gap``).
    """
    pos = tree_layout(root, children)
    labels = labels or {}
    kinds = kinds or {}
    P = {n: (x * x_gap, -d * y_gap) for n, (x, d) in pos.items()}
    for n, kids in children.items():
        for k in kids:
            (x0, y0), (x1, y1) = P[n], P[k]
            ax.plot([x0, x1], [y0, y1], color=COLORS["grey"], lw=1.5, zorder=1)
            if edge_labels and k in edge_labels:
                ax.text((x0 + x1) / 2, (y0 + y1) / 2, edge_labels[k], fontsize=fontsize - 2,
                        ha="center", va="center", color=COLORS["grey"],
                        bbox=dict(fc="white", ec="none", pad=0.5), zorder=2)
    for n, (x, y) in P.items():
        ax.text(x, y, labels.get(n, n), ha="center", va="center", fontsize=fontsize,
                bbox=NODE_STYLES.get(kinds.get(n), NODE_STYLES[None]), zorder=3)
    xs = [p[0] for p in P.values()]
    ys = [p[1] for p in P.values()]
    ax.set_xlim(min(xs) - 0.8 * x_gap, max(xs) + 0.8 * x_gap)
    ax.set_ylim(min(ys) - 0.6 * y_gap, max(ys) + 0.6 * y_gap)
    ax.set_axis_off()
    return P


def draw_hierarchy(ax, node, labels: Optional[Mapping[str, str]] = None, legend: bool = True, **kwargs):
    """Draw a transform tree (:class:`kinlab.hierarchy.Node`) with :func:`draw_tree`.

    Transforms are rounded blue boxes, primitives square orange boxes, explained by a
    legend when ``legend``. Each node is labelled with its ``label`` (or its name).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes to draw into.
    node : kinlab.hierarchy.Node
        The root of the tree.
    labels : mapping of str to str, optional
        Labels that replace the nodes' own.
    legend : bool
        Explain the two box styles in a legend (lower left).
    **kwargs
        Passed to :func:`draw_tree` (``fontsize``, ``edge_labels``, ``x_gap``, ``y_gap``).

    Returns
    -------
    dict of str to tuple of (float, float)
        ``{node name: (x, y)}``, the positions of the boxes in data coordinates.
    """
    lab = {n.name: (n.label or n.name) for n, _ in node.walk()}
    lab.update(labels or {})
    kinds = {n.name: n.kind for n, _ in node.walk()}
    pos = draw_tree(ax, node.name, node.children_map(), labels=lab, kinds=kinds, **kwargs)
    if legend:
        handles = [Patch(fc=NODE_STYLES[k]["fc"], ec=NODE_STYLES[k]["ec"], label=text)
                   for k, text in [("transform", "transformation (inner node)"),
                                   ("primitive", "geometric primitive (leaf)")]]
        ax.legend(handles=handles, loc="lower left", fontsize=11, frameon=False)
    return pos
