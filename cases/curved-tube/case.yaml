# Written by tunica-case --kind curved-tube (docs/idealized-cases.md)
name: curved-tube
description: idealized coronary artery (curved tube benchmark, Balzani et al. 2016)
scene:
  wall: goh
geometry:
  generator: curved-tube
  parameters:
    radius: 0.15 cm
    inlet_length: 1 cm
    bend_radius: 1.5 cm
    bend_angle: 90 deg
    outlet_length: 1 cm
    contour_points: 64
    contour_spacing: 1
    path_spacing: 0.1
  branches: [vessel]
lumen:
  # Edges per 2*pi*radius by level (curvature-based sizing, docs/case-format.md).
  elements_per_circle: {coarse: 48, medium: 64, fine: 96}
wall:
  delta: 0.4
mesh:
  # Element size in local radii; elements across the wall thickness: the wall
  # is extruded in that many layers. The paper's finest mesh of this case has
  # 5.18e5 tetrahedra, 3.36e5 of them in the wall (at least 6 across): fine
  # gives 5.0e5, 3.15e5 in the wall (docs/mesh.md).
  size: {coarse: {relative: 0.25}, medium: {relative: 0.2}, fine: {relative: 0.18}}
  wall_elements: {coarse: 2, medium: 3, fine: 7}
# The FSI benchmark of paper Sec. 3.2 (docs/fsi.md "Curved tube"): case 3's
# GOH wall (the scene's), the prestretch (a cosine ramp to 3.0 mL/s in 0.1 s,
# held 0.1 s, against R = 35553.33 with zero distal pressure), then the
# pulsatile inflow of pulse-flow.csv (ours: the paper gives it as a figure)
# against R = 7720.86, P_d = 83472.39. Coarse runs the first 5 ms only (the
# CI's short FSI run: 25.6k nodes, 139k tetrahedra, ~3 s per step here);
# medium and fine the whole benchmark (1.2 s). The wall's density is ours.
material:
  wall: {model: goh, mu: 21.4 kPa, k1: 1018.8 kPa, k2: 20, kappa: 0, theta: 47 deg, bulk_modulus: 207.1 kPa,
         density: 1.2}
  fluid: {density: 1.0, viscosity: 0.04}
fluid:
  inlet:
    face: inlet
    flow: {type: table, file: pulse-flow.csv, interpolation: spline, unit: mL/s}
    ramp: {duration: 0.1 s, hold: 0.1 s, shape: cosine, to: 3.0 mL/s}
  outlets:
    outlet_vessel: {type: resistance, R: 7720.86, P_d: 83472.39, before: {time: 0.2 s, R: 35553.33, P_d: 0}}
# The wall's annuli slide in their planes; the inlet annulus's nodes on the
# ray toward +y (the bend's side) move radially only: no rigid motion normal
# to the bend plane (paper Sec. 3.2's marked line).
boundary_conditions:
  wall_inlet: {type: fixed_axial, radial_line: [0, 1, 0]}
  wall_outlet_vessel: {type: fixed_axial}
time: {dt: 1e-3 s, end_time: {coarse: 0.005 s, medium: 1.2 s, fine: 1.2 s}, output_every: {coarse: 1, medium: 10, fine: 10}}
solver: {linear: reused-lu, newton: {rtol: 1e-6}}
# The paper's benchmark inflates the tube by the prestretch (above), not by a
# prestress; this section serves `make ... prestress` and bench/prestress.sh:
# the sigma0 (Algorithm 3) that would hold the tube where it is at 80 mmHg.
# relaxation 0.4: with the paper's 1 the GOH wall (a matrix of 21.4 kPa
# under 10.7 kPa) oscillates and its sixth solve fails; the neo-Hookean
# variants keep 1, where 0.4 is twice as slow (docs/prestress.md).
prestress: {pressure: 80 mmHg, tolerance: 1e-6 cm, max_iterations: 60, relaxation: 0.4}
# The paper's material cases (Sec. 3.2.1) and its GOH sweep (Sec. 3.2.2) as
# named variants: one mesh, one solve each (docs/case-format.md "Variants";
# make -f Makefile.cases VARIANT=nh-case1 all). goh-case3 is the case itself;
# goh-t<theta>-k<kappa> sets the fibre angle and dispersion of case 3's wall;
# the paper's kappa = 0.111, 0.222, 0.333 are the thirds of its range [0, 1/3],
# given exactly: at kappa = 1/3 the fibres are isotropic (1 - 3 kappa = 0) and
# theta has no effect.
variants:
  nh-case1: {scene.wall: neo-hookean, prestress.relaxation: 1,
             material.wall: {model: neo-hookean, mu: 127.52 kPa, bulk_modulus: 6333.3 kPa, density: 1.2}}
  nh-case2: {scene.wall: neo-hookean, prestress.relaxation: 1,
             material.wall: {model: neo-hookean, mu: 147.65 kPa, bulk_modulus: 7333.3 kPa, density: 1.2}}
  goh-case3: {}
  goh-t40-k0: {material.wall.theta: 40 deg, material.wall.kappa: 0}
  goh-t42-k0: {material.wall.theta: 42 deg, material.wall.kappa: 0}
  goh-t44-k0: {material.wall.theta: 44 deg, material.wall.kappa: 0}
  goh-t46-k0: {material.wall.theta: 46 deg, material.wall.kappa: 0}
  goh-t48-k0: {material.wall.theta: 48 deg, material.wall.kappa: 0}
  goh-t50-k0: {material.wall.theta: 50 deg, material.wall.kappa: 0}
  goh-t40-k0.111: {material.wall.theta: 40 deg, material.wall.kappa: 1/9}
  goh-t42-k0.111: {material.wall.theta: 42 deg, material.wall.kappa: 1/9}
  goh-t44-k0.111: {material.wall.theta: 44 deg, material.wall.kappa: 1/9}
  goh-t46-k0.111: {material.wall.theta: 46 deg, material.wall.kappa: 1/9}
  goh-t48-k0.111: {material.wall.theta: 48 deg, material.wall.kappa: 1/9}
  goh-t50-k0.111: {material.wall.theta: 50 deg, material.wall.kappa: 1/9}
  goh-t40-k0.222: {material.wall.theta: 40 deg, material.wall.kappa: 2/9}
  goh-t42-k0.222: {material.wall.theta: 42 deg, material.wall.kappa: 2/9}
  goh-t44-k0.222: {material.wall.theta: 44 deg, material.wall.kappa: 2/9}
  goh-t46-k0.222: {material.wall.theta: 46 deg, material.wall.kappa: 2/9}
  goh-t48-k0.222: {material.wall.theta: 48 deg, material.wall.kappa: 2/9}
  goh-t50-k0.222: {material.wall.theta: 50 deg, material.wall.kappa: 2/9}
  goh-t40-k0.333: {material.wall.theta: 40 deg, material.wall.kappa: 1/3}
  goh-t42-k0.333: {material.wall.theta: 42 deg, material.wall.kappa: 1/3}
  goh-t44-k0.333: {material.wall.theta: 44 deg, material.wall.kappa: 1/3}
  goh-t46-k0.333: {material.wall.theta: 46 deg, material.wall.kappa: 1/3}
  goh-t48-k0.333: {material.wall.theta: 48 deg, material.wall.kappa: 1/3}
  goh-t50-k0.333: {material.wall.theta: 50 deg, material.wall.kappa: 1/3}
  # Fibres that bear no compression (the paper's Sec. 4; docs/material.md
  # "Tension-only fibres"; bench/tension-switch.sh measures their Newton
  # iterations): case 3 (kappa 0, where the I4 and E criteria coincide) and
  # kappa 2/9, each criterion sharp and smooth.
  goh-tension-sharp: {material.wall.tension_only: {criterion: I4}}
  goh-tension-smooth: {material.wall.tension_only: {criterion: I4, form: smooth}}
  goh-k0.222: {material.wall.kappa: 2/9}
  goh-k0.222-tension-I4-sharp: {material.wall.kappa: 2/9, material.wall.tension_only: {criterion: I4}}
  goh-k0.222-tension-I4-smooth: {material.wall.kappa: 2/9, material.wall.tension_only: {criterion: I4, form: smooth}}
  goh-k0.222-tension-E-sharp: {material.wall.kappa: 2/9, material.wall.tension_only: {criterion: E}}
  goh-k0.222-tension-E-smooth: {material.wall.kappa: 2/9, material.wall.tension_only: {criterion: E, form: smooth}}
  # The wall alone (the solid scene), inflated by the lumen's pressure.
  inflation: {boundary_conditions.interface: {type: pressure, value: 80 mmHg, ramp: 5 ms}}
