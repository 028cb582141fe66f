"""The operating system's errors: one line and exit 2 before the work, exit 1 after it, never a traceback.

Issue 14: a read-only output folder, a full disk (a 200-kB tmpfs, mounted
when the tests run as root), a file name too long once the temporary suffix
is added, a folder where a file would go, a deleted working folder.
"""

from __future__ import annotations

import contextlib
import os
import subprocess
from pathlib import Path

import pytest

from taxi_sim import read_mcap

from clitools import assert_one_line_error, run_cli, taxi_sim_command

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data"
TIRE = DATA / "tire-c130.yaml"


def scenario(folder, duration="0.05 s"):
    path = Path(folder) / "flat.yaml"
    path.write_text(f"aircraft: {DATA / 'tricycle.yaml'}\nrunway: {ROOT / 'runways' / 'flat.yaml'}\n"
                    f"speed: 60 kn\nstart_x: 100 m\nduration: {duration}\noutput: {{rate: 1000 Hz}}\n")
    return path


@contextlib.contextmanager
def tmpfs(folder, *options, size="200k"):
    """A small tmpfs mounted at ``folder`` (root only; the test is skipped otherwise)."""
    folder.mkdir()
    if os.geteuid() != 0:
        pytest.skip("mounting a tmpfs needs root")
    opts = ",".join((f"size={size}",) + options)
    done = subprocess.run(["mount", "-t", "tmpfs", "-o", opts, "tmpfs", str(folder)], capture_output=True)
    if done.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {done.stderr.decode(errors='replace').strip()}")
    try:
        yield folder
    finally:
        subprocess.run(["umount", "-l", str(folder)], capture_output=True)


def cli(*argv, cwd=None):
    p = subprocess.run(taxi_sim_command() + [str(a) for a in argv], capture_output=True, text=True, timeout=300,
                       cwd=cwd)
    return p.returncode, p.stdout, p.stderr


# --------------------------------------------------------------------------
# a read-only folder
# --------------------------------------------------------------------------
@pytest.mark.parametrize("command", ["run", "load-deflection", "excursion"])
def test_a_read_only_output_folder_is_bad_input(tmp_path, capsys, command):
    with tmpfs(tmp_path / "ro", "ro") as ro:
        argv = {"run": ["run", scenario(tmp_path), "-o", ro / "run.mcap", "--quiet"],
                "load-deflection": ["load-deflection", TIRE, "--to", "10 in", "--csv", ro / "x.csv"],
                "excursion": ["excursion", TIRE, ROOT / "runways" / "bump-6x3in.yaml", "--axle-height", "24 in",
                              "--from", "99 m", "--to", "100 m", "--step", "1 in", "--plot", ro / "x.png"]}[command]
        rc, out, err = run_cli(capsys, *argv)
        assert_one_line_error(rc, out, err, str(ro), "not writable")
        assert os.listdir(ro) == []


# --------------------------------------------------------------------------
# a full disk
# --------------------------------------------------------------------------
def test_a_disk_too_full_to_start_a_run_is_bad_input(tmp_path, capsys):
    with tmpfs(tmp_path / "full") as full:
        rc, out, err = run_cli(capsys, "run", scenario(tmp_path), "-o", full / "run.mcap", "--quiet")
        assert_one_line_error(rc, out, err, "run.mcap", "kB free", "at least 8 MiB")
        assert os.listdir(full) == []


def test_a_disk_that_fills_during_a_run_leaves_a_finished_file_that_says_why(tmp_path):
    """The run stops before the disk is full (8 MiB kept), so its file is finished and records why."""
    with tmpfs(tmp_path / "full", size="12m") as full:
        out = full / "run.mcap"
        rc, stdout, err = cli("run", scenario(tmp_path, duration="60 s"), "-o", out, "--quiet")
        assert rc == 1, err
        assert "Traceback" not in err and len(err.strip().splitlines()) == 1
        assert "the disk is nearly full" in err and f"{out} holds the run up to then and records why" in err
        run = read_mcap(out)
        assert run.status == "failed" and "the disk is nearly full" in run.reason
        assert len(run.times) > 1000  # about 4 MB of the run fitted
        assert sorted(os.listdir(full)) == ["run.mcap"]  # no partial, no reserve, no lock left


def test_a_full_disk_while_writing_a_csv_leaves_nothing_half_written(tmp_path):
    with tmpfs(tmp_path / "full") as full:
        (full / "filler").write_bytes(b"x" * (200 * 1024 - 4096 * 2))
        rc, stdout, err = cli("load-deflection", TIRE, "--to", "10 in", "--step", "0.001 in", "--csv",
                              full / "curve.csv")
        assert rc == 1, err
        assert "Traceback" not in err and len(err.strip().splitlines()) == 1
        assert str(full / "curve.csv") in err and "No space left on device" in err and "nothing was written" in err
        assert sorted(os.listdir(full)) == ["filler"]


# --------------------------------------------------------------------------
# names and folders
# --------------------------------------------------------------------------
def test_a_name_too_long_once_the_temporary_suffix_is_added(tmp_path, capsys):
    name = "r" * (255 - len(".mcap") - 5) + ".mcap"  # fits the file system, not with '.<pid>.<random>.partial'
    rc, out, err = run_cli(capsys, "run", scenario(tmp_path), "-o", tmp_path / name, "--quiet")
    assert_one_line_error(rc, out, err, "--output", "temporary suffix", "at most")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["flat.yaml"]


def test_a_folder_where_the_lock_file_goes(tmp_path, capsys):
    (tmp_path / "run.mcap.lock").mkdir()
    rc, out, err = run_cli(capsys, "run", scenario(tmp_path), "-o", tmp_path / "run.mcap", "--quiet")
    assert_one_line_error(rc, out, err, "run.mcap.lock", "is a folder")
    assert not (tmp_path / "run.mcap").exists()


def test_a_folder_where_the_output_goes(tmp_path, capsys):
    (tmp_path / "run.mcap").mkdir()
    rc, out, err = run_cli(capsys, "run", scenario(tmp_path), "-o", tmp_path / "run.mcap", "--quiet")
    assert_one_line_error(rc, out, err, "--output", "is a folder")


def test_a_file_where_the_output_folder_goes(tmp_path, capsys):
    (tmp_path / "out").write_text("a file\n")
    rc, out, err = run_cli(capsys, "run", scenario(tmp_path), "-o", tmp_path / "out" / "run.mcap", "--quiet")
    assert_one_line_error(rc, out, err, "--output", "is a file, not a folder")


@pytest.mark.parametrize("argv", [["run", "{sc}", "--quiet"], ["load-deflection", TIRE, "--to", "10 in", "--csv",
                                                                 "x.csv"]], ids=["run", "load-deflection"])
def test_a_deleted_working_folder(tmp_path, argv):
    sc = scenario(tmp_path)
    gone = tmp_path / "gone"
    gone.mkdir()
    words = [str(a).replace("{sc}", str(sc)) for a in argv]
    script = f"cd {gone} && rmdir {gone} && exec \"$@\""
    p = subprocess.run(["sh", "-c", script, "sh", *taxi_sim_command(), *words], capture_output=True, text=True,
                       timeout=300)
    assert p.returncode == 2, p.stderr
    assert "Traceback" not in p.stderr and len(p.stderr.strip().splitlines()) == 1
    assert "the current folder no longer exists" in p.stderr
