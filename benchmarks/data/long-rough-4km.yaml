name: Long synthetic rough runway, 4 km (benchmark input)
description: >
  NOT a measurement: the deterministic synthetic profiles of make_long_profile.py beside this file
  (eight sine components, 2 to 256 m wavelengths; the two sides with different phases, so the left
  and right gears see different ground, as on a real runway), level ground outside 20-3980 m.
  Input of the 120-s, 1-kHz benchmark (benchmarks/long_run.py).
length_unit: m
extent: [0, 4000]
left: {csv: long-rough-4km.csv}
right: {csv: long-rough-4km-right.csv}
