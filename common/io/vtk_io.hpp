// VTK XML files ParaView opens: .vtp (surfaces, polylines) and .vtu
// (tetrahedral meshes), always with double-precision points.
#pragma once
#include <string>

#include "data/poly_data.hpp"

namespace tunica::io {

/// Writers produce binary-appended VTK XML. Readers throw InputError naming
/// the file when it is missing or unreadable, or holds cells other than
/// triangles / polylines (vtp) or tetrahedra (vtu).
void write_vtp(const std::string& file, const data::PolyData& poly);
data::PolyData read_vtp(const std::string& file);
void write_vtu(const std::string& file, const data::UnstructuredGrid& grid);
data::UnstructuredGrid read_vtu(const std::string& file);

}  // namespace tunica::io
