# The paper's three bench-mark profiles at 20 to 120 kn in 10-kn steps, with both tire models:
# 3 profiles x 11 speeds x 2 tire models = 66 cases. The base is the 60-kn ramp bench-mark
# (the 400,000-lb transport, 1000 Hz output, rtol 1e-6, atol 1e-8).
#
# Start and duration are relative to the obstacle, so that every case sees the same thing:
# the nose gear starts 10 m before the first obstacle (runway x = 90 m on all three profiles),
# and the run lasts until the rearmost (main) gear's tire has left the last obstacle, plus
# 1 s to let the response decay:
#   duration = (obstacle end + largest tire radius + wheelbase - start_x) / speed + 1 s
# (2.1 s at 60 kn over the ramp, 6.3 s at 20 kn over the six spalls). The nose gear ends at
# most 207 m down the runway, well inside the profiles' 500 m.
#
#   taxi-sim sweep scenarios/sweeps/benchmark-speeds.yaml --out out/sweep-benchmark
#   taxi-sim plot-sweep out/sweep-benchmark/results.csv -o docs/figures/sweep-benchmark-speeds.png
name: benchmark-speeds
description: The three bench-mark profiles, 20-120 kn, pneumatic and spring tire models
base: ../benchmark-60kt-ramp.yaml
mode: product
axes:
  runway:
    - ../../runways/ramp-4ft-3in.yaml
    - ../../runways/spalls-pair-2ft-2.5in.yaml
    - ../../runways/spalls-six-2ft-2in.yaml
  speed: {from: 20 kn, to: 120 kn, step: 10 kn}
  tire_model: [pneumatic, spring]
start_x: {before_obstacle: 10 m}
duration: {after_obstacle: 1 s}
