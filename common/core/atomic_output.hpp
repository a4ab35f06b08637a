// Atomic output: a file is written under a temporary name and renamed into
// place only once everything a tool writes is complete, so a make target
// exists only when it is whole and a failed run leaves no output behind.
#pragma once
#include <fstream>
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
  /// Renames every temporary to its final name, after checking each (and
  /// each file of a folder) with check_complete: a writer that did not see
  /// its disk fill up commits nothing either.
  void commit();
  const std::vector<std::string>& final_paths() const { return finals_; }

 private:
  std::vector<std::string> finals_, temps_;
  bool committed_ = false;
};

/// Writes `text` to `file` (usually an OutputSet's temporary) and checks that
/// all of it reached the file: write_error otherwise.
void write_text_file(const std::string& file, const std::string& text);
/// Closes `out` and throws write_error unless every write to it succeeded.
void close_checked(std::ofstream& out, const std::string& file);
/// InputError (exit 1) naming `file` (an OutputSet temporary by its final
/// name) and `reason`, or the system's (errno: a full disk, a file size
/// limit, no permission); the caller's OutputSet then removes the
/// temporaries, so nothing partial appears under a final name.
[[noreturn]] void write_error(const std::string& file, const std::string& reason = "");
/// write_error unless `file` (written by any library: gmsh, OpenCASCADE,
/// HDF5, VTK) can be whole: it exists, its size is below the process's file
/// size limit (ulimit -f), and its file system has room left.
void check_complete(const std::string& file);
/// The final name of an OutputSet temporary (".x.tmp.<pid>.vtp" -> "x.vtp"); other names as they are.
std::string final_name(const std::string& file);

}  // namespace tunica
