"""Runs that are interrupted, killed or fail lose nothing, and never overwrite a good file by accident."""

import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from taxi_sim import read_mcap
from taxi_sim.cli import main

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data"
RUN = [sys.executable, "-c", "from taxi_sim.cli import main; raise SystemExit(main())", "run"]


def long_scenario(tmp_path, duration="600 s"):
    text = (DATA / "scenario-flat.yaml").read_text().replace("duration: 0.5 s", f"duration: {duration}")
    text = text.replace("output: {rate: 200 Hz}", "output: {rate: 1000 Hz}")
    text = text.replace("tricycle.yaml", str(DATA / "tricycle.yaml")).replace(
        "../../runways/flat.yaml", str(ROOT / "runways" / "flat.yaml"))
    path = tmp_path / "long.yaml"
    path.write_text(text)
    return path


def partials(out):
    """The ``.partial`` files of an output name (``<name>.<pid>.<random>.partial``)."""
    return sorted(out.parent.glob(out.name + ".*.partial"))


def start_and_wait(argv, out, min_bytes=200_000, timeout=60.0):
    """Start a run writing ``out`` and wait until its ``.partial`` holds ``min_bytes``."""
    proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        found = partials(out)
        if found and found[0].stat().st_size > min_bytes:
            return proc
        if proc.poll() is not None:
            pytest.fail(f"the run ended before it could be interrupted: {proc.communicate()}")
        time.sleep(0.05)
    proc.kill()
    pytest.fail("the run wrote nothing in time")


@pytest.mark.parametrize("sig, code, name", [(signal.SIGTERM, 128 + signal.SIGTERM, "SIGTERM"),
                                             (signal.SIGINT, 130, "SIGINT")])
def test_sigterm_and_sigint_finish_the_file(tmp_path, sig, code, name):
    out = tmp_path / "run.mcap"
    proc = start_and_wait(RUN + [str(long_scenario(tmp_path)), "--output", str(out), "--quiet"], out)
    proc.send_signal(sig)
    stdout, stderr = proc.communicate(timeout=60)
    assert proc.returncode == code, stderr
    assert "Traceback" not in stderr and name in stderr
    run = read_mcap(out)
    assert run.status == "interrupted" and name in run.reason
    t = run.times
    assert 0.1 < t[-1] < 600.0
    assert len(t) == int(round(t[-1] * 1000)) + 1  # every sample up to the interruption
    assert not partials(out) and not Path(str(out) + ".lock").exists()


def test_sigkill_leaves_completed_chunks_that_the_reader_recovers(tmp_path):
    out = tmp_path / "run.mcap"
    proc = start_and_wait(RUN + [str(long_scenario(tmp_path)), "--output", str(out), "--quiet"], out,
                          min_bytes=400_000)
    time.sleep(0.5)
    proc.send_signal(signal.SIGKILL)
    proc.communicate(timeout=30)
    assert not out.exists()
    (partial,) = partials(out)
    run = read_mcap(partial)
    assert run.status == "incomplete"
    t = run.times
    assert len(t) > 100 and t[-1] > 0.1
    assert (abs(run["/stations"]["pilot_accel_g"]) < 1e-3).all()
    # the inputs were written first and survive too
    assert "aircraft/tricycle.yaml" in run.attachments and "trim" in run.metadata


def test_a_failed_run_does_not_replace_a_good_file(tmp_path, capsys, soft_stop_scenario):
    out = tmp_path / "run.mcap"
    assert main(["run", str(DATA / "scenario-flat.yaml"), "--output", str(out), "--quiet"]) == 0
    good = out.read_bytes()
    assert main(["run", str(soft_stop_scenario), "--output", str(out), "--quiet"]) == 1
    err = capsys.readouterr().err
    assert out.read_bytes() == good
    failed = tmp_path / "run.failed.mcap"
    assert str(failed) in err and "kept" in err
    assert read_mcap(failed).status == "failed"
    # with --force the failed run replaces it
    assert main(["run", str(soft_stop_scenario), "--output", str(out), "--quiet", "--force"]) == 1
    assert read_mcap(out).status == "failed"


def test_a_good_run_replaces_the_file_only_when_it_has_finished(tmp_path):
    out = tmp_path / "run.mcap"
    old = b"\x89MCAP0\r\n old"  # starts as an MCAP file does (another kind would need --force)
    out.write_bytes(old)
    proc = start_and_wait(RUN + [str(long_scenario(tmp_path, "100 s")), "--output", str(out), "--quiet"], out,
                          min_bytes=50_000)
    assert out.read_bytes() == old  # still the old file while the new one is written
    proc.communicate(timeout=120)
    assert proc.returncode == 0
    assert read_mcap(out).status == "ok"


def test_output_must_be_an_mcap_file(tmp_path, capsys):
    assert main(["run", str(DATA / "scenario-flat.yaml"), "--output", str(tmp_path / "x.csv")]) == 2
    assert "--output" in capsys.readouterr().err
