"""The paper's 60-knot bench-mark (``taxi-sim benchmark``): both tire models over three profiles, CPU compared.

(Not to be confused with ``benchmarks/``, the performance scripts.)  Peaks are those of the solution.

The paper: with the pneumatic tire model the taxi simulation costs within
1 % of the CPU time it costs with the point-contact spring model.  Here each
case is run ``repeat`` times in one process, the two models alternating (and
their order swapping every repeat) so that machine noise hits both alike;
the reported CPU time is the median of ``time.process_time`` over the
integration (trim and file writing excluded; the trim's cost is reported
apart).
"""

from __future__ import annotations

import json
import os
import platform
import statistics
import sys
import time
from pathlib import Path

BENCHMARK_SCENARIOS = ("benchmark-60kt-ramp.yaml", "benchmark-60kt-spalls-pair.yaml",
                       "benchmark-60kt-spalls-six.yaml")
MODELS = ("pneumatic", "spring")


def default_scenario_dir() -> Path:
    """The scenarios folder of the checkout or of the working directory."""
    here = Path(__file__).resolve().parents[3] / "scenarios"
    return here if here.is_dir() else Path("scenarios")


def machine_info() -> dict:
    import numpy as np

    from ..kernels import precompiled
    from ..kernels import tire as kernels

    info = {"platform": platform.platform(), "processor": platform.processor() or platform.machine(),
            "cpu_count": os.cpu_count(), "python": sys.version.split()[0], "numpy": np.__version__,
            "compiled_tire_kernels": bool(kernels.ENABLED),
            "kernels": "compiled at install" if precompiled() else "numba, compiled at first use"}
    try:  # the installed version, without importing numba (the precompiled kernels do not)
        from importlib.metadata import version

        info["numba"] = version("numba")
    except ImportError:
        info["numba"] = None
    return info


def _peaks(result) -> dict:
    pk = result.peaks
    st = pk.get("stations", {})
    return {"pilot_accel_g": pk["stations_accel_g"].get("pilot"), "cg_accel_g": pk["stations_accel_g"].get("cg"),
            "pilot_t_s": st.get("pilot", {}).get("accel_g_t_s"), "cg_t_s": st.get("cg", {}).get("accel_g_t_s"),
            "struts": {s: {"max_vertical_N": d["max_vertical_N"], "max_abs_drag_N": d["max_abs_drag_N"]}
                       for s, d in pk["struts"].items()}}


def run_benchmark(repeat: int = 5, scenario_dir=None, duration: float | None = None, progress=None,
                  mcap_dir=None) -> dict:
    """Run the bench-mark; return the report (the JSON document).

    Parameters
    ----------
    repeat : int
        Measured runs per case (after one warm-up run each).
    scenario_dir : path, optional
        Where the three bench-mark scenarios are.
    duration : float, optional
        Simulated seconds (default: the scenarios', 2 s).
    progress : callable, optional
        ``progress(text)`` for each measured run.
    mcap_dir : path, optional
        Also write one MCAP file per case there (outside the timing).
    """
    from ..inputs.scenario import load_scenario
    from ..dynamics.simulation import build_model, simulate
    from ..results.sinks import McapSink

    t0 = time.process_time()
    scenario_dir = Path(scenario_dir) if scenario_dir else default_scenario_dir()
    cases, ratios, one_time = [], {}, {}
    for name in BENCHMARK_SCENARIOS:
        sc = load_scenario(scenario_dir / name)
        if duration:
            sc = sc.with_(duration=duration)
        profile = Path(sc.runway).stem
        models = {m: build_model(sc, m) for m in MODELS}
        first = {}
        for m in MODELS:  # warm-up: compilation, caches
            c0 = time.process_time()
            simulate(sc, model=models[m], keep=False)
            first[m] = time.process_time() - c0
        one_time[profile] = first
        cpu = {m: [] for m in MODELS}
        last = {}
        for k in range(repeat):
            order = MODELS if k % 2 == 0 else MODELS[::-1]
            for m in order:
                r = simulate(sc, model=models[m], keep=False)
                if not r.ok:
                    raise RuntimeError(f"bench-mark run {profile} {m} failed: {r.reason}")
                cpu[m].append(r.stats["cpu_s"])
                last[m] = r
                if progress:
                    progress(f"{profile:<24} {m:<10} run {k + 1}/{repeat}: {r.stats['cpu_s']:.3f} s CPU")
        for m in MODELS:
            r = last[m]
            cases.append({"profile": profile, "tire_model": m, "cpu_s": statistics.median(cpu[m]),
                          "cpu_s_runs": cpu[m], "sim_s": sc.duration, "steps": r.stats["steps"],
                          "rhs_evaluations": r.stats["rhs_evaluations"], "tire_calls": r.stats["tire_calls"],
                          "trim_cpu_s": r.stats["trim_cpu_s"],
                          "cpu_per_evaluation_us": 1e6 * statistics.median(cpu[m]) / r.stats["rhs_evaluations"], "real_time_factor": sc.duration / statistics.median(cpu[m]),
                          "peaks": _peaks(r)})
            if mcap_dir is not None:
                Path(mcap_dir).mkdir(parents=True, exist_ok=True)
                simulate(sc, model=models[m], keep=False, sinks=[McapSink(Path(mcap_dir) / f"{profile}-{m}.mcap")])
        # ratio of medians, and the median of the per-repeat ratios (paired, same moment)
        paired = [p / s for p, s in zip(cpu["pneumatic"], cpu["spring"])]
        ratios[profile] = statistics.median(cpu["pneumatic"]) / statistics.median(cpu["spring"])
        cases[-1]["paired_ratio_median"] = cases[-2]["paired_ratio_median"] = statistics.median(paired)
    return {"cases": cases, "ratios": ratios, "repeat": repeat,
            "one_time": {"first_run_cpu_s": one_time, "import_and_load_s": None},
            "machine": machine_info(), "benchmark_cpu_s": time.process_time() - t0}


def table(report: dict, units: str = "us") -> str:
    """The report as a text table."""
    lines = [f"{'profile':<24}{'tire model':<11}{'CPU s (median)':>15}{'RTF':>7}{'steps':>7}{'evals':>8}"
             f"{'tire calls':>11}{'pilot g':>9}{'CG g':>8}"]
    for c in report["cases"]:
        p = c["peaks"]
        lines.append(f"{c['profile']:<24}{c['tire_model']:<11}{c['cpu_s']:>15.4f}{c['real_time_factor']:>7.1f}"
                     f"{c['steps']:>7}{c['rhs_evaluations']:>8}{c['tire_calls']:>11}"
                     f"{p['pilot_accel_g']:>+9.3f}{p['cg_accel_g']:>+8.3f}")
    lines.append("")
    lines.append("pneumatic / spring CPU ratio (median of runs; paper: within 1 %):")
    for prof, r in report["ratios"].items():
        lines.append(f"  {prof:<24}{r:.3f}")
    m = report["machine"]
    lines.append(f"({report['repeat']} runs per case; {m['processor']}, {m['cpu_count']} CPUs, Python {m['python']}, "
                 f"compiled tire kernels: {'yes' if m['compiled_tire_kernels'] else 'no'}"
                 + (f", {m['kernels']}" if "kernels" in m else "") + ")")
    return "\n".join(lines)


def markdown(report: dict, figures=None) -> str:
    """The report as a Markdown section (for docs/benchmark.md)."""
    out = ["| profile | tire model | CPU s (median) | real-time factor | steps | RHS evaluations | tire calls | "
           "pilot g | CG g |", "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for c in report["cases"]:
        p = c["peaks"]
        out.append(f"| {c['profile']} | {c['tire_model']} | {c['cpu_s']:.4f} | {c['real_time_factor']:.1f} | "
                   f"{c['steps']} | {c['rhs_evaluations']} | {c['tire_calls']} | {p['pilot_accel_g']:+.3f} | "
                   f"{p['cg_accel_g']:+.3f} |")
    out += ["", "| profile | pneumatic / spring CPU ratio |", "| --- | ---: |"]
    out += [f"| {k} | {v:.3f} |" for k, v in report["ratios"].items()]
    return "\n".join(out)


def write_json(report: dict, path) -> None:
    from ..results.outpaths import write_text

    write_text(path, json.dumps(report, indent=2) + "\n")


def cpu_bar_chart(report: dict, path) -> None:
    """CPU time per profile, both models side by side (median, with the range of the runs)."""
    import numpy as np

    from ..plots.style import COLORS, LABELS, figure, save

    profiles = list(report["ratios"])
    fig, axes = figure(1, height=3.6, width=7.5)
    ax = axes[0, 0]
    width = 0.38
    for k, m in enumerate(MODELS):
        cases = [next(c for c in report["cases"] if c["profile"] == p and c["tire_model"] == m) for p in profiles]
        med = np.array([c["cpu_s"] for c in cases])
        lo = med - np.array([min(c["cpu_s_runs"]) for c in cases])
        hi = np.array([max(c["cpu_s_runs"]) for c in cases]) - med
        x = np.arange(len(profiles)) + (k - 0.5) * width
        ax.bar(x, med, width, color=COLORS[m], label=LABELS[m], yerr=[lo, hi], capsize=3)
    for i, p in enumerate(profiles):
        top = max(c["cpu_s"] for c in report["cases"] if c["profile"] == p)
        ax.annotate(f"ratio {report['ratios'][p]:.3f}", (i, top), textcoords="offset points", xytext=(0, 14),
                    ha="center", fontsize=9)
    ax.set_xticks(np.arange(len(profiles)), profiles)
    ax.set_ylabel("CPU time per run [s]")
    sim = report["cases"][0]["sim_s"]
    ax.set_title(f"Taxi simulation cost, {sim:g} s at 60 kn (median of {report['repeat']} runs, range shown)")
    ax.legend(frameon=False, loc="upper left")
    ax.set_ylim(0, ax.get_ylim()[1] * 1.15)
    save(fig, path)
