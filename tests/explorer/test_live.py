"""Live G and best breach path (explorer.live) without a browser: what G(0) is remembered
by, the stages delivered and the requests superseded, against the toolkit's own G."""

from __future__ import annotations

import threading

import numpy as np
import pytest

from reach.certify import LatticeResolution
from reach.game import head_on, head_on_breach, head_on_guaranteed
from reach.params import GameParams

pytest.importorskip("panel", reason="the explore extra (panel) is not installed")

from explorer import live  # noqa: E402  (after the skip: explorer needs panel)

TINY = (("coarse", LatticeResolution(spacing=0.5, headings=16)),
        ("full", LatticeResolution(spacing=0.35, headings=16)))


def test_g_at_zero_depends_on_what_its_key_holds_and_nothing_else():
    """G(0) is remembered by rho_A, the speeds, turn rates and eps: a change of r_T or
    rho_T gives the same lattice (computed here, not looked up), a change of rho_A another."""
    res = TINY[0][1]
    paper = GameParams.paper()

    def area(p: GameParams) -> float:
        return head_on_guaranteed(head_on(p, 0.0), res).area

    assert area(paper.replace(r_T=7.0, rho_T=30.0)) == area(paper)
    assert live.g_key(paper.replace(r_T=7.0, rho_T=30.0)) == live.g_key(paper)
    assert area(paper.replace(rho_A=4.0)) != area(paper)
    assert live.g_key(paper.replace(rho_A=4.0)) != live.g_key(paper)
    for name in live.G_FIELDS:  # every key field is a parameter that can change G
        assert name in paper.as_dict()


def test_a_stage_is_g_at_zero_moved_to_r_and_the_breach_search_with_its_lattice():
    params, r = GameParams.paper().replace(nu=0.77), 8.5
    res = TINY[0][1]
    layers = live.live_layers(params, r, "coarse", res)
    g0 = head_on_guaranteed(head_on(params, 0.0), res)
    assert layers.region.area == pytest.approx(g0.area, rel=1e-12)
    rng = np.random.default_rng(5)
    pts = rng.uniform(-5.0, 25.0, (200, 2))
    assert np.array_equal(layers.region.contains(pts), g0.contains(pts - [r, 0.0]))
    direct = head_on_breach(head_on(params, r), lattice=g0.translated(r, 0.0))
    assert layers.search.margin == pytest.approx(direct.margin, abs=1e-12)
    assert live.base_region(params, res) is live.base_region(params.replace(r_T=9.0), res)


def run_worker(monkeypatch, requests):
    """Deliveries of a LiveWorker given ``requests`` [(params, r)] in quick succession."""
    monkeypatch.setattr(live, "STAGES", TINY)
    monkeypatch.setattr(live, "FULL", TINY[-1][1])
    got, done = [], threading.Event()

    class Page:
        def deliver(self, rid, layers, line):
            got.append((rid, layers.stage, layers.params, line))
            if layers.stage == "full":
                done.set()

    page = Page()
    worker = live.LiveWorker(page.deliver)
    ids = [worker.request(p, r) for p, r in requests]
    assert done.wait(300)
    worker.close()
    return ids, got


def test_a_new_key_is_drawn_coarse_then_full_and_a_known_one_at_once(monkeypatch):
    params = GameParams.paper().replace(omega_A=1.45)
    ids, got = run_worker(monkeypatch, [(params, 8.0)])
    assert [(rid, stage) for rid, stage, _, _ in got] == [(ids[0], "coarse"), (ids[0], "full")]
    ids, got = run_worker(monkeypatch, [(params.replace(r_T=12.0), 9.0)])  # same G(0)
    assert [stage for _, stage, _, _ in got] == ["full"]


def test_a_superseded_request_delivers_nothing(monkeypatch):
    old = GameParams.paper().replace(omega_A=1.4)
    new = GameParams.paper().replace(omega_A=1.35)
    ids, got = run_worker(monkeypatch, [(old, 8.0), (new, 8.0)])
    assert {rid for rid, *_ in got} == {ids[1]}
    assert all(p == new for _, _, p, _ in got)
