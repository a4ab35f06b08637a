// The frame every executable runs in: CLI11 options (--help lists each with
// unit and default, --version), --case and --level, and the translation of
// exceptions into exit codes and one clear message (architecture.md 5).
#pragma once
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace tunica {

/// Version string of the project (from CMake).
const char* version();

/// Runs a tool: builds the CLI11 app named `name` with `description`, lets
/// `declare` add options, parses, then calls `run`. Returns the exit code:
/// 0, 1 (InputError, CLI parse error), 2 (NumericalError), 3 (other).
/// `before_error`, if given, runs before an error of `run` is printed (an
/// MPI tool's: fem/rank_failure.hpp).
int run_tool(const std::string& name, const std::string& description, int argc, char** argv,
             const std::function<void(CLI::App&)>& declare, const std::function<void()>& run,
             const std::function<void()>& before_error = {});

/// argv without the single-dash options and their values (-ksp_type gmres,
/// -options_file f), which go to PETSc: what CLI11 parses in tools that
/// pass the rest to PetscInitialize. -h stays (CLI11's help).
std::vector<char*> without_petsc_options(int argc, char** argv);

}  // namespace tunica
