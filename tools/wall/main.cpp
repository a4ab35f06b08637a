// tunica-wall (tissue-wall builder, paper Sec. 2.1.2 "Tissue surface creation"):
// lumen contours scaled from their centroid by (1 + delta) -> exterior contours
// -> lofted, united, smoothed exterior wall surface, caps on the lumen's planes.
//
// Sample runs:
//   tunica-wall --case cases/curved-tube/case.yaml --input runs/curved-tube/input --out runs/curved-tube
//   tunica-wall --case cases/simvascular-demo/case.yaml --out runs/demo --lumen runs/demo/lumen.vtp
//
// Writes <out>/exterior-contours/{Paths,Segmentations}/ (a SimVascular project
// of the exterior contours, to open and edit), exterior.vtp, exterior.faces.json,
// exterior.brep.
#include <cmath>

#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/tool.hpp"
#include "geometry/tissue_wall.hpp"
#include "geometry/vessel_surface.hpp"
#include "io/case_input.hpp"
#include "io/vtk_io.hpp"

int main(int argc, char** argv) {
  std::string case_file, level = "coarse", input, out_dir = ".", lumen_file;
  return tunica::run_tool(
      "tunica-wall", "Tissue-wall builder: exterior contours and exterior wall surface.", argc, argv,
      [&](CLI::App& app) {
        app.add_option("--case", case_file, "case.yaml (sections geometry, lumen, wall)")->required();
        app.add_option("--level", level, "resolution level: coarse|medium|fine")->capture_default_str();
        app.add_option("--input", input, "folder with Paths/ and Segmentations/ (default: the case's geometry.project)");
        app.add_option("--out", out_dir, "output folder")->capture_default_str();
        app.add_option("--lumen", lumen_file, "lumen.vtp: if given, check that the exterior never touches it");
      },
      [&] {
        // 1. Read the case, the contours and delta.
        const auto config = tunica::CaseConfig::load(case_file, level);
        const auto delta = tunica::geometry::read_thickness_ratio(config.section("wall"));
        const auto settings = tunica::geometry::read_surface_settings(config.section("lumen"));
        const auto lumen = tunica::io::read_case_branches(config, input);
        delta.check_names(lumen, config.file());
        // 2. Exterior contours, written as a SimVascular project.
        const auto exterior = tunica::geometry::exterior_branches(lumen, delta);
        tunica::OutputSet out;
        for (const auto& b : exterior) {
          tunica::io::write_pth(out.add(out_dir + "/exterior-contours/Paths/" + b.path.name + ".pth"), b.path);
          tunica::io::write_ctgr(out.add(out_dir + "/exterior-contours/Segmentations/" + b.name + ".ctgr"), b.contours);
        }
        // 3. Loft, unite and smooth them exactly as the lumen.
        const auto vtp = out.add(out_dir + "/exterior.vtp");
        const auto faces = out.add(out_dir + "/exterior.faces.json");
        const auto brep = out.add(out_dir + "/exterior.brep");
        const auto surface = tunica::geometry::build_vessel_surface(exterior, settings, brep);
        if (!lumen_file.empty()) {
          // The caps share their planes by design; the wall faces must stay apart.
          using tunica::geometry::face_subset;
          const auto lumen_surface = tunica::io::read_vtp(lumen_file);
          if (tunica::geometry::surfaces_intersect(face_subset(lumen_surface, 1),
                                                   face_subset(surface.united.surface, 1)))
            throw tunica::NumericalError("wall check", NAN, "the exterior surface touches the lumen " + lumen_file,
                                         "increase delta where the wall is thin");
        }
        tunica::geometry::write_vessel_surface(surface, vtp, faces);
        out.commit();
        tunica::log_info("wrote " + out_dir + "/exterior.vtp: " +
                         std::to_string(surface.united.surface.triangles.size()) + " triangles, " +
                         std::to_string(exterior.size()) + " branches; exterior contours in " + out_dir +
                         "/exterior-contours/");
      });
}
