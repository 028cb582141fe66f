"""The six bench-mark runs of 0.1 (3 profiles x 2 tire models) on a frozen copy of the 0.1 aircraft.

The numbers in tests/data/benchmark-reference-0.1.json were produced by
taxi-sim 0.1 (output at 1000 Hz, peaks the maxima of the output samples).
A refactor of the physics must leave the solution unchanged: where the start
state is the same to the last bit, the same accepted steps, the same
evaluations and the same sampled peaks to 1e-9; where rounding moved the
start state (ROUNDING), peaks closer to 0.1 than the solver's own accuracy.
"""

import json
from pathlib import Path

import numpy as np
import pytest

from taxi_sim import load_scenario, simulate
from taxi_sim.dynamics.stepper import CompiledStepper

DATA = Path(__file__).resolve().parents[1] / "data"
REFERENCE = json.loads((DATA / "benchmark-reference-0.1.json").read_text())
PROFILES = {"ramp": "benchmark-60kt-ramp.yaml", "spalls-pair": "benchmark-60kt-spalls-pair.yaml",
            "spalls-six": "benchmark-60kt-spalls-six.yaml"}


def _sampled_peaks(r):
    """Peaks of the output samples, in the shape of the 0.1 reference."""
    st = r["/stations"]
    stations = {}
    for name in r.model.station_names:
        a = st[f"{name.replace('-', '_')}_accel_g"]
        stations[name.replace("-", "_")] = float(a[np.argmax(np.abs(a))])
    struts = {}
    for s in r.model.strut_names:
        o = r[f"/strut/{s}"]
        struts[s] = {"max_vertical_N": o["vertical_load_N"].max(), "min_vertical_N": o["vertical_load_N"].min(),
                     "max_abs_drag_N": np.abs(o["drag_load_N"]).max(), "min_stroke_m": o["stroke_m"].min(),
                     "max_stroke_m": o["stroke_m"].max()}
    wheels = {w: {"max_vertical_N": r[f"/wheel/{w}"]["vertical_load_N"].max()} for w in r.model.wheel_names}
    return stations, struts, wheels


#: Cases that do not reproduce 0.1 to the last bits: the parked tire deflection and the spring
#: model's four-part fit now use the compiled tire kernel instead of the numpy forms, trim solves the
#: compiled forces, and the strut law computes its orifice coefficient per call: rounding-level
#: differences in the start state that the adaptive stepper turns into a few steps more or fewer
#: (measured: steps within 2.2 %).  For these the test below holds the refactor to the solver's own
#: accuracy instead of to the last bit (test_rounding_cases_stay_within_the_solvers_accuracy).
ROUNDING = {"ramp/spring", "spalls-pair/pneumatic", "spalls-pair/spring", "spalls-six/pneumatic",
            "spalls-six/spring"}


def _flat(stations, struts, wheels):
    out = {f"station {k}": v for k, v in stations.items()}
    out.update({f"strut {s} {k}": v for s, d in struts.items() for k, v in d.items()})
    out.update({f"wheel {w}": d["max_vertical_N"] for w, d in wheels.items()})
    return out


def _reference_flat(rp):
    stations = {k.replace("-", "_"): v for k, v in rp["stations_accel_g"].items()}
    struts = {s: {k: d[k] for k in ("max_vertical_N", "min_vertical_N", "max_abs_drag_N", "min_stroke_m",
                                    "max_stroke_m")} for s, d in rp["struts"].items()}
    return _flat(stations, struts, rp["wheels"])


@pytest.mark.parametrize("case", sorted(ROUNDING))
def test_rounding_cases_stay_within_the_solvers_accuracy(case):
    """The refactor moves the 0.1 answers by less than a tenfold looser tolerance moves them.

    The largest relative change of any sampled peak from the 0.1 reference must stay below the
    largest change the same code makes when rtol goes from 1e-6 to 1e-5: a change of the physics
    (a wrong sign, a 0.1 % error in a force) would move the peaks by 1e-3 or more.
    """
    profile, tire_model = case.split("/")
    sc = load_scenario(DATA / "benchmark-0.1" / PROFILES[profile])
    ref = _reference_flat(REFERENCE[case]["peaks"])
    r = simulate(sc, tire_model=tire_model)
    assert r.status == "ok" and r.stats["output_samples"] == REFERENCE[case]["stats"]["output_samples"]
    new = _flat(*_sampled_peaks(r))
    loose = _flat(*_sampled_peaks(simulate(sc.with_(rtol=10 * sc.rtol), tire_model=tire_model)))
    assert set(new) == set(ref)
    scale = {k: max(abs(ref[k]), 1e-9) for k in ref}
    refactor = max(abs(new[k] - ref[k]) / scale[k] for k in ref)
    tolerance = max(abs(loose[k] - new[k]) / scale[k] for k in ref)
    assert refactor < tolerance, (refactor, tolerance)
    assert refactor < 1e-3


@pytest.mark.parametrize("case", sorted(set(REFERENCE) - ROUNDING))
def test_benchmark_numbers_of_0_1_are_unchanged(case, monkeypatch):
    # 0.1 left the stick window's switches to the error control: its steps need the same
    # (tests/integration/test_window_events.py holds the located switches to the solver's accuracy)
    monkeypatch.setattr(CompiledStepper, "WINDOW_EVENTS", False)
    profile, tire_model = case.split("/")
    ref = REFERENCE[case]
    r = simulate(load_scenario(DATA / "benchmark-0.1" / PROFILES[profile]), tire_model=tire_model)
    assert r.status == "ok"
    assert r.stats["steps"] == ref["stats"]["steps"]
    assert r.stats["rhs_evaluations"] == ref["stats"]["rhs_evaluations"]
    assert r.stats["output_samples"] == ref["stats"]["output_samples"]
    stations, struts, wheels = _sampled_peaks(r)
    rp = ref["peaks"]
    for name, value in rp["stations_accel_g"].items():
        assert stations[name.replace("-", "_")] == pytest.approx(value, rel=1e-9), name
    for s, d in rp["struts"].items():
        for key in ("max_vertical_N", "min_vertical_N", "max_abs_drag_N", "min_stroke_m", "max_stroke_m"):
            assert struts[s][key] == pytest.approx(d[key], rel=1e-9), (s, key)
    for w, d in rp["wheels"].items():
        assert wheels[w]["max_vertical_N"] == pytest.approx(d["max_vertical_N"], rel=1e-9), w
    # the solution's peaks (every step end and in-step extrema) are never below the sampled ones
    for name, value in rp["stations_accel_g"].items():
        assert abs(r.peaks["stations"][name.replace("-", "_")]["accel_g"]) >= abs(value) * (1 - 1e-12)
    for s, d in rp["struts"].items():
        assert r.peaks["struts"][s]["max_vertical_N"] >= d["max_vertical_N"] * (1 - 1e-12)
        assert r.peaks["struts"][s]["max_abs_drag_N"] >= d["max_abs_drag_N"] * (1 - 1e-12)
        assert r.peaks["struts"][s]["max_stroke_m"] >= d["max_stroke_m"] * (1 - 1e-12)
        assert r.peaks["struts"][s]["min_stroke_m"] <= d["min_stroke_m"] * (1 + 1e-12)
