name: 20 x 3-in dip
description: >
  The paper's validation dip (Fig. 13): a rectangular dip 20 in long and 3 in deep
  with vertical walls. Leading wall at x = 100 m, trailing wall at 100.508 m; level
  ground from 0 to 500 m (100 m before the dip, 399 m after).
length_unit: in
extent: ['0 m', '500 m']
features:
  - {type: dip, start: '100 m', length: 20, depth: 3}
