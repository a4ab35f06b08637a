#include "core/tool.hpp"

#include <yaml-cpp/exceptions.h>

#include <iostream>

#include "core/error.hpp"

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
             const std::function<void(CLI::App&)>& declare, const std::function<void()>& run) {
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
    run();
    return kExitOk;
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return kExitBadInput;
  } catch (const NumericalError& e) {
    std::cerr << "numerical error: " << e.what() << std::endl;
    return kExitNumerical;
  } catch (const YAML::ParserException& e) {  // YAML read outside CaseConfig
    std::cerr << "error: " << e.what() << std::endl;
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << std::endl;
    return kExitInternal;
  } catch (const std::string& s) {
    const bool input = looks_like_input(s);
    std::cerr << (input ? "error: gmsh: " : "internal error: gmsh: ") << s << std::endl;
    return input ? kExitBadInput : kExitInternal;
  } catch (const char* s) {
    std::cerr << "internal error: " << s << std::endl;
    return kExitInternal;
  } catch (...) {
    std::cerr << "internal error: unknown exception" << std::endl;
    return kExitInternal;
  }
}

}  // namespace tunica
