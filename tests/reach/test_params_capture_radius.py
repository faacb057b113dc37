"""GameParams.capture_radius: the defender's capture radius eps, 0 <= eps < rho_A, default 0."""

from __future__ import annotations

import math

import numpy as np
import pytest

from reach.params import GameParams, check_nonnegative_finite


def test_default_is_point_capture():
    assert GameParams.paper().capture_radius == 0.0
    assert GameParams.paper().as_dict()["capture_radius"] == 0.0


@pytest.mark.parametrize("eps", [0, 0.0, -0.0, 1e-300, 0.1, 2.999, np.float32(0.5)])
def test_valid_values_are_kept(eps):
    p = GameParams.paper().replace(capture_radius=eps)
    assert p.capture_radius == float(eps) and isinstance(p.capture_radius, float)
    assert math.copysign(1.0, p.capture_radius) == 1.0  # -0.0 stored as 0.0


@pytest.mark.parametrize("eps", [-1e-12, -1.0, 3.0, 3.5, math.nan, math.inf, -math.inf,
                                 True, "0.1", None, 10**400])
def test_invalid_values_name_capture_radius(eps):
    with pytest.raises(ValueError) as exc:
        GameParams.paper().replace(capture_radius=eps)
    msg = str(exc.value)
    assert "capture_radius" in msg and "\n" not in msg, msg


def test_bound_is_rho_A():
    p = GameParams.paper().replace(rho_A=1.0, capture_radius=0.99)
    assert p.capture_radius == 0.99
    with pytest.raises(ValueError, match="capture_radius must be < rho_A"):
        p.replace(capture_radius=1.0)


def test_check_nonnegative_finite():
    assert check_nonnegative_finite("x", 0) == 0.0
    with pytest.raises(ValueError, match="x must be >= 0"):
        check_nonnegative_finite("x", -2)
