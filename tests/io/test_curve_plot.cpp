// io/curve_plot: the PNG read back with VTK's reader has the requested size,
// the line y = x passes through the pixel the axes put (0.5, 0.5) at in the
// curve's colour, the text (title, labels) is drawn, and bad CSV input is
// refused naming the file and line.
#include "io/curve_plot.hpp"

#include "../support/png_testing.hpp"
#include "../support/testing.hpp"
#include "core/error.hpp"

namespace tunica::io::test {
namespace {

using tunica::testing::TempDir;
using tunica::testing::write_file;

using tunica::testing::Image;
using tunica::testing::read_png;

TEST(curve_plot, line_lands_where_the_axes_put_it) {
  const TempDir dir("plot");
  Curve line{"y = x", {0, 0.25, 0.5, 0.75, 1}, {0, 0.25, 0.5, 0.75, 1}};
  write_png_plot(dir / "p.png", {{"A title", "x", "y", {line}}}, 960, 380);
  const Image im = read_png(dir / "p.png");
  ASSERT_EQ(im.w, 960);
  ASSERT_EQ(im.h, 380);
  ASSERT_GE(im.c, 3);
  // Plot box: x from 96 to 760 px, y from 40 to 322 px; [0, 1] fills it.
  const double X = 96 + 0.5 * (760 - 96), Y = 322 - 0.5 * (322 - 40);
  const unsigned char* p = im.at(int(X), int(Y));
  EXPECT_NEAR(p[0], 31, 40);  // the first palette colour (0.12, 0.47, 0.71)
  EXPECT_NEAR(p[1], 120, 40);
  EXPECT_NEAR(p[2], 181, 40);
  const unsigned char* off = im.at(int(X), int(Y) - 60);  // above the line: background or grid
  EXPECT_GT(off[0], 200);
  int dark = 0;  // the title's glyphs, centred at the top
  for (int y = 8; y < 34; ++y)
    for (int x = 300; x < 560; ++x) dark += im.at(x, y)[0] < 100;
  EXPECT_GT(dark, 40) << "no title text";
}

TEST(curve_plot, outlets_csv) {
  const TempDir dir("plot-csv");
  write_file(dir / "outlets.csv", "time,inlet_flow,inlet_pressure,inlet_area,outlet_flow,outlet_pressure,outlet_area\n"
                                  "0,0,0,0.28,0,0,0.28\n0.1,-0.3,40,0.28,0.29,0,0.28\n0.2,-0.3,41,0.28,0.3,0,0.28\n");
  plot_outlets_csv(dir / "outlets.csv", dir / "outlets.png");
  const Image im = read_png(dir / "outlets.png");
  EXPECT_EQ(im.h, 3 * 380) << "flow, pressure and area";
  write_file(dir / "bad.csv", "time,inlet_flow\n0,abc\n");
  try {
    plot_outlets_csv(dir / "bad.csv", dir / "bad.png");
    FAIL() << "accepted a bad CSV";
  } catch (const InputError& e) {
    EXPECT_EQ(e.record(), "line 2");
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.png"));
  EXPECT_THROW(plot_outlets_csv(dir / "none.csv", dir / "n.png"), InputError);
}

// Results are CGS; plots show the field's units (1 mmHg = 1333.22 dyn/cm^2,
// 1 mL = 1 cm^3, 1 mL/min = 1/60 mL/s, 1 kPa = 1e4 dyn/cm^2).
TEST(curve_plot, columns_are_shown_in_the_fields_units) {
  const PlotUnits d;
  EXPECT_EQ(column_unit("time", d).label, "time (s)");
  EXPECT_EQ(column_unit("time", d).divisor, 1);
  EXPECT_EQ(column_unit("outlet_vessel_pressure", d).label, "outlet_vessel_pressure (mmHg)");
  EXPECT_NEAR(column_unit("outlet_vessel_pressure", d).divisor, 1333.22, 0.01);
  EXPECT_EQ(column_unit("inlet_flow", d).label, "inlet_flow (mL/s)");
  EXPECT_EQ(column_unit("inlet_flow", d).divisor, 1);
  EXPECT_EQ(column_unit("net_inflow", d).label, "net_inflow (mL/s)");
  EXPECT_EQ(column_unit("inlet_area", d).label, "inlet_area (cm^2)");
  EXPECT_EQ(column_unit("lumen_volume", d).label, "lumen_volume (mL)");
  EXPECT_EQ(column_unit("max_von_mises_wall", d).divisor, 1e4);
  EXPECT_EQ(column_unit("min_J_wall", d).label, "min_J_wall") << "no unit: as it is";
  const PlotUnits other{"kPa", "mL/min", "ms"};
  EXPECT_EQ(column_unit("outlet_pressure", other).divisor, 1e4);
  EXPECT_NEAR(column_unit("inlet_flow", other).divisor, 1.0 / 60, 1e-15);
  EXPECT_EQ(column_unit("time", other).divisor, 1e-3);
  EXPECT_EQ(column_unit("time", other).label, "time (ms)");
}

TEST(curve_plot, outlet_panels_are_in_the_units_asked) {
  const TempDir dir("plot-units");
  write_file(dir / "outlets.csv", "time,inlet_flow,inlet_pressure,inlet_area\n0,-1,13332.2,0.28\n0.5,-2,26664.4,0.3\n");
  const CsvTable table = read_csv_table(dir / "outlets.csv");
  const auto panels = outlet_panels(table);
  ASSERT_EQ(panels.size(), 3u);
  EXPECT_EQ(panels[0].x_label, "time (s)");
  EXPECT_EQ(panels[0].y_label, "flow rate (mL/s)");
  EXPECT_EQ(panels[1].y_label, "mean pressure (mmHg)");
  EXPECT_EQ(panels[2].y_label, "area (cm^2)");
  ASSERT_EQ(panels[1].curves.size(), 1u);
  EXPECT_NEAR(panels[1].curves[0].y[0], 10.0, 1e-4);
  EXPECT_NEAR(panels[1].curves[0].y[1], 20.0, 1e-4);
  EXPECT_EQ(panels[0].curves[0].y[1], -2);
  const auto in_ms = outlet_panels(table, PlotUnits{"kPa", "mL/min", "ms"});
  EXPECT_EQ(in_ms[0].x_label, "time (ms)");
  EXPECT_NEAR(in_ms[0].curves[0].x[1], 500, 1e-9);
  EXPECT_NEAR(in_ms[0].curves[0].y[1], -120, 1e-9);
  EXPECT_NEAR(in_ms[1].curves[0].y[0], 1.33322, 1e-9);
}

TEST(curve_plot, outputs_units_are_checked_naming_the_key) {
  auto units = [](const std::string& yaml) {
    return read_plot_units(ConfigNode(YAML::Load(yaml), "case.yaml", "outputs", "coarse"));
  };
  EXPECT_EQ(units("{}").pressure, "mmHg");
  const PlotUnits u = units("{units: {pressure: kPa, flow: L/min}}");
  EXPECT_EQ(u.pressure, "kPa");
  EXPECT_EQ(u.flow, "L/min");
  EXPECT_EQ(u.time, "s");
  for (const std::string bad : {"{units: {pressure: cm}}", "{units: {flow: furlongs}}", "{units: {speed: m/s}}"}) {
    try {
      units(bad);
      FAIL() << "accepted " << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "case.yaml") << bad;
      EXPECT_NE(std::string(e.what()).find("outputs.units"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace tunica::io::test
