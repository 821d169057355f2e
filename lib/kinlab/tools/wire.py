"""What crosses between the grader and a sandboxed student process: plain data, never code.

``make grade`` runs each student's notebook in a sandbox and calls the student's functions
there with the checkers' inputs (:mod:`kinlab.tools.agent` on the inside,
:mod:`kinlab.tools.sandbox` on the outside). Both directions use this encoding, JSON with
tagged values, so that decoding what a student's process sends can never run code in the
grader (no :mod:`pickle`) and cannot make it build anything but:

* ``None``, ``bool``, ``int``, ``float`` (NaN and infinities included), ``complex``, ``str``,
  ``bytes``; lists, tuples and dicts with string keys;
* NumPy arrays and scalars of a numeric or boolean dtype (the bytes, the dtype and the shape;
  object arrays element by element);
* the library's data objects a checker compares: :class:`kinlab.mocap.Skeleton` (as ASF text,
  read back with the library's parser), :class:`kinlab.mocap.Motion` and
  :class:`kinlab.heading.WashedMotion` (their fields, rebuilt with their own constructors,
  which check them);
* anything else as a :class:`Foreign` placeholder: its type, its module and a short ``repr``,
  so that a checker can say what came back ("a sympy Float", "a function").

Limits (:data:`MAX_DEPTH`, :data:`MAX_ITEMS`, :data:`MAX_BYTES`, :data:`MAX_TEXT`) bound what a
message can make the grader allocate; going past one is an :class:`WireError`.
"""

from __future__ import annotations

import base64
import json
import math
import sys
from typing import Any

import numpy as np

__all__ = ["Foreign", "WireError", "encode", "decode", "dumps", "loads", "MAX_BYTES"]

#: Deepest nesting of containers.
MAX_DEPTH = 32
#: Most items in all containers of one message together.
MAX_ITEMS = 200_000
#: Largest message (bytes of JSON).
MAX_BYTES = 128 * 2**20
#: Longest text kept in a placeholder's ``repr``.
MAX_TEXT = 400
#: Dtypes an array may have (kind + item size), besides object arrays.
_DTYPES = {"b1", "i1", "i2", "i4", "i8", "u1", "u2", "u4", "u8", "f2", "f4", "f8", "c8", "c16"}


class WireError(ValueError):
    """A message that is not valid, or too big, for the wire format."""


class Foreign:
    """What a student's function returned that is not data: its type, module and a short ``repr``.

    A checker treats it like the object it stands for: :func:`kinlab.exercises._core.not_numbers`
    calls :meth:`why` ("expected numbers, got a sympy Float ...").

    Parameters
    ----------
    type_name : str
        The name of the object's type (``"Float"``, ``"function"``, ``"generator"``).
    module : str
        The module of the type (``"sympy.core.numbers"``, ``"builtins"``).
    text : str
        A short ``repr`` of the object.
    callable_ : bool
        Whether it was callable.
    """

    _kinlab_foreign = True

    def __init__(self, type_name: str, module: str, text: str, callable_: bool = False):
        self.type_name = str(type_name)[:100]
        self.module = str(module)[:100]
        self.text = str(text)[:MAX_TEXT]
        self.callable_ = bool(callable_)

    def why(self) -> str:
        """One sentence for the student: why this is not the numbers a checker expected.

        Returns
        -------
        str
            The sentence (sympy objects, functions and other objects each get their own).
        """
        if self.module.split(".")[0] == "sympy":
            return (f"expected NumPy numbers, got a sympy {self.type_name}: convert with "
                    "np.array(..., dtype=float), or use NumPy functions")
        if self.callable_:
            return f"expected numbers, got a function ({self.text}): did you forget to call it?"
        return f"expected numbers, got an object of type {self.type_name}: {self.text}"

    def __repr__(self):
        return self.text

    def __eq__(self, other):
        return isinstance(other, Foreign) and (self.type_name, self.module, self.text) == \
            (other.type_name, other.module, other.text)

    def __hash__(self):
        return hash((self.type_name, self.module, self.text))


def _short_repr(x) -> str:
    try:
        r = repr(x)
    except Exception:  # noqa: BLE001 - a student's __repr__ may raise
        r = f"<{type(x).__name__} object>"
    return r if len(r) <= MAX_TEXT else r[: MAX_TEXT - 3] + "..."


def _foreign(x) -> dict:
    t = type(x)
    return {"$": "foreign", "type": getattr(t, "__name__", "?"), "module": getattr(t, "__module__", "?") or "?",
            "repr": _short_repr(x), "callable": bool(callable(x))}


def _float(v: float):
    if math.isfinite(v):
        return v
    return {"$": "float", "v": "nan" if math.isnan(v) else ("inf" if v > 0 else "-inf")}


class _Budget:
    """What one message may hold: :data:`MAX_ITEMS` values, :data:`MAX_DEPTH` levels."""

    def __init__(self):
        self.items = 0

    def count(self, n=1):
        self.items += n
        if self.items > MAX_ITEMS:
            raise WireError(f"more than {MAX_ITEMS} values in one message")

    def enter(self, depth):
        if depth > MAX_DEPTH:
            raise WireError(f"nested deeper than {MAX_DEPTH} levels")
        self.count()


class _Encoder(_Budget):
    def __init__(self):
        super().__init__()
        self.active = set()

    def __call__(self, x, depth=0):
        self.enter(depth)
        if x is None or isinstance(x, (bool, str)):
            if isinstance(x, str) and len(x) > MAX_BYTES // 4:
                raise WireError("a text too long to send")
            return x
        if type(x) is int:
            return x if -(2**63) <= x < 2**63 else {"$": "bigint", "v": str(x)}
        if type(x) is float:
            return _float(x)
        if type(x) is complex:
            return {"$": "complex", "re": _float(x.real), "im": _float(x.imag)}
        if type(x) is bytes:
            return {"$": "bytes", "b64": base64.b64encode(x).decode("ascii")}
        if isinstance(x, np.ndarray):                   # a subclass (np.matrix) travels as its plain array
            return self.array(np.asarray(x) if type(x) is not np.ndarray else x, depth)
        if isinstance(x, np.generic) and type(x).__module__ == "numpy":
            key = f"{x.dtype.kind}{x.dtype.itemsize}"
            if key in _DTYPES:
                return {"$": "scalar", "dtype": x.dtype.str, "b64": base64.b64encode(x.tobytes()).decode("ascii")}
            return _foreign(x)
        ident = id(x)
        if type(x) in (list, tuple, dict):
            if ident in self.active:
                raise WireError("a container that contains itself")
            self.active.add(ident)
            try:
                if type(x) is dict:
                    if not all(type(k) is str for k in x):
                        return _foreign(x)
                    self.count(len(x))
                    return {"$": "dict", "items": [[k, self(v, depth + 1)] for k, v in x.items()]}
                self.count(len(x))
                items = [self(v, depth + 1) for v in x]
                return items if type(x) is list else {"$": "tuple", "items": items}
            finally:
                self.active.discard(ident)
        kind = _kinlab_kind(x)
        if kind is not None:
            return self.kinlab(kind, x, depth)
        return _foreign(x)

    def array(self, a, depth):
        key = f"{a.dtype.kind}{a.dtype.itemsize}"
        if a.dtype.kind == "O":
            self.count(a.size)
            return {"$": "objarray", "shape": list(a.shape), "items": [self(v, depth + 1) for v in a.ravel().tolist()]}
        if key not in _DTYPES or a.dtype.byteorder not in "=<|":
            if key in _DTYPES:                  # big-endian: the same numbers, little-endian
                return self.array(a.astype(a.dtype.newbyteorder("<")), depth)
            return _foreign(a)
        if a.nbytes > MAX_BYTES // 2:
            raise WireError(f"an array of {a.nbytes} bytes is too big to send")
        self.count(max(1, a.size // 64))
        return {"$": "ndarray", "dtype": a.dtype.str, "shape": list(a.shape),
                "b64": base64.b64encode(np.ascontiguousarray(a).tobytes()).decode("ascii")}

    def kinlab(self, kind, x, depth):
        if kind == "Skeleton":
            asf = sys.modules["kinlab.mocap.asf"].format_asf(x)
            return {"$": "Skeleton", "asf": asf}
        if kind == "Motion":
            return {"$": "Motion", "skeleton": self(x.skeleton, depth + 1),
                    "channels": self(dict(x.channels), depth + 1), "frame_numbers": self(x.frame_numbers, depth + 1),
                    "fps": self(x.fps, depth + 1), "header": self(list(x.header), depth + 1)}
        # WashedMotion: its dataclass fields
        fields = {f: getattr(x, f) for f in _WASHED_FIELDS}
        return {"$": "WashedMotion", "fields": self(fields, depth + 1)}


_WASHED_FIELDS = ("motion", "start_yaw", "start_xz", "delta_yaw", "delta_xz", "height", "rest", "method")


def _kinlab_kind(x):
    """``"Skeleton"``, ``"Motion"`` or ``"WashedMotion"`` for exactly those library classes (no subclass)."""
    t = type(x)
    name, module = getattr(t, "__name__", ""), getattr(t, "__module__", "")
    if module == "kinlab.mocap.skeleton" and name in ("Skeleton", "Motion"):
        return name
    if module == "kinlab.heading" and name == "WashedMotion":
        return name
    return None


def encode(value: Any) -> Any:
    """``value`` as JSON-ready data (see the module docstring).

    Parameters
    ----------
    value : object
        Anything: what it cannot carry becomes a :class:`Foreign` placeholder.

    Returns
    -------
    object
        Lists, dicts, strings and numbers only.

    Raises
    ------
    WireError
        If ``value`` is nested too deeply, holds too many values or too many bytes, or
        contains itself.
    """
    return _Encoder()(value)


class _Decoder(_Budget):
    def __init__(self, build_kinlab=True):
        super().__init__()
        self.build_kinlab = build_kinlab
        self._asf_cache = {}

    def __call__(self, x, depth=0):
        self.enter(depth)
        if x is None or isinstance(x, (bool, int, float, str)):
            return x
        if isinstance(x, list):
            self.count(len(x))
            return [self(v, depth + 1) for v in x]
        if not isinstance(x, dict):
            raise WireError(f"unexpected {type(x).__name__} in a message")
        tag = x.get("$")
        try:
            if tag == "float":
                if x["v"] not in ("nan", "inf", "-inf"):
                    raise WireError("a malformed float")
                return float(x["v"])
            if tag == "bigint":
                text = str(x["v"])
                if len(text) > 4000:
                    raise WireError("an integer too long")
                return int(text)
            if tag == "complex":
                return complex(self.number(x["re"]), self.number(x["im"]))
            if tag == "bytes":
                return base64.b64decode(x["b64"], validate=True)
            if tag == "tuple":
                items = x["items"]
                self.count(len(items))
                return tuple(self(v, depth + 1) for v in items)
            if tag == "dict":
                items = x["items"]
                self.count(len(items))
                out = {}
                for k, v in items:
                    if not isinstance(k, str):
                        raise WireError("a dict key that is not text")
                    out[k] = self(v, depth + 1)
                return out
            if tag == "ndarray":
                return self.array(x)
            if tag == "objarray":
                shape = self.shape(x["shape"])
                items = [self(v, depth + 1) for v in x["items"]]
                a = np.empty(len(items), dtype=object)
                a[:] = items
                return a.reshape(shape)
            if tag == "scalar":
                dtype = self.dtype(x["dtype"])
                data = base64.b64decode(x["b64"], validate=True)
                if len(data) != dtype.itemsize:
                    raise WireError("a scalar of the wrong size")
                return np.frombuffer(data, dtype=dtype)[0].copy()
            if tag == "foreign":
                return Foreign(x.get("type", "?"), x.get("module", "?"), x.get("repr", ""), bool(x.get("callable")))
            if tag in ("Skeleton", "Motion", "WashedMotion"):
                return self.kinlab(tag, x, depth)
        except WireError:
            raise
        except (KeyError, TypeError, ValueError, AttributeError, IndexError) as exc:
            raise WireError(f"a malformed {tag or 'value'}: {type(exc).__name__}: {exc}") from None
        raise WireError(f"unknown tag {tag!r}")

    @staticmethod
    def number(v):
        if isinstance(v, dict) and v.get("$") == "float" and v.get("v") in ("nan", "inf", "-inf"):
            return float(v["v"])
        if isinstance(v, (int, float)) and not isinstance(v, bool):
            return float(v)
        raise WireError("a complex part that is not a number")

    @staticmethod
    def dtype(text):
        dtype = np.dtype(str(text))
        if f"{dtype.kind}{dtype.itemsize}" not in _DTYPES or dtype.byteorder not in "=<|":
            raise WireError(f"dtype {text!r} is not allowed")
        return dtype

    def shape(self, shape):
        if not isinstance(shape, list) or len(shape) > 32 or not all(type(n) is int and n >= 0 for n in shape):
            raise WireError("a malformed shape")
        return tuple(shape)

    def array(self, x):
        dtype = self.dtype(x["dtype"])
        shape = self.shape(x["shape"])
        data = base64.b64decode(x["b64"], validate=True)
        n = math.prod(shape)
        if len(data) != n * dtype.itemsize:
            raise WireError("an array whose bytes do not match its shape")
        self.count(max(1, n // 64))
        return np.frombuffer(data, dtype=dtype).reshape(shape).copy()

    def kinlab(self, tag, x, depth):
        if not self.build_kinlab:
            return Foreign(tag, "kinlab", f"<{tag}>")
        from kinlab import mocap  # optional: only messages holding clips need the library's models

        if tag == "Skeleton":
            asf = x["asf"]
            if not isinstance(asf, str):
                raise WireError("a skeleton that is not ASF text")
            if asf not in self._asf_cache:
                self._asf_cache[asf] = mocap.parse_asf(asf, path="<the skeleton your function returned>")
            return self._asf_cache[asf]
        if tag == "Motion":
            skel = self(x["skeleton"], depth + 1)
            if not isinstance(skel, mocap.Skeleton):
                raise WireError("a motion without a skeleton")
            return mocap.Motion(skel, self(x["channels"], depth + 1), self(x["frame_numbers"], depth + 1),
                                self(x["fps"], depth + 1), self(x["header"], depth + 1))
        from kinlab import heading  # optional: as above

        fields = self(x["fields"], depth + 1)
        if not isinstance(fields, dict) or set(fields) != set(_WASHED_FIELDS):
            raise WireError("a WashedMotion with other fields")
        return heading.WashedMotion(**fields)


def decode(data: Any, build_kinlab: bool = True) -> Any:
    """The value :func:`encode` made ``data`` from.

    Parameters
    ----------
    data : object
        JSON-ready data (from :func:`loads`).
    build_kinlab : bool, default True
        Rebuild skeletons, motions and washed motions (the grader); False leaves them as
        placeholders (for a quick look without the library's models).

    Returns
    -------
    object
        The value; objects that could not travel are :class:`Foreign` placeholders.

    Raises
    ------
    WireError
        If ``data`` is malformed or past a limit. A skeleton that does not parse raises the
        library's :class:`kinlab.mocap.ParseError`, a motion or washed motion that does not
        fit together the constructor's ``ValueError`` or ``TypeError``.
    """
    return _Decoder(build_kinlab)(data)


def dumps(value: Any) -> bytes:
    """``value`` encoded as UTF-8 JSON bytes.

    Parameters
    ----------
    value : object
        Anything :func:`encode` takes.

    Returns
    -------
    bytes
        The message.

    Raises
    ------
    WireError
        As :func:`encode`, and when the message is longer than :data:`MAX_BYTES`.
    """
    data = json.dumps(encode(value), separators=(",", ":"), allow_nan=False).encode("utf-8")
    if len(data) > MAX_BYTES:
        raise WireError(f"a message of {len(data)} bytes is too big (the limit is {MAX_BYTES})")
    return data


def loads(data: bytes, build_kinlab: bool = True) -> Any:
    """The value of a message made by :func:`dumps`.

    Parameters
    ----------
    data : bytes
        The message.
    build_kinlab : bool, default True
        As for :func:`decode`.

    Returns
    -------
    object
        The value.

    Raises
    ------
    WireError
        If the message is too long, not JSON, or malformed.
    """
    if len(data) > MAX_BYTES:
        raise WireError(f"a message of {len(data)} bytes is too big")
    try:
        raw = json.loads(data)
    except (ValueError, RecursionError) as exc:
        raise WireError(f"not a message: {type(exc).__name__}") from None
    return decode(raw, build_kinlab)
