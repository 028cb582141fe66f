#!/usr/bin/env python
"""Where the start-up of ``taxi-sim run`` goes: its phases, timed inside one fresh process each run.

A child process (which leaves as the console script does, without the interpreter's teardown)
imports the command's modules one stage at a time and times the phases of
``taxi-sim run scenarios/benchmark-60kt-ramp.yaml -o OUT --quiet`` by wrapping the functions
the command calls (``load_aircraft``, ``build_model``, ``simulate``, the loading of the compiled
code, ``trim``): imports of the command line, of the scenario reader (numpy, YAML, the schemas)
and of the simulation (numba and the kernel modules); the aircraft's loading (YAML, structure,
tires: numba's one-time set-up comes with its first compiled call there); the rest of the
model; what ``run`` sets up before simulating (the sinks and their imports); loading the cached
compiled code; trim; integration, peaks and writing.  With ``--reference SRC`` the same is
measured for another source tree, alternating, so both see the same load.  Reported: medians
over ``--repeat`` runs, wall seconds (the machine's load is printed).

    python benchmarks/run_phases.py --repeat 5 --reference /path/to/previous/src
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from _common import BENCH_SCENARIO, INSTALLED_HELP, ROOT, load_note, med, precompiled_site

CHILD = r"""
import json, sys, time
T0 = time.perf_counter()
marks = {}
def at(name):
    marks[name] = time.perf_counter() - T0
def wrap(module, attr):
    f = getattr(module, attr)
    def timed(*a, **k):
        t = time.perf_counter() - T0
        try:
            return f(*a, **k)
        finally:
            marks.setdefault(attr + "_start", t)
            marks[attr + "_end"] = time.perf_counter() - T0
    setattr(module, attr, timed)
import taxi_sim.cli as cli
at("cli")
import taxi_sim.inputs.scenario
at("scenario_module")
import taxi_sim.dynamics.simulation as sim
at("simulation_module")
for attr in ("build_model", "load_aircraft", "simulate", "_load_compiled", "trim"):
    wrap(sim, attr)
cli.CONSOLE = True
code = cli.main(["run", sys.argv[1], "-o", sys.argv[2], "--force", "--quiet"])
at("end")
print(json.dumps({"code": code, **marks}), flush=True)
import os
os._exit(0)  # as the taxi-sim console script leaves: no interpreter teardown
"""

#: (label, start mark, end mark) of each phase, in order.
PHASES = (
    ("import of the command line (taxi_sim.cli)", None, "cli"),
    ("import of the scenario reader (numpy, YAML, schemas)", "cli", "scenario_module"),
    ("import of the simulation (numba, kernel modules)", "scenario_module", "simulation_module"),
    ("load_aircraft (YAML, structure, tires; numba's set-up)", "load_aircraft_start", "load_aircraft_end"),
    ("rest of build_model (runway, start checks)", "load_aircraft_end", "build_model_end"),
    ("run's set-up before simulating (sinks, their imports)", "build_model_end", "simulate_start"),
    ("loading the compiled code", "_load_compiled_start", "_load_compiled_end"),
    ("trim", "trim_start", "trim_end"),
    ("integration, peaks, outputs, writing", "trim_end", "simulate_end"),
    ("after simulate (summary, closing)", "simulate_end", "end"),
)


def run_once(src: str, out: Path) -> dict:
    env = {**os.environ, "PYTHONPATH": src}
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    import time

    t0 = time.perf_counter()
    r = subprocess.run([sys.executable, "-c", CHILD, str(BENCH_SCENARIO), str(out)], capture_output=True,
                       text=True, env=env, check=True)
    marks = json.loads(r.stdout.strip().splitlines()[-1])
    marks["process"] = time.perf_counter() - t0
    return marks


def phases(marks: dict) -> list:
    return [marks[b] - (marks[a] if a else 0.0) for _, a, b in PHASES] + \
        [marks["end"], marks["process"] - marks["end"], marks["process"]]


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--installed", action="store_true", help=INSTALLED_HELP)
    p.add_argument("--reference", default="", help="another src folder (a previous release), measured beside")
    p.add_argument("--json")
    args = p.parse_args(argv)
    note0 = load_note()
    trees = {"this tree": str(ROOT / "src")}
    if args.installed:
        trees["this tree, installed"] = precompiled_site(ROOT / "src")
    if args.reference:
        trees["reference"] = args.reference
    runs = {name: [] for name in trees}
    with tempfile.TemporaryDirectory() as tmp:
        for name, src in trees.items():  # a first run each: compiles if the cache is cold
            run_once(src, Path(tmp) / "warm.mcap")
        for _ in range(args.repeat):
            for name, src in trees.items():
                runs[name].append(phases(run_once(src, Path(tmp) / "bm.mcap")))
    labels = [label for label, _, _ in PHASES] + ["all of the above", "interpreter start-up and exit, process",
                                                  "whole process, wall"]
    table = {name: [med([r[i] for r in rs]) for i in range(len(labels))] for name, rs in runs.items()}
    print(f"taxi-sim run {BENCH_SCENARIO.name}: phases, wall s, medians of {args.repeat} "
          f"({note0} before; after: {load_note()})")
    print(f"  {'phase':58s}" + "".join(f"{name:>12s}" for name in trees))
    for i, label in enumerate(labels):
        print(f"  {label:58s}" + "".join(f"{table[name][i]:12.3f}" for name in trees))
    if args.json:
        Path(args.json).write_text(json.dumps({"labels": labels, "trees": trees, "medians": table}, indent=1)
                                   + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
