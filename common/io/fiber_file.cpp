#include "io/fiber_file.hpp"

#include <hdf5.h>

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "fem/quadrature.hpp"

namespace tunica::io {

namespace {

constexpr const char* kFormat = "tunica-fibers";
constexpr const char* kRule = "tet5-degree3";
constexpr int kPoints = fem::kWallQuadraturePoints;

struct H5 {  // closes an HDF5 handle on scope exit
  hid_t id;
  herr_t (*close)(hid_t);
  ~H5() {
    if (id >= 0) close(id);
  }
};

class Quiet {  // Tunica reports HDF5 failures itself
 public:
  Quiet() {
    H5Eget_auto2(H5E_DEFAULT, &f_, &d_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~Quiet() { H5Eset_auto2(H5E_DEFAULT, f_, d_); }

 private:
  H5E_auto2_t f_ = nullptr;
  void* d_ = nullptr;
};

std::string hex(std::uint64_t h) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%016" PRIx64, h);
  return buf;
}

void write_string_attribute(hid_t loc, const char* name, const std::string& value) {
  H5 type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, value.size() + 1);
  H5 space{H5Screate(H5S_SCALAR), H5Sclose};
  H5 attr{H5Acreate2(loc, name, type.id, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (attr.id < 0 || H5Awrite(attr.id, type.id, value.c_str()) < 0)
    throw std::runtime_error(std::string("HDF5: cannot write attribute ") + name);
}

void write_int_attribute(hid_t loc, const char* name, std::int64_t value) {
  H5 space{H5Screate(H5S_SCALAR), H5Sclose};
  H5 attr{H5Acreate2(loc, name, H5T_STD_I64LE, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (attr.id < 0 || H5Awrite(attr.id, H5T_NATIVE_INT64, &value) < 0)
    throw std::runtime_error(std::string("HDF5: cannot write attribute ") + name);
}

bool read_string_attribute(hid_t loc, const char* name, std::string& value) {
  if (H5Aexists(loc, name) <= 0) return false;
  H5 attr{H5Aopen(loc, name, H5P_DEFAULT), H5Aclose};
  H5 type{H5Aget_type(attr.id), H5Tclose};
  if (H5Tget_class(type.id) != H5T_STRING) return false;
  std::vector<char> buf(H5Tget_size(type.id) + 1, '\0');
  H5 mem{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(mem.id, buf.size());
  if (H5Aread(attr.id, mem.id, buf.data()) < 0) return false;
  value = buf.data();
  return true;
}

bool read_int_attribute(hid_t loc, const char* name, std::int64_t& value) {
  if (H5Aexists(loc, name) <= 0) return false;
  H5 attr{H5Aopen(loc, name, H5P_DEFAULT), H5Aclose};
  return H5Aread(attr.id, H5T_NATIVE_INT64, &value) >= 0;
}

void write_vectors(hid_t file, const char* name, const std::vector<Eigen::Vector3d>& v, std::int64_t n_tets) {
  const hsize_t dims[3] = {hsize_t(n_tets), hsize_t(kPoints), 3};
  H5 space{H5Screate_simple(3, dims, nullptr), H5Sclose};
  H5 set{H5Dcreate2(file, name, H5T_IEEE_F64LE, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
  std::vector<double> data;
  data.reserve(v.size() * 3);
  for (const auto& x : v) data.insert(data.end(), {x.x(), x.y(), x.z()});
  if (set.id < 0 || H5Dwrite(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
    throw std::runtime_error(std::string("HDF5: cannot write ") + name);
}

std::vector<Eigen::Vector3d> read_vectors(hid_t file, const std::string& path, const char* name, std::int64_t n_tets) {
  if (H5Lexists(file, name, H5P_DEFAULT) <= 0) throw InputError(path, std::string("dataset /") + (name + 1), "absent");
  H5 set{H5Dopen2(file, name, H5P_DEFAULT), H5Dclose};
  H5 space{H5Dget_space(set.id), H5Sclose};
  hsize_t dims[3] = {0, 0, 0};
  if (H5Sget_simple_extent_ndims(space.id) != 3 || H5Sget_simple_extent_dims(space.id, dims, nullptr) != 3 ||
      dims[0] != hsize_t(n_tets) || dims[1] != hsize_t(kPoints) || dims[2] != 3)
    throw InputError(path, std::string("dataset ") + name,
                     "shape must be [" + std::to_string(n_tets) + ", " + std::to_string(kPoints) + ", 3]");
  std::vector<double> data(size_t(n_tets) * kPoints * 3);
  if (!data.empty() && H5Dread(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
    throw InputError(path, std::string("dataset ") + name, "unreadable");
  std::vector<Eigen::Vector3d> v(data.size() / 3);
  for (size_t i = 0; i < v.size(); ++i) v[i] = Eigen::Vector3d(data[3 * i], data[3 * i + 1], data[3 * i + 2]);
  return v;
}

}  // namespace

MeshSignature fiber_mesh_signature(const MshMesh& mesh) {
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

void write_fiber_file(const std::string& file, const FiberField& field) {
  const std::int64_t n = field.signature.n_wall_tets;
  if (field.fibers.size() != size_t(n) * kPoints)
    throw std::invalid_argument("write_fiber_file: need " + std::to_string(kPoints) + " fibre pairs per wall tet");
  OutputSet out;
  const std::string tmp = out.add(file);
  {
    Quiet quiet;
    H5 f{H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose};
    if (f.id < 0) throw InputError(file, "", "cannot create the file");
    H5 root{H5Gopen2(f.id, "/", H5P_DEFAULT), H5Gclose};
    write_string_attribute(root.id, "format", kFormat);
    write_int_attribute(root.id, "version", 1);
    write_string_attribute(root.id, "quadrature_rule", kRule);
    write_int_attribute(root.id, "n_quadrature_points", kPoints);
    write_int_attribute(root.id, "mesh_n_nodes", field.signature.n_nodes);
    write_int_attribute(root.id, "mesh_n_wall_tets", n);
    write_string_attribute(root.id, "wall_connectivity_fnv1a64", hex(field.signature.wall_connectivity_hash));
    std::vector<Eigen::Vector3d> a(field.fibers.size()), b(field.fibers.size());
    for (size_t i = 0; i < a.size(); ++i) a[i] = field.fibers[i].a0, b[i] = field.fibers[i].b0;
    write_vectors(f.id, "/fiber_a0", a, n);
    write_vectors(f.id, "/fiber_b0", b, n);
    const std::pair<const char*, const std::vector<Eigen::Vector3d>*> extras[] = {
        {"/e_r", &field.e_r}, {"/e_c", &field.e_c}, {"/e_a", &field.e_a}, {"/quadrature_points", &field.points}};
    for (const auto& [name, v] : extras)
      if (!v->empty()) write_vectors(f.id, name, *v, n);
  }
  out.commit();
}

std::vector<material::FiberPair> read_fiber_file(const std::string& file, const MshMesh& mesh) {
  if (!std::filesystem::is_regular_file(file)) throw InputError(file, "", "fibre file not found");
  Quiet quiet;
  if (H5Fis_hdf5(file.c_str()) <= 0) throw InputError(file, "", "not an HDF5 file");
  H5 f{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (f.id < 0) throw InputError(file, "", "unreadable HDF5 file");
  H5 root{H5Gopen2(f.id, "/", H5P_DEFAULT), H5Gclose};
  std::string format, rule, hash;
  if (!read_string_attribute(root.id, "format", format) || format != kFormat)
    throw InputError(file, "attribute format", std::string("not a Tunica fibre file (expected '") + kFormat + "')");
  if (!read_string_attribute(root.id, "quadrature_rule", rule) || rule != kRule)
    throw InputError(file, "attribute quadrature_rule",
                     "fibres at the points of '" + rule + "', the solver integrates the wall with '" + kRule + "'");
  MeshSignature s;
  if (!read_int_attribute(root.id, "mesh_n_nodes", s.n_nodes) ||
      !read_int_attribute(root.id, "mesh_n_wall_tets", s.n_wall_tets) ||
      !read_string_attribute(root.id, "wall_connectivity_fnv1a64", hash))
    throw InputError(file, "attributes mesh_n_nodes, mesh_n_wall_tets, wall_connectivity_fnv1a64",
                     "the mesh signature is missing");
  s.wall_connectivity_hash = std::strtoull(hash.c_str(), nullptr, 16);
  const MeshSignature m = fiber_mesh_signature(mesh);
  if (!(s == m))
    throw InputError(file, "mesh signature",
                     "fibres written for another mesh: " + mesh.file + " has " + std::to_string(m.n_nodes) +
                         " nodes, " + std::to_string(m.n_wall_tets) + " wall tetrahedra, connectivity hash " +
                         hex(m.wall_connectivity_hash) + "; the file was written for " + std::to_string(s.n_nodes) +
                         " nodes, " + std::to_string(s.n_wall_tets) + " wall tetrahedra, hash " + hash);
  const auto a = read_vectors(f.id, file, "/fiber_a0", s.n_wall_tets);
  const auto b = read_vectors(f.id, file, "/fiber_b0", s.n_wall_tets);
  std::vector<material::FiberPair> fibers(a.size());
  for (size_t i = 0; i < a.size(); ++i) {
    for (const auto& [name, v] : {std::make_pair("fiber_a0", &a[i]), std::make_pair("fiber_b0", &b[i])})
      if (!(std::abs(v->norm() - 1.0) <= 1e-6))
        throw InputError(file, std::string("dataset ") + name + " [tet " + std::to_string(i / kPoints) + ", point " +
                                   std::to_string(i % kPoints) + "]",
                         "not a unit vector (length " + std::to_string(v->norm()) + ")");
    fibers[i] = {a[i], b[i]};
  }
  return fibers;
}

}  // namespace tunica::io
