# The steady Poiseuille case of bench/poiseuille-levels.sh and the study
# harness (bench/study.py, study poiseuille) on straight-tube's lumen.
material:
  fluid: {density: 1.06, viscosity: 0.04}
fluid:
  inlet: {face: inlet, flow: 0.3}
  walls: [interface]
  outlets:
    outlet_tube: {type: pressure, value: 0}
time: {dt: 1, steps: 1, quasi_static: true}
solver:
  newton: {rtol: 1e-10, atol: 1e-12}
