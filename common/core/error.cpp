#include "core/error.hpp"

#include <cmath>
#include <cstdio>

namespace tunica {
namespace {

// "<file>: <record>: <what>", leaving out empty parts.
std::string input_message(const std::string& file, const std::string& record,
                          const std::string& what) {
  std::string s;
  for (const std::string* part : {&file, &record})
    if (!part->empty()) s += *part + ": ";
  return s + what;
}

std::string numerical_message(const std::string& step, double residual,
                              const std::string& what, const std::string& hint) {
  std::string s = step.empty() ? what : step + ": " + what;
  if (!std::isnan(residual)) {  // NaN: no meaningful residual (e.g. a failed loft)
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", residual);
    s += std::string(" (residual ") + buf + ")";
  }
  if (!hint.empty()) s += " hint: " + hint;
  return s;
}

}  // namespace

InputError::InputError(std::string file, std::string record, const std::string& what)
    : std::runtime_error(input_message(file, record, what)),
      file_(std::move(file)),
      record_(std::move(record)) {}

NumericalError::NumericalError(std::string step, double residual, const std::string& what,
                               const std::string& hint)
    : std::runtime_error(numerical_message(step, residual, what, hint)),
      step_(std::move(step)),
      residual_(residual) {}

}  // namespace tunica
