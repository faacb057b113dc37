"""Beyond the paper: certificates that a trajectory of the intruder cannot be met.

Frame: that of the configurations given (e.g. the head-on local frame); lengths, times,
radians. The certificates are for the defender's time field they are given: with a capture
radius eps (:class:`reach.dubins.DiskTimeField`) a positive margin proves that no defender
strategy comes within eps of the intruder (:data:`reach.params.CERTIFICATE_STATEMENT`);
with the free-heading field, point capture (the paper's model).

- :mod:`~reach.certify.certificate`: the certificate margin of an intruder path against
  every defender strategy (the defender's free-heading minimum time along the path);
- :mod:`~reach.certify.guaranteed`: the intruder's guaranteed region G by a lattice
  minimum-time search, built from :mod:`~reach.certify.resolution` (the lattice's
  resolution), :mod:`~reach.certify.lattice_states` (the sweep's settled states),
  :mod:`~reach.certify.anchor_field` (the certified field f over them, with the gate-pose
  refinement) and :mod:`~reach.certify.field_boundary` (the loops of {f >= 0});
- :mod:`~reach.certify.breach`: a search for a certified breach of the target, its
  candidates in :mod:`~reach.certify.breach_candidates`;
- :mod:`~reach.certify.defender`: the defender as the kernels see it, and
  :mod:`~reach.certify.kernel_records`: the intruder, the lattice and the field as records;
- the compiled kernels: :mod:`~reach.certify.defender_kernels` (t_D and the turning
  circles), :mod:`~reach.certify.piece_events` (the certified margin of a path piece),
  :mod:`~reach.certify.lattice` (the sweep), :mod:`~reach.certify.legs` and
  :mod:`~reach.certify.gates` (an anchor's leg, a gate pose), :mod:`~reach.certify.fields`
  (the two batched fields).

Examples
--------
A certified breach search at the paper's engagement (:mod:`~reach.certify.breach`; its module is
at the length limit, so its entry points' examples are here), with a small search:

>>> import math
>>> from reach.certify import breach_search
>>> from reach.dubins import DubinsTimeField
>>> search = breach_search((11.333, 0.0, math.pi), (8.333, 0.0, 0.0),
...                        DubinsTimeField(0.8, 1.5), DubinsTimeField(1.0, 0.5), (0.0, 0.0),
...                        10.0, n_angles=24, n_headings=8, n_aims=6)
>>> search.best.value > 0
True
"""

from reach.exports import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(__name__, {
    "reach.certify.anchor_field": ("AnchorField", "Anchors",),
    "reach.certify.breach": ("BreachSearch", "breach_search",),
    "reach.certify.breach_candidates": ("BreachCandidate", "truncate_at_disk",),
    "reach.certify.certificate": (
        "Margin", "PathLike", "margin_profile", "path_margin",
    ),
    "reach.certify.defender": ("DefenderModel",),
    "reach.certify.guaranteed": (
        "GuaranteedRegion", "LatticeTimings", "MAX_LATTICE_BYTES", "guaranteed_region",
    ),
    "reach.certify.lattice_states": ("LatticeStates",),
    "reach.certify.resolution": ("DEFAULT_RESOLUTION", "LatticeResolution",),
})
