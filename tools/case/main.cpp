// tunica-case: idealized vessel geometries as SimVascular paths and contours,
// and the input stage of the pipeline.
//
// Sample runs:
//   tunica-case --list
//   tunica-case --kind curved-tube --out cases/my-tube --set radius="2 mm" --set bend_angle="60 deg"
//   tunica-case --from-case cases/curved-tube/case.yaml --out runs/curved-tube/input
//
// --kind writes <out>/case.yaml, <out>/Paths/*.pth, <out>/Segmentations/*.ctgr.
// --from-case writes only Paths/ and Segmentations/: generated from
// geometry.generator/parameters, or, for real data, the case's SimVascular
// project read (checked) and written again.
#include <fstream>
#include <iostream>

#include "core/atomic_output.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/tool.hpp"
#include "geometry/idealized.hpp"

namespace g = tunica::geometry;

namespace {

std::map<std::string, double> parse_sets(const std::string& kind, const std::vector<std::string>& sets) {
  std::map<std::string, double> overrides;
  for (const std::string& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos) throw tunica::InputError("", "--set " + s, "expected name=value");
    const std::string name = s.substr(0, eq);
    tunica::Dimension dim = tunica::Dimension::kDimensionless;
    bool known = false;
    for (const auto& p : g::idealized_parameters(kind))
      if (p.name == name) dim = p.dimension, known = true;
    // An unknown name is refused by idealized_values, listing the valid ones.
    overrides[name] = known ? tunica::parse_quantity(s.substr(eq + 1), dim, "--set", name) : 0;
  }
  g::idealized_values(kind, overrides);
  return overrides;
}

void list_kinds() {
  for (const auto& kind : g::idealized_kinds()) {
    std::cout << kind << "\n";
    for (const auto& p : g::idealized_parameters(kind)) {
      const bool angle = p.dimension == tunica::Dimension::kAngle;
      const std::string unit = p.dimension == tunica::Dimension::kLength ? " cm" : angle ? " deg" : "";
      std::cout << "  " << p.name << " = " << (angle ? p.value * 180 / tunica::kPi : p.value)
                << unit << "  (" << tunica::dimension_name(p.dimension) << ") " << p.help << "\n";
    }
  }
}

std::string summary(const std::vector<tunica::data::Branch>& branches) {
  std::string names;
  size_t contours = 0;
  for (const auto& b : branches) {
    names += (names.empty() ? "" : ", ") + b.name;
    contours += b.contours.contours.size();
  }
  return std::to_string(branches.size()) + (branches.size() == 1 ? " branch (" : " branches (") + names + "), " + std::to_string(contours) +
         " contours";
}

}  // namespace

int main(int argc, char** argv) {
  std::string kind, out, from_case;
  std::vector<std::string> sets;
  bool list = false;
  return tunica::run_tool(
      "tunica-case", "Writes idealized vessel geometries as SimVascular paths and contours.", argc, argv,
      [&](CLI::App& app) {
        auto* k = app.add_option("--kind", kind, "geometry kind (see --list)")
                      ->check(CLI::IsMember(g::idealized_kinds()));
        auto* f = app.add_option("--from-case", from_case,
                                 "case.yaml: write only its Paths/ and Segmentations/");
        app.add_option("--out", out, "output folder");
        app.add_option("--set", sets, "parameter override name=value, units allowed (\"2 mm\")")
            ->needs(k);
        app.add_flag("--list", list, "list the kinds and their parameters");
        k->excludes(f);
      },
      [&] {
        if (list) return list_kinds();
        if (out.empty()) throw tunica::InputError("", "", "--out is required (or --list)");
        if (kind.empty() == from_case.empty())
          throw tunica::InputError("", "", "give exactly one of --kind and --from-case");
        tunica::OutputSet files;
        std::vector<tunica::data::Branch> branches;
        if (!from_case.empty()) {
          branches = g::load_case_branches(tunica::CaseConfig::load(from_case));
        } else {
          const auto overrides = parse_sets(kind, sets);
          branches = g::make_idealized(kind, overrides);
          tunica::write_text_file(files.add(out + "/case.yaml"), g::idealized_case_yaml(kind, overrides));
        }
        g::write_branches(out, branches, files);
        files.commit();
        std::cout << "tunica-case: wrote " << summary(branches) << " to " << out << std::endl;
      });
}
