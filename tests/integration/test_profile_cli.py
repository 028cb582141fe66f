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
