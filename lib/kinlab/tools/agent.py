"""The student's side of ``make grade``: runs a notebook's cells and calls its functions when asked.

Started by :mod:`kinlab.tools.sandbox` inside the grading sandbox (``python -m
kinlab.tools.agent``), it talks to the grader over three pipes whose file descriptors it is
told in ``KINLAB_AGENT_FDS`` (requests in, answers out, interrupts in); standard input is
``/dev/null`` and standard output and error go to a pipe the grader only keeps the end of.
Every message is an 8-byte length and a JSON object; values inside are in the
:mod:`kinlab.tools.wire` format. Requests:

``run``      run one cell's source in an IPython shell (magics work, figures are not drawn);
             answer ``{"outcome": "ok" | "error" | "interrupted", "error": "Type: first line"}``
``resolve``  evaluate an expression (the argument of a checker call, ``wash_clip``) in the
             notebook's namespace; answer a handle for a callable, its module and name
``call``     call a handle with arguments; answer the returned value, the arguments it changed
             in place, or the exception's type and first line
``scratch``  make an empty folder for a function's files; ``fetch`` read one back (a regular
             file only)

Nothing here is trusted by the grader: once the student's first cell has run, this process
is the student's, and everything it answers is treated as the student's function's output
(:mod:`kinlab.tools.sandbox` validates it). The grader stops a call that runs too long by
writing the request's id to the interrupt pipe (a ``KeyboardInterrupt`` in the main thread),
and ends the sandbox when that does not help.
"""

from __future__ import annotations

import base64
import hashlib
import json
import os
import signal
import stat
import struct
import sys
import tempfile
import threading
import traceback

#: The pipes' file descriptors: requests, answers, interrupts (``KINLAB_AGENT_FDS="r,w,i"``).
REQUESTS, ANSWERS, INTERRUPTS = (int(x) for x in (os.environ.get("KINLAB_AGENT_FDS") or "3,4,5").split(","))
HEADER = struct.Struct(">Q")
#: Largest request the agent reads (the grader's cases are far smaller).
MAX_REQUEST = 256 * 2**20
#: Largest file ``fetch`` sends back.
MAX_FILE = 64 * 2**20


def _read_exact(fd, n):
    chunks, got = [], 0
    while got < n:
        b = os.read(fd, min(n - got, 1 << 20))
        if not b:
            raise EOFError
        chunks.append(b)
        got += len(b)
    return b"".join(chunks)


def _first_line(exc) -> str:
    try:
        text = str(exc).strip()
    except Exception:  # noqa: BLE001 - a student's exception whose __str__ raises
        text = ""
    line = text.splitlines()[0] if text else ""
    return line[:300]


class Agent:
    """The loop: one request at a time, answered on the answers pipe."""

    def __init__(self):
        from kinlab.tools import wire  # optional: keep the agent's own start light

        self.wire = wire
        self.answers = os.fdopen(ANSWERS, "wb", buffering=0)
        self.handles = {}
        self.current = None                               # id of the request being served
        self.lock = threading.Lock()
        self.main = threading.main_thread().ident
        self.shell = None

    # -- the shell ---------------------------------------------------------------------------------
    def start_shell(self):
        from IPython.core.interactiveshell import InteractiveShell  # optional: only in the sandbox

        class GradingShell(InteractiveShell):
            """An IPython shell without a kernel or a screen: `%matplotlib inline` works, nothing is drawn."""

            def enable_gui(self, gui=None):
                return None

        self.shell = GradingShell.instance()
        self.shell.display_formatter.active_types = ["text/plain"]   # no PNG is rendered for nobody
        self.shell.colors = "NoColor"

    # -- the pipes -----------------------------------------------------------------------------------
    def send(self, msg: dict):
        data = json.dumps(msg, separators=(",", ":"), allow_nan=False).encode("utf-8")
        self.answers.write(HEADER.pack(len(data)) + data)

    def watch_interrupts(self):
        buf = b""
        while True:
            try:
                b = os.read(INTERRUPTS, 64)
            except OSError:
                return
            if not b:
                return
            buf += b
            while b"\n" in buf:
                line, buf = buf.split(b"\n", 1)
                with self.lock:
                    if line.decode("ascii", "replace").strip() == str(self.current):
                        signal.pthread_kill(self.main, signal.SIGINT)

    # -- requests ----------------------------------------------------------------------------------
    def op_run(self, req):
        result = self.shell.run_cell(req["source"], store_history=True)
        err = result.error_before_exec or result.error_in_exec
        if err is None:
            return {"outcome": "ok"}
        if isinstance(err, KeyboardInterrupt):
            return {"outcome": "interrupted"}
        return {"outcome": "error", "error": f"{type(err).__name__}: {_first_line(err)}".rstrip(": ")}

    def op_resolve(self, req):
        try:
            obj = eval(req["expr"], self.shell.user_ns)       # noqa: S307 - the student's own expression
        except KeyboardInterrupt:
            return {"outcome": "interrupted"}
        except BaseException as exc:  # noqa: BLE001 - reported to the grader
            return {"outcome": "error", "error": f"{type(exc).__name__}: {_first_line(exc)}".rstrip(": ")}
        handle = len(self.handles) + 1
        self.handles[handle] = obj
        t = obj
        while hasattr(t, "func") and type(t).__name__ == "partial":
            t = t.func
        try:
            import inspect  # optional: stdlib, used only here

            t = inspect.unwrap(t)
        except Exception:  # noqa: BLE001
            pass
        return {"outcome": "ok", "handle": handle, "callable": bool(callable(obj)),
                "module": str(getattr(t, "__module__", "") or "")[:200],
                "qualname": str(getattr(t, "__qualname__", getattr(t, "__name__", "")) or "")[:200],
                "type": type(obj).__name__[:100], "repr": self.wire.Foreign("", "", repr(obj)[:200]).text}

    @staticmethod
    def plain(x):
        """Array-likes made arrays here, in the student's process (as kinlab.exercises._core.plain_value)."""
        import numpy as np  # optional: numpy is there once a function ran

        if type(x) in (tuple, list) and len(x) <= 64:
            return type(x)(Agent.plain(v) for v in x)
        if isinstance(x, (np.ndarray, np.generic, int, float, complex, str, bytes, type(None))) or isinstance(x, type):
            return x
        if hasattr(type(x), "__array__"):
            try:
                return np.asarray(x)
            except Exception:  # noqa: BLE001
                return x
        return x

    def digest(self, value) -> str:
        try:
            return hashlib.sha256(self.wire.dumps(value)).hexdigest()
        except Exception as exc:  # noqa: BLE001 - an argument made unsendable counts as changed
            return f"unsendable: {type(exc).__name__}"

    def op_call(self, req):
        args = self.wire.loads(req["args"].encode("utf-8"))
        kwargs = self.wire.loads(req["kwargs"].encode("utf-8"))
        fn = self.handles[req["handle"]]
        before = [self.digest(a) for a in args] + [self.digest(kwargs[k]) for k in sorted(kwargs)]
        try:
            value = fn(*args, **kwargs)
            value = self.plain(value)
        except KeyboardInterrupt:
            return {"outcome": "interrupted"}
        except BaseException as exc:  # noqa: BLE001 - the student's exception, reported by type and text
            own = None
            if type(exc).__name__ == "OwnCodeRequired":
                own = {"name": str(getattr(exc, "name", ""))[:200], "where": str(getattr(exc, "where", ""))[:200]}
            return {"outcome": "raised", "type": type(exc).__name__[:100], "message": _first_line(exc),
                    "recursion": isinstance(exc, RecursionError),
                    "not_implemented": isinstance(exc, NotImplementedError), "own_code": own}
        after = [self.digest(a) for a in args] + [self.digest(kwargs[k]) for k in sorted(kwargs)]
        keys = list(range(len(args))) + sorted(kwargs)
        changed = [k for k, b, a in zip(keys, before, after) if a != b]
        try:
            data = self.wire.dumps(value)
        except self.wire.WireError as exc:
            return {"outcome": "unsendable", "message": str(exc)[:300], "changed": changed}
        return {"outcome": "returned", "value": data.decode("utf-8"), "changed": changed}

    def op_scratch(self, req):
        return {"outcome": "ok", "path": tempfile.mkdtemp(prefix="check-")}

    def op_fetch(self, req):
        path = str(req["path"])
        try:
            st = os.lstat(path)
        except OSError:
            return {"outcome": "missing", "why": "no file was written at the path given"}
        if not stat.S_ISREG(st.st_mode):
            return {"outcome": "missing", "why": "what is at the path given is not a file (a link or a folder?)"}
        if st.st_size > MAX_FILE:
            return {"outcome": "missing", "why": f"the file is {st.st_size} bytes, more than a checker reads"}
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NOFOLLOW", 0))
        try:
            data = _read_exact(fd, st.st_size) if st.st_size else b""
        finally:
            os.close(fd)
        return {"outcome": "ok", "b64": base64.b64encode(data).decode("ascii")}

    def serve(self):
        ops = {"run": self.op_run, "resolve": self.op_resolve, "call": self.op_call, "scratch": self.op_scratch,
               "fetch": self.op_fetch}
        while True:
            try:
                (n,) = HEADER.unpack(_read_exact(REQUESTS, HEADER.size))
                if n > MAX_REQUEST:
                    return
                req = json.loads(_read_exact(REQUESTS, n))
            except KeyboardInterrupt:                      # an interrupt that came too late: ignore it
                continue
            except EOFError:
                return
            if req.get("op") == "bye":
                return
            rid = req.get("id")
            try:
                with self.lock:
                    self.current = rid
                try:
                    answer = ops[req["op"]](req)
                finally:
                    with self.lock:
                        self.current = None
            except KeyboardInterrupt:
                answer = {"outcome": "interrupted"}
            except Exception as exc:  # noqa: BLE001 - the agent itself must answer, whatever happened
                answer = {"outcome": "agent error", "error": f"{type(exc).__name__}: {_first_line(exc)}"}
                traceback.print_exc()
            answer["id"] = rid
            try:
                self.send(answer)
            except KeyboardInterrupt:
                self.send(answer)


def refuse_in_process(names):
    """Without a sandbox: replace the code of refused functions of other packages by a refusal (advisory).

    In the sandbox these are stubbed in copies of their files mounted over the originals; here,
    where no mount is possible, the same functions raise ``OwnCodeRequired`` from this process on.
    """
    import importlib

    for q in names:
        module, _, attr = q.rpartition(".")
        obj = None
        while module and obj is None:
            try:
                obj = importlib.import_module(module)
            except ImportError:
                module, _, head = module.rpartition(".")
                attr = f"{head}.{attr}"
        for part in attr.split(".") if obj is not None else ():
            obj = getattr(obj, part, None)
        while obj is not None and hasattr(obj, "__wrapped__"):
            obj = obj.__wrapped__
        fn = getattr(obj, "__func__", obj)
        code = getattr(fn, "__code__", None)
        if code is None or code.co_freevars:
            continue
        ns = {}
        exec(f"def refused(*args, **kwargs):\n    from kinlab._assignment import OwnCodeRequired\n"     # noqa: S102
             f"    raise OwnCodeRequired({q!r}, '')", ns)
        fn.__code__ = ns["refused"].__code__


def main():
    signal.signal(signal.SIGINT, signal.default_int_handler)
    if hasattr(signal, "SIGXFSZ"):
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)      # a file past its size limit: an OSError, not death
    devnull = os.open(os.devnull, os.O_RDONLY)
    os.dup2(devnull, 0)
    os.close(devnull)
    for var in ("HOME", "MPLCONFIGDIR"):
        if os.environ.get(var):
            os.makedirs(os.environ[var], exist_ok=True)
    workdir = os.environ.get("KINLAB_AGENT_CWD")
    if workdir:
        os.makedirs(workdir, exist_ok=True)
        os.chdir(workdir)
    agent = Agent()
    threading.Thread(target=agent.watch_interrupts, daemon=True, name="kinlab-interrupts").start()
    try:
        refuse_in_process(json.loads(os.environ.get("KINLAB_AGENT_REFUSE") or "[]"))
        agent.start_shell()
        agent.send({"id": 0, "outcome": "ready", "python": sys.version.split()[0]})
    except BaseException as exc:  # noqa: BLE001 - the grader says the kernel did not start, and why
        agent.send({"id": 0, "outcome": "agent error", "error": f"{type(exc).__name__}: {_first_line(exc)}"})
        return 1
    agent.serve()
    return 0


if __name__ == "__main__":
    sys.exit(main())
