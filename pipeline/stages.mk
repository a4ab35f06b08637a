# Stage rules of one case at one level (included by Makefile.cases).
#
# Each stage depends on the files it reads and on stamps of the case.yaml
# sections it reads (runs/<case>/<level>/.sections/<section>.yaml, rewritten
# only when that section changes), so a change to, say, the solver settings
# does not re-run the loft.

CASE_DIR  := $(if $(wildcard cases/$(CASE)/case.yaml),cases/$(CASE),$(patsubst %/,%,$(CASE)))
CASE_YAML := $(CASE_DIR)/case.yaml
# The case files it extends (`extends:`, docs/case-format.md "Extending a
# case"), nearest first, at most 8: their edits re-run what they feed.
CASE_BASES := $(shell pipeline/case-bases.sh '$(CASE_YAML)')
CASE_INPUTS := $(CASE_YAML) $(CASE_BASES)
CASE_NAME := $(notdir $(abspath $(CASE_DIR)))
RUN       := $(RUNS)/$(CASE_NAME)/$(LEVEL)
SECTIONS  := $(RUN)/.sections
# A named variant (VARIANT=<name>: an entry of case.yaml's variants,
# docs/case-format.md "Variants") shares the case's geometry, mesh and
# centerlines; its own stages (fibres, the solve) run from its own sections
# in runs/<case>/<level>/variants/<name>/.
VRUN        := $(if $(VARIANT),$(RUN)/variants/$(VARIANT),$(RUN))
VSECTIONS   := $(VRUN)/.sections
VARIANT_ARG := $(if $(VARIANT),--variant $(VARIANT))
# Real data: the case's own SimVascular files (when present) are inputs too.
CASE_FILES := $(wildcard $(foreach d,$(CASE_DIR) $(dir $(CASE_BASES)),$(d)/Paths/*.pth $(d)/Segmentations/*.ctgr))

include pipeline/scene.mk

.PHONY: check-case input lumen wall mesh mesh-scene centerlines centerlines-scene fibers fibers-scene prestress prestress-scene solve solve-scene run-scene
check-case:
	@test -f "$(CASE_YAML)" || { echo "error: $(CASE): no such case (no case.yaml in '$(CASE_DIR)', nor in cases/$(CASE)/)" >&2; exit 1; }
	@case "$(LEVEL)" in coarse|medium|fine) ;; *) echo "error: LEVEL=$(LEVEL): use coarse, medium or fine" >&2; exit 1;; esac

# ---- section stamps -----------------------------------------------------------
$(SECTIONS)/%.stamp: $(CASE_INPUTS) $(BIN)/tunica-config | check-case
	@$(BIN)/tunica-config --case $(CASE_YAML) --level $(LEVEL) --section $* --out $(SECTIONS)/$*.yaml
	@touch $@
$(SECTIONS)/%.yaml: $(SECTIONS)/%.stamp ;
# Named explicitly, the stamps are not intermediate files (make would delete
# them after each run, and then extract the sections again every time).
SECTION_NAMES := geometry lumen wall mesh centerline fiber material fluid boundary_conditions time solver prestress
$(foreach s,$(SECTION_NAMES),$(SECTIONS)/$(s).stamp $(SECTIONS)/$(s).yaml): | check-case
ifneq ($(VARIANT),)
# The variant's sections (those a variant may set: the stages after the mesh).
VSECTION_NAMES := fiber material fluid boundary_conditions time solver prestress
$(VSECTIONS)/%.stamp: $(CASE_INPUTS) $(BIN)/tunica-config | check-case
	@$(BIN)/tunica-config --case $(CASE_YAML) --level $(LEVEL) $(VARIANT_ARG) --section $* --out $(VSECTIONS)/$*.yaml
	@touch $@
$(VSECTIONS)/%.yaml: $(VSECTIONS)/%.stamp ;
$(foreach s,$(VSECTION_NAMES),$(VSECTIONS)/$(s).stamp $(VSECTIONS)/$(s).yaml): | check-case
$(VRUN)/scene.mk: $(CASE_INPUTS) $(BIN)/tunica-config | check-case
	@mkdir -p $(VRUN)
	@$(BIN)/tunica-config --case $(CASE_YAML) --level $(LEVEL) $(VARIANT_ARG) --scene-make $@.$$$$.new && \
	  { cmp -s $@.$$$$.new $@ && rm -f $@.$$$$.new || mv $@.$$$$.new $@; }
endif

# Rewritten only when it changes (its stages do not re-run for an unchanged
# scene), so after a case.yaml edit every make re-runs this recipe: a temp
# file of its own per shell ($$$$), as variants of one case run side by side.
$(RUN)/scene.mk: $(CASE_INPUTS) $(BIN)/tunica-config | check-case
	@mkdir -p $(RUN)
	@$(BIN)/tunica-config --case $(CASE_YAML) --level $(LEVEL) --scene-make $@.$$$$.new && \
	  { cmp -s $@.$$$$.new $@ && rm -f $@.$$$$.new || mv $@.$$$$.new $@; }

# ---- the scene decides the stages (pipeline/scene.mk) -------------------------
all: check-case $(RUN)/scene.mk $(VRUN)/scene.mk
	@$(MAKE) --no-print-directory -f $(MAKEFILE_CASES) CASE=$(CASE) LEVEL=$(LEVEL) \
	  SCENE_FILE=$(VRUN)/scene.mk run-scene

ifdef SCENE_FILE
include $(SCENE_FILE)
run-scene: $(SCENE_STAGES)
	@echo "[tunica] $(CASE_NAME)/$(LEVEL)$(if $(VARIANT), variant $(VARIANT)): scene wall=$(SCENE_WALL): $(subst -scene,,$(SCENE_STAGES)) up to date in $(VRUN)"
endif
mesh: check-case $(RUN)/scene.mk
	@$(MAKE) --no-print-directory -f $(MAKEFILE_CASES) CASE=$(CASE) LEVEL=$(LEVEL) \
	  SCENE_FILE=$(RUN)/scene.mk mesh-scene
centerlines: check-case $(RUN)/scene.mk
	@$(MAKE) --no-print-directory -f $(MAKEFILE_CASES) CASE=$(CASE) LEVEL=$(LEVEL) \
	  SCENE_FILE=$(RUN)/scene.mk centerlines-scene
fibers: check-case $(RUN)/scene.mk $(VRUN)/scene.mk
	@$(MAKE) --no-print-directory -f $(MAKEFILE_CASES) CASE=$(CASE) LEVEL=$(LEVEL) \
	  SCENE_FILE=$(VRUN)/scene.mk fibers-scene
solve: check-case $(RUN)/scene.mk $(VRUN)/scene.mk
	@$(MAKE) --no-print-directory -f $(MAKEFILE_CASES) CASE=$(CASE) LEVEL=$(LEVEL) \
	  SCENE_FILE=$(VRUN)/scene.mk solve-scene
prestress: check-case $(RUN)/scene.mk $(VRUN)/scene.mk
	@$(MAKE) --no-print-directory -f $(MAKEFILE_CASES) CASE=$(CASE) LEVEL=$(LEVEL) \
	  SCENE_FILE=$(VRUN)/scene.mk prestress-scene

# ---- stage 0: the SimVascular inputs (generated, or checked and copied) -------
$(RUN)/input.stamp: $(SECTIONS)/geometry.yaml $(CASE_FILES) $(BIN)/tunica-case
	$(BIN)/tunica-case --from-case $(CASE_YAML) --out $(RUN)/input
	@touch $@
input: $(RUN)/input.stamp

# ---- stage 1: segment-to-spline -------------------------------------------------
LUMEN := $(RUN)/lumen.vtp $(RUN)/lumen.faces.json $(RUN)/lumen.brep
$(LUMEN) &: $(RUN)/input.stamp $(SECTIONS)/geometry.yaml $(SECTIONS)/lumen.yaml $(BIN)/tunica-spline
	$(BIN)/tunica-spline --case $(CASE_YAML) --level $(LEVEL) --input $(RUN)/input --out $(RUN)
lumen: $(LUMEN)

# ---- stage 2: tissue-wall builder -----------------------------------------------
# (also writes exterior-contours/{Paths,Segmentations}/: one .ctgr per branch)
WALL := $(RUN)/exterior.vtp $(RUN)/exterior.faces.json $(RUN)/exterior.brep
$(WALL) &: $(RUN)/input.stamp $(SECTIONS)/geometry.yaml $(SECTIONS)/lumen.yaml $(SECTIONS)/wall.yaml $(BIN)/tunica-wall
	$(BIN)/tunica-wall --case $(CASE_YAML) --level $(LEVEL) --input $(RUN)/input --out $(RUN)
wall: $(WALL)

CENTERLINES := $(RUN)/centerlines.vtp
ifdef SCENE_FILE
# ---- stage 3: FSI mesher (needs the scene: a rigid wall meshes the lumen only) --
RIGID := $(filter rigid,$(SCENE_WALL))
MESH := $(RUN)/mesh.msh $(RUN)/mesh.vtu $(RUN)/mesh-faces.vtp $(RUN)/mesh-quality.json
$(MESH) &: $(LUMEN) $(if $(RIGID),,$(WALL) $(SECTIONS)/wall.yaml) $(SECTIONS)/mesh.yaml $(RUN)/scene.mk $(BIN)/tunica-mesh
	$(BIN)/tunica-mesh --case $(CASE_YAML) --level $(LEVEL) --lumen $(RUN)/lumen.vtp \
	  $(if $(RIGID),--lumen-only,--exterior $(RUN)/exterior.vtp) --out $(RUN)
mesh-scene: $(MESH)

# ---- stage 4: centerline extractor (inside the exterior wall, paper Sec. 2.2) ---
# From the surface centerline.surface names (the scene's SCENE_CENTERLINE_SURFACE):
# `centerline.surface: lumen` does not build the wall.
CL_SURFACE := $(or $(SCENE_CENTERLINE_SURFACE),exterior)
$(CENTERLINES): $(RUN)/$(CL_SURFACE).vtp $(RUN)/$(CL_SURFACE).faces.json $(SECTIONS)/centerline.yaml $(BIN)/tunica-centerline
	$(BIN)/tunica-centerline --case $(CASE_YAML) --level $(LEVEL) --out $(RUN)
centerlines-scene: $(CENTERLINES)

# ---- stage 5: fibre generator (paper Sec. 2.2, 2.3; docs/fiber.md) --------------
# Reads the fiber section and, for theta/gamma, material.wall.
FIBERS := $(VRUN)/fibers.h5 $(VRUN)/fibers.vtu
$(FIBERS) &: $(MESH) $(CENTERLINES) $(VSECTIONS)/fiber.yaml $(VSECTIONS)/material.yaml $(BIN)/tunica-fiber
	@mkdir -p $(VRUN)
	$(BIN)/tunica-fiber --case $(CASE_YAML) --level $(LEVEL) $(VARIANT_ARG) --mesh $(RUN)/mesh.msh \
	  --centerlines $(CENTERLINES) --out $(VRUN)
fibers-scene: $(FIBERS)

# ---- stage 6: prestress initializer (paper Sec. 2.4, Algorithm 3;
# docs/prestress.md), when scene.prestress is true: sigma0 from the sections
# prestress, material, boundary_conditions and solver.
# SOLVE_SECTIONS: what a flow reads (the initial flow here, the solve in stage 7).
SOLVE_SECTIONS := $(VSECTIONS)/material.yaml $(VSECTIONS)/fluid.yaml $(VSECTIONS)/time.yaml $(VSECTIONS)/solver.yaml
GOH := $(filter true,$(SCENE_FIBRES))
PRESTRESSED := $(filter true,$(SCENE_PRESTRESS))
# With prestress.flow (the paper's initialization), first a rigid-wall flow
# on the mesh (the fluid scene with prestress.flow's keys applied), whose
# pressure and WSS load the prestress and whose state starts the FSI solve.
# Each solve ends with a stamp .done: after a kill (power loss, SIGKILL of
# make) its outputs stand half-written without it, so the next make runs it
# again, and --resume goes on from its last checkpoint (docs/reliability.md).
INITIAL_FLOW := $(if $(filter true,$(SCENE_PRESTRESS_FLOW)),$(VRUN)/initial-flow/results.xdmf)
INITIAL_FLOW_DONE := $(if $(INITIAL_FLOW),$(VRUN)/initial-flow/.done)
$(INITIAL_FLOW) $(INITIAL_FLOW_DONE) &: $(RUN)/mesh.msh $(VSECTIONS)/prestress.yaml $(SOLVE_SECTIONS) $(BIN)/tunica-solve
	@rm -f $(VRUN)/initial-flow/.done
	$(BIN)/tunica-solve --scene fluid --initialization --case $(CASE_YAML) --level $(LEVEL) $(VARIANT_ARG) \
	  --mesh $(RUN)/mesh.msh --out $(VRUN)/initial-flow --resume
	@touch $(VRUN)/initial-flow/.done
PRESTRESS := $(VRUN)/prestress.h5 $(VRUN)/prestress-log.json
$(PRESTRESS) &: $(RUN)/mesh.msh $(if $(GOH),$(VRUN)/fibers.h5) $(INITIAL_FLOW_DONE) $(VSECTIONS)/prestress.yaml \
            $(VSECTIONS)/material.yaml $(VSECTIONS)/boundary_conditions.yaml $(VSECTIONS)/solver.yaml $(BIN)/tunica-prestress
	$(BIN)/tunica-prestress --case $(CASE_YAML) --level $(LEVEL) $(VARIANT_ARG) --mesh $(RUN)/mesh.msh \
	  $(if $(GOH),--fibers $(VRUN)/fibers.h5) $(if $(INITIAL_FLOW),--flow $(INITIAL_FLOW)) --out $(VRUN)/prestress.h5 \
	  --resume
prestress-scene: $(PRESTRESS)

# ---- stage 7: the solver. A rigid wall: the flow in the lumen (scene fluid,
# docs/solver.md "Fluid"), from the sections material, fluid, time, solver.
# A wall: the FSI scene on both regions (docs/fsi.md), with the wall's
# boundary_conditions and, for a GOH wall, the fibres.
# A failed run removes the outputs (.DELETE_ON_ERROR), so the target exists
# only when the run completed.
SOLVE := $(VRUN)/solve/outlets.csv $(VRUN)/solve/results.xdmf $(VRUN)/solve/results.h5 $(VRUN)/solve/solver-log.json \
         $(VRUN)/solve/.done
ifneq ($(RIGID),)
$(SOLVE) &: $(RUN)/mesh.msh $(SOLVE_SECTIONS) $(BIN)/tunica-solve
	@rm -f $(VRUN)/solve/.done
	$(BIN)/tunica-solve --scene fluid --case $(CASE_YAML) --level $(LEVEL) $(VARIANT_ARG) --mesh $(RUN)/mesh.msh \
	  --out $(VRUN)/solve --resume
	@touch $(VRUN)/solve/.done
else
$(SOLVE) $(VRUN)/solve/fsi.csv &: $(RUN)/mesh.msh $(if $(GOH),$(VRUN)/fibers.h5) $(if $(PRESTRESSED),$(VRUN)/prestress.h5) \
            $(INITIAL_FLOW_DONE) $(SOLVE_SECTIONS) $(VSECTIONS)/boundary_conditions.yaml $(BIN)/tunica-solve
	@rm -f $(VRUN)/solve/.done
	$(BIN)/tunica-solve --scene fsi --case $(CASE_YAML) --level $(LEVEL) $(VARIANT_ARG) --mesh $(RUN)/mesh.msh \
	  $(if $(GOH),--fibers $(VRUN)/fibers.h5) $(if $(PRESTRESSED),--prestress $(VRUN)/prestress.h5) \
	  $(if $(INITIAL_FLOW),--initial-flow $(INITIAL_FLOW)) --out $(VRUN)/solve --resume
	@touch $(VRUN)/solve/.done
endif
solve-scene: $(SOLVE)
endif

# ---- the variants of a case on one plot (the paper's Figs. 8, 9) --------------
# compare: each of VARIANTS through `all`, then the flow, area and mean
# pressure of every outlet against time, one curve per variant, in
# runs/<case>/<level>/compare.png.
COMPARE_PNG := $(RUN)/compare.png
.PHONY: compare compare-plot
compare: check-case $(RUN)/scene.mk
	@test -n "$(VARIANTS)" || { echo "error: give VARIANTS=\"<variant> ...\" (case.yaml variants)" >&2; exit 1; }
	@for v in $(VARIANTS); do \
	  $(MAKE) --no-print-directory -f $(MAKEFILE_CASES) CASE=$(CASE) LEVEL=$(LEVEL) VARIANT=$$v all || exit 1; done
	@$(MAKE) --no-print-directory -f $(MAKEFILE_CASES) CASE=$(CASE) LEVEL=$(LEVEL) VARIANT= \
	  SCENE_FILE=$(RUN)/scene.mk compare-plot
ifdef SCENE_FILE
compare-plot: $(BIN)/tunica-plot
	$(BIN)/tunica-plot $(foreach v,$(VARIANTS),--csv $(RUN)/variants/$(v)/solve/outlets.csv --label $(v)) --x time \
	  $(foreach o,$(SCENE_OUTLETS),--y $(o)_flow --y $(o)_area --y $(o)_pressure) --case $(CASE_YAML) --level $(LEVEL) \
	  --title "$(CASE_NAME)/$(LEVEL): outlet flow, area and mean pressure" --out $(COMPARE_PNG)
endif

# ---- renderings of the solve (the paper's figures of the wall at t = 0.536 s) ----
# render: PNGs at RENDER_TIME (default: the last step) in <variant>/solve/:
# render-<field>.png of the wall's displacement, von Mises stress and, for a
# GOH wall, the fibre invariant I = kappa I1 + (1 - 3 kappa) I4 - 1; a rigid
# scene's lumen pressure and velocity.
RENDER_TIME ?= 1e30
.PHONY: render render-scene
render: solve
	@$(MAKE) --no-print-directory -f $(MAKEFILE_CASES) CASE=$(CASE) LEVEL=$(LEVEL) \
	  SCENE_FILE=$(VRUN)/scene.mk render-scene
ifdef SCENE_FILE
RENDER_FIELDS := $(if $(RIGID),pressure velocity,displacement von_mises $(if $(filter true,$(SCENE_FIBRES)),fiber_invariant_a0))
render-scene: $(BIN)/tunica-render
	@for f in $(RENDER_FIELDS); do \
	  $(BIN)/tunica-render --results $(VRUN)/solve/results.xdmf --time $(RENDER_TIME) --field $$f \
	    --region $(if $(RIGID),0,2) --out $(VRUN)/solve/render-$$f.png || exit 1; done
	@echo "[tunica] rendered $(RENDER_FIELDS) in $(VRUN)/solve/render-*.png"
endif

# ---- the case report (docs/report.md) ---------------------------------------
# report: `all`, then one page, <variant>/report/index.html, with every
# stage's output drawn and its time, memory and warnings; REPORT_TIMES
# ("0.1 0.25", s) picks the results' steps shown (default: the last).
REPORT_TIMES ?=
.PHONY: report
report: all $(BIN)/tunica-report
	$(BIN)/tunica-report --run $(RUN) $(if $(VARIANT),--variant-run $(VRUN) --variant $(VARIANT)) \
	  --case $(CASE_YAML) --level $(LEVEL) $(foreach t,$(REPORT_TIMES),--time $(t)) --out $(VRUN)/report

# ---- executables: CMake builds them (a no-op when up to date); a stage re-runs
# only when its executable was actually relinked (make re-reads the mtime).
$(BIN)/tunica-%: build ;

clean-case: check-case
	rm -rf $(RUN)
