"""Signals stop any run within a second with a finished file; a piped run says where it is (real processes).

Issue 14, "hangs": SIGTERM and SIGINT are turned into KeyboardInterrupt by the
CLI at the run's progress callback, which the driver calls at least every
0.25 s of wall time (CONTRACTS: physics), so the run stops and its MCAP file
is finished as 'interrupted'.
"""

from __future__ import annotations

import os
import signal
import subprocess
import time
from pathlib import Path

import pytest

from taxi_sim import read_mcap

from clitools import taxi_sim_command

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data"
MAGIC = b"\x89MCAP0\r\n"


def scenario(folder, *, duration="600 s", rate="1000 Hz", runway=ROOT / "runways" / "flat.yaml",
             aircraft=DATA / "tricycle.yaml", start_x="100 m"):
    text = (f"aircraft: {aircraft}\nrunway: {runway}\nspeed: 60 kn\nstart_x: {start_x}\nduration: {duration}\n"
            f"output: {{rate: {rate}}}\n")
    path = Path(folder) / "long.yaml"
    path.write_text(text)
    return path


def stalling_aircraft(folder):
    """The test tricycle with a unit slip in the nose orifice (1e-9 in^2): its step size collapses on a bump."""
    text = (DATA / "tricycle.yaml").read_text().replace("    orifice_area: 0.5 in^2", "    orifice_area: 1.0e-9 in^2")
    text = text.replace("tire-c130.yaml", str(DATA / "tire-c130.yaml"))
    path = Path(folder) / "slip.yaml"
    path.write_text(text)
    return path


def start(argv):
    return subprocess.Popen(taxi_sim_command() + [str(a) for a in argv], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)


def wait_until_running(proc, out, timeout=90.0):
    """Until the run has written its first bytes (trim done, the integrator going)."""
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        if any(p.stat().st_size > 0 for p in out.parent.glob(out.name + ".*.partial")):
            return
        if proc.poll() is not None:
            pytest.fail(f"the run ended too soon: {proc.communicate()}")
        time.sleep(0.05)
    proc.kill()
    pytest.fail("the run did not start in time")


def stop_and_time(proc, sig):
    t0 = time.monotonic()
    proc.send_signal(sig)
    try:
        stdout, stderr = proc.communicate(timeout=10)
    except subprocess.TimeoutExpired:
        proc.kill()
        stdout, stderr = proc.communicate()
        pytest.fail(f"the run ignored {sig.name} for 10 s")
    return time.monotonic() - t0, stdout, stderr


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT], ids=["SIGTERM", "SIGINT"])
def test_a_signal_stops_a_long_run_within_two_seconds_with_an_interrupted_file(tmp_path, sig):
    out = tmp_path / "run.mcap"
    out.write_bytes(MAGIC + b" an older run")  # so the interrupted run goes beside it
    proc = start(["run", scenario(tmp_path), "-o", out, "--quiet"])
    wait_until_running(proc, out)
    time.sleep(0.5)
    took, _, stderr = stop_and_time(proc, sig)
    assert took < 2.0, f"took {took:.2f} s to stop"
    assert proc.returncode == 128 + sig, stderr
    assert "Traceback" not in stderr and sig.name in stderr
    kept = tmp_path / "run.interrupted.mcap"
    assert str(kept) in stderr
    run = read_mcap(kept)
    assert run.status == "interrupted" and sig.name in run.reason
    assert out.read_bytes() == MAGIC + b" an older run"
    assert not list(tmp_path.glob("*.partial")) and not list(tmp_path.glob("*.lock"))


def test_a_signal_stops_a_run_whose_integrator_makes_no_progress(tmp_path):
    sc = scenario(tmp_path, aircraft=stalling_aircraft(tmp_path), runway=ROOT / "runways" / "bump-6x3in.yaml",
                  start_x="98 m", rate="1 Hz", duration="10 s")
    out = tmp_path / "stall.mcap"
    proc = start(["run", sc, "-o", out, "--quiet"])
    wait_until_running(proc, out)
    time.sleep(3.0)  # the nose tire is on the bump: steps of nanoseconds, no output sample for minutes
    if proc.poll() is not None:  # the stepper stopped itself (a stall detector): also fine, if it said why
        stdout, stderr = proc.communicate()
        assert proc.returncode == 1 and "Traceback" not in stderr, stderr
        return
    took, _, stderr = stop_and_time(proc, signal.SIGTERM)
    assert took < 2.0, f"took {took:.2f} s to stop"
    assert proc.returncode == 128 + signal.SIGTERM, stderr
    assert read_mcap(out).status == "interrupted"


def test_a_piped_run_prints_progress_on_stderr_every_few_seconds(tmp_path):
    out = tmp_path / "run.mcap"
    proc = start(["run", scenario(tmp_path, duration="3600 s", rate="100 Hz"), "-o", out])  # pipes, not terminals
    wait_until_running(proc, out)
    time.sleep(5.0)
    _, stdout, stderr = stop_and_time(proc, signal.SIGTERM)
    lines = [line for line in stderr.splitlines() if line.startswith("taxi-sim: simulating: t = ")]
    assert len(lines) >= 2, stderr
    assert "/ 3600.000 s" in lines[0] and "wall time" in lines[0]
    assert "\r" not in stderr  # no terminal control characters in a log


def test_sigterm_outside_a_run_is_an_interrupt_too(tmp_path):
    """A long load-deflection (millions of deflections) stopped by SIGTERM: exit 143, one line, no temporary file."""
    csv = tmp_path / "curve.csv"
    proc = start(["load-deflection", DATA / "tire-c130.yaml", "--to", "14 in", "--step", "3e-6 in", "--csv", csv])
    time.sleep(4.0)
    if proc.poll() is not None:
        pytest.skip("the curve was computed before the signal could be sent")
    took, _, stderr = stop_and_time(proc, signal.SIGTERM)
    assert took < 5.0  # taken when the current compiled call returns (a first run may still be compiling)
    assert proc.returncode == 128 + signal.SIGTERM, stderr
    assert stderr.strip().splitlines()[-1] == "taxi-sim: interrupted by SIGTERM" and "Traceback" not in stderr
    assert os.listdir(tmp_path) == []
