# Written by tunica-case --kind parallel-branches (docs/idealized-cases.md)
name: parallel-branches
description: parent splitting into a large and a small branch that run side by side (centerline misidentification test)
scene:
  wall: goh
geometry:
  generator: parallel-branches
  parameters:
    parent_radius: 0.4 cm
    parent_length: 3 cm
    large_radius: 0.3 cm
    taper_length: 1 cm
    small_radius: 0.15 cm
    branch_angle: 30 deg
    bend_radius: 1 cm
    parallel_length: 4 cm
    delta: 0.2
    gap: 0.5
    contour_points: 64
    contour_spacing: 1
    path_spacing: 0.1
  branches: [large, small]
lumen: {}
wall:
  delta: 0.2
mesh:
  # Elements across the wall: columns of 2 layers, a Delaunay fill where the
  # wall is a bridge between two lumens (the daughters' divider), edges
  # bisected where a ray along the lumen normal still crosses fewer
  # (docs/mesh.md steps 5 and 8).
  wall_elements: 2
