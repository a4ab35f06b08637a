#include "core/tool.hpp"

#include <yaml-cpp/exceptions.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/provenance.hpp"
#include "core/tool_log.hpp"

namespace tunica {

const char* version() { return TUNICA_VERSION; }

namespace {

// gmsh throws plain strings; some of them are about the user's file.
bool looks_like_input(const std::string& s) {
  for (const char* p : {"No such file", "Could not open", "Unable to open", "does not exist",
                        "Unknown file", "Cannot open"})
    if (s.find(p) != std::string::npos) return true;
  return false;
}

}  // namespace

int run_tool(const std::string& name, const std::string& description, int argc, char** argv,
             const std::function<void(CLI::App&)>& declare, const std::function<void()>& run,
             const std::function<void()>& before_error) {
  auto report = [&] {
    if (before_error) before_error();
  };
  CLI::App app{description, name};
  app.set_version_flag("--version", name + " " + version());
  app.option_defaults()->always_capture_default();  // --help shows every default
  declare(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help / --version end here with code 0; a bad command line is bad input.
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  }
  try {
    const auto start = std::chrono::steady_clock::now();
    const size_t first_warning = logged_warnings().size();
    run();
    try {
      record_provenance(name, app);
      record_run_log(name, app, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                     first_warning);
    } catch (const std::exception& e) {  // the outputs are whole; only their record is missing
      std::cerr << "warning: " << name << ": provenance.json or tool-log.json not written: " << e.what() << std::endl;
    }
    return kExitOk;
  } catch (const InputError& e) {
    report();
    std::cerr << "error: " << e.what() << std::endl;
    return kExitBadInput;
  } catch (const NumericalError& e) {
    report();
    std::cerr << "numerical error: " << e.what() << std::endl;
    return kExitNumerical;
  } catch (const std::filesystem::filesystem_error& e) {  // a folder that cannot be made or read: the user's
    report();
    std::cerr << "error: " << e.what() << std::endl;
    return kExitBadInput;
  } catch (const YAML::ParserException& e) {  // YAML read outside CaseConfig
    report();
    std::cerr << "error: " << e.what() << std::endl;
    return kExitBadInput;
  } catch (const std::exception& e) {
    report();
    std::cerr << "internal error: " << e.what() << std::endl;
    return kExitInternal;
  } catch (const std::string& s) {
    report();
    const bool input = looks_like_input(s);
    std::cerr << (input ? "error: gmsh: " : "internal error: gmsh: ") << s << std::endl;
    return input ? kExitBadInput : kExitInternal;
  } catch (const char* s) {
    report();
    std::cerr << "internal error: " << s << std::endl;
    return kExitInternal;
  } catch (...) {
    report();
    std::cerr << "internal error: unknown exception" << std::endl;
    return kExitInternal;
  }
}

namespace {

bool is_number(const char* s) {
  char* end = nullptr;
  std::strtod(s, &end);
  return end && end != s && *end == '\0';
}

}  // namespace

std::vector<char*> without_petsc_options(int argc, char** argv) {
  std::vector<char*> keep{argv[0]};
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    const bool petsc = a[0] == '-' && a[1] != '-' && std::strcmp(a, "-h") != 0 && !is_number(a);
    if (!petsc) {
      keep.push_back(argv[i]);
      continue;
    }
    if (i + 1 < argc && (argv[i + 1][0] != '-' || is_number(argv[i + 1]))) ++i;  // its value
  }
  return keep;
}

}  // namespace tunica
