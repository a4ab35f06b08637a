# Written by tunica-case --kind abdominal-aorta (docs/idealized-cases.md)
name: abdominal-aorta
description: abdominal aorta with celiac, SMA and renal arteries
scene:
  wall: goh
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
  # Elements across the wall: columns of 2 layers, a Delaunay fill where the
  # wall is a bridge between two lumens (the daughters' divider), edges
  # bisected where a ray along the lumen normal still crosses fewer
  # (docs/mesh.md steps 5 and 8).
  wall_elements: 2
