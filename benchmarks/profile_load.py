"""Time to load a long measured runway profile: a 4-km runway at 0.25-ft spacing (52,494 points).

Writes the profile as CSV and as ERD into a temporary folder, then loads each with
``taxi_sim.runway.load_runway`` several times and prints the median wall time.

    python benchmarks/profile_load.py [--repeat 7]
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
import warnings
from pathlib import Path

import numpy as np

from taxi_sim.runway import ISO8608_GD0, load_runway, random_roughness

FT = 0.3048


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args()
    dx = 0.25 * FT
    p = random_roughness(0.0, 4000.0, ISO8608_GD0["B"], spacing=dx, seed=1, band=(1 / 4000, 2.83))
    x, z = p.x / FT, p.z / FT
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        np.savetxt(folder / "p.csv", np.column_stack([x, z]), fmt="%.4f,%.6f", header="station_ft,elevation_ft",
                   comments="")
        (folder / "csv.yaml").write_text("length_unit: ft\ncsv: p.csv\n")
        erd = ["ERDFILEV2.00", f"1,{x.size},1,1,4,0.25,0", "SHORTNAMElev", "UNITSNAMft", "XUNITS  ft", "END"]
        (folder / "p.erd").write_text("\n".join(erd) + "\n" + "\n".join(f"{v:.6f}" for v in z) + "\n")
        (folder / "erd.yaml").write_text("length_unit: ft\nerd: p.erd\n")
        print(f"profile: {x.size:,} points over {x[-1] * FT / 1000:.2f} km")
        for form in ("csv", "erd"):
            times = []
            for _ in range(args.repeat):
                t0 = time.perf_counter()
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    r = load_runway(folder / f"{form}.yaml")
                times.append(time.perf_counter() - t0)
            assert r.profile_for(0.0).x.size == x.size
            print(f"{form}: median {statistics.median(times) * 1e3:.0f} ms over {args.repeat} loads "
                  f"(min {min(times) * 1e3:.0f} ms)")


if __name__ == "__main__":
    main()
