"""The International Roughness Index as ASTM E1926 and World Bank Technical Paper 46 compute it.

Sayers, Gillespie and Paterson, "Guidelines for Conducting and Calibrating Road Roughness
Measurements", World Bank Technical Paper 46 (TP 46), 1986, section 3 and its program listing;
ASTM E1926-08 (R2021), section 7 and appendix X2.  The "golden car" per unit sprung mass

    zs'' = -k2 (zs - zu) - c (zs' - zu')
    mu zu'' = k2 (zs - zu) + c (zs' - zu') - k1 (zu - y)

with k1 = 653 s^-2, k2 = 63.3 s^-2, c = 6.0 s^-1, mu = 0.15, runs at V = 80 km/h.  Its states are
carried as slopes, Z = d(zs, zs', zu, zu')/dX (X the distance), so the input is the profile's
slope, constant over each sample interval of a profile that is linear between samples: the
interval is then stepped exactly, Z <- ST Z + PR s with ST = exp(A dX / V) and
PR = A^-1 (ST - I) B (TP 46's state-transition coefficients; those it prints for 0.25 m are a
test).  The rectified slope of an interval is |Z1 - Z3|; the IRI of a stretch is the mean of
the rectified slopes of its intervals, in m/km.

- The profile's own samples are used: no resampling of an equally spaced profile.
- The 250-mm moving average is applied only when the sample interval dX is shorter than
  250 mm: over k = max(1, int(0.25 / dX + 0.5)) intervals (TP 46's rounding), as the slope
  (y[i + k] - y[i]) / (k dX) of the k intervals, which is the slope of the moving average.  It is
  centred: the smoothed slope over [x_i, x_{i+k}] drives the interval at its middle; the
  intervals within (k - 1) dX / 2 of either end have no full window and are not counted.
- Initial state (the 11-m lead-in, TP 46): Z1 = Z3 = the profile's mean slope over its first 11 m
  (the whole profile when shorter), Z2 = Z4 = 0.
- The stretch analysed is exactly the measured length; segments are laid from the first sample
  and the last one ends at the last sample (shorter than the others when the length is not a
  multiple; a profile shorter than one segment gives one segment of its own length).  The car
  runs continuously through all segments.
- Stations written rounded (every one within 5 % of an interval of its constant-interval grid,
  :func:`nominal_grid`) are that grid: the profile is equally spaced.
- Unequal spacing: E1926 (section 7.1) and TP 46 compute from elevations at a constant
  interval.  A profile whose intervals differ (a vertex list, a feature, a rod-and-level survey
  with uneven stations, a vertical face) is sampled at a constant interval from its
  piecewise-linear surface (``irregular_dx``, 50 mm by default, so the moving average applies);
  :attr:`IRIResult.resampled` says so.  So is a profile of vertices and features (its surface is
  known between the vertices: ``own_samples=False``), however its vertices are spaced.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from ..kernels import njit

#: Golden-car parameters per unit sprung mass (TP 46; E1926 section 7.2): tire k1 [1/s^2],
#: suspension k2 [1/s^2], damping c [1/s], unsprung-to-sprung mass ratio mu.
K1, K2, C, MU = 653.0, 63.3, 6.0, 0.15
#: Simulated speed [m/s] (80 km/h).
IRI_SPEED = 80.0 / 3.6
#: Base of the moving average [m] applied to profiles sampled closer than this.
IRI_BASE = 0.25
#: Lead-in length setting the initial state [m].
IRI_LEAD_IN = 11.0
#: Constant interval [m] at which an unequally spaced profile is sampled.
IRI_IRREGULAR_DX = 0.05
#: Intervals equal within this fraction of their median count as a constant interval.
EQUAL_SPACING_RTOL = 1e-6
#: Stations within this fraction of an interval of their constant-interval grid are on it (written rounded).
STATION_TOLERANCE = 0.05


class TooShort(ValueError):
    """A profile too short for the index asked of it (the message says why, for people)."""


def quarter_car_matrices():
    """State matrix A and input vector B of the golden car, state (zs, zs', zu, zu'), input y."""
    a = np.array([[0.0, 1.0, 0.0, 0.0],
                  [-K2, -C, K2, C],
                  [0.0, 0.0, 0.0, 1.0],
                  [K2 / MU, C / MU, -(K1 + K2) / MU, -C / MU]])
    b = np.array([0.0, 0.0, 0.0, K1 / MU])
    return a, b


def transition(dx: float):
    """TP 46's state-transition coefficients (ST, PR) for the sample interval ``dx`` [m].

    ``ST = exp(A dx / V)``, ``PR = A^-1 (ST - I) B``: one interval of constant input slope.
    """
    from scipy.linalg import expm  # here: importing scipy.linalg costs 0.1-0.2 s

    a, b = quarter_car_matrices()
    st = expm(a * (dx / IRI_SPEED))
    pr = np.linalg.solve(a, (st - np.eye(4)) @ b)
    return st, pr


def moving_average_count(dx: float) -> int:
    """Intervals k spanned by the 250-mm moving average at sample interval ``dx`` (1: none)."""
    if dx >= IRI_BASE * (1.0 - EQUAL_SPACING_RTOL):
        return 1
    return max(1, int(IRI_BASE / dx + 0.5))


@njit(cache=True)
def _rectified(slope, st, pr, z0):  # pragma: no cover - compiled
    """|Z1 - Z3| after each interval driven by ``slope``, from the state ``z0``."""
    n = slope.size
    out = np.empty(n)
    z = z0.copy()
    nz = np.empty(4)
    for k in range(n):
        for i in range(4):
            s = pr[i] * slope[k]
            for j in range(4):
                s += st[i, j] * z[j]
            nz[i] = s
        for i in range(4):
            z[i] = nz[i]
        out[k] = abs(z[0] - z[2])
    return out


@dataclass(frozen=True)
class IRIResult:
    """IRI of a profile (m/km), per segment, and what was computed on.

    Attributes
    ----------
    iri_m_per_km : float
        Whole measured length.
    segments : list of dict
        ``{"start_m", "end_m", "iri_m_per_km"}``.
    x : numpy.ndarray
        Middle of each counted interval [m].
    rectified_slope : numpy.ndarray
        Rectified slope of each counted interval [m/m].
    dx : float
        Sample interval used [m].
    moving_average : int
        Intervals in the moving average (1: none applied).
    resampled : bool
        True when the profile's spacing was unequal and it was sampled at ``dx``.
    """

    iri_m_per_km: float
    segments: list
    x: np.ndarray
    rectified_slope: np.ndarray
    dx: float = 0.0
    moving_average: int = 1
    resampled: bool = False


def nominal_grid(x):
    """The constant-interval grid ``x0 + i (xN - x0) / N`` of the stations ``x`` when they are equally
    spaced, else None.

    Equally spaced: every interval equal within :data:`EQUAL_SPACING_RTOL`, or every station within
    :data:`STATION_TOLERANCE` of an interval from its place on the grid, as a profiler's constant
    interval written rounded leaves them (0.0762-m samples written to the millimetre sit up to
    0.5 mm, 0.7 % of an interval, off the grid; the error does not add up along the profile, as
    an uneven survey's does).  The samples are then taken at the grid.
    """
    x = np.asarray(x, dtype=np.float64)
    d = np.diff(x)
    if d.size == 0 or not x[-1] > x[0] or np.any(d <= 0):
        return None
    h = float(np.median(d))
    if np.all(np.abs(d - h) <= EQUAL_SPACING_RTOL * h):
        return x
    grid = x[0] + (x[-1] - x[0]) * np.arange(x.size) / (x.size - 1)
    if np.all(np.abs(x - grid) <= STATION_TOLERANCE * (x[-1] - x[0]) / (x.size - 1)):
        return grid
    return None


def equally_spaced(x) -> bool:
    """True when the stations ``x`` are equally spaced (:func:`nominal_grid`)."""
    return nominal_grid(x) is not None


def iri(x, z, *, segment: float | None = None, irregular_dx: float = IRI_IRREGULAR_DX,
        own_samples: bool = True) -> IRIResult:
    """International Roughness Index of the profile sampled at ``(x, z)`` [m] (E1926, TP 46).

    Parameters
    ----------
    x, z : array_like
        Stations and elevations [m], ``x`` non-decreasing.
    segment : float, optional
        Segment length [m] for the per-segment IRI.
    irregular_dx : float
        Constant interval [m] at which an unequally spaced profile is sampled.
    own_samples : bool
        False for a surface known between its vertices (a vertex list, features): it is then
        sampled every ``irregular_dx`` even when its vertices are equally spaced.

    Returns
    -------
    IRIResult
    """
    x = np.asarray(x, dtype=np.float64)
    z = np.asarray(z, dtype=np.float64)
    if x.size < 2 or not x[-1] > x[0]:
        raise ValueError("an IRI needs a profile of at least two samples over a length > 0")
    a, b = float(x[0]), float(x[-1])
    grid = nominal_grid(x) if own_samples else None
    resampled = grid is None
    if not resampled:
        x = grid  # its own samples, at their constant-interval stations
    else:
        if not irregular_dx > 0:
            raise ValueError(f"irregular_dx must be > 0, got {irregular_dx!r}")
        n = max(int(np.ceil((b - a) / irregular_dx - 1e-9)), 1)
        grid = a + (b - a) * np.arange(n + 1) / n
        # a vertical face: the surface after it (right-continuous), as the profile is read
        y = np.interp(grid, x, z)
        x, z = grid, y
    dx = (b - a) / (x.size - 1)
    k = moving_average_count(dx)
    if x.size - 1 < k:
        raise TooShort(f"the profile ({b - a:.4g} m) is shorter than the {k * dx:.4g}-m moving average its "
                       f"{dx * 1e3:.4g}-mm samples need; an IRI needs at least {IRI_BASE:g} m of profile")
    slope = (z[k:] - z[:-k]) / (k * dx)                 # smoothed slope of intervals [x_i, x_i+k]
    mid = x[:-k] + 0.5 * k * dx                         # ... centred: the interval at its middle
    lead = max(1, min(int(round(IRI_LEAD_IN / dx)), x.size - 1))
    s0 = (z[lead] - z[0]) / (lead * dx)
    z0 = np.array([s0, 0.0, s0, 0.0])
    st, pr = transition(dx)
    rs = _rectified(np.ascontiguousarray(slope), st, pr, z0)
    whole = 1000.0 * float(np.mean(rs))
    segments = []
    if segment:
        count = max(int(np.ceil((b - a) / segment - 1e-9)), 1)
        edges = [a + i * segment for i in range(count)] + [b]
        pending = None  # the start of a leading segment with no whole interval in it
        for i in range(count):
            start = edges[i] if pending is None else pending
            sel = (mid >= start) & ((mid < edges[i + 1]) if i < count - 1 else True)
            if not sel.any():  # no whole interval in it (shorter than the moving average): joins the one before
                if not segments:
                    pending = start
                else:
                    segments[-1]["end_m"] = float(edges[i + 1])
                    sel = (mid >= segments[-1]["start_m"]) & (mid < edges[i + 1] if i < count - 1 else True)
                    segments[-1]["iri_m_per_km"] = 1000.0 * float(np.mean(rs[sel]))
                continue
            pending = None
            segments.append({"start_m": float(start), "end_m": float(edges[i + 1]),
                             "iri_m_per_km": 1000.0 * float(np.mean(rs[sel]))})
    return IRIResult(whole, segments, mid, rs, float(dx), int(k), bool(resampled))
