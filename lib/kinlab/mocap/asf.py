"""Reading and writing Acclaim skeleton files (ASF).

The format (Acclaim ASF 1.10, as CMU uses it; see ``shared/mocap/CONVENTIONS.md``):
``#`` starts a comment line; commas and parentheses count as blanks; the sections
``:version``, ``:name``, ``:units``, ``:documentation``, ``:root``, ``:bonedata``,
``:hierarchy`` and ``:skin`` (``:units``, ``:documentation`` and ``:skin`` optional;
unknown sections are skipped). CRLF, CR and LF line ends all work.

Every malformed file raises :class:`~kinlab.mocap.ParseError` naming the file, the
1-based line and what was expected. Numbers are read exactly (``float`` of the file's
text) and written back with ``repr``, the shortest text that gives the same float, so
reading what :func:`write_asf` wrote gives the same skeleton.
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Dict, List, Optional, Tuple

from .errors import ParseError, decode_text
from .skeleton import ALL_DOFS, Bone, Root, Skeleton, check_bone_name

__all__ = ["read_asf", "parse_asf", "write_asf", "format_asf"]

_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?\Z")
_INF = re.compile(r"[+-]?inf(?:inity)?\Z", re.IGNORECASE)
_INT = re.compile(r"[+-]?\d+\Z")
_SECTIONS = (":version", ":name", ":units", ":documentation", ":root", ":bonedata", ":hierarchy", ":skin")
_BONE_FIELDS = ("id", "name", "direction", "length", "axis", "dof", "limits")


def split_lines(text: str) -> List[str]:
    """Lines of ``text`` split at CRLF, CR or LF (and nothing else).

    Unlike :meth:`str.splitlines`, form feeds, vertical tabs and Unicode line
    separators stay inside their line.

    Parameters
    ----------
    text : str
        The text of a file.

    Returns
    -------
    list of str
        The lines without their line ends; a final line end gives a last empty string
        (as :meth:`str.split` does).
    """
    return text.replace("\r\n", "\n").replace("\r", "\n").split("\n")


def _tokens(line: str) -> List[str]:
    return line.replace(",", " ").replace("(", " ").replace(")", " ").split()


class _Reader:
    """Line cursor with error helpers."""

    def __init__(self, text: str, path):
        self.lines = split_lines(text)
        if self.lines and self.lines[-1] == "":
            self.lines.pop()
        self.path = path
        self.i = 0

    def fail(self, reason, line=None):
        raise ParseError(reason, self.path, self.i + 1 if line is None else line)

    @property
    def last_line(self):
        return max(1, len(self.lines))

    def number(self, tok, what, line=None, allow_inf=False):
        if _NUMBER.match(tok):
            v = float(tok)
            if math.isfinite(v):
                return v
            self.fail(f"{what}: {tok!r} is not a finite number", line)
        if allow_inf and _INF.match(tok):
            return float(tok)
        low = tok.lower().lstrip("+-")
        if low in ("nan", "inf", "infinity"):
            self.fail(f"{what}: {tok!r} is not a finite number", line)
        self.fail(f"{what}: expected a number, got {tok!r}", line)

    def numbers(self, toks, n, what, line=None):
        if len(toks) != n:
            self.fail(f"{what} needs {n} number{'s' if n != 1 else ''}, got {len(toks)}", line)
        return [self.number(t, what, line) for t in toks]


def _is_comment(s: str) -> bool:
    return s.startswith("#")


def _looks_like_a_file_name(text: str, suffix: str) -> bool:
    s = text.strip()
    return bool(s) and "\n" not in s and "\r" not in s and s.lower().endswith(suffix)


def parse_asf(text, path="<string>") -> Skeleton:
    """Parse ASF text (see :func:`read_asf`); ``path`` is only used in error messages.

    ``text`` is the file's content, as ``str`` or as ``bytes`` (UTF-8; undecodable bytes
    are kept with ``surrogateescape``). A leading byte-order mark is ignored, and bytes
    starting with a UTF-16 byte-order mark are decoded as UTF-16.

    Parameters
    ----------
    text : str or bytes-like
        The content of an ASF file (``str``, ``bytes``, ``bytearray`` or
        ``memoryview``), not a file name.
    path : str or path-like, optional
        The name shown in error messages (default ``"<string>"``).

    Returns
    -------
    Skeleton
        Bones, directions, lengths, axes, dofs and limits exactly as in the text; the
        ``:units`` section is kept but not applied.

    Raises
    ------
    ParseError
        For malformed text, naming the line and what was expected, or a ``str`` that
        looks like an ``.asf`` file name rather than the file's text.
    TypeError
        If ``text`` is neither text nor bytes.
    """
    if isinstance(text, (bytes, bytearray, memoryview)):
        text = decode_text(bytes(text), path, "ASF").decode("utf-8", "surrogateescape")
    elif not isinstance(text, str):
        raise TypeError(f"parse_asf takes the text of an ASF file (str or bytes), got {type(text).__name__}; "
                        "read_asf(path) reads a file")
    elif text.startswith("\ufeff"):
        text = text[1:]
    if _looks_like_a_file_name(text, ".asf"):
        raise ParseError(f"got the file name {text.strip()!r}, not the file's text: read_asf(path) reads a file",
                         path, 1)
    r = _Reader(text, path)
    lines = r.lines
    n = len(lines)
    meaningful = [k for k, s in enumerate(lines) if s.strip() and not _is_comment(s.strip())]
    if not meaningful:
        raise ParseError("the file is empty: expected an ASF skeleton with ':root', ':bonedata' and "
                         "':hierarchy' sections", path, r.last_line)
    seen: Dict[str, int] = {}
    version, name = "1.10", "VICON"
    units: Dict[str, object] = {}
    doc: List[str] = []
    skin: List[str] = []
    root: Optional[Root] = None
    bones: List[Bone] = []
    bone_lines: Dict[str, int] = {}
    hier: Dict[str, List[str]] = {}
    parent_of: Dict[str, Tuple[str, int]] = {}
    hier_end = None

    def next_keyword(k):
        """Index of the next line starting with ':' at or after k.

        Parameters
        ----------
        k : int
            Index into the file's lines where the search starts.

        Returns
        -------
        int
            The index of that line, or the number of lines when there is none.
        """
        while k < n and not lines[k].strip().startswith(":"):
            k += 1
        return k

    r.i = 0
    while r.i < n:
        s = lines[r.i].strip()
        if not s or _is_comment(s):
            r.i += 1
            continue
        if not s.startswith(":"):
            r.fail(f"expected a section keyword such as ':root' or ':bonedata', got {s.split()[0]!r}")
        parts = s.split(None, 1)
        kw = parts[0].lower()
        rest = parts[1].strip() if len(parts) > 1 else ""
        if kw in seen:
            r.fail(f"section {kw!r} appears twice (first on line {seen[kw]})")
        seen[kw] = r.i + 1
        r.i += 1
        if kw == ":version":
            version = rest
        elif kw == ":name":
            name = rest
        elif kw == ":units":
            units = _parse_units(r, next_keyword(r.i))
        elif kw == ":documentation":
            end = next_keyword(r.i)
            doc = [lines[k].strip() for k in range(r.i, end)]
            while doc and not doc[-1]:
                doc.pop()
            r.i = end
        elif kw == ":root":
            root = _parse_root(r, next_keyword(r.i))
        elif kw == ":bonedata":
            if ":root" not in seen:
                r.fail("':bonedata' before ':root': expected the ':root' section first", seen[kw])
            bones = _parse_bonedata(r, next_keyword(r.i), bone_lines)
        elif kw == ":hierarchy":
            if ":bonedata" not in seen:
                r.fail("':hierarchy' before ':bonedata': expected the bones to be defined first", seen[kw])
            hier_end = _parse_hierarchy(r, next_keyword(r.i), set(bone_lines), hier, parent_of)
        elif kw == ":skin":
            end = next_keyword(r.i)
            skin = [lines[k].strip() for k in range(r.i, end) if lines[k].strip()]
            r.i = end
        else:  # unknown sections are ignored, as the spec asks
            r.i = next_keyword(r.i)
    for kw, what in ((":root", "the root's order, axis, position and orientation"),
                     (":bonedata", "the bone definitions"), (":hierarchy", "the parent-child lines")):
        if kw not in seen:
            raise ParseError(f"no {kw!r} section: expected one with {what}", path, r.last_line)
    for b in bones:
        if b.name not in parent_of:
            raise ParseError(f"bone {b.name!r} (defined on line {bone_lines[b.name]}) does not appear in "
                             "':hierarchy': expected every bone to have a parent", path, hier_end)
    angle = str(units.get("angle", "deg")).lower()
    if angle not in ("deg", "rad"):
        raise ParseError(f"units angle must be 'deg' or 'rad', got {units.get('angle')!r}", path,
                         seen.get(":units", 1))
    # reachability from the root (a loop of bones not connected to the root)
    reach = {"root"}
    stack = ["root"]
    while stack:
        p = stack.pop()
        for c in hier.get(p, ()):
            if c not in reach:
                reach.add(c)
                stack.append(c)
    for b in bones:
        if b.name not in reach:
            raise ParseError(f"bone {b.name!r} is not connected to 'root' in ':hierarchy' (its parent "
                             f"chain loops)", path, parent_of[b.name][1])
    try:
        return Skeleton(bones, hier, root, name=name, version=version, units=units,
                        documentation=doc, skin=skin)
    except (ValueError, TypeError) as exc:  # pragma: no cover - checked above with line numbers
        raise ParseError(str(exc), path, r.last_line) from None


def _parse_units(r: _Reader, end: int) -> Dict[str, object]:
    units: Dict[str, object] = {}
    while r.i < end:
        s = r.lines[r.i].strip()
        if s and not _is_comment(s):
            toks = s.split()
            if len(toks) != 2:
                r.fail(f"':units' line needs a name and a value (e.g. 'length 0.45'), got {s!r}")
            key, val = toks[0].lower(), toks[1]
            if key in units:
                r.fail(f"unit {key!r} given twice")
            if key == "angle":
                if val.lower() not in ("deg", "rad"):
                    r.fail(f"units angle must be 'deg' or 'rad', got {val!r}")
                units[key] = val.lower()
            else:
                units[key] = r.number(val, f"unit {key!r}") if key in ("mass", "length") else val
        r.i += 1
    return units


def _parse_root(r: _Reader, end: int) -> Root:
    fields: Dict[str, Tuple[List[str], int]] = {}
    while r.i < end:
        s = r.lines[r.i].strip()
        toks = _tokens(s) if not _is_comment(s) else []
        if toks:
            key = toks[0].lower()
            if key not in ("order", "axis", "position", "orientation"):
                r.fail(f"unknown field {toks[0]!r} in ':root': expected order, axis, position or orientation")
            if key in fields:
                r.fail(f"':root' field {key!r} given twice")
            fields[key] = (toks[1:], r.i + 1)
        r.i += 1
    if "order" not in fields:
        r.fail("':root' has no 'order' line: expected e.g. 'order TX TY TZ RX RY RZ'", r.i)
    order, ln = fields["order"]
    allowed = ("TX", "TY", "TZ", "RX", "RY", "RZ")
    up = [t.upper() for t in order]
    for t in up:
        if t not in allowed:
            r.fail(f"root order: unknown channel {t!r}; expected some of {' '.join(allowed)}", ln)
    if len(set(up)) != len(up):
        r.fail(f"root order repeats a channel: {' '.join(up)}", ln)
    axis = "XYZ"
    if "axis" in fields:
        toks, ln = fields["axis"]
        if len(toks) != 1 or sorted(toks[0].upper()) != ["X", "Y", "Z"]:
            r.fail(f"root axis must be one rotation order such as XYZ, got {' '.join(toks)!r}", ln)
        axis = toks[0].upper()
    vec = {}
    for key in ("position", "orientation"):
        if key in fields:
            toks, ln = fields[key]
            vec[key] = r.numbers(toks, 3, f"root {key}", ln)
        else:
            vec[key] = (0.0, 0.0, 0.0)
    return Root(tuple(up), axis, vec["position"], vec["orientation"])


def _parse_bonedata(r: _Reader, end: int, bone_lines: Dict[str, int]) -> List[Bone]:
    bones = []
    while r.i < end:
        s = r.lines[r.i].strip()
        if not s or _is_comment(s):
            r.i += 1
            continue
        if s.split()[0].lower() != "begin":
            r.fail(f"expected 'begin' (the start of a bone block) in ':bonedata', got {s.split()[0]!r}")
        begin = r.i + 1
        r.i += 1
        bones.append(_parse_bone(r, end, begin, bone_lines))
    return bones


def _parse_bone(r: _Reader, end: int, begin: int, bone_lines: Dict[str, int]) -> Bone:
    f: Dict[str, Tuple[List[str], int]] = {}
    extra = []
    limit_toks: List[Tuple[str, int]] = []
    in_limits = False
    closed = False
    while r.i < end:
        s = r.lines[r.i].strip()
        ln = r.i + 1
        if not s or _is_comment(s):
            r.i += 1
            continue
        toks = _tokens(s)
        if not toks:  # a line of only commas/parentheses
            r.i += 1
            continue
        key = toks[0].lower()
        if key == "end":
            closed = True
            r.i += 1
            break
        if key == "begin":
            r.fail(f"'begin' inside the bone block that starts on line {begin}: expected 'end' first")
        if in_limits and s.startswith("("):
            limit_toks += [(t, ln) for t in toks]
            r.i += 1
            continue
        in_limits = False
        if key in f or (key != "limits" and any(k == key for k, _ in extra)):
            r.fail(f"field {key!r} given twice in the bone block that starts on line {begin}")
        if key in _BONE_FIELDS:
            f[key] = (toks[1:], ln)
            if key == "limits":
                in_limits = True
                limit_toks = [(t, ln) for t in toks[1:]]
        else:
            extra.append((key, tuple(toks[1:])))
        r.i += 1
    if not closed:
        r.fail(f"the bone block that starts on line {begin} has no 'end'", max(1, r.i))
    end_line = r.i
    for key in ("name", "direction", "length", "axis"):
        if key not in f:
            r.fail(f"the bone block that starts on line {begin} has no {key!r} field", end_line)
    toks, ln = f["name"]
    if len(toks) != 1:
        r.fail(f"'name' needs one word, got {len(toks)}", ln)
    name = toks[0]
    if name == "root":
        r.fail("a bone may not be called 'root' (the root is the ':root' section)", ln)
    try:
        check_bone_name(name)
    except ValueError as exc:
        r.fail(str(exc), ln)
    if name in bone_lines:
        r.fail(f"bone {name!r} is defined twice (first on line {bone_lines[name]})", ln)
    bone_lines[name] = ln
    bid = None
    if "id" in f:
        toks, ln = f["id"]
        if len(toks) != 1 or not _INT.match(toks[0]):
            r.fail(f"bone {name!r}: 'id' needs one integer, got {' '.join(toks)!r}", ln)
        bid = int(toks[0])
    toks, ln = f["direction"]
    direction = r.numbers(toks, 3, f"bone {name!r} direction", ln)
    toks, ln = f["length"]
    (length,) = r.numbers(toks, 1, f"bone {name!r} length", ln)
    if length < 0:
        r.fail(f"bone {name!r} length must be >= 0, got {length!r}", ln)
    toks, ln = f["axis"]
    if len(toks) != 4:
        r.fail(f"bone {name!r} axis needs 3 angles and an order (e.g. 'axis 0 0 20 XYZ'), got {len(toks)} values", ln)
    axis = r.numbers(toks[:3], 3, f"bone {name!r} axis", ln)
    order = toks[3].upper()
    if sorted(order) != ["X", "Y", "Z"]:
        r.fail(f"bone {name!r} axis order must be a permutation of XYZ, got {toks[3]!r}", ln)
    dof: Tuple[str, ...] = ()
    if "dof" in f:
        toks, ln = f["dof"]
        dof = tuple(t.lower() for t in toks)
        if not dof:
            r.fail(f"bone {name!r}: 'dof' lists no channel; expected some of {' '.join(ALL_DOFS)}", ln)
        for d in dof:
            if d not in ALL_DOFS:
                r.fail(f"bone {name!r}: unknown dof {d!r}; expected some of {' '.join(ALL_DOFS)}", ln)
        if len(set(dof)) != len(dof):
            r.fail(f"bone {name!r}: a dof is repeated in {' '.join(dof)!r}", ln)
    limits: List[Tuple[float, float]] = []
    if "limits" in f:
        ln = f["limits"][1]
        if not dof:
            r.fail(f"bone {name!r} has 'limits' but no 'dof'", ln)
        if len(limit_toks) != 2 * len(dof):
            r.fail(f"bone {name!r} needs {len(dof)} limit pair{'s' if len(dof) != 1 else ''} (one per dof "
                   f"{' '.join(dof)}), got {len(limit_toks) / 2:g}", limit_toks[-1][1] if limit_toks else ln)
        vals = [r.number(t, f"bone {name!r} limits", tl, allow_inf=True) for t, tl in limit_toks]
        limits = list(zip(vals[0::2], vals[1::2]))
    return Bone(name, direction, length, axis, order, dof, tuple(limits), bid, tuple(extra))


def _parse_hierarchy(r: _Reader, end: int, defined, hier, parent_of) -> int:
    k = r.i
    lines = r.lines
    while k < end and (not lines[k].strip() or _is_comment(lines[k].strip())):
        k += 1
    if k >= end or lines[k].split()[0].lower() != "begin":
        got = lines[k].split()[0] if k < end else "the end of the section"
        r.fail(f"':hierarchy' must start with 'begin', got {got!r}", min(k, len(lines) - 1) + 1)
    k += 1
    closed = False
    while k < end:
        s = lines[k].strip()
        ln = k + 1
        k += 1
        if not s or _is_comment(s):
            continue
        toks = _tokens(s)
        if not toks:
            continue
        if toks[0].lower() == "end":
            closed = True
            end_line = ln
            if len(toks) > 1:
                r.fail(f"unexpected text after 'end' in ':hierarchy': {' '.join(toks[1:])!r}", ln)
            break
        p = toks[0]
        if len(toks) < 2:
            r.fail(f"hierarchy line needs a parent and at least one child, got only {p!r}", ln)
        if p != "root" and p not in defined:
            r.fail(f"hierarchy names an undefined bone {p!r} (not in ':bonedata')", ln)
        for c in toks[1:]:
            if c == "root":
                r.fail("'root' cannot be a child in ':hierarchy'", ln)
            if c not in defined:
                r.fail(f"hierarchy names an undefined bone {c!r} (not in ':bonedata')", ln)
            if c in parent_of:
                r.fail(f"bone {c!r} already has the parent {parent_of[c][0]!r} (line {parent_of[c][1]})", ln)
            if c == p:
                r.fail(f"bone {c!r} cannot be its own child", ln)
            parent_of[c] = (p, ln)
            hier.setdefault(p, []).append(c)
    if not closed:
        r.fail("':hierarchy' has no 'end'", max(1, min(end, len(lines))))
    # anything after 'end' up to the next section must be blank or a comment
    while k < end:
        s = lines[k].strip()
        if s and not _is_comment(s):
            r.fail(f"unexpected text after the end of ':hierarchy': {s.split()[0]!r}", k + 1)
        k += 1
    r.i = end
    return end_line


def read_asf(path) -> Skeleton:
    """Read an Acclaim ASF skeleton file.

    Parameters
    ----------
    path : str or path-like
        The ASF file to read.

    Returns
    -------
    Skeleton
        Bones, directions, lengths, axes, dofs and limits exactly as in the file; the
        ``:units`` section is kept but not applied.

    Raises
    ------
    ParseError
        For every malformed file, naming the file, the line and what was expected.
    OSError
        When the file cannot be read.
    """
    return parse_asf(Path(path).read_bytes(), path)


def _num(v: float) -> str:
    """Shortest text that reads back as the same float (``repr``)."""
    return repr(float(v))


def format_asf(skeleton: Skeleton) -> str:
    """The ASF text of ``skeleton`` (LF line ends); :func:`parse_asf` gives it back.

    Every section is written (``:units``, ``:documentation`` and ``:skin`` only when not
    empty), the bones in :attr:`Skeleton.file_order` with their extra fields, numbers
    with ``repr`` so that they read back as the same floats.

    Parameters
    ----------
    skeleton : Skeleton
        The skeleton to format.

    Returns
    -------
    str
        The text of the ASF file, ending with a line end.
    """
    out = [":version " + skeleton.version, ":name " + skeleton.name]
    if skeleton.units:
        out.append(":units")
        for k, v in skeleton.units.items():
            out.append(f"  {k} {_num(v) if isinstance(v, float) else v}")
    if skeleton.documentation:
        out.append(":documentation")
        out += [("  " + d) if d else "" for d in skeleton.documentation]
    rt = skeleton.root
    out += [":root", "  order " + " ".join(rt.order), "  axis " + rt.axis,
            "  position " + " ".join(map(_num, rt.position)),
            "  orientation " + " ".join(map(_num, rt.orientation)), ":bonedata"]
    for n in skeleton.file_order:
        b = skeleton.bones[n]
        out.append("  begin")
        if b.id is not None:
            out.append(f"    id {b.id}")
        out += [f"    name {b.name}", "    direction " + " ".join(map(_num, b.direction)),
                f"    length {_num(b.length)}", "    axis " + " ".join(map(_num, b.axis)) + " " + b.axis_order]
        if b.dof:
            out.append("    dof " + " ".join(b.dof))
        for i, (lo, hi) in enumerate(b.limits):
            out.append(("    limits " if i == 0 else "           ") + f"({_num(lo)} {_num(hi)})")
        for k, toks in b.extra:
            out.append(f"    {k} " + " ".join(toks))
        out.append("  end")
    out += [":hierarchy", "  begin"]
    for n in skeleton.bone_names:
        kids = skeleton.hierarchy.get(n, ())
        if kids:
            out.append(f"    {n} " + " ".join(kids))
    out.append("  end")
    if skeleton.skin:
        out.append(":skin")
        out += ["  " + s for s in skeleton.skin]
    return "\n".join(out) + "\n"


def write_asf(skeleton: Skeleton, path) -> None:
    """Write ``skeleton`` as an ASF file (LF line ends); reading it gives it back exactly.

    Parameters
    ----------
    skeleton : Skeleton
        The skeleton to write (see :func:`format_asf`).
    path : str or path-like
        The file to write (created or overwritten), UTF-8 encoded.

    Raises
    ------
    OSError
        When the file cannot be written.
    """
    Path(path).write_bytes(format_asf(skeleton).encode("utf-8", "surrogateescape"))
