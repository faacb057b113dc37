"""What the validation's checks prove, and its table of cases: the CSV of a
:class:`~experiments.studies.validate_records.ValidationReport`.

:data:`CHECKS_PROVE` is the plain-words statement of what each check proves and what it
does not; the text report (:mod:`experiments.present.validation`, which also gives the JSON)
prints it.
"""

from __future__ import annotations

import csv
from pathlib import Path

__all__ = ["CHECKS_PROVE", "write_csv"]

CHECKS_PROVE = (
    "word-seeded check: CasADi minimum-time problems seeded with every Dubins word (built "
    "from the closed form's own formulas). Proves: the closed form picks the shortest of its "
    "candidate words and integrates them right. Does not prove: that no word is missing - a "
    "word absent from both the closed form and the seeds would go unseen.",
    "independent check: a word-free minimum-time problem (uniform mesh of N intervals, each "
    "an exact arc, generic starts only). Proves: a search that knows no Dubins word found no "
    "shorter path, and landed within its discretisation bound 8/N^2 above the closed form "
    "(the two agree). A row above the bound is searched again from more generic starts; "
    "still above it, it is unresolved (listed by case; exit status 1): the search missed or "
    "the closed form is too short. Does not prove optimality: it is a local search, so "
    "'no shorter path found'.",
    "knock-out study: the word-seeded problem without the optimal word's seed, plus the "
    "word-free search, still finds the optimum within 1e-3: evidence that a missing word "
    "would be caught.",
    "disk rows: the minimum time to come within a capture radius eps of each case's point "
    "(the closed form of reach.dubins.disk) against both checks with the terminal "
    "constraint |x(T) - P| <= eps: the word-seeded problem (seeded with the closed form's "
    "path and every word's path to the centre, cut at the disk, so it can follow a wrong "
    "closed form) and the word-free one (starts aimed at the disk's centre and rim, none "
    "from the closed form). They prove the same as above for the disk time, and say "
    "nothing about the point and pose rows.",
)
"""What each check proves and what it does not, in plain words: the word-seeded check, the
independent check, the knock-out study, the disk rows (four strings, printed as they are)."""

_CSV_SOLVE = ("role", "speed", "turn_rate", "x0", "y0", "psi0", "tx", "ty", "tpsi",
              "t_closed", "word_closed", "t_ocp", "seed", "success", "status", "rel_err",
              "wall_time")


_CSV_DISK = ("kind", "draw", "eps", "t_closed", "t_ocp", "seed", "success", "beaten",
             "rel_err", "gap")


def write_csv(report, path: str | Path) -> Path:
    """One row per case; solve columns suffixed _1 and _2 (the second empty but for the
    dominance boundary); ``gap_1``/``gap_2`` the independent gaps when checked; the disk
    row's columns prefixed ``disk_`` (empty for a pose case).

    Parameters
    ----------
    report : ValidationReport
        A finished run.
    path : str or Path
        The CSV file to write (overwritten).

    Returns
    -------
    Path
        ``path``.
    """
    path = Path(path)
    cols = ["index", "kind", "params", "expected", "boundary_err", "rel_err", "beaten",
            "failed"] + [f"{c}_{j}" for j in (1, 2) for c in (*_CSV_SOLVE, "gap")] + [
                f"disk_{c}" for c in _CSV_DISK]
    with path.open("w", newline="") as fh:
        wr = csv.writer(fh)
        wr.writerow(cols)
        for c in report.cases:
            row = [c.index, c.kind, c.params, repr(c.expected), repr(c.boundary_err),
                   repr(c.rel_err), int(c.beaten), int(c.failed)]
            for j in range(2):
                if j < len(c.solves):
                    x = c.solves[j]
                    tgt = list(x.target) + [""] * (3 - len(x.target))
                    row += [x.role, repr(x.speed), repr(x.turn_rate), *map(repr, x.start),
                            *(repr(v) if v != "" else "" for v in tgt), repr(x.t_closed),
                            x.word_closed, repr(x.t_ocp), x.seed, int(x.success), x.status,
                            repr(x.rel_err), repr(x.wall_time),
                            "" if c.independent is None else repr(c.independent[j].gap)]
                else:
                    row += [""] * (len(_CSV_SOLVE) + 1)
            r = c.disk
            if r is None:
                row += [""] * len(_CSV_DISK)
            else:
                row += [r.spec.kind, r.spec.draw, repr(r.spec.eps), repr(r.t_closed),
                        repr(r.t_ocp), r.seed, int(r.success), int(r.beaten), repr(r.rel_err),
                        "" if r.independent is None else repr(r.independent.gap)]
            wr.writerow(row)
    return path
