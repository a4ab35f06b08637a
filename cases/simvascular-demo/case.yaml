# SimVascular's demo project (aorta and right iliac), real segmentations:
# Paths/ and Segmentations/ beside this file (their source: README.md).
name: simvascular-demo
description: SimVascular demo project, aorta with the right iliac artery
scene:
  wall: goh
  prestress: true
geometry:
  branches: [aorta, right_iliac]
lumen:
  # SimVascular's default loft method, as this project's lofting_parameters;
  # `spline` is the method that made Segmentations/lofted-aorta.vtp
  # (docs/verification.md).
  loft: nurbs
  # Edges per 2*pi*radius by level (curvature-based sizing, docs/case-format.md).
  elements_per_circle: {coarse: 32, medium: 64, fine: 96}
  # Largest edge in local contour radii: coarser at coarse (fewer triangles for
  # the mesher's surface classification), the default 0.15 from medium on.
  surface_size: {coarse: {relative: 0.25}, medium: {relative: 0.15}, fine: {relative: 0.15}}
wall:
  delta: 0.1
mesh:
  # Sizes from the local radius (issue 24; docs/mesh.md "Patient scale"):
  # at coarse, edges of 0.35 radii, 2 boundary layers and one element across
  # the wall (about 0.2 M tetrahedra); from medium on, 2 across: columns of 2
  # layers, a Delaunay fill at the bridge between the aorta and the iliac,
  # edges bisected where a ray along the lumen normal still crosses fewer
  # (docs/mesh.md steps 5 and 8).
  size: {coarse: {relative: 0.35}, medium: {relative: 0.2}, fine: {relative: 0.15}}
  layers: {coarse: 2, medium: 3, fine: 3}
  wall_elements: {coarse: 1, medium: 2, fine: 2}
# The paper's Sec. 3.3 set-up on this real model (docs/abdominal-aorta.md).
# It runs from the abdominal aorta to the iliacs with no visceral branches,
# so its outlets carry the infrarenal flow: each an RCR with the paper's
# parameters split by outlet area (R_p and R_d divided by the area share,
# C multiplied by it: the pressure of each is then the paper's 72-103 mmHg
# under the infrarenal waveform's share), the inlet the sum of the shares
# (flows/, written by cases/abdominal-aorta/flows/make_flows.py). Blood,
# wall models, rings and initialization as abdominal-aorta's.
material:
  wall: {model: goh, mu: 41.4 kPa, bulk_modulus: 676.20 kPa, k1: 2018.80 kPa, k2: 20, kappa: 0.226,
         theta: 47 deg, gamma: 0 deg, density: 1.0}
  fluid: {density: 1.06, viscosity: 0.04}
fluid:
  inlet:
    face: inlet
    flow:
      type: sum
      of:
        - {type: table, file: flows/outlet_aorta.csv, interpolation: spline, unit: mL/s}
        - {type: table, file: flows/outlet_right_iliac.csv, interpolation: spline, unit: mL/s}
  outlets:
    # area shares 0.446649 and 0.553351 (outlet radii 0.5024 and 0.5592 cm)
    outlet_aorta: {type: rcr, R_p: 740.38, C: 0.000201885, R_d: 17258.04, P_d: 0, initial_pressure: 96247.2}
    outlet_right_iliac: {type: rcr, R_p: 597.61, C: 0.000250115, R_d: 13930.17, P_d: 0, initial_pressure: 96247.2}
boundary_conditions:
  wall_inlet: {type: fixed}
  wall_outlet_aorta: {type: fixed}
  wall_outlet_right_iliac: {type: fixed}
time: {dt: 1e-3 s, end_time: 2 s, output_every: 10, period: 1 s}
solver: {linear: reused-lu, newton: {rtol: 1e-6}}
prestress:
  tolerance: 5e-5 cm
  max_iterations: 100
  relaxation: 0.4
  flow:
    fluid.inlet: {face: inlet, flow: 2.074388 mL/s, ramp: {duration: 4 s, shape: linear}}
    fluid.outlets:
      outlet_aorta: {type: resistance, R: 740.38, P_d: 96247.2}
      outlet_right_iliac: {type: resistance, R: 597.61, P_d: 96247.2}
    time: {dt: 1 s, steps: 4, quasi_static: true}
variants:
  goh-k0: {material.wall.kappa: 0}
  goh-k0.226: {}
  nh-1: {scene.wall: neo-hookean, material.wall: {model: neo-hookean, mu: 255.04 kPa, bulk_modulus: 4165.65 kPa, density: 1.0}}
  nh-2: {scene.wall: neo-hookean, material.wall: {model: neo-hookean, mu: 295.30 kPa, bulk_modulus: 4823.23 kPa, density: 1.0}}
