"""Vertex normals of a closed polygon (:func:`reach.sets.contour.vertex_normals`): on a
counter-clockwise regular polygon centred at the origin they are the unit radial
directions (the oracle: symmetry), inward for the same polygon run clockwise."""

from __future__ import annotations

import numpy as np

from reach.sets.contour import vertex_normals


def test_normals_of_a_regular_polygon_are_radial():
    rng = np.random.default_rng(7)
    for n in (3, 5, 64):
        a = np.linspace(0.0, 2.0 * np.pi, n, endpoint=False) + rng.uniform(0, 1)
        v = 2.5 * np.column_stack([np.cos(a), np.sin(a)]) + [1.0, -2.0]
        radial = (v - [1.0, -2.0]) / 2.5
        np.testing.assert_allclose(vertex_normals(v), radial, atol=1e-12)
        np.testing.assert_allclose(vertex_normals(v[::-1]), -radial[::-1], atol=1e-12)
