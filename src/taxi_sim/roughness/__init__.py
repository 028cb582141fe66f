"""Roughness measures of a runway profile: IRI (:mod:`.iri`), the Boeing Bump Index (:mod:`.bbi`),
the straightedge (:mod:`.straightedge`) and the report of ``taxi-sim profile`` (:mod:`.report`)."""

from .. import kernels  # noqa: F401  (first: its import hook keeps scipy out of numba's start-up)
from .iri import IRI_BASE, IRI_LEAD_IN, IRI_SPEED, IRIResult, iri, transition  # noqa: F401
from .straightedge import STRAIGHTEDGE_LENGTH, STRAIGHTEDGE_LIMIT, StraightedgeResult, straightedge  # noqa: F401
from .report import profile_report  # noqa: F401
