"""The explorer in a real browser: ``dubins-defense explore --no-browser`` on a free port,
driven by headless Chromium (the system package, through Playwright's Python API).

The oracles are independent of the page: r_D* from :func:`reach.game.engagement_radius`
called here, the error line from the CLI run as a subprocess on the same invalid value, and
the pixels of the screenshot. Skipped, saying why, only where no browser executable exists.
"""

from __future__ import annotations

import io
import os
import shutil
import socket
import subprocess
import sys
import urllib.request
from pathlib import Path

import numpy as np
import pytest
from PIL import Image
from testkit.waiting import wait_until

from reach.dubins import path_to_point
from reach.game import engagement_radius, simulate
from reach.game.readings import PAPER_READINGS
from reach.params import GameParams

pytest.importorskip("panel", reason="the explore extra (panel) is not installed")
sync_api = pytest.importorskip("playwright.sync_api",
                               reason="playwright is not installed (the test extra has it)")

ROOT = Path(__file__).resolve().parents[2]
CHROMIUM = next((p for p in ("/usr/bin/chromium", shutil.which("chromium") or "",
                             shutil.which("chromium-browser") or "") if p and Path(p).exists()),
                None)
if CHROMIUM is None:
    pytest.skip("no browser executable: install the system package chromium "
                "(apt-get install chromium)", allow_module_level=True)

ARGS = ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
        "--disable-component-update", "--disable-sync", "--no-first-run"]
TIMEOUT_MS = 30_000


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def env() -> dict[str, str]:
    e = dict(os.environ)
    e["PYTHONPATH"] = str(ROOT) + os.pathsep + e.get("PYTHONPATH", "")
    return e


def start_explorer(*argv: str) -> tuple[subprocess.Popen, str]:
    """``dubins-defense explore --no-browser`` on a free port, once it answers a request."""
    port = free_port()
    proc = subprocess.Popen(
        [sys.executable, "-m", "experiments.cli", "explore", "--no-browser", "--port",
         str(port), *argv], cwd=ROOT, env=env(), stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT)
    url = f"http://127.0.0.1:{port}/"

    def listening() -> bool:
        try:
            with socket.create_connection(("127.0.0.1", port), timeout=1):
                return True
        except OSError:
            return False

    try:  # wait for the port (a fresh clone compiles the kernels first), then one request
        wait_until(listening, f"the explorer listening on {url}", poll=0.3,
                   while_alive=lambda: proc.poll() is None)
        with urllib.request.urlopen(url, timeout=120) as r:
            assert r.status == 200
    except BaseException:
        proc.kill()
        print(proc.stdout.read().decode(errors="replace")[-2000:])
        raise
    return proc, url


def stop(proc: subprocess.Popen) -> None:
    proc.terminate()
    try:
        proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait(timeout=10)


@pytest.fixture(scope="module")
def browser():
    with sync_api.sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        yield b
        b.close()


@pytest.fixture(scope="module")
def server():
    proc, url = start_explorer()
    yield url
    stop(proc)


@pytest.fixture(scope="module")
def page(server, browser):
    pg = browser.new_page(viewport={"width": 1300, "height": 1100})
    pg.goto(server)
    pg.wait_for_selector("td.rd", timeout=60_000)
    yield pg
    pg.close()


def rd_text(page, reading: str) -> str:
    return page.locator(f"td.rd[data-reading='{reading}']").inner_text().strip()


def wait_for_rd(page, reading: str, expected: str) -> None:
    wait_until(lambda: rd_text(page, reading) == expected,
               f"{reading} r_D* showing {expected!r}", TIMEOUT_MS / 1000, poll=0.1)


def set_param(page, name: str, value: str) -> None:
    box = page.locator(f".param-{name} input").first
    box.fill(value)
    box.press("Enter")


def expected_rd(**changes) -> dict[str, str]:
    params = GameParams.paper().replace(**changes)
    return {r: f"{engagement_radius(params, r).r_D:.4f}" for r in PAPER_READINGS}


def test_page_loads_with_the_papers_readings(page):
    for reading, text in expected_rd().items():
        wait_for_rd(page, reading, text)
    assert "redrawn in" in page.locator(".explorer-message .ok").inner_text()


def test_changing_nu_updates_r_D(page):
    before = expected_rd()
    after = expected_rd(nu=0.7)
    assert after != before  # the check below can fail
    set_param(page, "nu", "0.7")
    for reading, text in after.items():
        wait_for_rd(page, reading, text)


@pytest.mark.slow
def test_invalid_value_shows_the_cli_line_and_keeps_the_picture(page):
    set_param(page, "nu", "0.7")
    kept = expected_rd(nu=0.7)
    for reading, text in kept.items():
        wait_for_rd(page, reading, text)
    cli = subprocess.run([sys.executable, "-m", "experiments.cli", "analyze", "--nu", "1.2"],
                         cwd=ROOT, env=env(), capture_output=True, text=True, timeout=120)
    assert cli.returncode == 2
    line = cli.stderr.strip()
    assert line.startswith("dubins-defense: error: nu")
    set_param(page, "nu", "1.2")
    page.locator(".explorer-message .error").wait_for(timeout=TIMEOUT_MS)
    assert page.locator(".explorer-message .error").inner_text().strip() == line
    for reading, text in kept.items():
        assert rd_text(page, reading) == text
    assert "Traceback" not in page.content()


@pytest.mark.slow
def test_screenshot_is_not_blank(page):
    set_param(page, "nu", "0.8")
    wait_for_rd(page, "head-on", expected_rd()["head-on"])
    shot = page.locator(".bk-Figure, .bk-Canvas").first.screenshot()
    pixels = np.asarray(Image.open(io.BytesIO(shot)).convert("RGB"), dtype=float)
    assert pixels.shape[0] > 300 and pixels.shape[1] > 300
    assert pixels.std() > 20.0, "the figure is (nearly) one colour"
    colours = np.unique(pixels.reshape(-1, 3).astype(np.uint8), axis=0)
    assert len(colours) > 50


@pytest.mark.slow
def test_a_click_shows_both_agents_paths_with_the_solvers_times(page):
    set_param(page, "nu", "0.8")
    wait_for_rd(page, "head-on", expected_rd()["head-on"])
    canvas = page.locator(".bk-Canvas").first
    box = canvas.bounding_box()
    page.mouse.click(box["x"] + box["width"] * 0.7, box["y"] + box["height"] * 0.3)
    page.locator("table.paths").wait_for(timeout=TIMEOUT_MS)
    title = page.locator("text=Shortest Dubins paths to").first.inner_text()
    x, y = (float(v) for v in title.split("(")[1].split(")")[0].split(","))
    params = GameParams.paper()
    r = engagement_radius(params, "head-on").r_D
    for agent, start, radius, speed in (("defender", (r, 0.0, 0.0), params.R_D, 1.0),
                                        ("intruder", (r + params.rho_A, 0.0, np.pi),
                                         params.R_A, params.nu)):
        def cell(row: str, agent=agent) -> str:
            return page.locator(f"table.paths tr.{row} td[data-agent='{agent}']").inner_text()
        best = path_to_point(start, (x, y), radius)
        assert cell("shortest").strip() == best.word
        # the page rounds the point to 3 decimals: the time moves by at most that
        assert float(cell("time")) == pytest.approx(best.length / speed, abs=2e-3 / speed)


@pytest.mark.slow
def test_a_params_file_upload_redraws_and_a_bad_one_says_why(page, tmp_path):
    good = tmp_path / "p.toml"
    good.write_text("nu = 0.75\nomega_D = 0.45\n")
    page.locator(".upload input[type=file]").set_input_files(str(good))
    for reading, text in expected_rd(nu=0.75, omega_D=0.45).items():
        wait_for_rd(page, reading, text)
    bad = tmp_path / "bad.toml"
    bad.write_text("nu = 0.75\nspeed = 2\n")
    cli = subprocess.run([sys.executable, "-m", "experiments.cli", "analyze", "--params",
                          str(bad)], cwd=ROOT, env=env(), capture_output=True, text=True,
                         timeout=120)
    page.locator(".upload input[type=file]").set_input_files(
        {"name": "bad.toml", "mimeType": "application/toml", "buffer": bad.read_bytes()})
    page.locator(".explorer-message .error").wait_for(timeout=TIMEOUT_MS)
    shown = page.locator(".explorer-message .error").inner_text().strip()
    assert shown == cli.stderr.strip().replace(str(bad), "bad.toml")


@pytest.mark.slow
def test_the_game_replays_the_simulators_outcomes(page):
    for name, value in (("nu", "0.8"), ("omega_D", "0.5")):
        set_param(page, name, value)
    wait_for_rd(page, "head-on", expected_rd()["head-on"])
    page.get_by_text("Game", exact=True).click()
    page.get_by_role("button", name="Play").first.click()
    page.locator("table.games").wait_for(timeout=60_000)
    rows = page.locator("table.games tr").all_inner_texts()[1:]
    sim = simulate([1.1, 0.2, -2.0], GameParams.paper(), "head-on")
    assert [r.split("\t")[2].strip() for r in rows] == list(sim.outcomes)
    page.locator(".player button.pause").first.click()  # the page stays quiet for the rest
    page.get_by_text("Engagement", exact=True).click()


@pytest.mark.slow
def test_g_runs_off_the_page_and_can_be_cancelled(page):
    def status() -> str:
        return " ".join(page.locator(".on-demand-status div.status").all_inner_texts())

    def wait_status(check, what: str) -> None:
        wait_until(lambda: check(status()), f"{what} (status {status()!r})", poll=0.1)

    page.get_by_role("button", name="Compute G").click()
    wait_status(lambda s: "computing G" in s, "G to start")
    set_param(page, "nu", "0.79")  # the page answers while G runs
    wait_for_rd(page, "head-on", expected_rd(nu=0.79)["head-on"])
    wait_status(lambda s: "cancelled" in s, "the change to cancel G (it was for the old nu)")
    page.get_by_role("button", name="Compute G").click()
    wait_status(lambda s: "computing G" in s, "G to start again")
    cancel = page.get_by_role("button", name="Cancel G")
    cancel.wait_for(state="visible")
    cancel.click()
    wait_status(lambda s: s == "G cancelled.", "the cancel button")
    set_param(page, "nu", "0.8")


XSS = "<img src=x onerror=alert(1)>"


@pytest.mark.slow
@pytest.mark.parametrize("name, content", [
    ("key.toml", f'"{XSS}" = 1\n'),  # the file's key
    ("value.toml", f'nu = "{XSS}"\n'),  # a value
    (f"{XSS}.toml", "nu = \n"),  # the file's name (in the not-TOML line)
], ids=["key", "value", "name"])
def test_an_upload_cannot_script_the_page(page, tmp_path, name, content):
    """Issue 31, item 1: the upload's error text was rendered as HTML, so these three files
    ran script in the page. The line is shown literally (the CLI's line for the same file)
    and nothing runs: no dialog opens and no element is made from it."""
    dialogs = []
    page.on("dialog", lambda d: (dialogs.append(d.message), d.dismiss()))
    path = tmp_path / "f.toml"
    path.write_text(content)
    cli = subprocess.run([sys.executable, "-m", "experiments.cli", "analyze", "--params",
                          str(path)], cwd=ROOT, env=env(), capture_output=True, text=True,
                         timeout=120)
    assert cli.returncode == 2
    page.locator(".upload input[type=file]").set_input_files(
        {"name": name, "mimeType": "application/toml", "buffer": content.encode()})
    expected = cli.stderr.strip().replace(str(path), name)
    wait_until(lambda: page.locator(".explorer-message .error").count()
               and page.locator(".explorer-message .error").inner_text().strip() == expected,
               f"the line {expected!r}", TIMEOUT_MS / 1000, poll=0.1)
    assert XSS in page.locator(".explorer-message .error").inner_text()
    assert page.locator(".explorer-message img").count() == 0
    page.wait_for_timeout(500)  # an onerror handler would have fired by now
    assert dialogs == []


@pytest.mark.slow
def test_a_25_mb_upload_is_refused_in_one_line_and_the_page_lives(page, tmp_path):
    """Issue 31, item 6: an upload of 25 MB closed the page's connection with no message."""
    big = tmp_path / "big.toml"
    with open(big, "wb") as fh:
        fh.write(b"# " + b"x" * (25 * 10**6) + b"\n")
    page.locator(".upload input[type=file]").set_input_files(str(big))
    line = (f"dubins-defense: error: --params: big.toml has {big.stat().st_size} bytes, more "
            "than the 1048576 a parameters file may have")
    wait_until(lambda: page.locator(".explorer-message .error").count()
               and page.locator(".explorer-message .error").inner_text().strip() == line,
               "the size line", TIMEOUT_MS / 1000, poll=0.1)
    set_param(page, "nu", "0.78")  # the connection is alive: the page still answers
    wait_for_rd(page, "head-on", expected_rd(nu=0.78)["head-on"])
    set_param(page, "nu", "0.8")


@pytest.mark.slow
def test_the_page_says_when_its_server_is_gone(browser):
    """Issue 32: a closed websocket left a page that looked alive and ignored every input.
    The server is stopped under a loaded page; the page says so and how to get back."""
    proc, url = start_explorer()
    pg = browser.new_page(viewport={"width": 1280, "height": 720})
    try:
        pg.goto(url)
        pg.wait_for_selector("td.rd", timeout=60_000)
        assert pg.locator(".connection-lost").count() == 0  # the check below can fail
        stop(proc)
        banner = pg.locator(".connection-lost")
        banner.wait_for(timeout=TIMEOUT_MS)
        assert "Connection to the explorer server lost" in banner.inner_text()
        assert "reload" in banner.inner_text().lower()
        assert pg.get_by_role("button", name="Reload").count() == 1
    finally:
        pg.close()
        if proc.poll() is None:
            stop(proc)


def fresh(page) -> None:
    """A new session at the paper's values (the tests sharing the page leave theirs)."""
    page.goto(page.url.split("?")[0])
    page.wait_for_selector("td.rd", timeout=60_000)


def reading_button(page, name: str):
    return page.locator(".reading button", has_text=name).first


@pytest.mark.slow
def test_capture_radius_and_the_guaranteed_reading(page, tmp_path):
    """Issue 32: no capture-radius control, and the guaranteed reading (the README's
    headline) absent. eps = 0.1 moves the head-on r_D* to 8.2889, as ``analyze
    --capture-radius 0.1`` prints; the guaranteed r_D* arrives from the background and is
    the API's; the downloaded params file carries eps."""
    from reach.game import guaranteed_engagement_radius

    fresh(page)
    set_param(page, "capture_radius", "0.1")
    shown = expected_rd(capture_radius=0.1)
    assert shown["head-on"] == "8.2889" and shown != expected_rd()  # the check can fail
    for reading, value in shown.items():
        wait_for_rd(page, reading, value)
    reading_button(page, "guaranteed").click()
    params = GameParams.paper().replace(capture_radius=0.1)
    wait_for_rd(page, "guaranteed", f"{guaranteed_engagement_radius(params).r_D:.4f}")
    assert page.locator(".explorer-message .stale").count() == 0
    with page.expect_download(timeout=TIMEOUT_MS) as dl:
        page.locator(".export-toml button").click()
    path = tmp_path / "params.toml"
    dl.value.save_as(path)
    cli = subprocess.run([sys.executable, "-m", "experiments.cli", "analyze", "--params",
                          str(path), "--reading", "head-on", "--json"], cwd=ROOT, env=env(),
                         capture_output=True, text=True, timeout=300)
    assert cli.returncode == 0, cli.stderr
    assert "capture_radius = 0.1" in path.read_text()
    assert '"capture_radius": 0.1' in cli.stdout.replace(" ", "").replace(":", ": ")
    reading_button(page, "head-on").click()
    set_param(page, "capture_radius", "0")
    wait_for_rd(page, "head-on", expected_rd()["head-on"])


def slider_range(page, name: str) -> tuple[str, str]:
    handle = page.locator(f".param-{name} .noUi-handle").first
    return handle.get_attribute("aria-valuemin"), handle.get_attribute("aria-valuemax")


@pytest.mark.slow
def test_a_rejected_value_is_put_back_and_the_range_stays(page):
    """Issue 32: after r_T = -5 the slider ran -5..30 for the rest of the session and showed
    the invalid value while the picture showed the last valid one."""
    fresh(page)
    wait_for_rd(page, "head-on", expected_rd()["head-on"])
    before = slider_range(page, "r_T")
    set_param(page, "r_T", "-5")
    page.locator(".explorer-message .rejected").wait_for(timeout=TIMEOUT_MS)
    assert "r_T = -5" in page.locator(".explorer-message .rejected").inner_text()
    box = page.locator(".param-r_T input").first
    wait_until(lambda: float(box.input_value()) == 10.0, "r_T shown as drawn (10)",
               TIMEOUT_MS / 1000, poll=0.1)
    assert slider_range(page, "r_T") == before
    set_param(page, "r_T", "35")  # valid, past the slider's end: drawn, range unchanged
    wait_for_rd(page, "head-on", expected_rd(r_T=35.0)["head-on"])
    assert slider_range(page, "r_T") == before
    set_param(page, "r_T", "10")
    wait_for_rd(page, "head-on", expected_rd()["head-on"])


def download(page, fmt: str, tmp_path) -> Path:
    with page.expect_download(timeout=TIMEOUT_MS) as dl:
        page.locator(f".export-{fmt} button").click()
    path = tmp_path / f"view.{fmt}"
    dl.value.save_as(path)
    return path


@pytest.mark.slow
def test_a_shared_url_reproduces_the_view_and_its_exports(page, browser, tmp_path):
    """Issue 32: no URL state (a view could not be shared) and no export but the canvas's
    PNG. The URL of a view (parameters, reading, heatmap, clicked point) opened in another
    page shows the same numbers; that page exports SVG, PNG and a JSON of its numbers,
    which are the API's."""
    import json

    fresh(page)
    set_param(page, "nu", "0.75")
    set_param(page, "capture_radius", "0.05")
    reading_button(page, "pointwise").click()
    page.locator(".heat select").select_option("margin")
    expected = expected_rd(nu=0.75, capture_radius=0.05)
    for reading, value in expected.items():
        wait_for_rd(page, reading, value)
    box = page.locator(".bk-Canvas").first.bounding_box()
    page.mouse.click(box["x"] + box["width"] * 0.65, box["y"] + box["height"] * 0.35)
    page.locator("table.paths").wait_for(timeout=TIMEOUT_MS)
    wait_until(lambda: "px=" in page.url and "nu=0.75" in page.url, "the view in the URL",
               TIMEOUT_MS / 1000, poll=0.1)
    rows = page.locator("table.paths tr").all_inner_texts()
    other = browser.new_page(viewport={"width": 1280, "height": 720})
    try:
        other.goto(page.url)
        for reading, value in expected.items():
            wait_for_rd(other, reading, value)
        other.locator("table.paths").wait_for(timeout=TIMEOUT_MS)
        assert other.locator("table.paths tr").all_inner_texts() == rows
        assert other.locator(".heat select").input_value() == "margin"
        numbers = json.loads(download(other, "json", tmp_path).read_text())
        assert numbers["params"]["capture_radius"] == 0.05 and numbers["reading"] == "pointwise"
        for reading, value in expected.items():
            assert f"{numbers['readings'][reading]['r_D']:.4f}" == value
        assert numbers["clicked"]["point"] == [float(v) for v in rows[0].split("(")[1]
                                               .split(")")[0].split(",")] if "(" in rows[0] \
            else numbers["clicked"] is not None
        svg = download(other, "svg", tmp_path).read_text()
        assert "<svg" in svg and "pointwise r_D*" in svg
        assert download(other, "png", tmp_path).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    finally:
        other.close()
    reading_button(page, "head-on").click()
    page.locator(".heat select").select_option("none")
    set_param(page, "capture_radius", "0")
    set_param(page, "nu", "0.8")
    wait_for_rd(page, "head-on", expected_rd()["head-on"])


SHOTS = ROOT / "docs" / "images"


@pytest.mark.slow
@pytest.mark.parametrize("width, height", [(1280, 720), (390, 844)])
def test_the_main_view_fits_the_screen(server, browser, width, height):
    """Issue 32: a fixed width laid the page out 1,080 px wide on a phone, and at 1280x720
    the numbers and the breach/G buttons were below the fold. At 1280x720 the page does not
    scroll and every number of the main view is on screen; at 390x844 the blocks stack and
    every number is within the screen's width. The screenshots are the docs page's
    (docs/guide/explorer.md): look at them after a change of the layout."""
    pg = browser.new_page(viewport={"width": width, "height": height})
    try:
        pg.goto(server + "?px=12&py=6")
        for reading, value in expected_rd().items():
            wait_for_rd(pg, reading, value)
        wait_until(lambda: "computing" not in rd_text(pg, "guaranteed"),
                   "the guaranteed r_D*", 300, poll=0.2)
        pg.locator("table.paths").wait_for(timeout=TIMEOUT_MS)
        pg.wait_for_timeout(500)  # the last patch drawn
        SHOTS.mkdir(exist_ok=True)
        pg.screenshot(path=SHOTS / f"explorer-{width}x{height}.png",
                      full_page=width < 1000)
        numbers = [pg.locator(sel).first for sel in (
            "table.readings", "table.paths", ".breach-button", ".g-button")]
        boxes = [n.bounding_box() for n in numbers]
        assert all(b["x"] >= 0 and b["x"] + b["width"] <= width + 0.5 for b in boxes), boxes
        # no horizontal scrolling: of the document (a 6-word paths table once widened it
        # by 95 px at 390), nor of the inputs' own box (the fourth export button was cut)
        scroll, client = pg.evaluate("[document.documentElement.scrollWidth, "
                                     "document.documentElement.clientWidth]")
        assert scroll <= client == width, (scroll, client)
        inputs = pg.locator(".inputs").first.evaluate("e => [e.scrollWidth, e.clientWidth]")
        assert inputs[0] <= inputs[1], inputs
        if width >= 1000:
            size = pg.evaluate("[document.documentElement.scrollWidth, "
                               "document.documentElement.scrollHeight]")
            assert size == [width, height], size  # no scrolling at all
            assert all(b["y"] + b["height"] <= height for b in boxes), boxes
        else:  # stacked: the numbers below the figure, the figure below the inputs
            fig = pg.locator(".bk-Figure").first.bounding_box()
            assert boxes[0]["y"] > fig["y"] + 0.5 * fig["height"]
    finally:
        pg.close()


def live_status(page) -> tuple[str | None, str, str]:
    """(stage, parameters drawn, text) of the live G status line."""
    loc = page.locator(".on-demand-status div.live")
    if loc.count() == 0:
        return None, "", ""
    el = loc.first
    return el.get_attribute("data-stage"), el.get_attribute("data-params") or "", el.inner_text()


@pytest.mark.slow
def test_live_g_follows_a_parameter_change(server, browser):
    """Issue 32: with live G on, a change of nu redraws G and the best breach path for the
    new parameters (coarse first, then full), labelled with the resolution drawn. The
    oracle: G's area computed here by reach.game.head_on_guaranteed. No time bound: the
    wait is only long enough for a loaded machine. Its screenshot is the docs page's."""
    from explorer.live import FULL  # noqa: PLC0415  (the explorer needs panel: skipped above)
    from reach.game import head_on, head_on_guaranteed  # noqa: PLC0415

    pg = browser.new_page(viewport={"width": 1280, "height": 720})
    try:
        pg.goto(server)
        pg.wait_for_selector("td.rd", timeout=60_000)
        pg.locator(".live-toggle input").first.check()
        wait_until(lambda: live_status(pg)[0] == "full", "live G at full resolution", 600,
                   poll=0.2)
        before = live_status(pg)[2]
        set_param(pg, "nu", "0.76")
        wait_for_rd(pg, "head-on", expected_rd(nu=0.76)["head-on"])
        wait_until(lambda: live_status(pg)[0] == "full" and "'nu': 0.76," in live_status(pg)[1],
                   f"live G redrawn for nu = 0.76 (status {live_status(pg)})", 600, poll=0.2)
        after = live_status(pg)[2]
        area = float(after.split("area ")[1].split(";")[0])
        params = GameParams.paper().replace(nu=0.76)
        assert area == pytest.approx(head_on_guaranteed(head_on(params, 0.0), FULL).area,
                                     abs=6e-4)
        assert after != before and FULL.label() in after
        legend = " ".join(pg.locator(".layer-legend li").all_inner_texts())
        assert f"G: certified breach region ({FULL.label()})" in legend
        assert f"best breach path (o: its entry) (with G's lattice, {FULL.label()})" in legend
        assert "certified at the resolution drawn" in pg.locator(
            ".layer-legend li[title]").first.get_attribute("title")
        pg.wait_for_timeout(500)  # the last patch drawn
        pg.screenshot(path=SHOTS / "explorer-live-G.png")  # the docs page's
        pg.locator(".live-toggle input").first.uncheck()
        wait_until(lambda: "G: certified" not in " ".join(
            pg.locator(".layer-legend li").all_inner_texts()), "G removed", 60, poll=0.2)
    finally:
        pg.close()
