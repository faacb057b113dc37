"""Tests for the gate-pose search of the anchor field (reach.certify.gates).

The oracle is a plain transcription of the Nelder-Mead that :func:`refine_gate` compiles,
calling the same :func:`gate_value`; the searches must agree exactly. Small lattice
(h = 0.1, K = 16), boundary points of G.
"""

from __future__ import annotations

import functools

import numpy as np

from reach.certify.anchor_field import GATE_SEARCH
from reach.certify.defender_kernels import t_D
from reach.certify.gates import gate_value, refine_gate
from reach.certify.guaranteed import LatticeResolution
from reach.game import head_on, head_on_guaranteed
from reach.params import GameParams

NO_FLOOR = -1e300


@functools.cache
def field_and_cases():
    """The anchor field of the paper's head-on engagement at r = 0 and, at boundary points
    of G, the gate anchor of each turning circle the field would refine from."""
    g = head_on_guaranteed(head_on(GameParams.paper(), 0.0), LatticeResolution(0.1, 16))
    field = g.field
    pts = np.concatenate([lp.vertices for lp in g.loops])[::7]
    _, _, glob = field.evaluate(pts)
    s, a = field.states, field.anchors
    cases = []
    for p, best in zip(pts, glob, strict=True):
        for c in (0, 1):
            if best[c] >= 0:
                cx, cy = s.defender.centre(c)
                theta = float(np.arctan2(a.y[best[c]] - cy, a.x[best[c]] - cx))
                target = (float(p[0]), float(p[1]), t_D(field.record.defender, p[0], p[1]))
                cases.append((c, theta, float(a.heading[best[c]]), target))
    return field, cases


def exact_nelder_mead(value, theta, psi, d_theta, d_psi, max_eval):
    """The gate search as :func:`reach.certify.gates.refine_gate` describes it, every trial
    evaluated exactly (no floor)."""
    P = [[theta, psi], [theta + d_theta, psi], [theta, psi + d_psi]]
    F = [value(*q) for q in P]
    n_eval = 3
    while n_eval < max_eval:
        order = sorted(range(3), key=lambda i: -F[i])  # stable, as the bubble sort
        P = [P[i] for i in order]
        F = [F[i] for i in order]
        if F[0] - F[2] < 1e-13 and max(abs(P[0][0] - P[2][0]), abs(P[1][0] - P[2][0])) < 1e-9:
            break
        cx, cy = 0.5 * (P[0][0] + P[1][0]), 0.5 * (P[0][1] + P[1][1])
        r = [cx + (cx - P[2][0]), cy + (cy - P[2][1])]
        fr = value(*r)
        n_eval += 1
        if fr > F[0]:
            e = [cx + 2.0 * (cx - P[2][0]), cy + 2.0 * (cy - P[2][1])]
            fe = value(*e)
            n_eval += 1
            P[2], F[2] = (e, fe) if fe > fr else (r, fr)
        elif fr > F[1]:
            P[2], F[2] = r, fr
        else:
            far = r if fr > F[2] else P[2]
            k = [cx + 0.5 * (far[0] - cx), cy + 0.5 * (far[1] - cy)]
            fk = value(*k)
            n_eval += 1
            if fk > max(fr, F[2]):
                P[2], F[2] = k, fk
            else:
                for i in (1, 2):
                    P[i] = [P[0][0] + 0.5 * (P[i][0] - P[0][0]),
                            P[0][1] + 0.5 * (P[i][1] - P[0][1])]
                    F[i] = value(*P[i])
                n_eval += 2
    k = max(range(3), key=lambda i: (F[i], -i))  # the first of the largest
    return F[k], P[k][0], P[k][1]


def test_the_compiled_search_is_the_nelder_mead_it_describes():
    field, cases = field_and_cases()
    ia, dfd = field.states.intruder_record, field.record.defender
    n_per_RD, d_theta, d_psi, max_eval = GATE_SEARCH
    assert len(cases) >= 12
    for c, theta, psi, target in cases[:: max(1, len(cases) // 12)]:
        def value(th, ps, c=c, target=target):
            return gate_value(ia, dfd, c, th, ps, target, n_per_RD, NO_FLOOR)

        want = exact_nelder_mead(value, theta, psi, d_theta, d_psi, max_eval)
        got = refine_gate(ia, dfd, c, theta, psi, target, GATE_SEARCH)
        assert tuple(got) == want
