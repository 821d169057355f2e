"""The grader's side of ``make grade``: a sandbox per submission, and the student's functions by proxy.

:class:`Session` starts :mod:`kinlab.tools.agent` in a sandbox, runs the submitted notebook's
cells there one by one, and hands the checkers a :class:`RemoteFunction` for each function a
checker cell names: calling it sends the checker's inputs into the sandbox and takes back only
the value returned (:mod:`kinlab.tools.wire`: data, never code). The checkers themselves run
here, in the grader's process, so nothing the student's code writes, patches or prints is
ever read as a verdict.

**The sandbox** (Linux, `bubblewrap <https://github.com/containers/bubblewrap>`_, unprivileged
user namespaces) sees, read-only, the system's ``/usr``, the Python installation and its
packages minus those the students do not have (:func:`hidden_packages`), and the students'
library for this notebook (:func:`kinlab.tools.grade.sandbox_library`); a private temporary
folder of its own, size-limited; nothing else of the file system: no checkout, no instructor's
notebook, no other submission, no grades. It has no network (a new network namespace with no
interface up), a process namespace of its own (every process it starts ends with it), no
capabilities, a new session (no terminal), a clean environment, and limits on memory, CPU
time, file size and, where the machine has a writable ``pids`` cgroup, the number of processes.

Without bubblewrap (``--no-sandbox``, and ``make check`` on a student's own machine) the agent
runs as a plain child process with the same library, environment and limits, but it can read
and write what the user can: verdicts are the same, isolation is not.
"""

from __future__ import annotations

import base64
import contextlib
import json
import os
import resource
import secrets
import select
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import threading
import time
from importlib import metadata
from pathlib import Path
from typing import Optional, Sequence

from kinlab._assignment import OwnCodeRequired
from kinlab.exercises import StudentLost, StudentRaised, StudentTimedOut

from . import wire

HEADER = struct.Struct(">Q")
#: Seconds a sandbox gets to start Python and IPython and say it is ready.
START_TIMEOUT = 60.0
#: Seconds a student's process gets to answer again after an interrupt, before it is ended.
RECOVER_TIMEOUT = 5.0
#: Largest answer read from a student's process (bytes).
MAX_ANSWER = wire.MAX_BYTES + 1024
#: Bytes of the student's printed output kept (the end of it), for the instructor's eyes.
OUTPUT_TAIL = 64 * 1024
#: Distributions a student has: what ``make lab`` installs (pyproject's dependencies) and what they need.
STUDENT_DISTRIBUTIONS_SOURCE = "kinlab"


class Limits:
    """Per-submission limits.

    Parameters
    ----------
    memory_mb : int, default 4096
        Address space of each process in the sandbox (``RLIMIT_AS``), MiB.
    cpu_seconds : int, default 900
        CPU time of each process (``RLIMIT_CPU``).
    file_mb : int, default 64
        Largest file a process may write (``RLIMIT_FSIZE``), MiB.
    tmp_mb : int, default 256
        Size of the sandbox's private ``/tmp`` (a tmpfs), MiB.
    processes : int, default 64
        Processes and threads at once (a ``pids`` cgroup, where the machine lets the grader make one).
    """

    def __init__(self, memory_mb=4096, cpu_seconds=900, file_mb=64, tmp_mb=256, processes=64):
        self.memory_mb = int(memory_mb)
        self.cpu_seconds = int(cpu_seconds)
        self.file_mb = int(file_mb)
        self.tmp_mb = int(tmp_mb)
        self.processes = int(processes)

    def apply(self):
        """Set the rlimits of the calling process (run in the child before ``exec``)."""
        for res, value in ((resource.RLIMIT_AS, self.memory_mb * 2**20), (resource.RLIMIT_CPU, self.cpu_seconds),
                           (resource.RLIMIT_FSIZE, self.file_mb * 2**20), (resource.RLIMIT_CORE, 0)):
            try:
                resource.setrlimit(res, (value, value))
            except (ValueError, OSError):
                pass


# -- what the sandbox sees ------------------------------------------------------------------------------

def _requirements(dist, extras=()) -> list:
    """``(name, extras)`` of what ``dist`` needs at run time with ``extras`` asked for."""
    from packaging.requirements import Requirement  # optional: the grader's machinery only

    out = []
    for text in dist.requires or []:
        try:
            req = Requirement(text)
        except Exception:  # noqa: BLE001 - an odd requirement line is skipped
            continue
        if req.marker is not None:
            try:
                if not any(req.marker.evaluate({"extra": e}) for e in ("", *extras)):
                    continue
            except Exception:  # noqa: BLE001
                continue
        out.append((req.name, tuple(sorted(req.extras))))
    return out


def _norm(name: str) -> str:
    return name.lower().replace("_", "-").replace(".", "-")


def student_distributions(root: str = STUDENT_DISTRIBUTIONS_SOURCE) -> set:
    """Normalised names of the distributions a student's ``make lab`` installs (``root`` and what it needs).

    Parameters
    ----------
    root : str, default "kinlab"
        The distribution whose run-time requirements (no extras) are followed.

    Returns
    -------
    set of str
        The requirement closure, ``root`` included, of what is installed here.
    """
    installed = {}
    for dist in metadata.distributions():
        name = dist.metadata.get("Name")
        if name:
            installed.setdefault(_norm(name), dist)
    todo, done = [(_norm(root), ())], set()
    while todo:
        name, extras = todo.pop()
        if (name, extras) in done or name not in installed:
            continue
        done.add((name, extras))
        todo += [(_norm(n), e) for n, e in _requirements(installed[name], extras)]
    return {name for name, _ in done}


def hidden_packages(site_packages: Sequence[str]) -> list:
    """Top-level folders of ``site_packages`` that belong to no student distribution (to hide in the sandbox).

    SciPy, numpy-quaternion, pytest, nbval and the other tools of the developers' ``.venv``
    could do an exercise or tell the student's code where it is; the sandbox shows only what
    a student's own ``make lab`` would have.

    Parameters
    ----------
    site_packages : sequence of str
        The folders to look in (the grader's ``site-packages``).

    Returns
    -------
    list of str
        Absolute paths of package folders to cover with an empty folder.
    """
    keep = student_distributions()
    owner = {}
    for dist in metadata.distributions():
        name = _norm(dist.metadata.get("Name") or "")
        for f in dist.files or []:
            top = str(f).split("/", 1)[0]
            if top.endswith((".dist-info", ".egg-info")) or top in ("..", "__pycache__") or top.endswith(".pth"):
                continue
            owner.setdefault(top, set()).add(name)
    out = []
    for sp in site_packages:
        sp = Path(sp)
        if not sp.is_dir():
            continue
        for entry in sorted(sp.iterdir()):
            if not entry.is_dir() or entry.name.endswith((".dist-info", ".egg-info")) or entry.name == "__pycache__":
                continue
            owners = owner.get(entry.name)
            if owners is not None and not (owners & keep):
                out.append(str(entry))
    return out


def bwrap_path() -> Optional[str]:
    """The bubblewrap program, or None."""
    return shutil.which("bwrap")


def sandbox_problem() -> Optional[str]:
    """Why no sandbox can start here (None when one can): no bubblewrap, or a trial run that fails.

    Returns
    -------
    str or None
        One sentence for the instructor, or None.
    """
    if not sys.platform.startswith("linux"):
        return f"the grading sandbox (bubblewrap) needs Linux; this is {sys.platform}"
    bwrap = bwrap_path()
    if bwrap is None:
        return "bubblewrap (bwrap) is not installed: `apt-get install bubblewrap` (make grade does it when it can)"
    try:
        proc = subprocess.run([bwrap, "--unshare-all", "--die-with-parent", "--ro-bind", "/", "/", "--proc", "/proc",
                               "--dev", "/dev", "true"], capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired) as exc:
        return f"bubblewrap did not run: {exc}"
    if proc.returncode != 0:
        text = (proc.stderr or proc.stdout).strip().splitlines()
        return ("bubblewrap cannot make a sandbox here (are unprivileged user namespaces switched off?): "
                + (text[-1] if text else f"exit status {proc.returncode}"))
    return None


def _python_roots() -> list:
    """Folders the sandbox needs to run this Python: its installation and its virtual environment."""
    roots = []
    for p in (sys.base_prefix, sys.prefix, sys.exec_prefix):
        p = str(Path(p).resolve())
        if p not in roots and not any(p.startswith(r + os.sep) for r in roots):
            roots.append(p)
    return roots


def _site_packages() -> list:
    import site  # optional: stdlib, read once per grading run

    out = [p for p in site.getsitepackages() if Path(p).is_dir()]
    return [str(Path(p).resolve()) for p in out]


class SandboxSpec:
    """How sandboxes of one grading run are made (computed once, used for every submission).

    Parameters
    ----------
    sandbox : bool
        Use bubblewrap; False runs the agent as a plain child process (``--no-sandbox``).
    limits : Limits
        The limits of every submission.
    """

    def __init__(self, sandbox: bool = True, limits: Optional[Limits] = None):
        self.sandbox = sandbox
        self.limits = limits or Limits()
        self.bwrap = bwrap_path() if sandbox else None
        self.hidden = hidden_packages(_site_packages()) if sandbox else []
        self.cgroup_root = _pids_cgroup_root() if sandbox else None

    def command(self, lib: str, fds: str) -> list:
        """The command that starts the agent with the students' library folder ``lib``.

        ``fds`` (``"3,4,5"``) are the agent's request, answer and interrupt pipes."""
        py = [sys.executable, "-X", "faulthandler", "-m", "kinlab.tools.agent"]
        if not self.sandbox:
            return py
        cmd = [self.bwrap, "--unshare-all", "--die-with-parent", "--new-session", "--cap-drop", "ALL",
               "--hostname", "sandbox", "--clearenv"]
        for d in ("/usr", "/bin", "/lib", "/lib64", "/lib32", "/libx32", "/sbin"):
            if os.path.islink(d):
                cmd += ["--symlink", os.readlink(d), d]
            elif os.path.isdir(d):
                cmd += ["--ro-bind", d, d]
        cmd += ["--ro-bind-try", "/etc/ld.so.cache", "/etc/ld.so.cache",
                "--ro-bind-try", "/etc/localtime", "/etc/localtime",
                "--ro-bind-try", "/etc/alternatives", "/etc/alternatives",
                "--ro-bind-try", "/etc/fonts", "/etc/fonts"]
        for root in _python_roots():
            cmd += ["--ro-bind", root, root]
        for folder in self.hidden:                # an empty folder whose __init__ says it is not installed
            cmd += ["--tmpfs", folder, "--symlink", "/kinlab/lib/kinlab/tools/_not_installed.py",
                    f"{folder}/__init__.py", "--remount-ro", folder]
        for copy, original in _overlays(lib)["bind"]:    # refused functions of other packages, stubbed in a copy
            cmd += ["--ro-bind", copy, original]
        cmd += ["--ro-bind", str(Path(lib).resolve()), "/kinlab/lib",
                "--proc", "/proc", "--dev", "/dev",
                "--size", str(self.limits.tmp_mb * 2**20), "--tmpfs", "/tmp",
                "--remount-ro", "/",                  # bwrap's own root (mount points) read-only too
                "--chdir", "/tmp"]
        env = {**sandbox_environment("/kinlab/lib", "/tmp"), "KINLAB_AGENT_FDS": fds}
        for k, v in env.items():
            cmd += ["--setenv", k, v]
        return cmd + py


def _overlays(lib) -> dict:
    """The library folder's ``overlays.json`` (:func:`kinlab.tools.grade.sandbox_library`), or nothing."""
    path = Path(lib) / "overlays.json"
    if not path.is_file():
        return {"bind": [], "outside": []}
    return json.loads(path.read_text(encoding="utf-8"))


def sandbox_environment(lib: str, tmp: str) -> dict:
    """The whole environment of a student's process: nothing of the grader's (no tokens, no paths)."""
    return {"PATH": "/usr/local/bin:/usr/bin:/bin", "HOME": f"{tmp}/home", "TMPDIR": tmp, "PYTHONPATH": lib,
            "PYTHONHASHSEED": "0", "PYTHONDONTWRITEBYTECODE": "1", "PYTHONNOUSERSITE": "1", "MPLBACKEND": "Agg",
            "MPLCONFIGDIR": f"{tmp}/matplotlib", "PYDEVD_DISABLE_FILE_VALIDATION": "1", "LANG": "C.UTF-8",
            "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1",
            "KINLAB_AGENT_CWD": f"{tmp}/work"}


def _pids_cgroup_root() -> Optional[Path]:
    """A cgroup folder where the grader may make child cgroups with a ``pids.max`` (v1 ``pids``, or v2)."""
    for base in (Path("/sys/fs/cgroup/pids"), Path("/sys/fs/cgroup")):
        if not (base / "cgroup.procs").exists():
            continue
        probe = base / f"kinlab-probe-{os.getpid()}"
        try:
            probe.mkdir()
        except OSError:
            continue
        ok = (probe / "pids.max").exists()
        with contextlib.suppress(OSError):
            probe.rmdir()
        if ok:
            return base
    return None


class _Cgroup:
    def __init__(self, root: Optional[Path], limit: int):
        self.path = None
        if root is None:
            return
        try:
            self.path = root / f"kinlab-grade-{os.getpid()}-{secrets.token_hex(4)}"
            self.path.mkdir()
            (self.path / "pids.max").write_text(str(limit))
        except OSError:
            self.path = None

    def enter(self):                               # in the child, before exec
        if self.path is not None:
            try:
                (self.path / "cgroup.procs").write_text(str(os.getpid()))
            except OSError:
                pass

    def remove(self):
        if self.path is None:
            return
        for _ in range(50):
            try:
                for pid in (self.path / "cgroup.procs").read_text().split():
                    with contextlib.suppress(OSError):
                        os.kill(int(pid), signal.SIGKILL)
                self.path.rmdir()
                return
            except OSError:
                time.sleep(0.05)


# -- one session ------------------------------------------------------------------------------------------

class Session:
    """One student's notebook in one sandbox: run cells, resolve functions, call them.

    Parameters
    ----------
    spec : SandboxSpec
        How to make the sandbox.
    lib : path
        The folder holding the students' ``kinlab`` for this notebook.
    """

    def __init__(self, spec: SandboxSpec, lib):
        self.spec = spec
        self.lib = str(lib)
        self.proc = None
        self.ids = iter(lambda: secrets.randbits(62) + 1, None)   # ids a student's code cannot guess ahead
        self.dead = None                      # why the student's process is gone, once it is
        self.deadline = None                  # time.monotonic() by which a check must be done (the cell limit)
        self._output = bytearray()
        self._cgroup = None

    # -- start and stop -----------------------------------------------------------------------------
    def start(self):
        """Start the sandbox and wait until the agent says it is ready.

        Raises
        ------
        StudentLost
            If it does not start (the message says why).
        """
        req_r, self._req_w = os.pipe()
        self._ans_r, ans_w = os.pipe()
        int_r, self._int_w = os.pipe()
        out_r, out_w = os.pipe()
        fds = f"{req_r},{ans_w},{int_r}"
        self._cgroup = _Cgroup(self.spec.cgroup_root, self.spec.limits.processes)
        limits, cgroup = self.spec.limits, self._cgroup

        def child():                                 # in the child, before exec
            cgroup.enter()
            limits.apply()

        if self.spec.sandbox:
            env = {"PATH": os.environ.get("PATH", "/usr/bin:/bin")}
            cmd = self.spec.command(self.lib, fds)
        else:
            env = {**sandbox_environment(self.lib, self._plain_tmp()), "KINLAB_AGENT_FDS": fds,
                   "PATH": os.environ.get("PATH", "/usr/bin:/bin"),
                   # no mount to stub other packages' refused functions: the agent does it in its process
                   "KINLAB_AGENT_REFUSE": json.dumps(_overlays(self.lib)["outside"])}
            cmd = self.spec.command(self.lib, fds)
        try:
            self.proc = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=out_w, stderr=out_w, preexec_fn=child,
                                         pass_fds=(req_r, ans_w, int_r), close_fds=True, env=env,
                                         start_new_session=True)
        except OSError as exc:
            raise StudentLost(f"the sandbox did not start: {exc}") from None
        finally:
            for fd in (req_r, ans_w, int_r, out_w):
                os.close(fd)
        self._out_r = out_r
        threading.Thread(target=self._drain, daemon=True).start()
        answer = self._receive(0, START_TIMEOUT)
        if answer is None or answer.get("outcome") != "ready":
            why = self.dead or (answer or {}).get("error") or "it did not answer"
            self.stop()
            raise StudentLost(f"the kernel did not start ({why})")

    def _plain_tmp(self):
        self._tmp = tempfile.mkdtemp(prefix="kinlab-grade-")
        os.makedirs(os.path.join(self._tmp, "home"), exist_ok=True)
        return self._tmp

    def _drain(self):
        while True:
            try:
                b = os.read(self._out_r, 65536)
            except OSError:
                return
            if not b:
                return
            self._output += b
            if len(self._output) > 2 * OUTPUT_TAIL:
                del self._output[:-OUTPUT_TAIL]

    def output_tail(self) -> str:
        """The end of what the student's process printed (for the instructor's eyes)."""
        return bytes(self._output[-OUTPUT_TAIL:]).decode("utf-8", "replace")

    def stop(self):
        """End the sandbox and everything in it."""
        if self.proc is not None:
            if self.proc.poll() is None:
                with contextlib.suppress(OSError):
                    self._send({"op": "bye"})
                try:
                    self.proc.wait(timeout=0.5)
                except subprocess.TimeoutExpired:
                    pass
            with contextlib.suppress(ProcessLookupError, PermissionError):
                os.killpg(self.proc.pid, signal.SIGKILL)
            with contextlib.suppress(Exception):
                self.proc.kill()
                self.proc.wait(timeout=10)
        for fd in ("_req_w", "_ans_r", "_int_w", "_out_r"):
            if hasattr(self, fd):
                with contextlib.suppress(OSError):
                    os.close(getattr(self, fd))
                delattr(self, fd)
        if self._cgroup is not None:
            self._cgroup.remove()
            self._cgroup = None
        if getattr(self, "_tmp", None):
            shutil.rmtree(self._tmp, ignore_errors=True)
            self._tmp = None
        if self.dead is None:
            self.dead = "the sandbox was ended"

    def __enter__(self):
        self.start()
        return self

    def __exit__(self, *exc):
        self.stop()

    # -- messages ----------------------------------------------------------------------------------------
    def _send(self, msg):
        data = json.dumps(msg, separators=(",", ":")).encode("utf-8")
        os.write(self._req_w, HEADER.pack(len(data)) + data) if len(data) < 65536 else self._write_all(
            HEADER.pack(len(data)) + data)

    def _write_all(self, data):
        view = memoryview(data)
        while view:
            n = os.write(self._req_w, view)
            view = view[n:]

    def _read_exact(self, n, deadline):
        chunks, got = [], 0
        while got < n:
            left = deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError
            r, _, _ = select.select([self._ans_r], [], [], left)
            if not r:
                raise TimeoutError
            b = os.read(self._ans_r, min(n - got, 1 << 20))
            if not b:
                raise EOFError
            chunks.append(b)
            got += len(b)
        return b"".join(chunks)

    def _receive(self, rid, seconds):
        """The answer to request ``rid`` (older answers are dropped); None on timeout; sets ``dead``."""
        deadline = time.monotonic() + seconds
        while True:
            try:
                (n,) = HEADER.unpack(self._read_exact(HEADER.size, deadline))
                if n > MAX_ANSWER:
                    self._lost("it sent an answer too big to read")
                    return None
                msg = json.loads(self._read_exact(n, deadline + 30))
            except TimeoutError:
                return None
            except EOFError:
                self._lost(self._death())
                return None
            except (ValueError, RecursionError):
                self._lost("it wrote something that is not an answer to the grader's channel")
                return None
            if not isinstance(msg, dict):
                self._lost("it wrote something that is not an answer to the grader's channel")
                return None
            if msg.get("id") == rid:
                return msg

    def _death(self) -> str:
        code = None
        if self.proc is not None:
            try:
                code = self.proc.wait(timeout=2)
            except subprocess.TimeoutExpired:
                code = None
        if code is not None and code < 0:
            name = signal.Signals(-code).name if -code in signal.Signals._value2member_map_ else str(-code)
            if name == "SIGXCPU":
                return "it used up its CPU time and was stopped"
            return f"it was killed by {name} (a crash, or out of memory)"
        return "it called os._exit, crashed, or ran out of memory"

    def _lost(self, why):
        if self.dead is None:
            self.dead = why
        with contextlib.suppress(Exception):
            os.killpg(self.proc.pid, signal.SIGKILL)

    def request(self, msg: dict, seconds: float) -> dict:
        """Send one request and wait ``seconds`` for its answer; interrupt, then end the sandbox, if it is late.

        Parameters
        ----------
        msg : dict
            The request (``op`` and its fields; the id is added).
        seconds : float
            How long the answer may take.

        Returns
        -------
        dict
            The answer; ``{"outcome": "timed out"}`` when it was late and the interrupt helped
            (the agent answered "interrupted"), ``{"outcome": "lost", "why": ...}`` when the
            student's process is gone or had to be ended.
        """
        if self.dead is not None:
            return {"outcome": "lost", "why": self.dead}
        rid = next(self.ids)
        try:
            self._send({**msg, "id": rid})
        except OSError:
            self._lost(self._death())
            return {"outcome": "lost", "why": self.dead}
        answer = self._receive(rid, seconds)
        if answer is not None:
            return answer
        if self.dead is not None:
            return {"outcome": "lost", "why": self.dead}
        with contextlib.suppress(OSError):                  # late: a KeyboardInterrupt in its main thread
            os.write(self._int_w, f"{rid}\n".encode())
        answer = self._receive(rid, RECOVER_TIMEOUT)
        if answer is not None:
            return {**answer, "outcome": "timed out", "answered": answer.get("outcome")}
        if self.dead is None:
            self._lost("it did not stop when interrupted, so the kernel was shut down")
        return {"outcome": "lost", "why": self.dead, "late": True}

    # -- what the grader asks ------------------------------------------------------------------------
    def run_cell(self, source: str, seconds: float) -> dict:
        """Run one cell; ``{"outcome": "ok" | "error" | "timed out" | "lost", ...}``."""
        return self.request({"op": "run", "source": source}, seconds)

    def resolve(self, expr: str, seconds: float = 30.0) -> dict:
        """Evaluate ``expr`` in the notebook's namespace; a handle when it is callable."""
        return self.request({"op": "resolve", "expr": expr}, seconds)

    def function(self, expr: str, info: dict) -> "RemoteFunction":
        """The proxy of a resolved callable."""
        return RemoteFunction(self, info["handle"], expr, info.get("module", ""), info.get("qualname", ""))

    @contextlib.contextmanager
    def scratch(self):
        """A folder inside the sandbox for a function's files (see :func:`kinlab.exercises.scratch`)."""
        answer = self.request({"op": "scratch"}, 30.0)
        if answer.get("outcome") != "ok":
            raise StudentLost(answer.get("why") or "the sandbox could not make a folder")
        with tempfile.TemporaryDirectory(prefix="kinlab-fetch-") as local:
            yield _RemoteScratch(self, str(answer["path"]), Path(local))


class _RemoteScratch:
    def __init__(self, session, folder, local):
        self.session, self.folder, self.local = session, folder, local
        self.n = 0

    def path(self, name: str) -> str:
        return f"{self.folder}/{Path(name).name}"

    def fetch(self, path: str) -> Optional[Path]:
        answer = self.session.request({"op": "fetch", "path": path}, 60.0)
        if answer.get("outcome") != "ok":
            return None
        try:
            data = base64.b64decode(answer["b64"], validate=True)
        except (KeyError, ValueError, TypeError):
            return None
        self.n += 1
        out = self.local / str(self.n) / Path(path).name
        out.parent.mkdir()
        out.write_bytes(data)
        return out


class RemoteFunction:
    """A student's function in a sandbox, callable from a checker (see :func:`kinlab.exercises.call_student`).

    Parameters
    ----------
    session : Session
        The sandbox.
    handle : int
        The agent's handle of the function.
    expr : str
        The expression the checker cell passed (``wash_clip``), for messages.
    module, qualname : str
        What the student's process said the function is (for "that is kinlab's own ...").
    """

    _kinlab_remote = True

    def __init__(self, session: Session, handle: int, expr: str, module: str = "", qualname: str = ""):
        self.session = session
        self.handle = handle
        self.__name__ = expr if expr.isidentifier() else "your function"
        self.remote_module = module
        self.remote_qualname = qualname

    def __call__(self, *args, **kwargs):
        value, _ = self.remote_call(args, kwargs)
        return value

    def remote_call(self, args, kwargs, time_limit=10.0, arg_names=None):
        """Call the function in the sandbox: ``(value, changed arguments)``, or raise as the function did.

        Parameters
        ----------
        args : tuple
            Positional arguments (sent as data: the function gets copies).
        kwargs : dict
            Keyword arguments.
        time_limit : float, default 10.0
            Seconds the call may take.
        arg_names : sequence of str, optional
            Names of the positional arguments, for the changed-argument report.

        Returns
        -------
        value : object
            What the function returned, decoded (:mod:`kinlab.tools.wire`).
        changed : list of str
            The arguments it changed in place.

        Raises
        ------
        NotImplementedError, OwnCodeRequired, RecursionError, StudentRaised
            As the function raised.
        StudentTimedOut
            When it ran past ``time_limit`` (it was interrupted).
        StudentLost
            When the student's process ended or broke the channel.
        """
        if self.session.deadline is not None:
            left = self.session.deadline - time.monotonic()
            if left <= 0:
                raise StudentTimedOut()
            time_limit = min(time_limit, left)
        try:
            payload = {"op": "call", "handle": self.handle, "args": wire.dumps(list(args)).decode("utf-8"),
                       "kwargs": wire.dumps(dict(kwargs)).decode("utf-8")}
        except wire.WireError as exc:          # the grader's own inputs: a bug here, not the student's
            raise RuntimeError(f"the checker's inputs cannot be sent: {exc}") from None
        answer = self.session.request(payload, time_limit)
        outcome = answer.get("outcome")
        if outcome == "returned":
            try:
                value = wire.loads(str(answer.get("value", "")).encode("utf-8"))
            except wire.WireError as exc:
                raise StudentRaised("UnreadableResult", f"what it returned could not be read: {exc}") from None
            except Exception as exc:  # noqa: BLE001 - a Motion or skeleton that does not fit together
                raise StudentRaised("UnreadableResult", f"what it returned is not a valid {type(exc).__name__} "
                                                        f"object: {wire.Foreign('', '', str(exc)).text}") from None
            changed = []
            for k in answer.get("changed") or []:
                if isinstance(k, int) and arg_names and 0 <= k < len(arg_names):
                    changed.append(str(arg_names[k]))
                elif isinstance(k, int):
                    changed.append(f"number {k + 1}")
                else:
                    changed.append(str(k)[:50])
            return value, changed
        if outcome == "raised":
            message = str(answer.get("message", ""))[:300]
            if answer.get("not_implemented"):
                raise NotImplementedError(message)
            if answer.get("recursion"):
                raise RecursionError(message)
            own = answer.get("own_code")
            if isinstance(own, dict):
                raise OwnCodeRequired(str(own.get("name", "?")), str(own.get("where", "")))
            raise StudentRaised(str(answer.get("type", "Exception"))[:100], message)
        if outcome == "unsendable":
            raise StudentRaised("UnsendableResult", "what it returned cannot be checked: "
                                + str(answer.get("message", ""))[:200])
        if outcome in ("timed out", "interrupted"):
            raise StudentTimedOut()
        if outcome == "lost":
            if answer.get("late"):
                raise StudentTimedOut()
            raise StudentLost(f"the kernel died while running it: {answer.get('why', '')}")
        raise StudentLost(f"the sandbox gave no answer ({outcome}: {str(answer.get('error', ''))[:200]})")

    @contextlib.contextmanager
    def scratch(self):
        """A folder in the sandbox (see :func:`kinlab.exercises.scratch`)."""
        with self.session.scratch() as sc:
            yield sc
