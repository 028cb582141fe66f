#!/usr/bin/env python
"""``read_mcap`` of the 120-s, 1-kHz file (target <= 3 s, aim 1 s), and per message against a JSON file.

The file is the one ``taxi-sim run benchmarks/data/long-120s-1khz.yaml`` writes (made once, in a
temporary folder, unless ``--file`` names it). Reported: the median wall time of
``taxi_sim.read_mcap`` over ``--repeat`` reads in this process, and, measured in the same loop,
the reader on a file of the same messages' first ``--json-seconds`` seconds written by taxi-sim
0.1's JSON writer (``benchmarks/baseline/json_writer_0_1.py``) — the message-by-message path the
0.1 reader took for every file — as microseconds per message.

With ``--reference SRC`` (the previous release's ``src``), the same messages are also written in
the previous format (one channel per topic, this tree's ``McapWriter.add_topic``), and the loop
also reads that file with this reader and with SRC's ``read_mcap`` (imported beside this tree,
as ``benchmarks/mcap_write.py`` does): the three read times side by side.

    python benchmarks/mcap_read.py --repeat 5 --reference /path/to/previous/src
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

from _common import load_note, long_file, med
from mcap_write import baseline_writer, reference_writer, write

from taxi_sim import read_mcap


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--file", help="an existing 120-s file")
    p.add_argument("--json-seconds", type=float, default=5.0)
    p.add_argument("--reference", default="", help="the previous release's src folder, read beside this tree")
    p.add_argument("--json")
    args = p.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(args.file) if args.file else long_file(Path(tmp))
        run = read_mcap(path)
        n = run.times.size * len(run.topics)
        k = int(args.json_seconds * 1000) + 1
        old = Path(tmp) / "json.mcap"
        with baseline_writer()(old) as out:
            for topic, cols in run.topics.items():
                out.add_topic(topic, {f: "boolean" if v.dtype == bool else "number" for f, v in cols.items()})
                out.write_many(topic, run.times[:k], {f: v[:k] for f, v in cols.items()})
        side = {}  # name -> (reader, file): the previous format, by this reader and by the reference's
        if args.reference:
            from taxi_sim.mcap_io import McapWriter

            per_topic = Path(tmp) / "per-topic.mcap"
            write(McapWriter, per_topic, run.times, run.topics)
            reference_writer(args.reference)
            from taxi_sim_reference import read_mcap as reference_read

            side = {"this reader, previous format": (read_mcap, per_topic),
                    "reference reader, previous format": (reference_read, per_topic)}
        note0 = load_note()
        new_runs, old_runs = [], []
        side_runs = {k: [] for k in side}
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            read_mcap(path)
            new_runs.append(time.perf_counter() - t0)
            for name, (reader, file) in side.items():
                t0 = time.perf_counter()
                reader(file)
                side_runs[name].append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            read_mcap(old)
            old_runs.append(time.perf_counter() - t0)
        size = path.stat().st_size
        sizes = {name: file.stat().st_size for name, (_, file) in side.items()}
    new_us = med(new_runs) / n * 1e6
    old_us = med(old_runs) / (k * len(run.topics)) * 1e6
    report = {"file_bytes": size, "messages": n, "read_s": med(new_runs), "read_us_per_message": new_us,
              "json_us_per_message": old_us, "json_at_120s_s": old_us * n / 1e6, "runs": new_runs,
              "json_runs": old_runs, "machine": [note0, load_note()]}
    print(f"read_mcap, medians of {args.repeat} ({note0})")
    print(f"  protobuf 120-s file ({size / 1e6:.0f} MB, {n:,} messages): {med(new_runs):.2f} s "
          f"({new_us:.3f} us/message)")
    print(f"  JSON of 0.1, first {args.json_seconds:g} s of the same messages: {old_us:.2f} us/message "
          f"(x {old_us / new_us:.0f}; {old_us * n / 1e6:.0f} s for the 120-s run)")
    for name, runs in side_runs.items():
        report[name] = {"read_s": med(runs), "runs": runs, "file_bytes": sizes[name]}
        print(f"  {name} ({sizes[name] / 1e6:.0f} MB): {med(runs):.2f} s (this file's read is "
              f"{med(new_runs) / med(runs):.3f}x this)")
    if args.json:
        Path(args.json).write_text(json.dumps(report, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
