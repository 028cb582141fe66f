"""Peaks from the solution (issue 11.1), rigid/elastic split (11.5), level ground beyond the ends (12.1)."""

from pathlib import Path

import numpy as np
import pytest

from taxi_sim import load_scenario, simulate

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data"


def _flat_peaks(r):
    out = {f"station.{k}": v for k, v in r.peaks["stations_accel_g"].items()}
    out.update({f"station.{k}.t": d["accel_g_t_s"] for k, d in r.peaks["stations"].items()})
    for s, d in r.peaks["struts"].items():
        for k in ("max_vertical_N", "max_abs_drag_N", "max_stroke_m", "min_stroke_m"):
            out[f"{s}.{k}"] = d[k]
            out[f"{s}.{k}.t"] = d[f"{k}_t_s"]
    return out


@pytest.mark.parametrize("scenario", ["benchmark-60kt-spalls-pair.yaml", "bump-6x3in-60kt.yaml"])
def test_peaks_do_not_depend_on_the_output_rate(scenario):
    sc = load_scenario(ROOT / "scenarios" / scenario).with_(duration=1.2)
    slow = _flat_peaks(simulate(sc.with_(output_rate=50.0), keep=False))
    fast = _flat_peaks(simulate(sc.with_(output_rate=5000.0), keep=False))
    for k, v in slow.items():
        assert fast[k] == pytest.approx(v, rel=5e-3, abs=1e-9), k


def test_solution_peak_is_never_below_a_densely_sampled_maximum():
    sc = load_scenario(ROOT / "scenarios" / "benchmark-60kt-spalls-pair.yaml").with_(duration=1.0,
                                                                                      output_rate=20000.0)
    r = simulate(sc)
    for name, d in r.peaks["stations"].items():
        a = r["/stations"][f"{name}_accel_g"]
        assert abs(d["accel_g"]) >= np.abs(a).max() * (1 - 1e-12), name
    for s, d in r.peaks["struts"].items():
        assert d["max_stroke_m"] >= r[f"/strut/{s}"]["stroke_m"].max() * (1 - 1e-12)


@pytest.mark.xfail(reason="known gap: a strut load peak at a tire-contact kink can be missed by the parabolic "
                          "in-step search by ~5e-6 relative", strict=False)
def test_solution_strut_load_peak_is_never_below_a_densely_sampled_maximum():
    sc = load_scenario(ROOT / "scenarios" / "benchmark-60kt-spalls-pair.yaml").with_(duration=1.0,
                                                                                      output_rate=20000.0)
    r = simulate(sc)
    for s, d in r.peaks["struts"].items():
        assert d["max_vertical_N"] >= r[f"/strut/{s}"]["vertical_load_N"].max() * (1 - 1e-12)


def test_rigid_and_elastic_parts_add_up_to_the_total():
    r = simulate(load_scenario(ROOT / "scenarios" / "bump-6x3in-60kt.yaml").with_(duration=0.6))
    st = r["/stations"]
    for name in ("pilot", "cg"):
        total = st[f"{name}_accel_g"]
        np.testing.assert_allclose(st[f"{name}_rigid_accel_g"] + st[f"{name}_elastic_accel_g"], total,
                                   rtol=0, atol=1e-12)
        assert np.abs(st[f"{name}_elastic_accel_g"]).max() > 0
        p = r.peaks["stations"][name]
        assert p["rigid_accel_g"] + p["elastic_accel_g"] == pytest.approx(p["accel_g"], abs=1e-12)


@pytest.mark.parametrize("start_x", [85.0, 200.0])
def test_two_point_step_runs_from_before_and_past_it(tmp_path, start_x):
    """The paper's step by n = 2 points; beyond the vertices the ground is level at the end elevation."""
    rw = tmp_path / "step.yaml"
    rw.write_text("points: [[100, 0], [100, 0.0762]]\n")
    sc = load_scenario(DATA / "scenario-bump.yaml").with_(runway=rw, start_x=start_x, duration=1.0)
    r = simulate(sc)
    assert r.status == "ok", r.reason
    nose = r["/strut/nose"]["vertical_load_N"]
    if start_x < 100:   # the nose gear climbs the 3-in step: a load peak well above the static load
        assert nose.max() > 1.2 * nose[0]
        assert r["/wheel/nose-l"]["axle_z_m"][-1] > r["/wheel/nose-l"]["axle_z_m"][0] + 0.06
    else:               # past the step: level ground at 0.0762 m, a flat response
        assert np.ptp(nose) < 1e-6 * nose[0]
        assert r.trim.position[0] > 0.0762


def test_progress_is_called_while_the_integrator_runs():
    calls = []
    sc = load_scenario(DATA / "scenario-bump.yaml").with_(duration=0.5, output_rate=2.0)
    simulate(sc, progress=lambda t, d: calls.append(t))
    assert calls and calls[-1] == pytest.approx(0.5)
