"""Tests for reach.game.markov: the two-state chain, both indexings, and the Monte Carlo."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from reach.game.chain_sampling import run_chain, sample_chain
from reach.game.markov import TwoStateChain

NS = np.array([1, 2, 3, 5, 10, 50])
PAIRS = [(0.3, 0.9), (0.7, 0.2), (0.5, 0.5), (0.05, 0.95), (0.9, 0.6), (0.2, 0.1)]
prob = st.floats(0.0, 1.0, allow_nan=False)


def _recursion(p1: float, p2: float, n: int) -> np.ndarray:
    """Capture probability of games 1..n by the plain recursion q_i = p1 + (p2 - p1) q_{i-1}."""
    q, out = 0.0, []
    for _ in range(n):
        q = p1 + (p2 - p1) * q
        out.append(q)
    return np.array(out)


def _paper_literal(p1: float, p2: float, n: int) -> float:
    """The Lemma with the Remark's eta_i = M^i [1, 0]^T, evaluated by matrix powers."""
    m = np.array([[1 - p1, 1 - p2], [p1, p2]])
    p = np.array([p1, p2])
    e1 = np.array([1.0, 0.0])
    return 100 * sum(p @ np.linalg.matrix_power(m, i) @ e1 for i in range(1, n + 1)) / n


# ---------------------------------------------------------------- Monte Carlo agreement
@pytest.mark.parametrize("p1,p2", PAIRS)
def test_start_of_game_matches_monte_carlo(p1, p2):
    chain = TwoStateChain(p1, p2)
    s = sample_chain(p1, p2, n_games=50, n_trials=20_000, rng=12345)
    mean, se = s.mean()[NS - 1], s.standard_error()[NS - 1]
    assert np.all(se > 0)
    z = (mean - chain.percentage(NS)) / se
    assert np.all(np.abs(z) < 3), z


def test_paper_indexing_rejected_by_monte_carlo():
    p1, p2 = 0.3, 0.9
    chain = TwoStateChain(p1, p2)
    s = sample_chain(p1, p2, n_games=3, n_trials=100_000, rng=7)
    n = np.array([1, 2, 3])
    mean, se = s.mean(), s.standard_error()
    # Exact values: start-of-game 30, 39, 45.6; paper 48, 53.4, 57.36.
    np.testing.assert_allclose(chain.percentage(n), [30.0, 39.0, 45.6], rtol=1e-13)
    np.testing.assert_allclose(
        chain.percentage(n, indexing="paper"), [48.0, 53.4, 57.36], rtol=1e-13
    )
    assert np.all(np.abs(mean - chain.percentage(n)) < 3 * se)
    assert np.all(np.abs(mean - chain.percentage(n, indexing="paper")) > 50 * se)
    # n = 1: the first intruder meets the defender at the centre, so it is p1.
    assert chain.percentage(1) == pytest.approx(100 * p1)
    m = chain.transition_matrix_paper
    assert chain.percentage(1, "paper") == pytest.approx(100 * chain.p @ m @ [1.0, 0.0])


@pytest.mark.parametrize(
    "p1,p2,expected",
    [
        (1.0, 0.0, lambda n: 100 * np.ceil(n / 2) / n),  # capture, breach, capture, ...
        (1.0, 1.0, lambda n: 100 + 0 * n),
        (0.0, 0.7, lambda n: 0 * n),
        (0.0, 1.0, lambda n: 0 * n),
        (1.0, 0.5, None),
    ],
)
def test_deterministic_and_edge_pairs(p1, p2, expected):
    chain = TwoStateChain(p1, p2)
    s = sample_chain(p1, p2, n_games=50, n_trials=4000, rng=3)
    if expected is not None:
        np.testing.assert_allclose(chain.percentage(NS), expected(NS), atol=1e-12)
        np.testing.assert_allclose(s.mean()[NS - 1], expected(NS), atol=1e-12)
    else:
        # n = 1 is deterministic (p1 = 1); the rest is random.
        z = (s.mean()[NS[1:] - 1] - chain.percentage(NS[1:])) / s.standard_error()[NS[1:] - 1]
        assert np.all(np.abs(z) < 3)
        assert s.mean()[0] == chain.percentage(1) == pytest.approx(100.0)


def test_vectorized_process_equals_loop():
    rng = np.random.default_rng(0)
    for p1, p2 in PAIRS + [(1.0, 0.0), (0.0, 1.0), (0.9, 0.05)]:
        u = rng.random((40, 120))
        x = run_chain(u, p1, p2)
        ref = np.zeros_like(x)
        for t in range(u.shape[0]):
            state = 0
            for i in range(u.shape[1]):
                ref[t, i] = u[t, i] < (p1 if state == 0 else p2)
                state = int(ref[t, i])
        np.testing.assert_array_equal(x, ref)


def test_sample_shapes_seeding_and_curves():
    a = sample_chain(0.4, 0.8, 7, 11, rng=5)
    b = sample_chain(0.4, 0.8, 7, 11, rng=np.random.default_rng(5))
    assert a.captures.shape == a.percentage.shape == (11, 7)
    assert a.captures.dtype == np.bool_
    np.testing.assert_array_equal(a.captures, b.captures)
    np.testing.assert_allclose(a.percentage, 100 * np.cumsum(a.captures, 1) / np.arange(1, 8))
    np.testing.assert_array_equal(a.n, np.arange(1, 8))
    assert not a.captures.flags.writeable
    assert sample_chain(0.4, 0.8, 3, 1, rng=0).standard_error().tolist() == [0, 0, 0]


# ---------------------------------------------------------------- matrices and eta*
@pytest.mark.parametrize("p1,p2", PAIRS + [(1.0, 0.0), (0.0, 0.3), (0.4, 1.0), (1.0, 1.0)])
def test_stationary(p1, p2):
    chain = TwoStateChain(p1, p2)
    eta = chain.stationary
    paper = [(1 - p2) / (1 + p1 - p2), p1 / (1 + p1 - p2)]
    np.testing.assert_allclose(eta, paper, atol=1e-15)
    np.testing.assert_allclose(eta @ chain.transition_matrix, eta, atol=1e-15)
    np.testing.assert_allclose(chain.transition_matrix_paper @ eta, eta, atol=1e-15)
    assert eta.sum() == pytest.approx(1.0)
    assert chain.percentage_inf == pytest.approx(100 * chain.p @ eta)


def test_reducible_stationary_is_limit_from_s1():
    c = TwoStateChain(0.0, 1.0)
    assert not c.is_irreducible
    np.testing.assert_array_equal(c.stationary, [1.0, 0.0])
    np.testing.assert_array_equal(c.state_distribution([0, 1, 10**9]), [[1, 0]] * 3)
    assert c.percentage_inf == 0.0
    np.testing.assert_array_equal(TwoStateChain(1.0, 1.0).stationary, [0.0, 1.0])
    np.testing.assert_array_equal(TwoStateChain(1.0, 0.0).stationary, [0.5, 0.5])
    assert TwoStateChain(1.0, 0.0).percentage(10**6) == pytest.approx(50.0)
    assert TwoStateChain(0.3, 0.9).is_irreducible


def test_matrix_orientation():
    c = TwoStateChain(0.3, 0.9)
    np.testing.assert_allclose(c.transition_matrix, [[0.7, 0.3], [0.1, 0.9]], atol=1e-15)
    np.testing.assert_array_equal(c.transition_matrix_paper, c.transition_matrix.T)
    np.testing.assert_allclose(c.transition_matrix.sum(axis=1), 1)
    np.testing.assert_allclose(c.transition_matrix_paper.sum(axis=0), 1)
    assert sorted(np.linalg.eigvals(c.transition_matrix)) == pytest.approx(
        sorted([1.0, c.second_eigenvalue])
    )


@pytest.mark.parametrize("p1,p2", PAIRS + [(1.0, 0.0), (1e-7, 1 - 1e-7)])
def test_state_distribution_and_paper_literal(p1, p2):
    c = TwoStateChain(p1, p2)
    m = c.transition_matrix_paper
    for n in [0, 1, 2, 3, 17]:
        np.testing.assert_allclose(
            c.state_distribution(n), np.linalg.matrix_power(m, n) @ [1.0, 0.0], atol=1e-14
        )
    for n in [1, 2, 3, 10]:
        assert c.percentage(n, indexing="paper") == pytest.approx(
            _paper_literal(p1, p2, n), rel=1e-12, abs=1e-12
        )
        # Correct reading: sum of p^T eta_{i-1} = sum of eta_i(2).
        eta = c.state_distribution(np.arange(0, n + 1))
        assert c.percentage(n) == pytest.approx(100 * np.mean(eta[:-1] @ c.p), rel=1e-12)
        assert c.percentage(n) == pytest.approx(100 * np.mean(eta[1:, 1]), rel=1e-12)
    np.testing.assert_allclose(
        c.capture_probability([1, 2, 3]), _recursion(p1, p2, 3), rtol=1e-12, atol=1e-300
    )


def test_vectorized_shapes():
    c = TwoStateChain(0.3, 0.9)
    n = np.arange(1, 13).reshape(3, 4)
    out = c.percentage(n)
    assert out.shape == (3, 4)
    np.testing.assert_allclose(out.ravel(), [c.percentage(int(k)) for k in n.ravel()])
    assert isinstance(c.percentage(4), float)
    assert c.state_distribution(n).shape == (3, 4, 2)


# ---------------------------------------------------------------- limits and properties
@pytest.mark.parametrize("p1,p2", PAIRS + [(1.0, 0.0), (1e-4, 1 - 1e-4)])
def test_percentage_converges_to_inf(p1, p2):
    c = TwoStateChain(p1, p2)
    n = np.array([10, 100, 10**4, 10**6, 10**9, 10**12])
    lam, d = p2 - p1, 1 + p1 - p2
    # percentage(n) - percentage(inf) = -100 p1 lam G_n / (d n), 0 <= G_n <= max(1, 1/d).
    bound = 100 * p1 * abs(lam) * max(1.0, 1.0 / d) / (d * n)
    err = np.abs(c.percentage(n) - c.percentage_inf)
    assert np.all(err <= bound * (1 + 1e-9) + 1e-12)
    # paper(n) = ((n + 1) percentage(n + 1) - 100 p1) / n
    err = np.abs(c.percentage(n, "paper") - c.percentage_inf)
    assert np.all(err <= 2 * bound * (1 + 1e-9) + 100 / n)


@settings(max_examples=300, deadline=None)
@given(p1=prob, p2=prob, n=st.integers(1, 400))
def test_percentage_properties(p1, p2, n):
    c = TwoStateChain(p1, p2)
    lo, hi = 100 * min(p1, p2), 100 * max(p1, p2)
    tol = 1e-9
    for ind in ("start-of-game", "paper"):
        v = c.percentage(n, ind)
        assert lo - tol <= v <= hi + tol
    assert lo - tol <= c.percentage_inf <= hi + tol
    q = _recursion(p1, p2, n)
    assert c.percentage(n) == pytest.approx(100 * q.mean(), rel=1e-9, abs=1e-9)
    # The paper's sum is the correct one shifted one game ahead.
    shifted = (100 * (q.sum() + p1 + (p2 - p1) * q[-1]) - 100 * p1) / n
    assert c.percentage(n, "paper") == pytest.approx(shifted, rel=1e-9, abs=1e-9)
    eta = c.state_distribution(n)
    assert np.all(eta >= -1e-12) and eta.sum() == pytest.approx(1.0)


@settings(max_examples=100, deadline=None)
@given(a=st.floats(0, 1e-3), b=st.floats(0, 1e-3), n=st.integers(1, 3000))
def test_near_reducible_accuracy(a, b, n):
    # p1 small and p2 near 1: d = 1 + p1 - p2 is tiny, the naive closed form cancels.
    p1, p2 = a, 1.0 - b
    q = _recursion(p1, p2, n)
    c = TwoStateChain(p1, p2)
    assert c.percentage(n) == pytest.approx(100 * q.mean(), rel=1e-10, abs=1e-300)


# ---------------------------------------------------------------- validation
@pytest.mark.parametrize(
    "p1,p2,name",
    [
        (-0.1, 0.5, "p1"),
        (0.5, 1.1, "p2"),
        (float("nan"), 0.5, "p1"),
        (0.5, float("inf"), "p2"),
        ("x", 0.5, "p1"),
        (0.2, None, "p2"),
        (True, 0.5, "p1"),
    ],
)
def test_validation_names_parameter(p1, p2, name):
    with pytest.raises(ValueError, match=name):
        TwoStateChain(p1, p2)
    with pytest.raises(ValueError, match=name):
        sample_chain(p1, p2, 3, 3, rng=0)


def test_frozen_and_bad_counts():
    c = TwoStateChain(0.3, 0.9)
    with pytest.raises(AttributeError):
        c.p1 = 0.5  # type: ignore[misc]
    for bad in (0, -1, 1.5, float("nan"), [1, 0], True):
        with pytest.raises(ValueError, match="n"):
            c.percentage(bad)
    with pytest.raises(ValueError, match="n"):
        c.state_distribution(-1)
    with pytest.raises(ValueError, match="indexing"):
        c.percentage(3, indexing="end-of-game")  # type: ignore[arg-type]
    for kw in ({"n_games": 0}, {"n_trials": 0}, {"n_games": 2.0}):
        args = {"n_games": 3, "n_trials": 3} | kw
        with pytest.raises(ValueError, match=next(iter(kw))):
            sample_chain(0.3, 0.9, rng=0, **args)
