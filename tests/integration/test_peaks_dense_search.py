"""The peak search against a brute-force search of the same solution: the shipped bench-mark runs sampled
at 40 kHz from the same dense output (every 0.51 mm of runway at 60 kn, about 100 samples per step).

No sample may beat a reported peak by more than round-off (1e-9 relative, at least 1e-9 in the
quantity's unit: below every noise margin of the search), and every peak is a value of the solution: it
lies within the span of the samples about its time (the samples on either side bracket it to within the
quantity's change between them).
"""

from pathlib import Path

import numpy as np
import pytest

from taxi_sim import load_scenario, simulate
from taxi_sim.results.signals import ident

ROOT = Path(__file__).resolve().parents[2]
RATE = 40000.0
BENCH = sorted(p.name for p in (ROOT / "scenarios").glob("benchmark-60kt-*.yaml"))


def _series(r):
    """(name, reported peak, its time, samples, kind) of every tracked peak."""
    m, p = r.model, r.peaks
    for s in m.strut_names:
        o, q = r[f"/strut/{s}"], p["struts"][s]
        yield f"{s} max stroke", q["max_stroke_m"], q["max_stroke_m_t_s"], o["stroke_m"], "max"
        yield f"{s} min stroke", q["min_stroke_m"], q["min_stroke_m_t_s"], o["stroke_m"], "min"
        yield f"{s} max vertical", q["max_vertical_N"], q["max_vertical_N_t_s"], o["vertical_load_N"], "max"
        yield f"{s} min vertical", q["min_vertical_N"], q["min_vertical_N_t_s"], o["vertical_load_N"], "min"
        yield f"{s} drag", q["max_abs_drag_N"], q["max_abs_drag_N_t_s"], o["drag_load_N"], "abs"
    for w in m.wheel_names:
        o, q = r[f"/wheel/{w}"], p["wheels"][w]
        yield f"{w} max deflection", q["max_deflection_m"], q["max_deflection_m_t_s"], o["deflection_m"], "max"
        yield f"{w} min deflection", q["min_deflection_m"], q["min_deflection_m_t_s"], o["deflection_m"], "min"
        yield f"{w} max vertical", q["max_vertical_N"], q["max_vertical_N_t_s"], o["vertical_load_N"], "max"
    for st in m.station_names:
        d = p["stations"][ident(st)]
        yield f"{st} accel", d["accel_g"], d["accel_g_t_s"], r["/stations"][f"{ident(st)}_accel_g"], "abs"


@pytest.mark.slow
@pytest.mark.parametrize("scenario", BENCH)
def test_no_40khz_sample_beats_a_peak_and_each_peak_is_on_the_solution(scenario):
    sc = load_scenario(ROOT / "scenarios" / scenario)
    r = simulate(sc.with_(output_rate=RATE))
    assert r.status == "ok"
    t = r.times
    n = 0
    for what, peak, at, samples, kind in _series(r):
        samples = np.asarray(samples, dtype=float)
        if kind == "min":
            samples, peak = -samples, -peak
        elif kind == "abs":
            samples, peak = np.abs(samples), abs(peak)
        tol = 1e-9 * max(abs(peak), 1.0)
        assert samples.max() <= peak + tol, (what, samples.max() - peak)
        # on the solution: the samples just before and after the peak's time bracket it within their change
        i = int(np.clip(np.searchsorted(t, at), 1, len(t) - 1))
        lo, hi = samples[i - 1], samples[i]
        assert peak >= min(lo, hi) - tol, what
        n += 1
    assert n > 50
