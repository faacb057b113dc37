"""GameParams validation, driven by hypothesis with random and adversarial values.

Every invalid value must raise ``ValueError`` at construction with a message that names the
parameter (and, for the coupled conditions, both parameters and the condition). A turn rate
may be +inf (a holonomic agent, issue 34); every other value must be finite.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from reach.params import GameParams, check_positive_finite

FIELDS = ("r_T", "rho_T", "rho_A", "nu", "omega_A", "omega_D")
PAPER = GameParams.paper().as_dict()

SETTINGS = settings(derandomize=True, max_examples=150, deadline=None, database=None)

# values that are never a valid radius, rate or speed
ADVERSARIAL = [
    0.0, -0.0, -1.0, -1e-300, -math.inf, math.inf, math.nan, -math.nan, 10**400, -(10**400),
    "0.5", b"1", "", None, True, False, np.True_, [1.0], (1.0,), {"v": 1.0}, 1 + 2j, object(),
    np.nan, np.float64("inf"), np.float32("nan"),
]
RATES = ("omega_A", "omega_D")  # +inf is valid here: a holonomic agent
# ids by position and type: a repr names object()'s address, which differs between
# pytest-xdist's workers (they must collect the same ids)
ADVERSARIAL_IDS = [f"{i}:{type(v).__name__}" for i, v in enumerate(ADVERSARIAL)]


def _names(msg: str, name: str) -> bool:
    return name in msg


def _oracle(values: dict) -> str | None:
    """The first violated condition's parameter, or None when ``values`` are valid."""
    for k in FIELDS:
        v = values[k]
        if isinstance(v, bool | str | bytes) or not isinstance(v, int | float):
            return k
        try:
            f = float(v)
        except OverflowError:
            return k
        if k in RATES and isinstance(v, float) and f == math.inf:
            continue
        if not (math.isfinite(f) and f > 0):
            return k
    if not float(values["nu"]) < 1:
        return "nu"
    if not float(values["rho_A"]) < float(values["rho_T"]):
        return "rho_A"
    return None


finite_pos = st.floats(min_value=1e-300, max_value=1e300, allow_nan=False, allow_infinity=False)
any_float = st.floats(allow_nan=True, allow_infinity=True)
any_number = st.one_of(any_float, st.integers(min_value=-(10**400), max_value=10**400),
                       finite_pos)


def test_paper_values():
    p = GameParams.paper()
    assert p.as_dict() == {"r_T": 10.0, "rho_T": 20.0, "rho_A": 3.0, "nu": 0.8,
                           "omega_A": 1.5, "omega_D": 0.5, "capture_radius": 0.0}
    assert p.R_A == pytest.approx(0.8 / 1.5) and p.R_D == 2.0 and p.r_spawn == 30.0


@pytest.mark.parametrize("name, model", [("omega_A", "intruder_model"),
                                         ("omega_D", "defender_model")])
def test_an_infinite_turn_rate_is_a_holonomic_agent(name, model):
    p = GameParams.paper().replace(**{name: math.inf})
    assert getattr(p, model) == "holonomic" and getattr(GameParams.paper(), model) == "dubins"
    assert (p.R_A if name == "omega_A" else p.R_D) == 0.0
    with pytest.raises(ValueError, match=name):
        p.require_dubins("the certificates")
    GameParams.paper().require_dubins("the certificates")  # Dubins agents pass
    for bad in (-math.inf, math.nan, 0.0, "inf"):
        with pytest.raises(ValueError, match=name):
            GameParams.paper().replace(**{name: bad})


@pytest.mark.parametrize("name", FIELDS)
@pytest.mark.parametrize("bad", ADVERSARIAL, ids=ADVERSARIAL_IDS)
def test_each_adversarial_value_is_rejected_naming_the_parameter(name, bad):
    if name in RATES and isinstance(bad, float) and bad == math.inf:
        p = GameParams(**{**PAPER, name: bad})
        assert getattr(p, name) == math.inf and type(getattr(p, name)) is float
        return
    with pytest.raises(ValueError) as exc:
        GameParams(**{**PAPER, name: bad})
    assert _names(str(exc.value), name), str(exc.value)
    assert "\n" not in str(exc.value)


@SETTINGS
@given(st.fixed_dictionaries({k: any_number for k in FIELDS}))
def test_random_values_valid_exactly_when_the_oracle_says(values):
    bad = _oracle(values)
    if bad is None:
        p = GameParams(**values)
        for k in FIELDS:
            assert getattr(p, k) == float(values[k])
            assert isinstance(getattr(p, k), float)
        assert GameParams.from_mapping(p.as_dict()) == p
        return
    with pytest.raises(ValueError) as exc:
        GameParams(**values)
    msg = str(exc.value)
    assert _names(msg, bad), (bad, msg)
    if bad == "rho_A" and "rho_T" in msg:  # the coupled condition names both
        assert "<" in msg or ">=" in msg


@SETTINGS
@given(st.floats(min_value=1.0, max_value=1e300))
def test_nu_not_below_one_names_nu_and_the_condition(nu):
    with pytest.raises(ValueError, match=r"nu must be < 1"):
        GameParams(**{**PAPER, "nu": nu})


@SETTINGS
@given(finite_pos, st.floats(min_value=1.0, max_value=1e6))
def test_rho_A_not_below_rho_T_names_both(rho_T, factor):
    rho_A = rho_T * factor
    if not math.isfinite(rho_A):
        return
    with pytest.raises(ValueError) as exc:
        GameParams(**{**PAPER, "rho_T": rho_T, "rho_A": rho_A})
    msg = str(exc.value)
    assert "rho_A" in msg and "rho_T" in msg and "<" in msg


@SETTINGS
@given(st.dictionaries(st.text(min_size=1, max_size=12), finite_pos, min_size=1, max_size=4))
def test_from_mapping_unknown_keys_are_named(extra):
    unknown = sorted(set(extra) - set(FIELDS))
    if not unknown:
        return
    with pytest.raises(ValueError) as exc:
        GameParams.from_mapping(extra)
    msg = str(exc.value)
    assert all(k in msg for k in unknown), msg


@SETTINGS
@given(st.sampled_from(FIELDS), any_number)
def test_replace_validates_again(name, value):
    values = {**PAPER, name: value}
    bad = _oracle(values)
    if bad is None:
        assert getattr(GameParams.paper().replace(**{name: value}), name) == float(value)
    else:
        with pytest.raises(ValueError, match=bad):
            GameParams.paper().replace(**{name: value})


def test_frozen():
    p = GameParams.paper()
    with pytest.raises(AttributeError):
        p.nu = 0.5  # type: ignore[misc]


@pytest.mark.parametrize("bad", ADVERSARIAL, ids=ADVERSARIAL_IDS)
def test_check_positive_finite_names_the_parameter(bad):
    with pytest.raises(ValueError, match="^widget "):
        check_positive_finite("widget", bad)


@pytest.mark.parametrize("good", [1, 1e-300, 1e300, np.float32(2.5), np.int64(3), 0.5])
def test_check_positive_finite_accepts_numbers(good):
    assert check_positive_finite("widget", good) == float(good)
