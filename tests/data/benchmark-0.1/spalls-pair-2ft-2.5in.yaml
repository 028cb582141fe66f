name: Pair of 2-ft x 2.5-in spalls
description: >
  The paper's second 60-knot aircraft case: two rectangular spalls (chuck holes),
  each 2 ft long and 2.5 in deep with vertical walls. The paper gives no spacing;
  the pitch chosen here is 20 ft (6.096 m, leading edge to leading edge): spalls
  form at the transverse joints of jointed concrete, and 20 ft is a common slab
  length (15-20 ft joints), so this is a spall at each of two consecutive joints.
  At 60 kn (30.87 m/s) a wheel meets the second spall 0.197 s after the first
  (5.1 Hz). First spall's leading wall at x = 100 m, second at 106.096 m, last
  wall at 106.7056 m; level ground from 0 to 500 m (100 m before, 393 m after).
length_unit: in
extent: ['0 m', '500 m']
features:
  - {type: spalls, start: '100 m', length: '2 ft', depth: 2.5, count: 2, spacing: '20 ft'}
