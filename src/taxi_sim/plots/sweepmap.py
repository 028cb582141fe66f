"""Speed x station maps of a sweep (``taxi-sim plot-sweep --map``): where along the runway, and at which
speed, the pilot station and the CG peak.

For a sweep over speeds on one runway, each case record (``OUT/cases/<id>.json``)
holds the envelope of the solution per runway-x bin of the nose gear
(``envelope``: station -> ``{"x_m": [bin edges], "peak_g": [largest |a| per bin]}``, or
``x_edges_m`` / ``peak_abs_g`` as the sweep writes them; computed by ``RunResult.envelope``).  The map colours each (station bin, speed)
cell by that peak; the criterion's contour is drawn and the largest cell marked:
the critical bump and the critical speed at a glance.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..units import display
from .meta import default_criterion_g
from .style import save

STATIONS = (("pilot", "Pilot station"), ("cg", "CG"))
#: Key pairs (bin edges, peaks) of an envelope: the contract's, and the sweep writer's.
ENVELOPE_KEYS = (("x_m", "peak_g"), ("x_edges_m", "peak_abs_g"))
KNOT = 0.514444444444


def read_envelopes(rows, cases_dir) -> list[tuple[dict, dict]]:
    """(row, envelope) of every ok case whose record has an envelope."""
    out = []
    for r in rows:
        if r.get("status") != "ok":
            continue
        path = Path(cases_dir) / f"{r['case_id']}.json"
        try:
            rec = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            continue
        env = rec.get("envelope") if isinstance(rec, dict) else None
        if isinstance(env, dict) and env:
            out.append((r, env))
    return out


def grid(pairs, station: str):
    """(x edges [m], speeds [m/s], peak |g| array (speeds x bins)) of one station, on common bins."""
    cases = []
    for r, e in pairs:
        s = e.get(station)
        if not isinstance(s, dict):
            continue
        x, g = (s.get(k) for k in next((ks for ks in ENVELOPE_KEYS if ks[0] in s), ENVELOPE_KEYS[0]))
        if x is not None and g is not None and len(x) >= 2 and len(g) == len(x) - 1:
            cases.append((float(r["speed_mps"]), np.asarray(x, dtype=float), np.asarray(g, dtype=float)))
    if not cases:
        return None
    width = min(float(np.median(np.diff(x))) for _, x, _ in cases)
    lo = min(float(x[0]) for _, x, _ in cases)
    hi = max(float(x[-1]) for _, x, _ in cases)
    edges = lo + width * np.arange(int(np.ceil((hi - lo) / width - 1e-9)) + 1)
    centres = 0.5 * (edges[1:] + edges[:-1])
    cases.sort(key=lambda c: c[0])
    peak = np.full((len(cases), centres.size), np.nan)
    for k, (_, x, g) in enumerate(cases):
        idx = np.searchsorted(x, centres, side="right") - 1
        ok = (idx >= 0) & (idx < g.size)
        peak[k, ok] = np.abs(g[idx[ok]])
    return edges, np.array([c[0] for c in cases]), peak


def _speed_edges(v):
    if v.size == 1:
        return np.array([v[0] - 0.5, v[0] + 0.5])
    mid = 0.5 * (v[1:] + v[:-1])
    return np.concatenate(([v[0] - (mid[0] - v[0])], mid, [v[-1] + (v[-1] - mid[-1])]))


def station_speed_map(rows, cases_dir, path, units: str = "us", title: str | None = None,
                      criterion: float | None = None) -> dict:
    """Draw the speed x station heat maps of the pilot station and the CG.

    Returns
    -------
    dict
        ``cases`` (cases drawn), per station the ``critical`` cell
        ``{"x_m", "speed_mps", "peak_g"}``.

    Raises
    ------
    InputError
        No case record holds an envelope.
    """
    import matplotlib.pyplot as plt

    pairs = read_envelopes(rows, cases_dir)
    if not pairs:
        raise InputError(f"no case record in {str(cases_dir)!r} holds an 'envelope' (peak acceleration per "
                         "runway-station bin); run the sweep with a taxi-sim that records it", key="--map")
    crit = default_criterion_g() if criterion is None else criterion
    x_unit, x_factor = display(units, "distance")
    v_unit, v_factor = display(units, "speed")
    fig, axes = plt.subplots(len(STATIONS), 1, figsize=(8.0, 3.0 * len(STATIONS)), sharex=True,
                             constrained_layout=True, squeeze=False)
    info: dict = {"cases": len(pairs)}
    for ax, (station, label) in zip(axes[:, 0], STATIONS):
        g = grid(pairs, station)
        if g is None:
            ax.text(0.5, 0.5, f"no {label} envelope", transform=ax.transAxes, ha="center", va="center")
            continue
        edges, speeds, peak = g
        mesh = ax.pcolormesh(edges * x_factor, _speed_edges(speeds) * v_factor, peak, cmap="magma_r",
                             shading="flat", vmin=0.0)
        fig.colorbar(mesh, ax=ax, label="peak |incremental acceleration| [g]", pad=0.01)
        centres = 0.5 * (edges[1:] + edges[:-1])
        if speeds.size > 1 and np.nanmax(peak) > crit:
            ax.contour(centres * x_factor, speeds * v_factor, np.nan_to_num(peak), levels=[crit],
                       colors="#1f4e9c", linewidths=1.0)
        k, j = np.unravel_index(int(np.nanargmax(peak)), peak.shape)
        ax.plot(centres[j] * x_factor, speeds[k] * v_factor, marker="o", mfc="none", mec="#1f4e9c", ms=11, mew=1.5)
        info[station] = {"x_m": float(centres[j]), "speed_mps": float(speeds[k]), "peak_g": float(peak[k, j])}
        ax.set_title(f"{label}: peak {peak[k, j]:.2f} g at station {centres[j] * x_factor:,.0f} {x_unit}, "
                     f"{speeds[k] * v_factor:.0f} {v_unit} (contour: {crit:g} g criterion)", fontsize=9.5,
                     loc="left")
        ax.set_ylabel(f"speed [{v_unit}]")
    axes[-1, 0].set_xlabel(f"nose-gear runway station [{x_unit}]")
    runways = sorted({str(r.get("runway", "")) for r, _ in pairs})
    fig.suptitle(title or f"Peak acceleration by runway station and speed: {', '.join(runways)}", fontsize=11)
    save(fig, path)
    return info
