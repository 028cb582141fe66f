# The paper's 60-knot bench-mark: the 400,000-lb, 14-wheel transport over the pair of 2-ft x 2.5-in spalls.
# The obstacle starts at runway x = 100 m; the nose gear starts at x = 90 m, so the nose
# gear meets it at t = 0.32 s and the main gear (68 ft behind) at t = 1.0 s: both cross it within 2 s.
name: benchmark-60kt-spalls-pair
description: The paper's 60-kn bench-mark over the pair of 2-ft x 2.5-in spalls
aircraft: ../aircraft-0.1/transport-400k.yaml
runway: spalls-pair-2ft-2.5in.yaml
speed: 60 kn
start_x: 90 m
duration: 2 s
tire_model: pneumatic
output:
  rate: 1000 Hz
solver:
  rtol: 1.0e-6
  atol: 1.0e-8
