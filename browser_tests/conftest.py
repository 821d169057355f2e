"""Browser tests: JupyterLab in headless Chromium, driven by Playwright (``make test-browser``).

A JupyterLab server is started on 127.0.0.1 with a random token, serving a throw-away copy
of ``notebooks/`` (so autosave can never touch the committed notebooks), with its settings,
workspaces and runtime files in a temporary folder. Debian's Chromium is used through
``executable_path`` (never ``playwright install``). Every server started here is stopped
through ``/api/shutdown`` and then by PID. Screenshots go to ``build/browser/``.
"""

from __future__ import annotations

import json
import os
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SHOTS = REPO / "build" / "browser"
CHROMIUM = os.environ.get("KINLAB_CHROMIUM", "/usr/bin/chromium")
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--disable-dev-shm-usage"]


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _get(url, timeout=5):
    with urllib.request.urlopen(url, timeout=timeout) as r:
        return r.status, r.read()


@pytest.fixture(scope="session")
def lab(tmp_path_factory):
    root = tmp_path_factory.mktemp("lab")
    nbdir = root / "notebooks"
    shutil.copytree(REPO / "notebooks", nbdir)
    conf = root / "config"
    for d in ("config", "data", "runtime", "settings", "workspaces"):
        (root / d).mkdir(exist_ok=True)
    # no news, no update checks: this machine has no network beyond localhost
    (root / "settings" / "@jupyterlab").mkdir(parents=True)
    (root / "settings" / "@jupyterlab" / "apputils-extension").mkdir()
    (root / "settings" / "@jupyterlab" / "apputils-extension" / "notification.jupyterlab-settings").write_text(
        json.dumps({"fetchNews": "false", "checkForUpdates": False}))
    port, token = _free_port(), secrets.token_hex(16)
    env = dict(os.environ, JUPYTER_CONFIG_DIR=str(conf), JUPYTER_RUNTIME_DIR=str(root / "runtime"),
               JUPYTERLAB_SETTINGS_DIR=str(root / "settings"), JUPYTERLAB_WORKSPACES_DIR=str(root / "workspaces"),
               PYTHONHASHSEED="0", MPLBACKEND="Agg")
    cmd = [sys.executable, "-m", "jupyter", "lab", "--no-browser", "--ip=127.0.0.1", f"--port={port}",
           "--ServerApp.port_retries=0", f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={nbdir}",
           "--LabApp.extension_manager=readonly", "--LabApp.expose_app_in_browser=True",
           "--LabApp.news_url=", "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate"]
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        cmd.append("--allow-root")
    log = open(root / "server.log", "w")
    proc = subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    url = f"http://127.0.0.1:{port}"
    deadline = time.time() + 90
    while True:
        try:
            if _get(f"{url}/api/status?token={token}")[0] == 200:
                break
        except OSError:
            pass
        if proc.poll() is not None or time.time() > deadline:
            log.flush()
            raise RuntimeError("JupyterLab did not start:\n" + (root / "server.log").read_text()[-3000:])
        time.sleep(0.3)
    yield {"url": url, "token": token, "root": nbdir, "log": root / "server.log"}
    try:
        req = urllib.request.Request(f"{url}/api/shutdown?token={token}", method="POST")
        urllib.request.urlopen(req, timeout=10)
        proc.wait(timeout=15)
    except Exception:  # noqa: BLE001 - fall back to the PID
        pass
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
    log.close()


@pytest.fixture(scope="session")
def browser(tmp_path_factory):
    from playwright.sync_api import sync_playwright

    if not Path(CHROMIUM).exists():
        pytest.fail(f"{CHROMIUM} not found: install Debian's chromium (make test-browser does)")
    SHOTS.mkdir(parents=True, exist_ok=True)
    with sync_playwright() as p:
        ctx = p.chromium.launch_persistent_context(
            str(tmp_path_factory.mktemp("chromium-profile")), executable_path=CHROMIUM, headless=True,
            args=CHROMIUM_ARGS, viewport={"width": 1400, "height": 1000})
        yield ctx
        ctx.close()


# -- widget latency: collected by the slider test, printed at the end of every run ------------
#: notebook -> {"drag": [...], "step": [...]}: ms from releasing a slider (drag) or pressing an
#: arrow key on it (one step, one value) to its new figure in the page
LATENCIES: dict = {}
LATENCY_GOAL_MS = 150.0


@pytest.fixture(scope="session")
def latencies():
    return LATENCIES


def _median(xs):
    xs = sorted(xs)
    n = len(xs)
    return xs[n // 2] if n % 2 else 0.5 * (xs[n // 2 - 1] + xs[n // 2])


def latency_table(data, goal=LATENCY_GOAL_MS):
    """Lines of text: median and worst per notebook and overall, and whether the goal is met.

    ``data`` maps a notebook to ``{"drag": [ms, ...], "step": [ms, ...]}``; the goal is about
    drags (release to the new figure).
    """
    if not data:
        return []

    def cells(xs):
        return f"{len(xs):>5} {_median(xs):>7.0f} {max(xs):>7.0f}" if xs else f"{0:>5} {'-':>7} {'-':>7}"

    lines = [f"{'':<28} {'drag: release -> figure':>21}   {'one step (arrow key)':>21}",
             f"{'notebook':<28} {'n':>5} {'median':>7} {'worst':>7}   {'n':>5} {'median':>7} {'worst':>7}  [ms]"]
    for name, kinds in sorted(data.items()):
        lines.append(f"{name:<28} {cells(kinds.get('drag', []))}   {cells(kinds.get('step', []))}")
    drags = [x for k in data.values() for x in k.get("drag", [])]
    steps = [x for k in data.values() for x in k.get("step", [])]
    lines.append(f"{'all':<28} {cells(drags)}   {cells(steps)}")
    if drags:
        met = _median(drags) <= goal
        lines.append(f"goal: median <= {goal:.0f} ms from release to new figure: {'met' if met else 'NOT met'}"
                     f" (median {_median(drags):.0f} ms over {len(drags)} drags; measured, not asserted)")
    return lines


def pytest_terminal_summary(terminalreporter):
    lines = latency_table(LATENCIES)
    if not lines:
        return
    terminalreporter.section("widget latency in JupyterLab")
    for line in lines:
        terminalreporter.write_line(line)
    SHOTS.mkdir(parents=True, exist_ok=True)
    (SHOTS / "latency.json").write_text(json.dumps(
        {"date": time.strftime("%Y-%m-%d"), "goal_ms": LATENCY_GOAL_MS,
         "ms": {name: {k: [round(x, 1) for x in v] for k, v in kinds.items()}
                for name, kinds in sorted(LATENCIES.items())}}, indent=1))
