#!/usr/bin/env python
"""``taxi-sim plot`` of the 120-s, 1-kHz file, whole command (target <= 5 s, aim 2 s).

Each run is a fresh process (``MPLBACKEND=Agg``) that reads the file and draws the default
figure to a PNG. The file is made once with ``taxi-sim run benchmarks/data/long-120s-1khz.yaml``
(or given with ``--file``). Reported: median wall and CPU time.

    python benchmarks/plot_time.py --repeat 3
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

from _common import load_note, long_file, med, taxi_sim, wall_runs


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--file")
    p.add_argument("--json")
    args = p.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(args.file) if args.file else long_file(Path(tmp))
        note0 = load_note()
        walls, cpus = wall_runs(taxi_sim("plot", path, "-o", Path(tmp) / "long.png", "--force"), args.repeat,
                                env={"MPLBACKEND": "Agg"})
    report = {"wall_s": med(walls), "cpu_s": med(cpus), "walls": walls, "machine": [note0, load_note()]}
    print(f"taxi-sim plot of the 120-s, 1-kHz file, medians of {args.repeat} ({note0}): wall {med(walls):.2f} s, "
          f"CPU {med(cpus):.2f} s")
    if args.json:
        Path(args.json).write_text(json.dumps(report, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
