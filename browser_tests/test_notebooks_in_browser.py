"""Every notebook with widgets, run in JupyterLab in a real browser; and the RISE slideshow."""

from __future__ import annotations

import json
import time
from functools import partial
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SHOTS = REPO / "build" / "browser"
WIDGET_MIME = "application/vnd.jupyter.widget-view+json"


def widget_notebooks():
    out = []
    for p in sorted((REPO / "notebooks").glob("[0-9][0-9]_*.ipynb")):
        nb = json.loads(p.read_text())
        if any(WIDGET_MIME in o.get("data", {}) for c in nb["cells"] if c["cell_type"] == "code"
               for o in c.get("outputs", [])):
            out.append(p.name)
    return out


KERNEL_READY = """(name) => {
  const w = window.jupyterapp && window.jupyterapp.shell.currentWidget;
  if (!w || !w.sessionContext || !w.sessionContext.session) return false;
  if (!w.context || !w.context.path.endsWith(name)) return false;
  const k = w.sessionContext.session.kernel;
  return !!k && k.connectionStatus === 'connected' && k.status === 'idle';
}"""

ALL_EXECUTED = """() => {
  const w = window.jupyterapp.shell.currentWidget;
  const k = w.sessionContext.session.kernel;
  const pending = w.content.widgets.filter(c => c.model.type === 'code'
      && c.model.sharedModel.getSource().trim() && c.model.executionCount === null);
  return k.status === 'idle' && pending.length === 0;
}"""

SNAPSHOT = """(el) => {
  const imgs = Array.from(el.querySelectorAll('img')).map(i => i.src + ':' + i.naturalWidth);
  const canv = Array.from(el.querySelectorAll('canvas')).map(c => c.toDataURL().length + c.toDataURL().slice(-64));
  const text = Array.from(el.querySelectorAll('.widget-html-content, .widget-label'))
      .filter(t => !t.closest('.widget-readout')).map(t => t.textContent);
  return {imgs, canv, text};
}"""


def open_and_run(page, lab, name):
    page.set_default_timeout(20_000)
    # a fresh workspace per notebook, so no earlier tab is restored and becomes current
    workspace = Path(name).stem.replace("_", "-")
    page.goto(f"{lab['url']}/lab/workspaces/{workspace}/tree/{name}?reset&token={lab['token']}")
    page.wait_for_function(KERNEL_READY, arg=name, timeout=90_000)
    page.evaluate("() => window.jupyterapp.commands.execute('notebook:clear-all-cell-outputs')")
    page.evaluate("() => window.jupyterapp.commands.execute('notebook:run-all-cells')")
    time.sleep(1.0)
    page.wait_for_function(ALL_EXECUTED, timeout=120_000, polling=500)
    time.sleep(1.5)  # let widget views render
    print(f"{name}: all cells executed", flush=True)


CENTRE_IN_PANEL = """(e) => {
  let p = e.parentElement;
  while (p && !(p.scrollHeight > p.clientHeight && /(auto|scroll)/.test(getComputedStyle(p).overflowY)))
    p = p.parentElement;
  if (!p) { e.scrollIntoView({block: 'center'}); return; }
  const r = e.getBoundingClientRect(), pr = p.getBoundingClientRect();
  p.scrollTop += (r.top - pr.top) - p.clientHeight / 2;
}"""


def settle(area, quiet=1.0, timeout=15.0):
    """The output's snapshot once it has not changed for ``quiet`` seconds (no update in flight)."""
    last, since, start = area.evaluate(SNAPSHOT), time.time(), time.time()
    while time.time() - since < quiet and time.time() - start < timeout:
        time.sleep(0.25)
        now = area.evaluate(SNAPSHOT)
        if now != last:
            last, since = now, time.time()
    return last


# Widget latency: from the mouse release (or a key press) to the new figure in the page, timed in
# the page itself: performance.now() at pointerup/keydown, and at each `load` of an output <img>.
# With continuous updates a drag sends several values; the figure of the released value is the
# last image to load once the output has settled. Canvases (ipympl) are timed by polling.
ARM_TIMER = """(el) => {
  const t = {start: null, loads: []};
  window.__klTimer = t;
  const mark = () => { if (t.start === null) t.start = performance.now(); };
  for (const ev of ['pointerup', 'mouseup', 'keydown'])
    document.addEventListener(ev, mark, {capture: true, once: true});
  if (!el.__klTimed) {
    el.__klTimed = true;
    el.addEventListener('load', e => {
      if (e.target.tagName === 'IMG' && window.__klTimer) window.__klTimer.loads.push(performance.now());
    }, true);
  }
}"""


def timed(page, area, action):
    """Run ``action()`` (a drag or a key press), wait until the output settles; returns the ms
    from the release (key press) to the last new image, 0 if it had already arrived, or None
    when the figure did not change."""
    area.evaluate(ARM_TIMER)
    before = area.evaluate(SNAPSHOT)
    action()
    released, polled = time.perf_counter(), None
    while time.perf_counter() < released + 15:
        now = area.evaluate(SNAPSHOT)
        if now["imgs"] != before["imgs"] or now["canv"] != before["canv"]:
            polled = (time.perf_counter() - released) * 1e3
            break
        time.sleep(0.02)
    settle(area)
    timer = page.evaluate("() => window.__klTimer")
    after = [t for t in timer["loads"] if timer["start"] is not None and t >= timer["start"]]
    if after:
        return after[-1] - timer["start"]
    return 0.0 if timer["loads"] else polled


def record(latencies, name, kind, ms):
    if ms is not None:
        latencies.setdefault(name, {}).setdefault(kind, []).append(ms)


def key_step(page, handle, key):
    handle.evaluate(CENTRE_IN_PANEL)
    handle.focus()
    page.keyboard.press(key)


def drag(page, handle, dx):
    # JupyterLab scrolls inside its own notebook panel: centre the handle there, check it is
    # on screen, then press, move and release like a user
    for _ in range(3):
        handle.evaluate(CENTRE_IN_PANEL)
        time.sleep(0.3)
        box = handle.bounding_box()
        if 0 < box["y"] < page.viewport_size["height"] - box["height"]:
            break
    else:
        raise AssertionError(f"could not scroll the slider handle into view (at y = {box['y']:.0f})")
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + dx, y, steps=6)
    page.mouse.up()


@pytest.mark.parametrize("name", widget_notebooks())
def test_widgets_render_and_respond(lab, browser, name, latencies):
    page = browser.new_page()
    try:
        open_and_run(page, lab, name)
        panel = page.locator(".jp-NotebookPanel:visible")
        text = panel.inner_text()
        assert "Error displaying widget" not in text
        assert "Traceback" not in text, "a cell raised in the browser"
        sliders = panel.locator(".widget-slider")
        n = sliders.count()
        assert n > 0, "a widget notebook without sliders?"
        for i in range(n):
            slider = sliders.nth(i)
            handle = slider.locator(".noUi-handle").first
            area = slider.locator("xpath=ancestor::div[contains(@class, 'jp-OutputArea-output')][1]")
            before = settle(area)
            has_figure = bool(before["imgs"] or before["canv"])
            if has_figure:
                assert all(not s.endswith(":0") for s in before["imgs"]), "an image did not load"
            changed = False
            for dx in (30, -60, 30):
                if has_figure:
                    ms = timed(page, area, partial(drag, page, handle, dx))
                    if ms is None:
                        continue        # no new figure within 15 s: the end of the range?
                    record(latencies, name, "drag", ms)
                else:
                    drag(page, handle, dx)
                deadline = time.time() + 15
                while time.time() < deadline:
                    after = area.evaluate(SNAPSHOT)
                    figure_changed = after["imgs"] != before["imgs"] or after["canv"] != before["canv"]
                    if (figure_changed if has_figure else after["text"] != before["text"]):
                        changed = True
                        break
                    time.sleep(0.2)
                if changed:
                    # put it back near where it was, so the next slider starts from the
                    # notebook's state (a key at a full turn, say, makes its axis sliders inert)
                    if has_figure:
                        record(latencies, name, "drag", timed(page, area, partial(drag, page, handle, -dx)))
                        # one value, no backlog: one slider step with the keyboard, and back
                        for key in ("ArrowRight", "ArrowLeft"):
                            record(latencies, name, "step", timed(page, area, partial(key_step, page, handle, key)))
                    else:
                        drag(page, handle, -dx)
                        settle(area)
                    break
            label = slider.inner_text().strip().splitlines()[0] if slider.inner_text().strip() else f"#{i}"
            if not changed:
                after = area.evaluate(SNAPSHOT)
                print(f"{name}: slider {label!r} readout now {slider.locator('.widget-readout').inner_text()!r};"
                      f" images before {[s[-40:] for s in before['imgs']]} after {[s[-40:] for s in after['imgs']]}",
                      flush=True)
                area.screenshot(path=str(SHOTS / f"{Path(name).stem}-slider{i}.png"))
            assert changed, f"{name}: dragging slider {label!r} did not change its figure"
            print(f"{name}: slider {i + 1}/{n} ({label}) changes its figure", flush=True)
        page.screenshot(path=str(SHOTS / f"{Path(name).stem}.png"), full_page=True)
        outputs = panel.locator(".jp-OutputArea-output:has(.widget-slider)")
        for k in range(outputs.count()):          # each widget after its sliders were dragged
            outputs.nth(k).evaluate(CENTRE_IN_PANEL)
            outputs.nth(k).screenshot(path=str(SHOTS / f"{Path(name).stem}-widget{k + 1}.png"))
    finally:
        page.close()


def test_rise_slideshow_opens(lab, browser):
    page = browser.new_page()
    try:
        page.goto(f"{lab['url']}/rise/00_start_here.ipynb?token={lab['token']}")
        page.wait_for_selector(".reveal .slides section", timeout=90_000)
        time.sleep(3.0)  # let the first slide lay out
        n_slides = page.locator(".reveal .slides > section").count()
        assert n_slides >= 5
        assert "Kinematics and Orientations" in page.locator(".reveal .slides").inner_text()
        page.screenshot(path=str(SHOTS / "rise_00_start_here.png"))
    finally:
        page.close()
