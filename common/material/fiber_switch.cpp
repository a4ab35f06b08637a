#include "material/fiber_switch.hpp"

#include <sstream>

#include "core/error.hpp"

namespace tunica::material {

FiberSwitch::Value FiberSwitch::operator()(double x) const {
  if (criterion == Criterion::kNone) return {};
  if (form == Form::kSharp) return x > 0 ? Value{} : Value{0, 0, 0};
  if (x >= 0) return {};
  if (x <= -width) return {0, 0, 0};
  const double u = x / width + 1.0;
  const double u2 = u * u;
  return {u2 * u * (10.0 - 15.0 * u + 6.0 * u2), 30.0 * u2 * (1.0 - u) * (1.0 - u) / width,
          60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / (width * width)};
}

std::string FiberSwitch::describe() const {
  if (criterion == Criterion::kNone) return "none (fibres in tension and compression)";
  std::ostringstream s;
  s << (criterion == Criterion::kI4 ? "I4 < 1" : "E < 0");
  if (form == Form::kSharp)
    s << ", sharp";
  else
    s << ", smooth over " << width;
  return s.str();
}

FiberSwitch read_fiber_switch(const ConfigNode& wall) {
  FiberSwitch sw;
  if (!wall.has("tension_only")) return sw;
  const ConfigNode t = wall.child("tension_only");
  if (!t.yaml().IsMap())
    throw InputError(t.file(), "key " + wall.key_path("tension_only"),
                     "expected a map {criterion: I4 | E, form: sharp | smooth, width: ..}");
  t.text("criterion");  // required: missing is named as such
  t.allow_only({"criterion", "form", "width"});
  sw.criterion = t.choice("criterion", {"I4", "E"}, "") == "I4" ? FiberSwitch::Criterion::kI4
                                                                 : FiberSwitch::Criterion::kE;
  sw.form = t.choice("form", {"sharp", "smooth"}, "sharp") == "smooth" ? FiberSwitch::Form::kSmooth
                                                                       : FiberSwitch::Form::kSharp;
  sw.width = checked(t, "width", t.number("width", sw.width), kPositive);
  if (t.has("width") && sw.form == FiberSwitch::Form::kSharp)
    throw InputError(t.file(), "key " + t.key_path("width"), "width is unused by the sharp form: remove it or use form: smooth");
  return sw;
}

}  // namespace tunica::material
