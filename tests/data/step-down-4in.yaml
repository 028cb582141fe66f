# A 4-in step down at x = 100 m (a test obstacle: the wheels leave the ground after it).
length_unit: in
extent: ['0 m', '500 m']
features:
  - {type: step, at: '100 m', height: -4}
