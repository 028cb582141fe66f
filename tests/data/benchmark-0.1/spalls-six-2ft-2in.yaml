name: Six 2-ft x 2-in spalls
description: >
  The paper's third 60-knot aircraft case: a series of six rectangular spalls,
  each 2 ft long and 2 in deep with vertical walls. The paper gives no spacing;
  the pitch chosen here is 15 ft (4.572 m, leading edge to leading edge): one
  spall at each of six consecutive transverse joints of a pavement of 15-ft
  slabs, where spalls form. The whole series (77 ft) plus the 68-ft wheelbase
  of the default transport is crossed by nose and main gear within the paper's
  2 s at 60 kn (202 ft); at 60 kn a wheel meets a spall every 0.148 s (6.75 Hz).
  First leading wall at x = 100 m, last trailing wall at 123.4696 m; level
  ground from 0 to 500 m.
length_unit: in
extent: ['0 m', '500 m']
features:
  - {type: spalls, start: '100 m', length: '2 ft', depth: 2, count: 6, spacing: '15 ft'}
