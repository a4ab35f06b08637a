// Errors and exit codes of every Tunica executable (architecture.md 5).
//
// Bad input     -> InputError     -> exit 1: names the file and the record.
// Numerical     -> NumericalError -> exit 2: names the step, residual and a hint.
// Anything else -> exit 3 (internal error).
#pragma once
#include <stdexcept>
#include <string>

namespace tunica {

enum ExitCode : int { kExitOk = 0, kExitBadInput = 1, kExitNumerical = 2, kExitInternal = 3 };

/// Bad input: a file the user gave is malformed or inconsistent.
/// `file` is the path, `record` locates the offending part inside it
/// ("line 12", "contour 7", "key mesh.size"), `what` says what is wrong.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string record, const std::string& what);
  const std::string& file() const { return file_; }
  const std::string& record() const { return record_; }

 private:
  std::string file_, record_;
};

/// A numerical failure: divergence, a failed loft, an inverted element.
class NumericalError : public std::runtime_error {
 public:
  NumericalError(std::string step, double residual, const std::string& what,
                 const std::string& hint = "");
  const std::string& step() const { return step_; }
  double residual() const { return residual_; }

 private:
  std::string step_;
  double residual_;
};

}  // namespace tunica
