#!/usr/bin/env python
"""The 120-s run at 1 kHz: whole-command real-time factor (target >= 30, aim 50) and file size (<= 150 MB).

Two inputs, each the 400,000-lb transport at 60 kn for 120 s, 23 topics at 1000 Hz (2.76 million
messages): ``benchmarks/data/long-120s-1khz.yaml`` over 3.7 km of a synthetic rough profile, and
``long-120s-1khz-flat.yaml`` on the level runway (what the simulation costs when nothing excites
the aircraft). Each run is a fresh ``taxi-sim run`` writing its MCAP file; reported per input:
median wall time, the real-time factor 120 s / wall, the CPU time of the whole process, the run
summary's split of CPU time (simulation, writing the output, per message), and the file size.
The runs alternate between the inputs. Figures depend on the machine's load, which is printed.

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

SCENARIOS = {"rough": LONG_SCENARIO, "flat": LONG_SCENARIO.with_name("long-120s-1khz-flat.yaml")}

SIMULATED_S = 120.0


def one(scenario: Path, out: Path) -> dict:
    import resource

    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    proc = subprocess.run(taxi_sim("run", scenario, "-o", out, "--force"), check=True, capture_output=True,
                          text=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime
    line = next(l for l in proc.stdout.splitlines() if l.startswith("CPU time"))
    sim = float(re.search(r"simulation ([0-9.]+) s", line).group(1))
    write = float(re.search(r"writing the output ([0-9.]+) s", line).group(1))
    return {"wall_s": wall, "process_cpu_s": cpu, "simulation_cpu_s": sim, "writing_cpu_s": write,
            "file_bytes": out.stat().st_size}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--json")
    args = p.parse_args(argv)
    note0 = load_note()
    runs = {name: [] for name in SCENARIOS}
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(args.repeat):
            for name, scenario in SCENARIOS.items():
                runs[name].append(one(scenario, Path(tmp) / f"{name}.mcap"))
    messages = 23 * 120001
    report = {"messages": messages, "machine": [note0, load_note()], "inputs": {}}
    print(f"taxi-sim run, 120 s at 1 kHz, {messages:,} messages; medians of {args.repeat} ({note0} before, "
          f"{load_note()[-4:]} after)")
    for name, rs in runs.items():
        r = {k: med([x[k] for x in rs]) for k in rs[0]}
        r.update(rtf=SIMULATED_S / r["wall_s"], rtf_cpu=SIMULATED_S / r["process_cpu_s"],
                 writing_us_per_message=r["writing_cpu_s"] / messages * 1e6, runs=rs)
        report["inputs"][name] = r
        print(f"  {SCENARIOS[name].name}: wall {r['wall_s']:.2f} s (real-time factor {r['rtf']:.1f}), process CPU "
              f"{r['process_cpu_s']:.2f} s (real-time factor on an idle core {r['rtf_cpu']:.1f})")
        print(f"    CPU: simulation {r['simulation_cpu_s']:.2f} s, writing {r['writing_cpu_s']:.2f} s "
              f"({r['writing_us_per_message']:.2f} us/message); file {r['file_bytes'] / 1e6:.1f} MB "
              f"({r['file_bytes'] / messages:.1f} bytes/message)")
    if args.json:
        Path(args.json).write_text(json.dumps(report, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
