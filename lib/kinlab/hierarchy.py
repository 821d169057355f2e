r"""Transform trees: named nodes with local transforms, children and geometry.

The lecture's picture of a hierarchy: **inner nodes are transformations, leaves are
geometric primitives, and a transformation applies to everything under it.** A node's
world transform is the product of the local transforms on the path from the root::

    world(node) = local(root) @ ... @ local(parent) @ local(node)

(column vectors: the node's own local transform acts first on its geometry). One
pre-order traversal computes every world transform, each from its parent's.

A local transform is either

* ``None`` (the identity: a pure grouping node or a primitive),
* a constant homogeneous matrix ``(d+1, d+1)``, or
* a function ``knobs -> (..., d+1, d+1)`` of a mapping of *control knobs* (joint angles,
  positions). Knobs may be stacks (``u`` of shape ``(N,)``, ``T`` of shape ``(N, 2)``):
  every world transform then has shape ``(N, d+1, d+1)``, computed in one traversal
  without a loop over the N poses.

The tree works in 2-D (3x3 matrices) and 3-D (4x4) alike; ``d`` is read from the
matrices or the geometry.

Examples
--------
>>> import numpy as np
>>> from kinlab.transforms import translation, rotation_about_point, rotation_2d
>>> leaf = Node("stick", geometry=[[0.0, 0.0], [1.0, 0.0]])
>>> root = Node("turn", local=lambda k: rotation_about_point(rotation_2d(k["a"]), [0.0, 0.0]),
...             children=[leaf])
>>> root.world_geometry({"a": np.pi / 2})["stick"].round(12)
array([[0., 0.],
       [0., 1.]])
"""

from __future__ import annotations

from typing import Callable, Dict, Iterator, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from ._array import as_float
from .transforms import transform_points

__all__ = ["Node", "chain"]

Local = Union[None, np.ndarray, Callable[[Mapping], np.ndarray]]


class Node:
    """One node of a transform tree.

    Parameters
    ----------
    name : str
        Unique within the tree (world transforms are returned by name).
    local : None, array_like, shape (d+1, d+1), or callable, optional
        The node's transform relative to its parent: ``None`` for the identity
        (default), a constant 3x3 (2-D) or 4x4 (3-D) homogeneous matrix, or
        ``local(knobs) -> (..., d+1, d+1)``, called with the knobs mapping.
    children : sequence of Node, optional
        The child nodes, appended in order (as :meth:`add`).
    geometry : array_like, shape (n, d), optional
        Points of a primitive in the node's own coordinates (a polygon, a polyline),
        ``d`` 2 or 3.
    label : str, optional
        Text for drawings (matplotlib mathtext allowed); defaults to ``name``.

    Raises
    ------
    ValueError
        If ``name`` is not a non-empty string, a constant ``local`` is not a 3x3 or
        4x4 matrix, or ``geometry`` is not of shape ``(n, 2)`` or ``(n, 3)``.
    TypeError
        If a child is not a :class:`Node`.
    """

    def __init__(self, name: str, local: Local = None, children: Sequence["Node"] = (),
                 geometry=None, label: Optional[str] = None):
        if not isinstance(name, str) or not name:
            raise ValueError(f"a node needs a non-empty string name, got {name!r}")
        self.name = name
        if local is not None and not callable(local):
            local = as_float(local)
            if local.ndim < 2 or local.shape[-1] != local.shape[-2] or local.shape[-1] not in (3, 4):
                raise ValueError(f"node {name!r}: a constant local transform must be a 3x3 or 4x4 "
                                 f"homogeneous matrix, got shape {local.shape}")
        self.local = local
        self.children: List[Node] = []
        for c in children:
            self.add(c)
        if geometry is not None:
            geometry = as_float(geometry)
            if geometry.ndim != 2 or geometry.shape[-1] not in (2, 3):
                raise ValueError(f"node {name!r}: geometry must be points of shape (n, 2) or (n, 3), "
                                 f"got {geometry.shape}")
        self.geometry = geometry
        self.label = label

    # -- building -------------------------------------------------------------------
    def add(self, child: "Node") -> "Node":
        """Append ``child`` and return it (so chains read ``a.add(b).add(c)``).

        Parameters
        ----------
        child : Node
            The node to append as the last child (not copied).

        Returns
        -------
        Node
            ``child`` itself.

        Raises
        ------
        TypeError
            If ``child`` is not a :class:`Node`.
        """
        if not isinstance(child, Node):
            raise TypeError(f"children must be Node objects, got {type(child).__name__}")
        self.children.append(child)
        return child

    @property
    def is_leaf(self) -> bool:
        """Whether the node has no children.

        Returns
        -------
        bool
            True for a node without children.
        """
        return not self.children

    @property
    def kind(self) -> str:
        """``"primitive"`` for a leaf carrying geometry, else ``"transform"``.

        Returns
        -------
        str
            ``"primitive"`` or ``"transform"``.
        """
        return "primitive" if self.is_leaf and self.geometry is not None else "transform"

    # -- walking --------------------------------------------------------------------
    def walk(self) -> Iterator[Tuple["Node", Optional["Node"]]]:
        """Pre-order ``(node, parent)`` pairs: every parent before its children.

        Yields
        ------
        node : Node
            This node first, then its subtrees in the order of the children.
        parent : Node or None
            The node's parent (``None`` for this node, the root of the walk).
        """
        stack: List[Tuple[Node, Optional[Node]]] = [(self, None)]
        while stack:
            node, parent = stack.pop()
            yield node, parent
            stack.extend((c, node) for c in reversed(node.children))

    def nodes(self) -> Dict[str, "Node"]:
        """``{name: node}`` in pre-order; raises ``ValueError`` on a repeated name.

        Returns
        -------
        dict of str to Node
            Every node of the subtree, keyed by name, in :meth:`walk` order.

        Raises
        ------
        ValueError
            If two nodes have the same name.
        """
        out: Dict[str, Node] = {}
        for node, _ in self.walk():
            if node.name in out:
                raise ValueError(f"the name {node.name!r} is used by two nodes; names must be unique")
            out[node.name] = node
        return out

    def find(self, name: str) -> "Node":
        """The node called ``name`` (``KeyError`` listing the names when missing).

        Parameters
        ----------
        name : str
            The name of a node of this subtree.

        Returns
        -------
        Node
            That node.

        Raises
        ------
        KeyError
            If there is no such node (the message lists the names).
        ValueError
            If two nodes have the same name.
        """
        found = self.nodes().get(name)
        if found is None:
            raise KeyError(f"no node named {name!r}; the tree has {list(self.nodes())}")
        return found

    def children_map(self) -> Dict[str, List[str]]:
        """``{name: [child names]}`` for every inner node (the input of ``draw_tree``).

        Returns
        -------
        dict of str to list of str
            Each node with children, mapped to its children's names in order; leaves
            are not keys.
        """
        return {n.name: [c.name for c in n.children] for n, _ in self.walk() if n.children}

    def path_to(self, name: str) -> List["Node"]:
        """The nodes from this root down to ``name``, both included.

        Parameters
        ----------
        name : str
            The name of a node of this subtree.

        Returns
        -------
        list of Node
            ``[self, ..., node]``, parents before children.

        Raises
        ------
        KeyError
            If there is no such node.
        ValueError
            If two nodes have the same name.
        """
        parents: Dict[str, Optional[Node]] = {}
        for node, parent in self.walk():
            parents[node.name] = parent
        if name not in parents:
            raise KeyError(f"no node named {name!r}; the tree has {list(parents)}")
        path = [self.find(name)]
        while parents[path[-1].name] is not None:
            path.append(parents[path[-1].name])
        return path[::-1]

    # -- transforms -----------------------------------------------------------------
    def local_matrix(self, knobs: Optional[Mapping] = None):
        """This node's local transform for ``knobs`` (``None`` means the identity).

        Parameters
        ----------
        knobs : mapping, optional
            Passed to a callable ``local`` (default an empty dict); ignored otherwise.

        Returns
        -------
        ndarray, shape (..., d+1, d+1), or None
            ``None`` for the identity, the constant matrix as given, or the result of
            ``local(knobs)`` as float array.

        Raises
        ------
        KeyError
            If ``local`` needs a knob that ``knobs`` lacks (the message names it).
        ValueError
            If ``local(knobs)`` does not return ``(..., 3, 3)`` or ``(..., 4, 4)``.
        """
        if self.local is None or not callable(self.local):
            return self.local
        try:
            M = self.local(knobs if knobs is not None else {})
        except KeyError as exc:
            given = sorted(knobs) if knobs else []
            raise KeyError(f"node {self.name!r} needs the knob {exc.args[0]!r}; knobs given: {given}") from None
        M = as_float(M)
        if M.ndim < 2 or M.shape[-1] != M.shape[-2] or M.shape[-1] not in (3, 4):
            raise ValueError(f"node {self.name!r}: local(knobs) must return (..., 3, 3) or (..., 4, 4), "
                             f"got {M.shape}")
        return M

    def world_transforms(self, knobs: Optional[Mapping] = None) -> Dict[str, np.ndarray]:
        """Every node's world transform, in one pre-order traversal.

        Parameters
        ----------
        knobs : mapping, optional
            Values passed to callable local transforms (stacks allowed).

        Returns
        -------
        dict name -> ndarray, shape (..., d+1, d+1)
            ``world[child] = world[parent] @ local(child)``; the leading dimensions are
            those of the knob stacks (nodes above every knob are not broadcast).

        Raises
        ------
        KeyError
            If a local transform needs a knob that ``knobs`` lacks.
        ValueError
            If two nodes have the same name, 3x3 and 4x4 transforms are mixed, or the
            tree has neither transforms nor geometry (no dimension).
        """
        self.nodes()  # checks that names are unique
        locals_ = {node.name: node.local_matrix(knobs) for node, _ in self.walk()}
        size = self._size(locals_)
        eye = np.eye(size)
        world: Dict[str, np.ndarray] = {}
        for node, parent in self.walk():
            W = eye if parent is None else world[parent.name]
            L = locals_[node.name]
            if L is not None:
                if L.shape[-1] != size:
                    raise ValueError(f"node {node.name!r}: a {L.shape[-1]}x{L.shape[-1]} transform in a "
                                     f"tree of {size}x{size} transforms")
                W = L if parent is None else W @ L
            world[node.name] = W
        return world

    def world_matrix(self, name: str, knobs: Optional[Mapping] = None) -> np.ndarray:
        """The world transform of one node (the product along its path).

        Parameters
        ----------
        name : str
            The name of a node of this subtree.
        knobs : mapping, optional
            Values passed to callable local transforms (stacks allowed).

        Returns
        -------
        ndarray, shape (..., d+1, d+1)
            :func:`chain` of :meth:`path_to` ``(name)``, equal to
            ``world_transforms(knobs)[name]``; on a path of identities with no
            geometry the identity of the tree's dimension, as there.

        Raises
        ------
        KeyError
            If there is no such node, or a knob is missing.
        ValueError
            If the whole tree has neither transforms nor geometry (no dimension).
        """
        path = self.path_to(name)
        if all(n.local_matrix(knobs) is None and n.geometry is None for n in path):
            return self.world_transforms(knobs)[name]       # the dimension comes from the rest of the tree
        return chain(path, knobs)

    def world_geometry(self, knobs: Optional[Mapping] = None) -> Dict[str, np.ndarray]:
        """Geometry of every node that has some, in world coordinates.

        Parameters
        ----------
        knobs : mapping, optional
            Values passed to callable local transforms (stacks allowed).

        Returns
        -------
        dict name -> ndarray, shape (..., n, d)
            Each node's ``geometry`` moved by its world transform; the leading
            dimensions are those of that transform (the knob stacks).

        Raises
        ------
        KeyError, ValueError
            As :meth:`world_transforms`.
        """
        world = self.world_transforms(knobs)
        out = {}
        for node, _ in self.walk():
            if node.geometry is not None:
                W = world[node.name]
                out[node.name] = transform_points(W[..., None, :, :], node.geometry)
        return out

    def _size(self, locals_) -> int:
        for L in locals_.values():
            if L is not None:
                return L.shape[-1]
        for node, _ in self.walk():
            if node.geometry is not None:
                return node.geometry.shape[-1] + 1
        raise ValueError("cannot tell 2-D from 3-D: the tree has no transforms and no geometry")

    # -- showing --------------------------------------------------------------------
    def render(self) -> str:
        """The tree as indented text (one node a line), e.g. for ``print``.

        Returns
        -------
        str
            This node's name, then each descendant under ``├──`` / ``└──`` branches;
            leaves with geometry are marked ``[primitive]``.
        """
        lines: List[str] = []

        def visit(node, prefix, last, top):
            """Append the lines of ``node``'s subtree to ``lines``.

            Parameters
            ----------
            node : Node
                The subtree's root.
            prefix : str
                The indentation (with the parents' branch lines) of ``node``'s line.
            last : bool
                Whether ``node`` is its parent's last child (``└──`` rather than ``├──``).
            top : bool
                Whether ``node`` is the root of the rendering (no branch, no prefix).
            """
            text = node.name + (" [primitive]" if node.kind == "primitive" else "")
            lines.append(text if top else prefix + ("└── " if last else "├── ") + text)
            ext = "" if top else prefix + ("    " if last else "│   ")
            for i, c in enumerate(node.children):
                visit(c, ext, i == len(node.children) - 1, False)

        visit(self, "", True, True)
        return "\n".join(lines)

    def __repr__(self):
        return f"Node({self.name!r}, children={[c.name for c in self.children]})"


def chain(nodes: Sequence[Node], knobs: Optional[Mapping] = None) -> np.ndarray:
    """The product ``local(n0) @ local(n1) @ ...`` of the local transforms of ``nodes``.

    Identity locals are skipped; raises ``ValueError`` when every local is the identity
    and no geometry tells the dimension.

    Parameters
    ----------
    nodes : sequence of Node
        The nodes, outermost first (e.g. :meth:`Node.path_to`); they need not be a path
        of one tree.
    knobs : mapping, optional
        Values passed to callable local transforms (stacks allowed).

    Returns
    -------
    ndarray, shape (..., d+1, d+1)
        The product; ``eye(d+1)`` when every local is the identity, ``d`` taken from
        the geometry of the last such node that has some.

    Raises
    ------
    KeyError
        If a local transform needs a knob that ``knobs`` lacks.
    ValueError
        If every local is the identity and no node has geometry.
    """
    out = None
    size = None
    for n in nodes:
        L = n.local_matrix(knobs)
        if L is None:
            if n.geometry is not None:
                size = n.geometry.shape[-1] + 1
            continue
        out = L if out is None else out @ L
    if out is None:
        if size is None:
            raise ValueError("every transform on the path is the identity and no geometry gives the dimension")
        return np.eye(size)
    return out
