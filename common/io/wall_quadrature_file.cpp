#include "io/wall_quadrature_file.hpp"

#include <hdf5.h>

#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "fem/quadrature.hpp"
#include "io/hdf5_support.hpp"

namespace tunica::io {

using data::TetMesh;

namespace {

constexpr const char* kRule = "tet5-degree3";
constexpr int kPoints = fem::kWallQuadraturePoints;



std::string hex(std::uint64_t h) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%016" PRIx64, h);
  return buf;
}

void write_string_attribute(hid_t loc, const char* name, const std::string& value) {
  H5Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, value.size() + 1);
  H5Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  H5Handle attr{H5Acreate2(loc, name, type.id, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (attr.id < 0 || H5Awrite(attr.id, type.id, value.c_str()) < 0)
    throw std::runtime_error(std::string("HDF5: cannot write attribute ") + name);
}

void write_int_attribute(hid_t loc, const char* name, std::int64_t value) {
  H5Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  H5Handle attr{H5Acreate2(loc, name, H5T_STD_I64LE, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (attr.id < 0 || H5Awrite(attr.id, H5T_NATIVE_INT64, &value) < 0)
    throw std::runtime_error(std::string("HDF5: cannot write attribute ") + name);
}

bool read_string_attribute(hid_t loc, const char* name, std::string& value) {
  if (H5Aexists(loc, name) <= 0) return false;
  H5Handle attr{H5Aopen(loc, name, H5P_DEFAULT), H5Aclose};
  H5Handle type{H5Aget_type(attr.id), H5Tclose};
  // A header string of a megabyte is a corrupt file, not a format name.
  if (H5Tget_class(type.id) != H5T_STRING || H5Tget_size(type.id) > (1u << 20)) return false;
  std::vector<char> buf(H5Tget_size(type.id) + 1, '\0');
  H5Handle mem{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(mem.id, buf.size());
  if (H5Aread(attr.id, mem.id, buf.data()) < 0) return false;
  value = buf.data();
  return true;
}

bool read_int_attribute(hid_t loc, const char* name, std::int64_t& value) {
  if (H5Aexists(loc, name) <= 0) return false;
  H5Handle attr{H5Aopen(loc, name, H5P_DEFAULT), H5Aclose};
  return H5Aread(attr.id, H5T_NATIVE_INT64, &value) >= 0;
}

}  // namespace

MeshSignature wall_mesh_signature(const TetMesh& mesh) {
  const int wall = mesh.region_index("wall");
  if (wall < 0) throw InputError(mesh.file, "", "no physical volume 'wall' (fibres live on the wall)");
  MeshSignature s;
  s.n_nodes = std::int64_t(mesh.n_original_nodes);
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a offset basis
  for (size_t e = 0; e < mesh.tets.size(); ++e) {
    if (mesh.tet_region[e] != wall) continue;
    ++s.n_wall_tets;
    for (int v : mesh.tets[e]) {
      const std::int64_t id = mesh.original_node[size_t(v)];
      for (int b = 0; b < 8; ++b) {  // little-endian bytes
        h ^= std::uint64_t(id >> (8 * b)) & 0xffu;
        h *= 1099511628211ull;  // FNV prime
      }
    }
  }
  s.wall_connectivity_hash = h;
  return s;
}

void write_wall_quadrature_file(const std::string& file, const std::string& format, const MeshSignature& signature,
                                const std::vector<WallDataset>& datasets) {
  const std::int64_t n = signature.n_wall_tets;
  for (const WallDataset& d : datasets)
    if (d.values.size() != size_t(n) * kPoints * size_t(d.components))
      throw std::invalid_argument("write_wall_quadrature_file: " + d.name + " needs " + std::to_string(d.components) +
                                  " values at each of " + std::to_string(kPoints) + " points of " + std::to_string(n) +
                                  " wall tetrahedra");
  OutputSet out;
  const std::string tmp = out.add(file);
  {
    QuietHdf5 quiet;
    H5Handle f{H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose};
    if (f.id < 0) throw InputError(file, "", "cannot create the file");
    H5Handle root{H5Gopen2(f.id, "/", H5P_DEFAULT), H5Gclose};
    write_string_attribute(root.id, "format", format);
    write_int_attribute(root.id, "version", 1);
    write_string_attribute(root.id, "quadrature_rule", kRule);
    write_int_attribute(root.id, "n_quadrature_points", kPoints);
    write_int_attribute(root.id, "mesh_n_nodes", signature.n_nodes);
    write_int_attribute(root.id, "mesh_n_wall_tets", n);
    write_string_attribute(root.id, "wall_connectivity_fnv1a64", hex(signature.wall_connectivity_hash));
    for (const WallDataset& d : datasets) {
      const hsize_t dims[3] = {hsize_t(n), hsize_t(kPoints), hsize_t(d.components)};
      H5Handle space{H5Screate_simple(3, dims, nullptr), H5Sclose};
      const UntimedDatasetPlist dcpl;
      H5Handle set{H5Dcreate2(f.id, d.name.c_str(), H5T_IEEE_F64LE, space.id, H5P_DEFAULT, dcpl.id, H5P_DEFAULT),
             H5Dclose};
      if (set.id < 0 || H5Dwrite(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, d.values.data()) < 0)
        throw std::runtime_error("HDF5: cannot write " + d.name);
    }
  }
  out.commit();
}

WallQuadratureFile::WallQuadratureFile(const std::string& file, const std::string& format, const std::string& noun,
                                       const TetMesh& mesh)
    : file_(file) {
  if (!std::filesystem::is_regular_file(file)) throw InputError(file, "", noun + " file not found");
  QuietHdf5 quiet;
  if (H5Fis_hdf5(file.c_str()) <= 0) throw InputError(file, "", "not an HDF5 file");
  H5Handle f{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (f.id < 0) throw InputError(file, "", "unreadable HDF5 file");
  H5Handle root{H5Gopen2(f.id, "/", H5P_DEFAULT), H5Gclose};
  std::string found, rule, hash;
  if (!read_string_attribute(root.id, "format", found) || found != format)
    throw InputError(file, "attribute format", "not a Tunica " + noun + " file (expected '" + format + "')");
  if (!read_string_attribute(root.id, "quadrature_rule", rule) || rule != kRule)
    throw InputError(file, "attribute quadrature_rule",
                     noun + " file at the points of '" + rule + "', the solver integrates the wall with '" + kRule + "'");
  MeshSignature s;
  if (!read_int_attribute(root.id, "mesh_n_nodes", s.n_nodes) ||
      !read_int_attribute(root.id, "mesh_n_wall_tets", s.n_wall_tets) ||
      !read_string_attribute(root.id, "wall_connectivity_fnv1a64", hash))
    throw InputError(file, "attributes mesh_n_nodes, mesh_n_wall_tets, wall_connectivity_fnv1a64",
                     "the mesh signature is missing");
  s.wall_connectivity_hash = std::strtoull(hash.c_str(), nullptr, 16);
  const MeshSignature m = wall_mesh_signature(mesh);
  if (!(s == m))
    throw InputError(file, "mesh signature",
                     noun + " file written for another mesh: " + mesh.file + " has " + std::to_string(m.n_nodes) +
                         " nodes, " + std::to_string(m.n_wall_tets) + " wall tetrahedra, connectivity hash " +
                         hex(m.wall_connectivity_hash) + "; the file was written for " + std::to_string(s.n_nodes) +
                         " nodes, " + std::to_string(s.n_wall_tets) + " wall tetrahedra, hash " + hash);
  n_wall_tets_ = s.n_wall_tets;
  handle_ = f.id;
  f.id = -1;  // kept open until the destructor
}

WallQuadratureFile::~WallQuadratureFile() {
  if (handle_ >= 0) H5Fclose(hid_t(handle_));
}

bool WallQuadratureFile::has(const std::string& name) const {
  QuietHdf5 quiet;
  return H5Lexists(hid_t(handle_), name.c_str(), H5P_DEFAULT) > 0;
}

std::vector<double> WallQuadratureFile::read(const std::string& name, int components) const {
  QuietHdf5 quiet;
  const hid_t file = hid_t(handle_);
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0) throw InputError(file_, "dataset " + name, "absent");
  H5Handle set{H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose};
  H5Handle space{H5Dget_space(set.id), H5Sclose};
  hsize_t dims[3] = {0, 0, 0};
  if (H5Sget_simple_extent_ndims(space.id) != 3 || H5Sget_simple_extent_dims(space.id, dims, nullptr) != 3 ||
      dims[0] != hsize_t(n_wall_tets_) || dims[1] != hsize_t(kPoints) || dims[2] != hsize_t(components))
    throw InputError(file_, "dataset " + name,
                     "shape must be [" + std::to_string(n_wall_tets_) + ", " + std::to_string(kPoints) + ", " +
                         std::to_string(components) + "]");
  std::vector<double> data(size_t(n_wall_tets_) * kPoints * size_t(components));
  if (!data.empty() && H5Dread(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
    throw InputError(file_, "dataset " + name, "unreadable");
  return data;
}

}  // namespace tunica::io
