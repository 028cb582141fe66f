# The transport at 60 kn onto the paper's 2-point step (3 in up at x = 100 m). The profile has no
# ends: the ground is level beyond its two points, so start_x may be anything.
name: paper-step-3in-60kt
description: The 400,000-lb transport at 60 kn up the paper's 3-in step (n = 2 points)
aircraft: ../aircraft/transport-400k.yaml
runway: ../runways/paper-step-3in.yaml
speed: 60 kn
start_x: 90 m
duration: 2 s
tire_model: pneumatic
output:
  rate: 1000 Hz
