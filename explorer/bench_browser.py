"""Input to redraw as the user sees it: ``python -m explorer.bench_browser [--changes N]
[--live]``.

Serves the explorer (``dubins-defense explore --no-browser`` on a free port), opens it in
headless Chromium (the system's, through Playwright) and types N values of nu (each new, so
that nothing is remembered from before), timing from the key press to what the page shows:

- ``r_D*``: the head-on r_D* cell shows a new number (C, the circles and the agents are in
  the same message from the server, so the figure is redrawn with it);
- ``details``: the capture point, p1*, p2* and the chain of both paper readings shown;
- ``guaranteed``: the guaranteed reading's r_D* shown (computed in the background);
- with ``--live`` (live G turned on first): ``live G coarse`` and ``live G full``, G and the
  best breach path drawn for the new parameters at :data:`explorer.live.COARSE` and
  :data:`explorer.live.FULL` (the coarse figure is the full one's where the coarse stage
  was overtaken).

Each figure is wall-clock time in the browser's process as Playwright observes it (every
stage polled together, every few ms), after one untimed warm-up change; the machine's load
is printed beside them. Not a test: nothing is compared with a bound.
"""

from __future__ import annotations

import argparse
import os
import shutil
import socket
import statistics
import subprocess
import sys
import threading
import time
from pathlib import Path

from reach.game.readings import GUARANTEED, HEAD_ON

__all__ = ["main", "measure"]

ROOT = Path(__file__).resolve().parents[1]
CHROMIUM = "/usr/bin/chromium"

def _text(page, reading: str) -> str:
    return page.locator(f"td.rd[data-reading='{reading}']").inner_text().strip()


def _details_shown(page) -> bool:
    rows = page.locator("table.readings tr").all_inner_texts()[1:]
    return bool(rows) and all("\u2026" not in r for r in rows[:2])


def _live(page) -> tuple[str | None, str]:
    """(stage, parameters) of the live G status line."""
    loc = page.locator(".on-demand-status div.live")
    if loc.count() == 0:
        return None, ""
    return loc.first.get_attribute("data-stage"), loc.first.get_attribute("data-params") or ""


def _stages(page, before: str, nu: str, live: bool) -> dict:
    """Checks of each stage for the change to ``nu`` (``before``: the head-on r_D* shown)."""
    checks = {"r_D*": lambda: _text(page, HEAD_ON) not in (before, ""),
              "details": lambda: _details_shown(page),
              GUARANTEED: lambda: "computing" not in _text(page, GUARANTEED)}
    if live:
        def stage_in(*names):
            def check() -> bool:
                stage, params = _live(page)
                return stage in names and f"'nu': {nu}," in params
            return check
        checks["live G coarse"] = stage_in("coarse", "full")  # full: coarse was overtaken
        checks["live G full"] = stage_in("full")
    return checks


def _wait_all(checks: dict, timeout: float = 600.0, poll: float = 0.005) -> dict[str, float]:
    """The time (perf_counter) each check first held, polling them all together; the first
    check (the new r_D*) gates the others that read the old rows (``details``,
    ``guaranteed``: they hold before the page has taken the change)."""
    seen: dict[str, float] = {}
    first = next(iter(checks))
    end = time.monotonic() + timeout
    while len(seen) < len(checks):
        if time.monotonic() > end:
            raise TimeoutError(f"the page did not update: {sorted(set(checks) - set(seen))}")
        for name, check in checks.items():
            gated = name in ("details", GUARANTEED) and first not in seen
            if name not in seen and not gated and check():
                seen[name] = time.perf_counter()
        time.sleep(poll)
    return seen


def measure(url: str, changes: int = 10, live: bool = False) -> dict[str, list[float]]:
    """Seconds from the key press to each stage, over ``changes`` new values of nu.

    Parameters
    ----------
    url : str
        The explorer's page.
    changes : int
        Values of nu typed (0.70, 0.703, ...; each new).
    live : bool
        Turn live G on first, and time G and the best breach path drawn for the new
        parameters, at the coarse and at the full resolution.

    Returns
    -------
    dict of str to list of float
        ``r_D*``, ``details``, ``guaranteed`` (and ``live G coarse``, ``live G full``): one
        figure per change (s).
    """
    # lazy: playwright is the test extra's; importing this module must not need it
    from playwright.sync_api import sync_playwright

    out: dict[str, list[float]] = {}
    exe = CHROMIUM if Path(CHROMIUM).exists() else shutil.which("chromium")
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=exe, args=["--headless=new",
                                                                "--no-sandbox"])
        page = browser.new_page(viewport={"width": 1280, "height": 720})
        page.goto(url)
        page.wait_for_selector("td.rd", timeout=120_000)
        if live:
            page.locator(".live-toggle input").first.check()
        box = page.locator(".param-nu input").first
        for i in range(changes + 1):  # the first: an untimed warm-up
            before = _text(page, HEAD_ON)
            nu = f"{0.70 + 0.003 * i:.3f}"
            box.fill(nu)
            checks = _stages(page, before, repr(float(nu)), live)
            t0 = time.perf_counter()
            box.press("Enter")
            seen = _wait_all(checks)
            if i:
                for name, t in seen.items():
                    out.setdefault(name, []).append(t - t0)
        browser.close()
    return out


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def main(argv=None) -> int:
    """Serve, measure, print the median and max of each stage (ms) and the load.

    Parameters
    ----------
    argv : list of str, optional
        The command line (default: ``sys.argv[1:]``): ``--changes N``, values typed;
        ``--live``, live G on.

    Returns
    -------
    int
        Exit status: 0, or 2 for a bad ``--changes``.
    """
    ap = argparse.ArgumentParser(prog="python -m explorer.bench_browser",
                                 description=__doc__.split("\n\n")[0])
    ap.add_argument("--changes", type=int, default=10, help="values typed (default 10)")
    ap.add_argument("--live", action="store_true",
                    help="live G on: also time G and the best breach path (coarse, full)")
    args = ap.parse_args(argv)
    if args.changes < 1:
        print("--changes must be >= 1", file=sys.stderr)
        return 2
    port = _free_port()
    env = {**os.environ, "PYTHONPATH": str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH",
                                                                                "")}
    server = subprocess.Popen([sys.executable, "-m", "experiments.cli", "explore",
                               "--no-browser", "--port", str(port)], cwd=ROOT, env=env,
                              stderr=subprocess.PIPE, text=True)
    try:
        for line in server.stderr:
            if "serving http" in line:
                break
        # keep reading the server's log: a full pipe would stall it
        threading.Thread(target=server.stderr.read, daemon=True).start()
        times = measure(f"http://127.0.0.1:{port}/", args.changes, args.live)
    finally:
        server.terminate()
        server.wait(timeout=30)
    print(f"input to redraw in headless Chromium, {args.changes} changes of nu (ms)"
          + (", live G on" if args.live else ""))
    print(f"{'stage':<16}{'median':>10}{'max':>10}")
    order = ["r_D*", "details", GUARANTEED, "live G coarse", "live G full"]
    for stage, values in sorted(times.items(), key=lambda kv: order.index(kv[0])):
        print(f"{stage:<16}{1000 * statistics.median(values):>10.0f}"
              f"{1000 * max(values):>10.0f}")
    load = os.getloadavg()
    print(f"load average (1, 5, 15 min): {load[0]:.2f}, {load[1]:.2f}, {load[2]:.2f} on "
          f"{os.cpu_count()} cores")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
