#!/usr/bin/env python
"""Tire-model throughput: the pneumatic (enveloping) model against the point-contact spring model.

Three measurements, all in CPU time (``time.process_time``), each the median
of repeated batches:

1. One call for 14 wheels (the 400,000-lb transport's wheel count), as the
   right-hand side of the aircraft model makes it: the cost of one call and
   the wheel evaluations per second it gives.
2. The same call on a 10-vertex and on a 40,000-vertex profile, measured
   side by side in one run (the repeats alternate between the two), to show
   that the cost per call does not grow with the profile's length (the window
   [x_s - R0, x_s + R0] is found by bisection).  Both profiles have the same
   vertex spacing, so every wheel's window holds about the same number of
   elements; the table gives that number.
3. One large batched call (100,000 axle positions by default) on the long
   profile: wheel evaluations per second when the per-call overhead is spread
   over many wheels.

When the tire sets accept ``jit=`` (compiled kernels), both the default
(compiled) path and the numpy reference path are measured.

Usage::

    python benchmarks/tire_throughput.py
    python benchmarks/tire_throughput.py --json out/tire-throughput.json
    python benchmarks/tire_throughput.py --quick          # a few seconds, rough figures

Timing figures depend on the machine and its load; nothing here is asserted.
"""

from __future__ import annotations

import argparse
import inspect
import json
import os
import platform
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
IN = 0.0254
WHEELS = 14


def default_tire() -> Path:
    for p in (ROOT / "aircraft" / "tires" / "c130-20.00-20.yaml", ROOT / "tests" / "data" / "tire-c130.yaml"):
        if p.exists():
            return p
    raise SystemExit("no C-130 tire file found; give one with --tire")


def make_profile(n_vertices: int, spacing: float, amplitude: float, seed: int):
    """A rough profile of ``n_vertices`` vertices ``spacing`` apart, starting at x = 0."""
    from taxi_sim.runway import Profile

    rng = np.random.default_rng(seed)
    x = spacing * np.arange(n_vertices)
    z = amplitude * rng.uniform(-1.0, 1.0, n_vertices)
    return Profile(x, z, name=f"{n_vertices}-vertex")


def axle_positions(profile, n: int, margin: float, deflection: float, radius: float, seed: int):
    """``n`` axle positions over the profile's vertices, each ``deflection`` into the local surface."""
    rng = np.random.default_rng(seed)
    a, b = profile.extent
    x = rng.uniform(a + margin, b - margin, n) if b - a > 2 * margin else np.full(n, 0.5 * (a + b))
    if b - a > 2 * margin:
        x.sort()
    z = profile.elevation(x) + radius - deflection
    return x, z


def window_elements(profile, x, radius) -> int:
    """Most profile elements met by any wheel's window [x - R0, x + R0]."""
    px = profile.padded_x
    lo = np.searchsorted(px, x - radius, side="right") - 1
    hi = np.searchsorted(px, x + radius, side="right") - 1
    return int((hi - lo).max()) + 1


def cpu_per_call(fn, calls: int) -> float:
    """CPU seconds per call of ``fn``, over one batch of ``calls`` calls."""
    t0 = time.process_time()
    for _ in range(calls):
        fn()
    return (time.process_time() - t0) / calls


def calls_for(fn, target: float) -> int:
    """A batch size whose CPU time is about ``target`` seconds (at least 1)."""
    t = cpu_per_call(fn, 3)
    if t <= 0:
        t = cpu_per_call(fn, 200)
    return max(1, int(target / max(t, 1e-9)))


def build_sets(tire_params, n: int):
    """{label: tire set of n wheels}: pneumatic and spring, compiled and numpy paths when both exist."""
    from taxi_sim.tire import PneumaticTire, PneumaticTireSet, SpringTire, SpringTireSet

    pneumatic, spring = PneumaticTire(tire_params), SpringTire(tire_params)
    sets = {}
    for model, cls, tire in (("pneumatic", PneumaticTireSet, pneumatic), ("spring", SpringTireSet, spring)):
        if "jit" in inspect.signature(cls).parameters:
            sets[f"{model} (compiled)"] = cls([tire] * n, jit=True)
            sets[f"{model} (numpy)"] = cls([tire] * n, jit=False)
        else:
            sets[model] = cls([tire] * n)
    return sets


def kernel_note() -> str:
    try:
        from taxi_sim.kernels import tire as kernels
    except ImportError:
        return "numpy kernels only (no taxi_sim.kernels.tire)"
    if getattr(kernels, "ENABLED", False):
        return "compiled kernels enabled (numba)"
    return "compiled kernels present but disabled (TAXI_SIM_JIT=0 or numba missing): '(compiled)' rows use numpy"


def run(args) -> dict:
    from taxi_sim.tire import load_tire

    params = load_tire(args.tire)
    R0 = params.outside_radius
    deflection = 4 * IN
    spacing = 0.25  # m, a measured-profile spacing; the same for both profiles
    short = make_profile(10, spacing, 0.5 * IN, seed=1)
    long = make_profile(40_000, spacing, 0.5 * IN, seed=2)
    # 14 wheels over each profile's vertices (for the 10-vertex profile all near its middle,
    # whose 2.25-m span is about one tire diameter and a half)
    cases = {
        "10-vertex": (short, *axle_positions(short, WHEELS, 0.0, deflection, R0, seed=3)),
        "40,000-vertex": (long, *axle_positions(long, WHEELS, 5.0, deflection, R0, seed=4)),
    }
    sets14 = build_sets(params, WHEELS)
    results = {"per_call": [], "batch": []}

    # warm up every path (compiles the compiled kernels, fills caches)
    for s in sets14.values():
        for prof, x, z in cases.values():
            s.evaluate(prof.padded_x, prof.padded_z, x, z)

    # --- 14 wheels per call, both profiles side by side --------------------------
    samples = {(label, case): [] for label in sets14 for case in cases}
    batch = {}
    for label, s in sets14.items():
        for case, (prof, x, z) in cases.items():
            batch[(label, case)] = calls_for(lambda: s.evaluate(prof.padded_x, prof.padded_z, x, z),
                                             args.target)
    for _ in range(args.repeats):
        for label, s in sets14.items():
            for case, (prof, x, z) in cases.items():  # the two profiles alternate within each repeat
                samples[(label, case)].append(cpu_per_call(
                    lambda: s.evaluate(prof.padded_x, prof.padded_z, x, z), batch[(label, case)]))
    for label in sets14:
        row = {"model": label}
        for case, (prof, x, _z) in cases.items():
            t = statistics.median(samples[(label, case)])
            row[case] = {"vertices": int(prof.x.size), "window_elements": window_elements(prof, x, R0),
                         "calls_per_batch": batch[(label, case)], "repeats": args.repeats,
                         "cpu_us_per_call": t * 1e6, "calls_per_s": 1.0 / t,
                         "wheel_evals_per_s": WHEELS / t}
        a, b = row["10-vertex"]["cpu_us_per_call"], row["40,000-vertex"]["cpu_us_per_call"]
        row["long_over_short"] = b / a
        results["per_call"].append(row)

    # --- one large batched call ----------------------------------------------------
    n = args.batch
    x, z = axle_positions(long, n, 5.0, deflection, R0, seed=5)
    sets_n = build_sets(params, n)
    for label, s in sets_n.items():
        s.evaluate(long.padded_x, long.padded_z, x, z)  # warm-up
        times = [cpu_per_call(lambda: s.evaluate(long.padded_x, long.padded_z, x, z), 1)
                 for _ in range(args.batch_repeats)]
        t = statistics.median(times)
        results["batch"].append({"model": label, "axle_positions": n, "repeats": args.batch_repeats,
                                 "cpu_ms_per_call": t * 1e3, "wheel_evals_per_s": n / t})

    results["setup"] = {
        "tire": str(args.tire), "deflection_in": deflection / IN, "vertex_spacing_m": spacing,
        "wheels_per_call": WHEELS, "clock": "time.process_time (CPU time of the whole process, all threads)",
        "statistic": "median of repeats", "kernels": kernel_note(),
        "python": platform.python_version(), "numpy": np.__version__, "machine": platform.machine(),
        "processor": platform.processor() or platform.machine(), "cpu_count": os.cpu_count(),
    }
    return results


def print_table(r: dict) -> None:
    s = r["setup"]
    print(f"Tire-model throughput ({s['tire']}, {s['deflection_in']:.0f} in deflection, "
          f"profiles at {s['vertex_spacing_m']} m vertex spacing)")
    print(f"CPU time (time.process_time), medians of repeats; {s['kernels']}")
    print(f"Python {s['python']}, numpy {s['numpy']}, {s['cpu_count']} CPUs ({s['machine']})")
    print()
    print(f"One call for {s['wheels_per_call']} wheels")
    head = (f"  {'model':<22} {'profile':>14} {'window el.':>10} {'us/call':>10} {'calls/s':>10} "
            f"{'wheel evals/s':>14}")
    print(head)
    print("  " + "-" * (len(head) - 2))
    for row in r["per_call"]:
        for case in ("10-vertex", "40,000-vertex"):
            c = row[case]
            print(f"  {row['model']:<22} {case:>14} {c['window_elements']:>10d} {c['cpu_us_per_call']:>10.1f} "
                  f"{c['calls_per_s']:>10,.0f} {c['wheel_evals_per_s']:>14,.0f}")
        print(f"  {'':<22} {'40,000 / 10':>14} {'':>10} {row['long_over_short']:>10.2f}")
    print()
    b = r["batch"][0]["axle_positions"]
    print(f"One batched call, {b:,} axle positions on the 40,000-vertex profile")
    head = f"  {'model':<22} {'ms/call':>10} {'wheel evals/s':>14}"
    print(head)
    print("  " + "-" * (len(head) - 2))
    for row in r["batch"]:
        print(f"  {row['model']:<22} {row['cpu_ms_per_call']:>10.2f} {row['wheel_evals_per_s']:>14,.0f}")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--tire", type=Path, default=None, help="tire file (default: the C-130 tire)")
    p.add_argument("--repeats", type=int, default=15, help="repeats of each 14-wheel batch (default 15)")
    p.add_argument("--target", type=float, default=0.05,
                   help="CPU seconds per 14-wheel batch, which sets the calls per batch (default 0.05)")
    p.add_argument("--batch", type=int, default=100_000, help="axle positions in the batched call (default 100000)")
    p.add_argument("--batch-repeats", type=int, default=7, help="repeats of the batched call (default 7)")
    p.add_argument("--quick", action="store_true", help="fewer, shorter repeats (rough figures)")
    p.add_argument("--json", type=Path, help="also write the figures to this JSON file")
    args = p.parse_args(argv)
    args.tire = args.tire or default_tire()
    if args.quick:
        args.repeats, args.target, args.batch_repeats = 5, 0.01, 3
    if min(args.repeats, args.batch_repeats, args.batch) < 1 or args.target <= 0:
        p.error("--repeats, --batch-repeats and --batch must be at least 1, --target greater than 0")
    sys.path.insert(0, str(ROOT / "src"))  # run from a checkout without installing
    results = run(args)
    print_table(results)
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(results, indent=2) + "\n", encoding="utf-8")
        print(f"\nwrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
