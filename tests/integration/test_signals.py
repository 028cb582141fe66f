"""Signals stop any run within a second with a finished file; a piped run says where it is (real processes).

Issues 14 and 22: SIGTERM, SIGINT and SIGHUP stop a run where they land (held
only while a batch of the MCAP file is written, see taxi_sim.interrupts), so
the run stops and its file is finished as 'interrupted'; with no file open yet
(loading, the first numba compile) the process leaves at once, its lock
removed.  The limit is the README's promise, one second, measured from the
signal to the end of the process, on the shared machine under the load of
the test suite itself (0.09-0.16 s measured at a 1-minute load of 6.5 on 2
cores; 0.04-0.56 s during a compile).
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


#: The README's promise: a signal stops any run, with a finished file, within this [s].
PROMISE_S = 1.0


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


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT, signal.SIGHUP], ids=["SIGTERM", "SIGINT", "SIGHUP"])
def test_a_signal_stops_a_long_run_within_a_second_with_an_interrupted_file(tmp_path, sig):
    out = tmp_path / "run.mcap"
    out.write_bytes(MAGIC + b" an older run")  # so the interrupted run goes beside it
    proc = start(["run", scenario(tmp_path), "-o", out, "--quiet"])
    wait_until_running(proc, out)
    time.sleep(0.5)
    took, _, stderr = stop_and_time(proc, sig)
    assert took < PROMISE_S, f"took {took:.2f} s to stop"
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
    assert took < PROMISE_S, f"took {took:.2f} s to stop"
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
    assert took < PROMISE_S, f"took {took:.2f} s to stop"
    assert proc.returncode == 128 + signal.SIGTERM, stderr
    assert stderr.strip().splitlines()[-1] == "taxi-sim: interrupted by SIGTERM" and "Traceback" not in stderr
    assert os.listdir(tmp_path) == []


def test_a_long_run_stops_at_once_after_its_file_is_finished(tmp_path):
    """Issue 22: after 40 s of a 3600-s run the file was finished in 0.3 s, then the process read it all back
    at 100 % CPU for 23-28 s; the check now reads the summary alone, so the process ends with its file."""
    out = tmp_path / "long.mcap"
    proc = start(["run", scenario(tmp_path, duration="3600 s", rate="1000 Hz"), "-o", out, "--quiet"])
    wait_until_running(proc, out)
    time.sleep(8.0)  # tens of MB written: a read-back of the whole file would take seconds
    took, _, stderr = stop_and_time(proc, signal.SIGTERM)
    assert took < PROMISE_S, f"took {took:.2f} s to stop"
    assert proc.returncode == 128 + signal.SIGTERM, stderr
    run = read_mcap(out)
    assert run.status == "interrupted" and run.times[-1] > 1.0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["long.mcap", "long.yaml"]


def test_a_signal_during_the_first_compile_stops_the_run_within_a_second(tmp_path):
    """Issue 22: with an empty numba cache SIGTERM was ignored for the 20 s of compiling and the run completed.
    Now the process leaves at once (no file is open yet), its lock removed, nothing else left."""
    out = tmp_path / "cold.mcap"
    # numba's compilation, also where an install compiled the kernels ahead of time
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "empty-cache"), TAXI_SIM_KERNELS="numba")
    proc = subprocess.Popen(taxi_sim_command() + ["run", str(scenario(tmp_path, duration="2 s")), "-o", str(out)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    t0 = time.monotonic()
    while not (tmp_path / "cold.mcap.lock").exists():  # the model is built and the output claimed: compiling next
        if proc.poll() is not None or time.monotonic() - t0 > 120:
            proc.kill()
            pytest.fail(f"the run did not reach its compile: {proc.communicate()}")
        time.sleep(0.02)
    time.sleep(2.0)  # inside numba's compile of the stepper (tens of seconds on an empty cache)
    if proc.poll() is not None:
        pytest.skip("the compile ended before the signal could be sent")
    took, _, stderr = stop_and_time(proc, signal.SIGTERM)
    assert took < PROMISE_S, f"took {took:.2f} s to stop"
    assert proc.returncode == 128 + signal.SIGTERM, stderr
    assert "interrupted by SIGTERM" in stderr and "Traceback" not in stderr and "internal error" not in stderr
    left = sorted(p.name for p in tmp_path.iterdir() if p.name != "empty-cache")
    assert left == ["long.yaml"], left  # no lock, no .partial, no .reserve


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGHUP], ids=["SIGTERM", "SIGHUP"])
def test_a_signal_while_loading_stops_within_a_second(tmp_path, sig):
    """Loading a large measured profile (a 4-km CSV) with the run not yet claimed: one line, nothing left."""
    long_rw = ROOT / "benchmarks" / "data" / "long-rough-4km.yaml"
    out = tmp_path / "load.mcap"
    proc = start(["run", scenario(tmp_path, runway=long_rw), "-o", out, "--quiet"])
    time.sleep(0.8)  # imports and reading the inputs
    if proc.poll() is not None:
        pytest.skip("the command ended before the signal could be sent")
    took, _, stderr = stop_and_time(proc, sig)
    assert took < PROMISE_S, f"took {took:.2f} s to stop"
    assert proc.returncode in (128 + sig, -sig), stderr  # -sig: before Python installed its handlers
    assert "Traceback" not in stderr
    assert sorted(p.name for p in tmp_path.iterdir()) in (["long.yaml"], ["load.interrupted.mcap", "long.yaml"],
                                                         ["load.mcap", "long.yaml"])
