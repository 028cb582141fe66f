#!/usr/bin/env python
"""Whole-command wall time of ``taxi-sim run`` on the 2-s bench-mark (issue 13 target <= 1.2 s, aim 0.7 s).

Each run is a fresh process writing its MCAP file, as a user runs it: interpreter start-up,
imports, reading the inputs, loading the compiled code, trim, integration, writing. The
bench-mark is ``scenarios/benchmark-60kt-ramp.yaml`` (23 topics at 1 kHz, 46,023 messages).
Reported: the median wall and CPU time over ``--repeat`` runs, and ``taxi-sim --help`` (start-up
alone) measured in the same loop. Figures depend on the machine's load, which is printed.

    python benchmarks/run_wall.py --repeat 7
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

from _common import BENCH_SCENARIO, load_note, med, taxi_sim, wall_runs


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--repeat", type=int, default=7)
    p.add_argument("--json")
    args = p.parse_args(argv)
    note0 = load_note()
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "bm.mcap"
        taxi_sim_run = taxi_sim("run", BENCH_SCENARIO, "-o", out, "--quiet", "--force")
        wall_runs(taxi_sim_run, 1)  # the compiled code in the cache, the files in the page cache
        runs, helps = {"wall": [], "cpu": []}, {"wall": [], "cpu": []}
        for _ in range(args.repeat):  # alternating, so that both see the same load
            w, c = wall_runs(taxi_sim_run, 1)
            runs["wall"] += w
            runs["cpu"] += c
            w, c = wall_runs(taxi_sim("--help"), 1)
            helps["wall"] += w
            helps["cpu"] += c
    report = {"run_wall_s": med(runs["wall"]), "run_cpu_s": med(runs["cpu"]), "help_wall_s": med(helps["wall"]),
              "help_cpu_s": med(helps["cpu"]), "runs": runs, "machine": [note0, load_note()]}
    print(f"taxi-sim run {BENCH_SCENARIO.name} (2 s simulated, 1 kHz, MCAP written), medians of {args.repeat} "
          f"({note0} before, {load_note()[-4:]} after)")
    print(f"  whole command   wall {report['run_wall_s']:.2f} s   CPU {report['run_cpu_s']:.2f} s   "
          f"real-time factor {2.0 / report['run_wall_s']:.2f}")
    print(f"  taxi-sim --help wall {report['help_wall_s']:.2f} s   CPU {report['help_cpu_s']:.2f} s")
    if args.json:
        Path(args.json).write_text(json.dumps(report, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
