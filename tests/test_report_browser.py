"""The reports in a real browser: headless Chromium, driven by Playwright.

Opened from disk and through `luxogp serve`, a report must draw without a console error or a
failed request, show a 3-D view that is not blank and that animates, list one clip per fitness
case, and (served) show a running run's new generation without a reload.  Without a Chromium
these tests are skipped, except under CI (`CI` set), where `.ci/run` installs Debian's.
"""

from __future__ import annotations

import io
import os
import shutil
import threading
import time

import pandas as pd
import pytest
from PIL import Image, ImageStat
from report_helpers import add_generation, running_copy

from luxogp.report.serve import make_server

CHROMIUM_FLAGS = ["--no-sandbox", "--disable-gpu", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                  "--disable-background-networking", "--disable-component-update", "--disable-sync",
                  "--no-first-run", "--disable-quic"]


def chromium_path() -> str | None:
    candidates = [os.environ.get("LUXOGP_CHROMIUM"), "chromium", "chromium-browser", "google-chrome"]
    return next((found for c in candidates if c and (found := shutil.which(c))), None)


@pytest.fixture(scope="module")
def browser():
    path = chromium_path()
    if path is None:
        message = "no Chromium: install Debian's `chromium` (or set LUXOGP_CHROMIUM) to run the browser tests"
        if os.environ.get("CI"):
            pytest.fail(message)
        pytest.skip(message)
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=path, args=CHROMIUM_FLAGS)
        yield browser
        browser.close()


class Page:
    """A browser page that records what went wrong: console errors, page errors, failed requests."""

    def __init__(self, browser, allowed_schemes: tuple[str, ...]):
        self.page = browser.new_page(viewport={"width": 1100, "height": 900})
        self.problems: list[str] = []
        self.requests: list[str] = []
        self.page.on("console", lambda m: m.type == "error" and self.problems.append(f"console: {m.text}"))
        self.page.on("pageerror", lambda e: self.problems.append(f"page error: {e}"))
        self.page.on("requestfailed", lambda r: self.problems.append(f"request failed: {r.url} {r.failure}"))
        self.page.on("response", lambda r: r.status >= 400 and self.problems.append(f"HTTP {r.status}: {r.url}"))
        self.page.on("request", lambda r: self.requests.append(r.url))
        self.allowed = allowed_schemes

    def open(self, url: str) -> None:
        self.page.goto(url)
        self.page.wait_for_function("() => window.luxogp && window.luxogp.ready", timeout=60_000)

    def check_clean(self) -> None:
        assert self.problems == []
        outside = [u for u in self.requests if not u.startswith(self.allowed)]
        assert outside == [], "the page asked for something from outside"

    def close(self) -> None:
        self.page.close()


def canvas_variance(page) -> float:
    png = page.locator("#viewer .stage canvas").screenshot()
    return ImageStat.Stat(Image.open(io.BytesIO(png)).convert("L")).var[0]


def check_viewer(page, cases: int) -> None:
    """A non-blank, animating view with one clip per case, a working pause and scrubber."""
    page.wait_for_function("() => window.luxogp.viewer && window.luxogp.clips.length > 0", timeout=60_000)
    assert page.locator("#clip option").count() == cases
    assert canvas_variance(page) > 20.0, "the 3-D view is blank"
    t0 = page.evaluate("window.luxogp.viewer.time")
    page.wait_for_function(f"() => Math.abs(window.luxogp.viewer.time - {t0}) > 0.2", timeout=20_000)
    page.click("#play")  # pause
    paused = page.evaluate("window.luxogp.viewer.time")
    time.sleep(0.5)
    assert page.evaluate("window.luxogp.viewer.time") == pytest.approx(paused)
    page.locator("#scrubber").fill("500")
    duration = page.evaluate("window.luxogp.viewer.duration")
    assert page.evaluate("window.luxogp.viewer.time") == pytest.approx(duration / 2, abs=0.01)
    before = page.locator("#viewer .stage canvas").screenshot()
    page.select_option("#clip", str(cases - 1))
    page.wait_for_timeout(300)
    assert page.evaluate("window.luxogp.viewer.index") == cases - 1
    assert page.locator("#viewer .stage canvas").screenshot() != before  # another clip, another pose


def test_the_demo_report_opened_from_disk(browser, demo_run):
    cases = len(pd.read_csv(demo_run / "best_cases.csv"))
    page = Page(browser, ("file:", "data:", "blob:"))
    try:
        page.open((demo_run / "report.html").as_uri())
        check_viewer(page.page, cases)
        assert page.page.locator("#fitness-chart path.series").count() == 3
        assert page.page.locator("#cases tbody tr").count() == cases
        page.check_clean()
    finally:
        page.close()


@pytest.fixture
def served(demo_run, tmp_path):
    root = tmp_path / "runs"
    shutil.copytree(demo_run, root / "finished")
    running_copy(demo_run, root / "running")
    server = make_server(root, "127.0.0.1", 0)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    yield root, server.url
    server.shutdown()
    server.server_close()


def test_served_runs_list_and_a_finished_run(browser, served, demo_run):
    root, url = served
    page = Page(browser, (url, "data:", "blob:"))
    try:
        page.open(url)
        rows = page.page.locator("#runs-body tr")
        assert rows.count() == 2
        states = {rows.nth(i).locator("a").inner_text(): rows.nth(i).get_attribute("data-state") for i in range(2)}
        assert states == {"finished": "finished", "running": "running"}
        page.page.click("text=finished")
        page.page.wait_for_function("() => window.luxogp && window.luxogp.ready && window.luxogp.data.kind === 'run'")
        check_viewer(page.page, len(pd.read_csv(demo_run / "best_cases.csv")))
        page.check_clean()
    finally:
        page.close()


def test_a_running_run_shows_a_new_generation_without_a_reload(browser, served):
    root, url = served
    page = Page(browser, (url, "data:", "blob:"))
    try:
        page.open(url + "running/")
        assert page.page.locator("#generation").inner_text() == "0"
        page.page.evaluate("window.notReloaded = true")
        generation = add_generation(root / "running")
        page.page.wait_for_function(f"() => document.getElementById('generation').textContent === '{generation}'",
                                    timeout=20_000)
        assert page.page.evaluate("window.notReloaded === true")
        assert page.page.evaluate("window.luxogp.polls") >= 1
        page.page.wait_for_function("() => document.querySelector('#fitness-chart path.series')"
                                    ".getAttribute('d').split('L').length === 2")  # two points now
        page.check_clean()
    finally:
        page.close()
