#!/usr/bin/env python
"""Write long-rough-4km.csv and long-rough-4km-right.csv: a deterministic, synthetic rough runway 4 km long
(NOT a measurement), its left and right sides different, as on a real runway.

z(x) = w(s) * sum_j a_j sin(2 pi s / L_j + phi_j), s = x - 20 m, L_j = 256, 128, 64, 32, 16, 8, 4, 2 m,
phi_j = 1.7 j on the left and 1.7 j + 0.9 j^2 on the right (j = 1..8; the long waves nearly shared),
a_j = 5 mm * sqrt(L_j / 32 m), w a raised-cosine taper over the first and last 10 m; rows every
0.25 m from x = 20 to 3980 m (15,841 rows), level ground outside (the YAML's extent is 0-4000 m).
It is the input of the 120-s, 1-kHz benchmark (benchmarks/end_to_end.py):

    python benchmarks/data/make_long_profile.py
"""

from pathlib import Path

import numpy as np

x = np.arange(20.0, 3980.0 + 1e-9, 0.25)
s = x - 20.0
length = s[-1]
w = np.minimum(1.0, np.minimum(s, length - s) / 10.0)
w = 0.5 - 0.5 * np.cos(np.pi * w)
L = np.array([256.0, 128.0, 64.0, 32.0, 16.0, 8.0, 4.0, 2.0])
a = 0.005 * np.sqrt(L / 32.0)
for name, phase in (("long-rough-4km.csv", lambda j: 1.7 * j), ("long-rough-4km-right.csv",
                                                                 lambda j: 1.7 * j + 0.9 * j * j)):
    z = w * sum(a[j] * np.sin(2 * np.pi * s / L[j] + phase(j + 1)) for j in range(len(L)))
    out = Path(__file__).with_name(name)
    with open(out, "w", encoding="utf-8", newline="\n") as f:
        f.write("x_m,z_m\n")
        for xi, zi in zip(x, z):
            f.write(f"{xi:.2f},{zi:.6f}\n")
    print(f"wrote {out} ({x.size} rows, z {z.min() * 1000:.1f} to {z.max() * 1000:.1f} mm)")
