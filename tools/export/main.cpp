// tunica-export: a case as another solver's run. `--to svmultiphysics`
// writes a folder svMultiPhysics runs as it is (solver.xml, mesh-complete
// folders, fibre files, waveforms, a README of what could not be carried
// over; interop/svmultiphysics.hpp, docs/solver-io.md).
//
// Sample runs:
//   tunica-export --to svmultiphysics --case cases/curved-tube/case.yaml --mesh runs/curved-tube/mesh.msh \
//                 --fibers runs/curved-tube/fibers.h5 --out runs/curved-tube/svmultiphysics
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/tool.hpp"
#include "interop/svmultiphysics.hpp"

int main(int argc, char** argv) {
  std::string to, case_file, level = "coarse", variant, mesh_file, fibers_file, prestress_file, out_dir;
  return tunica::run_tool(
      "tunica-export", "Writes a case as another solver's run (svMultiPhysics).", argc, argv,
      [&](CLI::App& app) {
        app.add_option("--to", to, "the solver: svmultiphysics")->required()->check(CLI::IsMember({"svmultiphysics"}));
        app.add_option("--case", case_file, "case.yaml")->required();
        app.add_option("--level", level, "resolution level: coarse|medium|fine")->capture_default_str();
        app.add_option("--variant", variant, "apply this entry of the section variants first");
        app.add_option("--mesh", mesh_file, "mesh.msh of tunica-mesh")->required();
        app.add_option("--fibers", fibers_file, "fibers.h5 of tunica-fiber (a GOH wall)");
        app.add_option("--prestress", prestress_file, "prestress.h5 of the run (listed as not carried over)");
        app.add_option("--out", out_dir, "the folder to write")->required();
      },
      [&] {
        const auto config = tunica::CaseConfig::load(case_file, level, variant);
        const auto result = tunica::interop::export_svmultiphysics(config, mesh_file, fibers_file, prestress_file, out_dir);
        tunica::log_info("wrote " + std::to_string(result.files.size()) + " files to " + out_dir + " (" +
                         std::to_string(result.not_carried.size()) + " settings not carried over: " + out_dir +
                         "/README.md)");
      });
}
