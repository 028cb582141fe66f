#!/usr/bin/env python
"""One pneumatic tire call, in run order, against a C formulation of the same model.

The C formulation (``benchmarks/tire_reference.c``) is compiled here with ``cc -O3 -march=native`` and called
through ctypes once per batch (its loop over the calls is in C); the compiled kernel
:func:`taxi_sim.kernels.tire.pneumatic_one` is called from a numba loop the same way the
right-hand side calls it (inlined, one call per wheel position, the wheel's window hint kept
between calls, the profile's window crests prepared once before the batches).  With ``--reference SRC`` (the ``src`` folder of a previous release, e.g. a ``git worktree`` of its tag) the previous
release's kernel (its ``taxi_sim/kernels/tire.py``) is measured in the same run.

The wheel is the C-130 20.00-20 at 4 in of deflection into the local surface, moving forward 5 mm
a call (run order) over a rough profile whose vertex spacing puts 8 vertices (``--vertices``)
under the footprint's chord; ``--dense`` adds the 25-mm spacing of a road profiler.  Figures are
CPU nanoseconds a call, medians over repeated batches, the variants alternating in each repeat.

Usage::

    python benchmarks/tire_call.py [--repeats 15] [--json OUT]
"""

from __future__ import annotations

import argparse
import ctypes
import importlib.util
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent
sys.path.insert(0, str(ROOT))
from _common import load_note  # noqa: E402

IN = 0.0254
#: The C compiler's optimization flags (the best it does on this machine: -O3 for this CPU).
CFLAGS = ("-O3", "-march=native")
DEFLECTION = 4 * IN


C_LABEL = "C formulation (cc " + " ".join(CFLAGS) + ")"


def compile_c(folder: Path):
    """The C formulation as a ctypes library (compiled with cc and CFLAGS)."""
    lib = folder / "tire_reference.so"
    subprocess.run(["cc", *CFLAGS, "-shared", "-fPIC", "-o", str(lib), str(ROOT / "tire_reference.c"), "-lm"],
                   check=True)
    so = ctypes.CDLL(str(lib))
    dp = ctypes.POINTER(ctypes.c_double)
    so.run_order.restype = ctypes.c_double
    so.run_order.argtypes = [dp, dp, dp, ctypes.c_double, ctypes.c_ssize_t, dp, dp, ctypes.c_ssize_t, dp,
                             ctypes.c_double, ctypes.c_double, dp]
    return so


def _ptr(a):
    return a.ctypes.data_as(ctypes.POINTER(ctypes.c_double))


def load_reference_kernel(src: Path):
    """The previous release's tire kernel module, loaded from its file (it needs numpy and numba only).

    Its sibling kernel modules (``from .tiremoments import ...``) load from the same folder.
    """
    import types

    from numba import njit

    path = src / "taxi_sim" / "kernels" / "tire.py"
    pkg = types.ModuleType("reference_kernels")  # its ``from . import njit``: numba's, uncached
    pkg.__path__ = [str(path.parent)]
    pkg.njit = lambda *a, **k: njit(*a, **{**k, "cache": False})
    sys.modules["reference_kernels"] = pkg
    spec = importlib.util.spec_from_file_location("reference_kernels.tire", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _loop(kmod, njit):
    """A numba loop calling ``kmod.pneumatic_one`` once per axle position, as the right-hand side calls it.

    Each release's signature is followed: the window hint (``hints``), the profile's crests (``crest``) and
    its troughs and interior moment tables (``tables``), prepared once before the loop as the run's
    packing does, and the profile's vertex range (``lo``, ``hi``: here the whole arrays) are passed when
    the kernel takes them.
    """
    import inspect

    one = kmod.pneumatic_one
    params = inspect.signature(getattr(one, "py_func", one)).parameters

    if "tables" in params and "lo" in params:  # the whole arrays and the profile's vertex range
        @njit
        def tabled(px, pz, crest, span, trough, tables, xs, zs, c, max_lost, gamma):
            hints = np.zeros(1, dtype=np.int64)
            total = 0.0
            n = px.shape[0]
            for i in range(xs.shape[0]):
                r = one(px, pz, 0, n, crest, span, trough, tables, hints, 0, xs[i], zs[i], c[0], c[1], c[2], c[3],
                        c[4], c[5], c[6], c[7], max_lost, gamma, True)
                total += r[0]
            return total
    elif "tables" in params:
        @njit
        def tabled(px, pz, crest, span, trough, tables, xs, zs, c, max_lost, gamma):
            hints = np.zeros(1, dtype=np.int64)
            total = 0.0
            for i in range(xs.shape[0]):
                r = one(px, pz, crest, span, trough, tables, hints, 0, xs[i], zs[i], c[0], c[1], c[2], c[3], c[4],
                        c[5], c[6], c[7], max_lost, gamma)
                total += r[0]
            return total
    if "tables" in params:
        ready = {}  # crests, troughs and moment tables, prepared once per profile (as pack does), not timed

        def call_tabled(px, pz, xs, zs, c, ml, g):
            key = (id(px), float(c[0]))
            if key not in ready:
                ready[key] = (kmod.window_crests(px, pz, 2.0 * c[0]),) + tuple(kmod.profile_tables(px, pz, 2.0 * c[0]))
            crest, trough, tables = ready[key]
            return tabled(px, pz, crest, 2.0 * c[0], trough, tables, xs, zs, c, ml, g)

        return call_tabled
    if "crest" in params:
        @njit
        def loop(px, pz, crest, span, xs, zs, c, max_lost, gamma):
            hints = np.zeros(1, dtype=np.int64)
            total = 0.0
            for i in range(xs.shape[0]):
                r = one(px, pz, crest, span, hints, 0, xs[i], zs[i], c[0], c[1], c[2], c[3], c[4], c[5], c[6],
                        c[7], max_lost, gamma)
                total += r[0]
            return total

        prepared = {}  # the crests, prepared once per profile (as pack does once per run), not timed

        def call(px, pz, xs, zs, c, ml, g):
            key = (id(px), float(c[0]))
            if key not in prepared:
                prepared[key] = kmod.window_crests(px, pz, 2.0 * c[0])
            return loop(px, pz, prepared[key], 2.0 * c[0], xs, zs, c, ml, g)

        return call
    if "hints" in params:
        @njit
        def hinted(px, pz, xs, zs, c, max_lost, gamma):
            hints = np.zeros(1, dtype=np.int64)
            total = 0.0
            for i in range(xs.shape[0]):
                r = one(px, pz, hints, 0, xs[i], zs[i], c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], max_lost,
                        gamma)
                total += r[0]
            return total

        return hinted

    @njit
    def plain(px, pz, xs, zs, c, max_lost, gamma):
        total = 0.0
        for i in range(xs.shape[0]):
            r = one(px, pz, xs[i], zs[i], c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], max_lost, gamma)
            total += r[0]
        return total

    return plain


def loops(kt, ref):
    """numba loops calling each kernel once per position: {label: fn(px, pz, xs, zs, coef, max_lost, gamma)}."""
    from numba import njit

    out = {"taxi-sim (numba)": _loop(kt, njit)}
    if ref is not None:
        out["previous release (numba)"] = _loop(ref, njit)
    return out


def case(spacing, n_calls, coef, seed=1):
    """A rough profile of vertex ``spacing``, and ``n_calls`` axle positions 5 mm apart over it."""
    from taxi_sim.kernels.tire import level_ends

    R0 = coef[0]
    length = 10.0 + n_calls * 0.005 + 10.0
    rng = np.random.default_rng(seed)
    x = np.arange(0.0, length, spacing)
    z = 0.5 * IN * rng.uniform(-1.0, 1.0, len(x))
    xs = 10.0 + 0.005 * np.arange(n_calls)
    zs = np.interp(xs, x, z) + R0 - DEFLECTION
    px, pz = level_ends(x, z, (xs[0], xs[-1]))
    # vertices under the footprint: inside the tire circle
    inside = [int(np.sum((px - a) ** 2 + (pz - b) ** 2 < R0 * R0)) for a, b in zip(xs[::97], zs[::97])]
    return px, pz, xs, zs, float(np.mean(inside))


def run(args) -> dict:
    from taxi_sim.kernels import tire as kt
    from taxi_sim.tire import PneumaticTire, load_tire
    from taxi_sim.tire.pneumatic import GAMMA, MAX_LOST_VOLUME_FRACTION, PneumaticTireSet

    tire_file = Path(__file__).resolve().parents[1] / "aircraft" / "tires" / "c130-20.00-20.yaml"
    params = load_tire(tire_file)
    k = PneumaticTireSet([PneumaticTire(params)]).coefficients
    coef = np.array([k.R0[0], k.rb[0], k.area_scale[0], k.volume_scale[0], k.force_scale[0], k.p_abs0[0],
                     k.p_amb[0], k.p_carcass[0]])
    R0 = coef[0]
    chord = 2.0 * np.sqrt(2.0 * R0 * DEFLECTION - DEFLECTION ** 2)
    ref = None
    if args.reference and (Path(args.reference) / "taxi_sim" / "kernels" / "tire.py").exists():
        ref = load_reference_kernel(Path(args.reference))
    fns = loops(kt, ref)
    spacings = {f"{args.vertices} under the footprint": chord / args.vertices}
    if args.dense:
        spacings["25-mm spacing"] = 0.025
    with tempfile.TemporaryDirectory() as tmp:
        so = compile_c(Path(tmp))
        out = np.empty(11)
        results = {"load": load_note(), "cases": []}
        for name, spacing in spacings.items():
            px, pz, xs, zs, inside = case(spacing, args.calls, coef)
            crest = kt.window_crests(px, pz, 2.0 * R0)  # once per profile, as the run's packing
            variants = {C_LABEL: lambda: so.run_order(
                _ptr(px), _ptr(pz), _ptr(crest), 2.0 * R0, len(px), _ptr(xs), _ptr(zs), len(xs), _ptr(coef),
                MAX_LOST_VOLUME_FRACTION, GAMMA, _ptr(out))}
            for label, fn in fns.items():
                variants[label] = (lambda f=fn: f(px, pz, xs, zs, coef, MAX_LOST_VOLUME_FRACTION, GAMMA))
            totals = {label: v() for label, v in variants.items()}  # warm-up (compiles) and the answers
            samples = {label: [] for label in variants}
            for _ in range(args.repeats):
                for label, v in variants.items():
                    c0 = time.process_time()
                    v()
                    samples[label].append((time.process_time() - c0) / len(xs) * 1e9)
            c_ns = statistics.median(samples[C_LABEL])
            rows = []
            for label in variants:
                t = statistics.median(samples[label])
                rows.append({"variant": label, "ns_per_call": t, "over_c": t / c_ns,
                             "sum_vertical_N": totals[label]})
            results["cases"].append({"case": name, "spacing_m": spacing, "vertices_inside_circle": inside,
                                     "calls": len(xs), "repeats": args.repeats, "rows": rows})
    return results


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeats", type=int, default=15)
    p.add_argument("--calls", type=int, default=20000, help="calls (axle positions) per batch")
    p.add_argument("--vertices", type=int, default=8, help="vertices under the footprint's chord")
    p.add_argument("--dense", action="store_true", help="also the 25-mm spacing")
    p.add_argument("--reference", default="",
                   help="the previous release's src folder (its tire kernel is measured beside)")
    p.add_argument("--json")
    args = p.parse_args(argv)
    res = run(args)
    print(f"tire call in run order (C-130 20.00-20, 4 in deflection, 5 mm a call); {res['load']}")
    for c in res["cases"]:
        print(f"\n{c['case']}: spacing {c['spacing_m'] * 1e3:.1f} mm, {c['vertices_inside_circle']:.1f} vertices "
              f"inside the tire circle, {c['calls']} calls x {c['repeats']} repeats")
        print(f"  {'variant':34s} {'ns/call':>9s} {'/ C':>7s}  sum of vertical loads [N]")
        for r in c["rows"]:
            print(f"  {r['variant']:34s} {r['ns_per_call']:9.1f} {r['over_c']:7.2f}  {r['sum_vertical_N']:.12e}")
    if args.json:
        Path(args.json).write_text(json.dumps(res, indent=2), encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
