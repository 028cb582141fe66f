"""Steps that end where a strut's stroke rate enters the stick window (kernels.window) against the error control alone.

The same physics both ways: the located switches change how the stepper gets to the solution,
not the solution.  Reference: the same run with the switches left to the error control
(``CompiledStepper.WINDOW_EVENTS = False``, 0.1's stepping) at rtol 1e-9, a converged solution
independent of the event code.
"""

from pathlib import Path

import pytest

from taxi_sim import load_scenario, simulate
from taxi_sim.dynamics.stepper import CompiledStepper
from integration.test_benchmark_reference import _flat, _sampled_peaks

ROOT = Path(__file__).resolve().parents[2]


def _peaks(r):
    return _flat(*_sampled_peaks(r))


def _run(sc, tire_model, events, monkeypatch, rtol=None):
    monkeypatch.setattr(CompiledStepper, "WINDOW_EVENTS", events)
    if rtol is not None:
        sc = sc.with_(rtol=rtol, atol=sc.atol * rtol / sc.rtol)
    return simulate(sc, tire_model=tire_model)


@pytest.mark.parametrize("tire_model", ["pneumatic", "spring"])
def test_located_switches_stay_within_the_solvers_accuracy_and_save_evaluations(tire_model, monkeypatch):
    sc = load_scenario(ROOT / "scenarios" / "benchmark-60kt-ramp.yaml")
    located = _run(sc, tire_model, True, monkeypatch)
    plain = _run(sc, tire_model, False, monkeypatch)
    loose = _run(sc, tire_model, False, monkeypatch, rtol=10 * sc.rtol)
    converged = _peaks(_run(sc, tire_model, False, monkeypatch, rtol=1e-9))
    scale = {k: max(abs(v), 1e-9) for k, v in converged.items()}

    def err(r):
        p = _peaks(r)
        return max(abs(p[k] - converged[k]) / scale[k] for k in converged)

    # as close to the converged answer as the error control's own stepping at the same tolerance is to it,
    # within what a tenfold looser tolerance moves it
    assert err(located) < max(err(plain), err(loose))
    # and the point of it: fewer evaluations (measured: 28 % on the pneumatic ramp)
    assert located.stats["rhs_evaluations"] < 0.85 * plain.stats["rhs_evaluations"]


def test_located_and_plain_stepping_converge_to_the_same_solution(monkeypatch):
    sc = load_scenario(ROOT / "scenarios" / "benchmark-60kt-ramp.yaml")
    ra = _run(sc, "pneumatic", True, monkeypatch, rtol=1e-9)
    rb = _run(sc, "pneumatic", False, monkeypatch, rtol=1e-9)
    assert ra.stats["steps"] > 1500 and rb.stats["steps"] > 1500   # four times the steps of rtol 1e-6
    a, b = _peaks(ra), _peaks(rb)
    worst = max(abs(a[k] - b[k]) / max(abs(b[k]), 1e-9) for k in b)
    assert worst < 1e-6   # measured 1.3e-8 (the 0.1 aircraft's spring runs: 2.3e-7)
