"""Roughness indices of a runway profile: the International Roughness Index and the straightedge.

IRI (Sayers, Gillespie and Paterson, "Guidelines for Conducting and Calibrating
Road Roughness Measurements", World Bank Technical Paper 46, 1986; ASTM E1926):
the "golden car" quarter-car model, per unit sprung mass

    zs'' = -k2 (zs - zu) - c (zs' - zu')
    mu zu'' = k2 (zs - zu) + c (zs' - zu') - k1 (zu - y)

with k1 = 653 s^-2, k2 = 63.3 s^-2, c = 6.0 s^-1, mu = 0.15, driven at
80 km/h by the profile smoothed with a 250-mm moving average.  The IRI is the
average rectified slope of the suspension, mean |zs' - zu'| / V, in m/km.  The
model starts from the 11-m lead-in: zs = zu = the first smoothed elevation,
both velocities V times the profile's mean slope over the first 11 m.  Each
sample interval is stepped exactly with the state-transition matrix (the
matrix exponential of the model with the input varying linearly between
samples, as the piecewise-linear profile does).

Straightedge (ICAO Annex 14: no deviation over 3 mm under a 3-m straightedge on
new pavement): a straightedge of length L laid on the surface anywhere rests on
the profile's upper convex hull over its span; the deviation is the largest
gap between the straightedge and the surface.  The figure is the largest
deviation over all positions, with the station of that gap.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit
from scipy.linalg import expm

#: Golden-car parameters per unit sprung mass (World Bank TP 46): tire k1 [1/s^2], suspension k2
#: [1/s^2], damping c [1/s], unsprung-to-sprung mass ratio mu.
K1, K2, C, MU = 653.0, 63.3, 6.0, 0.15
#: Simulated speed [m/s] (80 km/h).
IRI_SPEED = 80.0 / 3.6
#: Base of the moving average applied to the profile [m].
IRI_BASE = 0.25
#: Lead-in length setting the initial state [m].
IRI_LEAD_IN = 11.0
#: Default sample interval [m] on which a profile is evaluated.
IRI_DX = 0.05
#: ICAO Annex 14 straightedge length [m] and its limit for new pavement [m].
STRAIGHTEDGE_LENGTH = 3.0
STRAIGHTEDGE_LIMIT = 0.003
#: Grid points per straightedge length (at least).
STRAIGHTEDGE_POINTS = 100


def quarter_car_matrices():
    """State matrix A and input vector B of the golden car, state (zs, zs', zu, zu'), input y."""
    a = np.array([[0.0, 1.0, 0.0, 0.0],
                  [-K2, -C, K2, C],
                  [0.0, 0.0, 0.0, 1.0],
                  [K2 / MU, C / MU, -(K1 + K2) / MU, -C / MU]])
    b = np.array([0.0, 0.0, 0.0, K1 / MU])
    return a, b


def transition(dt: float):
    """(Phi, G0, G1): x_{k+1} = Phi x_k + G0 y_k + G1 (y_{k+1} - y_k) / dt for y linear over the step."""
    a, b = quarter_car_matrices()
    aug = np.zeros((6, 6))
    aug[:4, :4] = a
    aug[:4, 4] = b        # input y is the 5th state ...
    aug[4, 5] = 1.0       # ... whose rate, the 6th, is constant over the step
    e = expm(aug * dt)
    return e[:4, :4].copy(), e[:4, 4].copy(), e[:4, 5].copy()


@njit(cache=True)
def _rectified_slope(y, phi, g0, g1, dt, x0, speed):  # pragma: no cover - compiled
    """|zs' - zu'| / V at every sample of the smoothed profile ``y``."""
    n = y.size
    out = np.empty(n)
    x = x0.copy()
    out[0] = abs(x[1] - x[3]) / speed
    for k in range(n - 1):
        rate = (y[k + 1] - y[k]) / dt
        nx = np.empty(4)
        for i in range(4):
            s = g0[i] * y[k] + g1[i] * rate
            for j in range(4):
                s += phi[i, j] * x[j]
            nx[i] = s
        x = nx
        out[k + 1] = abs(x[1] - x[3]) / speed
    return out


def moving_average(z: np.ndarray, dx: float, base: float = IRI_BASE) -> np.ndarray:
    """The ``base``-long moving average of samples ``z`` spaced ``dx`` (``round(base / dx)`` samples)."""
    k = max(int(round(base / dx)), 1)
    c = np.concatenate(([0.0], np.cumsum(z)))
    return (c[k:] - c[:-k]) / k


@dataclass(frozen=True)
class IRIResult:
    """IRI of a profile: whole and per segment (m/km), and the sampled rectified slope."""

    iri_m_per_km: float
    segments: list
    x: np.ndarray
    rectified_slope: np.ndarray


def iri(x, z, *, segment: float | None = None, dx: float = IRI_DX, start: float | None = None,
        end: float | None = None) -> IRIResult:
    """International Roughness Index of the piecewise-linear profile ``(x, z)`` [m].

    Parameters
    ----------
    x, z : array_like
        Profile vertices [m] (level beyond the ends).
    segment : float, optional
        Segment length [m] for the per-segment IRI (the last segment may be shorter).
    dx : float
        Sample interval [m].
    start, end : float, optional
        Stretch analysed (default: the profile's first to last vertex).

    Returns
    -------
    IRIResult
        ``segments`` is a list of ``{"start_m", "end_m", "iri_m_per_km"}``.
    """
    x = np.asarray(x, dtype=np.float64)
    z = np.asarray(z, dtype=np.float64)
    a = float(x[0] if start is None else start)
    b = float(x[-1] if end is None else end)
    if not b - a > 2 * dx:
        raise ValueError(f"the stretch [{a:g}, {b:g}] m is too short for an IRI")
    n = int(round((b - a) / dx))
    step = (b - a) / n
    grid = a + np.arange(n + 1) * step
    ys = moving_average(np.interp(grid, x, z), step)  # np.interp clamps: level beyond the ends
    xs = grid[:ys.size]
    lead = min(int(round(IRI_LEAD_IN / step)), ys.size - 1)
    slope0 = (ys[lead] - ys[0]) / (lead * step) if lead > 0 else 0.0
    x0 = np.array([ys[0], IRI_SPEED * slope0, ys[0], IRI_SPEED * slope0])
    dt = step / IRI_SPEED
    phi, g0, g1 = transition(dt)
    rs = _rectified_slope(np.ascontiguousarray(ys), phi, g0, g1, dt, x0, IRI_SPEED)
    whole = 1000.0 * float(np.mean(rs[1:]))
    segments = []
    if segment:
        edges = np.arange(a, b, segment)
        for s0 in edges:
            s1 = min(s0 + segment, b)
            sel = (xs > s0) & (xs <= s1)
            if sel.any():
                segments.append({"start_m": float(s0), "end_m": float(s1),
                                 "iri_m_per_km": 1000.0 * float(np.mean(rs[sel]))})
    return IRIResult(whole, segments, xs, rs)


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
        the stretch are added to the grid, so faces and corners are exact.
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
    u = np.linspace(a, b, int(np.ceil((b - a) / h)) + 1)
    inner = x[(x > a) & (x < b)]
    if inner.size:
        u = np.union1d(u, inner)
    zu = np.interp(u, x, z)
    # each window: the grid points within one length of its start (shorter at the stretch's end)
    ends = np.searchsorted(u, u + length * (1 + 1e-12), side="right") - 1
    best, j = _straightedge(u, zu, ends)
    return StraightedgeResult(float(length), float(best), float(u[j]))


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
            s = (z[b] - z[a]) / (u[b] - u[a])
            for j in range(a + 1, b):
                gap = z[a] + s * (u[j] - u[a]) - z[j]
                if gap > best:
                    best, where = gap, j
    return best, where


def profile_report(profile, *, segment: float | None = 100.0, straightedge_length: float = STRAIGHTEDGE_LENGTH):
    """The JSON-ready roughness figures of one profile (``taxi-sim profile --json``).

    Returns
    -------
    dict
        ``{"iri_m_per_km", "segments": [{"start_m", "end_m", "iri_m_per_km"}],
        "straightedge": {"length_m", "max_deviation_m", "at_m"}}``.
    """
    x, z = profile.x, profile.z
    a, b = float(x[0]), float(x[-1])
    if b - a < 2 * IRI_LEAD_IN:  # a short feature: level ground around it
        mid = 0.5 * (a + b)
        a, b = min(a, mid - 50.0), max(b, mid + 50.0)
    r = iri(x, z, segment=segment, start=a, end=b)
    se = straightedge(x, z, straightedge_length)
    return {"iri_m_per_km": r.iri_m_per_km, "segments": r.segments, "straightedge": se.as_dict()}
