// The SimVascular inputs of a case: which paths and contours, from where.
#pragma once
#include <string>
#include <vector>

#include "core/config.hpp"
#include "io/simvascular.hpp"

namespace tunica::io {

/// Reads the branches named by case.yaml's `geometry` section. `input_dir`
/// (when not empty) replaces the project folder: the pipeline passes the run's
/// input/ folder, where tunica-case put the generated or checked files.
std::vector<data::Branch> read_case_branches(const CaseConfig& config, const std::string& input_dir = "");

/// Valid keys of the geometry section (docs/case-format.md).
const std::vector<std::string>& geometry_keys();

}  // namespace tunica::io
