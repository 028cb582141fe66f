# Default aircraft of taxi-sim: a GENERIC 400,000-lb transport, not a real type.
#
# Layout: nose strut with 2 wheels; 3 main struts per side in tandem (bogie-less, each strut
# with its own oleo and 2 wheels, like the A400M's 3 twin-wheel legs per side) with the
# paper's C-130 20.00-20 tires; 14 wheels on 7 struts, as the paper's 400,000-lb bench-mark
# transport.  Fuselage length 150 ft, span 160 ft (not keys of the format; used by
# docs/derivations/transport-400k.py, which computes every derived figure quoted below and
# checks it against DESIGN.md "Typical ranges").
#
# Axes: x forward, y to the LEFT, z up.  Datum: the nose tip, at x = 0, y = 0 on the
# centreline; every position aft of the nose therefore has a NEGATIVE x.  Heights are above
# the ground at the static (trimmed) position.  Bare numbers are SI.
name: transport-400k
description: >-
  Generic 400,000-lb four-engine transport: 7 struts (nose + 3 tandem main struts per
  side), 14 wheels, rigid heave/pitch/roll and 4 elastic modes.  Figures are estimates and
  scaling rules checked by docs/derivations/transport-400k.py; not a real type.

mass:
  gross_weight: '400000 lbf'        # the paper's bench-mark transport (400,000 lb gross weight);
                                    # whole aircraft, unsprung weights of the struts included
  cg:
    x: '-74.5 ft'                   # 49.7 % of the fuselage length; chosen for an 8.1 % nose-gear
                                    # share: (x_cg - x_mains)/(x_nose - x_mains) = 5.5/68 = 0.081
    y: '0 m'                        # on the centreline
  cg_height: '14 ft'                # estimate: high-wing transport, fuselage ~22 ft deep on a low
                                    # floor (~5 ft); drag arm to the main axle 12.1 ft (script)
  pitch_inertia: '1.0e7 slug*ft^2'  # Iyy of the airframe (unsprung masses excluded) about the CG:
                                    # radius of gyration 0.19 x 150 ft = 28.5 ft (DESIGN rule) on
                                    # 12,050 slug -> 0.98e7; lumped-mass model of the script 1.08e7
  roll_inertia: '7.6e6 slug*ft^2'   # Ixx of the airframe about the CG: radius of gyration 25.1 ft on
                                    # 12,050 slug = 0.31 x the 80-ft semi-span, the Boeing 747's ratio
                                    # (Ix 18.2e6 slug ft^2 at 636,636 lb, span 195.7 ft: Nelson, Flight
                                    # Stability and Automatic Control, App. B); lumped-mass model of
                                    # the script 8.3e6

stations:                           # output stations (vertical acceleration in g)
  pilot: {x: '-9 ft', y: '1.75 ft'}     # left seat, estimate: 9 ft aft of the nose tip, 21 in left
  cg: {x: '-74.5 ft', y: '0 ft'}        # at the CG
  tail: {x: '-145 ft', y: '0 ft'}       # aft fuselage, 5 ft ahead of the tail end
  wingtip-left: {x: '-96 ft', y: '80 ft'}    # tip mid-chord: 70 ft of span aft-swept ~22 deg
  wingtip-right: {x: '-96 ft', y: '-80 ft'}  # from the root mid-chord (estimate)

aero:                               # at ground-roll attitude, flaps at the take-off setting
  air_density: '1.225 kg/m^3'       # ISA sea level
  wing_area: '3200 ft^2'            # estimate: wing loading 125 lbf/ft^2, between the Boeing
                                    # 707-320B (~110) and C-17 (~154), A400M ~130; span 160 ft, AR 8
  mean_chord: '21.5 ft'             # mean aerodynamic chord of a trapezoidal wing, 3,200 ft^2,
                                    # span 160 ft, taper 0.35 (root chord 29.6 ft)
  lift_coefficient: 0.75            # estimate: ground attitude with take-off flaps; taxi lift at
                                    # 60 kn = 583 Pa x 297 m^2 x 0.75 = 29,200 lbf = 7.3 % of weight
  pitching_moment_coefficient: -0.08  # about the CG, estimate: nose-down flap increment partly
                                      # offset by the tail, elevator neutral; at 60 kn -67,000 lbf ft,
                                      # adds ~990 lbf to the nose-gear load
  pitch_damping_coefficient: -25.0  # Cm_q per rad of q c/(2V), estimate: transports -20..-40

# Oleo struts.  Static ground loads by moment balance (taxi lift neglected): nose 32,350 lbf,
# each main strut 61,275 lbf (6 equal); oleo loads are these less the unsprung weight.  With
# oleo loads linear in x instead (rigid airframe on equal-stiffness struts) the main struts
# carry 57,100-61,500 lbf: static stroke 0.77-0.79 of the stroke, 1,630-1,760 psi.
# Sizing rule (estimate, common design guidance): extended : static absolute air pressure
# about 1 : 4, static stroke ~0.78 of the stroke, orifice damping at a 1 m/s stroke rate about
# the static oleo load.  The nose strut's static stroke + tire deflection (20.2 in) matches
# the mains' (20.2 in): the script's rigid trim, which starts with every strut fully extended
# and every tire just touching, sits level (pitch +0.002 deg).
# seal_friction is omitted (0 lbf, the default): no data for a generic strut; a typical value
# would be 1-3 % of the static load (estimate); leaving it out errs toward less damping.
struts:
  nose:
    x: '-12 ft'                     # estimate: under the flight deck, 3 ft aft of the pilot
    y: '0 ft'
    unsprung_weight: '800 lbf'      # estimate: 2 tires ~150 lb + 2 wheels ~80 lb (no brakes),
                                    # axle, piston, steering collar ~340 lb
    stroke: '22 in'                 # estimate; nose strokes of large transports ~18-26 in
    piston_area: '20 in^2'          # A_a: 5.05-in piston; 31,550 lbf oleo load at 1,580 psi
    air_volume_extended: '525 in^3' # V0: static stroke 17.3 in (0.785 of stroke) with p0 below;
                                    # 85 in^3 left at full stroke (4,200 psi)
    air_pressure_extended: '380 psi'  # p0, gauge: static/extended absolute pressure 4.0;
                                      # top-out preload 7,600 lbf
    polytropic_exponent: 1.3        # between isothermal 1.0 and adiabatic 1.4; common in oleo models
    hydraulic_area: '20 in^2'       # A_h: single-chamber strut, oil displaced by the piston
    orifice_area: '0.14 in^2'       # A_n: damping 31,100 lbf at 1 m/s (0.98 of the static oleo load)
    rebound_orifice_area: '0.085 in^2'  # 0.61 of A_n: rebound damping 2.7x compression (estimate)
    discharge_coefficient: 0.9      # sharp-edged orifice with a short bore, estimate
    oil_density: '850 kg/m^3'       # MIL-PRF-5606 hydraulic oil
  main-left-1:
    x: '-74.5 ft'                   # forward tandem strut; tandem spacing 5.5 ft (66 in) leaves
                                    # 11 in between 55-in tires
    y: '12.5 ft'                    # track 25 ft, struts in fuselage-side pods (fuselage ~20 ft wide)
    unsprung_weight: '1900 lbf'     # estimate: 2 tires 20.00-20 ~280 lb, 2 wheels ~150 lb, 2 brakes
                                    # ~280 lb, axle + piston + torque links ~500 lb
    stroke: '20 in'                 # DESIGN range 18-24 in
    piston_area: '35 in^2'          # A_a: 6.68-in piston; 59,370 lbf oleo load at 1,700 psi
    air_volume_extended: '830 in^3' # V0: static stroke 15.6 in (0.78 of stroke) with p0 below;
                                    # 130 in^3 left at full stroke (4,700 psi)
    air_pressure_extended: '410 psi'  # p0, gauge: static/extended absolute pressure 4.0;
                                      # top-out preload 14,350 lbf
    polytropic_exponent: 1.3        # as the nose strut
    hydraulic_area: '35 in^2'       # A_h: single-chamber strut, oil displaced by the piston
    orifice_area: '0.23 in^2'       # A_n: damping 61,700 lbf at 1 m/s (1.04 of the static oleo load)
    rebound_orifice_area: '0.14 in^2'   # 0.61 of A_n: rebound damping 2.7x compression (estimate)
    discharge_coefficient: 0.9      # as the nose strut
    oil_density: '850 kg/m^3'       # MIL-PRF-5606 hydraulic oil
  main-left-2:                      # middle tandem strut; values and sources as main-left-1
    x: '-80 ft'
    y: '12.5 ft'
    unsprung_weight: '1900 lbf'
    stroke: '20 in'
    piston_area: '35 in^2'
    air_volume_extended: '830 in^3'
    air_pressure_extended: '410 psi'
    polytropic_exponent: 1.3
    hydraulic_area: '35 in^2'
    orifice_area: '0.23 in^2'
    rebound_orifice_area: '0.14 in^2'
    discharge_coefficient: 0.9
    oil_density: '850 kg/m^3'
  main-left-3:                      # aft tandem strut; values and sources as main-left-1
    x: '-85.5 ft'
    y: '12.5 ft'
    unsprung_weight: '1900 lbf'
    stroke: '20 in'
    piston_area: '35 in^2'
    air_volume_extended: '830 in^3'
    air_pressure_extended: '410 psi'
    polytropic_exponent: 1.3
    hydraulic_area: '35 in^2'
    orifice_area: '0.23 in^2'
    rebound_orifice_area: '0.14 in^2'
    discharge_coefficient: 0.9
    oil_density: '850 kg/m^3'
  main-right-1:                     # mirror image of main-left-1; values and sources as main-left-1
    x: '-74.5 ft'
    y: '-12.5 ft'
    unsprung_weight: '1900 lbf'
    stroke: '20 in'
    piston_area: '35 in^2'
    air_volume_extended: '830 in^3'
    air_pressure_extended: '410 psi'
    polytropic_exponent: 1.3
    hydraulic_area: '35 in^2'
    orifice_area: '0.23 in^2'
    rebound_orifice_area: '0.14 in^2'
    discharge_coefficient: 0.9
    oil_density: '850 kg/m^3'
  main-right-2:                     # mirror image of main-left-2; values and sources as main-left-1
    x: '-80 ft'
    y: '-12.5 ft'
    unsprung_weight: '1900 lbf'
    stroke: '20 in'
    piston_area: '35 in^2'
    air_volume_extended: '830 in^3'
    air_pressure_extended: '410 psi'
    polytropic_exponent: 1.3
    hydraulic_area: '35 in^2'
    orifice_area: '0.23 in^2'
    rebound_orifice_area: '0.14 in^2'
    discharge_coefficient: 0.9
    oil_density: '850 kg/m^3'
  main-right-3:                     # mirror image of main-left-3; values and sources as main-left-1
    x: '-85.5 ft'
    y: '-12.5 ft'
    unsprung_weight: '1900 lbf'
    stroke: '20 in'
    piston_area: '35 in^2'
    air_volume_extended: '830 in^3'
    air_pressure_extended: '410 psi'
    polytropic_exponent: 1.3
    hydraulic_area: '35 in^2'
    orifice_area: '0.23 in^2'
    rebound_orifice_area: '0.14 in^2'
    discharge_coefficient: 0.9
    oil_density: '850 kg/m^3'

# 2 wheels per strut, side by side; a wheel's lateral position is strut y + y_offset.
# Dual spacing: nose 22 in (1.4 x the 15.5-in section width), main 28 in (1.4 x 20 in); estimate.
wheels:
  nose-left:          {strut: nose, y_offset: '11 in', tire: tires/nose-40x15.5-16.yaml}
  nose-right:         {strut: nose, y_offset: '-11 in', tire: tires/nose-40x15.5-16.yaml}
  main-left-1-outer:  {strut: main-left-1, y_offset: '14 in', tire: tires/c130-20.00-20.yaml}
  main-left-1-inner:  {strut: main-left-1, y_offset: '-14 in', tire: tires/c130-20.00-20.yaml}
  main-left-2-outer:  {strut: main-left-2, y_offset: '14 in', tire: tires/c130-20.00-20.yaml}
  main-left-2-inner:  {strut: main-left-2, y_offset: '-14 in', tire: tires/c130-20.00-20.yaml}
  main-left-3-outer:  {strut: main-left-3, y_offset: '14 in', tire: tires/c130-20.00-20.yaml}
  main-left-3-inner:  {strut: main-left-3, y_offset: '-14 in', tire: tires/c130-20.00-20.yaml}
  main-right-1-outer: {strut: main-right-1, y_offset: '-14 in', tire: tires/c130-20.00-20.yaml}
  main-right-1-inner: {strut: main-right-1, y_offset: '14 in', tire: tires/c130-20.00-20.yaml}
  main-right-2-outer: {strut: main-right-2, y_offset: '-14 in', tire: tires/c130-20.00-20.yaml}
  main-right-2-inner: {strut: main-right-2, y_offset: '14 in', tire: tires/c130-20.00-20.yaml}
  main-right-3-outer: {strut: main-right-3, y_offset: '-14 in', tire: tires/c130-20.00-20.yaml}
  main-right-3-inner: {strut: main-right-3, y_offset: '14 in', tire: tires/c130-20.00-20.yaml}

# Elastic modes: free-free modes of the lumped-mass beam models in
# docs/derivations/transport-400k.py (mass breakdown as transport weight statements: wing
# structure 40,000 lb, fuel 100,000 lb, 4 engines 9,000 lb each at 35 % and 62 % semi-span,
# fuselage 50,000 lb, systems ~66,000 lb, payload 80,000 lb, empennage 10,000 lb; fuselage
# beam with the wing as a rigid mass; semi-span wing beam, EI ~ chord^3, on the fuselage as a
# heaving (symmetric) or rolling (antisymmetric) rigid body).  EI levels set for 2.0 Hz wing
# and 3.5 Hz fuselage first bending; the antisymmetric wing and second fuselage frequencies
# follow from the same stiffness.  DESIGN suggests wing bending near 2.2 Hz: 2.0 Hz is chosen
# because the same wing then has its antisymmetric mode at 3.77 Hz (with 2.2 Hz it would be
# 4.15 Hz, outside the 1.5-4 Hz band).  Damping 2 % (DESIGN).
# Shapes: vertical displacement per unit modal coordinate at each strut attachment and
# station, normalised so the largest |station value| is 1 (wing modes: the tips; fuselage
# modes: pilot and tail).  Generalized mass = phi^T M phi with that normalisation (wing
# modes 3.4 % and 2.3 % of the aircraft mass - small because the tip moves most; fuselage
# modes 12.8 % and 21.7 %).  fuselage-bending-2 (9.4 Hz) is a second mode, above DESIGN's
# 1.5-4 Hz band for the first modes.
modes:
  wing-bending-1-sym:               # both wings up, fuselage (and all gear) down 0.099
    frequency: '2.0 Hz'
    damping_ratio: 0.02
    generalized_mass: '6100 kg'
    shape:
      struts: {nose: -0.099, main-left-1: -0.099, main-left-2: -0.099, main-left-3: -0.099,
               main-right-1: -0.099, main-right-2: -0.099, main-right-3: -0.099}
      stations: {pilot: -0.099, cg: -0.099, tail: -0.099, wingtip-left: 1.0, wingtip-right: 1.0}
  fuselage-bending-1:               # nose and tail up, centre down; nodes 51 ft and 105 ft aft
    frequency: '3.5 Hz'
    damping_ratio: 0.02
    generalized_mass: '23300 kg'
    shape:
      struts: {nose: 0.919, main-left-1: -0.247, main-left-2: -0.248, main-left-3: -0.227,
               main-right-1: -0.247, main-right-2: -0.248, main-right-3: -0.227}
      stations: {pilot: 1.0, cg: -0.247, tail: 0.871, wingtip-left: -0.369, wingtip-right: -0.369}
  wing-bending-1-anti:              # left wing up, right down; fuselage rolls the other way
    frequency: '3.77 Hz'
    damping_ratio: 0.02
    generalized_mass: '4090 kg'
    shape:
      struts: {nose: 0.0, main-left-1: -0.125, main-left-2: -0.125, main-left-3: -0.125,
               main-right-1: 0.125, main-right-2: 0.125, main-right-3: 0.125}
      stations: {pilot: -0.017, cg: 0.0, tail: 0.0, wingtip-left: 1.0, wingtip-right: -1.0}
  fuselage-bending-2:               # nodes 28, 73 and 128 ft aft; tail against the nose
    frequency: '9.42 Hz'
    damping_ratio: 0.02
    generalized_mass: '39300 kg'
    shape:
      struts: {nose: 0.789, main-left-1: 0.075, main-left-2: 0.281, main-left-3: 0.457,
               main-right-1: 0.075, main-right-2: 0.281, main-right-3: 0.457}
      stations: {pilot: 0.957, cg: 0.075, tail: -1.0, wingtip-left: 0.964, wingtip-right: 0.964}
