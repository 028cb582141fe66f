# The transport at 60 kn over a 36 x 3-in bump under the left side only: the response rolls.
name: one-side-bump-60kt
description: The 400,000-lb transport at 60 kn over a 36 x 3-in bump under its left gear only
aircraft: ../aircraft/transport-400k.yaml
runway: ../runways/one-side-bump.yaml
speed: 60 kn
start_x: 90 m
duration: 2 s
tire_model: pneumatic
output:
  rate: 1000 Hz
