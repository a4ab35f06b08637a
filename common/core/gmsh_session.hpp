// gmsh keeps its model in global state: every use opens one session, which
// finalizes on every path out (errors included), so a failed stage leaves no
// model behind for the next. Quiet: gmsh's own terminal output is off, the
// tools report progress themselves.
#pragma once
#include <string>

namespace tunica::core {

class GmshSession {
 public:
  /// Initializes gmsh; `model` non-empty adds a model of that name.
  explicit GmshSession(const std::string& model = "");
  ~GmshSession();
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;
};

}  // namespace tunica::core
