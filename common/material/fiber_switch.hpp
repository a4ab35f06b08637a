// Fibres that bear no compression (the paper's Sec. 4 future work): a
// factor s(x) on a family's energy, x = I4 - 1 (Holzapfel and Ogden's
// criterion on the fibre's own stretch) or x = E (the dispersed invariant:
// the family's mean strain under its structure tensor). docs/material.md
// "Tension-only fibres".
//
// - sharp:  s = 1 for x > 0, else 0. With x = E the energy is C1 (W'(0) = 0)
//   and its tangent jumps at x = 0, which is the reference state; with x = I4
//   and kappa > 0 the energy itself jumps where I4 = 1 but E != 0.
// - smooth: s rises from 0 at x = -width to 1 at x = 0 by the quintic
//   smoothstep 6u^5 - 15u^4 + 10u^3 (u = x/width + 1), whose first and second
//   derivatives vanish at both ends: a C2 energy, the tangent continuous, and
//   the paper's law unchanged wherever the fibre is stretched.
#pragma once
#include <string>

#include "core/config.hpp"

namespace tunica::material {

struct FiberSwitch {
  enum class Criterion { kNone, kI4, kE };
  enum class Form { kSharp, kSmooth };
  Criterion criterion = Criterion::kNone;  ///< none: fibres act in compression too (the paper)
  Form form = Form::kSharp;
  double width = 0.05;  ///< of the smooth form, in units of x

  bool active() const { return criterion != Criterion::kNone; }
  /// s(x) and its first two derivatives.
  struct Value {
    double s = 1, ds = 0, d2s = 0;
  };
  Value operator()(double x) const;
  std::string describe() const;  ///< "none", "E < 0, smooth over 0.05", ...
};

/// material.wall.tension_only: absent (none) or {criterion: I4 | E,
/// form: sharp | smooth, width: > 0}; InputError naming the key otherwise.
FiberSwitch read_fiber_switch(const ConfigNode& wall);

}  // namespace tunica::material
