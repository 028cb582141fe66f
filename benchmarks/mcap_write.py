#!/usr/bin/env python
"""MCAP writing cost per message (target <= 1 us, aim 0.5 us) and bytes per message, against 0.1's JSON writer.

The messages are those of a real run: the 2-s, 1-kHz bench-mark (``taxi-sim run
scenarios/benchmark-60kt-ramp.yaml``, 23 topics, 46,023 messages) simulated once and kept in
memory, then written in batches of 250 samples (as the run hands them to the sink) by

- ``protobuf``: :class:`taxi_sim.mcap_io.McapWriter` (fixed-layout protobuf packed with numpy);
- ``json 0.1``: the JSON writer of taxi-sim 0.1 (``benchmarks/baseline/json_writer_0_1.py``, the
  0.1 ``mcap_io.py`` kept unchanged as the baseline: JSON text, the ``mcap`` package's writer),

alternating, in this one process. Reported: median CPU time per message (``time.process_time``
around declaring the topics, writing every batch and finishing the file) and file bytes per
message, and their ratios.

    python benchmarks/mcap_write.py --repeat 7
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import sys
import tempfile
import time
from pathlib import Path

from _common import BENCH_SCENARIO, ROOT, load_note, med

import taxi_sim
from taxi_sim import load_scenario, simulate
from taxi_sim.mcap_io import McapWriter

BATCH = 250


def baseline_writer():
    spec = importlib.util.spec_from_file_location("taxi_sim.json_writer_0_1",
                                                  ROOT / "benchmarks" / "baseline" / "json_writer_0_1.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module.McapWriter


def write(cls, path, times, topics) -> tuple[float, int]:
    c0 = time.process_time()
    with cls(path) as out:
        for topic, cols in topics.items():
            out.add_topic(topic, {f: "boolean" if v.dtype == bool else "number" for f, v in cols.items()})
        for start in range(0, len(times), BATCH):
            ts = times[start:start + BATCH]
            for topic, cols in topics.items():
                out.write_many(topic, ts, {f: v[start:start + BATCH] for f, v in cols.items()})
    return time.process_time() - c0, path.stat().st_size


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--repeat", type=int, default=7)
    p.add_argument("--json")
    args = p.parse_args(argv)
    result = simulate(load_scenario(BENCH_SCENARIO))
    times, topics = result.times, result.topics
    n = len(times) * len(topics)
    writers = {"protobuf": McapWriter, "json 0.1": baseline_writer()}
    runs = {k: [] for k in writers}
    sizes = {}
    note0 = load_note()
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(args.repeat):
            for name, cls in writers.items():
                cpu, size = write(cls, Path(tmp) / f"{k}-{name.split()[0]}.mcap", times, topics)
                runs[name].append(cpu)
                sizes[name] = size
    report = {"messages": n, "taxi_sim": taxi_sim.__version__, "machine": [note0, load_note()], "writers": {}}
    print(f"Writing the 2-s bench-mark's {n:,} messages ({len(topics)} topics, batches of {BATCH}), medians of "
          f"{args.repeat} ({note0})")
    print(f"  {'writer':<10}{'us/message':>12}{'bytes/message':>15}{'CPU ratio':>11}{'size ratio':>12}")
    base_cpu, base_size = med(runs["json 0.1"]), sizes["json 0.1"]
    for name in writers:
        us = med(runs[name]) / n * 1e6
        report["writers"][name] = {"us_per_message": us, "bytes_per_message": sizes[name] / n,
                                   "cpu_s_runs": runs[name]}
        print(f"  {name:<10}{us:>12.2f}{sizes[name] / n:>15.1f}{med(runs[name]) / base_cpu:>11.3f}"
              f"{sizes[name] / base_size:>12.3f}")
    if args.json:
        Path(args.json).write_text(json.dumps(report, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
