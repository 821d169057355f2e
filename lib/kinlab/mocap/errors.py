"""The one exception a malformed ASF/AMC file raises, and the warning for a cut-off AMC file."""

from __future__ import annotations

from pathlib import PurePath

__all__ = ["ParseError", "TruncatedFileWarning", "decode_text"]


class ParseError(ValueError):
    """A malformed ASF or AMC file.

    The message names the file and the 1-based line and says what was expected, e.g.
    ``"07_05.amc, line 12: bone 'lfemur' needs 3 values (rx ry rz), got 2"``.

    Parameters
    ----------
    reason : str
        What is wrong and what was expected, without the file and line.
    path : str or path-like
        The file as given to the reader (``"<string>"`` for text parsed from memory);
        the message shows only its last component (:func:`display_name`).
    line : int
        1-based line number of the offending line.

    Attributes
    ----------
    path : str
        The file as given to the reader (``"<string>"`` for text parsed from memory).
    line : int
        1-based line number of the offending line (for a missing section or an empty
        file, the last line of the file, at least 1).
    reason : str
        The message without the ``"file, line n: "`` prefix.
    """

    def __init__(self, reason: str, path, line: int):
        self.path = str(path)
        self.line = int(line)
        self.reason = reason
        super().__init__(f"{display_name(path)}, line {self.line}: {reason}")

    def __reduce__(self):  # keep pickling (multiprocessing, pytest-xdist) working
        return (type(self), (self.reason, self.path, self.line))


def display_name(path) -> str:
    """The file name shown in messages: the last path component (``<string>`` as is).

    Parameters
    ----------
    path : str or path-like
        The file as given to a reader, or a ``"<...>"`` placeholder.

    Returns
    -------
    str
        ``str(path)`` unchanged when it starts with ``<``, else its last path
        component (the whole text when that is empty).
    """
    s = str(path)
    if s.startswith("<"):
        return s
    return PurePath(s).name or s


class TruncatedFileWarning(UserWarning):
    """An AMC file ends in the middle of a frame, and ``truncated="drop"`` dropped that frame."""


_BOM = b"\xef\xbb\xbf"


def decode_text(data: bytes, path, what: str) -> bytes:
    """The bytes of an ASF/AMC file as UTF-8: a UTF-8 byte-order mark removed, UTF-16 re-encoded.

    Windows Notepad writes a byte-order mark (UTF-8) or, saved as "Unicode", UTF-16 with
    one. ``what`` ("ASF" or "AMC") and ``path`` are used in the error for UTF-16 that does
    not decode.

    Parameters
    ----------
    data : bytes
        The raw content of the file.
    path : str or path-like
        The file's name, for the error message.
    what : str
        The kind of file, ``"ASF"`` or ``"AMC"``, for the error message.

    Returns
    -------
    bytes
        ``data`` without a leading UTF-8 byte-order mark; UTF-16 data (a UTF-16
        byte-order mark first) re-encoded as UTF-8 (``surrogateescape``); anything else
        unchanged, not validated as UTF-8.

    Raises
    ------
    ParseError
        If ``data`` starts with a UTF-16 byte-order mark but does not decode as UTF-16
        (reported at line 1).
    """
    if data.startswith(_BOM):
        return data[len(_BOM):]
    if data.startswith((b"\xff\xfe", b"\xfe\xff")):
        try:
            return data.decode("utf-16").encode("utf-8", "surrogateescape")
        except UnicodeError:
            raise ParseError(f"the file starts with a UTF-16 byte-order mark but is not UTF-16 text; "
                             f"save the {what} file as UTF-8", path, 1) from None
    return data
