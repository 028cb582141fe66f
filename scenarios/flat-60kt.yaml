# The transport at 60 kn on a level runway: after trim the response must stay flat
# (station accelerations below 0.001 g).
name: flat-60kt
description: The 400,000-lb transport at 60 kn on a level runway
aircraft: ../aircraft/transport-400k.yaml
runway: ../runways/flat.yaml
speed: 60 kn
start_x: 100 m
duration: 2 s
tire_model: pneumatic
output:
  rate: 1000 Hz
