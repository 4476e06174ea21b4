"""The design report in a real browser: headless Chromium (Debian's ``chromium``) driven over
its DevTools protocol loads the page offline, and the tests assert that every figure is in the
DOM and drawn (non-blank pixels in its box on the screenshot), that no request left the page,
that the console stayed free of errors, and that the page reads at 1400 px on a screen and at
the width of an A4 page in print: no element wider than the window, no cell whose content spills
out, every figure at least 90 % of the column's width, the summary above the fold (on the first
printed page) and no word broken across lines.

Without chromium the tests skip, except in CI (``CI=true``), where they fail: ``.ci/run``
installs it. They start a browser: the ``slow`` tier.
"""

from __future__ import annotations

import base64
import io
import itertools
import json
import os
import re
import shutil
import subprocess
import tempfile
import time
import urllib.request

import pytest
from conftest import REPORT_FIGURES, needs

# slow tier: starts a browser (a few seconds of CPU beyond the report it loads)
pytestmark = [pytest.mark.slow, needs("matplotlib", "websocket", "PIL")]


FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
)
TIMEOUT = 60.0  # [s] for the browser to start and load the page


def chromium_path() -> str:
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    message = "chromium is not installed (apt-get install chromium); .ci/run installs it"
    if os.environ.get("CI", "").lower() == "true":
        pytest.fail(f"{message}: it must be present in CI")
    pytest.skip(message)


class DevTools:
    """A minimal synchronous DevTools-protocol client on one page target."""

    def __init__(self, ws_url: str):
        import websocket  # websocket-client

        self.ws = websocket.create_connection(ws_url, timeout=TIMEOUT, suppress_origin=True)
        self.ids = itertools.count(1)
        self.events: list[dict] = []

    def call(self, method: str, **params):
        i = next(self.ids)
        self.ws.send(json.dumps({"id": i, "method": method, "params": params}))
        while True:
            msg = json.loads(self.ws.recv())
            if msg.get("id") == i:
                if "error" in msg:
                    raise RuntimeError(f"{method}: {msg['error']}")
                return msg.get("result", {})
            self.events.append(msg)

    def wait_for(self, method: str, timeout: float = TIMEOUT) -> dict:
        for ev in self.events:
            if ev.get("method") == method:
                return ev
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            msg = json.loads(self.ws.recv())
            self.events.append(msg)
            if msg.get("method") == method:
                return msg
        raise TimeoutError(method)

    def drain(self, seconds: float) -> None:
        """Collect the events that arrive within ``seconds``."""
        import websocket

        self.ws.settimeout(seconds)
        try:
            while True:
                self.events.append(json.loads(self.ws.recv()))
        except websocket.WebSocketTimeoutException:
            pass
        finally:
            self.ws.settimeout(TIMEOUT)

    def close(self):
        self.ws.close()


def _start_browser(exe: str, profile: str):
    proc = subprocess.Popen(
        [exe, *FLAGS, f"--user-data-dir={profile}", "--remote-debugging-port=0", "about:blank"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    end = time.monotonic() + TIMEOUT
    while time.monotonic() < end:
        line = proc.stderr.readline()
        m = re.search(r"DevTools listening on (ws://[^\s]+)", line)
        if m:
            return proc, m.group(1)
        if not line and proc.poll() is not None:
            break
    proc.kill()
    raise RuntimeError("chromium did not start its DevTools endpoint")


def _page_ws(browser_ws: str) -> str:
    host = re.match(r"ws://([^/]+)/", browser_ws).group(1)
    with urllib.request.urlopen(f"http://{host}/json/list", timeout=10) as resp:  # the local browser only
        targets = json.load(resp)
    return next(t["webSocketDebuggerUrl"] for t in targets if t["type"] == "page")


@pytest.fixture(scope="module")
def browser():
    """One headless Chromium for the module: its DevTools endpoint."""
    exe = chromium_path()
    with tempfile.TemporaryDirectory(prefix="asc-chromium-", ignore_cleanup_errors=True) as profile:
        proc, browser_ws = _start_browser(exe, profile)
        try:
            yield browser_ws
        finally:
            proc.terminate()
            try:
                proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                proc.kill()


@pytest.fixture(scope="module")
def rendered(bench_report, browser):
    """Load the page in Chromium: (DOM facts, screenshot pixels, DevTools events)."""
    import numpy as np
    from PIL import Image

    dt = DevTools(_page_ws(browser))
    try:
        for domain in ("Page", "Network", "Runtime", "Log"):
            dt.call(f"{domain}.enable")
        dt.call("Emulation.setDeviceMetricsOverride", width=1000, height=1400, deviceScaleFactor=1, mobile=False)
        dt.call("Page.navigate", url=bench_report.as_uri())
        dt.wait_for("Page.loadEventFired")
        dt.drain(0.5)
        facts = dt.call(
            "Runtime.evaluate",
            returnByValue=True,
            expression="""JSON.stringify({
              height: document.documentElement.scrollHeight,
              figures: [...document.querySelectorAll('figure[data-figure]')].map(f => {
                const s = f.querySelector('svg'); const r = s ? s.getBoundingClientRect() : null;
                return {name: f.dataset.figure, svg: !!s, paths: s ? s.querySelectorAll('path').length : 0,
                        caption: (f.querySelector('figcaption') || {}).textContent || '',
                        x: r && r.left + scrollX, y: r && r.top + scrollY, w: r && r.width, h: r && r.height};
              }),
              images: [...document.querySelectorAll('img, link, script[src], iframe')].length
            })""",
        )
        facts = json.loads(facts["result"]["value"])
        shots = {}
        for f in facts["figures"]:  # one clipped screenshot per figure box
            clip = {"x": f["x"], "y": f["y"], "width": f["w"], "height": f["h"], "scale": 1}
            shot = dt.call("Page.captureScreenshot", format="png", clip=clip, captureBeyondViewport=True)
            img = Image.open(io.BytesIO(base64.b64decode(shot["data"]))).convert("RGB")
            shots[f["name"]] = np.asarray(img)
        dt.drain(0.2)
        events = list(dt.events)
    finally:
        dt.close()
    return facts, shots, events


EXPECTED = set(REPORT_FIGURES)


def test_every_figure_is_in_the_dom_with_a_caption(rendered):
    facts, _, _ = rendered
    names = {f["name"] for f in facts["figures"]}
    assert EXPECTED <= names
    assert any(n.startswith("bench-front-step") for n in names)  # the bench overlays
    for f in facts["figures"]:
        assert f["svg"] and f["paths"] > 12, f["name"]  # a bar chart (Fig. 24) draws few paths
        assert re.search(r"Figure \d+ \((Figs?\. [\d-]+|Table 4)", f["caption"]), f
    assert facts["images"] == 0  # inline SVG only: no <img>, <link>, <script src>, <iframe>


def test_every_figure_is_drawn(rendered):
    """Non-blank pixels in each figure's box: dark (ink) and coloured (curves) pixels."""
    facts, shots, _ = rendered
    for f in facts["figures"]:
        box = shots[f["name"]].astype(int)
        assert box.shape[0] > 100 and box.shape[1] > 300, (f["name"], box.shape)
        ink = (box.sum(axis=2) < 3 * 160).mean()  # text, axes, dark lines
        colour = (box.max(axis=2) - box.min(axis=2) > 60).mean()  # the curves' colours
        assert ink > 0.003, (f["name"], ink)
        assert colour > 0.002, (f["name"], colour)


def test_no_external_request_and_no_console_error(rendered, bench_report):
    _, _, events = rendered
    urls = [e["params"]["request"]["url"] for e in events if e.get("method") == "Network.requestWillBeSent"]
    assert bench_report.as_uri() in urls  # the listener saw the page itself
    assert [u for u in urls if not u.startswith(("file:", "data:"))] == []
    errors = [
        e
        for e in events
        if e.get("method") == "Runtime.exceptionThrown"
        or (e.get("method") == "Runtime.consoleAPICalled" and e["params"]["type"] in ("error", "assert"))
        or (e.get("method") == "Log.entryAdded" and e["params"]["entry"]["level"] == "error")
    ]
    assert errors == []


# the page's layout as the browser lays it out, measured in the page
LAYOUT_JS = r"""JSON.stringify((() => {
  const vw = document.documentElement.clientWidth;
  const wide = [];
  for (const el of document.querySelectorAll('body *')) {
    if (el.closest('svg') && el.tagName.toLowerCase() !== 'svg') continue;
    const r = el.getBoundingClientRect();
    if (r.width && (r.right > vw + 0.5 || r.left < -0.5)) wide.push(el.tagName + '#' + (el.id || ''));
  }
  const spill = [];
  for (const el of document.querySelectorAll('td, th, p, li, dd, figcaption, h1, h2, h3, h4, summary')) {
    if (el.scrollWidth > el.clientWidth + 1) spill.push(el.tagName + ': ' + el.textContent.slice(0, 60));
  }
  // words (runs of letters and digits) broken across two lines, within one block of text
  const blockOf = n => { let e = n.parentElement;
    while (e && getComputedStyle(e).display.startsWith('inline')) e = e.parentElement; return e; };
  const groups = new Map();
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  let node;
  while ((node = walker.nextNode())) {
    if (node.parentElement.closest('svg, style, title')) continue;
    const b = blockOf(node); if (!groups.has(b)) groups.set(b, []); groups.get(b).push(node);
  }
  const broken = [];
  for (const nodes of groups.values()) {
    let text = '', starts = [];
    for (const n of nodes) { starts.push(text.length); text += n.data; }
    const at = i => { let k = starts.length - 1; while (starts[k] > i) k--; return [nodes[k], i - starts[k]]; };
    for (const m of text.matchAll(/[A-Za-z0-9]+/g)) {
      if (m[0].length < 2) continue;
      const [n0, o0] = at(m.index), [n1, o1] = at(m.index + m[0].length - 1);
      const range = document.createRange(); range.setStart(n0, o0); range.setEnd(n1, o1 + 1);
      const tops = new Set([...range.getClientRects()].filter(r => r.width > 0).map(r => Math.round(r.top)));
      if (tops.size > 1) broken.push(m[0]);
    }
  }
  const column = document.querySelector('#figures').getBoundingClientRect().width;
  const figures = [...document.querySelectorAll('figure[data-figure] > svg')].map(s =>
    [s.parentElement.dataset.figure, s.getBoundingClientRect().width / column]);
  const summary = document.querySelector('#summary').getBoundingClientRect();
  return {width: vw, wide, spill, broken, figures, summaryBottom: summary.bottom + scrollY};
})())"""

VIEWS = {  # name: (width, height, media) [CSS px]; A4 is 210 mm x 297 mm less 10 mm / 12 mm margins
    "screen-1400": (1400, 900, "screen"),
    "print-a4": (718, 1032, "print"),
}


@pytest.fixture(scope="module", params=sorted(VIEWS))
def layout(request, bench_report, browser):
    """The page's layout facts in one view of :data:`VIEWS`: (view, fold [px], facts)."""
    width, height, media = VIEWS[request.param]
    dt = DevTools(_page_ws(browser))
    try:
        dt.call("Page.enable")
        dt.call("Emulation.setDeviceMetricsOverride", width=width, height=height, deviceScaleFactor=1, mobile=False)
        dt.call("Emulation.setScrollbarsHidden", hidden=True)
        dt.call("Emulation.setEmulatedMedia", media=media)
        dt.call("Page.navigate", url=bench_report.as_uri())
        dt.wait_for("Page.loadEventFired")
        dt.drain(0.3)
        facts = json.loads(dt.call("Runtime.evaluate", returnByValue=True, expression=LAYOUT_JS)["result"]["value"])
    finally:
        dt.close()
    return request.param, height, facts


def test_no_element_is_wider_than_the_window_and_no_cell_spills(layout):
    view, _, facts = layout
    assert facts["wide"] == [], view
    assert facts["spill"] == [], view


def test_figures_take_the_width_of_the_column(layout):
    view, _, facts = layout
    assert len(facts["figures"]) >= len(EXPECTED)
    narrow = [(name, round(share, 3)) for name, share in facts["figures"] if share < 0.9]
    assert narrow == [], view


def test_the_summary_is_above_the_fold(layout):
    view, fold, facts = layout
    assert facts["summaryBottom"] <= fold, (view, facts["summaryBottom"])


def test_no_word_is_broken_across_lines(layout):
    view, _, facts = layout
    assert facts["broken"] == [], view
