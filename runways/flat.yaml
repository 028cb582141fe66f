name: Flat runway
description: >
  Level ground from x = 0 to 3000 m, no obstacle. A flat runway must give a flat
  response from the trimmed start; use it to check static equilibrium.
length_unit: m
points:
  - [0, 0]
  - [3000, 0]
