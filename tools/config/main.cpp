// tunica-config: reads a case.yaml for the make pipeline.
//
// Sample runs:
//   tunica-config --case cases/curved-tube/case.yaml --section lumen --out runs/curved-tube/.sections/lumen.yaml
//   tunica-config --case cases/curved-tube/case.yaml --scene-make runs/curved-tube/scene.mk
//
// A section is written (normalized YAML) only when its content changed, so a
// stage that depends on it re-runs only when the settings it reads change.
#include <fstream>
#include <sstream>

#include "core/atomic_output.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/provenance.hpp"
#include "core/progress.hpp"
#include "core/tool.hpp"
#include "centerline/centerlines.hpp"
#include "fiber/fiber_config.hpp"
#include "geometry/tissue_wall.hpp"
#include "geometry/vessel_surface.hpp"
#include "material/material_config.hpp"
#include "material/wall_models.hpp"
#include "mesh/fsi_mesher.hpp"
#include "mesh/tissue_layers.hpp"
#include "solver/solver_settings.hpp"

namespace {

std::string read_text(const std::string& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes `text` to `file` unless the file already holds exactly that text.
void write_if_changed(const std::string& file, const std::string& text) {
  if (read_text(file) == text) return;
  tunica::OutputSet out;
  tunica::write_text_file(out.add(file), text);
  out.commit();
}

std::string join_words(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : " ") + w;
  return s;
}

// Every section a stage of the scene reads, read now with that stage's own
// reader: a typo in wall.delta stops `make` before the first stage runs, not
// when the wall stage starts minutes later. (fluid and boundary_conditions
// name the mesh's faces: their stages check them against mesh.msh.)
void check_stage_sections(const tunica::CaseConfig& config) {
  const bool rigid = tunica::material::read_scene_wall(config) == "rigid";
  tunica::geometry::read_surface_settings(config.section("lumen"));
  if (!rigid) tunica::geometry::read_thickness_ratio(config.section("wall"));
  tunica::mesh::read_mesh_options(config.section("mesh"));
  if (!rigid) tunica::mesh::read_tissue_layers(config.section("wall"));
  if (tunica::material::scene_needs_fibres(config)) {
    tunica::centerline::read_centerline_settings(config.section("centerline"));
    tunica::fiber::read_fiber_settings(config);
  }
  if (config.section("material").defined()) tunica::material::read_materials(config.section("material"));
  if (config.section("time").defined()) tunica::solver::read_time_settings(config.section("time"));
  if (config.section("solver").defined()) tunica::solver::read_solver_settings(config.section("solver"));
}

}  // namespace

int main(int argc, char** argv) {
  std::string case_file, level = "coarse", variant, section, out, scene_make;
  return tunica::run_tool(
      "tunica-config", "Reads case.yaml for the make pipeline: section stamps and the scene.",
      argc, argv,
      [&](CLI::App& app) {
        app.add_option("--case", case_file, "case.yaml")->required();
        app.add_option("--level", level, "resolution level: coarse|medium|fine")
            ->capture_default_str();
        app.add_option("--variant", variant, "apply this entry of the section variants first");
        app.add_option("--section", section, "top-level section to extract");
        app.add_option("--out", out, "file the section is written to (only if changed)");
        app.add_option("--scene-make", scene_make,
                       "check every section the scene's stages read, then write the scene as make variables (SCENE_WALL, "
                       "SCENE_FIBRES, SCENE_PRESTRESS, SCENE_PRESTRESS_FLOW, SCENE_SOLVE, SCENE_OUTLETS, SCENE_CENTERLINE_SURFACE)");
      },
      [&] {
        const auto config = tunica::CaseConfig::load(case_file, level, variant);
        if (!section.empty()) {
          if (out.empty()) throw tunica::InputError(case_file, "", "--section needs --out");
          write_if_changed(out, tunica::section_stamp(config, section));
        }
        if (!scene_make.empty()) {
          check_stage_sections(config);
          const auto centerline = tunica::centerline::read_centerline_settings(config.section("centerline"));
          std::ostringstream s;
          s << "# scene of " << config.file() << "\n"
            << "SCENE_WALL := " << tunica::material::read_scene_wall(config) << "\n"
            // the wall model's fibres: centerlines and tunica-fiber (material/wall_models.hpp)
            << "SCENE_FIBRES := " << (tunica::material::scene_needs_fibres(config) ? "true" : "false") << "\n"
            << "SCENE_PRESTRESS := " << (config.scene_prestress() ? "true" : "false") << "\n"
            // the paper's initialization: the prestress loaded by a rigid-wall flow (prestress.flow)
            << "SCENE_PRESTRESS_FLOW := "
            << (config.scene_prestress() && config.section("prestress").has("flow") ? "true" : "false") << "\n"
            // a wall scene is solved (FSI) when the case says what flows: sections fluid and time
            << "SCENE_SOLVE := "
            << (config.section("fluid").defined() && config.section("time").defined() ? "true" : "false") << "\n"
            // the outlet faces (fluid.outlets), for the plots of `make compare`
            << "SCENE_OUTLETS := " << join_words(config.section("fluid").child("outlets").keys()) << "\n"
            // the surface the centerlines are extracted from (centerline.surface)
            << "SCENE_CENTERLINE_SURFACE := " << centerline.surface << "\n";
          write_if_changed(scene_make, s.str());
        }
      });
}
