// tunica-report: the case report of a run, one HTML page with what each
// stage made (report/case_report.hpp, docs/report.md); `make report`.
//
// Sample runs:
//   tunica-report --run runs/curved-tube --case cases/curved-tube/case.yaml --out runs/curved-tube/report
//   tunica-report --run runs/curved-tube --case cases/curved-tube/case.yaml --time 0.002 --time 0.005 \
//                 --out runs/curved-tube/report-times
#include <filesystem>

#include "core/config.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/tool.hpp"
#include "report/case_report.hpp"

int main(int argc, char** argv) {
  tunica::report::ReportRequest request;
  std::string case_file, level = "coarse", variant;
  return tunica::run_tool(
      "tunica-report", "Writes the HTML report of a case's run: each stage's output drawn, its time, memory and warnings.",
      argc, argv,
      [&](CLI::App& app) {
        app.add_option("--run", request.run, "the run's folder (runs/<case>/<level>: lumen, mesh, centerlines)")
            ->required();
        app.add_option("--variant-run", request.variant_run,
                       "the variant's folder (runs/<case>/<level>/variants/<v>: fibres, solves; default: --run)");
        app.add_option("--case", case_file, "case.yaml: its name and outputs.units (default: mmHg, mL/s, s)");
        app.add_option("--level", level, "resolution level")->capture_default_str();
        app.add_option("--variant", variant, "the variant's name (for the title)");
        app.add_option("--time", request.times, "s: a results time to show (the step nearest it; repeat; default: the last)");
        app.add_option("--size", request.width, "picture width in pixels")->capture_default_str();
        app.add_option("--out", request.out, "the report's folder (index.html and its pictures)")->required();
      },
      [&] {
        if (!std::filesystem::is_directory(request.run)) throw tunica::InputError(request.run, "", "no such run folder");
        if (request.variant_run.empty()) request.variant_run = request.run;
        std::string name = std::filesystem::path(request.run).lexically_normal().parent_path().filename().string();
        if (!case_file.empty()) {
          const tunica::CaseConfig config = tunica::CaseConfig::load(case_file, level, variant);
          name = config.name();
          request.units = tunica::io::read_plot_units(config.section("outputs"));
        }
        request.title = "Tunica report: " + name + ", " + level + (variant.empty() ? "" : ", variant " + variant);
        const auto files = tunica::report::write_case_report(request);
        tunica::log_info("report: " + request.out + "/index.html (" + std::to_string(files.size()) + " files)");
      });
}
