"""The reports in a real browser: headless Chromium, driven by Playwright.

Opened from disk and through `luxogp serve`, a report must draw without a console error or a
failed request, show a 3-D view that is not blank and that animates, list one clip per fitness
case, and (served) show a running run's new generation without a reload.  Without a Chromium
these tests are skipped, except under CI (`CI` set), where `.ci/run` installs Debian's.
"""

from __future__ import annotations

import io
import math
import os
import re
import shutil
import time

import pandas as pd
import pytest
from PIL import Image, ImageStat
from report_helpers import add_generation, running_copy, serving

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
        self.page.on("requestfailed", self._failed)
        self.page.on("response", lambda r: r.status >= 400 and self.problems.append(f"HTTP {r.status}: {r.url}"))
        self.page.on("request", lambda r: self.requests.append(r.url))
        self.allowed = allowed_schemes

    def _failed(self, request) -> None:
        # a live page's poll that the page itself cancels by navigating away (a click to the sweep page while a
        # poll is in flight) is aborted, not failed; anything else that fails is a problem
        if "ERR_ABORTED" in (request.failure or "") and "/api/" in request.url:
            return
        self.problems.append(f"request failed: {request.url} {request.failure}")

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
    assert page.locator("#clip option:not([value=generations])").count() == cases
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
    with serving(root) as url:
        yield root, url


def test_served_runs_list_and_a_finished_run(browser, served, demo_run):
    root, url = served
    page = Page(browser, (url, "data:", "blob:"))
    try:
        page.open(url)
        rows = page.page.locator("#runs-body tr")
        assert rows.count() == 2
        states = {rows.nth(i).locator("a.run-link").inner_text(): rows.nth(i).get_attribute("data-state")
                  for i in range(2)}
        assert states == {"finished": "finished", "running": "running"}
        page.page.click("a.run-link:text-is('finished')")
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


# --------------------------------------------------------------------------- the viewer, as an animator uses it


def viewer(page, expr: str):
    return page.evaluate(f"window.luxogp.viewer.{expr}")


def next_frames(page, count: int = 3) -> None:
    """Let the page draw a few frames (the viewer places the shadow and the camera in each)."""
    page.evaluate(f"new Promise(r => {{ let n = {count}; const f = () => (--n ? requestAnimationFrame(f) : r()); "
                  "requestAnimationFrame(f); })")


def test_the_viewer_steps_frames_at_the_clips_fps_with_speed_and_loop(browser, demo_run):
    from export_helpers import load_gltf

    extras = load_gltf(demo_run / "best_motion.glb")[0]["asset"]["extras"]
    fps, frames = extras["fps"], extras["clips"][0]["frames"]
    page = Page(browser, ("file:", "data:", "blob:"))
    try:
        page.open((demo_run / "report.html").as_uri())
        p = page.page
        p.wait_for_function("() => window.luxogp.viewer && window.luxogp.clips.length > 0", timeout=60_000)
        assert viewer(p, "fps") == fps and viewer(p, "frames") == frames
        p.click("#play")  # pause
        p.evaluate("window.luxogp.viewer.seek(0)")
        for _ in range(3):
            p.click("#step-forward")
        assert viewer(p, "frameNumber") == 3 and viewer(p, "time") == pytest.approx(3 / fps)
        next_frames(p)
        assert p.locator("#clock").inner_text().startswith(f"frame 3 / {frames - 1} at {fps:g} fps")
        p.click("#step-back")
        p.locator("#viewer .stage canvas").click()  # the keys work once the view has the focus
        p.keyboard.press("ArrowRight")
        p.keyboard.press("ArrowRight")
        assert viewer(p, "frameNumber") == 4 and viewer(p, "playing") is False
        p.evaluate(f"window.luxogp.viewer.seek({(frames - 1) / fps})")
        p.click("#step-forward")  # no frame after the last
        assert viewer(p, "frameNumber") == frames - 1

        p.select_option("#speed", "0.25")
        assert viewer(p, "mixer.timeScale") == 0.25
        p.evaluate("window.luxogp.viewer.seek(0)")
        p.click("#play")
        t0 = viewer(p, "time")
        time.sleep(1.0)
        advanced = viewer(p, "time") - t0
        assert 0.0 < advanced < 0.5, f"at a quarter speed a second of play went {advanced:.2f} s into the clip"
        p.select_option("#speed", "1")

        p.uncheck("#loop")  # once through, then it stops at the last frame
        p.evaluate("window.luxogp.viewer.seek(window.luxogp.viewer.duration - 0.15)")
        p.wait_for_function("() => window.luxogp.viewer.playing === false", timeout=20_000)
        assert viewer(p, "time") == pytest.approx(viewer(p, "duration"))
        assert p.locator("#play").inner_text() == "Play"
        p.click("#play")  # from the start again
        assert viewer(p, "playing") is True and viewer(p, "time") < 0.5
        page.check_clean()
    finally:
        page.close()


def test_the_viewer_follows_resets_and_draws_a_grid_and_a_contact_shadow(browser, demo_run):
    page = Page(browser, ("file:", "data:", "blob:"))
    try:
        page.open((demo_run / "report.html").as_uri())
        p = page.page
        p.wait_for_function("() => window.luxogp.viewer && window.luxogp.clips.length > 0", timeout=60_000)
        p.click("#play")
        p.evaluate("window.luxogp.viewer.seek(0)")
        next_frames(p)
        home = viewer(p, "camera.position.toArray()")
        center = "window.luxogp.viewer.characterBox().getCenter(window.luxogp.viewer.camera.position.clone()).x"
        shadow = viewer(p, "shadow.position.toArray()")
        assert shadow[0] == pytest.approx(p.evaluate(center), abs=1e-6), "the shadow lies under the character"
        assert 0.0 <= viewer(p, "clearance") < 0.05, "the clip starts on the ground"
        assert viewer(p, "shadow.material.opacity") > 0.4, "a dark shadow where it touches the ground"

        p.check("#follow")
        target0, x0 = viewer(p, "controls.target.x"), p.evaluate(center)
        p.evaluate("window.luxogp.viewer.character.position.x += 0.3")  # as a hop away would
        next_frames(p)
        moved = p.evaluate(center) - x0
        assert moved == pytest.approx(0.3, abs=1e-3)
        assert viewer(p, "controls.target.x") - target0 == pytest.approx(moved, abs=1e-4)
        assert viewer(p, "shadow.position.x") == pytest.approx(p.evaluate(center), abs=1e-6)
        p.uncheck("#follow")
        target1 = viewer(p, "controls.target.x")
        p.evaluate("window.luxogp.viewer.character.position.x -= 0.3")
        next_frames(p)
        assert viewer(p, "controls.target.x") == pytest.approx(target1), "not followed once unticked"

        p.evaluate("window.luxogp.viewer.camera.position.set(2, 2, 2)")
        p.click("#reset-camera")
        next_frames(p)
        assert viewer(p, "camera.position.toArray()") == pytest.approx(home, abs=1e-3)

        canvas = p.locator("#viewer .stage canvas")
        for part in ("grid", "shadow"):
            with_it = canvas.screenshot()
            p.evaluate(f"window.luxogp.viewer.{part}.visible = false")
            next_frames(p)
            assert canvas.screenshot() != with_it, f"the {part} is not drawn"
            p.evaluate(f"window.luxogp.viewer.{part}.visible = true")
            next_frames(p)
        page.check_clean()
    finally:
        page.close()


def test_the_generation_slider_plays_each_kept_generations_best(browser, demo_run):
    from luxogp.export.generations import kept_generations

    kept = [g for g, _ in kept_generations(demo_run)]
    page = Page(browser, ("file:", "data:", "blob:"))
    try:
        page.open((demo_run / "report.html").as_uri())
        p = page.page
        p.wait_for_function("() => window.luxogp.generations.length > 0", timeout=60_000)
        assert p.locator("#evolution").is_visible()
        assert p.locator("#generation-slider").get_attribute("max") == str(len(kept) - 1)
        p.locator("#generation-slider").fill("0")
        assert viewer(p, "action.getClip().name") == f"generation {kept[0]}"
        assert p.locator("#clip").input_value() == "generations"
        assert p.locator("#generation-label").inner_text().startswith(f"generation {kept[0]} · best at φ = 1")
        p.locator("#generation-slider").fill(str(len(kept) - 1))
        assert viewer(p, "action.getClip().name") == f"generation {kept[-1]}"
        p.select_option("#clip", "0")  # back to the cases
        assert viewer(p, "generation") is None and viewer(p, "action.getClip().name") == p.evaluate(
            "window.luxogp.clips[0]")
        p.select_option("#clip", "generations")  # and to the slider's generation
        assert viewer(p, "action.getClip().name") == f"generation {kept[-1]}"
        page.check_clean()
    finally:
        page.close()


# --------------------------------------------------------------------------- the runs page, to compare runs


@pytest.fixture
def runs_root(demo_run, tmp_path):
    """A runs folder: a run alone, and a sweep of a finished and a running run."""
    root = tmp_path / "runs"
    shutil.copytree(demo_run, root / "solo")
    shutil.copytree(demo_run, root / "sweep" / "a" / "seed1")
    running_copy(demo_run, root / "sweep" / "a" / "seed2")
    (root / "sweep" / "summary.csv").write_text("order,value,seed\n")
    with serving(root) as url:
        yield root, url


def series(page, chart: str = "fitness") -> list[str]:
    return page.eval_on_selector_all(f"#{chart}-chart path.series", "ps => ps.map(p => p.dataset.name)")


def listed(page) -> list[str]:
    return page.eval_on_selector_all("#runs-body tr[data-path]", "rs => rs.map(r => r.dataset.path)")


def test_the_runs_page_overlays_the_ticked_runs_curves(browser, runs_root):
    root, url = runs_root
    page = Page(browser, (url, "data:", "blob:"))
    try:
        page.open(url)
        p = page.page
        assert sorted(listed(p)) == ["solo", "sweep/a/seed1", "sweep/a/seed2"]
        p.wait_for_function("() => document.querySelectorAll('#fitness-chart path.series').length === 3")
        for chart in ("fitness", "hits", "diversity", "size"):
            assert sorted(series(p, chart)) == ["solo", "sweep/a/seed1", "sweep/a/seed2"]
        p.uncheck("#runs-body tr[data-path='solo'] input")
        p.wait_for_function("() => document.querySelectorAll('#fitness-chart path.series').length === 2")
        p.click("#select-none")
        p.wait_for_function("() => document.querySelectorAll('#fitness-chart path.series').length === 0")
        p.click("#select-all")
        p.wait_for_function("() => document.querySelectorAll('#fitness-chart path.series').length === 3")

        axis = "document.querySelector('#fitness-chart .axes').lastChild.previousSibling.textContent"
        assert p.evaluate(axis) == "individuals examined"
        for value, label in (("generation", "generation"), ("elapsed_s", "wall time (s)")):
            p.select_option("#x-axis", value)
            assert p.evaluate(axis) == label

        p.select_option("#x-axis", "generation")
        box = p.locator("#fitness-chart").bounding_box()
        p.mouse.move(box["x"] + box["width"] * 0.95, box["y"] + box["height"] * 0.5)
        readout = p.locator("#fitness-readout").inner_text()
        # nearest the right: the demo's last generation, and the running run's only one so far
        assert re.fullmatch(r"solo [\d.]+ \(at 1\) · sweep/a/seed1 [\d.]+ \(at 1\) · sweep/a/seed2 [\d.]+ \(at 0\)",
                            readout), readout
        p.mouse.move(box["x"] + box["width"] * 0.2, box["y"] + box["height"] * 0.5)
        readout = p.locator("#fitness-readout").inner_text()
        assert re.fullmatch(r"generation 0: solo [\d.]+ · sweep/a/seed1 [\d.]+ · sweep/a/seed2 [\d.]+",
                            readout), readout
        assert p.locator("#fitness-chart .hover").get_attribute("visibility") == "visible"
        page.check_clean()
    finally:
        page.close()


def test_the_runs_list_sorts_filters_and_groups_a_sweep(browser, runs_root):
    root, url = runs_root
    page = Page(browser, (url, "data:", "blob:"))
    try:
        page.open(url)
        p = page.page
        group = p.locator("#runs-body tr.group")
        assert group.count() == 1 and group.get_attribute("data-sweep") == "sweep"
        assert group.locator("a").get_attribute("href") == "/sweep/"
        assert "2 runs, 1 finished, 1 running" in group.inner_text()
        p.click("#runs th[data-sort='path']")
        assert listed(p) == ["solo", "sweep/a/seed1", "sweep/a/seed2"]
        assert p.get_attribute("#runs th[data-sort='path']", "aria-sort") == "ascending"
        p.click("#runs th[data-sort='path']")
        assert listed(p) == ["solo", "sweep/a/seed2", "sweep/a/seed1"], "sorted within the sweep"
        assert p.get_attribute("#runs th[data-sort='path']", "aria-sort") == "descending"

        p.fill("#filter", "seed2")
        assert listed(p) == ["sweep/a/seed2"]
        p.fill("#filter", "hop seed 1")  # every word, in the name, the state or the settings
        assert len(listed(p)) == 3
        p.fill("#filter", "nothing-like-this")
        assert listed(p) == [] and p.locator("#runs-body tr.group").count() == 0
        p.fill("#filter", "")
        p.select_option("#state-filter", "running")
        assert listed(p) == ["sweep/a/seed2"]
        p.select_option("#state-filter", "")

        running = p.locator("#runs-body tr[data-path='sweep/a/seed2']")
        solo = p.locator("#runs-body tr[data-path='solo']")
        assert "hop_flight · mujoco · 16 × 2" in solo.locator("td.settings").inner_text()
        assert "seed 1" in solo.locator("td.settings").inner_text()
        pace = running.locator("td.pace").inner_text()
        assert "left" in pace and "sims/s" in pace, pace
        assert solo.locator("a.motion-link").count() == 1
        assert running.locator("a.motion-link").count() == 0, "no motion, no dead link"

        p.click("#runs-body tr.group a")  # to the sweep ...
        p.wait_for_function("() => window.luxogp && window.luxogp.ready && window.luxogp.data.kind === 'sweep'")
        assert p.url == url + "sweep/"
        p.wait_for_function("() => document.querySelectorAll('#fitness-chart path.series').length === 2")
        p.click("#runs-body a.run-link:text-is('a/seed1')")  # ... to one of its runs ...
        p.wait_for_function("() => window.luxogp && window.luxogp.ready && window.luxogp.data.kind === 'run'")
        assert p.url == url + "sweep/a/seed1/"
        p.click("#sweep-link")  # ... and back
        p.wait_for_function("() => window.luxogp && window.luxogp.ready && window.luxogp.data.kind === 'sweep'")
        assert p.url == url + "sweep/"
        page.check_clean()
    finally:
        page.close()


def test_a_running_runs_page_shows_its_eta_and_no_dead_viewer(browser, runs_root):
    root, url = runs_root
    page = Page(browser, (url, "data:", "blob:"))
    try:
        page.open(url + "sweep/a/seed2/")
        p = page.page
        assert p.locator("#eta-box").is_visible() and p.locator("#eta").inner_text().endswith("s")
        assert float(p.locator("#sims-per-s").inner_text()) > 0
        assert not p.locator("#viewer .controls").first.is_visible() and not p.locator("#evolution").is_visible()
        add_generation(root / "sweep" / "a" / "seed2")  # the last generation: nothing left
        p.wait_for_function("() => document.getElementById('eta').textContent === '0 s'", timeout=20_000)
        page.check_clean()
    finally:
        page.close()


def test_a_sweep_report_from_disk_compares_its_runs_and_links_both_ways(browser, demo_run, tmp_path):
    from luxogp.report import write_report

    sweep = tmp_path / "sweep"
    for label in ("a", "b"):
        shutil.copytree(demo_run, sweep / label / "seed1")
    (sweep / "summary.csv").write_text("order,value,seed\n")
    write_report(sweep)
    page = Page(browser, ("file:", "data:", "blob:"))
    try:
        page.open((sweep / "report.html").as_uri())
        p = page.page
        assert sorted(series(p)) == ["a/seed1", "b/seed1"]
        p.click("#runs-body a.run-link:text-is('b/seed1')")
        p.wait_for_function("() => window.luxogp && window.luxogp.ready && window.luxogp.data.kind === 'run'")
        assert p.evaluate("document.getElementById('sweep-link').href") == (sweep / "report.html").as_uri()
        page.check_clean()
    finally:
        page.close()


def test_links_to_runs_with_url_characters_in_their_names_work(browser, demo_run, tmp_path):
    name = "odd #1 ?50% ü"
    root = tmp_path / "runs"
    shutil.copytree(demo_run, root / "sweep #2" / name)
    (root / "sweep #2" / "summary.csv").write_text("order,value,seed\n")
    with serving(root) as url:
        page = Page(browser, (url, "data:", "blob:"))
        try:
            page.open(url)
            p = page.page
            assert p.get_attribute("#runs-body tr.group a", "href") == "/sweep%20%232/"
            assert p.get_attribute("#runs-body a.run-link", "href") == "/sweep%20%232/odd%20%231%20%3F50%25%20%C3%BC/"
            assert p.evaluate("document.querySelector('#runs-body img.thumb').naturalWidth") > 0
            p.click("#runs-body a.run-link")
            p.wait_for_function("() => window.luxogp && window.luxogp.ready && window.luxogp.data.kind === 'run'")
            p.wait_for_function("() => window.luxogp.viewer && window.luxogp.clips.length > 0", timeout=60_000)
            p.click("#sweep-link")
            p.wait_for_function("() => window.luxogp && window.luxogp.ready && window.luxogp.data.kind === 'sweep'")
            assert p.evaluate("decodeURIComponent(location.pathname)") == "/sweep #2/"
            assert p.evaluate("document.querySelector('#runs-body img.thumb').naturalWidth") > 0
            p.click("#runs-body a.run-link")  # the sweep's link to its run
            p.wait_for_function("() => window.luxogp && window.luxogp.ready && window.luxogp.data.kind === 'run'")
            assert p.evaluate("decodeURIComponent(location.pathname)") == f"/sweep #2/{name}/"
            page.check_clean()
        finally:
            page.close()


#: a strict policy of the kind `luxogp serve` sends: no eval, no other origin, no inline handlers
STRICT_CSP = ("default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src 'self' data: blob:; "
              "connect-src 'self'; base-uri 'none'; form-action 'none'; frame-ancestors 'none'")


def until(page, expr: str, timeout: float = 60.0) -> None:
    """Wait for ``expr`` to hold in the page, asking from outside (Playwright's own waiting evaluates
    strings with eval, which the policy forbids)."""
    deadline = time.monotonic() + timeout
    while not page.evaluate(expr):
        assert time.monotonic() < deadline, f"timed out waiting for {expr}"
        time.sleep(0.1)


def test_the_pages_work_under_a_strict_content_security_policy(browser, runs_root):
    root, url = runs_root
    page = Page(browser, (url, "data:", "blob:"))

    policed = []

    def with_policy(route):
        response = route.fetch()
        route.fulfill(response=response, headers={**response.headers, "content-security-policy": STRICT_CSP})
        policed.append(route.request.url)

    violations = []
    page.page.on("console", lambda m: "Content Security Policy" in m.text and violations.append(m.text))
    page.page.route("**/*", with_policy)
    try:
        p = page.page
        p.goto(url)
        until(p, "window.luxogp && window.luxogp.ready && document.querySelectorAll('#fitness-chart path.series')"
              ".length === 3")
        p.click("#runs th[data-sort='best_of_run']")
        p.click("#runs-body a.run-link:text-is('solo')")
        until(p, "window.luxogp && window.luxogp.ready && window.luxogp.data.kind === 'run'")
        until(p, "window.luxogp.viewer && window.luxogp.generations.length > 0")
        p.click("#step-forward")
        assert canvas_variance(p) > 20.0, "the 3-D view is blank"
        assert violations == []
        page.check_clean()
        assert {url, url + "solo/"} <= set(policed), "the pages came without the policy"
    finally:
        page.close()


def test_the_viewer_plays_a_skinned_gltf(browser, tmp_path):
    # a run whose exports carry the skeleton (export.skeleton): the report's three.js viewer plays the skin, its
    # bones moving the one skinned mesh through the clip, as it plays the rigid links
    import subprocess
    import sys

    from conftest import DEMO_SETTINGS
    from helpers import ROOT

    out = tmp_path / "skinned"
    proc = subprocess.run([sys.executable, "-m", "luxogp", "run", str(ROOT / "configs" / "lamp_hop_quick.yaml"),
                           "--out", str(out), "--set", "export.skeleton=true", *DEMO_SETTINGS],
                          capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    page = Page(browser, ("file:", "data:", "blob:"))
    try:
        page.open((out / "report.html").as_uri())
        p = page.page
        check_viewer(p, 3)
        skinned = "window.luxogp.viewer.skins"
        # the one skinned mesh lamp_body: three.js makes a SkinnedMesh of each of its primitives (a material each)
        assert p.evaluate(f"{skinned}.length") >= 1
        assert p.evaluate(f"{skinned}.every(s => (s.name === 'lamp_body' || s.parent.name === 'lamp_body') "
                          f"&& s.skeleton === {skinned}[0].skeleton)")
        bone = f"{skinned}[0].skeleton.bones[0]"
        assert p.evaluate(f"{skinned}[0].skeleton.bones.length") == 4
        if viewer(p, "playing"):
            p.click("#play")  # pause
        positions, centres = [], []
        center = "window.luxogp.viewer.characterBox().getCenter(window.luxogp.viewer.camera.position.clone()).x"
        for t in (0.0, 1.0, 2.0):
            p.evaluate(f"window.luxogp.viewer.seek({t})")
            next_frames(p)
            positions.append(p.evaluate(f"{bone}.getWorldPosition({bone}.position.clone()).toArray()"))
            centres.append(p.evaluate(center))
        assert max(abs(a - b) for a, b in zip(positions[0], positions[2])) > 0.02, "the base bone does not move"
        # the box the camera follows and the shadow sits under is the skin's where its bones are, frame by frame
        assert abs(centres[2] - centres[0]) > 0.02 and all(map(math.isfinite, centres))
        assert canvas_variance(p) > 20.0
        page.check_clean()
    finally:
        page.close()


def test_the_studio_gallery_takes_picks_and_the_next_round_shows_them(browser, tmp_path):
    """An interactive run's gallery in a real browser: every candidate playing in 3-D, picks clicked and sent,
    and the next round's gallery leading with the favourite and without the reject."""
    from test_studio import Served, rounds_of

    served = Served(tmp_path)
    origin = f"http://127.0.0.1:{served.port}"
    served.waiting(1)
    page = Page(browser, (origin, "data:", "blob:"))
    try:
        page.open(f"{origin}/studio/")
        p = page.page
        p.wait_for_function("() => document.querySelectorAll('#gallery .stage[data-loaded=true]').length === 4",
                            timeout=60_000)
        assert p.locator("#gallery .candidate").count() == 4
        png = p.locator("#gallery .candidate").nth(0).locator("canvas").screenshot()
        assert ImageStat.Stat(Image.open(io.BytesIO(png)).convert("L")).var[0] > 20.0, "a blank 3-D view"
        assert p.locator("#gallery .candidate").nth(0).locator("select.clip option").count() == 1  # one goal
        cards = p.locator("#gallery .candidate")
        liked, rejected = cards.nth(1).get_attribute("data-digest"), cards.nth(3).get_attribute("data-digest")
        cards.nth(1).locator("button.mark-favourite").click()
        cards.nth(1).locator("button.mark-keep").click()
        cards.nth(3).locator("button.mark-reject").click()
        assert cards.nth(1).get_attribute("class").split().count("is-favourite") == 1
        p.click("#send-picks")
        p.wait_for_function("() => document.getElementById('picks-note').textContent.startsWith('sent')")
        assert p.locator("#picks-note").inner_text() == "sent: 1 favourite(s), 1 reject(s), 1 kept"
        # the next round, drawn without a reload
        p.wait_for_function("() => document.getElementById('gallery').dataset.round === '2'", timeout=60_000)
        p.wait_for_function("() => document.querySelectorAll('#gallery .stage[data-loaded=true]').length === 4",
                            timeout=60_000)
        first = p.locator("#gallery .candidate").nth(0)
        assert first.get_attribute("data-digest") == liked
        assert "your favourite before" in first.locator("h3").inner_text()
        shown = {p.locator("#gallery .candidate").nth(i).get_attribute("data-digest") for i in range(4)}
        assert rejected not in shown
        entry = rounds_of(served.out)[0]
        assert entry["by"] == "browser" and entry["candidates"][entry["favourites"][0]] == liked
        assert entry["candidates"][entry["rejects"][0]] == rejected and entry["keep"] == entry["favourites"]
        assert (served.out / "kept" / f"round-001-slot-{entry['keep'][0]}" / "skill.sexp").is_file()
        p.click("#skip-round")  # round 2 without picks
        p.wait_for_function("() => document.getElementById('gallery').dataset.round === '3'", timeout=60_000)
        p.wait_for_function("() => document.querySelectorAll('#gallery .stage[data-loaded=true]').length === 4",
                            timeout=60_000)
        page.check_clean()
        p.click("#skip-round")
        p.wait_for_function("() => document.getElementById('picks-note').textContent.startsWith('sent')")
    finally:
        page.close()
    served.thread.join(120)
    assert served.error is None
    assert [e["favourites"] for e in rounds_of(served.out)][1:] == [[], []]
