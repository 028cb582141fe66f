"""`taxi-sim benchmark` end to end on a short duration (not timed)."""

import json

from taxi_sim.cli import main

PROFILES = {"ramp-4ft-3in", "spalls-pair-2ft-2.5in", "spalls-six-2ft-2in"}


def test_benchmark_json_has_the_promised_shape(tmp_path, capsys):
    out = tmp_path / "b.json"
    md = tmp_path / "b.md"
    code = main(["benchmark", "--repeat", "2", "--duration", "0.4 s", "--json", str(out), "--markdown", str(md),
                 "--plots", str(tmp_path / "figs"), "--quiet"])
    text = capsys.readouterr().out
    assert code == 0
    report = json.loads(out.read_text())
    assert set(report) >= {"cases", "ratios", "machine"}
    assert len(report["cases"]) == 6
    assert {c["profile"] for c in report["cases"]} == PROFILES
    for c in report["cases"]:
        assert c["tire_model"] in ("pneumatic", "spring")
        assert c["sim_s"] == 0.4
        assert c["cpu_s"] > 0 and len(c["cpu_s_runs"]) == 2
        assert c["steps"] > 0 and c["rhs_evaluations"] >= 6 * c["steps"]
        assert c["tire_calls"] == 14 * c["rhs_evaluations"]
        assert {"pilot_accel_g", "cg_accel_g", "struts"} <= set(c["peaks"])
        assert set(c["peaks"]["struts"]) >= {"nose", "main-left-1", "main-right-3"}
        for s in c["peaks"]["struts"].values():
            assert s["max_vertical_N"] > 0 and s["max_abs_drag_N"] >= 0
    assert set(report["ratios"]) == PROFILES
    for prof, ratio in report["ratios"].items():
        pn = next(c for c in report["cases"] if c["profile"] == prof and c["tire_model"] == "pneumatic")
        sp = next(c for c in report["cases"] if c["profile"] == prof and c["tire_model"] == "spring")
        assert ratio == pn["cpu_s"] / sp["cpu_s"]
    assert report["machine"]["cpu_count"] >= 1
    assert "pneumatic / spring" in text and "ramp-4ft-3in" in text
    assert "| ramp-4ft-3in | pneumatic |" in md.read_text()
    figs = tmp_path / "figs"
    assert (figs / "cpu-time.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_benchmark_bad_options(capsys, tmp_path):
    assert main(["benchmark", "--repeat", "0"]) == 2
    assert "--repeat" in capsys.readouterr().err
    assert main(["benchmark", "--scenarios", str(tmp_path)]) == 2
    assert "--scenarios" in capsys.readouterr().err
