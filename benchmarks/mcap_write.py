#!/usr/bin/env python
"""MCAP writing cost per sample and per message (target <= 1 us a message, aim 0.5 us) and file bytes, side by side.

The messages are those of a real run: the 2-s, 1-kHz bench-mark (``taxi-sim run
scenarios/benchmark-60kt-ramp.yaml``, 23 logical topics, 2,001 samples, 46,023 logical messages)
simulated once, rounded to 28 bits as a run's sink rounds them, kept in memory, then written in
batches of 250 samples (as the run hands them to the sink) by

- ``grouped``: :class:`taxi_sim.mcap_io.McapWriter` as a run's sink uses it: one channel per kind of
  component (``/struts``, ``/wheels``: ``add_group`` / ``write_group``), 4 messages a sample;
- ``per topic``: the same writer, one channel per topic (``add_topic`` / ``write_many``: the
  previous format), 23 messages a sample;
- ``reference``: with ``--reference SRC``, the ``McapWriter`` of that source tree (the previous
  release's ``src``) one channel per topic, as its sink wrote them;
- ``json 0.1``: the JSON writer of taxi-sim 0.1 (``benchmarks/baseline/json_writer_0_1.py``, the
  0.1 ``mcap_io.py`` kept unchanged as the baseline: JSON text, the ``mcap`` package's writer),

alternating, in this one process. Reported: median CPU time (``time.process_time`` around
declaring the topics, writing every batch and finishing the file) per sample and per logical
message, file bytes per sample, and the ratios to the reference (else to ``per topic``).

    python benchmarks/mcap_write.py --repeat 7 --reference /path/to/previous/src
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
    """One channel per topic."""
    c0 = time.process_time()
    with cls(path) as out:
        for topic, cols in topics.items():
            out.add_topic(topic, {f: "boolean" if v.dtype == bool else "number" for f, v in cols.items()})
        for start in range(0, len(times), BATCH):
            ts = times[start:start + BATCH]
            for topic, cols in topics.items():
                out.write_many(topic, ts, {f: v[start:start + BATCH] for f, v in cols.items()})
    return time.process_time() - c0, path.stat().st_size


def write_grouped(cls, path, times, topics) -> tuple[float, int]:
    """One channel per kind of component, as ``McapSink`` writes a run."""
    from taxi_sim.mcap_io.groups import file_channels

    c0 = time.process_time()
    kinds = {t: {f: "boolean" if v.dtype == bool else "number" for f, v in cols.items()} for t, cols in topics.items()}
    channels = file_channels(kinds)
    with cls(path) as out:
        for channel, members in channels.items():
            if members == [channel]:
                out.add_topic(channel, kinds[channel])
            else:
                out.add_group(channel, {m: kinds[m] for m in members})
        for start in range(0, len(times), BATCH):
            ts = times[start:start + BATCH]
            batch = {t: {f: v[start:start + BATCH] for f, v in cols.items()} for t, cols in topics.items()}
            for channel, members in channels.items():
                if members == [channel]:
                    out.write_many(channel, ts, batch[channel])
                else:
                    out.write_group(channel, ts, {m: batch[m] for m in members})
    return time.process_time() - c0, path.stat().st_size


def reference_writer(src: str):
    """The ``McapWriter`` of another source tree, imported beside this one as ``taxi_sim_reference``."""
    import atexit
    import os
    import shutil

    folder = Path(tempfile.mkdtemp(prefix="taxi-sim-reference-"))
    atexit.register(shutil.rmtree, folder, True)  # the link only, never its target
    os.symlink(Path(src).resolve() / "taxi_sim", folder / "taxi_sim_reference")
    sys.path.insert(0, str(folder))
    from taxi_sim_reference.mcap_io import McapWriter as Reference  # relative imports only inside

    return Reference


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--repeat", type=int, default=7)
    p.add_argument("--reference", default="", help="the previous release's src folder, written beside this tree")
    p.add_argument("--json")
    args = p.parse_args(argv)
    from taxi_sim.results.sinks import TIME_HISTORY_BITS, rounded_outputs

    result = simulate(load_scenario(BENCH_SCENARIO))
    times, topics = result.times, rounded_outputs(result.topics, TIME_HISTORY_BITS)
    samples = len(times)
    n = samples * len(topics)
    writers = {"grouped": (write_grouped, McapWriter), "per topic": (write, McapWriter)}
    if args.reference:
        writers["reference"] = (write, reference_writer(args.reference))
    writers["json 0.1"] = (write, baseline_writer())
    runs = {k: [] for k in writers}
    sizes = {}
    note0 = load_note()
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(args.repeat):
            for name, (how, cls) in writers.items():
                cpu, size = how(cls, Path(tmp) / f"{k}-{name.split()[0]}.mcap", times, topics)
                runs[name].append(cpu)
                sizes[name] = size
    report = {"samples": samples, "messages": n, "taxi_sim": taxi_sim.__version__, "reference": args.reference,
              "machine": [note0, load_note()], "writers": {}}
    base = "reference" if args.reference else "per topic"
    print(f"Writing the 2-s bench-mark's {samples:,} samples ({len(topics)} topics, {n:,} logical messages, "
          f"batches of {BATCH}), medians of {args.repeat} ({note0}); ratios to {base!r}")
    print(f"  {'writer':<11}{'us/sample':>11}{'us/message':>12}{'bytes/sample':>14}{'CPU ratio':>11}{'size ratio':>12}")
    base_cpu, base_size = med(runs[base]), sizes[base]
    for name in writers:
        cpu = med(runs[name])
        report["writers"][name] = {"us_per_sample": cpu / samples * 1e6, "us_per_message": cpu / n * 1e6,
                                   "bytes_per_sample": sizes[name] / samples, "cpu_s_runs": runs[name],
                                   "file_bytes": sizes[name]}
        print(f"  {name:<11}{cpu / samples * 1e6:>11.2f}{cpu / n * 1e6:>12.3f}{sizes[name] / samples:>14.1f}"
              f"{cpu / base_cpu:>11.3f}{sizes[name] / base_size:>12.3f}")
    print(f"load after: {load_note()}")
    if args.json:
        Path(args.json).write_text(json.dumps(report, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
