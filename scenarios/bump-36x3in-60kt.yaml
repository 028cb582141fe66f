# The transport at 60 kn over the paper's 36 x 3-in bump (a validation obstacle of the tire model,
# Figs. 12-14), vertical faces; obstacle at x = 100 m, nose gear starting 10 m before it.
name: bump-36x3in-60kt
description: The 400,000-lb transport at 60 kn over the 36 x 3-in bump
aircraft: ../aircraft/transport-400k.yaml
runway: ../runways/bump-36x3in.yaml
speed: 60 kn
start_x: 90 m
duration: 2 s
tire_model: pneumatic
output:
  rate: 1000 Hz
