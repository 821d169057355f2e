"""What crosses between the grader and a student's sandboxed process (kinlab.tools.wire): data, never code.

Decoding what a student's process sends must never run code in the grader and cannot make it
build anything but numbers, text, containers, arrays and the library's data objects; anything
malformed or oversized is a WireError.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from kinlab.tools import wire


def test_wire_round_trips_what_checkers_compare():
    from kinlab import mocap

    class Sub(np.ndarray):
        pass

    skel, walk = mocap.cmu_clip("14_24_f099-120")
    values = [None, True, 3, -2**70, 1.5, float("nan"), float("-inf"), 1 + 2j, "text", b"\x00\xff",
              [1, (2.0, "x")], {"a": np.arange(3)}, np.eye(3), np.zeros((0, 3)), np.array([1, 2], dtype=np.int32),
              np.float32(0.5), np.array([[1 + 1j]]), np.array([np.nan, 1.0]), np.eye(2).view(Sub),
              np.array([1.0, "a"], dtype=object), np.arange(6.0).reshape(2, 3).T, skel, walk]
    back = wire.loads(wire.dumps(values))
    for a, b in zip(values, back):
        if isinstance(a, np.ndarray):
            assert type(b) is np.ndarray and b.dtype == a.dtype and b.shape == a.shape
            assert list(np.ravel(a)) == list(np.ravel(b)) if a.dtype == object else \
                np.array_equal(np.asarray(a), b, equal_nan=True)
        elif isinstance(a, float) and np.isnan(a):
            assert np.isnan(b)
        elif isinstance(a, dict):
            assert np.array_equal(a["a"], b["a"])
        else:
            assert b == a and type(b) is type(a), (a, b)
    assert back[-1].skeleton == skel and back[-1] == walk


def test_wire_turns_objects_into_placeholders_a_checker_can_explain():
    import sympy

    gen = (i for i in range(3))
    back = wire.loads(wire.dumps([sympy.Float(1.5), gen, len, object()]))
    assert all(isinstance(b, wire.Foreign) for b in back)
    from kinlab.exercises._core import not_numbers

    assert "sympy Float" in not_numbers(back[0])
    assert "generator" in not_numbers(back[1])
    assert "did you forget to call it" in not_numbers(back[2])


@pytest.mark.parametrize("bad", [
    b"not json", b'{"$": "ndarray", "dtype": "|O", "shape": [1], "b64": ""}',          # object dtype as bytes
    b'{"$": "ndarray", "dtype": "<f8", "shape": [3], "b64": "AAAA"}',                  # bytes do not fit the shape
    b'{"$": "ndarray", "dtype": "<f8", "shape": [-1], "b64": ""}',
    b'{"$": "pickle", "data": "gASV"}', b'{"$": "float", "v": "__import__(\'os\')"}',
    b'[' * 5000 + b']' * 5000, json.dumps([[1]] * 300_000).encode(),
    b'{"$": "scalar", "dtype": "<f8", "b64": "AAAA"}', b'{"$": "dict", "items": [[1, 2]]}',
    b'{"$": "bigint", "v": "' + b"9" * 5000 + b'"}',
])
def test_wire_refuses_malformed_or_oversized_messages(bad):
    with pytest.raises(wire.WireError):
        wire.loads(bad)


def test_wire_refuses_cycles_and_depth_when_encoding():
    a = []
    a.append(a)
    with pytest.raises(wire.WireError):
        wire.dumps(a)
    deep = 0
    for _ in range(wire.MAX_DEPTH + 5):
        deep = [deep]
    with pytest.raises(wire.WireError):
        wire.dumps(deep)


