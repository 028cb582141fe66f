# A small test aircraft: a nose strut and two main struts, two elastic modes.
# Values are round numbers for tests, not a design.
name: test tricycle
mass:
  gross_weight: 150000 lbf
  cg: {x: 0 m, y: 0 m}
  cg_height: 3.0 m
  pitch_inertia: 4.0e6 kg*m^2
  roll_inertia: 2.0e6 kg*m^2
stations:
  pilot: {x: 20 m, y: 0.5 m}
  cg: {x: 0 m, y: 0 m}
aero:
  wing_area: 200 m^2
  mean_chord: 6 m
  lift_coefficient: 0.5
  pitching_moment_coefficient: -0.02
  pitch_damping_coefficient: -15
struts:
  nose:
    x: 18 m
    unsprung_weight: 500 lbf
    stroke: 16 in
    piston_area: 20 in^2
    air_volume_extended: 500 in^3
    air_pressure_extended: 300 psi
    hydraulic_area: 25 in^2
    orifice_area: 0.5 in^2
  main-left:
    x: -2 m
    y: 3.5 m
    unsprung_weight: 1500 lbf
    stroke: 20 in
    piston_area: 40 in^2
    air_volume_extended: 900 in^3
    air_pressure_extended: 350 psi
    hydraulic_area: 40 in^2
    orifice_area: 0.9 in^2
    rebound_orifice_area: 0.5 in^2
  main-right:
    x: -2 m
    y: -3.5 m
    unsprung_weight: 1500 lbf
    stroke: 20 in
    piston_area: 40 in^2
    air_volume_extended: 900 in^3
    air_pressure_extended: 350 psi
    hydraulic_area: 40 in^2
    orifice_area: 0.9 in^2
    rebound_orifice_area: 0.5 in^2
wheels:
  nose-l: {strut: nose, y_offset: 0.4 m, tire: tire-c130.yaml}
  nose-r: {strut: nose, y_offset: -0.4 m, tire: tire-c130.yaml}
  main-left-o: {strut: main-left, y_offset: 0.6 m, tire: tire-c130.yaml}
  main-left-i: {strut: main-left, y_offset: -0.6 m, tire: tire-c130.yaml}
  main-right-i: {strut: main-right, y_offset: 0.6 m, tire: tire-c130.yaml}
  main-right-o: {strut: main-right, y_offset: -0.6 m, tire: tire-c130.yaml}
modes:
  wing-sym:
    frequency: 2.5 Hz
    damping_ratio: 0.02
    generalized_mass: 8000 kg
    shape:
      struts: {main-left: 0.1, main-right: 0.1}
      stations: {pilot: -0.3, cg: 0.05}
  fuselage:
    frequency: 3.5 Hz
    damping_ratio: 0.02
    generalized_mass: 5000 kg
    shape:
      struts: {nose: 0.6, main-left: -0.05, main-right: -0.05}
      stations: {pilot: 1.0, cg: -0.1}
