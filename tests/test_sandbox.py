"""The grading sandbox (kinlab.tools.sandbox, kinlab.tools.agent); its wire format is in test_wire.py.

A student's process is hostile by assumption: these tests run what a student's cell could run
(read the checkout, open a socket, leave a process behind, fork, write garbage to the grader's
channel, swallow interrupts) and check that the grader sees none of it but what the function
returned, as data. ``make grade`` refuses to run without bubblewrap; here a missing bubblewrap
fails the sandbox tests when ``CI`` is set (the Makefile installs it), and skips them otherwise.
"""

from __future__ import annotations

import os
import time
from pathlib import Path

import numpy as np
import pytest

from kinlab.exercises import Case, StudentLost, StudentRaised, StudentTimedOut, check_function
from kinlab.tools import grade, sandbox, student

REPO = Path(__file__).resolve().parents[1]
#: The classroom tier (make test-class): the grader's sandbox, with bubblewrap.
pytestmark = pytest.mark.classroom


@pytest.fixture(scope="module")
def lib(tmp_path_factory):
    """The sandbox's library for a notebook whose checkers refuse kinlab.rotations.nearest_rotation."""
    tmp = tmp_path_factory.mktemp("sandbox-lib")
    student.student_library(REPO / "lib" / "kinlab", tmp / "base" / "kinlab")
    info = grade.sandbox_library(tmp / "base", tmp / "lib", ["kinlab.rotations.nearest_rotation"])
    assert info == {"refused": ["kinlab.rotations.nearest_rotation"], "unknown": []}
    return tmp / "lib"


def _spec(isolated: bool):
    if isolated:
        problem = sandbox.sandbox_problem()
        if problem:
            if os.environ.get("CI"):
                pytest.fail(f"no sandbox on a CI machine: {problem}")
            pytest.skip(problem)
    return sandbox.SandboxSpec(isolated, sandbox.Limits(memory_mb=2048, processes=48))


@pytest.fixture(params=[True, False], ids=["bubblewrap", "no-sandbox"])
def session(request, lib):
    s = sandbox.Session(_spec(request.param), lib)
    s.start()
    s.isolated = request.param
    yield s
    s.stop()


def _run(s, source, seconds=20):
    return s.run_cell(source, seconds)


# -- what a student's process sees ----------------------------------------------------------------------

def test_the_sandbox_sees_no_checkout_no_network_and_a_read_only_library(session):
    if not session.isolated:
        pytest.skip("without a sandbox the process sees what the user sees (by design: --no-sandbox)")
    for cell in (f"open({str(REPO / 'README.md')!r})", f"open({str(REPO / 'notebooks' / '00_start_here.ipynb')!r})",
                 f"import os; assert set(os.listdir({str(REPO)!r})) - {{'.venv', '.venv-grade'}}",
                 f"open({str(Path.home() / 'x')!r}, 'w')", "open('/kinlab/lib/kinlab/rotations.py', 'a')",
                 "import socket; socket.create_connection(('1.1.1.1', 80), timeout=3)",
                 "import scipy.spatial.transform", "import pytest"):
        answer = _run(session, cell)
        assert answer["outcome"] == "error", (cell, answer)
    assert _run(session, "open('/tmp/mine.txt', 'w').write('ok')")["outcome"] == "ok"


def test_the_environment_holds_nothing_of_the_graders(lib, monkeypatch):
    monkeypatch.setenv("KINLAB_SECRET_TOKEN", "do-not-leak")
    for isolated in (True, False):
        s = sandbox.Session(_spec(isolated), lib)
        with s:
            assert _run(s, "import os\nassert 'KINLAB_SECRET_TOKEN' not in os.environ\n"
                           "assert 'KINLAB_GRADING' not in os.environ")["outcome"] == "ok"


def test_the_library_functions_an_exercise_replaces_are_not_there(session):
    answer = _run(session, "from kinlab import rotations as R, interpolation as I\nimport numpy as np\n"
                           "R.nearest_rotation(np.eye(3))")
    assert answer["outcome"] == "error" and "OwnCodeRequired" in answer["error"]
    assert "nearest_rotation" in answer["error"]
    # what calls it inside the library fails too; what does not, works
    assert _run(session, "R.matrix_from_euler([0.1, 0.2, 0.3], 'xyz')")["outcome"] == "ok"
    # kinlab.exercises holds stand-ins and the exercises' data, no checker code
    answer = _run(session, "from kinlab.exercises import hierarchies as ex01, check_nearest_rotation\n"
                           "assert ex01.s.shape == (2,) and not check_nearest_rotation(lambda M: M)\n"
                           "check_nearest_rotation.reference")
    assert answer["outcome"] == "error" and "AttributeError" in answer["error"]
    assert _run(session, "import kinlab.exercises._core")["outcome"] == "error"


def test_every_process_of_the_sandbox_ends_with_it(lib):
    s = sandbox.Session(_spec(True), lib)
    marker = f"kinlab-marker-{os.getpid()}-{time.monotonic_ns()}"
    with s:
        assert _run(s, f"import subprocess, os, sys\n"
                       f"subprocess.Popen([sys.executable, '-c', 'import time; time.sleep(1000)', {marker!r}],\n"
                       f"                 start_new_session=True)\n"
                       f"if os.fork() == 0:\n    os.setsid()\n    os.execv(sys.executable, [sys.executable, '-c', "
                       f"'import time; time.sleep(1000)', {marker!r}])")["outcome"] == "ok"
        time.sleep(0.5)
        assert _processes_with(marker), "the marker process did not start"
    time.sleep(1.0)
    assert not _processes_with(marker)


def _processes_with(marker):
    found = []
    for p in Path("/proc").iterdir():
        if p.name.isdigit():
            try:
                if marker.encode() in (p / "cmdline").read_bytes():
                    found.append(p.name)
            except OSError:
                pass
    return found


def test_memory_and_processes_are_limited(lib):
    s = sandbox.Session(_spec(True), lib)
    with s:
        answer = _run(s, "import numpy as np\nbig = np.ones(2**33)")
        assert answer["outcome"] == "error" and "MemoryError" in answer["error"]
        if s.spec.cgroup_root is None:
            pytest.skip("no writable pids cgroup on this machine: the number of processes is not limited")
        answer = _run(s, "import subprocess\nps = [subprocess.Popen(['sleep', '30']) for _ in range(200)]", 60)
        assert answer["outcome"] == "error" and ("BlockingIOError" in answer["error"] or "Errno 11" in answer["error"])
        assert _run(s, "1 + 1")["outcome"] == "ok"              # the kernel itself goes on


# -- calls, interrupts, a hostile channel ----------------------------------------------------------------

def test_a_call_returns_data_and_says_which_argument_changed(session):
    _run(session, "import numpy as np\ndef f(M, scale=1.0):\n    M[0, 0] = 7.0\n    return M * scale, 'x'")
    fn = session.function("f", session.resolve("f"))
    M = np.eye(3)
    value, changed = fn.remote_call((M,), {"scale": 2.0}, arg_names=["M"])
    assert changed == ["M"] and M[0, 0] == 1.0                    # the grader's own array is untouched
    assert isinstance(value, tuple) and value[1] == "x" and value[0][0, 0] == 14.0


def test_a_call_past_its_limit_is_interrupted_and_the_kernel_goes_on(session):
    _run(session, "import time\ndef slow(x):\n    time.sleep(30)\n    return x")
    fn = session.function("slow", session.resolve("slow"))
    t0 = time.monotonic()
    with pytest.raises(StudentTimedOut):
        fn.remote_call((1.0,), {}, time_limit=1.0)
    assert time.monotonic() - t0 < 1.0 + sandbox.RECOVER_TIMEOUT
    assert session.dead is None and _run(session, "2 + 2")["outcome"] == "ok"


def test_a_function_that_swallows_interrupts_ends_the_sandbox(session):
    _run(session, "import time\ndef stubborn(x):\n    while True:\n        try:\n            time.sleep(0.05)\n"
                  "        except BaseException:\n            pass")
    fn = session.function("stubborn", session.resolve("stubborn"))
    with pytest.raises(StudentTimedOut):
        fn.remote_call((1.0,), {}, time_limit=0.5)
    assert session.dead and "did not stop when interrupted" in session.dead
    assert _run(session, "1")["outcome"] == "lost"


def test_exceptions_come_back_by_type_and_first_line(session):
    _run(session, "def boom(x):\n    raise ZeroDivisionError('my bug\\nsecond line')\n"
                  "def todo(x):\n    raise NotImplementedError\n"
                  "def deep(x):\n    return deep(x)")
    with pytest.raises(StudentRaised) as info:
        session.function("boom", session.resolve("boom"))(1)
    assert info.value.type_name == "ZeroDivisionError" and info.value.message == "my bug"
    with pytest.raises(NotImplementedError):
        session.function("todo", session.resolve("todo"))(1)
    with pytest.raises(RecursionError):
        session.function("deep", session.resolve("deep"))(1)


def test_garbage_on_the_graders_channel_is_the_end_of_the_submission_not_a_verdict(session):
    """The student's code can find the answer pipe (KINLAB_AGENT_FDS) and write to it: a forged answer
    never matches a request's id (random), and anything that is not an answer ends the session."""
    _run(session, "import os, json, struct\n"
                  "fd = int(os.environ['KINLAB_AGENT_FDS'].split(',')[1])\n"
                  "def forge(x):\n"
                  "    for rid in range(1, 50):\n"
                  "        msg = json.dumps({'id': rid, 'outcome': 'returned', 'value': '1.0',\n"
                  "                          'changed': []}).encode()\n"
                  "        os.write(fd, struct.pack('>Q', len(msg)) + msg)\n"
                  "    os.write(fd, b'garbage that is not framed')\n"
                  "    return 0.0")
    fn = session.function("forge", session.resolve("forge"))
    try:
        value = fn(1.0)
    except StudentLost as exc:
        assert "not an answer" in str(exc) or "kernel died" in str(exc)
    else:
        assert value == 0.0                       # its own answer, not one of the forged ones
    r = check_function(lambda x: 2 * x, lambda x: x + x, [Case(1.0)])    # the grader's own checks go on
    assert r.passed


def test_a_kernel_that_dies_is_reported(session):
    _run(session, "import os\ndef die(x):\n    os._exit(3)")
    with pytest.raises(StudentLost, match="kernel died while running it"):
        session.function("die", session.resolve("die"))(1)
    assert _run(session, "1")["outcome"] == "lost"


def test_files_come_back_only_as_regular_files(session):
    _run(session, "import os\ndef write(path):\n    open(path, 'w').write('hello')\n"
                  "def link(path):\n    os.symlink('/etc/hostname', path)")
    with session.scratch() as sc:
        p = sc.path("a.txt")
        session.function("write", session.resolve("write"))(p)
        got = sc.fetch(p)
        assert got is not None and got.read_text() == "hello" and got.name == "a.txt"
        q = sc.path("b.txt")
        session.function("link", session.resolve("link"))(q)
        assert sc.fetch(q) is None and sc.fetch(sc.path("nothing")) is None
