"""Faults during a run stop it with the time and the component named; the outputs up to then are kept."""

from pathlib import Path

import pytest

from taxi_sim import load_scenario, read_mcap, simulate
from taxi_sim.sinks import McapSink

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data"


def runway(tmp_path, step_in):
    p = tmp_path / "step.yaml"
    p.write_text(f"length_unit: in\nextent: ['0 m', '500 m']\nfeatures:\n  - {{type: step, at: '100 m', height: {step_in}}}\n")
    return p


@pytest.mark.parametrize("integrator", ["compiled", "scipy"])
def test_a_wall_above_the_axle_stops_the_run(tmp_path, integrator):
    sc = load_scenario(DATA / "scenario-bump.yaml").with_(runway=runway(tmp_path, 40), output_rate=500.0)
    out = tmp_path / "wall.mcap"
    r = simulate(sc, sinks=[McapSink(out)], integrator=integrator)
    assert r.status == "failed"
    assert "surface is above the axle" in r.reason and "wheel nose-" in r.reason
    t_reach = (100.0 - sc.start_x - 0.7) / sc.speed  # the nose tire's leading edge reaches the wall
    assert r.fault.time == pytest.approx(t_reach, abs=0.02)
    m = read_mcap(out)
    assert m.status == "failed" and m.reason == r.reason
    assert m["/stations"]["t"][-1] <= r.fault.time + 1e-9


def test_a_wheel_far_off_the_ground_stops_the_run(tmp_path):
    sc = load_scenario(DATA / "scenario-bump.yaml").with_(runway=runway(tmp_path, -100), duration=1.5,
                                                          output_rate=500.0)
    r = simulate(sc)
    assert r.status == "failed"
    assert "wheel far off the ground" in r.reason and "t = " in r.reason
