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
lumen: {}
wall:
  delta: 0.4
