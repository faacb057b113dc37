"""Beyond the paper: certificates that a trajectory of the intruder cannot be met.

Frame: that of the configurations given (e.g. the head-on local frame); lengths, times,
radians. Point capture (the paper's model) throughout.

- :mod:`~reach.certify.certificate`: the certificate margin of an intruder path against
  every defender strategy (the defender's free-heading minimum time along the path);
- :mod:`~reach.certify.guaranteed`: the intruder's guaranteed region G by a lattice
  minimum-time search (:mod:`~reach.certify.lattice` holds its compiled kernels);
- :mod:`~reach.certify.breach`: a search for a certified breach of the target.
"""

from reach.certify.breach import (
    BreachCandidate,
    BreachSearch,
    breach_search,
    head_on_breach,
    truncate_at_disk,
)
from reach.certify.certificate import CurvaturePath, Margin, PathLike, margin_profile, path_margin
from reach.certify.guaranteed import (
    DEFAULT_RESOLUTION,
    MAX_LATTICE_BYTES,
    GuaranteedRegion,
    LatticeResolution,
    guaranteed_region,
    head_on_guaranteed,
)

__all__ = [
    "DEFAULT_RESOLUTION",
    "MAX_LATTICE_BYTES",
    "BreachCandidate",
    "BreachSearch",
    "CurvaturePath",
    "GuaranteedRegion",
    "LatticeResolution",
    "Margin",
    "PathLike",
    "breach_search",
    "guaranteed_region",
    "head_on_breach",
    "head_on_guaranteed",
    "margin_profile",
    "path_margin",
    "truncate_at_disk",
]
