#!/usr/bin/env python
"""Start-up: what ``taxi-sim run`` imports and what it costs (``python -X importtime``).

Runs ``taxi-sim run scenarios/benchmark-60kt-ramp.yaml`` once with ``-X importtime`` and prints
the slowest top-level imports (cumulative microseconds, as Python reports them) and whether the
modules a run should not need (scipy.integrate, pint, matplotlib) were imported; then the median
wall time of ``taxi-sim --help`` over ``--repeat`` fresh processes.

    python benchmarks/startup.py
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from _common import BENCH_SCENARIO, load_note, med, taxi_sim, wall_runs

NOT_NEEDED = ("scipy.integrate", "pint", "matplotlib")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--top", type=int, default=15)
    p.add_argument("--json")
    args = p.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [sys.executable, "-X", "importtime", *taxi_sim("run", BENCH_SCENARIO, "-o", Path(tmp) / "b.mcap",
                                                                 "--quiet")[1:]]
        err = subprocess.run(cmd, capture_output=True, text=True, check=True, env=os.environ).stderr
    rows = []
    for line in err.splitlines():
        if not line.startswith("import time:") or "cumulative" in line:
            continue
        _, cum_us, name = line[len("import time:"):].split("|")
        depth = (len(name) - len(name.lstrip()) - 1) // 2  # two spaces per level of nesting
        rows.append((int(cum_us), depth, name.strip()))
    top = sorted((r for r in rows if r[1] <= 1), reverse=True)[:args.top]
    names = {r[2] for r in rows}
    print(f"taxi-sim run {BENCH_SCENARIO.name}: slowest top-level imports ({load_note()})")
    for cum, _, name in top:
        print(f"  {cum / 1e6:7.3f} s  {name}")
    for mod in NOT_NEEDED:
        print(f"  {mod}: {'IMPORTED' if mod in names else 'not imported'}")
    walls, _ = wall_runs(taxi_sim("--help"), args.repeat)
    print(f"taxi-sim --help: {med(walls):.2f} s wall (median of {args.repeat})")
    if args.json:
        import json

        report = {"top": top, "not_needed": {m: m in names for m in NOT_NEEDED}, "help_wall_s": med(walls)}
        Path(args.json).write_text(json.dumps(report, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
