# The scene decides the stages (architecture.md 3). SCENE_WALL is case.yaml's
# scene.wall (rigid or a wall model) and SCENE_FIBRES whether that model needs
# fibres (tunica-config reads it from material/wall_models.hpp and writes both
# to runs/.../scene.mk). Centerlines serve the fibres: only a fibred wall
# needs them, and its fibres (fibers.h5: t-junction's fibres-only comparison too).
# A wall scene ends with the FSI solve when case.yaml has the sections fluid
# and time (SCENE_SOLVE, from the scene file included later: hence `=`);
# without them it stops at its mesh (and fibres).
# scene.prestress: true adds the prestress initializer (Algorithm 3) before
# the FSI solve, which then starts from sigma0 (SCENE_PRESTRESS).
FSI_SOLVE           = $(if $(filter true,$(SCENE_SOLVE)),$(if $(filter true,$(SCENE_PRESTRESS)),prestress-scene) solve-scene)
FIBRE_STAGES        = $(if $(filter true,$(SCENE_FIBRES)),centerlines-scene fibers-scene)
STAGES_rigid       := lumen mesh-scene solve-scene
STAGES_wall         = lumen wall mesh-scene $(FIBRE_STAGES) $(FSI_SOLVE)
SCENE_STAGES        = $(if $(filter rigid,$(SCENE_WALL)),$(STAGES_rigid),$(STAGES_wall))
