// Moens-Korteweg where its assumptions hold (issue 10's wave-speed line;
// docs/verification.md "Pressure wave"): the acceptance's tube (h/R = 0.2,
// a 3 ms pulse: kR ~ 1.4) is thick and its pulse short, and its peak runs 27 %
// below c_MK, as Lame's thick wall and Korteweg-Lamb's dispersion predict.
// Here the same wall material and blood in a tube that MK describes: wall
// h/R = 0.1, 30 cm long, a long pulse (sin^2 over 40 ms, about 15 cm of
// tube: kR ~ 0.2-0.4), a small amplitude (1 mmHg: a linear wall), the
// exterior held axially (a tethered tube: the axial plane strain that MK's
// 1 - nu^2 assumes), a resistance outlet at rho c / A (the wave leaves),
// dt = 1 ms. The peak's speed between z = 5 and 25 cm is within 10 % of
// c_MK = sqrt(E h / (2 rho R (1 - nu^2))) = 406 cm/s, and below the
// tethered thick wall's long-wave speed (Lame in axial plane strain:
// 388 cm/s), which dispersion and damping only lower. Measured 370 cm/s
// (-8.8 %, -4.6 %); with dt / 2 or rho_inf 0.5: 373; with a tenth of the
// viscosity: 370; untethered: 359, against the open-ended Lame tube's 372.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "../pipeline/make_testing.hpp"
#include "../support/testing.hpp"
#include "wave_case.hpp"

namespace tunica::testing {
namespace {

TEST(LongWave, ALongPulseInATetheredTubeTravelsAtMoensKorteweg) {
  TempDir work("long-wave");
  const double R = kWaveR, h = 0.1 * kWaveR, E = kWaveE, nu = kWaveNu, rho = kWaveRho;
  const double c_mk = std::sqrt(E * h / (2 * rho * R * (1 - nu * nu)));
  WaveTube w;
  w.length = 30, w.delta = h / R, w.wall_elements = 1, w.tethered = true;
  w.outlet_resistance = rho * c_mk / (M_PI * R * R);
  w.dt = 1e-3, w.steps = 100;
  const std::string dir = work.str();
  write_file(dir + "/wave/case.yaml", wave_case(w));
  write_file(dir + "/wave/pulse.csv", pulse_table(0.04, 1333.22));
  const RunResult r = run(make(dir + "/runs", "CASE=" + dir + "/wave LEVEL=coarse all"));
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string level = dir + "/runs/wave/coarse";

  const std::vector<double> z = {5, 25};
  const StationSeries s = station_pressures(level + "/mesh.msh", level + "/solve", z);
  ASSERT_EQ(s.times.size(), size_t(w.steps) + 1);
  for (const auto& p : s.p) {
    const size_t k = size_t(std::max_element(p.begin(), p.end()) - p.begin());
    ASSERT_LT(k + 5, p.size()) << "the peak has not passed the station by the end of the run";
  }
  const double t1 = peak_time(s.times, s.p[0]), t2 = peak_time(s.times, s.p[1]);
  const double c = (z[1] - z[0]) / (t2 - t1);
  // Lame's thick tube in axial plane strain: p / u_r at the bore.
  const double a = R, b = R + h;
  const double K_w = E * (b * b - a * a) / (a * (1 + nu) * ((1 - 2 * nu) * a * a + b * b));
  const double c_long = std::sqrt(K_w * R / (2 * rho));
  std::printf("long wave: peaks at %.4f s (z = %.0f cm, %.1f dyn/cm^2) and %.4f s (z = %.0f cm, %.1f dyn/cm^2): "
              "c = %.1f cm/s; Moens-Korteweg %.1f (%+.1f %%), tethered thick wall %.1f (%+.1f %%)\n",
              t1, z[0], *std::max_element(s.p[0].begin(), s.p[0].end()), t2, z[1],
              *std::max_element(s.p[1].begin(), s.p[1].end()), c, c_mk, 100 * (c / c_mk - 1), c_long,
              100 * (c / c_long - 1));
  EXPECT_NEAR(c / c_mk, 1.0, 0.10);
  EXPECT_LT(c, c_long);
}

}  // namespace
}  // namespace tunica::testing
