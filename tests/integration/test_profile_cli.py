"""`taxi-sim profile`: printed figures, the JSON shape, the plot, tracks, errors."""

from __future__ import annotations

import json
from pathlib import Path

from clitools import assert_one_line_error, run_cli

ROOT = Path(__file__).resolve().parents[2]
KEYS = {"iri_m_per_km", "segments", "straightedge"}


def test_profile_json_of_a_one_track_runway(capsys, tmp_path):
    out = tmp_path / "p.json"
    rc, text, err = run_cli(capsys, "profile", ROOT / "runways" / "measured-example.yaml", "--segment", "50 m",
                            "--json", out, "--plot", tmp_path / "p.png")
    assert rc == 0, err
    data = json.loads(out.read_text())
    assert set(data) == KEYS
    assert set(data["straightedge"]) == {"length_m", "max_deviation_m", "at_m"}
    assert data["straightedge"]["length_m"] == 3.0
    assert all(set(s) == {"start_m", "end_m", "iri_m_per_km"} for s in data["segments"])
    assert [s["end_m"] - s["start_m"] for s in data["segments"]][:3] == [50.0, 50.0, 50.0]
    assert (tmp_path / "p.png").stat().st_size > 1000
    assert "IRI" in text


def test_profile_json_of_a_three_track_runway(capsys, tmp_path):
    rc, text, err = run_cli(capsys, "profile", ROOT / "runways" / "measured-3track.yaml", "--straightedge",
                            "4 m", "--json", "-")
    assert rc == 0, err
    data = json.loads(text)
    assert set(data) == {"tracks"} and set(data["tracks"]) == {"nose", "left-main", "right-main"}
    for rep in data["tracks"].values():
        assert set(rep) == KEYS and rep["straightedge"]["length_m"] == 4.0
        assert 0.5 < rep["iri_m_per_km"] < 5.0
    # the 25-mm repair hump is under the left main track only
    left = data["tracks"]["left-main"]["segments"]
    assert max(s["iri_m_per_km"] for s in left if s["start_m"] == 1100.0) > \
        max(s["iri_m_per_km"] for s in data["tracks"]["right-main"]["segments"] if s["start_m"] == 1100.0)


def test_profile_refuses_bad_options(capsys, tmp_path):
    rc, out, err = run_cli(capsys, "profile", ROOT / "runways" / "flat.yaml", "--segment", "-5 m")
    assert_one_line_error(rc, out, err, "--segment")
    rc, out, err = run_cli(capsys, "profile", ROOT / "runways" / "flat.yaml", "--json",
                           ROOT / "runways" / "flat.yaml")
    assert_one_line_error(rc, out, err, "--json", "expected a JSON file")


def test_a_high_pass_filtered_profile_gives_one_warning_line(capsys, tmp_path):
    import numpy as np
    from scipy import signal

    from taxi_sim.runway import ISO8608_GD0, random_roughness

    p = random_roughness(0.0, 1000.0, ISO8608_GD0["C"], spacing=0.1, seed=3, band=(1e-3, 5.0))
    sos = signal.butter(4, (1 / 30) / (0.5 / 0.1), btype="highpass", output="sos")
    np.savetxt(tmp_path / "hp.csv", np.column_stack([p.x, signal.sosfiltfilt(sos, p.z)]), delimiter=",",
               header="x,z", comments="")
    (tmp_path / "hp.yaml").write_text("csv: hp.csv\n")
    for command in (["check", tmp_path / "hp.yaml"], ["profile", tmp_path / "hp.yaml"]):
        rc, out, err = run_cli(capsys, *command)
        assert rc == 0
        lines = [ln for ln in err.splitlines() if ln.strip()]
        assert len(lines) == 1 and lines[0].startswith("taxi-sim: warning: profile") and "high-pass" in lines[0]


def test_excursion_takes_a_track_by_name(capsys):
    args = ["excursion", ROOT / "aircraft" / "tires" / "c130-20.00-20.yaml", ROOT / "runways" / "measured-3track.yaml",
            "--axle-height", "1250 mm", "--from", "1150 m", "--to", "1151 m", "--step", "0.5 m"]
    rc, out, err = run_cli(capsys, *args, "--track", "left-main")
    assert rc == 0, err
    rc, out, err = run_cli(capsys, *args, "--track", "middle")
    assert_one_line_error(rc, out, err, "--track", "left-main")
