name: 4-ft x 3-in ramp
description: >
  The paper's first 60-knot aircraft case: a linear rise of 3 in over 4 ft, then level
  at +3 in. The rise starts at x = 100 m and ends at 101.2192 m; level ground from
  0 to 500 m (100 m before the ramp, 398 m after it at the raised level).
length_unit: in
extent: ['0 m', '500 m']
features:
  - {type: ramp, start: '100 m', length: '4 ft', height: 3}
