name: Step up of 3 in (the paper's n = 2 profile)
description: >
  The paper's step bump exactly as it defines it: n = 2 points, a vertical face
  3 in high at x = 100 m. Outside the two points the ground is level at the
  nearest end point's elevation (0 before, 3 in after), so the runway has no
  ends: a run may start and end anywhere.
length_unit: in
points:
  - ['100 m', 0]
  - ['100 m', 3]
