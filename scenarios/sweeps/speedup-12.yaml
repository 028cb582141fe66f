# 12 cases for benchmarks/sweep_speedup.py: the 400,000-lb transport over the 4-ft x 3-in ramp and
# the six 2-ft x 2-in spalls at 20 to 120 kn in 20-kn steps, pneumatic tire model, start and
# duration relative to the obstacle as in benchmark-speeds.yaml.
#
#   taxi-sim sweep scenarios/sweeps/speedup-12.yaml --workers 2 --out out/sweep-speedup
name: speedup-12
description: 12 bench-mark cases for the sweep speed-up measurement
base: ../benchmark-60kt-ramp.yaml
axes:
  runway: ['../../runways/ramp-4ft-3in.yaml', '../../runways/spalls-six-*.yaml']
  speed: {from: 20 kn, to: 120 kn, step: 20 kn}
  tire_model: [pneumatic]
start_x: {before_obstacle: 10 m}
duration: {after_obstacle: 1 s}
