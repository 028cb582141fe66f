"""Peak memory of long runs streaming to MCAP: flat in duration.

Usage: python benchmarks/memory.py [--durations 10 30 120] [--json OUT]

Each run is a fresh process: ``taxi-sim run`` of the transport at 20 kn on
the flat runway, output at 1 kHz to MCAP; its peak resident set size
(ru_maxrss of the child) is reported with the file size and CPU time.
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _common import ROOT, write_scenario


def run_child(scenario, out):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    p = subprocess.run([sys.executable, "-c", "from taxi_sim.cli import main; raise SystemExit(main())", "run",
                        str(scenario), "--output", str(out), "--quiet"], capture_output=True, text=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode:
        raise RuntimeError(p.stderr)
    return after.ru_maxrss / 1024.0, after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime, wall


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--durations", type=float, nargs="+", default=[10.0, 30.0, 120.0])
    ap.add_argument("--json")
    args = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        # ru_maxrss of RUSAGE_CHILDREN is the largest child so far: run the shortest first
        for d in sorted(args.durations):
            sc = write_scenario(tmp, f"flat{int(d)}", ROOT / "runways" / "flat.yaml", speed="20 kn",
                                start_x="30 m", duration=f"{d} s", rate="1000 Hz")
            out = tmp / f"flat{int(d)}.mcap"
            rss, cpu, wall = run_child(sc, out)
            rows.append({"duration_s": d, "samples": int(d * 1000) + 1, "peak_rss_mb": rss, "cpu_s": cpu,
                         "wall_s": wall, "file_mb": out.stat().st_size / 1e6})
            out.unlink()
    print(f"{'duration s':>10}{'samples':>10}{'peak RSS MB':>13}{'CPU s':>8}{'file MB':>9}")
    for r in rows:
        print(f"{r['duration_s']:>10.0f}{r['samples']:>10}{r['peak_rss_mb']:>13.0f}{r['cpu_s']:>8.1f}{r['file_mb']:>9.0f}")
    if args.json:
        Path(args.json).write_text(json.dumps({"rows": rows}, indent=2))


if __name__ == "__main__":
    main()
