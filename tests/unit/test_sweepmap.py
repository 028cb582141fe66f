"""Speed x station heat map from sweep case records (``plot-sweep --map``)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from taxi_sim.errors import InputError
from taxi_sim.plots.sweepmap import grid, read_envelopes, station_speed_map


def records(tmp_path, speeds, width=5.0):
    """Case records whose envelopes peak at x = 100 m, most strongly at 30 m/s."""
    cases = tmp_path / "cases"
    cases.mkdir()
    rows = []
    for k, v in enumerate(speeds):
        edges = np.arange(0.0, 300.0 + width, width)
        mid = 0.5 * (edges[1:] + edges[:-1])
        env = {}
        for station, scale in (("pilot", 1.0), ("cg", 0.3)):
            env[station] = {"x_m": edges.tolist(),
                            "peak_g": (scale * np.exp(-((mid - 100.0) / 10.0) ** 2) * np.exp(-((v - 30.0) / 8.0) ** 2)
                                       + 0.01).tolist()}
        cid = f"c{k:02d}"
        (cases / f"{cid}.json").write_text(json.dumps({"row": {}, "envelope": env}))
        rows.append({"case_id": cid, "status": "ok", "speed_mps": v, "runway": "rwy", "tire_model": "pneumatic"})
    rows.append({"case_id": "failed", "status": "failed", "speed_mps": 99.0, "runway": "rwy"})
    return rows, cases


def test_map_finds_the_critical_bump_and_speed(tmp_path):
    rows, cases = records(tmp_path, [20.0, 25.0, 30.0, 35.0, 40.0])
    info = station_speed_map(rows, cases, tmp_path / "map.png")
    assert info["cases"] == 5 and (tmp_path / "map.png").stat().st_size > 1000
    assert info["pilot"]["speed_mps"] == 30.0 and abs(info["pilot"]["x_m"] - 100.0) <= 2.5
    bin_gain = np.exp(-(2.5 / 10.0) ** 2)  # the nearest bin centres are 2.5 m from the peak
    assert info["pilot"]["peak_g"] == pytest.approx(bin_gain + 0.01, rel=1e-12)
    assert info["cg"]["peak_g"] == pytest.approx(0.3 * bin_gain + 0.01, rel=1e-12)


def test_grid_puts_cases_on_common_bins(tmp_path):
    rows, cases = records(tmp_path, [40.0, 20.0])
    edges, speeds, peak = grid(read_envelopes(rows, cases), "pilot")
    assert list(speeds) == [20.0, 40.0] and peak.shape == (2, edges.size - 1)
    assert np.all(np.isfinite(peak))


def test_no_envelope_is_one_input_error(tmp_path):
    (tmp_path / "cases").mkdir()
    (tmp_path / "cases" / "a.json").write_text(json.dumps({"row": {}}))
    with pytest.raises(InputError, match="envelope"):
        station_speed_map([{"case_id": "a", "status": "ok", "speed_mps": 1.0}], tmp_path / "cases",
                          tmp_path / "m.png")
