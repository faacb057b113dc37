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
import time
import urllib.request
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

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


@pytest.fixture(scope="module")
def server():
    port = free_port()
    proc = subprocess.Popen(
        [sys.executable, "-m", "experiments.cli", "explore", "--no-browser", "--port",
         str(port)], cwd=ROOT, env=env(), stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    url = f"http://127.0.0.1:{port}/"
    deadline = time.monotonic() + 90  # a fresh clone compiles the kernels first
    while True:  # wait for the port, then one request with a long timeout
        try:
            with socket.create_connection(("127.0.0.1", port), timeout=1):
                break
        except OSError:
            pass
        if proc.poll() is not None or time.monotonic() > deadline:
            proc.kill()
            out = proc.stdout.read().decode(errors="replace")
            pytest.fail(f"the explorer did not listen on {url}: {out[-2000:]}")
        time.sleep(0.3)
    with urllib.request.urlopen(url, timeout=60) as r:
        assert r.status == 200
    yield url
    proc.terminate()
    try:
        proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        proc.kill()


@pytest.fixture(scope="module")
def page(server):
    with sync_api.sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        pg = browser.new_page(viewport={"width": 1300, "height": 1100})
        pg.goto(server)
        pg.wait_for_selector("td.rd", timeout=60_000)
        yield pg
        browser.close()


def rd_text(page, reading: str) -> str:
    return page.locator(f"td.rd[data-reading='{reading}']").inner_text().strip()


def wait_for_rd(page, reading: str, expected: str) -> None:
    deadline = time.monotonic() + TIMEOUT_MS / 1000
    while rd_text(page, reading) != expected:
        if time.monotonic() > deadline:
            pytest.fail(f"{reading} r_D* shows {rd_text(page, reading)!r}, expected {expected!r}")
        time.sleep(0.1)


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


def test_screenshot_is_not_blank(page):
    set_param(page, "nu", "0.8")
    wait_for_rd(page, "head-on", expected_rd()["head-on"])
    shot = page.locator(".bk-Figure, .bk-Canvas").first.screenshot()
    pixels = np.asarray(Image.open(io.BytesIO(shot)).convert("RGB"), dtype=float)
    assert pixels.shape[0] > 300 and pixels.shape[1] > 300
    assert pixels.std() > 20.0, "the figure is (nearly) one colour"
    colours = np.unique(pixels.reshape(-1, 3).astype(np.uint8), axis=0)
    assert len(colours) > 50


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
    rows = page.locator("table.paths tr").all_inner_texts()[1:]
    for row, start, radius, speed in ((rows[0], (r, 0.0, 0.0), params.R_D, 1.0),
                                      (rows[1], (r + params.rho_A, 0.0, np.pi), params.R_A,
                                       params.nu)):
        cells = row.split("\t")
        best = path_to_point(start, (x, y), radius)
        assert cells[-2].strip() == best.word
        # the page rounds the point to 3 decimals: the time moves by at most that
        assert float(cells[-1]) == pytest.approx(best.length / speed, abs=2e-3 / speed)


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


def test_g_runs_off_the_page_and_can_be_cancelled(page):
    def status() -> str:
        return " ".join(page.locator(".on-demand-status span").all_inner_texts())

    def wait_status(check, what: str) -> None:
        deadline = time.monotonic() + 20
        while not check(status()):
            assert time.monotonic() < deadline, f"waiting for {what}; status {status()!r}"
            time.sleep(0.1)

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
