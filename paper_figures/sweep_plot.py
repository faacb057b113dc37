"""Heatmaps of a two-axis parameter sweep, hatched where an assumption check fails.

Reads a :class:`experiments.studies.sweep.SweepResult`; recomputes nothing.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from experiments.io import atomic_write  # noqa: E402

__all__ = ["plot_heatmaps"]


def plot_heatmaps(result, folder: str | Path) -> list[Path]:
    """One PNG per output quantity over the sweep's two axes; returns the paths.

    Cells where the point is invalid or failed are grey; cells where any ``check.*``
    fails are hatched.
    """
    (xa, xv), (ya, yv) = result.spec.axes
    rows = {(r[xa], r[ya]): r for r in result.rows}
    keys = sorted({k for r in result.rows for k in r if "." in k and not k.startswith("check.")})
    folder = Path(folder)
    out = []
    for key in keys:
        Z = np.full((len(yv), len(xv)), np.nan)
        fail = np.zeros_like(Z, dtype=bool)
        bad = np.zeros_like(Z, dtype=bool)
        for i, y in enumerate(yv):
            for j, x in enumerate(xv):
                r = rows.get((float(x), float(y)))
                if r is None or r.get("status") != "ok":
                    bad[i, j] = True
                    continue
                v = r.get(key)
                Z[i, j] = np.nan if v is None else float(v)
                fail[i, j] = any(r[k] is False for k in r if k.endswith(".holds"))
        fig, ax = plt.subplots(figsize=(3.5, 2.8), constrained_layout=True)
        dx = (xv[1] - xv[0]) / 2 if len(xv) > 1 else 0.5
        dy = (yv[1] - yv[0]) / 2 if len(yv) > 1 else 0.5
        ext = (xv[0] - dx, xv[-1] + dx, yv[0] - dy, yv[-1] + dy)
        im = ax.imshow(Z, origin="lower", extent=ext, aspect="auto", cmap="viridis")
        fig.colorbar(im, ax=ax, label=key)
        for i, y in enumerate(yv):
            for j, x in enumerate(xv):
                if bad[i, j]:
                    ax.add_patch(plt.Rectangle((x - dx, y - dy), 2 * dx, 2 * dy, color="0.7"))
                elif fail[i, j]:
                    ax.add_patch(plt.Rectangle((x - dx, y - dy), 2 * dx, 2 * dy, fill=False,
                                               hatch="///", lw=0, ec="w"))
        ax.set_xlabel(xa)
        ax.set_ylabel(ya)
        ax.set_title(f"{key}\nhatched: a check fails; grey: invalid; blank: undefined", fontsize=6)
        path = folder / f"{key.replace('.', '_')}.png"
        out.append(atomic_write(path, lambda tmp, f=fig: f.savefig(tmp, dpi=150)))
        plt.close(fig)
    return out
