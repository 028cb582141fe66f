name: 36 x 3-in bump
description: >
  The paper's validation bump (Fig. 12): a rectangular bump 36 in long and 3 in high
  with vertical faces. Leading face at x = 100 m, trailing face at 100.9144 m; level
  ground from 0 to 500 m (100 m before the bump, 399 m after).
length_unit: in
extent: ['0 m', '500 m']
features:
  - {type: bump, start: '100 m', length: 36, height: 3}
