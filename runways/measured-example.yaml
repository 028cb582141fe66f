name: Measured-profile example (synthetic)
description: >
  Shows the csv form. measured-example.csv is NOT a measurement: it is a synthetic
  rough profile generated deterministically, 401 rows at 0.25 m from x = 100 to
  200 m, z = w(s) * sum_j a_j sin(2 pi s / L_j + 1.7 j) with s = x - 100 m,
  L_j = 32, 16, 8, 4, 2, 1 m (j = 1..6), a_j = 6 mm * sqrt(L_j / 32 m), and w a
  raised-cosine taper over the first and last 5 m so it starts and ends at z = 0
  (about 5.8 mm rms, -12 to +14 mm). Level ground from 0 to 400 m (100 m before
  the rough stretch, 200 m after).
length_unit: m
extent: [0, 400]
csv: measured-example.csv
