#!/usr/bin/env python
"""Where the compiled stepper's CPU goes: the steps, the peak search's points, its refinements.

The stepper (``kernels.dopri.dopri5`` with ``kernels.steppeaks.track_step``) is compiled again,
uncached, in copies with parts of the peak search removed, and run on the same scenario from its
trim, alone in this thread (no writing beside it, no outputs assembled):

- ``full``: as a run does;
- ``no refinements``: each searched step's interior points, no refinement of a new extreme;
- ``steps only``: no point inside any step (every step left unsearched).

The differences are the refinements' and the interior points' CPU; ``steps only`` divided by the
step evaluations is what one evaluation costs with its Runge-Kutta stages. Only ``full`` gives the
run's peaks: the copies are for the timing.  Reported: the least CPU of ``--repeat`` runs after one
warm-up run each.

    python benchmarks/stepper_parts.py [--scenario scenarios/benchmark-60kt-ramp.yaml] [--duration S] [--repeat 7]
"""

from __future__ import annotations

import argparse
import importlib.util
import sys
import time
from pathlib import Path

import numpy as np

from _common import BENCH_SCENARIO, load_note

# (module, text of the shipped source, its replacement) for each part removed
REMOVE = {
    "no refinements": [("steppeaks", "    # refine: for each quantity and sign whose best point beats the running extreme by more "
                                     "than qtol\n    for k in range(nq):",
                        "    # refine: for each quantity and sign whose best point beats the running extreme by more "
                        "than qtol\n    for k in range(0):")],
    "steps only": [("steppeaks", "    if _can_skip(h, V, Q_end, pk_val, qtol, qcap, h_prev):",
                    "    _can_skip(h, V, Q_end, pk_val, qtol, qcap, h_prev)\n    if True:")],
}


def _variant(name, edits):
    """Copies of kernels.steppeaks and kernels.dopri with ``edits``, compiled uncached; the copy's dopri5."""
    import taxi_sim.kernels as kernels

    folder = Path(kernels.__file__).parent
    tag = "".join(c if c.isalnum() else "_" for c in name)
    src = {m: (folder / f"{m}.py").read_text().replace("cache=True", "cache=False") for m in ("steppeaks", "dopri")}
    for module, old, new in edits:
        if old not in src[module]:
            raise SystemExit(f"stepper_parts.py: kernels/{module}.py changed; update REMOVE[{name!r}]")
        src[module] = src[module].replace(old, new)
    src["dopri"] = src["dopri"].replace("from .steppeaks import", f"from ._parts_{tag}_steppeaks import")
    mods = {}
    for m in ("steppeaks", "dopri"):
        full = f"taxi_sim.kernels._parts_{tag}_{m}"
        mod = importlib.util.module_from_spec(importlib.util.spec_from_loader(full, loader=None))
        mod.__package__ = "taxi_sim.kernels"
        sys.modules[full] = mod
        exec(compile(src[m], f"<{name}: kernels/{m}.py>", "exec"), mod.__dict__)
        mods[m] = mod
    return mods["dopri"].dopri5


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--scenario", default=str(BENCH_SCENARIO))
    p.add_argument("--duration", type=float, default=None, help="seconds of the scenario to run (default: all)")
    p.add_argument("--repeat", type=int, default=7)
    args = p.parse_args(argv)
    from taxi_sim import load_scenario
    from taxi_sim.dynamics.simulation import MAX_SAMPLES_PER_STEP, build_model, step_bound
    from taxi_sim.dynamics.stepper import CompiledStepper
    from taxi_sim.dynamics.trim import trim
    from taxi_sim.kernels import dopri

    sc = load_scenario(args.scenario)
    if args.duration is not None:
        sc = sc.with_(duration=args.duration)
    model = build_model(sc)
    tr = trim(model)
    y0 = np.concatenate([tr.position, np.zeros(model.n)])
    max_step, _ = step_bound(model, tr, sc.duration)
    max_step = min(max_step, MAX_SAMPLES_PER_STEP / sc.output_rate, sc.duration)
    n_samples = float(np.floor(sc.duration * sc.output_rate + 1e-9)) + 1.0
    shipped = dopri.dopri5
    note0 = load_note()
    rows = []
    for name, edits in [("full", [])] + list(REMOVE.items()):
        step = _variant(name, edits)
        spent = [0.0]

        def timed(*a, step=step):
            c = time.thread_time()
            r = step(*a)
            spent[0] += time.thread_time() - c
            return r

        best = np.inf
        dopri.dopri5 = timed
        try:
            for rep in range(args.repeat + 1):  # the first run compiles
                spent[0] = 0.0
                st = CompiledStepper(model, tr, y0, sc, max_step, sc.output_rate, n_samples, sc.duration)
                for _ in st.batches():
                    pass
                if rep:
                    best = min(best, spent[0])
        finally:
            dopri.dopri5 = shipped
        c = st.counts
        rows.append((name, best, int(c[dopri.C_STEPS]), int(c[dopri.C_EVALS]), int(c[dopri.C_PEAK_EVALS])))
    print(f"the compiled stepper on {Path(args.scenario).name} ({sc.duration:g} s), least CPU of {args.repeat} "
          f"({note0} before; after: {load_note()})")
    for name, cpu, steps, ev, pk in rows:
        print(f"  {name:15s} {cpu * 1e3:8.2f} ms  ({steps} steps, {ev} step evaluations, {pk} peak evaluations; "
              f"{cpu / max(ev + pk, 1) * 1e6:.2f} us an evaluation)")
    full, norefine, steps_only = (r[1] for r in rows)
    print(f"\n  steps {steps_only * 1e3:.2f} ms, the peak search's interior points {(norefine - steps_only) * 1e3:.2f} ms, "
          f"its refinements {(full - norefine) * 1e3:.2f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
