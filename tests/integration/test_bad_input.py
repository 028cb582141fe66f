"""Bad input end to end: exit status 2 and one line on stderr naming the file, the key and the fault.

Each bad tire file, runway file and command-line option is given to the
sub-commands that read it (``excursion``, ``load-deflection``, ``check``).
The rule checked every time: exit status 2, exactly one line on stderr, that
line names the file (when there is one) and the key or option, says what is
wrong, and there is no traceback.
"""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest

from taxi_sim.cli import main

from clitools import assert_one_line_error, run_cli, taxi_sim_command  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
TIRE = ROOT / "tests" / "data" / "tire-c130.yaml"
RUNWAYS = ROOT / "runways"
FLAT = RUNWAYS / "flat.yaml"
BUMP = RUNWAYS / "bump-36x3in.yaml"

TIRE_KEYS = {
    "outside_radius": "27.5 in",
    "inflation_pressure": "95 psi",
    "carcass_pressure_shift": "21 psi",
    "bottoming_deflection": "13.4 in",
    "bottoming_load": "110000 lbf",
    "bottomed_deflection": "14.0 in",
    "bottomed_load": "130000 lbf",
}


def tire_text(drop=(), **values):
    """A tire file: the C-130 values, some replaced (``values``) or left out (``drop``)."""
    lines = ["name: bad test tire"]
    for key, value in {**TIRE_KEYS, **values}.items():
        if key in drop:
            continue
        lines.append(f"{key}: {value}")
    return "\n".join(lines) + "\n"


# --------------------------------------------------------------------------
# bad tire files
# --------------------------------------------------------------------------
# id -> (file text, substrings the error line must hold besides the file name)
BAD_TIRES = {
    "yaml-syntax": (tire_text().replace("inflation_pressure: 95 psi", "inflation_pressure: 95 psi: 100 psi"),
                    [":3: ", "YAML syntax error"]),
    "yaml-syntax-tab": (tire_text().replace("\nbottoming_load", "\n\tbottoming_load"),
                        [":6: ", "YAML syntax error"]),
    "unknown-key": (tire_text() + "bottomed_deflexion: 14 in\n",
                    ["bottomed_deflexion", "did you mean 'bottomed_deflection'"]),
    "wrong-dimension": (tire_text(inflation_pressure="95 in"),
                        ["inflation_pressure", "'95 in' is a length, not a pressure", "psi"]),
    "lb-for-force": (tire_text(bottoming_load="110000 lb"), ["bottoming_load", "lbf"]),
    "unknown-unit": (tire_text(outside_radius="3 furlongz"), ["outside_radius", "unknown unit 'furlongz'"]),
    "not-a-number": (tire_text(outside_radius="big"), ["outside_radius", "'big'"]),
    "nan": (tire_text(outside_radius=".nan"), ["outside_radius", "not finite"]),
    "nan-with-unit": (tire_text(carcass_pressure_shift="nan psi"), ["carcass_pressure_shift", "not finite"]),
    "infinite": (tire_text(bottoming_load=".inf"), ["bottoming_load", "not finite"]),
    "missing-key": (tire_text(drop=("bottomed_deflection",)), ["bottomed_deflection", "missing"]),
    "empty-value": (tire_text(bottoming_deflection=""), ["bottoming_deflection"]),
    "bb-below-bt": (tire_text(bottomed_deflection="13.0 in"), ["bottomed_deflection", "B_b > B_t"]),
    "bb-equal-bt": (tire_text(bottomed_deflection="13.4 in"), ["bottomed_deflection", "B_b > B_t"]),
    "lb-below-lt": (tire_text(bottomed_load="100000 lbf"), ["bottomed_load", "L_b > L_t"]),
    "lb-equal-lt": (tire_text(bottomed_load="110000 lbf"), ["bottomed_load", "L_b > L_t"]),
    "negative-pressure": (tire_text(inflation_pressure="-95 psi"), ["inflation_pressure", "greater than zero"]),
    "zero-pressure": (tire_text(inflation_pressure="0 psi"), ["inflation_pressure", "greater than zero"]),
    "negative-ambient": (tire_text(ambient_pressure="-14.7 psi"), ["ambient_pressure", "greater than zero"]),
    "negative-carcass-shift": (tire_text(carcass_pressure_shift="-21 psi"),
                               ["carcass_pressure_shift", "negative"]),
    "negative-radius": (tire_text(outside_radius="-27.5 in"), ["outside_radius", "greater than zero"]),
    "zero-radius": (tire_text(outside_radius="0 m"), ["outside_radius", "greater than zero"]),
    # values that pass the sign checks but mean nothing for a tire (issue 14): the range in the message
    "radius-of-a-house": (tire_text(outside_radius="10 m"), ["outside_radius", "outside the accepted 0.05 to 2 m"]),
    "pressure-1e12-psi": (tire_text(inflation_pressure="1e12 psi"),
                          ["inflation_pressure", "outside the accepted 1000 to 5e+06 Pa"]),
    "load-1e-300-lbf": (tire_text(bottoming_load="1.0e-300 lbf"), ["bottoming_load", "outside the accepted 1 to 1e+07 N"]),
    "table-over-1000-rows": (tire_text() + "load_deflection: [" + ", ".join(["[0, 0]"] * 1001) + "]\n",
                                ["load_deflection", "at most 1,000"]),
    "bt-beyond-radius": (tire_text(bottoming_deflection="28 in", bottomed_deflection="29 in"),
                         ["bottoming_deflection", "outside_radius"]),
    "duplicate-key": (tire_text() + "outside_radius: 27 in\n", ["outside_radius", "twice"]),
    "table-backwards": (tire_text() + "load_deflection: [['2 in', '10000 lbf'], ['1 in', '20000 lbf']]\n",
                        ["load_deflection", "increase"]),
    "table-not-pairs": (tire_text() + "load_deflection: [['2 in', '10000 lbf', 3], ['4 in', '20000 lbf']]\n",
                        ["load_deflection[0]", "pair"]),
}


def tire_commands(bad):
    """The sub-commands that read a tire file, with that file."""
    return {
        "excursion": ["excursion", bad, FLAT, "--axle-height", "23.5 in", "--from", "0 m", "--to", "1 m",
                      "--step", "0.5 m"],
        "load-deflection": ["load-deflection", bad, "--to", "14 in"],
        "check": ["check", bad],
    }


@pytest.mark.parametrize("command", ["excursion", "load-deflection", "check"])
@pytest.mark.parametrize("case", sorted(BAD_TIRES))
def test_bad_tire_file(capsys, tmp_path, case, command):
    text, needles = BAD_TIRES[case]
    bad = tmp_path / f"tire-{case}.yaml"
    bad.write_text(text, encoding="utf-8")
    rc, out, err = run_cli(capsys, *tire_commands(bad)[command])
    assert_one_line_error(rc, out, err, bad.name, *needles)


@pytest.mark.parametrize("command", ["excursion", "load-deflection", "check"])
def test_missing_tire_file(capsys, tmp_path, command):
    bad = tmp_path / "no-such-tire.yaml"
    rc, out, err = run_cli(capsys, *tire_commands(bad)[command])
    assert_one_line_error(rc, out, err, "no-such-tire.yaml", "not found")


@pytest.mark.parametrize("text, needle", [("", "empty file"), ("- 1\n- 2\n", "mapping")])
def test_tire_file_that_is_not_a_mapping(capsys, tmp_path, text, needle):
    bad = tmp_path / "not-a-mapping.yaml"
    bad.write_text(text, encoding="utf-8")
    rc, out, err = run_cli(capsys, *tire_commands(bad)["load-deflection"])
    assert_one_line_error(rc, out, err, bad.name, needle)


def test_tire_file_that_is_a_directory(capsys, tmp_path):
    rc, out, err = run_cli(capsys, *tire_commands(tmp_path)["load-deflection"])
    assert_one_line_error(rc, out, err, str(tmp_path), "is a folder", "tire file")


# --------------------------------------------------------------------------
# bad runway files
# --------------------------------------------------------------------------
# id -> (file text, extra files {name: text}, substrings besides the runway file name)
BAD_RUNWAYS = {
    "x-backwards": ("length_unit: m\npoints:\n  - [0, 0]\n  - [10, 0]\n  - [5, 0]\n", {},
                    [":5: ", "points[2]", "backwards"]),
    "x-backwards-with-units": ("points:\n  - ['0 ft', 0]\n  - ['10 ft', 0]\n  - ['9 ft', '1 in']\n", {},
                               [":4: ", "points[2]", "backwards"]),
    "three-at-one-x": ("points: [[0, 0], [1, 0], [1, 0.1], [1, 0.2], [2, 0]]\n", {},
                       ["points[3]", "more than two vertices"]),
    "nan": ("points:\n  - [0, 0]\n  - [10, .nan]\n", {}, [":3: ", "points[1] z", "not finite"]),
    "nan-with-unit": ("points:\n  - [0, 0]\n  - ['nan in', 0]\n", {}, ["points[1] x", "not finite"]),
    "csv-missing": ("length_unit: m\ncsv: nothere.csv\n", {}, [":2: ", "csv", "nothere.csv", "not found"]),
    "csv-backwards": ("csv: back.csv\n", {"back.csv": "x,z\n0,0\n1,0\n0.5,0\n"},
                      ["back.csv:4", "csv", "backwards"]),
    "csv-nan": ("csv: nan.csv\n", {"nan.csv": "x,z\n0,0\n1,nan\n"}, ["nan.csv:3", "csv", "not finite"]),
    "csv-bad-number": ("csv: words.csv\n", {"words.csv": "0,0\n1,abc\n"}, ["words.csv:2", "abc"]),
    "unknown-length-unit": ("length_unit: furlongz\npoints: [[0, 0], [1, 0]]\n", {},
                            [":1: ", "length_unit", "furlongz"]),
    "length-unit-not-a-length": ("length_unit: psi\npoints: [[0, 0], [1, 0]]\n", {},
                                 ["length_unit", "not a length"]),
    "unknown-unit": ("points: [[0, 0], ['1 furlongz', 0]]\n", {}, ["points[1] x", "unknown unit 'furlongz'"]),
    "wrong-dimension": ("points: [[0, 0], [1, '3 psi']]\n", {}, ["points[1] z", "is a pressure, not a length"]),
    "yaml-syntax": ("length_unit: in\npoints:\n  - [0, 0\n  - [1, 0]\n", {}, [":4: ", "YAML syntax error"]),
    "yaml-syntax-indent": ("name: x\npoints:\n  - [0, 0]\n   - [1, 0]\n", {}, [":4: ", "YAML syntax error"]),
    "unknown-key": ("length_unit: in\npoint: [[0, 0], [1, 0]]\n", {}, ["point", "did you mean 'points'"]),
    "unknown-feature-key": ("length_unit: in\nfeatures:\n  - {type: bump, start: 0, length: 36, hieght: 3}\n", {},
                            ["features[0].hieght", "did you mean 'height'"]),
    "unknown-feature-type": ("features:\n  - {type: bumpp, start: 0, length: 1, height: 0.1}\n", {},
                             ["features[0].type", "did you mean 'bump'"]),
    "feature-missing-key": ("length_unit: in\nfeatures:\n  - {type: dip, start: 0, length: 20}\n", {},
                            ["features[0]", "missing key 'depth'"]),
    "feature-negative-length": ("length_unit: in\nfeatures:\n  - {type: bump, start: 0, length: -36, height: 3}\n",
                                {}, ["features[0].length", "greater than zero"]),
    "feature-wrong-dimension": ("features:\n  - {type: bump, start: 0, length: '1 s', height: 0.1}\n", {},
                                ["features[0].length", "time, not a length"]),
    "empty-profile": ("length_unit: in\n", {}, ["points", "features", "csv"]),
    "one-side-missing": ("left:\n  points: [[0, 0], [1, 0]]\n", {}, ["missing key 'right'"]),
}


def runway_commands(bad):
    return {
        "excursion": ["excursion", TIRE, bad, "--axle-height", "23.5 in", "--from", "0 m", "--to", "1 m",
                      "--step", "0.5 m"],
        "check": ["check", bad],
    }


@pytest.mark.parametrize("command", ["excursion", "check"])
@pytest.mark.parametrize("case", sorted(BAD_RUNWAYS))
def test_bad_runway_file(capsys, tmp_path, case, command):
    text, extra, needles = BAD_RUNWAYS[case]
    bad = tmp_path / f"runway-{case}.yaml"
    bad.write_text(text, encoding="utf-8")
    for name, content in extra.items():
        (tmp_path / name).write_text(content, encoding="utf-8")
    rc, out, err = run_cli(capsys, *runway_commands(bad)[command])
    assert_one_line_error(rc, out, err, bad.name, *needles)


@pytest.mark.parametrize("command", ["excursion", "check"])
def test_missing_runway_file(capsys, tmp_path, command):
    bad = tmp_path / "no-such-runway.yaml"
    rc, out, err = run_cli(capsys, *runway_commands(bad)[command])
    assert_one_line_error(rc, out, err, "no-such-runway.yaml", "not found")


# --------------------------------------------------------------------------
# bad command-line options
# --------------------------------------------------------------------------
GOOD = {"--axle-height": "23.5 in", "--from": "99 m", "--to": "101 m", "--step": "0.5 in"}

# id -> (options replaced, substrings of the error line)
BAD_EXCURSION_OPTIONS = {
    "step-zero": ({"--step": "0"}, ["--step", "greater than zero"]),
    "step-zero-with-unit": ({"--step": "0 in"}, ["--step", "greater than zero"]),
    "step-negative": ({"--step": "-0.5 in"}, ["--step", "greater than zero"]),
    "step-too-small": ({"--step": "1e-9 m"}, ["--step", "5 million"]),
    "to-below-from": ({"--to": "98 m"}, ["--to", "greater than --from"]),
    "to-equal-from": ({"--to": "99 m"}, ["--to", "greater than --from"]),
    "unknown-unit": ({"--axle-height": "3 furlongz"}, ["--axle-height", "unknown unit 'furlongz'"]),
    "wrong-dimension": ({"--axle-height": "95 psi"}, ["--axle-height", "is a pressure, not a length"]),
    "wrong-dimension-from": ({"--from": "99 kn"}, ["--from", "is a speed, not a length"]),
    "nan": ({"--from": "nan"}, ["--from", "not finite"]),
    "nan-with-unit": ({"--step": "nan in"}, ["--step", "not finite"]),
    "infinite": ({"--to": "inf m"}, ["--to", "not finite"]),
    "not-a-number": ({"--axle-height": "high"}, ["--axle-height", "'high'"]),
    "surface-above-axle": ({"--axle-height": "2 in"}, ["--axle-height", "above the axle"]),
    "surface-at-axle": ({"--axle-height": "3 in"}, ["--axle-height", "above the axle"]),
    "axle-below-datum": ({"--axle-height": "-1 in", "--from": "0 m", "--to": "1 m"},
                         ["--axle-height", "above the axle"]),
}


def excursion_argv(options, extra=()):
    args = ["excursion", TIRE, BUMP]
    for key, value in {**GOOD, **options}.items():
        args += [key, value]
    return args + list(extra)


@pytest.mark.parametrize("case", sorted(BAD_EXCURSION_OPTIONS))
def test_bad_excursion_option(capsys, case):
    options, needles = BAD_EXCURSION_OPTIONS[case]
    rc, out, err = run_cli(capsys, *excursion_argv(options))
    assert_one_line_error(rc, out, err, *needles)


def test_surface_above_the_axle_only_inside_the_range(capsys):
    # the same axle height is fine where the bump is out of reach of the tire
    rc, out, err = run_cli(capsys, *excursion_argv({"--axle-height": "2 in", "--from": "0 m", "--to": "99 m",
                                                    "--step": "1 m"}))
    assert rc == 0, err


def test_surface_above_the_axle_names_the_runway_file(capsys):
    rc, out, err = run_cli(capsys, *excursion_argv({"--axle-height": "2 in"}))
    assert_one_line_error(rc, out, err, "--axle-height", BUMP.name)


def test_surface_above_the_axle_between_vertices(capsys, tmp_path):
    # A 2-m rise over 1 m starting under the last axle position: no vertex of the rise is
    # within R0 of any axle position, but the surface crosses axle height 0.3 m ahead of
    # the axle, inside the tire circle.
    steep = tmp_path / "steep.yaml"
    steep.write_text("length_unit: m\npoints: [[0, 0], [100, 0], [101, 2], [200, 2]]\n", encoding="utf-8")
    rc, out, err = run_cli(capsys, "excursion", TIRE, steep, "--axle-height", "23.5 in", "--from", "99 m",
                           "--to", "100 m", "--step", "0.05 m")
    assert_one_line_error(rc, out, err, "--axle-height", "above the axle")


@pytest.mark.parametrize("argv, needle", [
    (["excursion", TIRE, BUMP, "--from", "99 m", "--to", "101 m", "--step", "1 in"], "--axle-height"),
    (["excursion", TIRE, BUMP, "--axle-height", "23.5 in", "--from", "99 m", "--to", "101 m", "--step", "1 in",
      "--model", "springs"], "--model"),
    (["load-deflection", TIRE], "--to"),
    (["excursion", TIRE], "runway"),
])
def test_missing_or_invalid_option_is_an_argparse_error(capsys, argv, needle):
    # argparse prints the usage and then one error line; exit status 2, no traceback
    with pytest.raises(SystemExit) as exc:
        main([str(a) for a in argv])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err
    assert needle in err.strip().splitlines()[-1]


def test_csv_into_a_missing_folder(capsys, tmp_path):
    target = tmp_path / "no-such-folder" / "out.csv"
    rc, out, err = run_cli(capsys, *excursion_argv({}, ["--csv", target]))
    assert_one_line_error(rc, out, err, "--csv", "no-such-folder", "does not exist")


# Bad output paths: checked before any work.
@pytest.mark.parametrize("option, name", [("--plot", "out.xyz"), ("--plot", "no-such-folder/out.png"),
                                          ("--csv", ".")])
@pytest.mark.parametrize("command", ["excursion", "load-deflection"])
def test_bad_output_path(capsys, tmp_path, command, option, name):
    target = tmp_path / name if name != "." else tmp_path
    argv = excursion_argv({}) if command == "excursion" else ["load-deflection", TIRE, "--to", "14 in"]
    try:
        rc, out, err = run_cli(capsys, *argv, option, target)
    except Exception as exc:  # noqa: BLE001 - an escaping exception is the bug being recorded
        pytest.fail(f"{type(exc).__name__} escaped main(): {exc}")
    assert_one_line_error(rc, out, err, option)


BAD_LOAD_DEFLECTION_OPTIONS = {
    "to-beyond-radius": (["--to", "30 in"], ["--to", "outside radius"]),
    "to-zero": (["--to", "0 in"], ["--to", "between 0 and"]),
    "to-negative": (["--to", "-3 in"], ["--to", "between 0 and"]),
    "to-wrong-dimension": (["--to", "14 psi"], ["--to", "is a pressure, not a length"]),
    "to-unknown-unit": (["--to", "14 furlongz"], ["--to", "furlongz"]),
    "to-nan": (["--to", "nan"], ["--to", "not finite"]),
    "step-zero": (["--to", "14 in", "--step", "0"], ["--step", "greater than zero"]),
    "step-negative": (["--to", "14 in", "--step", "-0.2 in"], ["--step", "greater than zero"]),
}


@pytest.mark.parametrize("case", sorted(BAD_LOAD_DEFLECTION_OPTIONS))
def test_bad_load_deflection_option(capsys, case):
    options, needles = BAD_LOAD_DEFLECTION_OPTIONS[case]
    rc, out, err = run_cli(capsys, "load-deflection", TIRE, *options)
    assert_one_line_error(rc, out, err, *needles)


# --------------------------------------------------------------------------
# taxi-sim check
# --------------------------------------------------------------------------
GOOD_FILES = sorted(RUNWAYS.glob("*.yaml")) + [TIRE] + sorted((ROOT / "aircraft" / "tires").glob("*.yaml"))


@pytest.mark.parametrize("path", GOOD_FILES, ids=lambda p: str(p.relative_to(ROOT)))
def test_check_good_file(capsys, path):
    rc, out, err = run_cli(capsys, "check", path)
    assert rc == 0, err
    assert err == ""
    kind = "runway" if path.parent == RUNWAYS else "tire"
    assert out.strip() == f"{path}: ok ({kind})"


def test_check_all_good_files_at_once(capsys):
    rc, out, err = run_cli(capsys, "check", *GOOD_FILES)
    assert rc == 0, err
    assert len(out.strip().splitlines()) == len(GOOD_FILES)


def test_check_one_bad_file_among_good_ones(capsys, tmp_path):
    bad = tmp_path / "bad-tire.yaml"
    bad.write_text(tire_text(bottomed_deflection="13 in"), encoding="utf-8")
    rc, out, err = run_cli(capsys, "check", TIRE, bad, FLAT)
    assert_one_line_error(rc, out, err, bad.name, "bottomed_deflection")
    assert out.count(": ok (") == 2


def test_check_a_file_of_no_known_kind(capsys, tmp_path):
    bad = tmp_path / "what.yaml"
    bad.write_text("colour: blue\n", encoding="utf-8")
    rc, out, err = run_cli(capsys, "check", bad)
    assert_one_line_error(rc, out, err, bad.name, "cannot tell what kind of file")


# --------------------------------------------------------------------------
# the installed program: real stderr, real exit status
# --------------------------------------------------------------------------
@pytest.mark.parametrize("case", ["missing-tire", "yaml-syntax", "step-zero", "surface-above-axle", "check-bad"])
def test_subprocess_bad_input(tmp_path, case):
    syntax = tmp_path / "syntax.yaml"
    syntax.write_text(BAD_TIRES["yaml-syntax"][0], encoding="utf-8")
    argv, needles = {
        "missing-tire": (tire_commands(tmp_path / "gone.yaml")["excursion"], ["gone.yaml", "not found"]),
        "yaml-syntax": (tire_commands(syntax)["load-deflection"], ["syntax.yaml:3:", "YAML syntax error"]),
        "step-zero": (excursion_argv({"--step": "0 in"}), ["--step"]),
        "surface-above-axle": (excursion_argv({"--axle-height": "2 in"}), ["--axle-height", "above the axle"]),
        "check-bad": (["check", TIRE, syntax], ["syntax.yaml:3:"]),
    }[case]
    proc = subprocess.run(taxi_sim_command() + [str(a) for a in argv], capture_output=True, text=True, timeout=300)
    assert_one_line_error(proc.returncode, proc.stdout, proc.stderr, *needles)
