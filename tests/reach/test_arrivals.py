"""Tests for reach.params.arrivals: the arrival models' densities, arc probabilities, draws
and the errors that name the parameter."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import quad

from reach.params.arrivals import UNIFORM, ArrivalModel, histogram_weights_from_text

TWO_PI = 2 * math.pi
SEEDED = settings(derandomize=True, max_examples=60, deadline=None)
means = st.floats(-10.0, 10.0, allow_nan=False)
kappas = st.floats(0.0, 30.0, allow_nan=False)
weights = st.lists(st.floats(0.0, 10.0, allow_nan=False), min_size=1, max_size=24).filter(
    lambda w: sum(w) > 0)


def _models():
    return st.one_of(
        st.just(UNIFORM),
        st.builds(ArrivalModel.von_mises, means, kappas),
        st.builds(ArrivalModel.histogram, weights),
    )


@SEEDED
@given(_models(), st.lists(st.floats(0.0, 1.0), min_size=1, max_size=12),
       st.floats(-20.0, 20.0))
def test_a_partition_of_the_circle_has_probability_one(model, cuts, start):
    ends = start + TWO_PI * np.concatenate([[0.0], np.sort(cuts), [1.0]])
    p = model.arc_probability(ends[:-1], ends[1:])
    assert np.all(p >= 0)
    assert abs(float(np.sum(p)) - 1.0) < 1e-12


@SEEDED
@given(means, kappas, st.floats(-10.0, 10.0), st.floats(0.0, TWO_PI), st.floats(-10.0, 10.0))
def test_rotating_the_mean_rotates_arc_probabilities(mean, kappa, a, length, shift):
    m0 = ArrivalModel.von_mises(mean, kappa)
    m1 = ArrivalModel.von_mises(mean + shift, kappa)
    assert abs(m1.arc_probability(a + shift, a + shift + length)
               - m0.arc_probability(a, a + length)) < 1e-12


@pytest.mark.filterwarnings("ignore::scipy.integrate.IntegrationWarning")  # err bounds it
@pytest.mark.parametrize("model", [ArrivalModel.von_mises(0.7, k) for k in (0.0, 0.5, 2, 20, 100)]
                         + [ArrivalModel.histogram([1, 0, 3, 2, 0.5])])
@pytest.mark.parametrize("a,b", [(-1.0, 1.0), (0.3, 2.0), (2.5, 7.0), (-4.0, -3.9)])
def test_arc_probability_against_quadrature_of_the_density(model, a, b):
    # an independent oracle: adaptive quadrature of the density (the bins' edges as breaks)
    edges = [e for e in np.arange(-3, 4) * TWO_PI / 5 if a < e < b] or None
    ref, err = quad(lambda t: float(model.density(t)), a, b, points=edges, epsabs=1e-14,
                    epsrel=1e-14, limit=400)
    assert abs(model.arc_probability(a, b) - ref) < 1e-13 + 10 * err


def test_uniform_is_exact_and_kappa_zero_is_uniform():
    vm0 = ArrivalModel.von_mises(1.3, 0.0)
    a, b = np.array([-3.0, 0.1, 2.0]), np.array([-1.0, 0.1, 8.0])
    assert np.array_equal(UNIFORM.arc_probability(a, b), np.minimum(b - a, TWO_PI) / TWO_PI)
    assert np.allclose(vm0.arc_probability(a, b), UNIFORM.arc_probability(a, b), atol=1e-15)
    assert np.allclose(vm0.density([0.0, 4.0]), 1 / TWO_PI)


@pytest.mark.parametrize("model", [UNIFORM, ArrivalModel.von_mises(2.0, 2.0),
                                   ArrivalModel.von_mises(-1.0, 15.0),
                                   ArrivalModel.histogram([1, 0, 3, 2, 0.5, 0, 0, 4])])
def test_sampling_frequencies_within_three_standard_errors(model):
    n = 200_000
    x = model.sample(n, np.random.default_rng(20261225))
    assert x.shape == (n,) and np.all((x >= -math.pi) & (x <= math.pi))
    edges = np.linspace(-math.pi, math.pi, 17)
    p = model.arc_probability(edges[:-1], edges[1:])
    freq = np.histogram(x, bins=edges)[0] / n
    se = np.sqrt(p * (1 - p) / n)
    assert np.all(np.abs(freq - p) <= 3 * se + 1e-12), (freq, p)


def test_uniform_draws_are_the_simulators_former_draws():
    # seeded runs of simulate --n and of the Monte Carlo are unchanged by the models
    a = UNIFORM.sample(1000, np.random.default_rng(7))
    b = -math.pi + TWO_PI * np.random.default_rng(7).random(1000)
    assert np.array_equal(a, b)
    assert np.array_equal(a, np.random.default_rng(7).uniform(-np.pi, np.pi, 1000))


def test_histogram_is_normalised_and_piecewise_constant():
    h = ArrivalModel.histogram([2.0, 0.0, 6.0])
    assert h.probabilities == (0.25, 0.0, 0.75)
    w = TWO_PI / 3
    assert h.arc_probability(0.0, w) == pytest.approx(0.25, abs=1e-15)
    assert h.arc_probability(w, 2 * w) == pytest.approx(0.0, abs=1e-15)
    assert h.arc_probability(2 * w + w / 3, 3 * w) == pytest.approx(0.5, abs=1e-15)
    assert np.allclose(h.density([0.1, w + 0.1, -0.1]), [0.25 / w, 0.0, 0.75 / w])


@pytest.mark.parametrize("build,match", [
    (lambda: ArrivalModel.von_mises(0.0, -0.1), "KAPPA must be >= 0"),
    (lambda: ArrivalModel.von_mises(math.nan, 1.0), "MEAN must be finite"),
    (lambda: ArrivalModel.von_mises(math.inf, 1.0), "MEAN must be finite"),
    (lambda: ArrivalModel.von_mises(0.0, math.nan), "KAPPA must be finite"),
    (lambda: ArrivalModel("gaussian"), "arrival model must be one of"),
    (lambda: ArrivalModel.histogram([1.0, -1.0]), "must be >= 0"),
    (lambda: ArrivalModel.histogram([1.0, math.inf]), "must be finite"),
    (lambda: ArrivalModel.histogram([1.0, math.nan]), "must be finite"),
    (lambda: ArrivalModel.histogram([0.0, 0.0]), "positive sum"),
    (lambda: ArrivalModel.histogram([]), "non-empty"),
    (lambda: ArrivalModel.histogram([[1.0, 2.0]]), "1-D"),
    (lambda: ArrivalModel.histogram(["a"]), "1-D list of numbers"),
])
def test_bad_values_name_the_parameter(build, match):
    with pytest.raises(ValueError, match=match):
        build()


def test_histogram_text():
    assert histogram_weights_from_text("1\n2 # two\n\n3\n").tolist() == [1, 2, 3]
    assert histogram_weights_from_text("1, 2, 3").tolist() == [1, 2, 3]
    with pytest.raises(ValueError, match="f.txt: wrong shape"):
        histogram_weights_from_text("1 2\n3 4\n", "f.txt")
    with pytest.raises(ValueError, match="must be numbers, got 'x'"):
        histogram_weights_from_text("1\nx\n")
    with pytest.raises(ValueError, match="no bin weights"):
        histogram_weights_from_text("# nothing\n")


def test_models_are_values():
    assert ArrivalModel.von_mises(0.0, 2.0) == ArrivalModel.von_mises(0.0, 2)
    assert ArrivalModel.histogram([1, 1]) == ArrivalModel.histogram([3, 3], source="x")
    assert "KAPPA=2" in ArrivalModel.von_mises(0.0, 2.0).describe()
    assert UNIFORM.as_dict() == {"model": "uniform"}
    with pytest.raises(AttributeError):
        UNIFORM.kappa = 1.0  # frozen
