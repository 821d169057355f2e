"""Grading hooks of the checker core: raising for nbgrader, and nothing else.

``make grade`` runs the checkers in the grader's own process (tests/test_grade_class.py); the
student's kernel takes no part in a verdict. The old record file (``KINLAB_GRADING``: every
checker appended its verdict to a file the grader believed) is gone, since a student's cell
could append "passed" lines to it. What stays is nbgrader's route: under ``nbgrader autograde``
a checker that does not pass raises, so its test cell scores 0.

The hooks are read from the environment when ``kinlab.exercises._core`` is imported, so each
test runs a fresh Python in a subprocess.
"""

import os
import subprocess
import sys
import textwrap

import pytest

from kinlab.exercises import _core

ENV_NAMES = (_core.GRADING_RAISE_ENV, _core.NBGRADER_ENV, _core.GRADING_TIME_LIMIT_ENV, "KINLAB_GRADING")


def run_python(code, tmp_path, **env):
    full = {k: v for k, v in os.environ.items() if k not in ENV_NAMES}
    full.update(env)
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], cwd=tmp_path, env=full,
                          capture_output=True, text=True, timeout=120)


def test_settings_from_the_environment():
    assert _core.grading_settings({}) == {"raise": False}
    assert _core.grading_settings({"KINLAB_GRADING_RAISE": "1"})["raise"]
    assert not _core.grading_settings({"KINLAB_GRADING_RAISE": "0"})["raise"]
    assert _core.grading_settings({"NBGRADER_EXECUTION": "autograde"})["raise"]
    assert _core.grading_settings({"NBGRADER_EXECUTION": "validate"})["raise"]
    assert _core.grading_settings({"KINLAB_GRADING": "/x.jsonl"}) == {"raise": False}


def test_not_grading_changes_nothing():
    """In the notebooks (no grading variables) checkers are the plain functions and print feedback."""
    from kinlab.exercises import start

    if _core._GRADING["raise"]:
        pytest.skip("this test process itself runs in raise mode")
    assert not getattr(start.check_rotate_point_2d, "_kinlab_graded", False)
    result = start.check_rotate_point_2d(lambda p, a: p)
    assert result.status == "failed"


def test_the_old_record_file_is_not_written_any_more(tmp_path):
    """A checker in a student's kernel writes no verdict anywhere, whatever the environment says."""
    log = tmp_path / "checks.jsonl"
    proc = run_python("""
        from kinlab.exercises.start import check_rotate_point_2d
        from kinlab.exercises import _core
        print(check_rotate_point_2d(lambda p, a: p).status, hasattr(_core, "_record"))
    """, tmp_path, KINLAB_GRADING=str(log))
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split() == ["failed", "False"] and not log.exists()


def test_raise_mode_raises_check_failed_and_passes_quietly(tmp_path):
    proc = run_python("""
        import numpy as np
        from kinlab.exercises.start import check_rotate_point_2d
        from kinlab.exercises._core import CheckFailed
        def mine(p, a):
            return np.array([np.cos(a) * p[0] - np.sin(a) * p[1], np.sin(a) * p[0] + np.cos(a) * p[1]])
        ok = check_rotate_point_2d(mine)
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
    assert "passed: passed" in proc.stdout


def test_time_limit_from_the_environment_stops_a_loop(tmp_path):
    proc = run_python("""
        from kinlab.exercises.start import check_rotate_point_2d
        def loops(p, a):
            while True:
                pass
        r = check_rotate_point_2d(loops)
        print(r.status, "|", r.message.splitlines()[0])
    """, tmp_path, KINLAB_GRADING_TIME_LIMIT="0.5")
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.startswith("timed out |") and "stopped after 0.5 s" in proc.stdout


def test_nested_checker_calls_raise_once(tmp_path):
    proc = run_python("""
        from kinlab.exercises import _core
        from kinlab.exercises.start import check_rotate_point_2d
        outer = _core.graded(lambda f: check_rotate_point_2d(f), "check_outer", "tests")
        try:
            outer(lambda p, a: p)
        except _core.CheckFailed as exc:
            print("raised once:", exc.result.status)
    """, tmp_path, NBGRADER_EXECUTION="autograde")
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "raised once: failed"


def test_helpers_imported_from_the_core_are_not_wrapped(tmp_path):
    proc = run_python("""
        from kinlab.exercises import yaw, _core
        print(getattr(yaw.check_function, "_kinlab_graded", False),
              getattr(yaw.check_wash_clip, "_kinlab_graded", False))
    """, tmp_path, NBGRADER_EXECUTION="autograde")
    assert proc.stdout.split() == ["False", "True"], proc.stderr
