"""The ``dubins-defense`` command line: the only place that parses arguments.

Each subcommand has an ``_add_<name>(sub)`` that declares its arguments and a
``_run_<name>(args) -> int`` that calls the toolkit and prints. Invalid input raises
:class:`UsageError` or ``ValueError``; :func:`main` turns either into one line on stderr and
exit status 2, before any output file is written.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

__all__ = ["UsageError", "main"]


class UsageError(ValueError):
    """Invalid command-line input (reported on one line, exit status 2)."""


class _Parser(argparse.ArgumentParser):
    # argparse takes "-1e3" and "-inf" for options (its negative-number pattern has no
    # exponent); no flag here looks like a number, so read them as values
    _NEGATIVE = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$|^-(inf|infinity|nan)$", re.I)

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = self._NEGATIVE

    def error(self, message: str) -> None:  # one line, exit 2, no usage dump
        raise UsageError(message)


def finite_float(name: str) -> Callable[[str], float]:
    """An argparse type: a finite real number, the error naming ``name``."""

    def parse(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be a number, got {text!r}") from None
        if not math.isfinite(v):
            raise argparse.ArgumentTypeError(f"{name} must be finite, got {text!r}")
        return v

    return parse


def positive_int(name: str) -> Callable[[str], int]:
    """An argparse type: an integer >= 1, the error naming ``name``."""

    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be an integer, got {text!r}") from None
        if v < 1:
            raise argparse.ArgumentTypeError(f"{name} must be >= 1, got {v}")
        return v

    return parse


def print_json(obj: object) -> None:
    json.dump(obj, sys.stdout, indent=2, allow_nan=False)
    sys.stdout.write("\n")


# ------------------------------------------------------------------------------ path


def _add_path(sub) -> None:
    p = sub.add_parser(
        "path",
        help="shortest Dubins path to a point (5 numbers) or a pose (6 numbers)",
        description="Shortest Dubins path from (X0, Y0, PSI0) to (X1, Y1) with free final "
        "heading, or to the pose (X1, Y1, PSI1). Angles in radians, global frame.",
    )
    p.add_argument("coords", nargs="+", type=finite_float("coordinate"),
                   metavar="X0 Y0 PSI0 X1 Y1 [PSI1]")
    p.add_argument("--radius", type=finite_float("--radius"), required=True,
                   help="minimum turning radius (> 0)")
    p.add_argument("--json", action="store_true", help="print JSON")


def _run_path(args) -> int:
    from reach.dubins import path_to_point, path_to_pose

    if len(args.coords) not in (5, 6):
        raise UsageError(
            f"path takes 5 (point) or 6 (pose) numbers, got {len(args.coords)}"
        )
    if not args.radius > 0:
        raise UsageError(f"--radius must be > 0, got {args.radius}")
    start = args.coords[:3]
    target = args.coords[3:]
    path = (path_to_pose if len(target) == 3 else path_to_point)(start, target, args.radius)
    out = {
        "word": path.word,
        "segments": list(path.segments),
        "length": path.length,
        "final_heading": path.end[2],
    }
    if args.json:
        print_json(out)
    else:
        segs = ", ".join(f"{c}={s:.6g}" for c, s in zip(path.word, path.segments, strict=True))
        print(f"word           {path.word}")
        print(f"segments       {segs}")
        print(f"length         {path.length:.10g}")
        print(f"final heading  {path.end[2]:.10g} rad")
    return 0


# ------------------------------------------------------------------------------ params

_PARAM_FLAGS = {
    "r_T": "target radius",
    "rho_T": "width of the target sensing region",
    "rho_A": "intruder sensing radius",
    "nu": "intruder speed (defender speed is 1)",
    "omega_A": "intruder turn-rate bound",
    "omega_D": "defender turn-rate bound",
}


def add_param_args(p) -> None:
    """--r-T ... --omega-D and --params FILE.toml (defaults: the paper's values)."""
    g = p.add_argument_group("game parameters (default: the paper's simulation values)")
    for name, text in _PARAM_FLAGS.items():
        flag = "--" + name.replace("_", "-")
        g.add_argument(flag, dest=name, type=finite_float(flag), default=None, help=text)
    g.add_argument("--params", metavar="FILE.toml", default=None,
                   help="TOML file with any of: " + ", ".join(_PARAM_FLAGS))


def params_from_args(args):
    """GameParams from --params FILE then the flags (flags win); ValueError names the fault."""
    from reach.params import GameParams

    values: dict = {}
    if args.params is not None:
        import tomllib

        try:
            with open(args.params, "rb") as fh:
                data = tomllib.load(fh)
        except OSError as exc:
            raise UsageError(f"--params: cannot read {args.params}: {exc.strerror}") from None
        except tomllib.TOMLDecodeError as exc:
            raise UsageError(f"--params: {args.params} is not valid TOML: {exc}") from None
        except UnicodeDecodeError as exc:
            raise UsageError(f"--params: {args.params} is not UTF-8 text (TOML): {exc}") from None
        for k, v in data.items():
            if isinstance(v, bool) or not isinstance(v, int | float):
                raise UsageError(f"--params: {k} must be a number, got {v!r}")
        unknown = sorted(set(data) - set(_PARAM_FLAGS))
        if unknown:
            raise UsageError(
                f"--params: unknown key(s) {', '.join(unknown)}; allowed: {', '.join(_PARAM_FLAGS)}"
            )
        values.update(data)
    for name in _PARAM_FLAGS:
        v = getattr(args, name, None)
        if v is not None:
            values[name] = v
    return GameParams.from_mapping(values)


def none_or(x, f=float):
    return None if x is None else f(x)


# ------------------------------------------------------------------------------ analyze


def _add_analyze(sub) -> None:
    p = sub.add_parser(
        "analyze",
        help="the whole game analysis (r_D*, capture point, p1*, p2*, percentages)",
        description="Run the analysis under each reading of r_D*: 'pointwise' (as the paper "
        "defines it, over all of C) and 'head-on' (only the straight meeting point kept out "
        "of the target, which the paper's printed numbers follow).",
    )
    add_param_args(p)
    p.add_argument("--reading", choices=("pointwise", "head-on", "guaranteed", "both", "all"),
                   default="both",
                   help="both = pointwise and head-on (default); all adds 'guaranteed' "
                   "(certified breaches only; lattice searches, tens of seconds)")
    p.add_argument("--json", action="store_true", help="print JSON")


def _run_analyze(args) -> int:
    from experiments.report import analysis_to_json, format_analysis
    from reach.game.analysis import analyze

    params = params_from_args(args)
    result = analyze(params, args.reading)
    if args.json:
        print_json(analysis_to_json(result))
    else:
        print(format_analysis(result))
    return 0


# ------------------------------------------------------------------------------ check


def _add_check(sub) -> None:
    p = sub.add_parser(
        "check",
        help="the paper's parametric assumptions and the conditions behind them",
        description="Check Assumption 1 (at the head-on engagement of each reading of r_D*, "
        "and as worded, by a seeded search), Assumption 2 as printed, and the exact "
        "conditions behind them: the reset, the capture inside the TSR, no deadlock. "
        "Exit status 0 when every check holds, 1 when one does not (the report says "
        "which), 2 on invalid input.",
    )
    add_param_args(p)
    p.add_argument("--json", action="store_true", help="print JSON")


def _run_check(args) -> int:
    from experiments.check import check_to_json, format_check
    from reach.game.assumptions import check_assumptions

    params = params_from_args(args)
    report = check_assumptions(params)
    if args.json:
        print_json(check_to_json(report))
    else:
        print(format_check(report))
    return 0 if report.holds else 1


# ------------------------------------------------------------------------------ simulate


def _angle_list(text: str) -> float:
    return finite_float("--arrivals")(text)


def _add_simulate(sub) -> None:
    p = sub.add_parser(
        "simulate",
        help="play a sequence of games with exact trajectories (paper's Algorithm 1)",
        description="Play the sequential game with exact Dubins trajectories. Give the "
        "arrival angles (rad) with --arrivals, or draw --n of them from --seed.",
    )
    add_param_args(p)
    g = p.add_mutually_exclusive_group()
    g.add_argument("--arrivals", nargs="+", type=_angle_list, metavar="PHI",
                   help="arrival angles in radians (default: the paper's 1.1 0.2 -2)")
    g.add_argument("--n", type=positive_int("--n"), help="number of random arrivals")
    p.add_argument("--seed", type=int, default=0, help="seed for --n and random sides")
    p.add_argument("--reading", choices=("pointwise", "head-on"), default="head-on")
    p.add_argument("--side", choices=("ccw", "cw", "random"), default="ccw",
                   help="which mirror capture point the intruder takes (paper: ccw)")
    p.add_argument("--plot", metavar="FILE", help="draw the trajectories to FILE (.png/.pdf)")
    p.add_argument("--json", action="store_true", help="print JSON")


def _run_simulate(args) -> int:
    import numpy as np

    from experiments.simulation.simulate import simulate

    params = params_from_args(args)
    if args.n is not None:
        arrivals = np.random.default_rng(args.seed).uniform(-np.pi, np.pi, args.n)
    else:
        arrivals = args.arrivals if args.arrivals is not None else [1.1, 0.2, -2.0]
    sim = simulate(arrivals, params, args.reading, capture_side=args.side, seed=args.seed)
    if args.plot:
        from experiments.io import atomic_write
        from paper_figures.plots import plot_simulation

        atomic_write(args.plot, lambda tmp: plot_simulation(sim, tmp))
    if args.json:
        print_json(sim.to_json())
        return 0
    print(f"reading {sim.reading}: r_D* = {sim.analysis.r_D}, t_A* = {sim.analysis.t_A}")
    print(f"{'#':>3} {'phi':>8} {'outcome':8} {'appear':>10} {'engage':>10} {'end':>10} "
          f"{'end point':>22} {'heading':>8}  violations")
    for g in sim.games:
        eng = "-" if g.t_engage is None else f"{g.t_engage:10.4f}"
        pt = f"({g.x_end[0]:.4f}, {g.x_end[1]:.4f})"
        print(f"{g.index + 1:>3} {g.phi:8.4f} {g.outcome:8} {g.t_appear:10.4f} {eng:>10} "
              f"{g.t_end:10.4f} {pt:>22} {g.defender_heading_end:8.4f}  "
              f"{'; '.join(g.violations) or 'none'}")
    return 0


# ------------------------------------------------------------------------------ montecarlo


def _add_montecarlo(sub) -> None:
    p = sub.add_parser(
        "montecarlo",
        help="the paper's Monte Carlo: capture percentage vs arrivals, against theory",
    )
    add_param_args(p)
    p.add_argument("--trials", type=positive_int("--trials"), default=100)
    p.add_argument("--arrivals", type=positive_int("--arrivals"), default=200)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--mode", choices=("trajectory", "chain"), default="trajectory")
    p.add_argument("--reading", choices=("pointwise", "head-on"), default="head-on")
    p.add_argument("--workers", type=positive_int("--workers"), default=None,
                   help="processes (default: all cores)")
    p.add_argument("--plot", metavar="FILE", help="draw the curves to FILE (.png/.pdf)")
    p.add_argument("--json", action="store_true", help="print JSON")


def _run_montecarlo(args) -> int:
    import numpy as np

    from experiments.simulation.montecarlo import run_montecarlo

    params = params_from_args(args)
    mc = run_montecarlo(params, args.reading, args.trials, args.arrivals, args.seed,
                        args.mode, args.workers, progress=sys.stderr.isatty())
    if args.plot:
        from experiments.io import atomic_write
        from paper_figures.plots import plot_montecarlo

        atomic_write(args.plot, lambda tmp: plot_montecarlo(mc, tmp))
    if args.json:
        print_json(mc.to_json())
        return 0
    z = mc.z_scores()
    print(f"{args.mode} mode, reading {args.reading}: {args.trials} trials x "
          f"{args.arrivals} arrivals, seed {args.seed}; p1* = {mc.p1:.6f}, p2* = {mc.p2:.6f}")
    print(f"{'n':>5} {'mean %':>9} {'stderr':>8} {'theory %':>9} {'z':>6}")
    for n in sorted({1, 2, 3, 5, 10, 50, 100, args.arrivals} & set(range(1, args.arrivals + 1))):
        print(f"{n:>5} {mc.empirical_mean[n - 1]:9.3f} {mc.stderr[n - 1]:8.3f} "
              f"{mc.theory[n - 1]:9.3f} {z[n - 1]:6.2f}")
    print(f"percentage(inf) = {mc.percentage_inf:.4f} %; max |z| over n: "
          f"{np.nanmax(np.abs(z)) if np.isfinite(z).any() else float('nan'):.2f}; "
          f"games with violations: {mc.violations}")
    return 0


# ------------------------------------------------------------------------------ validate


def _add_validate(sub) -> None:
    p = sub.add_parser(
        "validate",
        help="closed forms against CasADi minimum-time problems on random cases",
    )
    p.add_argument("--n", type=positive_int("--n"), default=1000, help="number of cases")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", metavar="DIR", default=None,
                   help="write validation_cases.csv and validation.png here")
    p.add_argument("--json", action="store_true", help="print JSON")


def _run_validate(args) -> int:
    from experiments.io import atomic_write
    from experiments.studies.validate import (
        format_report,
        report_to_json,
        run_validation,
        write_csv,
        write_figure,
    )

    report = run_validation(args.n, args.seed, progress=True)
    if args.out:
        from pathlib import Path

        out = Path(args.out)
        atomic_write(out / "validation_cases.csv", lambda tmp: write_csv(report, tmp))
        atomic_write(out / "validation.png", lambda tmp: write_figure(report, tmp))
    if args.json:
        print_json(report_to_json(report))
    else:
        print(format_report(report))
    bad = report.closed_form_beaten or report.ocp_failures
    return 1 if bad else 0


# ------------------------------------------------------------------------------ bench


def _add_bench(sub) -> None:
    p = sub.add_parser("bench", help="throughput of the closed forms against OMPL")
    p.add_argument("--quick", action="store_true", help="10^5 sizes instead of 10^6")


def _run_bench(args) -> int:
    from experiments.studies.bench import main as bench_main

    return bench_main(["--quick"] if args.quick else [])


# ------------------------------------------------------------------------------ sweep


def _axis(text: str) -> tuple[str, tuple[float, ...]]:
    """NAME=START:STOP:COUNT, NAME=V1,V2,... or NAME=V."""
    name, sep, spec = text.partition("=")
    if not sep or not name:
        raise UsageError(f"sweep axis {text!r}: expected NAME=START:STOP:COUNT or NAME=V1,V2")
    label = f"sweep axis {name}"
    try:
        if ":" in spec:
            parts = spec.split(":")
            if len(parts) != 3:
                raise UsageError(f"{label}: expected START:STOP:COUNT, got {spec!r}")
            a, b = finite_float(label)(parts[0]), finite_float(label)(parts[1])
            n = positive_int(f"{label} COUNT")(parts[2])
            vals = (a,) if n == 1 else tuple(a + (b - a) * k / (n - 1) for k in range(n))
        else:
            vals = tuple(finite_float(label)(v) for v in spec.split(","))
    except argparse.ArgumentTypeError as exc:
        raise UsageError(str(exc)) from None
    return name, vals


def _add_sweep(sub) -> None:
    p = sub.add_parser(
        "sweep",
        help="the analysis and the checks over a parameter grid (local processes or Dask)",
        description="Sweep any subset of r_T rho_T rho_A nu omega_A omega_D: "
        "NAME=START:STOP:COUNT or NAME=V1,V2,... (one value: fixed). The rest: flags or the "
        "paper's values. Re-running with the same inputs reuses finished points.",
    )
    p.add_argument("axes", nargs="+", metavar="NAME=SPEC")
    add_param_args(p)
    p.add_argument("--reading", choices=("pointwise", "head-on", "both"), default="both")
    p.add_argument("--out", metavar="DIR", default="out/sweep")
    p.add_argument("--scheduler", metavar="ADDRESS", default=None,
                   help="Dask distributed scheduler address (default: local processes)")
    p.add_argument("--workers", type=positive_int("--workers"), default=None)
    p.add_argument("--no-checks", action="store_true",
                   help="skip the assumption checks per point (they cost most of a point)")
    p.add_argument("--json", action="store_true", help="print a JSON summary")


def _run_sweep(args) -> int:
    from experiments.studies.sweep import SweepSpec, run_sweep

    axes = [_axis(a) for a in args.axes]
    names = [n for n, _ in axes]
    if len(set(names)) != len(names):
        raise UsageError("sweep: an axis is given twice")
    base = params_from_args(args).as_dict()  # flags / file, validated; paper values else
    swept = tuple((n, v) for n, v in axes if len(v) > 1)
    base.update({n: v[0] for n, v in axes if len(v) == 1})
    if not swept:  # only single values: a one-point sweep
        swept = tuple((n, v) for n, v in axes)
    fixed = tuple((k, base[k]) for k in _PARAM_FLAGS if k not in dict(swept))
    readings = ("pointwise", "head-on") if args.reading == "both" else (args.reading,)
    spec = SweepSpec(swept, fixed, readings, checks=not args.no_checks)
    res = run_sweep(spec, args.out, workers=args.workers, scheduler=args.scheduler,
                    progress=True)
    if len(spec.axes) == 2:
        from paper_figures.sweep_plot import plot_heatmaps

        plot_heatmaps(res, Path(args.out) / "heatmaps")
    summary = {
        "table": str(res.table), "manifest": str(res.manifest), "n_points": res.n_points,
        "computed": res.n_computed, "reused": res.n_reused,
        "invalid": sum(r["status"] == "invalid" for r in res.rows),
        "errors": sum(r["status"] == "error" for r in res.rows),
    }
    if args.json:
        print_json(summary)
    else:
        for k, v in summary.items():
            print(f"{k:10} {v}")
    return 0


# ------------------------------------------------------------------------------ guaranteed


def _add_guaranteed(sub) -> None:
    p = sub.add_parser(
        "guaranteed",
        help="the intruder's guaranteed region G and a breach-certificate search",
        description="G: points the intruder reaches on a trajectory the defender provably "
        "cannot meet (positive margin t_D(x_A(s)) - s all the way), at the head-on "
        "engagement with radius --r (default: the head-on r_D*, the paper's engagement).",
    )
    add_param_args(p)
    p.add_argument("--r", type=finite_float("--r"), default=None,
                   help="engagement radius (default: the head-on r_D*)")
    p.add_argument("--no-radius", action="store_true",
                   help="skip the guaranteed reading of r_D* (one more lattice)")
    p.add_argument("--plot", metavar="FILE", help="draw G, C and the best breach path")
    p.add_argument("--json", action="store_true", help="print JSON")


def _run_guaranteed(args) -> int:
    from experiments.studies.guaranteed import format_report, report_to_json, run_guaranteed

    params = params_from_args(args)
    if args.r is not None and args.r < 0:
        raise UsageError(f"--r must be >= 0, got {args.r}")
    rep = run_guaranteed(params, args.r, with_radius=not args.no_radius)
    if args.plot:
        from experiments.io import atomic_write
        from paper_figures.guaranteed_plot import plot_guaranteed

        atomic_write(args.plot, lambda tmp: plot_guaranteed(rep, tmp))
    if args.json:
        print_json(report_to_json(rep))
    else:
        print(format_report(rep))
    return 0


# ------------------------------------------------------------------------------ figures


def _figure_list(text: str) -> list[int]:
    try:
        nums = [int(t) for t in text.split(",") if t.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"--only must be comma-separated figure numbers, got {text!r}") from None
    if not nums or any(n < 1 or n > 9 for n in nums):
        raise argparse.ArgumentTypeError(f"--only: figure numbers are 1..9, got {text!r}")
    return nums


def _add_figures(sub) -> None:
    p = sub.add_parser("figures", help="regenerate the paper's figures (PDF and PNG)")
    p.add_argument("--out", metavar="DIR", default="paper_figures/out")
    p.add_argument("--only", type=_figure_list, default=None, metavar="3,5")
    p.add_argument("--quick", action="store_true", help="reduced Monte Carlo and OCP sizes")


def _run_figures(args) -> int:
    from paper_figures.make_all import make_all

    for path in make_all(args.out, only=args.only, quick=args.quick):
        print(path)
    return 0


# ------------------------------------------------------------------------------ main

_SUBCOMMANDS: dict[str, tuple[Callable, Callable]] = {
    "analyze": (_add_analyze, _run_analyze),
    "check": (_add_check, _run_check),
    "simulate": (_add_simulate, _run_simulate),
    "montecarlo": (_add_montecarlo, _run_montecarlo),
    "validate": (_add_validate, _run_validate),
    "bench": (_add_bench, _run_bench),
    "sweep": (_add_sweep, _run_sweep),
    "figures": (_add_figures, _run_figures),
    "guaranteed": (_add_guaranteed, _run_guaranteed),
    "path": (_add_path, _run_path),
}


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="dubins-defense",
        description="Target defense against sequentially arriving Dubins intruders.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    for add, _ in _SUBCOMMANDS.values():
        add(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point; returns the exit status (0 ok, 1 a check failed, 2 invalid input,
    3 valid input the grid method cannot resolve)."""
    try:
        args = build_parser().parse_args(argv)
        return _SUBCOMMANDS[args.command][1](args)
    except RuntimeError as exc:  # valid parameters, out of the method's reach
        dom = sys.modules.get("reach.sets.dominance")  # imported lazily by the subcommands
        if dom is None or not isinstance(exc, dom.ResolutionError):
            raise
        msg = " ".join(str(exc).split())
        print(f"dubins-defense: cannot compute: {msg}", file=sys.stderr)
        return 3
    except (UsageError, ValueError, argparse.ArgumentTypeError) as exc:
        msg = " ".join(str(exc).split())
        print(f"dubins-defense: error: {msg}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # output piped into e.g. head
        sys.stderr.close()
        return 0


if __name__ == "__main__":
    sys.exit(main())
