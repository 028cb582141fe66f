name: 6 x 3-in bump
description: >
  The paper's validation bump (Fig. 14): a rectangular bump 6 in long and 3 in high
  with vertical faces, much shorter than the tire footprint. Leading face at
  x = 100 m, trailing face at 100.1524 m; level ground from 0 to 500 m (100 m
  before the bump, 399 m after).
length_unit: in
extent: ['0 m', '500 m']
features:
  - {type: bump, start: '100 m', length: 6, height: 3}
