"""The straightedge: the largest gap under a straightedge laid anywhere on the profile.

ICAO Annex 14 (no deviation over 3 mm under a 3-m straightedge on new pavement): a straightedge
of length L laid on the surface anywhere rests on the profile's upper convex hull over its span;
the deviation is the largest gap between the straightedge and the surface.  The figure is the
largest deviation over all positions, with the station of that gap.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from ..kernels import njit

#: ICAO Annex 14 straightedge length [m] and its limit for new pavement [m].
STRAIGHTEDGE_LENGTH = 3.0
STRAIGHTEDGE_LIMIT = 0.003
#: Grid points per straightedge length (at least).
STRAIGHTEDGE_POINTS = 100


# ============================================================================ straightedge
@dataclass(frozen=True)
class StraightedgeResult:
    """The largest straightedge deviation [m] and the station of that gap [m]."""

    length_m: float
    max_deviation_m: float
    at_m: float

    def as_dict(self) -> dict:
        return {"length_m": self.length_m, "max_deviation_m": self.max_deviation_m, "at_m": self.at_m}


def straightedge(x, z, length: float = STRAIGHTEDGE_LENGTH, *, dx: float | None = None,
                 start: float | None = None, end: float | None = None) -> StraightedgeResult:
    """The largest gap under a straightedge of ``length`` [m] laid anywhere on the profile.

    Parameters
    ----------
    x, z : array_like
        Profile vertices [m].
    length : float
        Straightedge length [m].
    dx : float, optional
        Grid spacing [m] (default ``length / 100``); the profile's vertices inside
        the stretch are added to the grid with their own elevations (both ends of
        a vertical face), so faces and corners are exact.
    start, end : float, optional
        Stretch examined (default the profile's first to last vertex, widened to
        one straightedge length when shorter).
    """
    if not length > 0:
        raise ValueError("straightedge length must be > 0")
    x = np.asarray(x, dtype=np.float64)
    z = np.asarray(z, dtype=np.float64)
    a = float(x[0] if start is None else start)
    b = float(x[-1] if end is None else end)
    if b - a < length:
        mid = 0.5 * (a + b)
        a, b = mid - length, mid + length
    h = length / STRAIGHTEDGE_POINTS if dx is None else float(dx)
    h = length / max(int(round(length / h)), 2)
    u, zu = _grid(x, z, a, b, h)
    # each window: the grid points within one length of its start (shorter at the stretch's end)
    ends = np.searchsorted(u, u + length * (1 + 1e-12), side="right") - 1
    best, j = _straightedge(u, zu, ends)
    return StraightedgeResult(float(length), float(best), float(u[j]))


def _grid(x, z, a: float, b: float, h: float):
    """Stations and elevations on [a, b]: a grid of step about ``h`` with every vertex in it.

    The vertices keep their own elevations, so both ends of a vertical face (two vertices at one
    x) are there, in order: the gap at the foot of a face is its full height, not the height less
    a grid step.  Grid points on a vertex are dropped (the vertex stands for them).
    """
    g = np.linspace(a, b, int(np.ceil((b - a) / h)) + 1)
    inside = (x >= a) & (x <= b)
    vx, vz = x[inside], z[inside]
    g = g[~np.isin(g, vx)]
    u = np.concatenate((g, vx))
    zu = np.concatenate((np.interp(g, x, z), vz))
    order = np.argsort(u, kind="stable")      # vertices after grid points; a face keeps its order
    return u[order], zu[order]


@njit(cache=True)
def _straightedge(u, z, ends):  # pragma: no cover - compiled
    """Largest gap under the upper hull of each window u[i] .. u[ends[i]], and its index."""
    n = z.size
    best, where = 0.0, 0
    hull = np.empty(n, dtype=np.int64)
    for i in range(n):
        j1 = ends[i]
        if j1 <= i + 1:
            continue
        h = 0
        for j in range(i, j1 + 1):
            while h >= 2:
                a, b = hull[h - 2], hull[h - 1]
                if (u[b] - u[a]) * (z[j] - z[a]) - (z[b] - z[a]) * (u[j] - u[a]) >= 0.0:
                    h -= 1
                else:
                    break
            hull[h] = j
            h += 1
        for e in range(h - 1):
            a, b = hull[e], hull[e + 1]
            if not u[b] > u[a]:  # a vertical face on the hull: no point between its ends
                continue
            s = (z[b] - z[a]) / (u[b] - u[a])
            for j in range(a + 1, b):
                gap = z[a] + s * (u[j] - u[a]) - z[j]
                if gap > best:
                    best, where = gap, j
    return best, where
