"""The explorer without a browser: what it computes and prints, against independent oracles
(the CLI's own parser and messages, exact path integration, per-point solves)."""

from __future__ import annotations

import contextlib
import importlib.util
import json
import math
import re
import shlex

import numpy as np
import pytest

from experiments.cli import build_parser, main
from experiments.commands import explore as explore_command
from experiments.commands.args import PARAM_FLAGS, params_from_args
from reach.dubins import (
    POINT_CANDIDATES,
    DubinsTimeField,
    length_to_point,
    path_to_point,
    point_words,
)
from reach.game.readings import HEAD_ON
from reach.params import GameParams
from reach.sets.contour import Loop

pytest.importorskip("panel", reason="the explore extra (panel) is not installed")

from explorer import scene, text  # noqa: E402  (after the skip: explorer needs panel)
from explorer.game_tab import arrival_angles, motion  # noqa: E402


def square(x0, y0, s, ccw=True) -> Loop:
    v = np.array([[x0, y0], [x0 + s, y0], [x0 + s, y0 + s], [x0, y0 + s]], dtype=float)
    v = v if ccw else v[::-1]
    return Loop(v, np.zeros(len(v)))


# ------------------------------------------------------------------------------ text


def test_command_line_parses_back_to_the_same_parameters():
    params = GameParams(r_T=7.25, rho_T=13.0, rho_A=2.5, nu=0.65, omega_A=1.1, omega_D=0.35)
    argv = shlex.split(text.command_line(params, "both"))
    assert argv[0] == "dubins-defense"
    args = build_parser().parse_args(argv[1:])
    assert params_from_args(args) == params
    assert args.reading == "both"


@pytest.mark.parametrize("typed, n", [("1.1, 0.2 -2", 0), ("", 4)])
def test_simulate_command_plays_the_same_games(typed, n, capsys):
    params = GameParams.paper().replace(nu=0.75)
    argv = shlex.split(text.simulate_command(params, HEAD_ON, typed, n, 3))
    args = build_parser().parse_args(argv[1:])
    assert params_from_args(args) == params
    assert (args.reading, args.seed) == (HEAD_ON, 3)
    assert main([*argv[1:], "--json"]) == 0  # the CLI plays them: its arrival angles
    played = [g["phi"] for g in json.loads(capsys.readouterr().out)["games"]]
    assert np.allclose(played, np.remainder(arrival_angles(typed, n, 3) + np.pi,
                                            2 * np.pi) - np.pi, atol=1e-12)


def test_params_file_round_trips_and_reads_like_the_cli(tmp_path, capsys):
    params = GameParams.paper().replace(nu=0.71, omega_D=0.45)
    body = text.params_toml(params)
    assert text.params_from_upload(body.encode(), "p.toml", GameParams.paper()) == params
    path = tmp_path / "p.toml"
    path.write_text(body)
    assert params_from_args(build_parser().parse_args(["analyze", "--params", str(path)])) \
        == params
    bad = "nu = 0.7\nspeed = 3\n"
    (tmp_path / "bad.toml").write_text(bad)
    assert main(["analyze", "--params", str(tmp_path / "bad.toml")]) == 2
    cli_line = capsys.readouterr().err.strip()
    with pytest.raises(ValueError) as exc:
        text.params_from_upload(bad.encode(), "bad.toml", GameParams.paper())
    assert text.error_line(exc.value) == cli_line


def test_invalid_value_line_is_the_clis(capsys):
    assert main(["analyze", "--nu", "1.2"]) == 2
    cli_line = capsys.readouterr().err.strip()
    with pytest.raises(ValueError) as exc:
        GameParams.paper().replace(nu=1.2)
    assert text.error_line(exc.value) == cli_line


# ------------------------------------------------------------------------------ scene


def test_c_polygons_put_each_hole_in_its_component():
    loops = [square(0, 0, 10), square(3, 3, 2, ccw=False), square(20, 0, 4)]
    assert [lp.is_hole for lp in loops] == [False, True, False]
    polys = scene.c_polygons(loops, shift=1.5)
    assert [len(p) for p in polys] == [2, 1]
    assert polys[0][1][:, 0].min() == pytest.approx(4.5)  # the hole, moved by 1.5
    assert polys[1][0][:, 0].min() == pytest.approx(21.5)


def test_quick_scene_components_match_the_boundary():
    s = scene.quick_scene(GameParams.paper())
    polys = scene.c_polygons(s.base.loops, 0.0)
    assert len(polys) == s.base.n_components
    assert sum(len(p) for p in polys) == len(s.base.loops)


def test_every_candidate_word_reaches_the_point_and_the_shortest_is_the_minimum():
    params = GameParams.paper()
    rng = np.random.default_rng(20)
    for _ in range(25):
        point = tuple(rng.uniform(-15.0, 25.0, 2))
        for a in scene.agent_paths(params, 8.0, point):
            feasible = [c for c in a.candidates if c.path is not None]
            assert feasible
            for c in feasible:  # exact segment integration, independent of the solver
                assert np.hypot(*(np.array(c.path.end[:2]) - point)) < 1e-7, c.word
            assert a.shortest.length == pytest.approx(min(c.length for c in feasible),
                                                      abs=1e-9)
            start = a.shortest.start
            radius = params.R_D if a.agent == "defender" else params.R_A
            assert a.shortest.length == pytest.approx(
                float(length_to_point(start, point, radius)[0]), abs=1e-9)


def test_the_listed_candidates_are_point_words_and_the_bold_one_is_the_shortest():
    """The explorer lists the toolkit's own enumeration of the words (it once kept its
    own list of kernels, with one root per CC word): every label of POINT_CANDIDATES, in
    order, with point_words' lengths from each agent's start; the table's bold cell is the
    shortest feasible one."""
    params = GameParams.paper()
    rng = np.random.default_rng(32)
    r = 8.0
    starts = {"defender": ((r, 0.0, 0.0), params.R_D),
              "intruder": ((r + params.rho_A, 0.0, math.pi), params.R_A)}
    far = [rng.uniform(-15.0, 25.0, 2) for _ in range(8)]
    near = [np.array(start[:2]) + rng.uniform(-2.0, 2.0, 2) * radius  # CC words win here
            for start, radius in starts.values() for _ in range(12)]
    for xy in far + near:
        point = (float(xy[0]), float(xy[1]))
        agents = scene.agent_paths(params, r, point)
        table = text.paths_table(point, agents)
        words = re.findall(r"<tr class='word'><th>([^<]*)</th>(.*?)</tr>", table)
        assert [w for w, _ in words] == list(POINT_CANDIDATES)
        for a in agents:
            start, radius = starts[a.agent]
            oracle = point_words(start, point, radius)
            assert [c.label for c in a.candidates] == [c.label for c in oracle]
            for c, o in zip(a.candidates, oracle, strict=True):
                assert (c.path is None) == (o.path is None), c.label
                if o.path is not None:
                    assert c.length == pytest.approx(o.length, abs=1e-12), c.label
            best = min(oracle, key=lambda c: c.length)
            cells = [re.search(f"<td data-agent='{a.agent}'>(.*?)</td>", row).group(1)
                     for _, row in words]
            bold = [lb for lb, cell in zip(POINT_CANDIDATES, cells, strict=True)
                    if cell.startswith("<b>")]
            assert bold == [best.label], (bold, best.label)
            shown = [math.inf if cell == "&ndash;" else float(re.sub("<.*?>", "", cell))
                     for cell in cells]
            assert shown == pytest.approx([o.length for o in oracle], abs=1e-4)
            assert best.length == pytest.approx(
                float(length_to_point(start, point, radius)[0]), abs=1e-9)


def test_time_field_grid_agrees_with_single_point_solves():
    params = GameParams.paper()
    r, ext, n = 8.0, 30.0, 41
    grid = scene.time_field_grid(params, r, "defender", ext, n)
    margin = scene.time_field_grid(params, r, "margin", ext, n)
    g = np.linspace(-ext, ext, n)
    rng = np.random.default_rng(7)
    for i, j in rng.integers(0, n, size=(20, 2)):
        point = (g[j], g[i])  # row i is y
        t_D = path_to_point((r, 0.0, 0.0), point, params.R_D).length
        t_A = path_to_point((r + params.rho_A, 0.0, math.pi), point, params.R_A).length / params.nu
        assert grid[i, j] == pytest.approx(t_D, abs=1e-9)
        assert margin[i, j] == pytest.approx(t_D - t_A, abs=1e-9)
    with pytest.raises(ValueError, match="agent"):
        scene.time_field_grid(params, r, "both", ext, n)
    assert DubinsTimeField(1.0, params.omega_D).radius == pytest.approx(params.R_D)


def test_engagement_radius_falls_back_to_first_sensing_when_undefined():
    s = scene.quick_scene(GameParams.paper())
    assert scene.engagement_r(s, HEAD_ON) == pytest.approx(s.radii[HEAD_ON].r_D)


# ------------------------------------------------------------------------------ game


def test_arrival_angles_typed_and_seeded():
    assert list(arrival_angles("1.1, 0.2 -2", 0, 0)) == [1.1, 0.2, -2.0]
    a = arrival_angles("", 5, 3)
    assert len(a) == 5 and np.all((-np.pi <= a) & (a < np.pi))
    assert np.array_equal(a, arrival_angles("ignored", 5, 3))
    for typed, match in (("1 x", "--arrivals must be numbers"), ("", "--arrivals"),
                         ("1 inf", "finite")):
        with pytest.raises(ValueError, match=match):
            arrival_angles(typed, 0, 0)


def test_motion_is_continuous_across_the_pieces():
    from reach.game import simulate  # heavy; only this test plays games

    sim = simulate([1.1, 0.2, -2.0], GameParams.paper())
    pieces = [q for g in sim.games for q in g.defender]
    times = np.linspace(0.0, sim.games[-1].t_end, 4000)
    xy = motion(pieces, times)[:, :2]
    steps = np.hypot(*np.diff(xy, axis=0).T)
    assert steps.max() <= (times[1] - times[0]) * 1.0 + 1e-6  # speed 1: no jump anywhere


# ------------------------------------------------------------------------------ CLI


def test_explore_is_a_subcommand_with_its_flags():
    args = build_parser().parse_args(["explore", "--no-browser", "--port", "0"])
    assert (args.port, args.host, args.no_browser) == (0, "127.0.0.1", True)


def test_explore_without_the_extra_says_which_and_exits_2(monkeypatch, capsys):
    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec",
                        lambda name, *a: None if name == "panel" else real(name, *a))
    assert main(["explore", "--no-browser"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "explore extra" in err[0] and "dubins-defense[explore]" in err[0]
    assert explore_command.EXTRA_HINT in err[0]


def test_explore_refuses_a_bad_port(capsys):
    assert main(["explore", "--no-browser", "--port", "70000"]) == 2
    assert "--port" in capsys.readouterr().err


def test_the_pages_parameters_are_the_clis():
    """The page's params files and command lines carry every parameter the CLI takes."""
    assert text.PARAM_ORDER == tuple(PARAM_FLAGS)


# ------------------------------------------------------------------------------ page


class QueuedDoc:
    """A document whose timeout callbacks wait until :meth:`run` (the server's loop)."""

    def __init__(self):
        self.queued = []

    def add_timeout_callback(self, callback, _ms):
        self.queued.append(callback)

    def add_next_tick_callback(self, callback):
        self.queued.append(callback)

    def run(self):
        while self.queued:
            self.queued.pop(0)()


def test_a_closed_page_hands_nothing_more_to_its_document():
    """A worker's result that arrives after the session ended is dropped, not queued on a
    document nobody reads (Bokeh would keep it); before, it is queued and applied."""
    from explorer import app
    from explorer.callbacks import after, later

    page = app.Explorer()
    page.doc = QueuedDoc()
    seen = []
    later(page, seen.append, 1)
    after(page, 10, seen.append, 2)
    page.doc.run()
    assert seen == [1, 2]
    page.close(None)
    later(page, seen.append, 3)
    after(page, 10, seen.append, 4)
    assert page.doc.queued == []


def test_a_drag_computes_only_its_latest_value(monkeypatch):
    """Issue 32: a slider's drag queued 20 moves that were each computed (18.6 s). Changes
    that arrive before the redraw runs are coalesced: one redraw, at the last value."""
    from explorer import app

    page = app.Explorer()
    computed = []
    real = app.recent_scene
    monkeypatch.setattr(app, "recent_scene", lambda p: computed.append(p.nu) or real(p))
    monkeypatch.setattr(page, "start_details", lambda *a: None)  # the cheap layers only
    monkeypatch.setattr(app.pn.io, "hold", lambda doc: contextlib.nullcontext())
    page.doc = QueuedDoc()
    for nu in (0.70, 0.71, 0.72, 0.73):
        page.sliders["nu"].value = nu
    page.doc.run()
    assert computed == [0.73]
    assert page.drawn.nu == 0.73


def test_a_rejected_value_is_put_back_and_said():
    from explorer import app

    page = app.Explorer()
    start, end = page.sliders["r_T"].start, page.sliders["r_T"].end
    page.sliders["r_T"].value = -5.0
    assert page.sliders["r_T"].value == 10.0 == page.drawn.r_T
    assert "r_T must be" in page.message.object and "rejected: r_T = -5.0" in page.message.object
    assert (page.sliders["r_T"].start, page.sliders["r_T"].end) == (start, end)
    page.sliders["capture_radius"].value = 0.1  # every parameter reaches the picture
    assert page.drawn.capture_radius == 0.1
    assert "capture_radius = 0.1" in page.params_file().getvalue()
