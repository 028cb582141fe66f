"""Roughness measures of a runway profile: IRI (:mod:`.iri`), the Boeing Bump Index (:mod:`.bbi`),
the straightedge (:mod:`.straightedge`) and the report of ``taxi-sim profile`` (:mod:`.report`).

The names below are imported on first use: the measures' modules compile with numba, which a run
(whose ride-quality sink, :mod:`.ride`, lives here too) does not otherwise import.
"""

from importlib import import_module

from .. import kernels  # noqa: F401  (first: its import hook keeps scipy out of numba's start-up)

#: Each public name and the module defining it.
_LAZY = {**dict.fromkeys(("IRI_BASE", "IRI_LEAD_IN", "IRI_SPEED", "IRIResult", "iri", "transition"), "iri"),
         **dict.fromkeys(("STRAIGHTEDGE_LENGTH", "STRAIGHTEDGE_LIMIT", "StraightedgeResult", "straightedge"),
                         "straightedge"),
         "profile_report": "report"}
__all__ = sorted(_LAZY)


def __getattr__(name):
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(import_module(f".{module}", __name__), name)
    globals()[name] = value
    return value
