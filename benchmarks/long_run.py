#!/usr/bin/env python
"""The 120-s run at 1 kHz: whole-command real-time factor (target >= 30, aim 50) and file size (<= 150 MB).

``taxi-sim run benchmarks/data/long-120s-1khz.yaml``: the 400,000-lb transport at 60 kn over
3.7 km of a synthetic rough profile, 23 topics at 1000 Hz (2.76 million messages). Each run is
a fresh process; reported: median wall time, the real-time factor 120 s / wall, the run
summary's split of CPU time (simulation, writing the output, per message), and the size of the
file. Figures depend on the machine's load, which is printed.

    python benchmarks/long_run.py --repeat 3
"""

from __future__ import annotations

import argparse
import json
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _common import LONG_SCENARIO, load_note, med, taxi_sim

SIMULATED_S = 120.0


def one(out: Path) -> dict:
    t0 = time.perf_counter()
    proc = subprocess.run(taxi_sim("run", LONG_SCENARIO, "-o", out, "--force"), check=True, capture_output=True,
                          text=True)
    wall = time.perf_counter() - t0
    line = next(l for l in proc.stdout.splitlines() if l.startswith("CPU time"))
    sim = float(re.search(r"simulation ([0-9.]+) s", line).group(1))
    write = float(re.search(r"writing the output ([0-9.]+) s", line).group(1))
    return {"wall_s": wall, "simulation_cpu_s": sim, "writing_cpu_s": write, "file_bytes": out.stat().st_size}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--json")
    args = p.parse_args(argv)
    note0 = load_note()
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "long.mcap"
        runs = [one(out) for _ in range(args.repeat)]
    messages = 23 * 120001
    r = {k: med([x[k] for x in runs]) for k in runs[0]}
    r.update(rtf=SIMULATED_S / r["wall_s"], writing_us_per_message=r["writing_cpu_s"] / messages * 1e6,
             messages=messages, runs=runs, machine=[note0, load_note()])
    print(f"taxi-sim run {LONG_SCENARIO.name}: 120 s at 1 kHz, {messages:,} messages; medians of {args.repeat} "
          f"({note0} before, {load_note()[-4:]} after)")
    print(f"  whole command wall {r['wall_s']:.2f} s   real-time factor {r['rtf']:.1f}")
    print(f"  CPU: simulation {r['simulation_cpu_s']:.2f} s, writing {r['writing_cpu_s']:.2f} s "
          f"({r['writing_us_per_message']:.2f} us/message)")
    print(f"  file {r['file_bytes'] / 1e6:.1f} MB ({r['file_bytes'] / messages:.1f} bytes/message)")
    if args.json:
        Path(args.json).write_text(json.dumps(r, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
