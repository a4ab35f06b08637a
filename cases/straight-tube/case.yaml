# Written by tunica-case --kind straight-tube (docs/idealized-cases.md)
name: straight-tube
description: straight tube along +z
scene:
  wall: neo-hookean
geometry:
  generator: straight-tube
  parameters:
    radius: 0.3 cm
    length: 3 cm
    contour_points: 64
    contour_spacing: 1
    path_spacing: 0.1
  branches: [tube]
lumen: {}
wall:
  delta: 0.1
mesh:
  # Element size in local radii (the wall is thin, delta 0.1: its elements
  # across follow from the size).
  size: {coarse: {relative: 0.25}, medium: {relative: 0.18}, fine: {relative: 0.12}}
