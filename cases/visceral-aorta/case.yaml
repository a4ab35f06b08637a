# Written by tunica-case --kind visceral-aorta (docs/idealized-cases.md)
name: visceral-aorta
description: "many-branch abdominal tree at patient scale: 12 branches, radii 0.12-1.4 cm, close renal origins, branches of branches, tight bends (issue 24)"
scene:
  wall: goh
geometry:
  generator: visceral-aorta
  parameters:
    aorta_length: 16 cm
    aorta_inlet_radius: 1.4 cm
    aorta_outlet_radius: 0.9 cm
    iliac_radius: 0.5 cm
    iliac_length: 5 cm
    renal_position: 6.2 cm
    renal_gap: 0.25 cm
    smallest_radius: 0.12 cm
    tight_bend: 2.5
    contour_points: 64
    contour_spacing: 1
    path_spacing: 0.1
  branches: [aorta, celiac, splenic, hepatic, sma, left_renal, right_renal, lumbar, ima, left_iliac, left_internal_iliac, right_internal_iliac]
lumen:
  # Edges per circle by level (curvature sizing; the surface_size follows the
  # local contour radius, docs/case-format.md).
  elements_per_circle: {coarse: 32, medium: 48, fine: 64}
  # Largest edge in local contour radii: coarser at coarse (fewer triangles for
  # the mesher's surface classification), the default 0.15 from medium on.
  surface_size: {coarse: {relative: 0.25}, medium: {relative: 0.15}, fine: {relative: 0.15}}
wall:
  delta: 0.2
mesh:
  # Patient scale on 2 cores (issue 24): sizes from the local radius, 2
  # elements across the wall at every level (columns of 2 layers, a Delaunay
  # fill where the wall is a bridge between two lumens or where the columns
  # fail, as at the lumbar's origin). Coarse:
  # one boundary layer, 0.4 radii (about 0.35 M tetrahedra; 2 layers at 0.35
  # radii gave 0.49 M, docs/mesh.md "Patient scale").
  size: {coarse: {relative: 0.4}, medium: {relative: 0.25}, fine: {relative: 0.18}}
  layers: {coarse: 1, medium: 3, fine: 3}
  wall_elements: 2
