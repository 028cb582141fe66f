name: Long synthetic rough profile, 4 km (benchmark input)
description: >
  NOT a measurement: the deterministic synthetic profile of make_long_profile.py beside this file
  (eight sine components, 2 to 256 m wavelengths), level ground outside 20-3980 m.
  Input of the 120-s, 1-kHz benchmark (benchmarks/end_to_end.py).
length_unit: m
extent: [0, 4000]
csv: long-rough-4km.csv
