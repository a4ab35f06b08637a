# Written by tunica-case --kind t-junction (docs/idealized-cases.md)
name: t-junction
description: main tube with a perpendicular side branch
scene:
  wall: goh
geometry:
  generator: t-junction
  parameters:
    main_radius: 0.3 cm
    main_length: 4 cm
    side_radius: 0.2 cm
    side_length: 2 cm
    side_position: 2 cm
    contour_points: 64
    contour_spacing: 1
    path_spacing: 0.1
  branches: [main, side]
lumen: {}
wall:
  delta: 0.1
# A short FSI run (the CI's, issue 10): case 3's GOH wall of the paper's
# Sec. 3.2 on the fibres of the junction, the inflow ramped by a cosine to
# 1.0 mL/s over 0.1 s, resistance outlets (about 80 mmHg at full flow);
# 5 steps of 1 ms at every level. The wall's density is ours.
material:
  wall: {model: goh, mu: 21.4 kPa, k1: 1018.8 kPa, k2: 20, kappa: 0, theta: 47 deg, bulk_modulus: 207.1 kPa,
         density: 1.2}
  fluid: {density: 1.0, viscosity: 0.04}
fluid:
  inlet: {face: inlet, flow: 1.0 mL/s, ramp: 0.1 s}
  outlets:
    outlet_main: {type: resistance, R: 160000}
    outlet_side: {type: resistance, R: 320000}
boundary_conditions:
  wall_inlet: {type: fixed_axial}
  wall_outlet_main: {type: fixed_axial}
  wall_outlet_side: {type: fixed_axial}
time: {dt: 1e-3 s, steps: 5}
solver: {linear: reused-lu, newton: {rtol: 1e-6}}
