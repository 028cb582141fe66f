"""Shared helpers of the benchmark scripts (CPU time, medians, temporary inputs)."""

from __future__ import annotations

import os
import statistics
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

# The commands measured run Python as a user's installation does, with its bytecode cache: an environment
# with PYTHONDONTWRITEBYTECODE set (some sandboxes and containers) recompiles every module of an editable
# install at every start (about 0.1 s here).
os.environ.pop("PYTHONDONTWRITEBYTECODE", None)


def cpu_median(fn, repeats):
    """Median CPU seconds of ``fn()`` over ``repeats`` calls, and the list."""
    runs = []
    for _ in range(repeats):
        c0 = time.process_time()
        fn()
        runs.append(time.process_time() - c0)
    return statistics.median(runs), runs


def write_scenario(folder: Path, name: str, runway: Path, speed="60 kn", start_x="30 m", duration="2 s",
                   rate="1000 Hz", aircraft=ROOT / "aircraft" / "transport-400k.yaml") -> Path:
    path = folder / f"{name}.yaml"
    path.write_text(f"aircraft: {aircraft}\nrunway: {runway}\nspeed: {speed}\nstart_x: {start_x}\n"
                    f"duration: {duration}\noutput: {{rate: {rate}}}\n", encoding="utf-8")
    return path


LONG_SCENARIO = ROOT / "benchmarks" / "data" / "long-120s-1khz.yaml"
BENCH_SCENARIO = ROOT / "scenarios" / "benchmark-60kt-ramp.yaml"


def taxi_sim(*args) -> list[str]:
    """The command line of ``taxi-sim ARGS`` with this interpreter."""
    import sys

    return [sys.executable, "-m", "taxi_sim.cli", *map(str, args)]


def wall_runs(cmd, repeats, env=None):
    """Wall seconds of ``cmd`` (a fresh process each time), and the CPU of the process tree."""
    import os
    import resource
    import subprocess

    walls, cpus = [], []
    for _ in range(repeats):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, env={**os.environ, **(env or {})})
        walls.append(time.perf_counter() - t0)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpus.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
    return walls, cpus


def load_note() -> str:
    """The machine's 1-minute load average, which skews wall times on a shared machine."""
    import os

    return f"{os.cpu_count()} CPUs, 1-min load average {os.getloadavg()[0]:.2f}"


def med(values) -> float:
    return statistics.median(values)


def long_file(folder: Path) -> Path:
    """The 120-s, 1-kHz MCAP file (written by ``taxi-sim run`` if it is not in ``folder`` yet)."""
    import subprocess

    out = folder / "long-120s.mcap"
    if not out.exists():
        subprocess.run(taxi_sim("run", LONG_SCENARIO, "-o", out, "--quiet"), check=True)
    return out


def tree_input(src, path) -> Path:
    """``path`` (a file of this repository) in the repository whose ``src`` folder is ``src``: each tree runs
    its own input files (a previous release may not read this release's)."""
    return Path(src).resolve().parent / Path(path).resolve().relative_to(ROOT)



#: The --installed option's help (run_wall, run_phases, sim_rtf, long_run).
INSTALLED_HELP = ("also measure this tree as pip install makes it, its kernels compiled ahead of time "
                  "(built once per version of the sources, 2-3 minutes)")


def precompiled_site(src) -> str:
    """The source tree ``src`` as ``pip install`` makes it: a copy with its kernels compiled ahead of time.

    Built once per version of the package's sources (``python -m taxi_sim.precompile``, 2-3 minutes)
    in ``~/.cache/taxi-sim/bench-sites/``, beside links to the tree's input folders (so that
    :func:`tree_input` finds them); returns the folder to put on PYTHONPATH.
    """
    import hashlib
    import os
    import shutil
    import subprocess
    import sys

    src = Path(src).resolve()
    digest = hashlib.sha1()
    for f in sorted((src / "taxi_sim").rglob("*.py")):
        digest.update(str(f.relative_to(src)).encode())
        digest.update(f.read_bytes())
    base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "taxi-sim" / "bench-sites"
    site = base / digest.hexdigest()[:16]
    if not (site / "src" / "taxi_sim" / "kernels" / "aot.json").exists():
        tmp = base / f".{site.name}.{os.getpid()}"
        shutil.rmtree(tmp, ignore_errors=True)
        shutil.copytree(src / "taxi_sim", tmp / "src" / "taxi_sim",
                        ignore=shutil.ignore_patterns("__pycache__", "_aot.*", "aot.json"))
        for d in ("aircraft", "runways", "scenarios", "benchmarks"):
            if (src.parent / d).exists():
                (tmp / d).symlink_to(src.parent / d)
        print(f"compiling the kernels of {src} ahead of time into {site} (2-3 minutes, once)", file=sys.stderr)
        subprocess.run([sys.executable, "-m", "taxi_sim.precompile", "--out", str(tmp / "src" / "taxi_sim" / "kernels"),
                        "--inputs", str(src.parent)], check=True,
                       env={**os.environ, "PYTHONPATH": str(tmp / "src"), "NUMBA_CACHE_DIR": str(tmp / "numba")})
        shutil.rmtree(tmp / "numba", ignore_errors=True)
        if site.exists():
            shutil.rmtree(tmp)
        else:
            os.rename(tmp, site)
    return str(site / "src")
