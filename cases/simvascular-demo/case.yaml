# SimVascular's demo project (aorta and right iliac), real segmentations:
# Paths/ and Segmentations/ beside this file (their source: README.md).
name: simvascular-demo
description: SimVascular demo project, aorta with the right iliac artery
scene:
  wall: goh
geometry:
  branches: [aorta, right_iliac]
lumen:
  # SimVascular's default loft method, as this project's lofting_parameters;
  # `spline` is the method that made Segmentations/lofted-aorta.vtp
  # (docs/verification.md).
  loft: nurbs
  # Edges per 2*pi*radius by level (curvature-based sizing, docs/case-format.md).
  elements_per_circle: {coarse: 32, medium: 64, fine: 96}
  # Largest edge in local contour radii: coarser at coarse (fewer triangles for
  # the mesher's surface classification), the default 0.15 from medium on.
  surface_size: {coarse: {relative: 0.25}, medium: {relative: 0.15}, fine: {relative: 0.15}}
wall:
  delta: 0.1
mesh:
  # Sizes from the local radius (issue 24; docs/mesh.md "Patient scale"):
  # at coarse, edges of 0.35 radii, 2 boundary layers and one element across
  # the wall (about 0.2 M tetrahedra); from medium on, 2 across: columns of 2
  # layers, a Delaunay fill at the bridge between the aorta and the iliac,
  # edges bisected where a ray along the lumen normal still crosses fewer
  # (docs/mesh.md steps 5 and 8).
  size: {coarse: {relative: 0.35}, medium: {relative: 0.2}, fine: {relative: 0.15}}
  layers: {coarse: 2, medium: 3, fine: 3}
  wall_elements: {coarse: 1, medium: 2, fine: 2}
