#include "mesh/gmsh_generate.hpp"

#include <gmsh.h>

#include <string>
#include <vector>

namespace tunica::mesh {

void generate_mesh(int dim) {
  double abort_on_error = 2;
  gmsh::option::getNumber("General.AbortOnError", abort_on_error);
  gmsh::option::setNumber("General.AbortOnError", 0);
  gmsh::logger::start();
  std::string error;
  try {
    gmsh::model::mesh::generate(dim);
  } catch (const std::string& e) {
    error = e;
  }
  std::vector<std::string> log;
  gmsh::logger::get(log);
  gmsh::logger::stop();
  gmsh::option::setNumber("General.AbortOnError", abort_on_error);
  for (const auto& line : log)
    if (error.empty() && line.rfind("Error", 0) == 0) error = line.substr(line.find(':') + 1);
  if (!error.empty()) {
    const auto first = error.find_first_not_of(' ');
    throw first == std::string::npos ? error : error.substr(first);
  }
}

}  // namespace tunica::mesh
