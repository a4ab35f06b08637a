#include "io/case_input.hpp"

#include <filesystem>

#include "core/error.hpp"

namespace tunica::io {

using data::Branch;

const std::vector<std::string>& geometry_keys() {
  static const std::vector<std::string> keys = {"project",  "paths",      "segmentations",
                                                "branches", "generator", "parameters"};
  return keys;
}

std::vector<Branch> read_case_branches(const CaseConfig& config, const std::string& input_dir) {
  const ConfigNode g = config.section("geometry");
  g.allow_only(geometry_keys());
  const std::string project =
      input_dir.empty() ? config.resolve(g.text("project", ".")) : input_dir;
  if (!std::filesystem::is_directory(project))
    throw InputError(config.file(), "key geometry.project",
                     "project folder '" + project + "' does not exist");
  // The run's input/ folder always uses SimVascular's folder names.
  const bool own = input_dir.empty();
  const auto paths =
      (std::filesystem::path(project) / (own ? g.text("paths", "Paths") : "Paths")).string();
  const auto segs = (std::filesystem::path(project) /
                     (own ? g.text("segmentations", "Segmentations") : "Segmentations"))
                        .string();
  return read_project(paths, segs, g.has("branches") ? g.texts("branches") : std::vector<std::string>{});
}

}  // namespace tunica::io
