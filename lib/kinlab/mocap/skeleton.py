"""The data model: :class:`Bone`, :class:`Root`, :class:`Skeleton` (an ASF file) and
:class:`Motion` (an AMC file), with the values exactly as the files hold them.

Nothing here converts units or clips angles: directions, lengths and axes are the ASF
numbers, AMC channels are the raw numbers in the file's dof order (degrees unless the
file says radians, lengths in raw ASF units; see :data:`CMU_METRES_PER_UNIT`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, Iterable, Mapping, Optional, Sequence, Tuple

import numpy as np

__all__ = [
    "CMU_METRES_PER_UNIT",
    "ROTATION_DOFS",
    "TRANSLATION_DOFS",
    "ALL_DOFS",
    "Bone",
    "Root",
    "Skeleton",
    "Motion",
    "check_bone_name",
    "check_header",
]

#: Metres per raw CMU ASF/AMC length unit: the CMU FAQ's ``(1.0 / 0.45) * 2.54 / 100``
#: (= 0.0564444...; the data are inches divided by the ASF's ``length 0.45``). Never
#: applied implicitly: multiply positions by it yourself when you want metres.
CMU_METRES_PER_UNIT = (1.0 / 0.45) * 2.54 / 100

#: Dof tokens that rotate a bone about its local x, y, z axis.
ROTATION_DOFS = ("rx", "ry", "rz")
#: Dof tokens that translate a bone (allowed by the ASF spec, never used by CMU).
TRANSLATION_DOFS = ("tx", "ty", "tz", "l")
ALL_DOFS = ROTATION_DOFS + TRANSLATION_DOFS


def _vec3(v, name):
    a = np.array(v, dtype=np.float64).reshape(-1)
    if a.shape != (3,):
        raise ValueError(f"{name} must have 3 components, got {a.shape[0]}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite, got {a.tolist()}")
    a.flags.writeable = False
    return a


def _check_order(order, what):
    o = str(order).upper()
    if sorted(o) != ["X", "Y", "Z"]:
        raise ValueError(f"{what} must be a permutation of XYZ, got {order!r}")
    return o


#: Characters an ASF reader takes as blanks (``_tokens`` in :mod:`kinlab.mocap.asf`).
_ASF_BLANKS = ",()"


def check_bone_name(name) -> str:
    """Raise ``ValueError`` unless ``name`` is a bone name the ASF and AMC writers can round-trip.

    A name is one word of text: not empty, no blank (space, tab, line break, or ``,``
    ``(`` ``)``, which the ASF format reads as blanks), not starting with ``#`` (a
    comment line) or ``:`` (a section keyword), not ``end`` in any case (it would end the
    ``:hierarchy`` section), and encodable as UTF-8 (lone surrogates are not, except the
    ``surrogateescape`` ones that undecodable bytes of a file become).

    Parameters
    ----------
    name : str
        The candidate bone name.

    Returns
    -------
    str
        ``name`` itself, unchanged, when it is valid.

    Raises
    ------
    ValueError
        If ``name`` is not a non-empty ``str`` or breaks one of the rules above; the
        message says which.
    """
    if not isinstance(name, str) or not name:
        raise ValueError(f"bone name must be a non-empty string, got {name!r}")
    bad = next((c for c in name if c.isspace() or c in _ASF_BLANKS), None)
    if bad is not None:
        raise ValueError(f"bone name {name!r} contains {bad!r}: a name is one word (no blanks, commas or "
                         "parentheses, which ASF files read as separators)")
    if name[0] in "#:":
        what = "a comment" if name[0] == "#" else "a section keyword"
        raise ValueError(f"bone name {name!r} starts with {name[0]!r}, which ASF and AMC files read as {what}")
    if name.lower() == "end":
        raise ValueError(f"bone name {name!r} would end the ':hierarchy' section of an ASF file")
    try:
        name.encode("utf-8", "surrogateescape")
    except UnicodeEncodeError:
        raise ValueError(f"bone name {name!r} cannot be written as UTF-8") from None
    return name


def euler_seq(axes: str) -> str:
    """The :func:`kinlab.rotations.matrix_from_euler` sequence (fixed axes, first applied first).

    ``"XYZ"`` (the ASF's axis order, X applied first) is ``"xyz"``:
    ``R = R_z R_y R_x``.

    Parameters
    ----------
    axes : str
        An ASF axis order, a permutation of ``"XYZ"`` (the ``axis`` token of a bone or
        the ``:root`` ``axis``). Not validated.

    Returns
    -------
    str
        The same letters in lower case: the extrinsic (fixed-axes) sequence that
        :func:`kinlab.rotations.matrix_from_euler` takes.
    """
    return axes.lower()


# The dataclass's generated __init__ takes the fields, which the AST-based numpydoc check
# cannot see (no ``def __init__`` in the class body): hence the PR02 ignore.
@dataclass(eq=False, frozen=True)
class Bone:  # numpydoc ignore=PR02
    """One ``begin ... end`` block of an ASF ``:bonedata`` section.

    The fields are validated and normalised on construction (arrays copied to read-only
    float64, dof tokens lower case, the axis order upper case) and the object is frozen.

    Parameters
    ----------
    name : str
        The bone's name, checked by :func:`check_bone_name` (``"root"`` is refused by
        :class:`Skeleton`, not here).
    direction : array_like, shape (3,)
        Rest-pose direction of the bone in the *world* frame (used as is, never
        re-normalised).
    length : float
        Bone length in raw ASF units, finite and ``>= 0``.
    axis : array_like, shape (3,), optional
        The ``axis ax ay az`` angles of the bone's local frame relative to the world
        (degrees unless the ASF says ``angle rad``). Default zero.
    axis_order : str, optional
        The order token of the ``axis`` line, a permutation of ``"XYZ"`` in any case
        (default ``"XYZ"``: the local frame is ``C = R_z(az) R_y(ay) R_x(ax)``).
    dof : tuple of str, optional
        The dof tokens in file order (``"rx"``, ``"ry"``, ``"rz"``; the spec also allows
        ``"tx"``, ``"ty"``, ``"tz"``, ``"l"``), each at most once. They fix the number
        and order of the AMC values of this bone. Default: none.
    limits : tuple of (lo, hi), optional
        One pair per dof as in the file (may be ``inf``, not NaN), or empty when the
        file has no ``limits``. Never used to clip.
    id : int or None, optional
        The optional ``id`` field.
    extra : tuple of (str, tuple of str), optional
        Other fields of the block (``bodymass``, ``cofmass``, ...) with their raw tokens,
        kept so that writing the skeleton keeps them.

    Raises
    ------
    ValueError
        If a field is invalid: a bad name, a direction or axis that is not 3 finite
        numbers, a negative or non-finite length, an axis order that is not a
        permutation of XYZ, an unknown or repeated dof, limits that do not match the
        dof or hold NaN.
    """

    name: str
    direction: np.ndarray
    length: float
    axis: np.ndarray = (0.0, 0.0, 0.0)
    axis_order: str = "XYZ"
    dof: Tuple[str, ...] = ()
    limits: Tuple[Tuple[float, float], ...] = ()
    id: Optional[int] = None
    extra: Tuple[Tuple[str, Tuple[str, ...]], ...] = ()

    def __post_init__(self):
        set_ = object.__setattr__
        check_bone_name(self.name)
        set_(self, "direction", _vec3(self.direction, f"direction of bone {self.name!r}"))
        length = float(self.length)
        if not np.isfinite(length) or length < 0:
            raise ValueError(f"length of bone {self.name!r} must be a finite number >= 0, got {self.length!r}")
        set_(self, "length", length)
        set_(self, "axis", _vec3(self.axis, f"axis of bone {self.name!r}"))
        set_(self, "axis_order", _check_order(self.axis_order, f"axis order of bone {self.name!r}"))
        dof = tuple(str(d).lower() for d in self.dof)
        bad = [d for d in dof if d not in ALL_DOFS]
        if bad:
            raise ValueError(f"bone {self.name!r}: unknown dof {bad[0]!r}; expected some of {' '.join(ALL_DOFS)}")
        if len(set(dof)) != len(dof):
            raise ValueError(f"bone {self.name!r}: a dof is repeated in {' '.join(dof)}")
        set_(self, "dof", dof)
        limits = tuple((float(lo), float(hi)) for lo, hi in self.limits)
        if limits and len(limits) != len(dof):
            raise ValueError(f"bone {self.name!r} has {len(dof)} dof but {len(limits)} limit pairs")
        if any(np.isnan(v) for pair in limits for v in pair):
            raise ValueError(f"bone {self.name!r}: a limit is NaN")
        set_(self, "limits", limits)
        set_(self, "id", None if self.id is None else int(self.id))
        set_(self, "extra", tuple((str(k), tuple(str(t) for t in v)) for k, v in self.extra))

    @property
    def rotation_dof(self) -> Tuple[str, ...]:
        """The rotation dof tokens, in file order.

        Returns
        -------
        tuple of str
            The ``"rx"``, ``"ry"``, ``"rz"`` entries of :attr:`dof`.
        """
        return tuple(d for d in self.dof if d in ROTATION_DOFS)

    @property
    def offset(self) -> np.ndarray:
        """``length * direction``: the bone as a vector in the rest pose.

        Returns
        -------
        ndarray, shape (3,)
            World-frame rest-pose vector from the bone's start to its end, in raw ASF
            length units.
        """
        return self.length * self.direction

    def __eq__(self, other):
        if not isinstance(other, Bone):
            return NotImplemented
        return (self.name == other.name and np.array_equal(self.direction, other.direction)
                and self.length == other.length and np.array_equal(self.axis, other.axis)
                and self.axis_order == other.axis_order and self.dof == other.dof
                and self.limits == other.limits and self.id == other.id and self.extra == other.extra)

    __hash__ = None

    def __repr__(self):
        d = ", ".join(f"{v:g}" for v in self.direction)
        a = ", ".join(f"{v:g}" for v in self.axis)
        return (f"Bone({self.name!r}, direction=({d}), length={self.length:g}, axis=({a}) {self.axis_order},"
                f" dof={' '.join(self.dof) or '-'})")


# As for Bone: the dataclass's fields are the parameters of its generated __init__.
@dataclass(eq=False, frozen=True)
class Root:  # numpydoc ignore=PR02
    """The ASF ``:root`` section.

    Parameters
    ----------
    order : tuple of str, optional
        The root channels in AMC order, default ``("TX", "TY", "TZ", "RX", "RY", "RZ")``
        (any case; stored upper case, each at most once).
        The rotation tokens also give the order of evaluation: the first is applied
        first, so ``RX RY RZ`` means ``R = R_z R_y R_x``.
    axis : str, optional
        Rotation order of ``orientation``, a permutation of ``"XYZ"`` (default).
    position, orientation : array_like, shape (3,), optional
        Offsets of the root (default zero): the root is at ``position + (TX, TY, TZ)``
        and its rest orientation is ``O`` built from ``orientation`` (angles in the
        skeleton's angle unit) in the ``axis`` order, so that
        ``G_root = O @ M_root``. CMU files have both zero (the spec is ambiguous about
        ``orientation``; other readers ignore it or add it to the angles).

    Raises
    ------
    ValueError
        If ``order`` has an unknown or repeated channel, ``axis`` is not a permutation
        of XYZ, or ``position`` / ``orientation`` are not 3 finite numbers.
    """

    order: Tuple[str, ...] = ("TX", "TY", "TZ", "RX", "RY", "RZ")
    axis: str = "XYZ"
    position: np.ndarray = (0.0, 0.0, 0.0)
    orientation: np.ndarray = (0.0, 0.0, 0.0)

    def __post_init__(self):
        set_ = object.__setattr__
        order = tuple(str(t).upper() for t in self.order)
        allowed = ("TX", "TY", "TZ", "RX", "RY", "RZ")
        bad = [t for t in order if t not in allowed]
        if bad:
            raise ValueError(f"root order: unknown channel {bad[0]!r}; expected some of {' '.join(allowed)}")
        if len(set(order)) != len(order):
            raise ValueError(f"root order repeats a channel: {' '.join(order)}")
        set_(self, "order", order)
        set_(self, "axis", _check_order(self.axis, "root axis"))
        set_(self, "position", _vec3(self.position, "root position"))
        set_(self, "orientation", _vec3(self.orientation, "root orientation"))

    def __eq__(self, other):
        if not isinstance(other, Root):
            return NotImplemented
        return (self.order == other.order and self.axis == other.axis
                and np.array_equal(self.position, other.position)
                and np.array_equal(self.orientation, other.orientation))

    __hash__ = None


class Skeleton:
    """An ASF skeleton: bones, the tree, the root and the header sections.

    Parameters
    ----------
    bones : iterable of Bone
        The ``:bonedata`` blocks (their order is kept for writing). No bone may be
        called ``"root"`` and no name may repeat.
    hierarchy : mapping parent -> sequence of children
        The ``:hierarchy`` lines; ``"root"`` is the root. Every bone must appear exactly
        once as a child, and every bone must be reachable from the root.
    root : Root, optional
        The ``:root`` section (default ``Root()``: CMU channel order, zero offsets).
    name, version : str, optional
        The ``:name`` and ``:version`` lines (default ``"VICON"``, ``"1.10"``).
    units : mapping, optional
        The ``:units`` section as in the file (``{"mass": 1.0, "length": 0.45,
        "angle": "deg"}`` in CMU files; default ``{"mass": 1.0, "length": 1.0,
        "angle": "deg"}``). Kept, never applied (see :data:`CMU_METRES_PER_UNIT`),
        except that ``angle rad`` makes the angles radians.
    documentation : sequence of str, optional
        The ``:documentation`` lines.
    skin : sequence of str, optional
        The ``:skin`` lines, kept as text.

    Attributes
    ----------
    bone_names : tuple of str
        ``"root"`` first, then every bone with parents before children (depth first, in
        the hierarchy's order of children).
    bones : dict
        Name -> :class:`Bone`, ``"root"`` included: the root appears as a bone of zero
        length whose ``dof`` are the root channels (``tx ty tz rx ry rz``) and whose
        ``axis`` is the root ``orientation``. So ``sum(len(b.dof) for b in
        skeleton.bones.values())`` counts every knob of the skeleton.

    Raises
    ------
    TypeError
        If ``root`` is not a :class:`Root` or a bone is not a :class:`Bone`.
    ValueError
        If a bone is called ``"root"`` or defined twice, the hierarchy names an
        undefined bone, gives a bone two parents or makes ``"root"`` a child, a bone is
        not reachable from the root, or the units angle is neither ``deg`` nor ``rad``.
    """

    def __init__(self, bones: Iterable[Bone], hierarchy: Mapping[str, Sequence[str]], root: Root = None,
                 name: str = "VICON", version: str = "1.10", units: Optional[Mapping[str, object]] = None,
                 documentation: Sequence[str] = (), skin: Sequence[str] = ()):
        root = Root() if root is None else root
        if not isinstance(root, Root):
            raise TypeError(f"root must be a Root, got {type(root).__name__}")
        self.root = root
        self.name = str(name)
        self.version = str(version)
        self.units = dict(units) if units is not None else {"mass": 1.0, "length": 1.0, "angle": "deg"}
        self.documentation = tuple(str(s) for s in documentation)
        self.skin = tuple(str(s) for s in skin)
        file_bones = list(bones)
        table: Dict[str, Bone] = {}
        for b in file_bones:
            if not isinstance(b, Bone):
                raise TypeError(f"bones must be Bone objects, got {type(b).__name__}")
            if b.name == "root":
                raise ValueError("a bone may not be called 'root' (the root is the :root section)")
            if b.name in table:
                raise ValueError(f"bone {b.name!r} is defined twice")
            table[b.name] = b
        self._file_order = tuple(b.name for b in file_bones)
        kids = {str(p): tuple(str(c) for c in cs) for p, cs in hierarchy.items()}
        parent: Dict[str, str] = {}
        for p, cs in kids.items():
            if p != "root" and p not in table:
                raise ValueError(f"hierarchy names an undefined bone {p!r}")
            for c in cs:
                if c == "root":
                    raise ValueError("'root' cannot be a child in the hierarchy")
                if c not in table:
                    raise ValueError(f"hierarchy names an undefined bone {c!r}")
                if c in parent:
                    raise ValueError(f"bone {c!r} has two parents in the hierarchy ({parent[c]!r} and {p!r})")
                parent[c] = p
        order = []
        stack = ["root"]
        while stack:  # depth first, children in hierarchy order
            n = stack.pop()
            order.append(n)
            stack.extend(reversed(kids.get(n, ())))
        missing = [b for b in self._file_order if b not in set(order)]
        if missing:
            raise ValueError(f"bone {missing[0]!r} is not connected to the root in the hierarchy")
        self.hierarchy = {p: cs for p, cs in kids.items() if cs}
        self._parent = parent
        self.bone_names = tuple(order)
        angle = str(self.units.get("angle", "deg")).lower()
        if angle not in ("deg", "rad"):
            raise ValueError(f"units angle must be 'deg' or 'rad', got {angle!r}")
        root_bone = Bone("root", (0.0, 0.0, 0.0), 0.0, root.orientation, root.axis,
                         dof=tuple(t.lower() for t in root.order))
        self.bones = {"root": root_bone}
        for n in order[1:]:
            self.bones[n] = table[n]

    # -- tree ---------------------------------------------------------------------
    def parent(self, name: str) -> Optional[str]:
        """The parent bone's name (``None`` for ``"root"``).

        Parameters
        ----------
        name : str
            A bone name of the skeleton, or ``"root"``.

        Returns
        -------
        str or None
            The name of the parent bone (``"root"`` for the bones hanging from the
            root), ``None`` for ``"root"`` itself.

        Raises
        ------
        KeyError
            If ``name`` is not a bone of the skeleton.
        """
        if name == "root":
            return None
        try:
            return self._parent[name]
        except KeyError:
            raise KeyError(f"no bone {name!r} in the skeleton") from None

    def children(self, name: str) -> Tuple[str, ...]:
        """The child bones, in hierarchy order.

        Parameters
        ----------
        name : str
            A bone name of the skeleton, or ``"root"``.

        Returns
        -------
        tuple of str
            The names of the direct children (empty for a leaf).

        Raises
        ------
        KeyError
            If ``name`` is not a bone of the skeleton.
        """
        if name not in self.bones:
            raise KeyError(f"no bone {name!r} in the skeleton")
        return self.hierarchy.get(name, ())

    def chain(self, name: str) -> Tuple[str, ...]:
        """The bones from the root down to ``name`` (both included).

        Parameters
        ----------
        name : str
            A bone name of the skeleton, or ``"root"``.

        Returns
        -------
        tuple of str
            ``("root", ..., name)``, parents before children; ``("root",)`` for the root.

        Raises
        ------
        KeyError
            If ``name`` is not a bone of the skeleton.
        """
        out = [name]
        while out[-1] != "root":
            out.append(self.parent(out[-1]))
        return tuple(reversed(out))

    @property
    def file_order(self) -> Tuple[str, ...]:
        """The bones in ``:bonedata`` order (root excluded).

        Returns
        -------
        tuple of str
            The bone names in the order of the ``bones`` given to the constructor.
        """
        return self._file_order

    # -- dofs ---------------------------------------------------------------------
    @property
    def dof_bones(self) -> Tuple[str, ...]:
        """``"root"`` and every bone with at least one dof: the keys of ``Motion.channels``.

        Returns
        -------
        tuple of str
            Those names in :attr:`bone_names` order (``"root"`` first).
        """
        return tuple(n for n in self.bone_names if self.bones[n].dof)

    @property
    def num_dofs(self) -> int:
        """Sum of the bones' dofs, root channels excluded.

        Returns
        -------
        int
            ``sum(len(b.dof))`` over every bone but the root.
        """
        return sum(len(self.bones[n].dof) for n in self.bone_names[1:])

    @property
    def num_knobs(self) -> int:
        """Every control knob: each bone dof plus the root's channels (6 for CMU).

        Returns
        -------
        int
            :attr:`num_dofs` plus ``len(root.order)``.
        """
        return self.num_dofs + len(self.root.order)

    @property
    def degrees(self) -> bool:
        """True unless the ``:units`` section says ``angle rad``.

        Returns
        -------
        bool
            Whether the ASF's angles (bone ``axis``, root ``orientation``, limits) are
            degrees.
        """
        return str(self.units.get("angle", "deg")).lower() != "rad"

    def side(self, name: str) -> str:
        """``"left"``, ``"right"`` or ``"centre"``: CMU names pair ``l*``/``r*`` bones.

        Parameters
        ----------
        name : str
            A bone name (not checked against the skeleton).

        Returns
        -------
        str
            ``"left"`` for ``l<rest>`` and ``"right"`` for ``r<rest>`` when the mirrored
            name (``r<rest>`` / ``l<rest>``) is also a bone, else ``"centre"``.
        """
        if len(name) > 1 and name[0] in "lr":
            other = ("r" if name[0] == "l" else "l") + name[1:]
            if other in self.bones:
                return "left" if name[0] == "l" else "right"
        return "centre"

    def __eq__(self, other):
        if not isinstance(other, Skeleton):
            return NotImplemented
        return (self.name == other.name and self.version == other.version and self.units == other.units
                and self.documentation == other.documentation and self.skin == other.skin
                and self.root == other.root and self._file_order == other._file_order
                and self.hierarchy == other.hierarchy
                and all(self.bones[n] == other.bones[n] for n in self.bone_names))

    __hash__ = None

    def __repr__(self):
        return (f"Skeleton({self.name!r}, {len(self.bone_names) - 1} bones + root, "
                f"{self.num_knobs} knobs)")


def header_degrees(header, skeleton) -> bool:
    """Whether AMC angles are degrees: ``:RADIANS`` / ``:DEGREES`` in the header, else the ASF's unit.

    Parameters
    ----------
    header : iterable of str
        AMC header lines (compared stripped and upper case); ``:RADIANS`` wins over
        ``:DEGREES`` when both are present.
    skeleton : Skeleton
        The skeleton whose :attr:`Skeleton.degrees` decides when the header says neither.

    Returns
    -------
    bool
        True when the AMC angle channels are degrees, False when radians.
    """
    flags = {h.strip().upper() for h in header}
    if ":RADIANS" in flags:
        return False
    if ":DEGREES" in flags:
        return True
    return skeleton.degrees


#: The line breaks of AMC and ASF files (the readers split at CR, LF and CRLF).
_LINE_BREAKS = "\n\r"


def check_header(header) -> Tuple[str, ...]:
    """AMC header lines, validated: each starts with ``#`` or ``:``, none holds a line break.

    Parameters
    ----------
    header : iterable of str
        The header lines (a sequence of lines, not a single string).

    Returns
    -------
    tuple of str
        The lines stripped of surrounding blanks, blank lines dropped (what
        :func:`~kinlab.mocap.parse_amc` reads back).

    Raises
    ------
    TypeError
        If ``header`` is a single ``str`` or ``bytes``, or a line is not a ``str``.
    ValueError
        If a line holds a line break, does not start with ``#`` or ``:``, or cannot be
        written as UTF-8; the message names the first bad line.
    """
    if isinstance(header, (str, bytes)):
        raise TypeError(f"header must be a sequence of lines, got one {type(header).__name__} {header!r}: "
                        f"write ({header!r},)")
    out = []
    for k, h in enumerate(header):
        if not isinstance(h, str):
            raise TypeError(f"header line {k} must be a str, got {type(h).__name__} {h!r}")
        brk = next((c for c in h if c in _LINE_BREAKS), None)
        if brk is not None:
            raise ValueError(f"header line {k} {h!r} holds the line break {brk!r}: it would split into lines "
                             "(and inject frames) in the file; give one line per entry")
        s = h.strip()
        if not s:
            continue
        if s[0] not in "#:":
            raise ValueError(f"header line {k} {h!r} must start with '#' (a comment) or ':' (a keyword such as "
                             "':DEGREES'); any other line would be read as the start of the frames")
        try:
            s.encode("utf-8", "surrogateescape")
        except UnicodeEncodeError:
            raise ValueError(f"header line {k} {h!r} cannot be written as UTF-8") from None
        out.append(s)
    return tuple(out)


class Motion:
    """An AMC clip: per-bone channels over frames, exactly as in the file.

    Parameters
    ----------
    skeleton : Skeleton
        The skeleton the channels drive.
    channels : mapping name -> array_like, shape (F, n)
        ``"root"`` and each bone with dofs (``skeleton.dof_bones``), each an ``(F, n)``
        array of that bone's AMC values in its dof order (root: the ``order`` of the
        ASF), all finite and with the same ``F``. Copied to float64. A 1-D array is
        taken as ``F`` frames of a 1-dof bone. Angles in degrees unless the header (or
        the skeleton) says radians; lengths in raw ASF units.
    frame_numbers : array_like of int, shape (F,), optional
        The frame numbers written in the file (default ``1 .. F``).
    fps : float, optional
        Frames per second, positive (AMC files do not store it; CMU captured at 120,
        the default).
    header : sequence of str, optional
        The header lines written before the first frame (comments and keywords such as
        ``:FULLY-SPECIFIED``, ``:DEGREES``). Default: ``:FULLY-SPECIFIED``, ``:DEGREES``
        (``:RADIANS`` when the skeleton's angles are radians). Each line must start with
        ``#`` or ``:`` and hold no line break (anything else would be read back as a
        frame); blanks around a line are stripped and blank lines dropped, as the reader
        does, so a written motion reads back with the same header.

    Raises
    ------
    TypeError
        If ``skeleton`` is not a :class:`Skeleton`, or ``header`` is malformed (see
        :func:`check_header`).
    ValueError
        If ``fps`` is not positive and finite, ``channels`` lacks a dof bone or has an
        extra key, an array has the wrong shape, frame count or a non-finite value,
        ``frame_numbers`` has the wrong shape or non-integer values, or a header line
        is invalid.

    Examples
    --------
    >>> from kinlab.mocap import sample_skeleton
    >>> skel = sample_skeleton()
    >>> m = Motion.zeros(skel, 3)
    >>> m.num_frames, m.channels["lfemur"].shape
    (3, (3, 3))
    """

    def __init__(self, skeleton: Skeleton, channels: Mapping[str, object], frame_numbers=None,
                 fps: float = 120.0, header: Optional[Sequence[str]] = None):
        if not isinstance(skeleton, Skeleton):
            raise TypeError(f"skeleton must be a Skeleton, got {type(skeleton).__name__}")
        self.skeleton = skeleton
        fps = float(fps)
        if not np.isfinite(fps) or fps <= 0:
            raise ValueError(f"fps must be a positive number, got {fps!r}")
        self.fps = fps
        expected = skeleton.dof_bones
        extra = [k for k in channels if k not in expected]
        if extra:
            k = extra[0]
            why = "has no dof" if k in skeleton.bones else "is not in the skeleton"
            raise ValueError(f"channels has a key {k!r} that {why}; expected {', '.join(expected)}")
        missing = [k for k in expected if k not in channels]
        if missing:
            raise ValueError(f"channels lacks {missing[0]!r}; expected one (F, n) array for each of "
                             f"{', '.join(expected)}")
        chans = {}
        F = None
        for k in expected:
            a = np.array(channels[k], dtype=np.float64)
            n = len(skeleton.bones[k].dof)
            if a.ndim == 1 and n == 1:
                a = a[:, None]
            if a.ndim != 2 or a.shape[1] != n:
                raise ValueError(f"channels[{k!r}] must have shape (F, {n}) for dof "
                                 f"{' '.join(skeleton.bones[k].dof)}, got {a.shape}")
            if F is None:
                F = a.shape[0]
            elif a.shape[0] != F:
                raise ValueError(f"channels[{k!r}] has {a.shape[0]} frames, channels[{expected[0]!r}] has {F}")
            finite = np.isfinite(a)
            if not finite.all():
                f, d = np.argwhere(~finite)[0]
                raise ValueError(
                    f"channels[{k!r}] holds {a[f, d]} at frame index {f}, dof {skeleton.bones[k].dof[d]!r} "
                    f"({int(np.count_nonzero(~finite))} of its {a.size} values are NaN or infinite): a motion "
                    "needs finite channels (FK, metrics and AMC files have no meaning for the others)")
            chans[k] = a
        self.channels: Dict[str, np.ndarray] = chans
        if frame_numbers is None:
            fn = np.arange(1, F + 1, dtype=np.int64)
        else:
            fn = np.asarray(frame_numbers)
            if fn.shape != (F,):
                raise ValueError(f"frame_numbers must have shape ({F},), got {fn.shape}")
            if fn.size and not np.issubdtype(fn.dtype, np.integer):
                if not np.all(np.isfinite(fn)) or not np.all(fn == np.round(fn)):
                    raise ValueError("frame_numbers must be integers")
            fn = fn.astype(np.int64)
        self.frame_numbers = fn
        if header is None:
            header = (":FULLY-SPECIFIED", ":DEGREES" if skeleton.degrees else ":RADIANS")
        self.header = check_header(header)

    @classmethod
    def from_arrays(cls, skeleton: Skeleton, channels: Mapping[str, object], frame_numbers=None,
                    fps: float = 120.0, header=None) -> "Motion":
        """Build a motion from arrays (the same as the constructor; reads well in code).

        Parameters
        ----------
        skeleton : Skeleton
            The skeleton the channels drive.
        channels : mapping name -> array_like, shape (F, n)
            One array per ``skeleton.dof_bones`` entry, as for :class:`Motion`.
        frame_numbers : array_like of int, shape (F,), optional
            The frame numbers (default ``1 .. F``).
        fps : float, optional
            Frames per second (default 120).
        header : sequence of str, optional
            AMC header lines (default ``:FULLY-SPECIFIED`` and ``:DEGREES`` or
            ``:RADIANS``).

        Returns
        -------
        Motion
            The new motion (raises as the constructor does).
        """
        return cls(skeleton, channels, frame_numbers, fps, header)

    @classmethod
    def zeros(cls, skeleton: Skeleton, num_frames: int = 1, fps: float = 120.0) -> "Motion":
        """``num_frames`` frames of the rest pose (every channel 0).

        Parameters
        ----------
        skeleton : Skeleton
            The skeleton the motion drives.
        num_frames : int, optional
            Number of frames ``F`` (default 1; 0 gives an empty motion).
        fps : float, optional
            Frames per second (default 120).

        Returns
        -------
        Motion
            A motion whose every channel array is ``zeros((F, n))``, with frame numbers
            ``1 .. F`` and the default header.
        """
        ch = {k: np.zeros((int(num_frames), len(skeleton.bones[k].dof))) for k in skeleton.dof_bones}
        return cls(skeleton, ch, fps=fps)

    @property
    def num_frames(self) -> int:
        """The number of frames ``F``.

        Returns
        -------
        int
            ``len(frame_numbers)``.
        """
        return int(self.frame_numbers.shape[0])

    @property
    def times(self) -> np.ndarray:
        """Time of each frame in seconds, 0 at the first frame: ``arange(F) / fps``.

        Returns
        -------
        ndarray, shape (F,)
            The times [s] (from the frame index, not from :attr:`frame_numbers`).
        """
        return np.arange(self.num_frames) / self.fps

    @property
    def duration(self) -> float:
        """Seconds from the first to the last frame.

        Returns
        -------
        float
            ``(F - 1) / fps`` [s], 0 for a motion of zero or one frame.
        """
        return (self.num_frames - 1) / self.fps if self.num_frames else 0.0

    @property
    def degrees(self) -> bool:
        """Whether the angle channels are degrees (``:RADIANS`` in the header says not).

        Returns
        -------
        bool
            :func:`header_degrees` of the header and the skeleton.
        """
        return header_degrees(self.header, self.skeleton)

    def channel(self, bone: str, dof: str) -> np.ndarray:
        """One channel ``(F,)``, e.g. ``motion.channel("lfemur", "rx")`` or ``("root", "ty")``.

        Parameters
        ----------
        bone : str
            A bone with dofs, or ``"root"``.
        dof : str
            One of the bone's dof tokens (any case), e.g. ``"rx"``, ``"TY"``.

        Returns
        -------
        ndarray, shape (F,)
            The raw values of that channel, a view into :attr:`channels` (not a copy).

        Raises
        ------
        KeyError
            If ``bone`` is not a bone of the skeleton, or has no dof ``dof``.
        """
        if bone not in self.skeleton.bones:
            moving = [n for n, b in self.skeleton.bones.items() if b.dof]
            raise KeyError(f"no bone {bone!r} in skeleton {self.skeleton.name!r}; the bones with channels "
                           f"are: {', '.join(moving) or 'none'}")
        dofs = self.skeleton.bones[bone].dof
        d = dof.lower()
        if d not in dofs:
            raise KeyError(f"bone {bone!r} has no dof {dof!r} (its dof: {' '.join(dofs) or 'none'})")
        return self.channels[bone][:, dofs.index(d)]

    def select(self, frames) -> "Motion":
        """A new motion with the frames ``frames`` (a slice, indices or a boolean mask).

        Parameters
        ----------
        frames : slice, int, array_like of int or array_like of bool, shape (F,)
            Which frames to keep, as frame *indices* (0-based, negative counts from the
            end), not AMC frame numbers. A single int gives a one-frame motion.

        Returns
        -------
        Motion
            A motion with the same skeleton, fps and header, and the selected channels
            and frame numbers (copied).
        """
        idx = np.arange(self.num_frames)[frames]
        idx = np.atleast_1d(idx)
        return Motion(self.skeleton, {k: v[idx] for k, v in self.channels.items()},
                      self.frame_numbers[idx], self.fps, self.header)

    def copy(self) -> "Motion":
        """A copy of the motion (channels and frame numbers copied, skeleton shared).

        Returns
        -------
        Motion
            An equal motion that shares no arrays with this one.
        """
        return Motion(self.skeleton, self.channels, self.frame_numbers.copy(), self.fps, self.header)

    def __eq__(self, other):
        if not isinstance(other, Motion):
            return NotImplemented
        return (self.skeleton == other.skeleton and self.fps == other.fps and self.header == other.header
                and np.array_equal(self.frame_numbers, other.frame_numbers)
                and all(np.array_equal(self.channels[k], other.channels[k]) for k in self.channels))

    __hash__ = None

    def __repr__(self):
        if self.num_frames:
            span = f"frames {self.frame_numbers[0]}-{self.frame_numbers[-1]}"
        else:
            span = "no frames"
        return (f"Motion({self.num_frames} frames ({span}), {len(self.channels)} channel groups, "
                f"{self.fps:g} fps)")
