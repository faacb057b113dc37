"""``python -m paper_figures [--out DIR] [--only 3,5] [--quick]``: regenerate the figures."""

from __future__ import annotations

import argparse
import sys
import time

from .make_all import DEFAULT_OUT, FIGURES, make_all


def _numbers(text: str) -> list[int]:
    try:
        nums = [int(t) for t in text.replace(" ", "").split(",") if t]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected figure numbers like 3,5, got {text!r}"
                                         ) from None
    bad = [n for n in nums if n not in FIGURES]
    if bad or not nums:
        raise argparse.ArgumentTypeError(
            f"unknown figure(s) {bad or text!r}; the figures are "
            f"{', '.join(map(str, sorted(FIGURES)))}")
    return nums


def main(argv: list[str] | None = None) -> int:
    """Parse the arguments and run :func:`paper_figures.make_all.make_all`."""
    ap = argparse.ArgumentParser(prog="python -m paper_figures",
                                 description="Regenerate the paper's figures (pdf and png).")
    ap.add_argument("--out", default=str(DEFAULT_OUT), help=f"output folder ({DEFAULT_OUT})")
    ap.add_argument("--only", type=_numbers, default=None, metavar="N[,N...]",
                    help="figure numbers to make, e.g. 3,5 (default: all)")
    ap.add_argument("--quick", action="store_true",
                    help="reduced Monte Carlo and OCP sizes")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    files = make_all(args.out, args.only, args.quick,
                     log=lambda line: print(line, file=sys.stderr))
    print(f"{len(files)} files in {args.out} ({time.perf_counter() - t0:.1f} s)",
          file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
