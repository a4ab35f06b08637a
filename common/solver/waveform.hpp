// Scalar functions of time for boundary data (paper Sec. 3.2-3.3): the flow
// rate Q(t) of an inlet, the pressure P(t) of a pressure face. One type for
// every use, fluid and FSI scenes alike.
//
// case.yaml (docs/solver.md "Waveforms"); the value of a waveform key is
//   0.3 | "3.0 mL/s"                         steady (a plain number is CGS)
//   {type: steady, value: 3.0 mL/s}
//   {type: fourier, a0: 1.2, a: [0.3, 0.1], b: [0.5, 0], period: 1 s}
//       W(t) = a0 + sum_k a_k cos(2 pi k t/T) + b_k sin(2 pi k t/T)
//   {type: table, file: flow.csv, period: 1 s, interpolation: linear,
//    unit: mL/s, time_unit: s, scale: 1}
//       rows "time, value" (comma or blanks; '#' comments; one optional
//       header line), strictly increasing times, repeated with the period.
//       Without `period` the table spans one period exactly: the last row
//       closes it and must repeat the first value. With a longer `period`
//       the last row is joined to the first one of the next period.
//       Between rows: `linear` (default; keeps the table's extrema) or
//       `spline` (the periodic C2 cubic spline through the rows).
//   {type: simvascular, file: inflow.flow, period: .., interpolation: ..}
//       a SimVascular .flow table (s, cm^3/s along the face's outward
//       normal, so an inflow is negative): read as a table, negated.
//   {type: sum, of: [<waveform>, ...]}
//       the terms' sum (each any form above; one common period), e.g. an
//       inflow equal to the outlets' flows (paper Sec. 3.3).
// and a start-up ramp next to it (the paper's: 0 -> 3.0 mL/s in 0.1 s by a
// cosine, held 0.1 s, then the pulsatile waveform):
//   ramp: 0.1 s                              = {duration: 0.1 s}
//   ramp: {duration: 0.1 s, hold: 0.1 s, shape: cosine, to: 3.0 mL/s}
//       Q(t) = to r(t/duration) for t < duration, r(s) = (1 - cos(pi s))/2
//              (shape cosine, default) or s (linear);
//            = to for t < duration + hold;
//            = W(t - duration - hold) afterwards (W starts at its own t = 0).
//       `to` defaults to W(0), so the hand-over is continuous.
// Bad values: InputError naming case.yaml and the key, or the table file and
// its line. Covered by tests/solver/test_waveform.cpp.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/config.hpp"

namespace tunica::solver {

class Waveform {
 public:
  /// A steady value.
  explicit Waveform(double value = 0);
  static Waveform fourier(double a0, std::vector<double> a, std::vector<double> b, double period);
  enum class Interpolation { kLinear, kSpline };
  /// Rows (t_i, w_i) over one period (see above); `period` 0: t_last - t_first.
  /// Throws std::invalid_argument on inconsistent data (read_waveform names the line).
  static Waveform table(std::vector<double> t, std::vector<double> w, double period, Interpolation how);
  /// The sum of `terms`, which share one period or are steady
  /// (std::invalid_argument otherwise).
  static Waveform sum(std::vector<Waveform> terms);
  struct Ramp {
    double duration = 0, hold = 0;
    bool cosine = true;
    double to = 0;
    bool to_given = false;  ///< false: to = W(0)
  };
  /// `w` started by a ramp.
  static Waveform ramped(const Waveform& w, const Ramp& ramp);

  double operator()(double t) const;
  /// The period of the periodic part (0: steady).
  double period() const;
  /// Time at which the periodic part starts (the ramp's duration + hold).
  double start() const;
  /// One line for logs: "fourier (3 harmonics, period 1 s)".
  std::string describe() const;

  class Shape;

 private:
  explicit Waveform(std::shared_ptr<const Shape> s) : shape_(std::move(s)) {}
  std::shared_ptr<const Shape> shape_;  // immutable, shared by copies
};

/// The waveform at `parent.key` (any form above) with values of dimension
/// `dim`, started by the ramp at `parent.ramp_key` if given and present.
/// Table files are relative to the case file's folder.
Waveform read_waveform(const ConfigNode& parent, const std::string& key, Dimension dim,
                       const std::string& ramp_key = "");

}  // namespace tunica::solver
