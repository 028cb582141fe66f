# A 10-ft x 8-in bump at x = 100 m (a test obstacle severe enough to bottom struts and tires).
length_unit: in
extent: ['0 m', '500 m']
features:
  - {type: bump, start: '100 m', length: '10 ft', height: 8}
