"""Tests for reach.game.setting: the head-on engagement, built once per radius, on the two
time fields built once per vehicle (issue 28).

The counts are taken through public behaviour: an analysis is given an engagement whose
class counts its constructions and whose fields count theirs (subclasses of the public
types), and every result it returns must carry those very fields.
"""

from __future__ import annotations

import math

import pytest

from reach.certify import LatticeResolution
from reach.dubins import DiskTimeField, DubinsTimeField
from reach.game import (
    GUARANTEED,
    PAPER_READINGS,
    READINGS,
    HeadOnEngagement,
    analyze,
    analyze_guaranteed,
    defender_field,
    engagement_of,
    head_on,
    intruder_field,
)
from reach.params import GameParams

P = GameParams.paper()


class CountingField(DubinsTimeField):
    """The closed-form field, counting how many are built."""

    built = 0

    def __post_init__(self) -> None:
        super().__post_init__()
        CountingField.built += 1


class CountingEngagement(HeadOnEngagement):
    """The engagement, recording the radius of each one built."""

    radii: list[float] = []

    def __post_init__(self) -> None:
        super().__post_init__()
        CountingEngagement.radii.append(self.r)


def counting_base(params: GameParams) -> CountingEngagement:
    CountingField.built = 0
    CountingEngagement.radii = []
    return CountingEngagement(params=params, r=0.0,
                              field_A=CountingField(params.nu, params.omega_A),
                              field_D=CountingField(1.0, params.omega_D))


def assert_built_once(base, results, radii):
    assert CountingField.built == 2  # the two passed in; no copy, no other field
    # one engagement per radius visited: the base, then one per reading's r_D*
    assert sorted(CountingEngagement.radii) == sorted({0.0, *radii})
    for res in results:
        eng = res.engagement
        assert type(eng) is CountingEngagement and eng.r == res.r_D
        for f in (eng.field_A, eng.field_D, res.boundary.region.field_A,
                  res.boundary.region.field_D):
            assert f is base.field_A or f is base.field_D
        assert res.boundary.region is eng.region("local")  # C built once per engagement


def test_one_analysis_of_the_paper_readings_builds_each_field_once():
    base = counting_base(P)
    a = analyze(base, "both")
    results = [a[name] for name in PAPER_READINGS]
    assert_built_once(base, results, [r.r_D for r in results])
    # the fields passed in are what computes the analysis: the same numbers as from params
    plain = analyze(P, "both")
    for name in PAPER_READINGS:
        assert a[name].r_D == plain[name].r_D and a[name].p2 == plain[name].p2


@pytest.mark.slow
def test_one_analysis_of_every_reading_builds_each_field_once():
    base = counting_base(P)
    a = analyze(base, "all")
    results = [a[name] for name in READINGS]
    assert_built_once(base, results, [r.r_D for r in results])


def test_the_guaranteed_reading_reuses_the_engagement_it_is_given():
    base = counting_base(P)
    res = analyze_guaranteed(base, LatticeResolution(0.2, 16))
    assert res.reading == GUARANTEED
    assert_built_once(base, [res], [res.r_D])


def test_the_setting_builds_the_games_fields():
    e = head_on(P, 8.0)
    assert e.field_A == DubinsTimeField(P.nu, P.omega_A) == intruder_field(P)
    assert e.field_D == DubinsTimeField(1.0, P.omega_D) == defender_field(P)
    assert e.capture_radius == 0.0 and e.t_A == pytest.approx((27.0 - 8.0) / 0.8, rel=1e-15)
    eps = P.replace(capture_radius=0.2)
    assert defender_field(eps) == DiskTimeField(1.0, P.omega_D, 0.2)
    assert head_on(eps).capture_radius == 0.2


def test_at_keeps_the_fields_and_the_angle_and_caches_the_region():
    e = head_on(P, 3.0, 0.7)
    f = e.at(9.0)
    assert (f.r, f.phi) == (9.0, 0.7) and f.field_A is e.field_A and f.field_D is e.field_D
    assert e.at(3.0) is e
    assert f.region("local") is f.region("local")
    assert f.region("global") is f.region("global")
    assert f.region("local").xi_D == (9.0, 0.0, 0.0)
    assert f.region("global").xi_D == pytest.approx((9 * math.cos(0.7), 9 * math.sin(0.7), 0.7))


def test_engagement_of_takes_parameters_or_an_engagement():
    e = head_on(P, 5.0)
    assert engagement_of(e) is e
    assert engagement_of(P) == head_on(P, 0.0)
    with pytest.raises(TypeError, match="params must be a GameParams"):
        head_on({"nu": 0.8}, 1.0)


def test_the_parameters_own_r_max_and_the_time_to_an_engagement():
    assert P.r_max == 10.0 + 20.0 - 3.0
    assert P.time_to_engagement(P.r_max) == 0.0
    assert P.time_to_engagement(25 / 3) == pytest.approx(23.333333333333332, rel=1e-15)
