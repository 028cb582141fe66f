#!/usr/bin/env python
"""One force evaluation of the whole aircraft on a run's own states, and how much of it is the tire calls.

The scenario is integrated from its trim by the compiled stepper (``--duration`` seconds) and its
output-sample states (t, y) are kept; then, alone in the process's thread, are timed on those states:

- ``forces``: ``kernels.airframe.forces`` at each state (tires, struts, the stick-slip solve, airframe
  and modes), as the stepper calls it at a step's end (and, for a tree whose ``forces`` takes the
  stage flag, also as a Runge-Kutta stage calls it: without the wheels' deflections);
- ``tires``: the tire loop alone, the kernel called for each wheel with the arguments ``forces`` gives
  it (compiled here, uncached, against this tree's ``kernels.tire.pneumatic_one``, with the profile's
  troughs and moment tables where the tree's kernel takes them, and the whole concatenated arrays with
  the wheel's vertex range where it takes those; one whose kernel takes other arguments reports n/a);

the difference is the non-tire part.  Each tree runs in its own fresh process; the least of
``--repeat`` timings over all the states, per evaluation.  The answers are not checked here (the
tests and ``--reference`` runs of the other scripts do that).

    python benchmarks/eval_split.py [--scenario scenarios/benchmark-60kt-ramp.yaml] [--duration 2]
        [--repeat 15] [--reference SRC]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys

from _common import BENCH_SCENARIO, ROOT, load_note, tree_input

CHILD = r"""
import json, sys, time
import numpy as np
import numba
from taxi_sim import load_scenario
from taxi_sim.dynamics.simulation import build_model, MAX_SAMPLES_PER_STEP, step_bound
from taxi_sim.dynamics.trim import trim
from taxi_sim.dynamics.stepper import CompiledStepper
from taxi_sim.dynamics import compiled
from taxi_sim.kernels import airframe as af
from taxi_sim.kernels.tire import pneumatic_one

sc = load_scenario(sys.argv[1]).with_(duration=float(sys.argv[2]))
repeat = int(sys.argv[3])
model = build_model(sc); tr = trim(model)
y0 = np.concatenate([tr.position, np.zeros(model.n)])
max_step, _ = step_bound(model, tr, sc.duration)
max_step = min(max_step, MAX_SAMPLES_PER_STEP / sc.output_rate, sc.duration)
n_samples = float(np.floor(sc.duration * sc.output_rate + 1e-9)) + 1.0
st = CompiledStepper(model, tr, y0, sc, max_step, sc.output_rate, n_samples, sc.duration)
T, Ys = [], []
for b in st.batches():
    T.append(b[0]); Ys.append(b[1])
t = np.ascontiguousarray(np.concatenate(T)); Y = np.ascontiguousarray(np.concatenate(Ys))
P = st.P


@numba.njit(cache=False)
def full(t, Y, P, acc, wo, so):
    calls = np.zeros(1, dtype=np.int64)
    for b in range(Y.shape[0]):
        af.forces(t[b], Y[b], P, acc, wo, so, calls)


@numba.njit(cache=False)
def full_flagged(t, Y, P, acc, wo, so):  # a tree whose forces takes the full/stage flag: a full evaluation
    calls = np.zeros(1, dtype=np.int64)
    for b in range(Y.shape[0]):
        af.forces(t[b], Y[b], P, acc, wo, so, calls, True)


@numba.njit(cache=False)
def stage(t, Y, P, acc, wo, so):  # a Runge-Kutta stage's evaluation (no deflections)
    calls = np.zeros(1, dtype=np.int64)
    for b in range(Y.shape[0]):
        af.forces(t[b], Y[b], P, acc, wo, so, calls, False)


import inspect as _inspect
flagged = "nearest" in _inspect.signature(af.forces.py_func).parameters
if flagged:
    full = full_flagged


@numba.njit(cache=False)
def tires(t, Y, P):
    W, M = P.tires, P.motion
    na = P.air.T.shape[1]
    s = 0.0
    for b in range(Y.shape[0]):
        x_nose, speed = af.kinematics(M, t[b])
        y = Y[b]
        for w in range(W.strut.shape[0]):
            i = W.strut[w]
            r = pneumatic_one(W.px[W.p_lo[w]:W.p_hi[w]], W.pz[W.p_lo[w]:W.p_hi[w]], W.crest[W.p_lo[w]:W.p_hi[w]],
                              W.crest_span, W.hint, w, x_nose + W.offset_x[w], y[na + i],
                              W.coef[0, w], W.coef[1, w], W.coef[2, w], W.coef[3, w], W.coef[4, w], W.coef[5, w],
                              W.coef[6, w], W.coef[7, w], W.max_lost, W.gamma)
            s += r[0]
    return s


@numba.njit(cache=False)
def tires_tables(t, Y, P):  # a kernel taking the profile's troughs and moment tables (kernels.tiremoments)
    W, M = P.tires, P.motion
    na = P.air.T.shape[1]
    s = 0.0
    for b in range(Y.shape[0]):
        x_nose, speed = af.kinematics(M, t[b])
        y = Y[b]
        for w in range(W.strut.shape[0]):
            i = W.strut[w]
            lo, hi = W.p_lo[w], W.p_hi[w]
            r = pneumatic_one(W.px[lo:hi], W.pz[lo:hi], W.crest[lo:hi], W.crest_span, W.trough[lo:hi],
                              W.tables[lo:hi], W.hint, w, x_nose + W.offset_x[w], y[na + i],
                              W.coef[0, w], W.coef[1, w], W.coef[2, w], W.coef[3, w], W.coef[4, w], W.coef[5, w],
                              W.coef[6, w], W.coef[7, w], W.max_lost, W.gamma)
            s += r[0]
    return s


@numba.njit(cache=False)
def tires_ranged(t, Y, P):  # a kernel taking the whole concatenated arrays and the wheel's vertex range
    W, M = P.tires, P.motion
    na = P.air.T.shape[1]
    s = 0.0
    for b in range(Y.shape[0]):
        x_nose, speed = af.kinematics(M, t[b])
        y = Y[b]
        for w in range(W.strut.shape[0]):
            i = W.strut[w]
            r = pneumatic_one(W.px, W.pz, W.p_lo[w], W.p_hi[w], W.crest, W.crest_span, W.trough, W.tables, W.hint,
                              w, x_nose + W.offset_x[w], y[na + i],
                              W.coef[0, w], W.coef[1, w], W.coef[2, w], W.coef[3, w], W.coef[4, w], W.coef[5, w],
                              W.coef[6, w], W.coef[7, w], W.max_lost, W.gamma, True)
            s += r[0]
    return s


import inspect
_params = inspect.signature(getattr(pneumatic_one, "py_func", pneumatic_one)).parameters
if "lo" in _params:
    tires = tires_ranged
elif "tables" in P.tires._fields:
    tires = tires_tables


def least(f):
    f()
    best = float("inf")
    for _ in range(repeat):
        c = time.thread_time(); f(); best = min(best, time.thread_time() - c)
    return best / len(t) * 1e6


acc = np.zeros(model.n)
wo = np.zeros((compiled.N_WHEEL_ROWS, model.n_wheels)); so = np.zeros((compiled.N_STRUT_ROWS, model.n_struts))
out = {"states": len(t), "wheels": model.n_wheels, "struts": model.n_struts,
       "forces_us": least(lambda: full(t, Y, P, acc, wo, so))}
if flagged:
    out["stage_us"] = least(lambda: stage(t, Y, P, acc, wo, so))
try:
    out["tires_us"] = least(lambda: tires(t, Y, P))
except Exception as exc:  # noqa: BLE001 - a tree whose tire kernel takes other arguments
    out["tires_us"] = None
    out["tires_error"] = type(exc).__name__
print(json.dumps(out))
"""


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--scenario", default=str(BENCH_SCENARIO))
    p.add_argument("--duration", type=float, default=2.0, help="seconds of the scenario integrated (default 2)")
    p.add_argument("--repeat", type=int, default=15)
    p.add_argument("--reference", default="", help="a previous release's src folder, run beside this tree")
    args = p.parse_args(argv)
    trees = {"this tree": str(ROOT / "src")}
    if args.reference:
        trees["previous release"] = args.reference
    note0 = load_note()
    res = {}
    for name, src in trees.items():
        env = dict(os.environ, PYTHONPATH=src + os.pathsep + os.environ.get("PYTHONPATH", ""))
        run = subprocess.run([sys.executable, "-c", CHILD, str(tree_input(src, args.scenario)), str(args.duration),
                              str(args.repeat)], env=env, capture_output=True, text=True)
        if run.returncode:
            raise SystemExit(f"eval_split.py: {name} failed:\n{run.stderr[-2000:]}")
        res[name] = json.loads(run.stdout.strip().splitlines()[-1])
    print(f"one force evaluation on the output states of {os.path.basename(args.scenario)} ({args.duration:g} s), "
          f"least of {args.repeat} ({note0} before; after: {load_note()})")
    for name, r in res.items():
        tires = r["tires_us"]
        rest = f"{r['forces_us'] - tires:.2f} us the rest (struts, stick-slip, airframe, modes)" if tires is not None \
            else f"tire calls n/a ({r.get('tires_error')})"
        tire_txt = f"{tires:.2f} us its {r['wheels']} tire calls, " if tires is not None else ""
        print(f"  {name:17s} forces {r['forces_us']:.2f} us an evaluation ({r['states']} states): {tire_txt}{rest}")
        if "stage_us" in r:
            print(f"  {'':17s} a stage evaluation (no deflections): {r['stage_us']:.2f} us")
    return 0


if __name__ == "__main__":
    sys.exit(main())
