# The 120-s, 1-kHz run of long-120s-1khz.yaml on the level runway (runways/flat.yaml, level ground beyond
# its ends): what the simulation costs when the surface does not excite the aircraft. 23 topics at 1000 Hz.
#   taxi-sim run benchmarks/data/long-120s-1khz-flat.yaml -o out/long-120s-flat.mcap
name: long-120s-1khz-flat
description: 120 s at 60 kn on a level runway, 1000 Hz output (benchmark input)
aircraft: ../../aircraft/transport-400k.yaml
runway: ../../runways/flat.yaml
speed: 60 kn
start_x: 50 m
duration: 120 s
tire_model: pneumatic
output:
  rate: 1000 Hz
solver:
  rtol: 1.0e-6
  atol: 1.0e-8
