// tunica-spline (segment-to-spline, paper Sec. 2.1.1): SimVascular paths and
// lumen contours -> closed B-splines -> lofted, united, locally smoothed lumen.
//
// Sample runs:
//   tunica-spline --case cases/curved-tube/case.yaml --input runs/curved-tube/input --out runs/curved-tube
//   tunica-spline --case cases/simvascular-demo/case.yaml --out runs/demo
//
// Writes <out>/lumen.vtp (closed surface, cell data ModelFaceID), lumen.faces.json
// (face names: wall, inlet, outlet_<branch>) and lumen.brep (the united B-Rep).
#include "core/atomic_output.hpp"
#include "core/progress.hpp"
#include "core/tool.hpp"
#include "geometry/vessel_surface.hpp"
#include "io/case_input.hpp"

int main(int argc, char** argv) {
  std::string case_file, level = "coarse", input, out_dir = ".";
  return tunica::run_tool(
      "tunica-spline", "Segment-to-spline: lumen contours -> lofted, united, smoothed lumen surface.",
      argc, argv,
      [&](CLI::App& app) {
        app.add_option("--case", case_file, "case.yaml (sections geometry, lumen)")->required();
        app.add_option("--level", level, "resolution level: coarse|medium|fine")->capture_default_str();
        app.add_option("--input", input, "folder with Paths/ and Segmentations/ (default: the case's geometry.project)");
        app.add_option("--out", out_dir, "output folder")->capture_default_str();
      },
      [&] {
        // 1. Read the case and the contours.
        const auto config = tunica::CaseConfig::load(case_file, level);
        const auto settings = tunica::geometry::read_surface_settings(config.section("lumen"));
        const auto branches = tunica::io::read_case_branches(config, input);
        // 2. Build the surface, writing under temporary names.
        tunica::OutputSet out;
        const auto vtp = out.add(out_dir + "/lumen.vtp");
        const auto faces = out.add(out_dir + "/lumen.faces.json");
        const auto brep = out.add(out_dir + "/lumen.brep");
        const auto surface = tunica::geometry::build_vessel_surface(branches, settings, brep);
        tunica::geometry::write_vessel_surface(surface, vtp, faces);
        // 3. Commit all outputs at once.
        out.commit();
        tunica::log_info("wrote " + out_dir + "/lumen.vtp: " +
                         std::to_string(surface.united.surface.points.size()) + " points, " +
                         std::to_string(surface.united.surface.triangles.size()) + " triangles, " +
                         std::to_string(surface.united.face_names.size()) + " faces, " +
                         std::to_string(branches.size()) + " branches");
      });
}
