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
