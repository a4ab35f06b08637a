# SimVascular's demo project (aorta and right iliac), real segmentations:
# the shared data folder, see ../../../shared/data/simvascular-demo/README.md.
name: simvascular-demo
description: SimVascular demo project, aorta with the right iliac artery
scene:
  wall: goh
geometry:
  project: ../../../shared/data/simvascular-demo
  branches: [aorta, right_iliac]
lumen: {}
wall:
  delta: 0.1
