"""The built book and the live explorer in a real browser (Debian's chromium, driven by playwright).

The browser is the system's (``/usr/bin/chromium``, or ``$SOFTGRASP_CHROMIUM``), never a
downloaded one. The book is the session's quick build (tests/conftest.py), served from
127.0.0.1 by a server each test module starts and stops; the Voila explorer is started with
``softgrasp explore`` and stopped with Ctrl-C (SIGINT), as a reader would.
"""

from __future__ import annotations

import functools
import http.server
import json
import math
import os
import re
import signal
import socket
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
from pathlib import Path
from urllib.parse import urlsplit

import psutil
import pytest

from softgrasp.book import runner
from softgrasp.explore import model as explore
from softgrasp.grasp import matrix

ROOT = runner.ROOT

CHROMIUM = os.environ.get("SOFTGRASP_CHROMIUM", "/usr/bin/chromium")
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run"]
HOST = "127.0.0.1"
HANG = 300  # seconds: every wait below is for readiness, with this as a guard against a hang, not a speed target
HANG_MS = HANG * 1000  # playwright counts in milliseconds

playwright_sync = pytest.importorskip("playwright.sync_api")
pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif(not Path(CHROMIUM).is_file(), reason=f"no browser at {CHROMIUM} (apt-get install chromium)"),
]


# --------------------------------------------------------------------------- servers and browser

class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):  # keep the test output clean
        pass


@pytest.fixture(scope="module")
def site(quick_book):
    """The built book served over HTTP on 127.0.0.1 (a free port); stopped after the module."""
    server = http.server.ThreadingHTTPServer((HOST, 0), functools.partial(_Quiet, directory=str(quick_book)))
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://{HOST}:{server.server_address[1]}/", Path(quick_book)
    finally:
        server.shutdown()
        server.server_close()
        thread.join(10)


@pytest.fixture(scope="module")
def browser():
    with playwright_sync.sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=FLAGS)
        try:
            yield b
        finally:
            b.close()


class Watch:
    """Every request, failure and console error of one page."""

    def __init__(self, page, base: str):
        self.base, self.outside, self.failed, self.errors = base, [], [], []
        page.on("request", self._request)
        page.on("requestfailed", lambda r: self.failed.append(f"{r.url} ({r.failure})"))
        page.on("response", lambda r: r.status >= 400 and self.failed.append(f"{r.url} (HTTP {r.status})"))
        page.on("console", lambda m: m.type == "error" and self.errors.append(m.text))
        page.on("pageerror", lambda e: self.errors.append(str(e)))

    def _request(self, r):
        if not r.url.startswith(self.base) and urlsplit(r.url).scheme not in ("data", "blob", "about"):
            self.outside.append(r.url)

    def assert_clean(self, what: str):
        assert not self.outside, f"{what} requested outside {self.base}: {self.outside[:5]}"
        assert not self.failed, f"{what} had failed requests: {self.failed[:5]}"
        assert not self.errors, f"{what} logged console errors: {self.errors[:5]}"


def _pages(html: Path) -> list[str]:
    skip = ("_static", "_sources", "_images")
    return sorted(p.relative_to(html).as_posix() for p in html.rglob("*.html") if p.relative_to(html).parts[0] not in skip)


# --------------------------------------------------------------------------- the built book

def test_every_page_loads_with_no_outside_request_and_no_error(site, browser):
    base, html = site
    pages = _pages(html)
    assert "notebooks/explore_grasp.html" in pages and "ledger.html" in pages
    for name in pages:
        text = (html / name).read_text(encoding="utf-8")
        if 'http-equiv="Refresh"' in text:  # the root redirect: its requests are cut short by the redirect
            target = re.search(r'url=([^"]+)"', text).group(1)
            assert (html / target).is_file(), f"{name} redirects to a missing {target}"
            continue
        page = browser.new_page()
        watch = Watch(page, base)
        page.goto(base + name, wait_until="load")
        page.wait_for_load_state("networkidle")
        images = page.evaluate("Array.from(document.images).map(i => [i.getAttribute('src'), i.complete, i.naturalWidth])")
        assert all(done and width > 0 for _, done, width in images), f"{name}: broken images {images}"
        if page.locator(".math").count():
            page.wait_for_function("window.MathJax && MathJax.startup && MathJax.startup.document"
                                   " && document.querySelectorAll('mjx-container').length > 0", timeout=HANG_MS)
            left = page.evaluate("Array.from(document.querySelectorAll('.math'))"
                                 ".filter(e => !e.querySelector('mjx-container')).length")
            assert left == 0, f"{name}: {left} equations not typeset by MathJax"
        watch.assert_clean(name)
        page.close()


def test_chapter_pages_have_non_empty_figures(site):
    _, html = site
    page = (html / "notebooks" / "table2_optimal_grasp.html").read_text(encoding="utf-8")
    assert "<img" in page
    for img in (html / "_images").glob("*.png"):
        assert img.stat().st_size > 100, img


def _static_values(page) -> dict:
    return page.evaluate("""() => Object.fromEntries(['eta', 'force', 'pressure', 'holds'].map(
        k => [k, document.getElementById('sg-static-' + k + '-out').textContent]))""")


def _set_range(page, key: str, index: int) -> float:
    """Move a range control (as a user's drag ends: value + input event); return the page's handling time (ms)."""
    return page.evaluate("""([key, v]) => { const el = document.getElementById('sg-static-' + key);
        const t0 = performance.now(); el.value = String(v);
        el.dispatchEvent(new Event('input', {bubbles: true})); return performance.now() - t0; }""", [key, index])


def test_static_explorer_shows_the_package_values_offline(site, browser):
    base, html = site
    page = browser.new_page()
    watch = Watch(page, base)
    page.goto(base + "notebooks/explore_grasp.html", wait_until="load")
    page.wait_for_function("window.Plotly && document.querySelector('#sg-static-plot .main-svg')", timeout=HANG_MS)
    data = json.loads(page.locator("#sg-static-data").text_content())
    text = page.evaluate("document.body.innerText")
    assert "Precomputed at build time" in text and "softgrasp explore" in text  # what, at what resolution, how live
    times = []
    for tilt, spread, mu, mass_g in ((90.0, 90.0, 0.5, 300), (105.0, 75.0, 0.75, 200), (120.0, 60.0, 1.0, 100)):
        i, j, k = (min(range(len(data[key])), key=lambda n: abs(data[key][n] - v))
                   for key, v in (("tilt", tilt), ("spread", spread), ("mu", mu)))
        times += [_set_range(page, "tilt", i), _set_range(page, "spread", j), _set_range(page, "mu", k),
                  _set_range(page, "mass", mass_g)]
        shown = _static_values(page)
        live = explore.evaluate(explore.Settings(tilt=math.radians(data["tilt"][i]),
                                                 spread=math.radians(data["spread"][j]), mu=data["mu"][k],
                                                 mass=mass_g / 1e3))
        assert float(shown["eta"]) == pytest.approx(live.eta, rel=1e-5)  # shown to 6 digits
        if live.feasible:
            assert float(shown["force"]) == pytest.approx(live.min_force, rel=1e-4, abs=1e-4)  # shown to 1e-4 N
        else:
            assert shown["force"] == "infeasible"
        if live.holds:
            assert float(shown["pressure"]) == pytest.approx(live.pressure / 1e3, abs=0.06)  # shown to 0.1 kPa
        assert shown["holds"] == ("yes" if live.holds else "no")
    print(f"static explorer: control change answered in {max(times):.1f} ms at most, "
          f"{sorted(times)[len(times) // 2]:.1f} ms median")
    watch.assert_clean("the static explorer")
    page.close()


# --------------------------------------------------------------------------- the live explorer (Voila)

def _free_port() -> int:
    with socket.socket() as s:
        s.bind((HOST, 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def voila():
    """``softgrasp explore --port N``, its address and its start time; stopped with SIGINT afterwards."""
    port = _free_port()
    start = time.perf_counter()
    proc = subprocess.Popen([sys.executable, "-m", "softgrasp", "explore", "--port", str(port)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    url = f"http://{HOST}:{port}/"
    try:
        line = proc.stdout.readline()  # readiness: explore prints its address once Voila answers on it
        assert url in line, f"softgrasp explore did not serve: {line!r} {proc.stderr.read()[-2000:]}"
        yield url, start, proc
    finally:
        family = psutil.Process(proc.pid).children(recursive=True) if proc.poll() is None else []
        proc.send_signal(signal.SIGINT)  # Ctrl-C
        try:
            proc.wait(HANG)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
            raise
        gone, alive = psutil.wait_procs(family, timeout=HANG)
        for p in alive:
            p.kill()
        assert proc.returncode == 0, proc.stderr.read()[-2000:]
        assert not alive, f"left running after Ctrl-C: {[p.pid for p in alive]}"
        with pytest.raises(OSError):
            socket.create_connection((HOST, port), timeout=0.5).close()


def _wait_until_it_answers(url: str, proc, what: str) -> None:
    """Poll ``url`` until the server answers HTTP (any status), or fail if it exits; ``HANG`` s guard a hang."""
    deadline = time.monotonic() + HANG
    while True:
        try:
            with urllib.request.urlopen(url, timeout=5):
                return
        except urllib.error.HTTPError:
            return  # an answer
        except OSError:
            assert proc.poll() is None, f"{what} exited with status {proc.returncode}"
            assert time.monotonic() < deadline, f"{what} did not answer within {HANG} s (hung?)"
            time.sleep(0.2)


def _stop_group(proc) -> None:
    """Stop a server started in its own session, and everything it started: SIGTERM to the group (a clean
    shutdown, which jupyter does without asking), then SIGKILL to whatever is left after ``HANG`` s."""
    if proc.poll() is None:
        family = psutil.Process(proc.pid).children(recursive=True)
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(HANG)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
        _, alive = psutil.wait_procs(family, timeout=HANG)
        for p in alive:
            p.kill()


def _summary(page, key: str) -> str:
    return page.locator(f".sg-summary #sg-{key}").text_content()


def _expect(page, key: str, text: str, timeout: float = HANG_MS):
    page.wait_for_function("([k, t]) => { const e = document.querySelector('.sg-summary #sg-' + k);"
                           " return e && e.textContent === t; }", arg=[key, text], timeout=timeout)


def _type_into(page, selector: str, value: str):
    box = page.locator(selector)
    box.click()
    page.keyboard.press("Control+A")
    page.keyboard.type(value)
    page.keyboard.press("Enter")


def test_voila_explorer_answers_sliders_and_optimises(voila, browser):
    url, start, _ = voila
    page = browser.new_page()
    watch = Watch(page, url)
    page.goto(url, wait_until="load")
    page.wait_for_selector(".sg-summary #sg-eta", timeout=HANG_MS)
    interactive = time.perf_counter() - start
    A, d = 0.054, math.radians
    first = explore.evaluate(explore.Settings())
    assert _summary(page, "eta") == f"{first.eta:.6g}"

    # a slider moved by the browser: type into the tilt slider's readout
    t0 = time.perf_counter()
    _type_into(page, ".sg-tilt .widget-readout", "100")
    moved = explore.evaluate(explore.Settings(tilt=d(100.0)))
    _expect(page, "eta", f"{moved.eta:.6g}")
    _expect(page, "force", f"{moved.min_force:.4f}")
    answered = time.perf_counter() - t0

    # an invalid input shows the message, not a traceback
    _type_into(page, ".sg-radius input", "-5")
    page.wait_for_selector(".sg-summary #sg-message", timeout=HANG_MS)
    assert "radius must be" in page.locator(".sg-summary #sg-message").text_content()
    assert "Traceback" not in page.content()
    _type_into(page, ".sg-radius input", "54")
    _expect(page, "eta", f"{moved.eta:.6g}")

    # the optimise button reaches the known optimum: the equatorial square, eta = 32 A^3
    page.locator(".sg-optimise-button").click()
    _expect(page, "eta", f"{matrix.eta_optimum(4, A, hemisphere=True):.6g}")
    print(f"voila: interactive {interactive:.1f} s after start; slider change answered in {answered:.2f} s "
          "(browser round trip)")
    watch.assert_clean("the Voila explorer")
    page.close()


# --------------------------------------------------------------------------- any chapter live (JupyterLab)

def test_jupyterlab_opens_a_chapter_as_a_notebook(browser, tmp_path):
    """The set-up (make install) makes JupyterLab open the .md chapters as notebooks (jupytext)."""
    port = _free_port()
    cmd = [sys.executable, "-m", "jupyter", "lab", "--no-browser", "--allow-root", f"--port={port}",
           f"--ServerApp.ip={HOST}", "--IdentityProvider.token=", "--ServerApp.password=",
           f"--ServerApp.root_dir={ROOT}", f"--LabApp.workspaces_dir={tmp_path}",
           f"--LabApp.user_settings_dir={tmp_path}"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        _wait_until_it_answers(f"http://{HOST}:{port}/api/status", proc, "jupyter lab")
        page = browser.new_page()
        page.goto(f"http://{HOST}:{port}/lab/workspaces/test/tree/notebooks/fig06_kinematics.md?reset",
                  wait_until="load")
        page.wait_for_selector(".jp-NotebookPanel .jp-CodeCell", timeout=HANG_MS)  # a notebook, not a text editor
        assert page.locator(".jp-FileEditor").count() == 0
        model = page.evaluate(f"fetch('/api/contents/notebooks/fig06_kinematics.md?type=notebook&content=1')"
                              ".then(r => r.json())")
        source = (ROOT / "notebooks" / "fig06_kinematics.md").read_text(encoding="utf-8")
        cells = [c for c in model["content"]["cells"] if c["cell_type"] == "code"]
        assert len(cells) == source.count("```{code-cell}") and "parameters" in cells[0]["metadata"]["tags"]
        page.close()
    finally:
        _stop_group(proc)


# --------------------------------------------------------------------------- what a reader sees at 1280 px

READER = {"width": 1280, "height": 900}
"""The reader's window."""

DEBRIS = re.compile(r"<matplotlib\.[A-Za-z.]+ (object )?at 0x|PosixPath\(|<Figure size \d|object at 0x[0-9a-f]+>")
"""What a notebook prints when a cell ends on an object: never on a built page."""


def _contrast(page, selector: str) -> list[float]:
    """WCAG contrast ratios of the text of the elements matching ``selector`` against their backgrounds."""
    return page.evaluate("""(sel) => {
        const rgb = s => (s.match(/[\\d.]+/g) || []).map(Number);
        const lum = ([r, g, b]) => { const f = c => { c /= 255; return c <= 0.03928 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4; };
            return 0.2126 * f(r) + 0.7152 * f(g) + 0.0722 * f(b); };
        const bg = el => { for (let e = el; e; e = e.parentElement) { const c = rgb(getComputedStyle(e).backgroundColor);
            if (c.length === 3 || (c.length === 4 && c[3] > 0.5)) return c.slice(0, 3); }
            return rgb(getComputedStyle(document.body).backgroundColor).slice(0, 3); };
        return Array.from(document.querySelectorAll(sel)).filter(e => e.textContent.trim()).map(e => {
            const a = lum(rgb(getComputedStyle(e).color).slice(0, 3)), b = lum(bg(e));
            return (Math.max(a, b) + 0.05) / (Math.min(a, b) + 0.05); });
    }""", selector)


def test_every_figure_shows_at_three_quarters_of_its_width_and_no_page_shows_debris_or_clips_a_table(site, browser):
    base, html = site
    page = browser.new_page(viewport=READER)
    problems = []
    for name in _pages(html):
        if 'http-equiv="Refresh"' in (html / name).read_text(encoding="utf-8"):
            continue
        page.goto(base + name, wait_until="load")
        page.wait_for_load_state("networkidle")
        shrunk = page.evaluate("""() => Array.from(document.querySelectorAll('article img, main img'))
            .filter(i => i.naturalWidth > 0 && i.getBoundingClientRect().width < 0.75 * i.naturalWidth)
            .map(i => [i.getAttribute('src'), Math.round(i.getBoundingClientRect().width), i.naturalWidth])""")
        problems += [f"{name}: {src} shown at {w} px of {n}" for src, w, n in shrunk]
        text = page.inner_text("main") if page.locator("main").count() else page.inner_text("body")
        problems += [f"{name}: debris {m.group(0)!r}" for m in DEBRIS.finditer(text)]
        clipped = page.evaluate("""() => Array.from(document.querySelectorAll('main table')).filter(t => {
            if (t.getBoundingClientRect().right <= document.querySelector('main').getBoundingClientRect().right + 1)
                return false;
            for (let e = t.parentElement; e && e.tagName !== 'MAIN'; e = e.parentElement) {
                const o = getComputedStyle(e).overflowX; if (o === 'auto' || o === 'scroll') return false; }
            return true; }).length""")
        if clipped:
            problems.append(f"{name}: {clipped} table(s) wider than the page and not scrollable")
        cut = page.evaluate("""() => Array.from(document.querySelectorAll('div.cell_input pre, div.cell_output pre'))
            .filter(e => e.scrollWidth > e.clientWidth + 1).length""")
        if cut:
            problems.append(f"{name}: {cut} code cell(s) or output(s) wider than their box (cut off at the right)")
    page.close()
    assert not problems, "\n".join(problems[:30])


def test_the_landing_page_states_the_counts_of_the_results_files(site, browser):
    from softgrasp.book import findings

    base, html = site
    results = html.parents[2] / "results"
    if not results.is_dir():
        pytest.skip("a reused book (SOFTGRASP_QUICK_BOOK) without its results beside it")
    f = findings.collect(results)
    page = browser.new_page(viewport=READER)
    page.goto(base + "intro.html", wait_until="load")
    text = " ".join(page.inner_text("main").split())
    for verdict, n in f["counts_paper"].items():
        if n:
            assert f"{n} {verdict}" in text, f"the landing page does not say '{n} {verdict}'"
    page.close()


@pytest.mark.parametrize("theme", ["light", "dark"])
def test_verdicts_and_claim_ids_are_readable_in_both_themes(site, browser, theme):
    base, _ = site
    page = browser.new_page(viewport=READER, color_scheme=theme)
    page.goto(base + "notebooks/scorecard.html", wait_until="load")
    page.evaluate("(t) => { document.documentElement.dataset.theme = t; document.documentElement.dataset.mode = t; }",
                  theme)
    page.wait_for_timeout(200)  # the theme's transition settles (not a readiness wait: styles apply at once)
    ratios = _contrast(page, "main table td, main table th, main .sg-verdict")
    assert ratios, "the scorecard shows no table"
    low = sorted(r for r in ratios if r < 4.5)
    assert not low, f"{len(low)} of {len(ratios)} cells below a 4.5:1 contrast in the {theme} theme: {low[:5]}"
    page.close()
