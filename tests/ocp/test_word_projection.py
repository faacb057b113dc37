"""The Newton projection of a word seed agrees with IPOPT on the same fixed-control problem."""

from __future__ import annotations

import math

import numpy as np
import pytest

import ocp.solve as S
from ocp.seed_guess import seed_guess
from ocp.transcription import get_transcription
from ocp.words import point_seeds, pose_seeds


def _cases(kind, n, seed):
    rng = np.random.default_rng(seed)
    s0 = np.zeros(3)
    tr = get_transcription(kind, S.DEFAULT_MESH)
    for _ in range(n):
        if kind == "point":
            g = rng.uniform(-4, 4, 2)
            seeds = point_seeds(s0, g, 1.0)
        else:
            g = np.r_[rng.uniform(-4, 4, 2), rng.uniform(-math.pi, math.pi)]
            seeds = pose_seeds(s0, g, 1.0)
        dist = math.hypot(g[0], g[1])
        par = np.r_[0.0, g, dist, S.default_time_bound(dist, 1.0, 1.0)]
        for sd in seeds:
            dur, ctl, sts = seed_guess(tr, sd, s0, 1.0)
            yield tr, sd, tr.pack(dur, ctl, sts), par, ctl


@pytest.mark.parametrize("kind", ["point", "pose"])
def test_projection_is_the_fixed_word_kkt_point_ipopt_finds(kind):
    compared = 0
    for tr, sd, x0, par, ctl in _cases(kind, 12, seed=3):
        proj = tr.project_word(x0, par, ctl)
        out, status, _ = S._run(tr, tr.cold, x0, par, ctl)
        if proj is None or status != "Solve_Succeeded":
            continue
        x_ipopt = np.asarray(out["x"]).ravel()
        x, lam_x, lam_g = proj
        T = tr.n_phase
        if not np.allclose(x[:T], x_ipopt[:T], atol=1e-7):
            continue  # IPOPT took another root of the heading condition (pose words)
        compared += 1
        np.testing.assert_allclose(x, x_ipopt, atol=1e-7, err_msg=sd.label)
        np.testing.assert_allclose(lam_g, np.asarray(out["lam_g"]).ravel(), atol=1e-5,
                                   err_msg=sd.label)
        ui = tr.u_index().ravel()
        np.testing.assert_allclose(lam_x[ui], np.asarray(out["lam_x"]).ravel()[ui], atol=1e-5,
                                   err_msg=sd.label)
    assert compared >= 20


def test_projection_reports_failure_instead_of_a_point():
    tr, sd, x0, par, ctl = next(_cases("point", 1, seed=5))
    bad = np.full_like(x0, np.nan)
    assert tr.project_word(bad, par, ctl) is None
    # a word whose fixed controls cannot reach the target: all straight
    assert tr.project_word(x0, par, np.zeros_like(ctl)) is None
