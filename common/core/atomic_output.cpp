#include "core/atomic_output.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace fs = std::filesystem;

namespace tunica {

OutputSet::~OutputSet() {
  if (committed_) return;
  // Failed run: leave nothing behind (no final names, no temporaries).
  for (const auto& t : temps_) {
    std::error_code ec;
    fs::remove_all(t, ec);
  }
}

std::string OutputSet::add(const std::string& final_path) {
  auto it = std::find(finals_.begin(), finals_.end(), final_path);
  if (it != finals_.end()) return temps_[it - finals_.begin()];
  const fs::path p(final_path);
  if (!p.parent_path().empty()) fs::create_directories(p.parent_path());
  // Same folder (atomic rename), hidden, unique per process, extension kept
  // so that writers choosing the format from it still work.
  const std::string name = "." + p.stem().string() + ".tmp." + std::to_string(::getpid()) +
                           p.extension().string();
  const std::string temp = (p.parent_path() / name).string();
  std::error_code ec;
  fs::remove_all(temp, ec);  // a stale one from a crashed run with the same pid
  finals_.push_back(final_path);
  temps_.push_back(temp);
  committed_ = false;
  return temp;
}

void OutputSet::commit() {
  // Check first, so that a missing output commits none of them.
  for (size_t i = 0; i < temps_.size(); ++i)
    if (!fs::exists(temps_[i]))
      throw std::runtime_error("output " + finals_[i] + " was never written (" + temps_[i] +
                               " missing)");
  for (size_t i = 0; i < temps_.size(); ++i) {
    // rename() replaces a file but not a non-empty folder (multi-file outputs).
    if (fs::is_directory(finals_[i])) fs::remove_all(finals_[i]);
    fs::rename(temps_[i], finals_[i]);
  }
  committed_ = true;
}

}  // namespace tunica
