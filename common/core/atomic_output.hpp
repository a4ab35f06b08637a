// Atomic output: a file is written under a temporary name and renamed into
// place only once everything a tool writes is complete, so a make target
// exists only when it is whole and a failed run leaves no output behind.
#pragma once
#include <string>
#include <vector>

namespace tunica {

/// A group of output files committed together.
/// Usage:  OutputSet out;  auto tmp = out.add("lumen.vtp");  write(tmp);
///         ...;  out.commit();   // renames every temporary into place
/// If commit() is never reached (an exception), the destructor removes the
/// temporaries and nothing appears under the final names.
class OutputSet {
 public:
  OutputSet() = default;
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  ~OutputSet();

  /// Registers `final_path` and returns the temporary path to write to
  /// (same folder, so the rename is atomic). Creates the folder if needed.
  /// The temporary keeps the extension, so writers that dispatch on it work.
  std::string add(const std::string& final_path);
  /// Renames every temporary to its final name.
  void commit();
  const std::vector<std::string>& final_paths() const { return finals_; }

 private:
  std::vector<std::string> finals_, temps_;
  bool committed_ = false;
};

}  // namespace tunica
