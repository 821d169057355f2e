r"""Forward kinematics of whole clips, vectorised over frames, and re-rooting.

The formulas (``shared/mocap/CONVENTIONS.md`` section 6; column vectors, y up):

* the bone's local frame ``C_b`` from ``axis ax ay az XYZ``: ``C = R_z(az) R_y(ay) R_x(ax)``;
* the AMC rotation ``M_b`` with the first dof token applied first
  (``dof rx ry rz``: ``M = R_z(rz) R_y(ry) R_x(rx)``; missing rotations are 0);
* the root: ``G_root = O M_root`` (``O`` from ``orientation``, the identity in CMU files;
  ``order TX TY TZ RX RY RZ`` gives ``M_root = R_z R_y R_x``) at ``position + (TX, TY, TZ)``;
* every other bone: :math:`G_b = G_{parent}\, C_b M_b C_b^{-1}` and
  :math:`e_b = e_{parent} + G_b\,(L_b\, d_b)`, with ``e_root`` the root position.

``G_b`` is the bone's global rotation: it takes the rest-pose (world) direction of
anything fixed to the bone to its direction in the frame. ``e_b`` is the bone's END point.

The loop runs over bones only; every step is a few NumPy operations on all frames at once.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Dict, Optional, Tuple

import numpy as np

from ..rotations import matrix_from_euler
from ..transforms import rotation_y
from .skeleton import ROTATION_DOFS, TRANSLATION_DOFS, Motion, Skeleton, euler_seq

__all__ = [
    "FKResult",
    "forward_kinematics",
    "root_transform",
    "root_layout",
    "forward_kinematics_rerooted",
    "rerooted_hierarchy",
    "rest_pose",
    "axis_matrix",
    "local_rotations",
]

_AX = "xyz"


def axis_matrix(angles, order="XYZ", degrees=True) -> np.ndarray:
    """``C`` of an ASF ``axis`` line: the rotations in ``order``, the first applied first.

    ``axis_matrix((ax, ay, az), "XYZ") == R_z(az) @ R_y(ay) @ R_x(ax)``.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        The ``axis`` angles ``(ax, ay, az)``, indexed by axis x, y, z whatever the
        order (not in the order's sequence).
    order : str, optional
        The ASF order token, a permutation of ``"XYZ"`` in upper case (default
        ``"XYZ"``); its first letter is applied first.
    degrees : bool, optional
        Whether ``angles`` are degrees (default) or radians.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        The rotation matrices ``C`` (acting on column vectors).
    """
    a = np.asarray(angles, dtype=np.float64)
    perm = [_AX.index(c) for c in order.lower()]
    return matrix_from_euler(a[..., perm], euler_seq(order), degrees=degrees)


def _axis_matrices(skeleton: Skeleton, names) -> Dict[str, np.ndarray]:
    """``C_b`` of the given bones, one matrix_from_euler call per axis order."""
    groups: Dict[str, list] = {}
    for n in names:
        groups.setdefault(skeleton.bones[n].axis_order, []).append(n)
    out = {}
    for order, members in groups.items():
        C = axis_matrix(np.array([skeleton.bones[n].axis for n in members]), order, skeleton.degrees)
        out.update(zip(members, C))
    return out


def _rotation_layout(tokens) -> Tuple[str, list]:
    """An Euler sequence and the source column (or None for 0) of each of its 3 angles.

    Rotation tokens in x < y < z order (``rx rz``, ``ry``, ...) pad to ``"xyz"``; other
    orders keep their order (``rz rx`` -> ``"zyx"`` with the missing y in the middle).
    """
    axes = [t[-1] for t in tokens]
    if axes == sorted(axes):
        return "xyz", [axes.index(c) if c in axes else None for c in _AX]
    if len(axes) == 3:
        return "".join(axes), [0, 1, 2]
    if len(axes) == 2:
        missing = next(c for c in _AX if c not in axes)
        return axes[0] + missing + axes[1], [0, None, 1]
    raise AssertionError(tokens)  # pragma: no cover - one token is always sorted


def _sincos(angles, degrees):
    r"""Sines and cosines of an array with one transcendental call instead of two.

    With :math:`t = \tan(a/2)`: :math:`\sin a = 2t/(1+t^2)`, :math:`\cos a = (1-t^2)/(1+t^2)`,
    exact to round-off for every angle (at :math:`a = \pm\pi`, :math:`t \approx 10^{16}`
    and the formulas give 0 and -1). NumPy's float64 ``sin`` and ``cos`` are scalar libm
    calls on many CPUs, so this halves the largest cost of clip-wide FK.

    :func:`_sincos_textbook` is the plain ``sin a, cos a`` it stands for; the tests check
    that the two agree to round-off.
    """
    t = np.multiply(angles, (np.pi / 360.0) if degrees else 0.5)
    np.tan(t, out=t)
    c = t * t                 # two arrays only, as np.sin and np.cos would need
    t *= 2.0
    c += 1.0
    t /= c                    # sin a = 2t / (1 + t^2)
    np.divide(2.0, c, out=c)
    c -= 1.0                  # cos a = 2 / (1 + t^2) - 1 = (1 - t^2) / (1 + t^2)
    return t, c


def _sincos_textbook(angles, degrees):
    """``sin a, cos a``, plainly: the reference for :func:`_sincos`."""
    a = np.deg2rad(angles) if degrees else np.asarray(angles, dtype=np.float64)
    return np.sin(a), np.cos(a)


def _check_motion(skeleton: Skeleton, motion: Motion):
    if not isinstance(motion, Motion):
        raise TypeError(f"motion must be a Motion (from read_amc), got {type(motion).__name__}")
    for n in skeleton.dof_bones:
        a = motion.channels.get(n)
        if a is None or a.shape[1:] != (len(skeleton.bones[n].dof),):
            raise ValueError(f"the motion does not fit the skeleton: bone {n!r} needs {len(skeleton.bones[n].dof)} "
                             f"channels ({' '.join(skeleton.bones[n].dof)})")
        bad = [d for d in skeleton.bones[n].dof if d in TRANSLATION_DOFS] if n != "root" else []
        if bad:
            raise ValueError(f"bone {n!r} has the translation dof {bad[0]!r}; forward_kinematics supports "
                             "rotation dofs (rx ry rz) only, as used by every CMU file")


def _bone_rotations(skeleton: Skeleton, motion: Motion, names) -> Dict[str, np.ndarray]:
    """``M_b (F, 3, 3)`` for the given bones, one matrix_from_euler call per Euler sequence."""
    F = motion.num_frames
    groups: Dict[str, list] = {}
    for n in names:
        dof = skeleton.bones[n].dof
        rot = [(i, d) for i, d in enumerate(dof) if d in ROTATION_DOFS]
        if not rot:
            continue
        seq, src = _rotation_layout([d for _, d in rot])
        groups.setdefault(seq, []).append((n, [None if s is None else rot[s][0] for s in src]))
    out = {}
    for seq, members in groups.items():
        ang = np.zeros((len(members), F, 3))
        for k, (n, cols) in enumerate(members):
            ch = motion.channels[n]
            for j, c in enumerate(cols):
                if c is not None:
                    ang[k, :, j] = ch[:, c]
        M = matrix_from_euler(ang, seq, degrees=motion.degrees)
        for k, (n, _) in enumerate(members):
            out[n] = M[k]
    return out


def root_layout(skeleton: Skeleton):
    """The root's rotation sequence and channel columns, as :func:`root_transform` reads them.

    Rotation channels listed in x < y < z order (missing ones allowed) give ``"xyz"``;
    other orders keep their order, a missing axis in the middle.

    Parameters
    ----------
    skeleton : Skeleton
        The skeleton whose ``root.order`` is read.

    Returns
    -------
    seq : str
        The :func:`kinlab.rotations.matrix_from_euler` sequence of the root rotation
        (fixed axes, the first listed applied first; CMU ``order TX TY TZ RX RY RZ``:
        ``"xyz"``, ``M = R_z(RZ) R_y(RY) R_x(RX)``).
    rot_cols : list of int or None
        For each of the three angles of ``seq``, its column in the AMC root channels
        (``None`` for a rotation the root does not have: that angle is 0).
    trans_cols : dict
        ``{"TX": column, ...}`` for the translation channels the root has.
    """
    rot = [(i, t.lower()) for i, t in enumerate(skeleton.root.order) if t[0] == "R"]
    trans = {t: i for i, t in enumerate(skeleton.root.order) if t[0] == "T"}
    if not rot:
        return "xyz", [None, None, None], trans
    seq, src = _rotation_layout([d for _, d in rot])
    return seq, [None if s is None else rot[s][0] for s in src], trans


def root_transform(skeleton: Skeleton, motion: Motion):
    """World position ``(F, 3)`` and rotation ``G_root (F, 3, 3)`` of the root of every frame.

    The channels are read in the ASF root's ``order`` (:func:`root_layout`):
    ``position + (TX, TY, TZ)`` and ``G = O M`` with ``O`` from ``orientation`` (the
    identity in CMU files) and ``M`` the Euler angles, the first listed applied first
    (CMU: ``M = R_z(RZ) R_y(RY) R_x(RX)``, kinlab's ``"xyz"``).

    Parameters
    ----------
    skeleton : Skeleton
        The skeleton (its ``root`` section and angle unit).
    motion : Motion
        Its root channels, ``(F, n)``, must fit ``skeleton``.

    Returns
    -------
    position : ndarray, shape (F, 3)
        World position of the root in each frame, raw ASF length units.
    rotation : ndarray, shape (F, 3, 3)
        Global rotation ``G_root`` of each frame (column vectors).

    Raises
    ------
    TypeError
        If ``motion`` is not a :class:`~kinlab.mocap.Motion`.
    ValueError
        If the motion's channels do not fit the skeleton, or a bone has a translation
        dof (as :func:`forward_kinematics`).
    """
    _check_motion(skeleton, motion)
    F = motion.num_frames
    rt = skeleton.root
    ch = motion.channels["root"]
    pos = np.broadcast_to(rt.position, (F, 3)).copy()
    seq, cols, trans = root_layout(skeleton)
    for t, i in trans.items():
        pos[:, _AX.index(t[1].lower())] += ch[:, i]
    if any(c is not None for c in cols):
        ang = np.zeros((F, 3))
        for j, c in enumerate(cols):
            if c is not None:
                ang[:, j] = ch[:, c]
        G = matrix_from_euler(ang, seq, degrees=motion.degrees)
    else:
        G = np.broadcast_to(np.eye(3), (F, 3, 3)).copy()
    if np.any(rt.orientation != 0):
        O = axis_matrix(rt.orientation, rt.axis, skeleton.degrees)
        G = np.matmul(O, G)
    return pos, G


def _given_root(root, F):
    """Validate an explicit ``root=(position, rotation)`` for :func:`forward_kinematics`."""
    try:
        pos, G = root
    except (TypeError, ValueError):
        raise TypeError("root must be a pair (position (F, 3), rotation (F, 3, 3))") from None
    pos = np.asarray(pos, dtype=np.float64)
    G = np.asarray(G, dtype=np.float64)
    if pos.shape != (F, 3) or G.shape != (F, 3, 3):
        raise ValueError(f"root must be (position, rotation) of shapes ({F}, 3) and ({F}, 3, 3) for this "
                         f"{F}-frame motion, got {pos.shape} and {G.shape}")
    if not (np.all(np.isfinite(pos)) and np.all(np.isfinite(G))):
        raise ValueError("the root position or rotation holds NaN or infinity")
    return pos, G


class FKResult(Mapping):
    """Joint positions and global rotations of a clip (what :func:`forward_kinematics` returns).

    A mapping from ``"root"`` and each bone name to an ``(F, 3)`` array: the root's
    position and each bone's END point.

    Parameters
    ----------
    skeleton : Skeleton
        The skeleton the joints belong to.
    joint_positions : ndarray, shape (J, F, 3)
        Root position and bone end points, joints in ``skeleton.bone_names`` order (kept
        as is, not copied; ``fk[name]`` is ``joint_positions[j]``).
    joint_rotations : ndarray, shape (J, F, 3, 3)
        Global rotation of each joint, same order (kept as is, not copied).
    frame_numbers : array_like of int, shape (F,), optional
        The frame numbers (default ``1 .. F``).
    fps : float, optional
        Frames per second (default 120).

    Attributes
    ----------
    names : tuple of str
        ``skeleton.bone_names`` (root first, parents before children).
    positions : ndarray, shape (F, J, 3)
        All joints, in ``names`` order (``positions[k]`` is one frame's stick figure); a
        view of ``joint_positions``.
    rotations : dict name -> ndarray, shape (F, 3, 3)
        Global rotation ``G`` of each bone (``"root"`` included); possibly strided views
        of one array (use ``np.ascontiguousarray`` if you need contiguous memory).
    parents : tuple of int
        Index of each joint's parent in ``names`` (-1 for the root): the stick figure's
        segments are ``positions[:, parents[j]] -> positions[:, j]``.
    skeleton, frame_numbers, fps
        From the skeleton and motion.
    """

    def __init__(self, skeleton: Skeleton, joint_positions: np.ndarray, joint_rotations: np.ndarray,
                 frame_numbers=None, fps: float = 120.0):
        self.skeleton = skeleton
        self.names = skeleton.bone_names
        self._index = {n: j for j, n in enumerate(self.names)}
        self._P = joint_positions   # (J, F, 3), each joint contiguous
        self._G = joint_rotations   # (J, F, 3, 3)
        self.positions = np.swapaxes(self._P, 0, 1)
        self.rotations = {n: self._G[j] for j, n in enumerate(self.names)}
        self.parents = tuple(-1 if n == "root" else self._index[skeleton.parent(n)] for n in self.names)
        F = joint_positions.shape[1]
        self.frame_numbers = np.arange(1, F + 1) if frame_numbers is None else np.asarray(frame_numbers)
        self.fps = float(fps)

    def __getitem__(self, name):
        try:
            return self._P[self._index[name]]
        except KeyError:
            raise KeyError(f"no joint {name!r}; joints are 'root' and the bone names") from None

    def __iter__(self):
        return iter(self.names)

    def __len__(self):
        return len(self.names)

    @property
    def num_frames(self) -> int:
        """The number of frames ``F``.

        Returns
        -------
        int
            The F axis length of the joint arrays.
        """
        return self._P.shape[1]

    def index(self, name: str) -> int:
        """Position of ``name`` in ``names`` (the J axis of ``positions``).

        Parameters
        ----------
        name : str
            ``"root"`` or a bone name.

        Returns
        -------
        int
            The joint index ``j``, so that ``positions[:, j]`` is ``self[name]``.

        Raises
        ------
        KeyError
            If ``name`` is not a joint.
        """
        return self._index[name]

    def frame(self, k: int) -> np.ndarray:
        """The ``(J, 3)`` joint positions of frame ordinal ``k`` (0-based).

        Parameters
        ----------
        k : int
            Frame index (0-based, negative counts from the end), not an AMC frame number.

        Returns
        -------
        ndarray, shape (J, 3)
            The joints of that frame in ``names`` order (a view, not a copy).
        """
        return self._P[:, k]

    def moved(self, angle, offset=(0.0, 0.0)) -> "FKResult":
        r"""The same motion moved rigidly on the floor: turned about +y, then shifted.

        Every joint :math:`p \mapsto R_y(\text{angle})\,p + (\Delta x, 0, \Delta z)` and
        every rotation :math:`G \mapsto R_y(\text{angle})\,G` (the turn is about the
        world's vertical axis through the origin). What a distance between poses must not
        notice.

        Parameters
        ----------
        angle : float
            Radians, about +y.
        offset : array_like, shape (2,), optional
            ``(dx, dz)`` on the floor, raw length units (default no shift).

        Returns
        -------
        FKResult
            A new result (new arrays) with the same skeleton, frame numbers and fps.

        Raises
        ------
        ValueError
            If ``offset`` does not have shape ``(2,)``.
        """
        d = np.asarray(offset, dtype=np.float64)
        if d.shape != (2,):
            raise ValueError(f"offset must be a floor shift (dx, dz), got shape {d.shape}")
        Ry = rotation_y(float(angle))
        P = np.einsum("ij,nfj->nfi", Ry, self._P) + np.array([d[0], 0.0, d[1]])
        G = np.matmul(Ry, self._G)
        return FKResult(self.skeleton, np.ascontiguousarray(P), G, self.frame_numbers, self.fps)

    def __repr__(self):
        return f"FKResult({len(self.names)} joints x {self.num_frames} frames)"


def forward_kinematics(skeleton: Skeleton, motion: Motion, root=None) -> FKResult:
    """Joint positions and global rotations of every frame of a clip.

    Parameters
    ----------
    skeleton : Skeleton
        The skeleton: bone directions, lengths, axes, hierarchy.
    motion : Motion
        Its channels must fit ``skeleton`` (usually ``motion.skeleton is skeleton``);
        bones may have rotation dofs only.
    root : (position, rotation), optional
        World position ``(F, 3)`` and rotation ``(F, 3, 3)`` of the root to use instead
        of the root channels (for example a re-animated root before it is written back as
        AMC angles). By default they come from :func:`root_transform`.

    Returns
    -------
    FKResult
        ``fk["root"]`` the root position ``(F, 3)``; ``fk[name]`` the END point of each
        bone ``(F, 3)``; ``fk.rotations[name]`` its global rotation ``(F, 3, 3)``. Raw
        ASF length units (multiply by :data:`~kinlab.mocap.CMU_METRES_PER_UNIT` for metres).

    Raises
    ------
    TypeError
        If ``motion`` is not a :class:`~kinlab.mocap.Motion`, or ``root`` is not a pair.
    ValueError
        If the motion's channels do not fit the skeleton, a bone has a translation dof
        (``tx ty tz l``), or ``root`` has the wrong shapes or non-finite values.

    Notes
    -----
    The loop runs over bones; each step is a handful of NumPy operations on all frames
    at once. Two choices make it fast (about 2 microseconds per frame for a CMU skeleton,
    some 100 times a frame-by-frame loop):

    * the matrices are stored by columns, each column of every frame in one contiguous
      block, so that ``G_parent @ C`` and ``@ C^-1`` are single small matrix products;
    * ``M_b`` is never built: ``(G_parent C) M_b`` applies ``M_b``'s elementary rotations
      (``R_z(rz) R_y(ry) R_x(rx)`` for ``dof rx ry rz``) one by one, each of which mixes
      just two columns, and only the dofs the bone has cost anything. The sines and
      cosines of all channels are computed in one call each.

    :func:`local_rotations` builds the same ``C M C^-1`` with
    :func:`kinlab.rotations.matrix_from_euler`; the tests check both against each other,
    against the reference positions and against a frame-by-frame loop.
    """
    _check_motion(skeleton, motion)
    names = skeleton.bone_names
    F = motion.num_frames
    J = len(names)
    X = np.empty((J, 3, 3, F))   # X[j, c, r, f] = G_j[f][r, c]: column c of every frame, contiguous
    P = np.empty((J, F, 3))      # the end points, in the layout FKResult hands out
    pos0, G0 = root_transform(skeleton, motion) if root is None else _given_root(root, F)
    X[0] = G0.transpose(2, 1, 0)
    P[0] = pos0
    plan, channels = [], []
    for n in names[1:]:
        dofs = []
        for i, d in enumerate(skeleton.bones[n].dof):   # rotation dofs only (checked above)
            dofs.append((_AX.index(d[1]), len(channels)))
            channels.append(motion.channels[n][:, i])
        plan.append(dofs)
    ang = np.array(channels).reshape(len(channels), F)
    sin, cos = _sincos(ang, motion.degrees)
    Cs = _axis_matrices(skeleton, [n for n, dofs in zip(names[1:], plan) if dofs])
    index = {n: j for j, n in enumerate(names)}
    F3 = 3 * F
    Y = np.empty((3, 3, F))          # scratch, reused for every bone (no allocation in the loop)
    t1, t2, off = np.empty((3, 3, F))
    for j in range(1, J):
        n = names[j]
        p = index[skeleton.parent(n)]
        dofs = plan[j - 1]
        if not dofs:            # no rotation dof: C I C^-1 = I, G = G_parent
            X[j] = X[p]
        else:
            C = Cs[n]
            np.matmul(C.T, X[p].reshape(3, F3), out=Y.reshape(3, F3))   # columns of G_parent C
            for axis, v in reversed(dofs):                               # ... times M = R_last ... R_first
                i, k = (axis + 1) % 3, (axis + 2) % 3                    # R_axis mixes columns i and k
                a, b = Y[i], Y[k]                                        # views: updated in place
                c, s = cos[v], sin[v]
                np.multiply(a, s, out=t1)                                # a s
                a *= c
                a += np.multiply(b, s, out=t2)                           # a' = a c + b s
                b *= c
                b -= t1                                                  # b' = b c - a s
            np.matmul(C, Y.reshape(3, F3), out=X[j].reshape(3, F3))      # ... times C^-1 = C^T
        np.matmul(skeleton.bones[n].offset, X[j].reshape(3, F3), out=off.reshape(F3))
        np.add(P[p], off.T, out=P[j])
    return FKResult(skeleton, P, X.transpose(0, 3, 2, 1), motion.frame_numbers, motion.fps)


def rest_pose(skeleton: Skeleton) -> FKResult:
    """FK of one frame with every channel 0: the ASF's rest pose, root at the origin.

    Parameters
    ----------
    skeleton : Skeleton
        The skeleton (root ``position`` and ``orientation`` are applied, so "at the
        origin" holds for CMU files, whose root offsets are zero).

    Returns
    -------
    FKResult
        One frame (``F = 1``): ``fk[name][0]`` is the rest-pose end point of each bone.
    """
    return forward_kinematics(skeleton, Motion.zeros(skeleton, 1))


def local_rotations(skeleton: Skeleton, motion: Motion) -> Dict[str, Optional[np.ndarray]]:
    """Each bone's rotation relative to its parent, ``L_b = C_b M_b C_b^-1`` ``(F, 3, 3)``.

    ``None`` for bones without rotation dofs (``L = I``); the root is not included.
    ``G_b = G_parent @ L_b``.

    Parameters
    ----------
    skeleton : Skeleton
        The skeleton (bone axes and dofs).
    motion : Motion
        Its channels must fit ``skeleton``.

    Returns
    -------
    dict of str to (ndarray, shape (F, 3, 3)) or None
        Every bone but the root, in ``skeleton.bone_names`` order.

    Raises
    ------
    TypeError
        If ``motion`` is not a :class:`~kinlab.mocap.Motion`.
    ValueError
        If the motion's channels do not fit the skeleton, or a bone has a translation dof.
    """
    _check_motion(skeleton, motion)
    Ms = _bone_rotations(skeleton, motion, skeleton.bone_names[1:])
    Cs = _axis_matrices(skeleton, list(Ms))
    out = {}
    for n in skeleton.bone_names[1:]:
        M = Ms.get(n)
        if M is None:
            out[n] = None
        else:
            C = Cs[n]
            out[n] = np.matmul(np.matmul(C, M), C.T)
    return out


def rerooted_hierarchy(skeleton: Skeleton, new_root: str) -> Dict[str, Tuple[str, ...]]:
    """The skeleton's tree seen from ``new_root``: ``{node: children}``.

    The same bones and joints, the edges traversed from ``new_root`` outward (towards the
    old root the parent-child relation flips). Useful with
    :func:`kinlab.plotting.draw_tree`.

    Parameters
    ----------
    skeleton : Skeleton
        The skeleton whose tree is re-rooted.
    new_root : str
        The bone (or ``"root"``) to start from.

    Returns
    -------
    dict of str to tuple of str
        Each node with children, mapped to its children seen from ``new_root``
        (``"root"`` is an ordinary node); leaves are not keys. For ``new_root="root"``
        it equals ``skeleton.hierarchy``.

    Raises
    ------
    KeyError
        If ``new_root`` is not a bone of the skeleton.
    """
    if new_root not in skeleton.bones:
        raise KeyError(f"no bone {new_root!r} in the skeleton")
    nbrs = {n: [] for n in skeleton.bone_names}
    for n in skeleton.bone_names[1:]:
        p = skeleton.parent(n)
        nbrs[p].append(n)
        nbrs[n].insert(0, p)
    out: Dict[str, Tuple[str, ...]] = {}
    seen = {new_root}
    stack = [new_root]
    while stack:
        u = stack.pop()
        kids = tuple(v for v in nbrs[u] if v not in seen)
        seen.update(kids)
        if kids:
            out[u] = kids
        stack.extend(reversed(kids))
    return out


def forward_kinematics_rerooted(skeleton: Skeleton, motion: Motion, new_root: str, position,
                                rotation) -> FKResult:
    r"""Forward kinematics traversed from another bone (e.g. a foot) as the root.

    The same joint angles, walked through the tree from ``new_root`` outward. Away from
    the old root the usual step is used (:math:`G_c = G_b L_c`,
    :math:`e_c = e_b + G_c\,(\ell_c\, d_c)`); towards it each step is inverted:
    :math:`G_p = G_b L_b^{-1}` and :math:`e_p = e_b - G_b\,(\ell_b\, d_b)` for the parent
    ``p`` of ``b``. Here :math:`L_b` is the local rotation (:func:`local_rotations`)
    and :math:`\ell_b\, d_b` the bone's rest offset (length times direction). The old
    root's position and rotation come out of the traversal instead of the AMC root
    channels, which are not used.

    Parameters
    ----------
    skeleton : Skeleton
        As for :func:`forward_kinematics`.
    motion : Motion
        As for :func:`forward_kinematics` (its root channels are not used).
    new_root : str
        The bone to start from.
    position : array_like, shape (3,) or (F, 3)
        World position of the END point of ``new_root`` (for example a planted foot),
        raw ASF length units; one position is used for every frame.
    rotation : array_like, shape (3, 3) or (F, 3, 3)
        Global rotation ``G`` of ``new_root``; one matrix is used for every frame.

    Returns
    -------
    FKResult
        With ``position`` and ``rotation`` taken from :func:`forward_kinematics` of the
        same motion, every joint agrees with it to round-off.

    Raises
    ------
    KeyError
        If ``new_root`` is not a bone of the skeleton.
    TypeError, ValueError
        As :func:`local_rotations`, if the motion does not fit the skeleton.
    """
    if new_root not in skeleton.bones:
        raise KeyError(f"no bone {new_root!r} in the skeleton")
    L = local_rotations(skeleton, motion)
    names = skeleton.bone_names
    F = motion.num_frames
    index = {n: j for j, n in enumerate(names)}
    P = np.empty((len(names), F, 3))
    G = np.empty((len(names), F, 3, 3))
    P[index[new_root]] = np.broadcast_to(np.asarray(position, dtype=np.float64), (F, 3))
    G[index[new_root]] = np.broadcast_to(np.asarray(rotation, dtype=np.float64), (F, 3, 3))
    tree = rerooted_hierarchy(skeleton, new_root)
    stack = [new_root]
    while stack:
        u = stack.pop()
        iu = index[u]
        for v in tree.get(u, ()):
            iv = index[v]
            if v != "root" and skeleton.parent(v) == u:      # down the original tree
                Lv = L[v]
                G[iv] = G[iu] if Lv is None else np.matmul(G[iu], Lv)
                P[iv] = P[iu] + np.einsum("fij,j->fi", G[iv], skeleton.bones[v].offset)
            else:                                           # up: v is u's parent
                Lu = L[u]
                G[iv] = G[iu] if Lu is None else np.matmul(G[iu], np.swapaxes(Lu, -1, -2))
                P[iv] = P[iu] - np.einsum("fij,j->fi", G[iu], skeleton.bones[u].offset)
            stack.append(v)
    return FKResult(skeleton, P, G, motion.frame_numbers, motion.fps)
