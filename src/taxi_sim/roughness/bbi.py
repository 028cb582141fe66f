"""The Boeing Bump Index (FAA AC 150/5380-9, "Guidelines and Procedures for Measuring Airfield
Pavement Roughness", 2009, after Boeing document D6-81746, "Runway Roughness Measurement,
Quantification, and Application - The Boeing Method").

A straightedge is laid between every pair of profile points from twice the sample interval up
to 120 m apart.  Its bump height is the largest deviation of the profile from it (above: a bump,
below: a dip), its bump length the shorter distance from that point to either end of the
straightedge.  The straightedge's index is the bump height divided by the allowable height at
that bump length (the upper boundary of the Boeing curve's "acceptable" zone); the bump is
"acceptable" below that boundary, "excessive" between it and the boundary of the
"unacceptable" zone, "unacceptable" above.  The BBI of a station is the largest index of the
straightedges whose largest deviation lies there; the BBI of the profile is the largest of all.

Algorithm, O(N W log W) for N points and W points per 120 m: for each first end i the far end j
moves away one point at a time; the points between them are kept as their upper and lower
convex hulls (monotone chain, points arrive in x order), on which the point farthest above or
below the chord of slope s is found by bisection on the hull's edge slopes.

The profile must be equally spaced (the AC's survey: at most 0.25 m between elevations);
:func:`bbi` samples an unequally spaced one (and decimates a finer one, see ``interval``) at a
constant interval and says so.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from ..kernels import njit

#: Longest straightedge [m] (AC 150/5380-9).
BBI_MAX_LENGTH = 120.0
#: The AC's survey interval [m]: profiles sampled closer are decimated to it unless asked not to.
BBI_INTERVAL = 0.25


@dataclass(frozen=True)
class BumpCurve:
    """The Boeing limit curves: allowable bump height against bump length [m].

    Attributes
    ----------
    length : numpy.ndarray
        Bump lengths [m], increasing.
    acceptable : numpy.ndarray
        Upper boundary of the acceptable zone [m] at each length.
    unacceptable : numpy.ndarray or None
        Lower boundary of the unacceptable zone [m] (None: no such zone given).
    source : str
        Where the numbers come from.

    Between tabulated lengths the boundaries are linear; beyond the last length they keep its
    value; below the first they keep the first value.
    """

    length: np.ndarray
    acceptable: np.ndarray
    unacceptable: np.ndarray | None = None
    source: str = ""

    def __post_init__(self):
        length = np.asarray(self.length, dtype=np.float64)
        acc = np.asarray(self.acceptable, dtype=np.float64)
        if length.ndim != 1 or length.size < 1 or acc.shape != length.shape:
            raise ValueError("the bump curve needs one acceptable height per bump length")
        if not (np.all(np.isfinite(length)) and np.all(length >= 0) and np.all(np.diff(length) > 0)):
            raise ValueError("bump lengths must be finite, >= 0 and increasing")
        if not (np.all(np.isfinite(acc)) and np.all(acc > 0)):
            raise ValueError("allowable bump heights must be finite and > 0")
        object.__setattr__(self, "length", length)
        object.__setattr__(self, "acceptable", acc)
        if self.unacceptable is not None:
            un = np.asarray(self.unacceptable, dtype=np.float64)
            if un.shape != length.shape or not np.all(un >= acc):
                raise ValueError("the unacceptable boundary needs one height per length, each >= the acceptable one")
            object.__setattr__(self, "unacceptable", un)

    def allowable(self, bump_length):
        """Upper boundary of the acceptable zone [m] at ``bump_length`` [m]."""
        return np.interp(bump_length, self.length, self.acceptable)

    def zone(self, height: float, bump_length: float) -> str:
        """'acceptable', 'excessive' or 'unacceptable' for a bump of ``height`` and ``bump_length`` [m]."""
        if height <= float(self.allowable(bump_length)):
            return "acceptable"
        if self.unacceptable is None or height <= float(np.interp(bump_length, self.length, self.unacceptable)):
            return "excessive"
        return "unacceptable"


@njit(cache=True)
def _hull_extreme(hx, hz, h, s, sign):  # pragma: no cover - compiled
    """Index into the hull (hx, hz)[:h] of the vertex maximizing sign * (z - s x)."""
    lo, hi = 0, h - 1
    while lo < hi:
        mid = (lo + hi) // 2
        edge = (hz[mid + 1] - hz[mid]) / (hx[mid + 1] - hx[mid])
        # upper hull (sign +1): edge slopes fall; go right while the edge rises faster than s
        if sign * (edge - s) > 0.0:
            lo = mid + 1
        else:
            hi = mid
    return lo


@njit(cache=True)
def _bbi_scan(x, z, w, inv_allow):  # pragma: no cover - compiled
    """Per station: the largest index, its bump height (signed), bump length; over all straightedges.

    ``inv_allow[m]`` is 1 / the allowable height at a bump length of m sample intervals.
    """
    n = z.size
    best = np.zeros(n)
    height = np.zeros(n)
    blen = np.zeros(n)
    ux = np.empty(w + 1)
    uz = np.empty(w + 1)
    ui = np.empty(w + 1, dtype=np.int64)
    lx = np.empty(w + 1)
    lz = np.empty(w + 1)
    li = np.empty(w + 1, dtype=np.int64)
    for i in range(n - 2):
        hu = 0
        hl = 0
        jmax = min(i + w, n - 1)
        for j in range(i + 2, jmax + 1):
            k = j - 1  # the newest interior point joins both hulls
            while hu >= 2 and (ux[hu - 1] - ux[hu - 2]) * (z[k] - uz[hu - 2]) - \
                    (uz[hu - 1] - uz[hu - 2]) * (x[k] - ux[hu - 2]) >= 0.0:
                hu -= 1
            ux[hu] = x[k]
            uz[hu] = z[k]
            ui[hu] = k
            hu += 1
            while hl >= 2 and (lx[hl - 1] - lx[hl - 2]) * (z[k] - lz[hl - 2]) - \
                    (lz[hl - 1] - lz[hl - 2]) * (x[k] - lx[hl - 2]) <= 0.0:
                hl -= 1
            lx[hl] = x[k]
            lz[hl] = z[k]
            li[hl] = k
            hl += 1
            s = (z[j] - z[i]) / (x[j] - x[i])
            a = _hull_extreme(ux, uz, hu, s, 1.0)
            ka = ui[a]
            up = z[ka] - (z[i] + s * (x[ka] - x[i]))        # above the chord: a bump
            b = _hull_extreme(lx, lz, hl, s, -1.0)
            kb = li[b]
            down = (z[i] + s * (x[kb] - x[i])) - z[kb]      # below the chord: a dip
            if up >= down:
                kk, dev = ka, up
            else:
                kk, dev = kb, -down
            if dev == 0.0:
                continue
            m = min(kk - i, j - kk)
            value = abs(dev) * inv_allow[m]
            if value > best[kk]:
                best[kk] = value
                height[kk] = dev
                blen[kk] = x[kk] - x[i] if kk - i <= j - kk else x[j] - x[kk]
    return best, height, blen


@dataclass(frozen=True)
class BBIResult:
    """The Boeing Bump Index of a profile.

    Attributes
    ----------
    x, index, bump_height, bump_length : numpy.ndarray
        Stations [m] and, per station, the largest index of the straightedges whose largest
        deviation lies there, that deviation [m] (positive above the straightedge: a bump;
        negative: a dip) and its bump length [m].
    interval : float
        Sample interval used [m].
    resampled : bool
        True when the profile was sampled or decimated to ``interval``.
    curve : BumpCurve
    """

    x: np.ndarray
    index: np.ndarray
    bump_height: np.ndarray
    bump_length: np.ndarray
    interval: float
    resampled: bool
    curve: BumpCurve

    @property
    def worst(self) -> int:
        """Index of the station with the largest BBI."""
        return int(np.argmax(self.index))

    def bumps(self, threshold: float) -> list:
        """The worst station of each bump with BBI >= ``threshold``, in station order.

        Stations at or above the threshold belong to one bump when the gap between them is at
        most the bump length of either (a bump's apex and the dips at its toes are one bump).
        """
        ks = np.flatnonzero(self.index >= threshold)
        out = []
        if ks.size == 0:
            return out
        groups = [[int(ks[0])]]
        for k in ks[1:]:
            last = groups[-1][-1]
            if self.x[k] - self.x[last] <= max(self.bump_length[k], self.bump_length[last]) * (1 + 1e-9):
                groups[-1].append(int(k))
            else:
                groups.append([int(k)])
        for g in groups:
            out.append(self._entry(g[int(np.argmax(self.index[g]))]))
        return out

    def _entry(self, k: int) -> dict:
        h, L = float(self.bump_height[k]), float(self.bump_length[k])
        return {"bbi": float(self.index[k]), "at_m": float(self.x[k]), "bump_height_m": h,
                "bump_length_m": L, "zone": self.curve.zone(abs(h), L)}

    def as_dict(self, threshold: float = 1.0) -> dict:
        """``{"max", "at_m", "bump_height_m", "bump_length_m", "zone", "bumps": [...], ...}``."""
        w = self._entry(self.worst)
        return {"max": w["bbi"], "at_m": w["at_m"], "bump_height_m": w["bump_height_m"],
                "bump_length_m": w["bump_length_m"], "zone": w["zone"], "threshold": float(threshold),
                "bumps": self.bumps(threshold), "interval_m": self.interval, "resampled": self.resampled,
                "curve_source": self.curve.source}


def bbi(x, z, curve: BumpCurve, *, interval: float | None = BBI_INTERVAL,
        max_length: float = BBI_MAX_LENGTH, own_samples: bool = True) -> BBIResult:
    """Boeing Bump Index of the profile ``(x, z)`` [m] against the limit ``curve``.

    Parameters
    ----------
    x, z : array_like
        Stations and elevations [m].
    curve : BumpCurve
    interval : float or None
        Largest sample interval [m] kept: an equally spaced profile sampled closer is decimated
        to every m-th point (m = floor(interval / dx)); None keeps every point.  An unequally
        spaced profile is sampled from its piecewise-linear surface at ``interval`` (0.25 m
        when None).
    max_length : float
        Longest straightedge [m].
    own_samples : bool
        False for a surface known between its vertices (vertex lists, features): sampled at
        ``interval`` (0.25 m when None) even when its vertices are equally spaced.
    """
    from .iri import TooShort, nominal_grid

    x = np.asarray(x, dtype=np.float64)
    z = np.asarray(z, dtype=np.float64)
    if x.size < 2 or not x[-1] > x[0]:
        raise ValueError("a Bump Index needs a profile over a length > 0")
    resampled = False
    step = (x[-1] - x[0]) / (x.size - 1)
    grid = nominal_grid(x) if own_samples else None
    if grid is not None:
        x = grid  # its own samples, at their constant-interval stations
    if grid is None:
        h = BBI_INTERVAL if interval is None else float(interval)
        n = max(int(np.ceil((x[-1] - x[0]) / h - 1e-9)), 2)
        grid = np.linspace(x[0], x[-1], n + 1)
        z = np.interp(grid, x, z)
        x = grid
        resampled, step = True, (x[-1] - x[0]) / n
    elif interval is not None:
        m = int(np.floor(interval / step * (1 + 1e-9)))
        if m > 1 and (x.size - 1) // m >= 2:  # decimation is for speed: never below 3 samples
            x, z = x[::m], z[::m]
            resampled, step = True, m * step
    if x.size < 3:
        raise TooShort(f"the profile is {x.size} sample{'s' if x.size != 1 else ''} at the {step:.4g}-m BBI "
                       "interval; a straightedge needs its two ends and a point between (3 samples)")
    dx = (x[-1] - x[0]) / (x.size - 1)
    if 2 * dx > max_length * (1 + 1e-9):
        raise TooShort(f"its samples are {dx:.4g} m apart: the shortest straightedge (2 intervals) would be longer "
                       f"than the longest ({max_length:g} m); a BBI needs samples at most {max_length / 2:g} m apart "
                       f"(the AC's survey: {BBI_INTERVAL:g} m)")
    w = min(max(int(np.floor(max_length / dx * (1 + 1e-9))), 2), x.size - 1)  # no longer than the profile
    inv_allow = 1.0 / curve.allowable(np.arange(w + 1) * dx)
    best, height, blen = _bbi_scan(np.ascontiguousarray(x), np.ascontiguousarray(z), w, inv_allow)
    return BBIResult(x, best, height, blen, float(dx), resampled, curve)
