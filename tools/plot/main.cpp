// tunica-plot: a PNG of columns of a CSV (the study harness's accuracy-cost
// fronts, or any outlets.csv), drawn headless (io/curve_plot.hpp).
//
// Sample runs:
//   tunica-plot --csv study.csv --x wall_seconds --y error --group ladder --log --out front.png
//   tunica-plot --csv outlets.csv --outlets --out outlets.png
#include "core/error.hpp"
#include "core/tool.hpp"
#include "io/curve_plot.hpp"

int main(int argc, char** argv) {
  std::string csv, x, group, title, out;
  std::vector<std::string> ys;
  bool log = false, outlets = false;
  return tunica::run_tool(
      "tunica-plot", "Plots CSV columns into a PNG (one curve per y column, or per value of --group).", argc, argv,
      [&](CLI::App& app) {
        app.add_option("--csv", csv, "CSV file with a header line")->required();
        app.add_option("--x", x, "column on the horizontal axis");
        app.add_option("--y", ys, "column(s) on the vertical axis");
        app.add_option("--group", group, "column whose values split the rows into curves");
        app.add_flag("--log", log, "log10 on both axes (rows with values <= 0 are left out)");
        app.add_option("--title", title, "plot title");
        app.add_flag("--outlets", outlets, "the CSV is a tunica-solve outlets.csv: flow and pressure panels");
        app.add_option("--out", out, "PNG file")->required();
      },
      [&] {
        if (outlets) {
          tunica::io::plot_outlets_csv(csv, out);
        } else {
          if (x.empty() || ys.empty()) throw tunica::InputError(csv, "", "--x and --y are needed (or --outlets)");
          tunica::io::plot_csv(tunica::io::read_csv_table(csv), x, ys, group, log, title, out);
        }
      });
}
