"""`taxi-sim plot` end to end: figures from MCAP files written by `taxi-sim run`, and the Foxglove layout.

The runs are the test tricycle over the 6 x 3-in bump (pneumatic and spring, at 100 Hz), the
tricycle on a flat runway, a truncated copy (an unfinished run), a small hand-written failed
run, and the default transport on a flat runway for the Foxglove layout's message paths.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest

from taxi_sim import load_scenario, read_mcap, simulate
from taxi_sim.cli import main
from taxi_sim.mcap_io import McapWriter
from taxi_sim.plots.labels import field_unit
from taxi_sim.plots.runs import as_history
from taxi_sim.plots.timehistory import plot_runs
from taxi_sim.results.sinks import McapSink

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data"
LAYOUT = ROOT / "docs" / "foxglove-layout.json"

PNG = b"\x89PNG\r\n\x1a\n"
PDF = b"%PDF-"


# ---------------------------------------------------------------- runs (made once)
@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """MCAP files written by `taxi-sim run`: bump pneumatic, bump spring, flat."""
    d = tmp_path_factory.mktemp("runs")
    paths = {"pneumatic": d / "bump-pneumatic.mcap", "spring": d / "bump-spring.mcap"}
    for model, out in paths.items():
        rc = main(["run", str(DATA / "scenario-bump.yaml"), "--rate", "100 Hz", "--tire-model", model,
                   "--quiet", "-o", str(out)])
        assert rc == 0 and out.exists()
    flat = d / "flat.mcap"
    rc = main(["run", str(DATA / "scenario-flat.yaml"), "--rate", "100 Hz", "--quiet", "-o", str(flat)])
    assert rc == 0
    paths["flat"] = flat
    return paths


def cli(capsys, *argv):
    rc = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return rc, out, err


def magic_ok(path: Path) -> bool:
    data = path.read_bytes()
    ext = path.suffix.lower()
    if ext == ".png":
        return data.startswith(PNG)
    if ext == ".pdf":
        return data.startswith(PDF) and b"%%EOF" in data[-64:]
    if ext == ".svg":
        head = data[:400].lstrip()
        return (head.startswith(b"<?xml") or head.startswith(b"<svg")) and b"<svg" in data[:2000] \
            and data.rstrip().endswith(b"</svg>")
    return False


# ---------------------------------------------------------------- default figure
def test_cli_plots_both_models_overlaid(runs, tmp_path, capsys):
    out = tmp_path / "bump.png"
    rc, text, err = cli(capsys, "plot", runs["pneumatic"], runs["spring"], "-o", out)
    assert rc == 0, err
    assert str(out) in text and err == ""
    assert magic_ok(out) and out.stat().st_size > 20_000


def test_default_panels_lines_and_legend(runs, tmp_path):
    p, s = read_mcap(runs["pneumatic"]), read_mcap(runs["spring"])
    info = plot_runs([p, s], tmp_path / "bump.png")
    panels = info["panels"]
    assert len(panels) == 5
    assert "acceleration" in panels[0].lower()
    assert "nose" in panels[1].lower() and "vertical load" in panels[1].lower()
    # the main strut is named with its convention (tricycle: main-left and main-right tie -> main-left)
    assert info["main_strut"] == "main-left" and info["nose_strut"] == "nose"
    assert "main-left" in panels[2] and "most loaded" in panels[2]
    assert "drag" in panels[3].lower() and "stroke" in panels[4].lower()
    # per run: pilot + CG, nose, main, 2 drag, 2 strokes
    assert info["lines"] == 2 * (2 + 1 + 1 + 2 + 2)
    assert info["runs"] == ["scenario-bump (pneumatic)", "scenario-bump (spring)"]
    assert "scenario-bump (pneumatic)" in info["legend"] and "scenario-bump (spring)" in info["legend"]
    assert any("0.4 g" in entry for entry in info["legend"])
    # units on every axis (US by default)
    assert info["ylabels"] == ["Acceleration [g]", "Vertical load [lbf]", "Vertical load [lbf]",
                               "Drag load [lbf]", "Stroke [in]"]
    assert info["status"] == ["ok", "ok"]


def test_si_units(runs, tmp_path):
    info = plot_runs([read_mcap(runs["pneumatic"])], tmp_path / "si.png", units="si")
    assert info["ylabels"][1:] == ["Vertical load [kN]", "Vertical load [kN]", "Drag load [kN]", "Stroke [mm]"]
    assert info["lines"] == 8


def test_main_strut_is_the_most_loaded(runs, tmp_path):
    run = read_mcap(runs["pneumatic"])
    peaks = {s: np.nanmax(run[f"/strut/{s}"]["vertical_load_N"]) for s in ("main-left", "main-right")}
    info = plot_runs([run], tmp_path / "m.png")
    best = max(peaks.values())
    expected = next(s for s in ("main-left", "main-right") if peaks[s] >= best * (1 - 1e-6))
    assert info["main_strut"] == expected


@pytest.mark.parametrize("ext", [".png", ".pdf", ".svg"])
def test_output_formats_are_valid(runs, tmp_path, capsys, ext):
    out = tmp_path / f"fig{ext}"
    rc, text, err = cli(capsys, "plot", runs["pneumatic"], runs["spring"], "--output", out)
    assert rc == 0, err
    assert magic_ok(out), ext


def test_default_output_is_first_stem_in_the_current_folder(runs, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    rc, text, err = cli(capsys, "plot", runs["spring"], runs["pneumatic"])
    assert rc == 0, err
    out = tmp_path / "bump-spring.png"
    assert out.exists() and magic_ok(out)
    assert "bump-spring.png" in text
    assert not (runs["spring"].parent / "bump-spring.png").exists()


def test_labels_and_title(runs, tmp_path, capsys):
    out = tmp_path / "l.png"
    rc, text, err = cli(capsys, "plot", runs["pneumatic"], runs["spring"], "--label", "enveloping",
                        "--label", "point contact", "--title", "Bump at 60 kn", "-o", out)
    assert rc == 0, err
    info = plot_runs([read_mcap(runs["pneumatic"]), read_mcap(runs["spring"])], out,
                     labels=["enveloping", "point contact"], title="Bump at 60 kn")
    assert info["runs"] == ["enveloping", "point contact"] and info["title"] == "Bump at 60 kn"


def test_same_label_twice_is_told_apart(runs, tmp_path):
    r = read_mcap(runs["pneumatic"])
    info = plot_runs([r, read_mcap(runs["pneumatic"])], tmp_path / "twice.png")
    assert len(set(info["runs"])) == 2


# ---------------------------------------------------------------- obstacle markers
def test_obstacle_markers_on_the_bump(runs, tmp_path):
    info = plot_runs([read_mcap(runs["pneumatic"]), read_mcap(runs["spring"])], tmp_path / "o.png")
    # one obstacle, reached by the nose gear (t ~ 0.32 s) and by the main gear (t ~ 0.97 s)
    assert info["obstacle_markers"] == {"nose": 1, "main": 1}
    assert "nose gear on obstacle" in info["legend"]
    assert any(e.startswith("main gear on obstacle") for e in info["legend"])


def test_obstacle_times_come_from_the_wheel_positions(runs):
    from taxi_sim.plots.meta import gear_wheels
    from taxi_sim.plots.obstacles import obstacle_spans

    run = as_history(read_mcap(runs["pneumatic"]))
    nose, main = gear_wheels(run, "nose")
    assert set(nose) == {"nose-l", "nose-r"} and set(main) == {"main-left-o", "main-left-i",
                                                                "main-right-i", "main-right-o"}
    x0, x1 = json.loads(run.metadata["runway"]["obstacles_m"])[0]
    v = json.loads(run.metadata["scenario"]["speed_mps"])
    (t0, t1), = obstacle_spans(run, nose)
    x_nose0 = run["/wheel/nose-l"]["x_m"][0]
    assert t0 == pytest.approx((x0 - x_nose0) / v, abs=1e-6)
    assert t1 == pytest.approx((x1 - x_nose0) / v, abs=1e-6)
    (m0, _), = obstacle_spans(run, main)
    x_main0 = run["/wheel/main-left-o"]["x_m"][0]
    assert m0 == pytest.approx((x0 - x_main0) / v, abs=1e-6)


def test_no_obstacle_markers_on_a_flat_runway(runs, tmp_path):
    info = plot_runs([read_mcap(runs["flat"])], tmp_path / "flat.png")
    assert info["obstacle_markers"] == {"nose": 0, "main": 0}
    assert not any("obstacle" in e for e in info["legend"])


# ---------------------------------------------------------------- --signals
def test_signals_one_panel_per_field(runs, tmp_path, capsys):
    out = tmp_path / "sig.png"
    rc, text, err = cli(capsys, "plot", runs["pneumatic"], runs["spring"], "--signals",
                        "/strut/*.vertical_load_N", "/stations.pilot_accel_g", "-o", out)
    assert rc == 0, err
    assert magic_ok(out)
    info = plot_runs([read_mcap(runs["pneumatic"]), read_mcap(runs["spring"])], out,
                     signals=["/strut/*.vertical_load_N", "/stations.pilot_accel_g"])
    assert len(info["panels"]) == 2
    assert "vertical_load_N" in info["panels"][0] and "pilot_accel_g" in info["panels"][1]
    assert info["lines"] == 2 * (3 + 1)   # three struts and the pilot, two runs
    assert info["ylabels"] == ["Vertical load [lbf]", "Pilot acceleration [g]"]


def test_signals_patterns_over_topics_and_fields(runs, tmp_path):
    run = read_mcap(runs["pneumatic"])
    # a field in two kinds of topic: one panel holding struts and wheels
    info = plot_runs([run], tmp_path / "a.png", signals=["*vertical_load_N"])
    assert len(info["panels"]) == 1 and info["lines"] == 3 + 6
    # one topic, every field of a kind: a panel per field
    info = plot_runs([run], tmp_path / "b.png", signals=["/stations.*"])
    assert len(info["panels"]) == 6   # pilot and cg: total, rigid and elastic accel_g of the tricycle
    # a field matched by two patterns is drawn once; a boolean field in 0/1
    info = plot_runs([run], tmp_path / "c.png", signals=["/wheel/nose-*.in_contact", "/wheel/nose-l.in_contact"])
    assert len(info["panels"]) == 1 and info["lines"] == 2 and info["ylabels"] == ["In contact [0/1]"]
    # SI display units by suffix
    info = plot_runs([run], tmp_path / "d.png", units="si",
                     signals=["/strut/nose.stroke_m", "/airframe.pitch_rad", "/strut/nose.air_pressure_Pa"])
    assert info["ylabels"] == ["Stroke [mm]", "Pitch [deg]", "Air pressure [kPa]"]


def test_field_units_by_suffix():
    assert field_unit("force_N", "us").unit == "lbf"
    assert field_unit("force_N", "si").unit == "kN"
    assert field_unit("stroke_m", "us").unit == "in"
    assert field_unit("x_m", "us").unit == "ft"
    assert field_unit("pilot_accel_g").unit == "g"
    assert field_unit("tire_pressure_Pa", "us").unit == "psi"
    assert field_unit("pitch_rad").unit == "deg"
    assert field_unit("pitch_rate_radps").unit == "deg/s"
    assert field_unit("stroke_rate_mps", "us").unit == "in/s"
    assert field_unit("footprint_area_m2", "si").unit == "m²"
    assert field_unit("lost_volume_fraction").unit == ""
    assert field_unit("force_N", "si").factor == pytest.approx(1e-3)
    assert field_unit("stroke_m", "us").factor == pytest.approx(1 / 0.0254)


# ---------------------------------------------------------------- unfinished and failed runs
def test_unfinished_run_is_plotted_with_its_status(runs, tmp_path, capsys):
    data = runs["pneumatic"].read_bytes()
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(data[: int(len(data) * 0.8)])
    run = read_mcap(cut)
    assert run.status in ("unfinished", "incomplete") and run.topics  # 0.1 reader, TimeHistory reader
    out = tmp_path / "cut.png"
    info = plot_runs([run], out)
    assert "INCOMPLETE" in info["title"] and magic_ok(out)
    assert "run stopped" in info["legend"]
    rc, text, err = cli(capsys, "plot", cut, runs["spring"], "-o", tmp_path / "cut2.png")
    assert rc == 0, err


def test_failed_run_is_plotted_with_its_status(tmp_path):
    path = tmp_path / "failed.mcap"
    t = np.linspace(0.0, 0.3, 31)
    with McapWriter(path) as w:
        w.add_topic("/stations", {"pilot_accel_g": "number", "cg_accel_g": "number"})
        w.add_topic("/strut/nose", {"vertical_load_N": "number", "drag_load_N": "number", "stroke_m": "number"})
        w.add_topic("/strut/main", {"vertical_load_N": "number", "drag_load_N": "number", "stroke_m": "number"})
        w.write_many("/stations", t, {"pilot_accel_g": np.sin(20 * t), "cg_accel_g": 0.1 * np.sin(20 * t)})
        for name, load in (("nose", 1e5), ("main", 4e5)):
            w.write_many(f"/strut/{name}", t, {"vertical_load_N": load * (1 + 0.1 * t),
                                               "drag_load_N": 0 * t, "stroke_m": 0.3 + 0 * t})
        # which strut is the nose comes from the metadata, never from the names
        w.add_metadata("aircraft", {"nose_strut": json.dumps("nose"), "struts": json.dumps(["nose", "main"])})
        w.finish("failed", "t = 0.300000 s, nose: non-finite state")
    info = plot_runs([read_mcap(path)], tmp_path / "failed.svg")
    assert "FAILED" in info["title"] and "non-finite" in info["title"]
    assert info["nose_strut"] == "nose" and info["main_strut"] == "main"
    assert info["lines"] == 8 and magic_ok(tmp_path / "failed.svg")


# ---------------------------------------------------------------- bad input: exit 2, one line
def _other_mcap(path):
    with McapWriter(path) as w:
        w.add_topic("/camera/info", {"gain": "number"})
        w.write("/camera/info", 0.0, {"gain": 1.0})
    return path


@pytest.mark.parametrize("case", ["missing", "text", "empty", "folder", "no-taxi-topics", "extension",
                                  "no-extension", "no-folder", "pattern", "labels"])
def test_bad_input_exits_2_with_one_line(runs, tmp_path, capsys, case):
    good = runs["pneumatic"]
    out = tmp_path / "out.png"
    if case == "missing":
        argv, words = ["plot", tmp_path / "nope.mcap", "-o", out], ["nope.mcap", "no such file"]
    elif case == "text":
        bad = tmp_path / "notes.mcap"
        bad.write_text("not an mcap file\n")
        argv, words = ["plot", good, bad, "-o", out], ["notes.mcap", "not an MCAP file"]
    elif case == "empty":
        bad = tmp_path / "empty.mcap"
        bad.write_bytes(b"")
        argv, words = ["plot", bad, "-o", out], ["empty.mcap", "empty"]
    elif case == "folder":
        argv, words = ["plot", tmp_path, "-o", out], [str(tmp_path), "folder"]
    elif case == "no-taxi-topics":
        bad = _other_mcap(tmp_path / "camera.mcap")
        argv, words = ["plot", bad, "-o", out], ["camera.mcap", "no taxi-sim topics", "/camera/info"]
    elif case == "extension":
        argv, words = ["plot", good, "-o", tmp_path / "fig.jpg"], ["fig.jpg", "--output", ".jpg", ".png"]
    elif case == "no-extension":
        argv, words = ["plot", good, "-o", tmp_path / "fig"], ["--output", "no extension"]
    elif case == "no-folder":
        argv, words = ["plot", good, "-o", tmp_path / "nowhere" / "fig.png"], ["--output", "does not exist"]
    elif case == "pattern":
        argv, words = ["plot", good, "--signals", "/stations.pilot_accel_g", "/strut/*.nothing_N", "-o", out], \
            ["--signals", "/strut/*.nothing_N", "/strut/"]
    else:
        argv, words = ["plot", good, runs["spring"], "--label", "only one", "-o", out], ["--label", "1 label"]
    rc, text, err = cli(capsys, *argv)
    assert rc == 2
    assert text == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("taxi-sim: error: ")
    assert "Traceback" not in err
    for w in words:
        assert w in lines[0], (w, lines[0])
    assert not out.exists()


def test_pattern_error_lists_available_names(runs, tmp_path):
    from taxi_sim.errors import InputError

    with pytest.raises(InputError) as exc:
        plot_runs([read_mcap(runs["pneumatic"])], tmp_path / "x.png", signals=["pilot"])
    text = str(exc.value)
    assert "'pilot'" in text and "/stations.pilot_accel_g" in text and "topic.field" in text


def test_help_has_examples(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["plot", "--help"])
    assert exc.value.code == 0
    text = capsys.readouterr().out
    for word in ("--signals", "--units", "--output", "examples:", "taxi-sim plot", "+-0.4 g"):
        assert word in text, word


# ---------------------------------------------------------------- the Foxglove layout
PATH_RE = re.compile(r"^(/[A-Za-z0-9_/-]+)\.([A-Za-z0-9_]+)(?:\.([A-Za-z0-9_]+))?$")


def _layout_ids(node):
    if isinstance(node, str):
        return [node]
    if isinstance(node, dict):
        assert set(node) >= {"first", "second", "direction"}, node
        assert node["direction"] in ("row", "column")
        return _layout_ids(node["first"]) + _layout_ids(node["second"])
    raise AssertionError(f"bad layout node {node!r}")


@pytest.fixture(scope="module")
def transport_run(tmp_path_factory):
    """The default transport on a level runway for 0.05 s: every topic the layout may name."""
    out = tmp_path_factory.mktemp("fox") / "flat.mcap"
    sc = load_scenario(ROOT / "scenarios" / "flat-60kt.yaml").with_(duration=0.05, output_rate=100.0)
    simulate(sc, sinks=[McapSink(out)], keep=False)
    return read_mcap(out)


def _file_paths(path):
    """Foxglove's message paths of a file, from its channels as the ``mcap`` package reads them:
    ``/stations.pilot_accel_g``; ``/struts.<field>.<value>`` for a channel grouping components."""
    from mcap.reader import make_reader

    with open(path, "rb") as f:
        channels = list(make_reader(f).get_summary().channels.values())
    run = read_mcap(path)
    out = {}
    for c in channels:
        if "topics" in c.metadata:
            for ident, topic in json.loads(c.metadata["topics"]):
                out.update({f"{c.topic}.{ident}.{f}": (topic, f) for f in run.topics[topic]})
        else:
            out.update({f"{c.topic}.{f}": (c.topic, f) for f in run.topics[c.topic]})
    return out


def test_foxglove_layout_is_a_layout_file():
    layout = json.loads(LAYOUT.read_text())
    assert {"configById", "globalVariables", "userNodes", "playbackConfig", "layout"} <= set(layout)
    ids = _layout_ids(layout["layout"])
    assert sorted(ids) == sorted(layout["configById"]), "every panel in the tree has a config and back"
    kinds = {i.split("!")[0] for i in ids}
    assert "Plot" in kinds and kinds & {"StateTransitions", "RawMessages"}
    for pid, cfg in layout["configById"].items():
        assert "!" in pid
        assert cfg.get("paths"), pid
        for p in cfg["paths"]:
            assert p["timestampMethod"] in ("receiveTime", "headerStamp")


def test_foxglove_layout_paths_name_real_topics_and_fields(transport_run):
    layout = json.loads(LAYOUT.read_text())
    values = [p["value"] for cfg in layout["configById"].values() for p in cfg.get("paths", [])]
    assert len(values) >= 2 + 3 * 7 + 14
    paths = _file_paths(transport_run.path)  # what the file's channels offer Foxglove
    for value in values:
        assert PATH_RE.match(value), f"not a channel.field or channel.component.field message path: {value}"
        assert value in paths, f"{value}: the file has no such message path"
    # what the panels are for
    assert {"/stations.pilot_accel_g", "/stations.cg_accel_g", "/struts.nose.vertical_load_N",
            "/struts.main_left_1.vertical_load_N", "/struts.nose.drag_load_N", "/struts.nose.stroke_m",
            "/wheels.main_left_1_outer.in_contact"} <= set(values)
    assert paths["/struts.main_left_1.vertical_load_N"] == ("/strut/main-left-1", "vertical_load_N")
    contact = {paths[v][0] for v in values if v.endswith(".in_contact")}
    assert contact == {t for t in transport_run.topics if t.startswith("/wheel/")}


def test_plot_of_the_transport_names_its_struts(transport_run, tmp_path):
    info = plot_runs([transport_run], tmp_path / "t.png")
    assert info["nose_strut"] == "nose" and info["main_strut"].startswith("main-")


def test_a_measured_runway_is_not_shaded_as_one_obstacle(tmp_path):
    # the tricycle over the measured example profile: rough everywhere, so no obstacle span; a
    # bump built as a feature on a vertex-list runway is shaded (test_obstacle_markers_on_the_bump)
    scen = tmp_path / "m.yaml"
    scen.write_text(f"aircraft: {DATA / 'tricycle.yaml'}\nrunway: {ROOT / 'runways' / 'measured-example.yaml'}\n"
                    "speed: 60 kn\nstart_x: 20 m\nduration: 0.4 s\ntire_model: spring\noutput: {rate: 100 Hz}\n")
    out = tmp_path / "m.mcap"
    assert main(["run", str(scen), "--quiet", "-o", str(out)]) == 0
    run = read_mcap(out)
    assert json.loads(run.metadata["runway"]["obstacles_m"])          # the run records the measured stretch
    info = plot_runs([run], tmp_path / "m.png")
    assert info["obstacle_markers"] == {"nose": 0, "main": 0}
