# The transport at 60 kn over the paper's 8-point pair of spalls (first wall at x = 100 m); level
# ground beyond the first and last point, so start_x may be anything.
name: paper-spalls-pair-60kt
description: The 400,000-lb transport at 60 kn over the paper's pair of 2-ft x 2.5-in spalls (n = 8 points)
aircraft: ../aircraft/transport-400k.yaml
runway: ../runways/paper-spalls-pair.yaml
speed: 60 kn
start_x: 90 m
duration: 2 s
tire_model: pneumatic
output:
  rate: 1000 Hz
