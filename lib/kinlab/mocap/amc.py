"""Reading and writing Acclaim motion files (AMC).

An AMC file is a header (comment lines starting with ``#`` and keywords such as
``:FULLY-SPECIFIED`` and ``:DEGREES``) followed by frames: a line holding only the frame
number, then one line per bone with dofs, ``bone v1 v2 ...``, the values in the
ASF's dof order (the root's in its ``order``). There is no frame count, no frame rate and
no end marker; frame numbers may start anywhere; bones without dofs are absent.

Reading is done in two passes. The fast pass takes the whole file at once: it learns the
bone order from the first frame, checks every line against that layout with list
operations, and converts every number in one go. Whenever anything does not fit (a
malformed line, but also a legal file whose bones change order between frames) the
careful pass reads the file line by line: it accepts exactly the same files and, for a
malformed one, raises :class:`~kinlab.mocap.ParseError` at the first bad line.

Values are never clipped to the ASF limits and never wrapped.
"""

from __future__ import annotations

import math
import re
import warnings
from itertools import chain, repeat
from pathlib import Path
from typing import Dict, List, Optional

import numpy as np

from .errors import ParseError, TruncatedFileWarning, decode_text, display_name
from .skeleton import Motion, Skeleton

__all__ = ["read_amc", "parse_amc", "write_amc", "format_amc"]

_NUMBER = re.compile(rb"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?\Z")
_INT = re.compile(rb"[+-]?\d+\Z")
_NONFINITE = {b"nan", b"inf", b"infinity"}
_INT_MAX = 2 ** 63 - 1


def _text(tok: bytes) -> str:
    return tok.decode("utf-8", "surrogateescape")


def _header_end(lines) -> int:
    """Index of the first line that is neither blank, a comment nor a keyword."""
    for k, line in enumerate(lines):
        toks = line.split(None, 1)
        if toks and not toks[0].startswith(b"#") and not toks[0].startswith(b":"):
            return k
    return len(lines)


def _header_lines(lines, h) -> List[str]:
    return [_text(lines[k]).strip() for k in range(h) if lines[k].strip()]


TRUNCATED = ("error", "drop")


def parse_amc(data, skeleton: Skeleton, fps: float = 120.0, path="<string>", truncated: str = "error") -> Motion:
    """Parse AMC text or bytes (see :func:`read_amc`); ``path`` is used in messages.

    A leading byte-order mark is ignored, and bytes starting with a UTF-16 byte-order
    mark are decoded as UTF-16.

    Parameters
    ----------
    data : str or bytes-like
        The content of an AMC file (``str``, ``bytes``, ``bytearray`` or
        ``memoryview``), not a file name.
    skeleton : Skeleton
        The clip's skeleton (from :func:`~kinlab.mocap.read_asf`): it gives each bone's
        dofs.
    fps : float, optional
        Frames per second, positive (AMC files do not record it; default 120).
    path : str or path-like, optional
        The name shown in error messages and warnings (default ``"<string>"``).
    truncated : {"error", "drop"}, optional
        What to do with data cut off in the middle of its last frame, as for
        :func:`read_amc` (default ``"error"``).

    Returns
    -------
    Motion
        ``channels[name]`` is an ``(F, n)`` array of the values in dof order (raw
        numbers: degrees unless the header says ``:RADIANS``, raw ASF length units);
        ``frame_numbers`` as written; ``header`` the header lines.

    Raises
    ------
    ParseError
        For malformed data (as :func:`read_amc`), or a ``str`` that looks like an
        ``.amc`` file name rather than the file's text.
    TypeError
        If ``data`` is not text or bytes, or ``skeleton`` is not a Skeleton.
    ValueError
        If ``fps`` is not a positive finite number or ``truncated`` is not one of
        ``"error"``, ``"drop"``.

    Warns
    -----
    TruncatedFileWarning
        With ``truncated="drop"``, when the cut-off last frame was dropped.
    """
    return _parse_amc(data, skeleton, fps, path, truncated, stacklevel=3)


def _parse_amc(data, skeleton, fps, path, truncated, stacklevel):
    if isinstance(data, str):
        if _looks_like_a_file_name(data):
            raise ParseError(f"got the file name {data.strip()!r}, not the file's text: read_amc(path, skeleton) "
                             "reads a file", path, 1)
        data = data.encode("utf-8", "surrogateescape")
    elif isinstance(data, (bytearray, memoryview)):
        data = bytes(data)
    elif not isinstance(data, bytes):
        raise TypeError(f"parse_amc takes the text of an AMC file (str or bytes), got {type(data).__name__}; "
                        "read_amc(path, skeleton) reads a file")
    if not isinstance(skeleton, Skeleton):
        raise TypeError(f"skeleton must be a Skeleton (from read_asf), got {type(skeleton).__name__}")
    fps = float(fps)
    if not math.isfinite(fps) or fps <= 0:
        raise ValueError(f"fps must be a positive number, got {fps!r}")
    if truncated not in TRUNCATED:
        raise ValueError(f"truncated must be 'error' or 'drop', got {truncated!r}")
    data = decode_text(data, path, "AMC")
    lines = data.splitlines()
    h = _header_end(lines)
    header = _header_lines(lines, h)
    # float() and int() read "1_0" as 10; the careful pass rejects it, so keep such files there
    fast = None if data.count(b"_") > sum(lines[k].count(b"_") for k in range(h)) else _parse_fast(lines, h, skeleton)
    if fast is not None:
        frames, channels = fast
    else:
        rows = list(map(bytes.split, lines))
        try:
            frames, channels = _parse_careful(rows, h, skeleton, path)
        except ParseError as err:
            cut = _cut_in_last_frame(rows, h, skeleton, path, err)
            if cut is None:
                raise
            k, frames, channels = cut
            number = _text(rows[k][0])
            if truncated == "error":
                reader = "parse_amc(data, skeleton" if str(path).startswith("<") else "read_amc(path, skeleton"
                raise ParseError(f"{err.reason}; the file ends in the middle of frame {number}: "
                                 f"{reader}, truncated='drop') reads its {len(frames)} complete "
                                 f"frame{'s' if len(frames) != 1 else ''}", path, err.line) from None
            warnings.warn(f"{display_name(path)} ends in the middle of frame {number} (line {k + 1}): read its "
                          f"{len(frames)} complete frame{'s' if len(frames) != 1 else ''} and dropped that one "
                          f"({err.reason})", TruncatedFileWarning, stacklevel=stacklevel)
    return Motion(skeleton, channels, frames, fps, header)


def _looks_like_a_file_name(text: str) -> bool:
    s = text.strip()
    return bool(s) and "\n" not in s and "\r" not in s and s.lower().endswith(".amc")


def _cut_in_last_frame(rows, h, skeleton, path, err):
    """``(k, frames, channels)`` when ``err`` comes from a last frame cut off at the end of the file.

    ``k`` is the row of the last frame number; the frames and channels are those of the
    complete frames before it. ``None`` when the error is anything else: a bad line
    before the last frame, or a last line that no cut can explain (too many values, a
    bone that no bone name starts with).
    """
    ints = [i for i in range(h, len(rows)) if len(rows[i]) == 1 and _INT.match(rows[i][0])]
    if not ints:
        return None
    k = ints[-1]
    last = max(i for i in range(len(rows)) if rows[i])
    bad = err.line - 1
    if bad == last and last > k:
        # the error is on the last line: it must be the start of a bone line the frame lacks
        toks = rows[last]
        name = _text(toks[0])
        seen = {_text(r[0]) for r in rows[k + 1:last] if r}
        bone = skeleton.bones.get(name)
        if bone is not None:
            if name in seen or len(toks) - 1 > len(bone.dof):
                return None
        elif len(toks) > 1 or not any(b.startswith(name) and b not in seen for b in skeleton.dof_bones):
            return None
    elif bad != k:                                # k: the last frame lacks bones (cut at a line end)
        return None
    try:
        frames, channels = _parse_careful(rows[:k], h, skeleton, path)
    except ParseError:
        return None
    return k, frames, channels


def _body_tokens(body, counts):
    """All tokens of the body lines, if each line has exactly ``counts[k]`` tokens (else None).

    Files written with single spaces (every CMU file, and :func:`write_amc`) are checked
    by counting spaces and split in one call; anything else is split line by line.
    """
    if list(map(bytes.count, body, repeat(b" "))) == [c - 1 for c in counts]:
        # one space between tokens on every line (a tab or a double space changes the
        # count, and a token with a tab in it fails to convert later)
        return b" ".join(body).split(b" ")
    rows = list(map(bytes.split, body))
    if list(map(len, rows)) != counts:
        return None
    return list(chain.from_iterable(rows))


def _parse_fast(lines, h, skeleton):
    """The whole-file pass: ``None`` when anything does not fit the first frame's layout."""
    body = lines[h:]
    while body and not body[-1].strip():
        body.pop()
    if not body or len(body[0].split()) != 1:
        return None
    # the first frame's layout: bone lines until the next single-token line
    layout = []
    for line in body[1:]:
        toks = line.split()
        if len(toks) <= 1:
            break
        layout.append(toks[0])
    B = len(layout)
    names = [_text(t) for t in layout]
    want = skeleton.dof_bones
    if B != len(want) or set(names) != set(want):
        return None
    period = B + 1
    if len(body) % period:
        return None
    F = len(body) // period
    dofs = [len(skeleton.bones[n].dof) for n in names]
    pattern = [1] + [n + 1 for n in dofs]          # tokens per line in one frame
    flat = _body_tokens(body, pattern * F)
    if flat is None:
        return None
    K = sum(pattern)                               # tokens per frame
    tokens = np.array(flat, dtype=object).reshape(F, K)
    starts = np.cumsum([0] + pattern[:-1])         # each line's first token within a frame
    for j, name in enumerate(layout):
        if not np.all(tokens[:, starts[j + 1]] == name):
            return None
    frame_toks = tokens[:, 0].tolist()
    if not all(map(_INT.match, frame_toks)):
        return None
    ints = list(map(int, frame_toks))
    if max(map(abs, ints)) > _INT_MAX:
        return None
    frames = np.array(ints, dtype=np.int64)
    # the values: every column but the frame number and the names
    offs = np.concatenate([np.arange(s + 1, s + 1 + n) for s, n in zip(starts[1:], dofs)])
    try:
        values = tokens[:, offs].astype(np.float64)  # float() of each token
    except (ValueError, TypeError):
        return None
    if not np.all(np.isfinite(values)):  # float() also reads nan, inf and infinity
        return None
    channels = {}
    c = 0
    for name, n in zip(names, dofs):
        channels[name] = values[:, c:c + n]
        c += n
    return frames, channels


def _parse_careful(rows, h, skeleton: Skeleton, path):
    """The line-by-line pass: the same result as the fast pass, or a ParseError."""
    want = skeleton.dof_bones
    bones = skeleton.bones
    store: Dict[str, List[float]] = {n: [] for n in want}
    frames: List[int] = []
    current: Optional[Dict[str, int]] = None
    frame_line = 0

    def fail(reason, line):
        raise ParseError(reason, path, line)

    def close(line_of_frame):
        missing = [n for n in want if n not in current]
        if missing:
            more = f" (and {len(missing) - 1} more)" if len(missing) > 1 else ""
            fail(f"frame {frames[-1]} has no line for bone {missing[0]!r}{more}: expected one line for each "
                 f"bone with dofs in every frame", line_of_frame)

    for k in range(h, len(rows)):
        toks = rows[k]
        ln = k + 1
        if not toks:
            continue
        first = toks[0]
        if first.startswith(b"#"):
            continue
        if first.startswith(b":"):
            fail(f"keyword {_text(first)!r} after the first frame: keywords belong in the header", ln)
        if len(toks) == 1 and _INT.match(first):
            if current is not None:
                close(frame_line)
            if abs(int(first)) > _INT_MAX:
                fail(f"frame number {_text(first)} is too large (at most {_INT_MAX})", ln)
            frames.append(int(first))
            current = {}
            frame_line = ln
            continue
        name = _text(first)
        if current is None:
            if len(toks) == 1:
                fail(f"expected a frame number (an integer), got {name!r}", ln)
            fail(f"expected a frame number (an integer) before the first bone line, got {name!r}", ln)
        if name not in bones:
            if len(toks) == 1 and _NUMBER.match(first):
                fail(f"expected a frame number (an integer) or a bone line, got {name!r}", ln)
            fail(f"unknown bone {name!r}: the skeleton has no bone of that name", ln)
        dof = bones[name].dof
        if not dof:
            fail(f"bone {name!r} has no dof in the skeleton, so it takes no values", ln)
        if name in current:
            fail(f"bone {name!r} appears twice in frame {frames[-1]} (first on line {current[name]})", ln)
        got = len(toks) - 1
        if got != len(dof):
            fail(f"bone {name!r} needs {len(dof)} value{'s' if len(dof) != 1 else ''} ({' '.join(dof)}), "
                 f"got {got}", ln)
        vals = []
        for d, t in zip(dof, toks[1:]):
            if _NUMBER.match(t):
                v = float(t)
                if not math.isfinite(v):
                    fail(f"bone {name!r} {d}: {_text(t)!r} is not a finite number", ln)
            elif t.lower().lstrip(b"+-") in _NONFINITE:
                fail(f"bone {name!r} {d}: {_text(t)!r} is not a finite number", ln)
            else:
                fail(f"bone {name!r} {d}: expected a number, got {_text(t)!r}", ln)
            vals.append(v)
        store[name].extend(vals)
        current[name] = ln
    if current is None:
        if not any(rows):
            fail("the file is empty: expected an AMC header and frames (a frame number line, then one "
                 "line per bone)", max(1, len(rows)))
        # a header and no frame: a motion of zero frames (what format_amc writes for one)
        return np.zeros(0, dtype=np.int64), {n: np.zeros((0, len(bones[n].dof))) for n in want}
    close(frame_line)
    F = len(frames)
    channels = {n: np.array(store[n], dtype=np.float64).reshape(F, len(bones[n].dof)) for n in want}
    return np.array(frames, dtype=np.int64), channels


def read_amc(path, skeleton: Skeleton, fps: float = 120.0, truncated: str = "error") -> Motion:
    """Read an Acclaim AMC motion file.

    Parameters
    ----------
    path : str or path-like
        The AMC file to read.
    skeleton : Skeleton
        The clip's skeleton (from :func:`read_asf`): it gives each bone's dofs.
    fps : float, optional
        Frames per second (AMC files do not record it; CMU captured at 120 Hz, the
        default).
    truncated : {"error", "drop"}, optional
        What to do with a file cut off in the middle of its last frame (a copy or
        download that stopped early): ``"error"`` raises a :class:`ParseError` that says
        so and how many frames are complete; ``"drop"`` returns the complete frames and
        warns (:class:`~kinlab.mocap.TruncatedFileWarning`).

    Returns
    -------
    Motion
        ``channels[name]`` is an ``(F, n)`` array of the file's values in dof order;
        ``frame_numbers`` as written in the file.

    Raises
    ------
    ParseError
        For every malformed file, naming the file, the line and what was expected: a
        bone line with too few or too many values, a value that is not a finite number,
        an unknown bone, a bone twice in one frame, a frame without a bone, an empty
        file. A file with a header and no frame gives a motion of zero frames.
    OSError
        When the file cannot be read.
    """
    return _parse_amc(Path(path).read_bytes(), skeleton, fps, path, truncated, stacklevel=3)


def format_amc(motion: Motion) -> str:
    """The AMC text of ``motion`` (LF line ends); :func:`parse_amc` gives it back exactly.

    Values are written with ``repr`` (the shortest text that reads back as the same
    float), in the skeleton's bone order, after the motion's header lines.

    Parameters
    ----------
    motion : Motion
        The motion to format (its skeleton gives the bone order and dofs).

    Returns
    -------
    str
        The header lines, then for each frame its number and one line per dof bone.
        A motion of zero frames gives only the header.

    Raises
    ------
    ValueError
        If a channel holds NaN or infinity, or the motion has no frames and no header
        (the text would be empty, which :func:`parse_amc` refuses).
    """
    skel = motion.skeleton
    names = skel.dof_bones
    F = motion.num_frames
    values = np.concatenate([motion.channels[n] for n in names], axis=1) if F else np.zeros((0, 0))
    if not np.all(np.isfinite(values)):
        bad = next(n for n in names if not np.all(np.isfinite(motion.channels[n])))
        raise ValueError(f"channels[{bad!r}] holds NaN or infinity, which an AMC file cannot store")
    head = "".join(h + "\n" for h in motion.header)
    if F == 0:
        if not head:
            raise ValueError("a motion with no frames and no header lines would be an empty file, which "
                             "parse_amc refuses (an empty file is taken for a mistake); give it a header "
                             "line such as ':FULLY-SPECIFIED'")
        return head
    # one str.format template for all frames; braces in a bone name are escaped
    frame = "{}\n" + "".join(n.replace("{", "{{").replace("}", "}}") + " {!r}" * len(skel.bones[n].dof) + "\n"
                             for n in names)
    cells = np.empty((F, 1 + values.shape[1]), dtype=object)
    cells[:, 0] = motion.frame_numbers.tolist()
    cells[:, 1:] = values.tolist()
    return head + (frame * F).format(*cells.ravel().tolist())


def write_amc(motion: Motion, path) -> None:
    """Write ``motion`` as an AMC file (LF line ends); reading it gives it back exactly.

    Parameters
    ----------
    motion : Motion
        The motion to write (see :func:`format_amc`).
    path : str or path-like
        The file to write (created or overwritten), UTF-8 encoded.

    Raises
    ------
    ValueError
        As :func:`format_amc` (nothing is written then).
    OSError
        When the file cannot be written.
    """
    Path(path).write_bytes(format_amc(motion).encode("utf-8", "surrogateescape"))
