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
