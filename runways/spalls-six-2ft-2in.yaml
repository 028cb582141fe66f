name: Six 2-ft x 2-in spalls
description: >
  The paper's third 60-knot aircraft case: a series of six rectangular spalls,
  each 2 ft long and 2 in deep with vertical walls. The paper gives no spacing;
  the pitch chosen here is 30 ft (9.144 m, leading edge to leading edge). At
  60 kn (30.87 m/s) a wheel crosses them at 3.38 Hz, close to the fuselage
  first vertical bending mode (about 3.5 Hz for the generic transport), so the
  series is a near-resonant, demanding case; 30 ft is also every other joint of
  a pavement with 15-ft slabs. First leading wall at x = 100 m, last trailing
  wall at 146.3296 m; level ground from 0 to 500 m (100 m before, 353 m after).
length_unit: in
extent: ['0 m', '500 m']
features:
  - {type: spalls, start: '100 m', length: '2 ft', depth: 2, count: 6, spacing: '30 ft'}
