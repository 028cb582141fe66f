"""SIGTERM and SIGINT to `taxi-sim sweep --workers 2`: no process left, finished cases kept, a valid table.

The sweep (24 cases of the test tricycle over the 6 x 3-in bump, 4 s each at 500 Hz) runs in a
subprocess; once two case records exist the signal goes to the sweep's process only (as `kill`
sends it) and the test checks: exit status 128 + N; every process the sweep had started
(the worker and multiprocessing's resource tracker) has ended; every record in cases/ is a
whole JSON file; results.csv holds exactly the finished cases; stderr says how to resume; and
running the same command again runs only the cases left.
"""

from __future__ import annotations

import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BASE = ROOT / "tests" / "data" / "scenario-bump.yaml"
SPEED_KN = range(30, 102, 3)  # 24 cases
SPEEDS = ", ".join(f"'{v} kn'" for v in SPEED_KN)


def _children(pid: int) -> set[int]:
    """Every descendant of a process (Linux /proc)."""
    out, todo = set(), [pid]
    while todo:
        p = todo.pop()
        for task in Path(f"/proc/{p}/task").glob("*"):
            try:
                kids = [int(k) for k in (task / "children").read_text().split()]
            except OSError:
                continue
            for k in kids:
                if k not in out:
                    out.add(k)
                    todo.append(k)
    return out


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().split(")")[-1].split()[0]
    except OSError:
        return False
    return state != "Z"


@pytest.mark.skipif(not Path("/proc/self/task").exists(), reason="needs Linux /proc")
@pytest.mark.parametrize("signum, start", [(signal.SIGTERM, "fork"), (signal.SIGINT, "fork"),
                                           (signal.SIGTERM, "spawn")],
                         ids=["SIGTERM", "SIGINT", "SIGTERM-spawned-workers"])
def test_signal_stops_workers_keeps_cases_and_says_how_to_resume(tmp_path, signum, start):
    sweep = tmp_path / "signals.yaml"
    sweep.write_text(f"base: {BASE.as_posix()}\naxes:\n  speed: [{SPEEDS}]\nstart_x: 95 m\nduration: 4 s\n"
                     "output: {rate: 500 Hz}\n", encoding="utf-8")
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "taxi_sim.cli", "sweep", str(sweep), "--out", str(out), "--workers", "2"]
    env = {**os.environ, "TAXI_SIM_SWEEP_START": start}  # spawned workers bring multiprocessing's resource tracker
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    seen: set[int] = set()
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and proc.poll() is None:
            seen |= _children(proc.pid)
            if len(list((out / "cases").glob("*.json"))) >= 2 and seen:
                break
            time.sleep(0.05)
        assert proc.poll() is None, "the sweep ended before the signal: make its cases longer"
        seen |= _children(proc.pid)
        proc.send_signal(signum)
        stdout, stderr = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == 128 + signum, stderr
    assert "Traceback" not in stderr
    assert "run the same command again to resume" in stderr
    time.sleep(0.5)
    left = [p for p in seen if _alive(p)]
    assert not left, f"processes left running: {left}"
    records = sorted((out / "cases").glob("*.json"))
    assert records and not list((out / "cases").glob(".*.tmp"))
    finished = {json.loads(p.read_text())["id"] for p in records}
    with open(out / "results.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert {r["case_id"] for r in rows} == finished and all(r["status"] == "ok" for r in rows)
    n = len(SPEED_KN)
    assert f"{len(finished)} of {n} cases finished" in stderr
    # resuming runs only the cases left
    rerun = subprocess.run(cmd + ["--workers", "1"], capture_output=True, text=True, timeout=300)
    assert rerun.returncode == 0, rerun.stderr
    assert f"{n - len(finished)} run now, {len(finished)} done before" in rerun.stdout
    with open(out / "results.csv", newline="") as f:
        assert len(list(csv.DictReader(f))) == n
    assert os.path.getsize(out / "results.csv") > 100


@pytest.mark.skipif(not hasattr(os, "killpg"), reason="needs process groups")
@pytest.mark.parametrize("text", ["axes: [not, a, mapping]\n", "base: missing.yaml\naxes: {speed: ['60 kn']}\n"])
def test_a_bad_sweep_file_leaves_no_process(tmp_path, text):
    """A sweep file refused with --workers 2: one line, exit 2, nothing of the command left running."""
    sweep = tmp_path / "bad.yaml"
    sweep.write_text(text, encoding="utf-8")
    proc = subprocess.Popen([sys.executable, "-m", "taxi_sim.cli", "sweep", str(sweep), "--out",
                             str(tmp_path / "o"), "--workers", "2"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, start_new_session=True)
    _, stderr = proc.communicate(timeout=120)
    assert proc.returncode == 2, stderr
    assert "Traceback" not in stderr and len(stderr.strip().splitlines()) == 1, stderr
    time.sleep(0.3)
    with pytest.raises(ProcessLookupError):  # nothing of its process group is left
        os.killpg(proc.pid, 0)
