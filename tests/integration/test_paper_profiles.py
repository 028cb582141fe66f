"""The paper's own profiles (a 2-point step, an 8-point spall pair) run as written, from any start.

The paper: "the elevation for x outside of the series [is] defined by the nearest z_i"; n = 2 for a
step bump and n = 8 for a pair of spalls.  The profile side has no ends (tests/unit/test_runway_tracks.py);
the driver has no start/end coverage check and the kernels take axles beyond the ends.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from taxi_sim import load_scenario, simulate

ROOT = Path(__file__).resolve().parents[2]
IN = 0.0254

@pytest.mark.parametrize("start_x", [60.0, 90.0, 123.11, 150.0])
def test_two_point_step_runs_from_any_start(start_x):
    sc = load_scenario(ROOT / "scenarios" / "paper-step-3in-60kt.yaml").with_(
        start_x=start_x, duration=0.5, output_rate=200.0)
    r = simulate(sc)
    assert r.ok, r.reason
    x_nose = sc.start_x + sc.speed * np.asarray(r.times)
    force = np.asarray(r["/strut/nose"]["force_N"])
    if x_nose[-1] < 100.0 or x_nose[0] > 100.0 + 30.0:
        # never reaches the step, or starts with every gear on the upper level: static throughout
        assert np.ptp(force) < 1e-3 * abs(force[0]) + 1.0
    elif x_nose[0] < 100.0 < x_nose[-1]:
        # the nose gear climbs the 3-in face during the run: its strut load jumps
        assert force.max() > 1.05 * force[0]


@pytest.mark.parametrize("start_x", [95.0, 300.0])
def test_eight_point_spall_pair_runs_from_any_start(start_x):
    sc = load_scenario(ROOT / "scenarios" / "paper-spalls-pair-60kt.yaml").with_(
        start_x=start_x, duration=0.4, output_rate=200.0)
    r = simulate(sc)
    assert r.ok, r.reason
