"""Grading hooks of the checker core: records for ``make grade``, raising for nbgrader.

The hooks are read from the environment when ``kinlab.exercises._core`` is imported, so each
test runs a fresh Python in a subprocess.
"""

import json
import os
import subprocess
import sys
import textwrap

import pytest

from kinlab.exercises import _core


def run_python(code, tmp_path, **env):
    full = {k: v for k, v in os.environ.items()
            if k not in (_core.GRADING_ENV, _core.GRADING_RAISE_ENV, _core.NBGRADER_ENV, _core.GRADING_TIME_LIMIT_ENV)}
    full.update(env)
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], cwd=tmp_path, env=full,
                          capture_output=True, text=True, timeout=120)


def records(path):
    return [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines()]


def test_settings_from_the_environment():
    assert _core.grading_settings({}) == {"record": None, "raise": False}
    assert _core.grading_settings({"KINLAB_GRADING": "/x.jsonl"}) == {"record": "/x.jsonl", "raise": False}
    assert _core.grading_settings({"KINLAB_GRADING_RAISE": "1"})["raise"]
    assert not _core.grading_settings({"KINLAB_GRADING_RAISE": "0"})["raise"]
    assert _core.grading_settings({"NBGRADER_EXECUTION": "autograde"})["raise"]
    assert _core.grading_settings({"NBGRADER_EXECUTION": "validate"})["raise"]


def test_not_grading_changes_nothing():
    """In the notebooks (no grading variables) checkers are the plain functions and print feedback."""
    from kinlab.exercises import start

    if _core._GRADING["record"] or _core._GRADING["raise"]:
        pytest.skip("this test process itself runs in grading mode")
    assert not getattr(start.check_rotate_point_2d, "_kinlab_graded", False)
    result = start.check_rotate_point_2d(lambda p, a: p)
    assert result.status == "failed"


def test_every_checker_records_under_its_own_name(tmp_path):
    """make_checker checkers and the notebook-10 function checkers, imported either way, renamed
    student functions, a checker that raises: one line each, named after the checker."""
    log = tmp_path / "checks.jsonl"
    proc = run_python("""
        import numpy as np
        from kinlab.exercises.start import check_rotate_point_2d
        from kinlab.exercises import check_nearest_rotation          # re-exported by the package
        from kinlab.exercises import yaw

        def my_own_name(p, a):
            return np.array([np.cos(a) * p[0] - np.sin(a) * p[1], np.sin(a) * p[0] + np.cos(a) * p[1]])

        check_rotate_point_2d(my_own_name)
        check_nearest_rotation(lambda M: M)
        yaw.check_heading_of(lambda M: 0.0)
        yaw.check_reanimate_root(lambda W, y, p: None)             # the second argument is missing
        def stub(p, a):
            raise NotImplementedError
        check_rotate_point_2d(stub)
        try:
            check_rotate_point_2d()
        except TypeError:
            print("raised on")
    """, tmp_path, KINLAB_GRADING=str(log))
    assert proc.returncode == 0, proc.stderr
    assert "raised on" in proc.stdout
    got = [(r["checker"], r["status"]) for r in records(log)]
    assert got == [("check_rotate_point_2d", "passed"), ("check_nearest_rotation", "failed"),
                   ("check_heading_of", "failed"), ("check_reanimate_root", "error"),
                   ("check_rotate_point_2d", "not implemented"), ("check_rotate_point_2d", "error")]
    first = records(log)[0]
    assert first["module"] == "kinlab.exercises.start" and first["passed"] is True
    assert "passed all" in first["message"]
    assert "missing 1 required positional argument" in records(log)[-1]["message"]


def test_raise_mode_raises_check_failed_and_passes_quietly(tmp_path):
    proc = run_python("""
        from kinlab.exercises.start import check_rotate_point_2d
        from kinlab.exercises._core import CheckFailed
        from kinlab.transforms import rotation_2d
        ok = check_rotate_point_2d(lambda p, a: rotation_2d(a) @ p * 1.0 + 0.0)
        print("passed:", ok.status)
        try:
            check_rotate_point_2d(lambda p, a: p)
        except CheckFailed as exc:
            print("CheckFailed:", exc.result.status, str(exc).splitlines()[0])
        try:
            check_rotate_point_2d(lambda p, a: p)
        except AssertionError:
            print("an AssertionError too")
    """, tmp_path, NBGRADER_EXECUTION="autograde")
    assert proc.returncode == 0, proc.stderr
    assert "CheckFailed: failed ✘ rotate_point_2d is not right yet" in proc.stdout
    assert "an AssertionError too" in proc.stdout
    assert "passed:" in proc.stdout


def test_time_limit_from_the_environment_stops_a_loop(tmp_path):
    log = tmp_path / "checks.jsonl"
    proc = run_python("""
        from kinlab.exercises.start import check_rotate_point_2d
        def loops(p, a):
            while True:
                pass
        print(check_rotate_point_2d(loops).status)
    """, tmp_path, KINLAB_GRADING=str(log), KINLAB_GRADING_TIME_LIMIT="0.5")
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "timed out"
    assert records(log)[0]["status"] == "timed out" and "stopped after 0.5 s" in records(log)[0]["message"]


def test_nested_checker_calls_record_once(tmp_path):
    log = tmp_path / "checks.jsonl"
    proc = run_python("""
        from kinlab.exercises import _core
        from kinlab.exercises.start import check_rotate_point_2d
        outer = _core.graded(lambda f: check_rotate_point_2d(f), "check_outer", "tests")
        outer(lambda p, a: p)
    """, tmp_path, KINLAB_GRADING=str(log))
    assert proc.returncode == 0, proc.stderr
    assert [r["checker"] for r in records(log)] == ["check_outer"]


def test_helpers_imported_from_the_core_are_not_wrapped(tmp_path):
    proc = run_python("""
        from kinlab.exercises import yaw, _core
        print(getattr(yaw.check_function, "_kinlab_graded", False),
              getattr(yaw.check_wash_clip, "_kinlab_graded", False))
    """, tmp_path, KINLAB_GRADING=str(tmp_path / "x.jsonl"))
    assert proc.stdout.split() == ["False", "True"], proc.stderr
