"""reach.dubins against an established implementation (OMPL) and an independent reference.

12,000 seeded random pose pairs: four fixed radii and one set with a random radius per pair;
goals near (within 4R, where CCC words are optimal), mid-range and far (up to 1000R), and
goals whose heading is parallel, anti-parallel or perpendicular to the start's. Checked:

- length equal to OMPL's ``DubinsStateSpace(R, False).distance`` to 1e-9 * R;
- length equal to the numpy reference of the six words (conftest) to 1e-9 * R;
- where the optimum is unique (second-best word longer by > 1e-6 * R), the word equals the
  reference's and OMPL's: OMPL's Python binding does not expose its word, so the letter of
  each of our segments is read off OMPL's interpolated path (heading change around the
  segment midpoint), and OMPL's state at the midpoint must be our ``DubinsPath.at``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import reach.dubins as D

pytest.importorskip("ompl")

RADII = (0.25, 1.0, 3.7, 20.0)
N_PER_RADIUS = 2500
N_RANDOM_RADIUS = 2000
LENGTH_TOL = 1e-9  # times the radius
UNIQUE_GAP = 1e-6  # times the radius


def _pose_pairs(seed: int, n: int, radius) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Seeded start/goal pairs of every range, radius broadcast to (n,)."""
    rng = np.random.default_rng(seed)
    R = np.broadcast_to(np.asarray(radius, float), (n,)).copy()
    start = np.column_stack(
        [rng.uniform(-100, 100, n), rng.uniform(-100, 100, n), rng.uniform(-math.pi, math.pi, n)]
    )
    kind = rng.choice(4, size=n, p=[0.5, 0.2, 0.15, 0.15])
    # distance in radii: near (CCC region), mid, far; the fourth kind is near with a
    # goal heading tied to the start heading
    dist = np.where(
        kind == 1,
        rng.uniform(4, 20, n),
        np.where(kind == 2, 10 ** rng.uniform(1.3, 3, n), 4 * np.sqrt(rng.uniform(0, 1, n))),
    )
    ang = rng.uniform(-math.pi, math.pi, n)
    heading = rng.uniform(-math.pi, math.pi, n)
    tied = start[:, 2] + rng.choice([0.0, math.pi, -math.pi / 2, math.pi / 2], n)
    heading = np.where(kind == 3, tied, heading)
    goal = np.column_stack(
        [start[:, 0] + R * dist * np.cos(ang), start[:, 1] + R * dist * np.sin(ang), heading]
    )
    return start, goal, R


def _all_cases():
    parts = [_pose_pairs(100 + i, N_PER_RADIUS, r) for i, r in enumerate(RADII)]
    rng = np.random.default_rng(7)
    parts.append(_pose_pairs(200, N_RANDOM_RADIUS, 10 ** rng.uniform(-1.3, 1.7, N_RANDOM_RADIUS)))
    return tuple(np.concatenate(p) for p in zip(*parts, strict=True))


@pytest.fixture(scope="module")
def peer(oracles):
    start, goal, R = _all_cases()
    sol = D.solve_to_pose(start, goal, R)
    wl = oracles.ref_word_lengths(start, goal, R)
    best, best_word, second = oracles.best_two(wl)
    return dict(
        start=start,
        goal=goal,
        R=R,
        sol=sol,
        length=D.length_to_pose(start, goal, R),
        ompl=oracles.ompl_length(start, goal, R),
        ref=best,
        ref_word=best_word,
        unique=(second - best) > UNIQUE_GAP * R,
    )


def test_case_mix_covers_every_word(peer):
    """The random set is big enough and exercises all six words as unique optima."""
    assert len(peer["R"]) >= 10_000
    words, counts = np.unique(peer["sol"].word[peer["unique"]], return_counts=True)
    assert set(words.tolist()) == set(range(6)), words
    assert counts.min() >= 50, dict(zip(words.tolist(), counts.tolist(), strict=True))
    near = np.hypot(*(peer["goal"][:, :2] - peer["start"][:, :2]).T) <= 4 * peer["R"]
    assert np.mean(peer["sol"].word[near] >= 4) > 0.1  # CCC optimal for many near goals


def test_length_agrees_with_ompl(peer):
    err = np.abs(peer["length"] - peer["ompl"]) / peer["R"]
    i = int(np.argmax(err))
    assert err[i] <= LENGTH_TOL, (
        f"max |ours - OMPL| / R = {err[i]:.3e} at start={peer['start'][i]}, "
        f"goal={peer['goal'][i]}, R={peer['R'][i]}: ours {peer['length'][i]!r}, "
        f"OMPL {peer['ompl'][i]!r}"
    )


def test_length_agrees_with_reference(peer):
    err = np.abs(peer["length"] - peer["ref"]) / peer["R"]
    i = int(np.argmax(err))
    assert err[i] <= LENGTH_TOL, (
        f"max |ours - reference| / R = {err[i]:.3e} at start={peer['start'][i]}, "
        f"goal={peer['goal'][i]}, R={peer['R'][i]}"
    )


def test_oracles_agree_with_each_other(peer):
    """OMPL and the numpy reference are independent; their agreement validates both."""
    assert np.max(np.abs(peer["ompl"] - peer["ref"]) / peer["R"]) <= LENGTH_TOL


def test_solve_and_length_paths_agree(peer):
    """The length-only fast path and the full solve return the same numbers."""
    R = peer["R"]
    assert np.all(np.abs(peer["sol"].length - peer["length"]) <= 1e-12 * R)
    assert np.all(np.abs(peer["sol"].segments.sum(-1) - peer["length"]) <= 1e-12 * R)
    assert np.all(peer["sol"].segments >= 0)
    # arcs are below one full turn
    arcs = np.where(
        np.asarray([[c != "S" for c in D.POSE_WORDS[w]] for w in peer["sol"].word]),
        peer["sol"].segments,
        0.0,
    )
    assert np.all(arcs < 2 * math.pi * peer["R"][:, None])


def test_word_agrees_with_reference_where_unique(peer):
    u = peer["unique"]
    bad = np.nonzero(u & (peer["sol"].word != peer["ref_word"]))[0]
    assert len(bad) == 0, [
        (
            peer["start"][i],
            peer["goal"][i],
            peer["R"][i],
            D.POSE_WORDS[peer["sol"].word[i]],
            D.POSE_WORDS[peer["ref_word"][i]],
        )
        for i in bad[:5]
    ]


def test_word_agrees_with_ompl_where_unique(peer, oracles):
    """Letters of OMPL's path at the midpoint of each of our segments, and the states there."""
    idx = np.nonzero(peer["unique"])[0]
    assert len(idx) > 0.95 * len(peer["R"])
    mismatches, worst_state = [], 0.0
    for i in idx:
        s, g, R = peer["start"][i], peer["goal"][i], float(peer["R"][i])
        word = D.POSE_WORDS[int(peer["sol"].word[i])]
        seg = peer["sol"].segments[i]
        L = float(peer["length"][i])
        letters, mids = oracles.ompl_letters(s, g, R, seg, L)
        expect = oracles.mask_word(word, seg, R)
        if letters != expect:
            mismatches.append((s, g, R, word, seg, letters))
            continue
        path = D.DubinsPath(tuple(s), R, word, tuple(seg))
        for m, st in mids:
            dp, dh = oracles.pose_error(path.at(m), st)
            worst_state = max(worst_state, dp / max(R, L), dh)
    assert not mismatches, f"{len(mismatches)} word mismatches, first: {mismatches[:3]}"
    assert worst_state <= 1e-9, worst_state


def test_mirror_swaps_word_on_peer_cases(peer):
    """Mirror y -> -y (heading -> -heading): same length, L and R swapped where unique."""
    s, g = peer["start"].copy(), peer["goal"].copy()
    s[:, 1:] *= -1
    g[:, 1:] *= -1
    m = D.solve_to_pose(s, g, peer["R"])
    R = peer["R"]
    assert np.all(np.abs(m.length - peer["length"]) <= 1e-9 * R)
    swap = {0: 3, 1: 2, 2: 1, 3: 0, 4: 5, 5: 4}
    u = peer["unique"]
    expected = np.array([swap[int(w)] for w in peer["sol"].word])
    assert np.all(m.word[u] == expected[u])
    assert np.all(np.abs(m.segments[u] - peer["sol"].segments[u]) <= 1e-8 * R[u, None])
