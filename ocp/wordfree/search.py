"""The word-free multi-start: the coarse search, the refinement and the polish of one case.

Every start is solved on a coarse mesh of N_c intervals, a divisor of N near 20
(``coarse_count`` of :mod:`ocp.wordfree.starts`). There the solves are cheap and fall into the
optimal basin more often than on the fine mesh. If the best two coarse times
disagree (relative ``agree_rtol``), ``n_extra`` more random starts are run. The distinct
coarse minima within 3 % of the best (at most ``n_refine`` of them) are then refined on the
N-interval mesh. Each is upsampled exactly (every coarse interval becomes N / N_c fine ones
with the same curvature, so the path is the same), and the refinement starts from a
feasible path of the coarse time. The random starts and one of the two straight-line starts
first solve a fixed-length feasibility problem with slack (a path through the target of
twice the guess's length plus pi) and only then release L: this rescues starts that
would otherwise end "locally infeasible" on short poses (CCC with a middle arc > pi). For
a capture disk, the straight line and the two loops are also aimed at ``n_aims`` points of
its rim and every random start at a random point of it
(:mod:`~ocp.wordfree.starts` says why). Last, an isolated kink of the best path's control
is removed and the result re-solved (``polish``).

Acceptance. The returned path is the optimiser's control **replayed** in numpy, with the
controls clipped to [-1, 1] (IPOPT may relax bounds by ~1e-8). Its end must meet the target
within :data:`~ocp.wordfree.TERMINAL_TOL` turning radii, or the start counts as not
converged. When no start converges, the result has ``success`` False and ``time`` NaN,
never a plausible number.
"""

from __future__ import annotations

import math
import time as _time

import numpy as np
from numpy.typing import NDArray

from .nlp import (
    COARSE_TOL,
    FINE_TOL,
    HEADING_FORMS,
    TERMINAL_TOL,
    replay,
    terminal_miss,
    transcription,
    wrap_pi,
)
from .result import WordFreeAttempt, WordFreeResult
from .starts import (
    blend,
    coarse_count,
    guess_curve,
    guess_loop,
    guess_profile,
    guess_straight,
    length_bound,
    random_order,
    rim_aims,
    rim_point,
    upsample,
)

__all__: list[str] = []

AGREE_RTOL = 1e-3  # the best two coarse times agree within this (relative): no extra starts
_REFINE_RTOL = 0.03  # refine coarse minima within this of the best (coarse gap ~1e-2)
_SLACK_FAMILIES = frozenset({"curve", "profile"})  # random starts with a feasibility phase


class SearchCase:
    """One case in the start frame: its NLP parameters and bounds, and the IPOPT runs."""

    def __init__(self, kind, s0, g, radius, L_hi, max_iter, heading_form):
        self.kind, self.max_iter, self.heading_form = kind, max_iter, heading_form
        c, s = math.cos(s0[2]), math.sin(s0[2])
        d = (g[:2] - s0[:2]) / radius
        tgt = np.array([c * d[0] + s * d[1], -s * d[0] + c * d[1]])
        self.tgt = np.r_[tgt, g[2] - s0[2]] if kind == "pose" else tgt
        self.e = g[2] / radius if kind == "disk" else 0.0
        self.dist = max(math.hypot(tgt[0], tgt[1]) - self.e, 0.0)
        self.L_hi = length_bound(self.dist) if L_hi is None else L_hi
        self.par = np.r_[s0, g, radius]

    def slack(self, guess) -> float:
        """Length of the feasibility phase: twice the guess's, plus pi, capped by L_max."""
        return min(2.0 * guess[0] + math.pi, self.L_hi)

    def solve(self, n, guess, tol, feasibility_length=None):
        """IPOPT from ``guess`` on ``n`` intervals. With ``feasibility_length`` it first
        finds a path of that fixed length through the target, then releases the length.

        Returns (status, iterations, L, k, miss): k clipped to [-1, 1], and ``miss`` the
        terminal miss (radii) of the exact replay."""
        tr = transcription(self.kind, n, self.max_iter, self.heading_form, tol)
        lbx, ubx = tr.bounds(self.dist, self.L_hi)
        L0, k0, st0 = guess
        x0 = tr.pack(min(max(L0, self.dist), self.L_hi), k0, st0)
        iters = 0
        if feasibility_length is not None and self.dist <= feasibility_length <= self.L_hi:
            lb, ub = lbx.copy(), ubx.copy()
            lb[0] = ub[0] = feasibility_length
            try:
                out = tr.solver(x0=tr.pack(feasibility_length, k0, st0), p=self.par,
                                lbx=lb, ubx=ub, lbg=tr.lbg, ubg=tr.ubg)
                iters += int(tr.solver.stats()["iter_count"])
                if tr.solver.stats()["success"]:
                    x0 = np.asarray(out["x"]).ravel()
            except RuntimeError:  # the phase only improves the guess: keep the raw one
                pass
        try:
            out = tr.solver(x0=x0, p=self.par, lbx=lbx, ubx=ubx, lbg=tr.lbg, ubg=tr.ubg)
        except RuntimeError as exc:  # e.g. a NaN in a function evaluation
            return f"solver_error: {str(exc).splitlines()[-1]}", iters, math.nan, None, math.nan
        stats = tr.solver.stats()
        status, iters = str(stats["return_status"]), iters + int(stats["iter_count"])
        L, k = tr.unpack(out["x"])
        k = np.clip(k, -1.0, 1.0)
        miss = math.nan
        if math.isfinite(L) and L >= 0.0 and np.all(np.isfinite(k)):
            miss = terminal_miss(replay(L, k)[-1], self.tgt)
            if self.kind == "disk":
                miss = max(miss - self.e, 0.0)
        if status == "Solve_Succeeded" and not miss <= TERMINAL_TOL:
            status = "terminal_miss"
        return status, iters, L, k, miss


def multi_start(kind, start, target, radius, speed, *, n_intervals, seed, n_random, n_curves,
                n_extra, coarse_intervals, n_refine, agree_rtol, t_max, max_iter,
                heading_form="half", n_aims=0) -> WordFreeResult:
    """The search of one case (module docstring): ``kind`` "point", "pose" or "disk" (its
    target (x, y, eps)); ``n_aims`` the disk's rim points the deterministic starts also aim
    at; the other parameters as :func:`~ocp.wordfree.solve_pose_wordfree` and
    :func:`~ocp.wordfree.solve_disk_wordfree`. Global frame, the caller's units. Bad input
    raises ``ValueError`` naming it."""
    wall0 = _time.perf_counter()
    s0, g = np.asarray(start, float), np.asarray(target, float)
    width = 2 if kind == "point" else 3  # a disk's target is (x, y, eps)
    if s0.shape != (3,):
        raise ValueError(f"start must have shape (3,), got {s0.shape}")
    if g.shape != (width,):
        raise ValueError(f"target must have shape ({width},), got {g.shape}")
    if not (np.all(np.isfinite(s0)) and np.all(np.isfinite(g))):
        raise ValueError("start and target must be finite")
    radius, speed = float(radius), float(speed)
    for name, v in (("radius", radius), ("speed", speed)):
        if not (math.isfinite(v) and v > 0):
            raise ValueError(f"{name} must be > 0 and finite, got {v}")
    n = int(n_intervals)
    if n < 1 or n != n_intervals:
        raise ValueError(f"n_intervals must be an integer >= 1, got {n_intervals!r}")
    nc = coarse_count(n) if coarse_intervals is None else int(coarse_intervals)
    if not 1 <= nc <= n:
        raise ValueError(f"coarse_intervals must be in [1, n_intervals], got {nc}")
    if heading_form not in HEADING_FORMS:
        raise ValueError(f"heading_form must be one of {HEADING_FORMS}, got {heading_form!r}")
    L_hi = None if t_max is None else float(t_max) * speed / radius
    case = SearchCase(kind, s0, g, radius, L_hi, int(max_iter),
                      heading_form if kind == "pose" else "half")
    tgt = case.tgt
    rng = np.random.default_rng(seed)
    attempts: list[WordFreeAttempt] = []
    found: list[tuple[float, str, NDArray]] = []  # converged coarse (L, label, k)
    best = None  # converged fine (L, label, k, miss)

    def run(label, level, nn, guess, tol, feas=None):
        nonlocal best
        t0 = _time.perf_counter()
        status, iters, L, k, miss = case.solve(nn, guess, tol, feas)
        ok = status == "Solve_Succeeded"
        attempts.append(WordFreeAttempt(
            label=f"{level}:{label}", success=ok, status=status,
            time=L * radius / speed if ok else math.nan, iterations=iters, n_intervals=nn,
            terminal_error=miss * radius, wall_time=_time.perf_counter() - t0))
        if ok and level == "coarse":
            found.append((L, label, k))
        if ok and level == "fine" and (best is None or L < best[0]):
            best = (L, label, k, miss)

    def random_start(j, family):
        # a disk's random starts aim at a random point of its rim (starts.py)
        aim = tgt if kind != "disk" else rim_point(tgt, case.e, rng.uniform(0.0, 2.0 * math.pi))
        if family == "c":
            gs = guess_curve(nc, aim, rng)
            return f"curve_{j}", gs, case.slack(gs) if "curve" in _SLACK_FAMILIES else None
        gs = guess_profile(nc, aim, rng)
        return f"profile_{j}", gs, case.slack(gs) if "profile" in _SLACK_FAMILIES else None

    base = dict(kind=kind, start=tuple(float(v) for v in s0),
                target=tuple(float(v) for v in g), radius=radius, speed=speed, n_intervals=n)
    if case.L_hi < case.dist:
        return failed_result(base, attempts, "time_bound_below_distance",
                             f"t_max = {t_max} is below the straight-line time "
                             f"{case.dist * radius / speed:.6g}", wall0)

    level, tol = ("coarse", COARSE_TOL) if nc < n else ("fine", FINE_TOL)
    straight = guess_straight(nc, tgt)
    starts = [("straight", straight, None), ("straight_slack", straight, case.slack(straight)),
              ("left_loop", guess_loop(nc, tgt, 1.0), None),
              ("right_loop", guess_loop(nc, tgt, -1.0), None)]
    for j, aim in enumerate(rim_aims(tgt, case.e, n_aims) if kind == "disk" else []):
        starts += [(f"straight@{j}", guess_straight(nc, aim), None),
                   (f"left_loop@{j}", guess_loop(nc, aim, 1.0), None),
                   (f"right_loop@{j}", guess_loop(nc, aim, -1.0), None)]
    order = random_order(n_random, n_curves)
    starts += [random_start(j, fam) for j, fam in enumerate(order)]
    for lab, gs, feas in starts:
        run(lab, level, nc, gs, tol, feas)
    if n_extra > 0 and not coarse_agree(attempts, agree_rtol):
        for j in range(len(order), len(order) + n_extra):
            lab, gs, feas = random_start(j, "c" if j % 2 == 0 else "p")
            run(lab, level, nc, gs, tol, feas)
    if level == "coarse":
        cands = sorted(found, key=lambda f: f[0])
        chosen: list[tuple[float, str, NDArray]] = []
        for c in cands:  # the shortest distinct coarse minima, within the coarse gap
            if len(chosen) >= max(1, n_refine) or c[0] > (1.0 + _REFINE_RTOL) * cands[0][0]:
                break
            if all(abs(c[0] - o[0]) > 1e-6 * c[0] for o in chosen):
                chosen.append(c)
        on = None if kind == "disk" else tgt  # a disk's path stays as it is (upsample)
        for L, lab, k in chosen:
            run(lab, "fine", n, upsample(L, k, n, on), FINE_TOL)
        if not chosen:  # nothing converged on the coarse mesh: the straight, on the fine one
            gs = guess_straight(n, tgt)
            run("straight_slack", "fine", n, gs, FINE_TOL, case.slack(gs))

    polished = None if best is None else polish(best[2])
    if polished is not None:  # one more start: the best path without its isolated kinks
        st = replay(best[0], polished)
        run(f"{best[1]}+polish", "fine", n,
            (best[0], polished, st if kind == "disk" else blend(st, tgt)), FINE_TOL)
    if best is None:
        why = "; ".join(f"{a.label}: {a.status}" for a in attempts)
        return failed_result(base, attempts, "no_start_converged",
                             f"no start converged ({why})", wall0)
    L, label, k, miss = best
    states = replay(L * radius, k, s0, radius)
    n_ok = sum(a.success for a in attempts)
    return WordFreeResult(
        **base, time=L * radius / speed, length=L * radius,
        heading_final=wrap_pi(float(states[-1, 2])), success=True, status="ok",
        message=f"best of {n_ok} converged attempt(s) out of {len(attempts)}",
        starts_tried=len(attempts), starts_converged=n_ok, best_start=label, controls=k,
        states=states, terminal_error=miss * radius, wall_time=_time.perf_counter() - wall0,
        attempts=tuple(attempts))


def polish(k: NDArray, jump: float = 0.5) -> NDArray | None:
    """The controls with their isolated kinks removed, or None if there are none.

    A kink is an end interval whose curvature differs from its neighbour's by more than
    ``jump``, or an inner interval that differs by more than ``jump`` from two neighbours
    that agree. Each takes its neighbour's curvature. On a uniform mesh such a kink can be a
    strict local minimum that the fine mesh inherits from the coarse one. For example, the
    half circle to (0, -2R, -pi) has one at straight + 18 arcs + straight, 10 pi / 9 R long
    on 20 intervals: the two straights cancel, and no small change of one control shortens
    the path."""
    out = np.array(k, float)
    if len(out) < 3:
        return None
    for end, nb in ((0, 1), (len(out) - 1, len(out) - 2)):
        if abs(out[end] - out[nb]) > jump:
            out[end] = out[nb]
    inner = np.flatnonzero((np.abs(k[:-2] - k[2:]) < 1e-3) & (np.abs(k[1:-1] - k[:-2]) > jump))
    out[inner + 1] = k[inner]
    return None if np.array_equal(out, k) else out


def failed_result(base: dict, attempts: list, status: str, message: str,
                  wall0: float) -> WordFreeResult:
    return WordFreeResult(
        **base, time=math.nan, length=math.nan, heading_final=math.nan, success=False,
        status=status, message=message, starts_tried=len(attempts),
        starts_converged=sum(a.success for a in attempts), best_start="",
        controls=np.empty(0), states=np.empty((0, 3)), wall_time=_time.perf_counter() - wall0,
        attempts=tuple(attempts))


def coarse_agree(attempts, rtol) -> bool:
    """True if the two shortest converged attempts agree within ``rtol`` (relative)."""
    times = sorted(a.time for a in attempts if a.success)
    return len(times) >= 2 and times[1] - times[0] <= rtol * times[0]
