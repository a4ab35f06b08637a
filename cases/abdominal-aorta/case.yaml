# Written by tunica-case --kind abdominal-aorta (docs/idealized-cases.md)
name: abdominal-aorta
description: abdominal aorta with celiac, SMA and renal arteries
scene:
  wall: goh
  prestress: true
geometry:
  generator: abdominal-aorta
  parameters:
    aorta_length: 15 cm
    aorta_inlet_radius: 1 cm
    aorta_outlet_radius: 0.8 cm
    celiac_position: 3 cm
    celiac_radius: 0.35 cm
    celiac_length: 3 cm
    celiac_stem: 1.5 cm
    celiac_bend_radius: 2 cm
    celiac_angle: 30 deg
    sma_position: 4.5 cm
    sma_radius: 0.35 cm
    sma_length: 6 cm
    sma_stem: 1.4 cm
    sma_bend_radius: 1 cm
    sma_angle: 90 deg
    left_renal_position: 6.2 cm
    right_renal_position: 6 cm
    renal_radius: 0.28 cm
    renal_length: 4 cm
    renal_stem: 1.5 cm
    renal_bend_radius: 3 cm
    renal_angle: 20 deg
    contour_points: 64
    contour_spacing: 1
    path_spacing: 0.1
  branches: [aorta, celiac, sma, left_renal, right_renal]
lumen: {}
wall:
  delta: 0.15
mesh:
  # Elements across the wall: columns of that many layers, a Delaunay fill
  # where the wall is a bridge between two lumens (the daughters' divider),
  # edges bisected where a ray along the lumen normal still crosses fewer
  # (docs/mesh.md steps 5 and 8). Coarse (issue 26 Deliver 7): the paper's 3
  # boundary layers (ratio 0.75, the defaults) and 3 across the wall in about
  # 0.34 M tetrahedra: edges of 0.35 local radii, wall layers down to 0.2 of
  # the interface size (the default 0.3 gives 0.68 M). Medium: the paper's 6
  # across (bench/).
  size: {coarse: {relative: 0.35}, medium: {relative: 0.25}, fine: {relative: 0.2}}
  wall_elements: {coarse: 3, medium: 6, fine: 6}
  wall_layer_aspect: {coarse: 0.2, medium: 0.3, fine: 0.3}
# The paper's second example (Sec. 3.3; docs/abdominal-aorta.md): prescribed
# outflows at the visceral outlets, an RCR at the infrarenal aorta with the
# paper's values (tuned to its subject's 103/72 mmHg), the inlet the sum of
# the outlets' flows, blood 1.06 g/cm^3 and 0.04 P, the wall's rings fixed,
# the exterior traction-free. The waveforms are ours (flows/README.md: mean
# flows from published PC-MRI, the infrarenal one solved for 72-103 mmHg
# through this RCR); the RCR's capacitor starts on its periodic state.
# The wall: the paper's GOH with kappa 0.226 (its Table of the AA model);
# its other three models are the variants below.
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
        - {type: table, file: flows/infrarenal.csv, interpolation: spline, unit: mL/s}
        - {type: table, file: flows/celiac.csv, interpolation: spline, unit: mL/s}
        - {type: table, file: flows/sma.csv, interpolation: spline, unit: mL/s}
        - {type: table, file: flows/renal.csv, interpolation: spline, unit: mL/s}
        - {type: table, file: flows/renal.csv, interpolation: spline, unit: mL/s}
  flows:
    outlet_celiac: {outflow: {type: table, file: flows/celiac.csv, interpolation: spline, unit: mL/s}}
    outlet_sma: {outflow: {type: table, file: flows/sma.csv, interpolation: spline, unit: mL/s}}
    outlet_left_renal: {outflow: {type: table, file: flows/renal.csv, interpolation: spline, unit: mL/s}}
    outlet_right_renal: {outflow: {type: table, file: flows/renal.csv, interpolation: spline, unit: mL/s}}
  outlets:
    outlet_aorta: {type: rcr, R_p: 330.69, C: 0.000452, R_d: 7708.28, P_d: 0, initial_pressure: 96247.2}
boundary_conditions:
  wall_inlet: {type: fixed}
  wall_outlet_aorta: {type: fixed}
  wall_outlet_celiac: {type: fixed}
  wall_outlet_sma: {type: fixed}
  wall_outlet_left_renal: {type: fixed}
  wall_outlet_right_renal: {type: fixed}
# Two cardiac cycles; the results are the last one's.
time: {dt: 1e-3 s, end_time: 2 s, output_every: 10, period: 1 s}
solver: {linear: reused-lu, newton: {rtol: 1e-6}}
# The lumen's area at a slice of the infrarenal aorta (fsi.csv, slices.json:
# its range and relative change over the last cycle, the paper's table).
outputs:
  slices:
    infrarenal: {point: [0, 0, -10], normal: [0, 0, 1]}
# The paper's initialization (Sec. 2.4; docs/prestress.md): the steady
# rigid-wall flow at the waveforms' values at t = 0 (four load steps of a
# steady Navier-Stokes solve, every flow ramped together, so they balance at
# each) against R_p and the capacitor's pressure at t = 0, the prestress
# under its traction, then the FSI run from that flow. Steady, not a time
# run: the aorta's slowest viscous mode decays in R^2/(nu j0^2) = 4.6 s, so
# 0.1 s of flow at dt 1 ms was still developing (3 Newton iterations a step
# at its end). Tolerance 5e-5 cm: 5e-4 of the mean wall thickness (0.094 cm
# at coarse); the GOH wall needs relaxation 0.4 and about 65 iterations.
prestress:
  tolerance: 5e-5 cm
  max_iterations: 100
  relaxation: 0.4
  flow:
    fluid.inlet: {face: inlet, flow: 27.971304 mL/s, ramp: {duration: 4 s, shape: linear}}
    fluid.flows:
      outlet_celiac: {outflow: 8.875649 mL/s, ramp: {duration: 4 s, shape: linear}}
      outlet_sma: {outflow: 5.379181 mL/s, ramp: {duration: 4 s, shape: linear}}
      outlet_left_renal: {outflow: 5.821043 mL/s, ramp: {duration: 4 s, shape: linear}}
      outlet_right_renal: {outflow: 5.821043 mL/s, ramp: {duration: 4 s, shape: linear}}
    fluid.outlets: {outlet_aorta: {type: resistance, R: 330.69, P_d: 96247.2}}
    time: {dt: 1 s, steps: 4, quasi_static: true}
# The paper's four wall models (its AA table): one mesh, one solve each
# (make -f Makefile.cases CASE=abdominal-aorta VARIANT=nh-1 all).
variants:
  goh-k0: {material.wall.kappa: 0}
  goh-k0.226: {}
  nh-1: {scene.wall: neo-hookean, material.wall: {model: neo-hookean, mu: 255.04 kPa, bulk_modulus: 4165.65 kPa, density: 1.0}}
  nh-2: {scene.wall: neo-hookean, material.wall: {model: neo-hookean, mu: 295.30 kPa, bulk_modulus: 4823.23 kPa, density: 1.0}}
