"""The explorer's redraw, timed: ``python -m explorer.timing [--repeat N]`` prints the server
time of each step at the paper's parameters (median and max over N changes of nu between 0.8
and 0.79, so that nothing is reused between two redraws).

- C and the readings: :func:`explorer.scene.quick_scene` and the figure's columns
  (:func:`explorer.figures.engagement_columns`), the whole of a redraw's interaction path
  (budget 300 ms);
- the time-field heatmap: :func:`explorer.scene.time_field_grid` on 500 x 500 points, for
  each agent and the margin (budget 100 ms);
- for information, the details off the interaction path
  (:func:`explorer.scene.reading_details` per reading) and a click's paths.

Wall-clock seconds on this machine, one process, nothing else of the explorer running; the
kernels are loaded (or compiled) by one untimed redraw first.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

from explorer.figures import engagement_columns
from explorer.scene import agent_paths, engagement_r, quick_scene, reading_details, time_field_grid
from reach.game.readings import HEAD_ON, PAPER_READINGS
from reach.params import GameParams

__all__ = ["BUDGETS", "main", "measure"]

BUDGETS = {"C and readings": 0.300, "heatmap 500x500": 0.100}
"""The issue's budgets (seconds of server time)."""


def measure(repeat: int = 10) -> dict[str, list[float]]:
    """Seconds of each step over ``repeat`` redraws (see the module docstring).

    Parameters
    ----------
    repeat : int
        Redraws timed, alternating nu between 0.8 and 0.79.

    Returns
    -------
    dict of str to list of float
        Wall-clock seconds per step and redraw, and under ``"<step> [cpu]"`` the process's
        CPU seconds (all its threads: above the wall time where kernels run in parallel).
    """
    paper = GameParams.paper()
    warm = quick_scene(paper)
    for name in PAPER_READINGS:
        reading_details(warm, name)
    agent_paths(paper, engagement_r(warm, HEAD_ON), (5.0, 5.0))
    out: dict[str, list[float]] = {}

    def timed(key, fn, *args):
        t0, c0 = time.perf_counter(), time.process_time()
        value = fn(*args)
        out.setdefault(key, []).append(time.perf_counter() - t0)
        out.setdefault(f"{key} [cpu]", []).append(time.process_time() - c0)
        return value

    def redraw(params):
        scene = quick_scene(params)
        engagement_columns(scene, scene.radii, engagement_r(scene, HEAD_ON))
        return scene

    for k in range(repeat):
        params = paper.replace(nu=0.8 if k % 2 else 0.79)
        scene = timed("C and readings", redraw, params)
        r = engagement_r(scene, HEAD_ON)
        ext = params.r_T + params.rho_T + 4.0
        for agent in ("defender", "intruder", "margin"):
            timed("heatmap 500x500" if agent == "defender" else f"heatmap 500x500 ({agent})",
                  time_field_grid, params, r, agent, ext, 500)
        for name in PAPER_READINGS:
            timed(f"details, {name} (off the path)", reading_details, scene, name)
        timed("paths to a clicked point", agent_paths, params, r, (5.0, 5.0))
    return out


def main(argv=None) -> int:
    """Print the table of :func:`measure`.

    Parameters
    ----------
    argv : list of str, optional
        The arguments (default ``sys.argv[1:]``).

    Returns
    -------
    int
        Exit status 0.
    """
    ap = argparse.ArgumentParser(prog="python -m explorer.timing", description=__doc__.split(
        "\n")[0])
    ap.add_argument("--repeat", type=int, default=10, help="redraws timed (default 10)")
    args = ap.parse_args(argv)
    results = measure(max(1, args.repeat))
    print(f"explorer redraw, server time at the paper's parameters ({args.repeat} redraws)")
    print(f"{'step':<36} {'median ms':>10} {'max ms':>8} {'cpu ms':>8} {'budget ms':>10}")
    for key, secs in results.items():
        if key.endswith("[cpu]"):
            continue
        budget = BUDGETS.get(key)
        cpu = statistics.median(results[f"{key} [cpu]"])
        print(f"{key:<36} {1000 * statistics.median(secs):>10.1f} {1000 * max(secs):>8.1f} "
              f"{1000 * cpu:>8.1f} {'' if budget is None else f'{1000 * budget:.0f}':>10}")
    print(f"load average (1, 5, 15 min): {', '.join(f'{v:.2f}' for v in os.getloadavg())} "
          f"on {os.cpu_count()} cores")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
