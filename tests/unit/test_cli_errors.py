"""taxi_sim.cli.errors.run_guarded: every error class becomes an exit status and one stderr line, never a traceback."""

from __future__ import annotations

import errno
import signal
import subprocess
from argparse import Namespace
from pathlib import Path

import pytest

from taxi_sim.cli.common import RunInterrupted
from taxi_sim.cli.errors import run_guarded, started
from taxi_sim.errors import InputError, SimulationError

from clitools import taxi_sim_command

ROOT = Path(__file__).resolve().parents[2]


def raising(exc, after_start=False):
    def func(args):
        if after_start:
            started(args)
        raise exc
    return func


CASES = {
    "input-error": (InputError("bad", file="f.yaml", key="k", line=3), False, 2, "taxi-sim: error: f.yaml:3: k: bad"),
    "simulation-error": (SimulationError("diverged", time=0.5), False, 1, "taxi-sim: run failed: t = 0.500000 s"),
    "os-error-before": (OSError(errno.EACCES, "Permission denied", "out.csv"), False, 2,
                        "taxi-sim: error: out.csv: Permission denied"),
    "os-error-after": (OSError(errno.ENOSPC, "No space left on device", "out.csv"), True, 1,
                       "taxi-sim: failed: out.csv: No space left on device"),
    "memory-before": (MemoryError(), False, 2, "ran out of memory reading the input"),
    "memory-after": (MemoryError(), True, 1, "ran out of memory during the run"),
    "recursion": (RecursionError("maximum recursion depth exceeded"), False, 2, "nested too deeply"),
    "sigint": (KeyboardInterrupt(), False, 130, "taxi-sim: interrupted"),
    "sigterm": (RunInterrupted(signal.SIGTERM), True, 143, "interrupted by SIGTERM"),
    "bug": (ZeroDivisionError("division by zero"), False, 1, "taxi-sim: internal error: ZeroDivisionError"),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_each_error_class(capsys, monkeypatch, case):
    monkeypatch.delenv("TAXI_SIM_TRACEBACK", raising=False)
    exc, after, code, text = CASES[case]
    assert run_guarded(raising(exc, after), Namespace()) == code
    out, err = capsys.readouterr()
    lines = err.strip().splitlines()
    assert len(lines) == 1 and text in lines[0], err
    assert "Traceback" not in err and out == ""


def test_a_bug_shows_its_traceback_when_asked(monkeypatch):
    monkeypatch.setenv("TAXI_SIM_TRACEBACK", "1")
    with pytest.raises(ZeroDivisionError):
        run_guarded(raising(ZeroDivisionError("x")), Namespace())


def test_a_broken_pipe_is_quiet():
    """``taxi-sim load-deflection ... --csv - | head -1``: exit 0, nothing on stderr."""
    cmd = " ".join(f"'{a}'" for a in taxi_sim_command() + [
        "load-deflection", str(ROOT / "tests" / "data" / "tire-c130.yaml"), "--to", "10 in", "--step", "0.001 in",
        "--csv", "-"])
    p = subprocess.run(["bash", "-c", f"set -o pipefail; {cmd} | head -1"], capture_output=True, text=True,
                       timeout=300)
    assert p.stdout.startswith("deflection_m,")
    assert p.stderr == "" and p.returncode == 0, (p.returncode, p.stderr)
