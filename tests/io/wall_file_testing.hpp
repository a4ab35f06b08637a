// Shared by the tests of the wall-quadrature files (fibers.h5,
// prestress.h5): a small mesh with a fluid and a wall region, and the
// message of the InputError a call throws.
#pragma once
#include <string>

#include "core/error.hpp"
#include "mesh/fsi_mesher.hpp"

namespace tunica::io::test {
using namespace tunica::data;  // the types these files read and write

// Fluid tet 0123, wall tets 1234 and 1245 (as in test_msh_reader.cpp, plus one).
inline mesh::FsiMesh small_mesh() {
  mesh::FsiMesh m;
  m.nodes = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}, {2, 1, 0}};
  m.tets = {{0, 1, 2, 3}, {1, 2, 3, 4}, {1, 2, 4, 5}};
  m.region = {1, 2, 2};
  m.face_names = {"inlet"};
  m.faces = {{0, 2, 1}};
  m.face_tag = {1};
  return m;
}

template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

}  // namespace tunica::io::test
