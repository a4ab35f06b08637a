# The FSI speed benchmark (issue 10; bench/fsi-speed.sh): the pressure-wave
# tube of the FSI acceptance test (tests/scene/wave_case.hpp) meshed at
# element size 0.1 cm (level medium), 0.25 cm (coarse, the test's mesh) or
# 0.047 cm (fine: bench/peers/svmultiphysics.sh).
name: fsi-wave
scene:
  wall: neo-hookean
geometry:
  generator: straight-tube
  parameters:
    radius: 0.5 cm
    length: 5 cm
    contour_points: 64
    contour_spacing: 1
    path_spacing: 0.1
  branches: [tube]
lumen: {}
wall:
  delta: 0.2
mesh:
  size: {coarse: 0.25 cm, medium: 0.1 cm, fine: 0.047 cm}
  wall_elements: 2
  layers: 1
material:
  # E = 3e6 dyn/cm^2, nu = 0.3: mu = E/(2(1+nu)), K = E/(3(1-2nu))
  wall: {model: neo-hookean, mu: 1153846.15, bulk_modulus: 2.5e6, density: 1.2}
  fluid: {density: 1.0, viscosity: 0.03}
fluid:
  inlet: {face: inlet, pressure: {type: table, file: pulse.csv, period: 1 s}}
  outlets:
    outlet_tube: {type: resistance, R: 731}
boundary_conditions:
  wall_inlet: {type: fixed_axial}
  wall_outlet_tube: {type: fixed_axial}
time: {dt: 1e-4, steps: 10}
solver: {linear: reused-lu, newton: {rtol: 1e-6}}
