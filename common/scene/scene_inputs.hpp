// What tunica-solve hands a scene, by name: the case (its level and
// variant), the mesh and the wall's per-point inputs, the output folder.
// Each scene reads the fields it needs and refuses the ones it cannot use
// (the tool says which scene owns which option).
#pragma once
#include <string>

namespace tunica::scene {

struct SceneInputs {
  std::string case_file, level = "coarse";
  std::string variant;         ///< an entry of case.yaml's variants ("" for none)
  std::string mesh_file;       ///< mesh.msh of tunica-mesh (the regions the scene needs)
  std::string fibers_file;     ///< fibers.h5 of tunica-fiber (a goh wall; solid, fsi)
  std::string prestress_file;  ///< prestress.h5 of tunica-prestress ("" for none; solid, fsi)
  std::string out_dir;
  bool restart = false;        ///< continue from <out_dir>/checkpoint.h5 (solver/checkpoint.hpp)
  /// fluid: the rigid-wall flow of the prestress initialization (paper Sec.
  /// 2.4), the case with prestress.flow's dotted keys applied (time, inflow, ...).
  bool initialization = false;
  /// fsi: results.xdmf of the rigid-wall flow on this mesh ("" for none): the
  /// fluid's velocity and pressure at t = 0 are its last step's.
  std::string initial_flow;
};

}  // namespace tunica::scene
