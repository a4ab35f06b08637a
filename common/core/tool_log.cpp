#include "core/tool_log.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/progress.hpp"
#include "core/provenance.hpp"

namespace fs = std::filesystem;

namespace tunica {

long long peak_resident_bytes() {
  rusage usage{};
  if (::getrusage(RUSAGE_SELF, &usage) != 0) return 0;
  return static_cast<long long>(usage.ru_maxrss) * 1024;  // Linux: KiB
}

void record_run_log(const std::string& tool, const CLI::App& app, double seconds, size_t first_warning) {
  if (!is_first_rank()) return;
  const fs::path out = out_option(app);
  if (out.empty()) return;
  const fs::path folder = fs::is_directory(out) ? out : out.parent_path().empty() ? fs::path(".") : out.parent_path();
  // Not into a hidden folder: make's bookkeeping (tunica-config's .sections/).
  if (!fs::is_directory(folder) || fs::absolute(folder).filename().string().rfind('.', 0) == 0) return;
  const std::vector<std::string> all = logged_warnings();
  const std::vector<std::string> warnings(all.begin() + long(std::min(first_warning, all.size())), all.end());
  nlohmann::json entry = {{"seconds", std::round(seconds * 1000) / 1000},
                          {"peak_memory_mb", std::round(double(peak_resident_bytes()) / 1e5) / 10},
                          {"warnings", warnings}};
  if (!fs::is_directory(out)) entry["output"] = out.filename().string();
  merge_tool_entry(folder.string(), "tool-log.json", tool, entry);
}

}  // namespace tunica
