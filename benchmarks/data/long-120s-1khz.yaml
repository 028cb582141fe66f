# The 120-s, 1-kHz benchmark run of issue 13: the 400,000-lb transport at 60 kn over 3.7 km of the
# synthetic rough profile long-rough-4km.yaml, 23 topics at 1000 Hz (2.76 million messages).
#   taxi-sim run benchmarks/data/long-120s-1khz.yaml -o out/long-120s.mcap
name: long-120s-1khz
description: 120 s at 60 kn over a 4-km synthetic rough profile, 1000 Hz output (benchmark input)
aircraft: ../../aircraft/transport-400k.yaml
runway: long-rough-4km.yaml
speed: 60 kn
start_x: 50 m
duration: 120 s
tire_model: pneumatic
output:
  rate: 1000 Hz
solver:
  rtol: 1.0e-6
  atol: 1.0e-8
