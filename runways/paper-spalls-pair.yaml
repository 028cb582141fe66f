name: Pair of 2-ft x 2.5-in spalls (the paper's n = 8 profile)
description: >
  The paper's pair of surface spalls exactly as it defines them: n = 8 points,
  two rectangular spalls 2 ft long and 2.5 in deep with vertical walls, the
  second one's leading wall 20 ft after the first one's (the pitch of
  spalls-pair-2ft-2.5in.yaml, which builds the same shape from a feature and
  adds level ground out to 500 m). Level ground beyond the first and last point.
length_unit: in
points:
  - ['100 m', 0]
  - ['100 m', -2.5]
  - ['100.6096 m', -2.5]
  - ['100.6096 m', 0]
  - ['106.096 m', 0]
  - ['106.096 m', -2.5]
  - ['106.7056 m', -2.5]
  - ['106.7056 m', 0]
