name: 36 x 3-in bump under the left side only
description: >
  A rectangular bump 36 in long and 3 in high with vertical faces under the left
  wheels only (y > 0); the right side is level. Leading face at x = 100 m; level
  ground from 0 to 500 m (100 m before the bump, 399 m after). Excites roll and
  the antisymmetric modes.
length_unit: in
extent: ['0 m', '500 m']
left:
  features:
    - {type: bump, start: '100 m', length: 36, height: 3}
right:
  points:
    - ['0 m', 0]
    - ['500 m', 0]
