# The scene decides the stages (architecture.md 3), from the stages that
# exist so far. Centerlines serve the fibres: only a GOH (fibre) wall needs them,
# and its fibres (fibers.h5: t-junction's fibres-only comparison too). SCENE_WALL comes from case.yaml's scene.wall (runs/.../scene.mk).
# A wall scene ends with the FSI solve when case.yaml has the sections fluid
# and time (SCENE_SOLVE, from the scene file included later: hence `=`);
# without them it stops at its mesh (and fibres).
# scene.prestress: true adds the prestress initializer (Algorithm 3) before
# the FSI solve, which then starts from sigma0 (SCENE_PRESTRESS).
FSI_SOLVE           = $(if $(filter true,$(SCENE_SOLVE)),$(if $(filter true,$(SCENE_PRESTRESS)),prestress-scene) solve-scene)
STAGES_rigid       := lumen mesh-scene solve-scene
STAGES_neo-hookean  = lumen wall mesh-scene $(FSI_SOLVE)
STAGES_goh          = lumen wall mesh-scene centerlines-scene fibers-scene $(FSI_SOLVE)
