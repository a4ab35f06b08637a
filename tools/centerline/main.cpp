// tunica-centerline (centerline extractor, paper Sec. 2.2): closed surface with
// named caps -> maximum-inscribed-sphere centerlines from the inlet to every
// outlet (Piccinelli et al. 2009, VMTK's method; docs/centerline.md).
//
// Sample runs:
//   tunica-centerline --case cases/curved-tube/case.yaml --out runs/curved-tube
//   tunica-centerline --surface lumen --out runs/demo --outlets outlet_aorta
//
// Reads <out>/<surface>.vtp and <out>/<surface>.faces.json (or --input and its
// .faces.json); writes <out>/centerlines.vtp.
#include <cmath>

#include "centerline/centerlines.hpp"
#include "core/atomic_output.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/tool.hpp"
#include "io/vtk_io.hpp"

int main(int argc, char** argv) {
  std::string case_file, level = "coarse", out_dir = ".", surface_name = "exterior", input, inlet = "inlet";
  bool split = false;
  std::vector<std::string> outlets;
  tunica::centerline::CenterlineOptions options;
  CLI::Option *surface_opt = nullptr, *step_opt = nullptr, *smooth_opt = nullptr;
  return tunica::run_tool(
      "tunica-centerline", "Centerline extractor: maximum-inscribed-sphere centerlines, inlet to each outlet.",
      argc, argv,
      [&](CLI::App& app) {
        app.add_option("--case", case_file, "case.yaml (optional section centerline: surface, step, smoothing)");
        app.add_option("--level", level, "resolution level: coarse|medium|fine")->capture_default_str();
        app.add_option("--out", out_dir, "folder with the surface; centerlines.vtp is written there")->capture_default_str();
        surface_opt = app.add_option("--surface", surface_name, "which surface of --out: exterior|lumen")
                          ->check(CLI::IsMember({"exterior", "lumen"}))->capture_default_str();
        app.add_option("--input", input, "surface .vtp instead of <out>/<surface>.vtp (faces file: same name, .faces.json)");
        app.add_option("--inlet", inlet, "name of the source cap")->capture_default_str();
        app.add_option("--outlets", outlets, "names of the target caps, comma-separated (default: every face named outlet*)")
            ->delimiter(',');
        step_opt = app.add_option("--step", options.step, "output point spacing, fraction of the local radius (1)")->capture_default_str();
        app.add_flag("--split", split, "VMTK-style branch splitting: point data GroupIds, Blanking, TractIds");
        smooth_opt = app.add_option("--smoothing", options.smoothing_passes, "moving-average passes at spacing 0.05 R")->capture_default_str();
      },
      [&] {
        // 1. Settings: the case's centerline section, then explicit options.
        if (!case_file.empty()) {
          const auto config = tunica::CaseConfig::load(case_file, level);
          const auto settings = tunica::centerline::read_centerline_settings(config.section("centerline"));
          split = split || settings.split;
          if (!surface_opt->count()) surface_name = settings.surface;
          if (!step_opt->count()) options.step = settings.options.step;
          if (!smooth_opt->count()) options.smoothing_passes = settings.options.smoothing_passes;
        }
        const std::string vtp = input.empty() ? out_dir + "/" + surface_name + ".vtp" : input;
        const std::string faces = vtp.substr(0, vtp.size() - (vtp.size() > 4 && vtp.substr(vtp.size() - 4) == ".vtp" ? 4 : 0)) + ".faces.json";
        // 2. The surface and its caps, checked before any work.
        const auto surface = tunica::io::read_vtp(vtp);
        tunica::centerline::check_closed(surface, vtp);
        if (outlets.empty()) outlets = tunica::centerline::outlet_names(faces);
        if (outlets.empty()) throw tunica::InputError(faces, "faces", "no face named outlet*");
        const auto source = tunica::centerline::read_caps(faces, surface, {inlet}).front();
        const auto targets = tunica::centerline::read_caps(faces, surface, outlets);
        // 3. Extract and write atomically.
        const auto result = tunica::centerline::extract_centerlines(surface, source, targets, options, vtp);
        tunica::OutputSet out;
        const std::string file = out_dir + "/centerlines.vtp";
        auto poly = tunica::centerline::centerlines_polydata(result.lines);
        if (split) tunica::centerline::add_branch_split(poly, tunica::centerline::split_branches(result.lines));
        tunica::io::write_vtp(out.add(file), poly);
        out.commit();
        std::string summary;
        for (const auto& l : result.lines) summary += " " + l.outlet + " (" + std::to_string(l.points.size()) + " points)";
        tunica::log_info("wrote " + file + ": " + std::to_string(result.lines.size()) + " centerlines from " +
                         inlet + " over " + std::to_string(result.voronoi_vertices) + " Voronoi vertices:" + summary);
      });
}
