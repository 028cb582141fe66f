"""Write runways/measured-3track.erd: a synthetic (not measured) three-track runway profile.

Run from the repository root: ``python runways/make_measured_3track.py``.  Deterministic (fixed
seeds).  2,000 m at 0.25-ft (0.0762 m) spacing, three channels as a multi-track inertial profiler
records them (nose track at y = 0, main-gear tracks at y = +-3.8 m, set in measured-3track.yaml):

- long waves common to all tracks: ISO 8608 class B roughness from 0.0005 to 0.05 cycles/m
  (wavelengths 20 m to 2 km) plus a 1.2-m crest over the runway's length (a vertical curve);
- short waves of each track: class A from 0.05 to 2.83 cycles/m, independent seeds;
- a 1-cosine repair hump 12 m long, 25 mm high at x = 1,150 m under the left main track only.

Elevations are written in mm, stations in ft (XUNITS ft), as ProVAL writes ERD text files.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from taxi_sim.runway import ISO8608_GD0, one_cosine, random_roughness

FT = 0.3048
LENGTH = 2000.0
DX = 0.25 * FT
OUT = Path(__file__).with_name("measured-3track.erd")


def main() -> None:
    n = int(LENGTH / DX)
    x = np.arange(n) * DX
    common = random_roughness(0.0, LENGTH, ISO8608_GD0["B"], band=(0.0005, 0.05), spacing=DX, seed=11, taper=0)
    crest = 1.2 * np.sin(np.pi * x / LENGTH)
    base = np.interp(x, common.x, common.z) + crest
    channels = {}
    for k, name in enumerate(("Nose", "LeftMain", "RightMain")):
        short = random_roughness(0.0, LENGTH, ISO8608_GD0["A"], band=(0.05, 2.83), spacing=DX, seed=21 + k, taper=0)
        channels[name] = base + np.interp(x, short.x, short.z)
    hump = one_cosine(1150.0, 12.0, 0.025)
    channels["LeftMain"] = channels["LeftMain"] + np.interp(x, hump.x, hump.z)
    names = list(channels)
    lines = ["ERDFILEV2.00",
             f"{len(names):6d},{n:8d},     1,     1,     4,  {DX / FT:.7f},     0",
             "TITLE   Synthetic three-track runway profile (not a measurement; runways/make_measured_3track.py)",
             "SHORTNAM" + "".join(f"{s:<10s}" for s in names),
             "UNITSNAM" + "".join(f"{'mm':<10s}" for _ in names),
             "XUNITS  ft",
             "END"]
    data = np.column_stack([channels[s] * 1e3 for s in names])
    body = "\n".join(" ".join(f"{v:9.3f}" for v in row) for row in data)
    OUT.write_text("\n".join(lines) + "\n" + body + "\n", encoding="utf-8")
    print(f"wrote {OUT} ({n:,} samples x {len(names)} channels)")


if __name__ == "__main__":
    main()
