# The paper's C-130 20.00-20 main tire ("Model Verification").
name: C-130 20.00-20 (test copy)
outside_radius: 27.5 in
inflation_pressure: 95 psi
carcass_pressure_shift: 21 psi
bottoming_deflection: 13.4 in
bottoming_load: 110000 lbf
bottomed_deflection: 14.0 in
bottomed_load: 130000 lbf
