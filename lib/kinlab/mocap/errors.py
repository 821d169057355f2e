"""The one exception a malformed ASF/AMC file raises."""

from __future__ import annotations

from pathlib import PurePath

__all__ = ["ParseError"]


class ParseError(ValueError):
    """A malformed ASF or AMC file.

    The message names the file and the 1-based line and says what was expected, e.g.
    ``"07_05.amc, line 12: bone 'lfemur' needs 3 values (rx ry rz), got 2"``.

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
    """The file name shown in messages: the last path component (``<string>`` as is)."""
    s = str(path)
    if s.startswith("<"):
        return s
    return PurePath(s).name or s
