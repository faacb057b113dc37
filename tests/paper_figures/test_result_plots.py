"""The figures of the CLI's studies drawn from results built here: the sweep's heatmaps and
the validation figure (from a report object and from the dict it serialises to)."""

from __future__ import annotations

from types import SimpleNamespace

import matplotlib.image as mpimg
import numpy as np
import pytest
from matplotlib.figure import Figure

from paper_figures.style import DOUBLE
from paper_figures.sweep_plot import HEATMAP_DPI, heatmap_figures
from paper_figures.validate_plot import FIGURE_HEIGHT, VALIDATION_DPI, validation_figure

MIN_VARIANCE = 1e-3


def non_blank(path) -> bool:
    img = mpimg.imread(path)
    return float(np.var(img[..., :3])) > MIN_VARIANCE


def sweep_result():
    """A 2 x 3 sweep over (nu, rho_A): one point invalid, one failing a check."""
    nus, rhos = [0.6, 0.8], [2.0, 3.0, 4.0]
    rows = []
    for i, nu in enumerate(nus):
        for j, rho in enumerate(rhos):
            row = {"nu": nu, "rho_A": rho, "status": "ok", "a.r_D_star": 10.0 * nu - rho,
                   "a.p1": None if j == 2 else 0.1 * (i + j), "check.a.holds": (i, j) != (1, 1)}
            if (i, j) == (0, 1):
                row = {"nu": nu, "rho_A": rho, "status": "invalid"}
            rows.append(row)
    return SimpleNamespace(spec=SimpleNamespace(axes=(("nu", nus), ("rho_A", rhos))), rows=rows)


def test_heatmaps_one_per_quantity(tmp_path):
    res = sweep_result()
    figs = heatmap_figures(res)
    assert sorted(figs) == ["a_p1.png", "a_r_D_star.png"]  # check.* columns are not drawn
    assert all(isinstance(f, Figure) for f in figs.values())
    for name, fig in figs.items():
        fig.savefig(tmp_path / name, dpi=HEATMAP_DPI)
        assert non_blank(tmp_path / name)
    # the failing point is hatched, the invalid one grey: two patches on the axes
    ax = figs["a_r_D_star.png"].axes[0]
    assert len(ax.patches) == 2
    assert sum(bool(p.get_hatch()) for p in ax.patches) == 1


def solve(t_closed, t_ocp, success=True):
    rel = abs(t_ocp - t_closed) / t_closed if success else float("nan")
    return {"t_closed": t_closed, "t_ocp": t_ocp, "success": success, "rel_err": rel}


CASES = [
    ("pose", [solve(2.0, 2.0 + 1e-9)]),
    ("pose", [solve(5.0, 5.0 + 1e-8)]),
    ("point_far", [solve(9.0, 9.0 + 1e-7)]),
    ("point_far", [solve(3.0, float("nan"), success=False)]),
    ("dominance_boundary", [solve(4.0, 4.0 + 4e-10), solve(4.0, 4.0 + 8e-10)]),
]


def report_dict():
    """The shape of ``report_to_json``: NaN as None."""
    def num(v):
        return None if isinstance(v, float) and np.isnan(v) else v

    return {"cases": [{"kind": k, "solves": [{f: num(v) for f, v in s.items()} for s in ss]}
                      for k, ss in CASES],
            "per_kind": {"pose": {}, "point_far": {}, "dominance_boundary": {}}}


def report_object():
    """The attributes of a ValidationReport that the figure reads."""
    return SimpleNamespace(
        cases=[SimpleNamespace(kind=k, solves=[SimpleNamespace(**s) for s in ss])
               for k, ss in CASES],
        per_kind={"pose": None, "point_far": None, "dominance_boundary": None})


@pytest.mark.parametrize("make", [report_dict, report_object], ids=["dict", "object"])
def test_validation_figure(make, tmp_path):
    fig = validation_figure(make())
    ax1, ax2 = fig.axes
    # one scatter per kind, of its converged solves
    assert [len(c.get_offsets()) for c in ax1.collections] == [2, 1, 2]
    # the title counts the converged solves and says why there are more solves than cases
    assert ax2.get_title() == ("error distribution: 5 converged solves of 6\n"
                               "(5 cases; 1 of them solved twice, once per agent)")
    assert sum(p.get_height() for p in ax2.patches) == 5
    path = tmp_path / "validation.png"
    fig.savefig(path, dpi=VALIDATION_DPI)
    assert non_blank(path)
    # page width, in the shared style (Agg truncates a size to whole pixels)
    assert mpimg.imread(path).shape[:2] == (int(FIGURE_HEIGHT * DOUBLE * VALIDATION_DPI),
                                            int(DOUBLE * VALIDATION_DPI))
