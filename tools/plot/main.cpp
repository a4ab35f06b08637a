// tunica-plot: a PNG of columns of a CSV (the study harness's accuracy-cost
// fronts, or any outlets.csv), drawn headless (io/curve_plot.hpp).
//
// Sample runs:
//   tunica-plot --csv runs/curved-tube/solve/outlets.csv --outlets --out runs/curved-tube/outlets.png
//   tunica-plot --csv runs/curved-tube/solve/outlets.csv --csv runs/curved-tube/solve-2/outlets.csv --label "1 rank" --label "2 ranks" \
//               --x time --y outlet_vessel_area --y outlet_vessel_pressure --out runs/curved-tube/compare.png
//   tunica-plot --csv runs/curved-tube/solve/fsi.csv --x time --y net_inflow --y volume_rate \
//               --case cases/curved-tube/case.yaml --out runs/curved-tube/volume.png
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/tool.hpp"
#include "io/curve_plot.hpp"

int main(int argc, char** argv) {
  std::string x, group, title, out, case_file, level = "coarse";
  std::vector<std::string> csvs, ys, labels;
  bool log = false, outlets = false;
  return tunica::run_tool(
      "tunica-plot", "Plots CSV columns into a PNG (one curve per y column, or per value of --group).", argc, argv,
      [&](CLI::App& app) {
        app.add_option("--csv", csvs, "CSV file with a header line (several: one run each, with --label)")
            ->required();
        app.add_option("--label", labels, "the name of each --csv's run in the legend (one per --csv)");
        app.add_option("--x", x, "column on the horizontal axis");
        app.add_option("--y", ys, "column(s) on the vertical axis");
        app.add_option("--group", group, "column whose values split the rows into curves");
        app.add_flag("--log", log, "log10 on both axes (rows with values <= 0 are left out)");
        app.add_option("--title", title, "plot title");
        app.add_flag("--outlets", outlets, "the CSV is a tunica-solve outlets.csv: flow and pressure panels");
        app.add_option("--case", case_file, "case.yaml whose outputs.units the axes show (default: mmHg, mL/s, s)");
        app.add_option("--level", level, "resolution level for --case")->capture_default_str();
        app.add_option("--out", out, "PNG file")->required();
      },
      [&] {
        const std::string& csv = csvs[0];
        const tunica::io::PlotUnits units =
            case_file.empty() ? tunica::io::PlotUnits{}
                              : tunica::io::read_plot_units(tunica::CaseConfig::load(case_file, level).section("outputs"));
        if (csvs.size() > 1 || !labels.empty()) {
          if (labels.size() != csvs.size())
            throw tunica::InputError("--label", "", "give one --label per --csv (" + std::to_string(csvs.size()) +
                                                        " files, " + std::to_string(labels.size()) + " labels)");
          if (x.empty() || ys.empty()) throw tunica::InputError(csv, "", "--x and --y are needed");
          std::vector<tunica::io::CsvTable> tables;
          for (const auto& f : csvs) tables.push_back(tunica::io::read_csv_table(f));
          tunica::io::plot_runs(tables, labels, x, ys, title, out, units);
          return;
        }
        if (outlets) {
          tunica::io::plot_outlets_csv(csv, out, units);
        } else {
          if (x.empty() || ys.empty()) throw tunica::InputError(csv, "", "--x and --y are needed (or --outlets)");
          tunica::io::plot_csv(tunica::io::read_csv_table(csv), x, ys, group, log, title, out, units);
        }
      });
}
