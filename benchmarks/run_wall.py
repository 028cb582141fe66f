#!/usr/bin/env python
"""Whole-command wall time of ``taxi-sim run`` on the 2-s bench-mark and of ``taxi-sim check``.

Each run is a fresh process writing its MCAP file, as a user runs it: interpreter start-up,
imports, reading the inputs, loading the compiled code, trim, integration, writing. The
bench-mark is ``scenarios/benchmark-60kt-ramp.yaml`` (23 topics at 1 kHz, 46,023 messages);
``taxi-sim check`` checks the same scenario (loading, start checks, trim).  With
``--reference SRC`` (the ``src`` folder of a previous release, e.g. a ``git worktree`` of its tag) the same
commands of that source tree are measured in the same loop, alternating, so both see the same
load.  Reported: the median wall and CPU time over ``--repeat`` runs, and ``taxi-sim --help``
(start-up alone). Figures depend on the machine's load, which is printed.

    python benchmarks/run_wall.py --repeat 7
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
from pathlib import Path

from _common import (BENCH_SCENARIO, INSTALLED_HELP, ROOT, load_note, med, precompiled_site, taxi_sim,
                     tree_input, wall_runs)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--repeat", type=int, default=7)
    p.add_argument("--installed", action="store_true", help=INSTALLED_HELP)
    p.add_argument("--reference", default="",
                   help="the previous release's src folder, measured beside this tree")
    p.add_argument("--json")
    args = p.parse_args(argv)
    note0 = load_note()
    trees = {"this tree": str(ROOT / "src")}
    if args.installed:
        trees["this tree, installed"] = precompiled_site(ROOT / "src")
    if args.reference:
        trees["previous release"] = args.reference
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "bm.mcap"
        cmds = {t: {"run": taxi_sim("run", tree_input(src, BENCH_SCENARIO), "-o", out, "--quiet", "--force"),
                    "check": taxi_sim("check", tree_input(src, BENCH_SCENARIO)), "--help": taxi_sim("--help")}
                for t, src in trees.items()}
        envs = {t: {"PYTHONPATH": src + os.pathsep + os.environ.get("PYTHONPATH", "")} for t, src in trees.items()}
        for t in trees:
            wall_runs(cmds[t]["run"], 1, envs[t])  # the compiled code in the cache, the files in the page cache
        times = {(t, c): {"wall": [], "cpu": []} for t in trees for c in cmds[t]}
        for _ in range(args.repeat):  # alternating, so that all see the same load
            for t in trees:
                for c, cmd in cmds[t].items():
                    w, cpu = wall_runs(cmd, 1, envs[t])
                    times[(t, c)]["wall"] += w
                    times[(t, c)]["cpu"] += cpu
    note1 = load_note()
    print(f"whole commands, fresh processes, medians of {args.repeat} ({note0} before; after: {note1})")
    print(f"  {'tree':18s} {'command':10s} {'wall s':>8s} {'CPU s':>8s}")
    report = {"machine": [note0, note1], "rows": []}
    for (t, c), v in times.items():
        row = {"tree": t, "command": c, "wall_s": med(v["wall"]), "cpu_s": med(v["cpu"]), "runs": v}
        report["rows"].append(row)
        print(f"  {t:18s} {c:10s} {row['wall_s']:8.2f} {row['cpu_s']:8.2f}")
    print(f"  run: taxi-sim run {BENCH_SCENARIO.name} -o OUT (2 s simulated, 1 kHz); check: taxi-sim check "
          f"{BENCH_SCENARIO.name}")
    if args.json:
        Path(args.json).write_text(json.dumps(report, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
