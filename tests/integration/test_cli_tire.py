"""The tire sub-commands end to end: ``taxi-sim excursion`` and ``taxi-sim load-deflection``.

Most tests run the CLI in-process through :func:`taxi_sim.cli.main` (output
captured with ``capsys``); a few run the installed ``taxi-sim`` program in a
subprocess, as a user would.  CSV values are compared with direct library calls.
"""

from __future__ import annotations

import subprocess
from pathlib import Path

import numpy as np
import pytest

from taxi_sim.cli import main

from clitools import run_cli, taxi_sim_command  # noqa: E402
from taxi_sim.runway import load_runway
from taxi_sim.tire import PneumaticTire, SpringTire, load_tire

ROOT = Path(__file__).resolve().parents[2]
TIRE = ROOT / "tests" / "data" / "tire-c130.yaml"
RUNWAYS = ROOT / "runways"
OBSTACLES = ("bump-36x3in", "dip-20x3in", "bump-6x3in")

IN = 0.0254
LBF = 4.4482216152605

EXCURSION_HEADER = ("axle_x_m,axle_z_m,vertical_load_N,drag_load_N,pressure_Pa,footprint_area_m2,"
                    "lost_volume_fraction,bottoming_vertical_N,bottoming_drag_N")
LOAD_DEFLECTION_HEADER_START = ("deflection_m,vertical_load_N,pressure_Pa,footprint_area_m2,"
                                "lost_volume_fraction,bottoming_vertical_N,spring_vertical_load_N")

# An axle 23.5 in above the datum: 4 in of deflection on the level for the 27.5-in tire.
AXLE = "23.5 in"
AXLE_M = 23.5 * IN
# A step of 2**-7 m is exact in binary and printed exactly by the CSV's %.10g, so the
# axle positions read back from the CSV are the positions the CLI evaluated.
STEP_M = 2.0 ** -7


def read_csv(path):
    text = Path(path).read_text(encoding="utf-8")
    header, _, _ = text.partition("\n")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return header, data


def excursion(capsys, tmp_path, runway="bump-36x3in", *extra, name="ex.csv", axle=AXLE,
              x_from="99 m", x_to="102 m", step=repr(STEP_M)):
    csv = tmp_path / name
    rc, out, err = run_cli(capsys, "excursion", TIRE, RUNWAYS / f"{runway}.yaml", "--axle-height", axle,
                           "--from", x_from, "--to", x_to, "--step", step, "--csv", csv, *extra)
    assert rc == 0, err
    bare = [opt for opt, value in (("--axle-height", axle), ("--from", x_from), ("--to", x_to), ("--step", step))
            if _is_number(value)]
    notes = err.splitlines()
    assert len(notes) == len(bare), err  # one note per bare length, nothing else
    for opt, line in zip(bare, notes):
        assert line.startswith(f"taxi-sim: note: {opt} ") and "m (metres)" in line, line
    return read_csv(csv), out


def _is_number(text) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


# --------------------------------------------------------------------------
# excursion CSV
# --------------------------------------------------------------------------
def test_excursion_csv_header_rows_and_axle_columns(capsys, tmp_path):
    (header, data), out = excursion(capsys, tmp_path)
    assert header == EXCURSION_HEADER
    n = 3 * 128 + 1  # 99 m to 102 m in steps of 2**-7 m, both ends included
    assert data.shape == (n, 9)
    np.testing.assert_array_equal(data[:, 0], 99.0 + STEP_M * np.arange(n))
    np.testing.assert_allclose(data[:, 1], AXLE_M, rtol=1e-12)
    assert f"{n} axle positions" in out
    assert np.all(np.isfinite(data))


@pytest.mark.parametrize("model", ["pneumatic", "spring"])
@pytest.mark.parametrize("runway", OBSTACLES)
def test_excursion_csv_equals_direct_library_call(capsys, tmp_path, runway, model):
    (header, data), _ = excursion(capsys, tmp_path, runway, "--model", model)
    x = data[:, 0]
    profile = load_runway(RUNWAYS / f"{runway}.yaml").left
    params = load_tire(TIRE)
    tire = PneumaticTire(params) if model == "pneumatic" else SpringTire(params)
    r = tire.evaluate(profile.padded_x, profile.padded_z, x, AXLE_M)
    columns = [r.vertical, r.drag, r.pressure, r.footprint_area, r.lost_volume_fraction,
               r.bottoming_vertical, r.bottoming_drag]
    for k, want in enumerate(columns, start=2):
        got = data[:, k]
        scale = np.nanmax(np.abs(want)) if np.any(np.isfinite(want)) else 0.0
        np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-12 * scale, equal_nan=True,
                                   err_msg=f"column {header.split(',')[k]}")
    # The obstacle does something: the load leaves its level value, and the level value
    # is the flat-surface load at 4 in of deflection.
    level = PneumaticTire(params).flat_curve([4 * IN]).vertical[0] if model == "pneumatic" \
        else SpringTire(params).load(4 * IN)[0]
    assert data[0, 2] == pytest.approx(level, rel=1e-9)
    assert np.ptp(data[:, 2]) > 0.1 * level


def test_excursion_pneumatic_drag_resists_climbing_the_bump(capsys, tmp_path):
    # Drag is positive rearward: positive while the leading face is in the footprint,
    # negative while the trailing face is; zero on the level far from the bump.
    (_, data), _ = excursion(capsys, tmp_path, "bump-36x3in")
    x, drag = data[:, 0], data[:, 3]
    R0 = 27.5 * IN
    assert np.all(drag[x < 100.0 - R0] == 0.0)
    assert drag[x < 100.0].max() > 1000.0          # leading face at 100 m ahead of the axle
    assert drag[x > 100.9144].min() < -1000.0      # trailing face behind the axle


def test_spring_model_changes_the_loads_column(capsys, tmp_path):
    (_, pneumatic), _ = excursion(capsys, tmp_path, "bump-36x3in", name="p.csv")
    (_, spring), _ = excursion(capsys, tmp_path, "bump-36x3in", "--model", "spring", name="s.csv")
    np.testing.assert_array_equal(pneumatic[:, :2], spring[:, :2])
    assert np.max(np.abs(pneumatic[:, 2] - spring[:, 2])) > 1000.0
    assert not np.allclose(pneumatic[:, 3], spring[:, 3])


def test_spring_model_drag_is_vertical_load_times_slope(capsys, tmp_path):
    # On the 4-ft x 3-in ramp (slope 1/16 from 100 m to 101.2192 m) the spring drag is
    # the vertical load times the slope under the axle, and zero on the level.
    (_, data), _ = excursion(capsys, tmp_path, "ramp-4ft-3in", "--model", "spring")
    x, vertical, drag = data[:, 0], data[:, 2], data[:, 3]
    on_ramp = (x > 100.0) & (x < 100.0 + 4 * 12 * IN)
    assert on_ramp.sum() > 100
    np.testing.assert_allclose(drag[on_ramp], vertical[on_ramp] / 16.0, rtol=1e-9)
    assert np.all(drag[(x < 100.0) | (x > 101.3)] == 0.0)


@pytest.mark.parametrize("axle", ["24 in", "2 ft", "609.6 mm", "24in", "0.6096"])
def test_units_on_options_give_the_same_csv(capsys, tmp_path, axle):
    """The same excursion given in inches, feet, millimetres and bare SI metres."""
    (_, ref), _ = excursion(capsys, tmp_path, "dip-20x3in", name="si.csv", axle="0.6096",
                            x_from="99.06", x_to="101.6", step="0.0127")
    (_, got), _ = excursion(capsys, tmp_path, "dip-20x3in", name="us.csv", axle=axle,
                            x_from="3900 in", x_to="4000 in", step="0.5 in")
    assert got.shape == ref.shape == (201, 9)
    np.testing.assert_allclose(got, ref, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(got[:, 1], 0.6096, rtol=1e-12)


def test_display_units_change_the_printout_not_the_csv(capsys, tmp_path):
    (_, us), out_us = excursion(capsys, tmp_path, "bump-6x3in", "--units", "us", name="us.csv")
    (_, si), out_si = excursion(capsys, tmp_path, "bump-6x3in", "--units", "si", name="si.csv")
    np.testing.assert_array_equal(us, si)
    assert "lbf" in out_us and "kN" not in out_us
    assert "kN" in out_si and "lbf" not in out_si


def test_side_selects_the_profile_of_a_one_sided_runway(capsys, tmp_path):
    (_, left), _ = excursion(capsys, tmp_path, "one-side-bump", "--side", "left", name="l.csv")
    (_, right), _ = excursion(capsys, tmp_path, "one-side-bump", "--side", "right", name="r.csv")
    assert np.ptp(left[:, 2]) > 1000.0
    assert np.ptp(right[:, 2]) == 0.0  # the right side is level


def test_excursion_csv_to_stdout_is_pure_csv(capsys):
    rc, out, err = run_cli(capsys, "excursion", TIRE, RUNWAYS / "bump-6x3in.yaml", "--axle-height", AXLE,
                           "--from", "99.5 m", "--to", "100.5 m", "--step", "0.1 m", "--csv", "-")
    assert rc == 0
    lines = out.strip().splitlines()
    assert lines[0] == EXCURSION_HEADER
    assert len(lines) == 1 + 11  # header and one row per position, nothing else
    assert "Excursion of" in err  # the summary for people goes to stderr instead


def test_load_deflection_csv_to_stdout_is_pure_csv(capsys):
    rc, out, err = run_cli(capsys, "load-deflection", TIRE, "--to", "14 in", "--step", "0.2 in", "--csv", "-")
    assert rc == 0
    lines = out.strip().splitlines()
    assert lines[0].startswith(LOAD_DEFLECTION_HEADER_START)
    assert len(lines) == 1 + 71
    assert "Flat-surface load-deflection" in err


# --------------------------------------------------------------------------
# load-deflection CSV
# --------------------------------------------------------------------------
def test_load_deflection_csv_reproduces_lt_and_lb(capsys, tmp_path):
    csv = tmp_path / "ld.csv"
    rc, out, err = run_cli(capsys, "load-deflection", TIRE, "--to", "14 in", "--step", "0.2 in", "--csv", csv)
    assert rc == 0, err
    header, data = read_csv(csv)
    assert header.startswith(LOAD_DEFLECTION_HEADER_START)
    assert data.shape[0] == 71  # 0 to 14 in in steps of 0.2 in
    d = data[:, 0]
    np.testing.assert_allclose(d, 0.2 * IN * np.arange(71), rtol=1e-9, atol=1e-15)
    assert data[0, 1] == 0.0 and data[0, 6] == 0.0
    i_t, i_b = 67, 70  # 13.4 in and 14 in
    assert d[i_t] == pytest.approx(13.4 * IN, rel=1e-9)
    assert d[i_b] == pytest.approx(14.0 * IN, rel=1e-9)
    for col in (1, 6):  # pneumatic and spring vertical load
        assert data[i_t, col] == pytest.approx(110000 * LBF, rel=1e-9)
        assert data[i_b, col] == pytest.approx(130000 * LBF, rel=1e-9)
    # no bottoming load before B_t, some after it
    assert np.all(data[: i_t + 1, 5] == 0.0)
    assert data[i_b, 5] > 0.0
    assert "110,000 lbf" in out and "130,000 lbf" in out


def test_load_deflection_csv_equals_direct_library_call(capsys, tmp_path):
    csv = tmp_path / "ld.csv"
    rc, _, err = run_cli(capsys, "load-deflection", TIRE, "--to", "15 in", "--csv", csv)
    assert rc == 0, err
    _, data = read_csv(csv)
    assert data.shape == (201, 7)  # default step: --to / 200
    params = load_tire(TIRE)
    d = 15 * IN / 200 * np.arange(201)
    np.testing.assert_allclose(data[:, 0], d, rtol=1e-9, atol=1e-15)
    p = PneumaticTire(params).flat_curve(d)
    s = SpringTire(params).load(d)
    for k, want in enumerate([p.vertical, p.pressure, p.footprint_area, p.lost_volume_fraction,
                              p.bottoming_vertical, s], start=1):
        np.testing.assert_allclose(data[:, k], want, rtol=1e-9, atol=1e-12 * np.max(np.abs(want)))
    assert np.all(np.diff(data[:, 1]) > 0)  # load rises with deflection


# --------------------------------------------------------------------------
# plots
# --------------------------------------------------------------------------
MAGIC = {
    "png": lambda b: b.startswith(b"\x89PNG\r\n\x1a\n"),
    "pdf": lambda b: b.startswith(b"%PDF-") and b.rstrip().endswith(b"%%EOF"),
    "svg": lambda b: b.lstrip().startswith((b"<?xml", b"<svg")) and b"<svg" in b and b"</svg>" in b,
}


@pytest.mark.parametrize("ext", sorted(MAGIC))
def test_excursion_plot_is_written(capsys, tmp_path, ext):
    plot = tmp_path / f"excursion.{ext}"
    rc, out, err = run_cli(capsys, "excursion", TIRE, RUNWAYS / "dip-20x3in.yaml", "--axle-height", AXLE,
                           "--from", "99 m", "--to", "101.5 m", "--step", "1 in", "--plot", plot)
    assert rc == 0, err
    data = plot.read_bytes()
    assert len(data) > 2000
    assert MAGIC[ext](data)
    assert f"wrote {plot}" in out


@pytest.mark.parametrize("ext", sorted(MAGIC))
def test_load_deflection_plot_is_written(capsys, tmp_path, ext):
    plot = tmp_path / f"ld.{ext}"
    rc, out, err = run_cli(capsys, "load-deflection", TIRE, "--to", "15 in", "--plot", plot, "--units", "si")
    assert rc == 0, err
    data = plot.read_bytes()
    assert len(data) > 2000
    assert MAGIC[ext](data)


# --------------------------------------------------------------------------
# help
# --------------------------------------------------------------------------
@pytest.mark.parametrize("command", ["excursion", "load-deflection"])
def test_subcommand_help_exits_0_and_mentions_units(capsys, command):
    with pytest.raises(SystemExit) as exc:
        main([command, "--help"])
    assert exc.value.code == 0
    out = capsys.readouterr().out
    assert f"taxi-sim {command}" in out
    assert "--units" in out and "SI units" in out
    assert "in'" in out  # an example with a unit, e.g. '14 in'


def test_check_and_top_level_help_exit_0(capsys):
    for argv in (["check", "--help"], ["--help"]):
        with pytest.raises(SystemExit) as exc:
            main(argv)
        assert exc.value.code == 0
    out = capsys.readouterr().out
    assert "bare number is SI" in out


# --------------------------------------------------------------------------
# the installed program, in a subprocess
# --------------------------------------------------------------------------
def test_subprocess_excursion_matches_in_process(capsys, tmp_path):
    (_, ref), _ = excursion(capsys, tmp_path, "bump-36x3in", name="in-process.csv", step="0.25 in")
    csv = tmp_path / "subprocess.csv"
    proc = subprocess.run(taxi_sim_command() + [
        "excursion", str(TIRE), str(RUNWAYS / "bump-36x3in.yaml"), "--axle-height", AXLE, "--from", "99 m",
        "--to", "102 m", "--step", "0.25 in", "--csv", str(csv)], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr == ""
    assert "Excursion of" in proc.stdout
    header, data = read_csv(csv)
    assert header == EXCURSION_HEADER
    np.testing.assert_array_equal(data, ref)


def test_subprocess_load_deflection_and_help(tmp_path):
    csv = tmp_path / "ld.csv"
    plot = tmp_path / "ld.png"
    proc = subprocess.run(taxi_sim_command() + ["load-deflection", str(TIRE), "--to", "14 in", "--step", "0.2 in",
                                                "--csv", str(csv), "--plot", str(plot)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    header, data = read_csv(csv)
    assert header.startswith(LOAD_DEFLECTION_HEADER_START)
    assert data[67, 1] == pytest.approx(110000 * LBF, rel=1e-9)
    assert MAGIC["png"](plot.read_bytes())
    proc = subprocess.run(taxi_sim_command() + ["excursion", "--help"], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0
    assert "--axle-height" in proc.stdout and "units" in proc.stdout
