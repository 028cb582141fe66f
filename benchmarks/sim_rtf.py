#!/usr/bin/env python
"""Simulation real-time factor of one scenario, this tree against the previous release, side by side.

The simulation CPU is that of ``simulate(scenario, model=model, keep=False)`` on a model built
beforehand: trim, integration, peaks from the solution and the outputs at the output rate (1 kHz
on the bench-mark) assembled, no file written.  Each tree runs in its own fresh process (the two
cannot share one interpreter); the processes alternate, ``--rounds`` times, each timing
``--repeat`` runs after a warm-up; reported are the medians, simulated seconds per CPU second, and where
the CPU goes: the compiled stepper's calls (step and peak evaluations, measured as its thread's CPU), the
force evaluations at the output samples, and the rest (trim, assembling the outputs, peaks, Python).

    python benchmarks/sim_rtf.py [--scenario scenarios/benchmark-60kt-ramp.yaml] [--rounds 5]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path

from _common import BENCH_SCENARIO, INSTALLED_HELP, ROOT, load_note, precompiled_site, tree_input

CHILD = r"""
import json, sys, time
from taxi_sim import load_scenario, simulate
try:
    from taxi_sim.dynamics.simulation import build_model
    from taxi_sim.dynamics import compiled
except ImportError:  # a release before the dynamics package
    from taxi_sim.simulation import build_model
    from taxi_sim import compiled
from taxi_sim.kernels import airframe, dopri
sc = load_scenario(sys.argv[1]); model = build_model(sc)
simulate(sc, model=model, keep=False)
# CPU of the stepper's compiled calls (its thread) and of the outputs' force evaluations, beside the total
spent = {"stepper": 0.0, "outputs": 0.0}
def timed(f, key):
    def g(*a):
        c = time.thread_time(); r = f(*a); spent[key] += time.thread_time() - c; return r
    return g
dopri.dopri5 = timed(dopri.dopri5, "stepper")
compiled.evaluate = timed(compiled.evaluate, "outputs")
cpu = []
for _ in range(int(sys.argv[2])):
    c = time.process_time(); r = simulate(sc, model=model, keep=False); cpu.append(time.process_time() - c)
n_runs = len(cpu)
print(json.dumps({"cpu": cpu, "duration": sc.duration, "steps": r.stats["steps"],
                  "rejected_steps": r.stats.get("rejected_steps"),
                  "evaluations": r.stats["rhs_evaluations"], "peak_evaluations": r.stats.get("peak_evaluations"),
                  "peak_skipped_steps": r.stats.get("peak_skipped_steps"),
                  "output_samples": r.stats["output_samples"],
                  "stepper_cpu_s": spent["stepper"] / n_runs, "outputs_cpu_s": spent["outputs"] / n_runs}))
"""


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--scenario", default=str(BENCH_SCENARIO))
    p.add_argument("--rounds", type=int, default=5)
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--installed", action="store_true", help=INSTALLED_HELP)
    p.add_argument("--reference", default="")
    p.add_argument("--json")
    args = p.parse_args(argv)
    trees = {"this tree": str(ROOT / "src")}
    if args.installed:
        trees["this tree, installed"] = precompiled_site(ROOT / "src")
    if args.reference:
        trees["previous release"] = args.reference
    note0 = load_note()
    res = {t: {"cpu": []} for t in trees}
    for _ in range(args.rounds):
        for t, src in trees.items():
            env = dict(os.environ, PYTHONPATH=src + os.pathsep + os.environ.get("PYTHONPATH", ""))
            out = subprocess.run([sys.executable, "-c", CHILD, str(tree_input(src, args.scenario)), str(args.repeat)], env=env,
                                 capture_output=True, text=True, check=True).stdout
            d = json.loads(out.strip().splitlines()[-1])
            res[t]["cpu"] += d.pop("cpu")
            res[t].update(d)
    print(f"simulation CPU of {Path(args.scenario).name} (trim, integration, peaks, outputs; no file), medians of "
          f"{args.rounds} x {args.repeat} ({note0} before; after: {load_note()})")
    for t, r in res.items():
        r["median_cpu_s"] = statistics.median(r["cpu"])
        r["rtf"] = r["duration"] / r["median_cpu_s"]
        print(f"  {t:17s} CPU {r['median_cpu_s'] * 1e3:7.1f} ms  real-time factor {r['rtf']:6.1f}  "
              f"({r['steps']} steps, "
              f"{r['evaluations']} evaluations, {r['peak_evaluations']} peak evaluations, "
              f"{r['output_samples']} output samples)")
    print("\nwhere it goes (means over the timed runs; evaluations are force evaluations of the whole aircraft)")
    for t, r in res.items():
        ev, pk, out = r["evaluations"], r["peak_evaluations"] or 0, r["output_samples"]
        rej = r.get("rejected_steps") or 0
        step_s, out_s = r["stepper_cpu_s"], r["outputs_cpu_s"]
        rest = r["median_cpu_s"] - step_s - out_s
        print(f"  {t}: stepper {step_s * 1e3:.1f} ms for {ev} step evaluations ({6 * rej} in {rej} rejected steps)"
              f" + {pk} peak evaluations ({r.get('peak_skipped_steps')} steps left unsearched): "
              f"{step_s / max(ev + pk, 1) * 1e6:.2f} us each; outputs {out_s * 1e3:.1f} ms for {out} samples "
              f"({out_s / max(out, 1) * 1e6:.2f} us each); Python and the rest {rest * 1e3:.1f} ms")
    if args.json:
        Path(args.json).write_text(json.dumps(res, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
