#include "core/gmsh_session.hpp"

#include <gmsh.h>

namespace tunica::core {

GmshSession::GmshSession(const std::string& model) {
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  if (!model.empty()) gmsh::model::add(model);
}

GmshSession::~GmshSession() { gmsh::finalize(); }

}  // namespace tunica::core
