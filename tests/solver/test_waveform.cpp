// Waveforms of the boundary data (common/solver/waveform.hpp) read from
// case.yaml: steady, Fourier series against its formula, tables (periodic
// linear and cubic-spline interpolation, units, scale), the paper's start-up
// ramp, and malformed input naming the file and line or key.
#include <gtest/gtest.h>

#include <cmath>

#include "../support/testing.hpp"
#include "core/error.hpp"
#include "solver/waveform.hpp"

namespace tunica::testing {
namespace {

using solver::Waveform;

// The waveform at fluid.inlet.flow of a case whose inlet is `inlet` (YAML flow map body).
Waveform inlet_flow(const TempDir& dir, const std::string& inlet) {
  const std::string file = dir / "case.yaml";
  write_file(file, "fluid:\n  inlet: {" + inlet + "}\n");
  const CaseConfig c = CaseConfig::load(file);
  return solver::read_waveform(c.section("fluid").child("inlet"), "flow", Dimension::kFlowRate, "ramp");
}

// The InputError of a bad waveform: "file|record".
std::string error_of(const TempDir& dir, const std::string& inlet) {
  try {
    inlet_flow(dir, inlet);
  } catch (const InputError& e) {
    return e.file() + "|" + e.record();
  }
  return "no error";
}

TEST(Waveform, SteadyAndUnits) {
  const TempDir dir("waveform-steady");
  EXPECT_DOUBLE_EQ(inlet_flow(dir, "flow: 0.3")(7.0), 0.3);
  EXPECT_NEAR(inlet_flow(dir, "flow: 3 mL/min")(0.0), 0.05, 1e-15);
  EXPECT_DOUBLE_EQ(inlet_flow(dir, "flow: {type: steady, value: 2.5 mL/s}")(1.0), 2.5);
}

TEST(Waveform, FourierSeriesMatchesItsFormula) {
  const TempDir dir("waveform-fourier");
  const Waveform w = inlet_flow(dir, "flow: {type: fourier, a0: 1.5, a: [0.4, -0.2], b: [0.8, 0.1], period: 0.8 s}");
  EXPECT_DOUBLE_EQ(w.period(), 0.8);
  for (double t : {0.0, 0.13, 0.4, 0.77, 2.05}) {
    const double x = 2 * M_PI * t / 0.8;
    const double expected = 1.5 + 0.4 * std::cos(x) + 0.8 * std::sin(x) - 0.2 * std::cos(2 * x) + 0.1 * std::sin(2 * x);
    EXPECT_NEAR(w(t), expected, 1e-14) << t;
  }
  // b alone: a = 0.
  EXPECT_NEAR(inlet_flow(dir, "flow: {type: fourier, a0: 1, b: [2], period: 1}")(0.25), 3.0, 1e-14);
}

TEST(Waveform, TableLinearPeriodic) {
  const TempDir dir("waveform-table");
  // One period [0, 1] closed by its last row; header and comments skipped.
  write_file(dir / "q.csv", "time, flow\n# a comment\n0, 1\n0.25, 3  # peak\n0.5, 2\n1.0, 1\n");
  const Waveform w = inlet_flow(dir, "flow: {type: table, file: q.csv}");
  EXPECT_DOUBLE_EQ(w.period(), 1.0);
  EXPECT_NEAR(w(0.125), 2.0, 1e-14);
  EXPECT_NEAR(w(0.375), 2.5, 1e-14);
  EXPECT_NEAR(w(0.75), 1.5, 1e-14);
  EXPECT_NEAR(w(3.125), 2.0, 1e-12);   // periodic
  EXPECT_NEAR(w(-0.875), 2.0, 1e-12);  // and before the first row
  // A longer period joins the last row to the next first one; units and scale.
  write_file(dir / "p.csv", "0 1\n0.5 3\n");
  const Waveform p = inlet_flow(dir, "flow: {type: table, file: p.csv, period: 1 s, unit: mL/min, time_unit: s, scale: -1}");
  EXPECT_NEAR(p(0.75), -2.0 / 60, 1e-15);
  EXPECT_NEAR(p(1.25), -2.0 / 60, 1e-15);
  // time_unit: the same table in ms with a 1000 ms period.
  write_file(dir / "ms.csv", "0 1\n500 3\n");
  EXPECT_NEAR(inlet_flow(dir, "flow: {type: table, file: ms.csv, period: 1 s, time_unit: ms}")(0.75), 2.0, 1e-14);
}

// SimVascular's .flow (issue 29): time and flow along the inlet's outward
// normal, an inflow negative (as SimVascular's demo writes it), read negated:
// the positive inflow of Tunica's convention; only flow rates; no unit keys.
TEST(Waveform, SimVascularFlowFileIsReadWithItsSign) {
  const TempDir dir("waveform-simvascular");
  write_file(dir / "inflow.flow", "0.0 -10.0\n0.2 -40.0\n0.5 -15.0\n1.0 -10.0\n");
  const Waveform w = inlet_flow(dir, "flow: {type: simvascular, file: inflow.flow}");
  const Waveform table = inlet_flow(dir, "flow: {type: table, file: inflow.flow}");
  EXPECT_NEAR(w(0.1), 25.0, 1e-13);  // between the first two rows, by hand
  for (double t = -0.3; t < 2.5; t += 0.07) EXPECT_EQ(w(t), -table(t)) << t;
  EXPECT_NE(error_of(dir, "flow: {type: simvascular, file: inflow.flow, unit: mL/s}"), "no error");
  const std::string file = dir / "case.yaml";
  write_file(file, "fluid: {p: {type: simvascular, file: inflow.flow}}\n");
  const CaseConfig c = CaseConfig::load(file);
  EXPECT_THROW(solver::read_waveform(c.section("fluid"), "p", Dimension::kPressure, ""), InputError);
}

TEST(Waveform, TableSplineInterpolatesSmoothlyAndPeriodically) {
  const TempDir dir("waveform-spline");
  // Samples of a smooth periodic function at uneven times.
  auto f = [](double t) { return 2 + std::sin(2 * M_PI * t) + 0.3 * std::cos(4 * M_PI * t); };
  std::string csv;
  std::vector<double> ts;
  for (int i = 0; i < 40; ++i) ts.push_back((i + 0.3 * std::sin(i)) / 40.0);
  ts.front() = 0;
  ts.push_back(1.0);
  for (double t : ts) {
    char row[80];
    std::snprintf(row, sizeof row, "%.17g,%.17g\n", t, f(t));
    csv += row;
  }
  write_file(dir / "s.csv", csv);
  const Waveform w = inlet_flow(dir, "flow: {type: table, file: s.csv, interpolation: spline}");
  double worst = 0;
  for (int k = 0; k <= 1000; ++k) worst = std::max(worst, std::abs(w(k / 1000.0) - f(k / 1000.0)));
  std::printf("spline through 40 samples: max error %.3e (linear would be ~%.3e)\n", worst,
              std::pow(2 * M_PI / 40, 2) / 8 * 2.2);
  EXPECT_LT(worst, 2e-4);
  // C1 across the period's end: one-sided slopes at t = 1 agree.
  const double h = 1e-6, left = (w(1.0) - w(1.0 - h)) / h, right = (w(1.0 + h) - w(1.0)) / h;
  EXPECT_NEAR(left, right, 1e-3 * std::abs(left) + 1e-4);
  for (double t : ts) EXPECT_NEAR(w(t), f(t), 1e-12);  // through the rows
}

// An inflow equal to the outlets' flows (paper Sec. 3.3): the terms' sum at
// every time, their common period; terms of other periods are refused.
TEST(Waveform, SumAddsItsTermsOfOnePeriod) {
  const TempDir dir("waveform-sum");
  write_file(dir / "a.csv", "0, 1\n0.5, 3\n1, 1\n");
  const Waveform w = inlet_flow(
      dir, "flow: {type: sum, of: [{type: table, file: a.csv}, {type: fourier, a0: 2, b: [1], period: 1 s}, 0.5 mL/s]}");
  EXPECT_DOUBLE_EQ(w.period(), 1.0);
  for (double t : {0.0, 0.1, 0.25, 0.5, 0.9, 1.3}) {
    const double s = std::fmod(t, 1.0), table = s < 0.5 ? 1 + 4 * s : 3 - 4 * (s - 0.5);
    EXPECT_NEAR(w(t), table + 2 + std::sin(2 * M_PI * t) + 0.5, 1e-13) << t;
  }
  const std::string yaml = (dir / "case.yaml");
  EXPECT_EQ(error_of(dir, "flow: {type: sum, of: [{type: table, file: a.csv}, {type: fourier, a0: 1, period: 0.8}]}"),
            yaml + "|key fluid.inlet.flow.of");
  EXPECT_EQ(error_of(dir, "flow: {type: sum, of: []}"), yaml + "|key fluid.inlet.flow.of");
  EXPECT_EQ(error_of(dir, "flow: {type: sum, of: [{type: fourier, a0: 1}]}"), yaml + "|key fluid.inlet.flow.of[0].period");
}

TEST(Waveform, PaperRampHoldThenPulsatile) {
  const TempDir dir("waveform-ramp");
  // Cosine ramp 0 -> 3.0 mL/s over 0.1 s, held 0.1 s, then a pulsatile
  // waveform that starts at 3.0 (a0 + a1 = 3): continuous hand-over.
  const Waveform w = inlet_flow(dir, "flow: {type: fourier, a0: 4, a: [-1], b: [2], period: 1 s}, "
                                     "ramp: {duration: 0.1 s, hold: 0.1 s, shape: cosine}");
  EXPECT_DOUBLE_EQ(w(0.0), 0.0);
  EXPECT_NEAR(w(0.05), 1.5, 1e-14);                               // half-way up the cosine
  EXPECT_NEAR(w(0.025), 3.0 * 0.5 * (1 - std::cos(M_PI / 4)), 1e-14);
  EXPECT_DOUBLE_EQ(w(0.1), 3.0);
  EXPECT_DOUBLE_EQ(w(0.15), 3.0);
  EXPECT_NEAR(w(0.2), 3.0, 1e-14);
  EXPECT_NEAR(w(0.45), 4 - std::cos(M_PI / 2) + 2 * std::sin(M_PI / 2), 1e-14);  // t - 0.2 = T/4
  EXPECT_DOUBLE_EQ(w.start(), 0.2);
  // An explicit target and the scalar form (= cosine over that time, no hold).
  const Waveform v = inlet_flow(dir, "flow: 2, ramp: {duration: 0.2, to: 5, shape: linear}");
  EXPECT_NEAR(v(0.1), 2.5, 1e-14);
  EXPECT_DOUBLE_EQ(v(0.3), 2.0);  // then the waveform: a jump, as asked for
  const Waveform s = inlet_flow(dir, "flow: 0.3, ramp: 0.1 s");
  EXPECT_NEAR(s(0.05), 0.15, 1e-15);
  EXPECT_DOUBLE_EQ(s(1.0), 0.3);
}

TEST(Waveform, MalformedInputNamesFileAndLine) {
  const TempDir dir("waveform-bad");
  const std::string csv = dir / "bad.csv", yaml = dir / "case.yaml";
  write_file(csv, "time,flow\n0,1\n0.5,abc\n1,1\n");
  EXPECT_EQ(error_of(dir, "flow: {type: table, file: bad.csv}"), csv + "|line 3");
  write_file(csv, "0,1\n0.5,2,7\n1,1\n");
  EXPECT_EQ(error_of(dir, "flow: {type: table, file: bad.csv}"), csv + "|line 2");
  write_file(csv, "0,1\n0.5,2\n0.5,3\n1,1\n");  // time does not increase
  EXPECT_EQ(error_of(dir, "flow: {type: table, file: bad.csv}"), csv + "|line 3");
  write_file(csv, "0,1\n\n0.5,2\n1,1.5\n");  // does not close the period
  EXPECT_EQ(error_of(dir, "flow: {type: table, file: bad.csv}"), csv + "|line 4");
  write_file(csv, "0,1\n0.5,2\n1,1\n");  // a period shorter than the table
  EXPECT_EQ(error_of(dir, "flow: {type: table, file: bad.csv, period: 0.8}"), csv + "|line 3");
  write_file(csv, "0,1\n");
  EXPECT_EQ(error_of(dir, "flow: {type: table, file: bad.csv}").substr(0, csv.size()), csv);
  EXPECT_EQ(error_of(dir, "flow: {type: table, file: missing.csv}"), (dir / "missing.csv") + "|");
  // Keys of case.yaml.
  EXPECT_EQ(error_of(dir, "flow: {type: fourier, a0: 1, a: [1, 2], b: [1], period: 1}"), yaml + "|key fluid.inlet.flow.b");
  EXPECT_EQ(error_of(dir, "flow: {type: fourier, a0: 1, period: 0}"), yaml + "|key fluid.inlet.flow.period");
  EXPECT_EQ(error_of(dir, "flow: {type: fourier, a0: 1}"), yaml + "|key fluid.inlet.flow.period");
  EXPECT_EQ(error_of(dir, "flow: {type: fourier, a0: 1 mmHg, period: 1}"), yaml + "|key fluid.inlet.flow.a0");
  EXPECT_EQ(error_of(dir, "flow: {type: sine}"), yaml + "|key fluid.inlet.flow.type");
  EXPECT_EQ(error_of(dir, "flow: 1, ramp: {duration: -0.1}"), yaml + "|key fluid.inlet.ramp.duration");
  EXPECT_EQ(error_of(dir, "flow: 1, ramp: {duration: 0.1, hold: -1}"), yaml + "|key fluid.inlet.ramp.hold");
  EXPECT_EQ(error_of(dir, "flow: 1, ramp: {duraton: 0.1}"), yaml + "|key fluid.inlet.ramp.duraton");
}

}  // namespace
}  // namespace tunica::testing
