#include "solver/lumen_slice.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "fem/petsc.hpp"
#include "solver/boundary_conditions.hpp"

namespace tunica::solver {

using Eigen::Vector3d;

namespace {

// The plane's cut through tetrahedron x: its vertices (3 or 4; none if it misses).
std::vector<Vector3d> cut_polygon(const Vector3d (&x)[4], const Vector3d& point, const Vector3d& normal) {
  double d[4];
  for (int a = 0; a < 4; ++a) d[a] = (x[a] - point).dot(normal);
  std::vector<Vector3d> p;
  for (int a = 0; a < 4; ++a)
    if (d[a] == 0) p.push_back(x[a]);
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b)
      if (d[a] * d[b] < 0) p.push_back(x[a] + d[a] / (d[a] - d[b]) * (x[b] - x[a]));
  if (p.size() < 3) return {};
  // Order them around their centroid in the plane.
  Vector3d c = Vector3d::Zero();
  for (const auto& q : p) c += q;
  c /= double(p.size());
  const Vector3d e1 = (p[0] - c).normalized(), e2 = normal.cross(e1);
  std::sort(p.begin(), p.end(), [&](const Vector3d& a, const Vector3d& b) {
    return std::atan2((a - c).dot(e2), (a - c).dot(e1)) < std::atan2((b - c).dot(e2), (b - c).dot(e1));
  });
  return p;
}

double polygon_area(const std::vector<Vector3d>& p, const Vector3d& normal) {
  double a = 0;
  for (size_t k = 0; k + 2 < p.size(); ++k) a += 0.5 * (p[k + 1] - p[0]).cross(p[k + 2] - p[0]).dot(normal);
  return std::abs(a);
}

void tet_vertices(const data::TetMesh& mesh, int t, Vector3d (&x)[4]) {
  for (int a = 0; a < 4; ++a) x[a] = mesh.nodes[size_t(mesh.tets[size_t(t)][size_t(a)])];
}

bool contains(const Vector3d (&x)[4], const Vector3d& p) {
  Eigen::Matrix3d A;
  for (int a = 0; a < 3; ++a) A.col(a) = x[a + 1] - x[0];
  const Vector3d l = A.partialPivLu().solve(p - x[0]);
  const double eps = 1e-12;
  return l.minCoeff() >= -eps && l.sum() <= 1 + eps;
}

// The reference section connected to the point: its area and reach.
void reference_section(const data::TetMesh& mesh, int fluid, SlicePlane& s, const ConfigNode& node) {
  std::vector<int> cut;
  int seed = -1;
  for (size_t t = 0; t < mesh.tets.size(); ++t) {
    if (mesh.tet_region[t] != fluid) continue;
    Vector3d x[4];
    tet_vertices(mesh, int(t), x);
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& v : x) lo = std::min(lo, (v - s.point).dot(s.normal)), hi = std::max(hi, (v - s.point).dot(s.normal));
    if (lo > 0 || hi < 0) continue;
    if (seed < 0 && contains(x, s.point)) seed = int(cut.size());
    cut.push_back(int(t));
  }
  if (seed < 0)
    throw InputError(node.file(), "key " + node.key_path("point"),
                     "not in the lumen (no tetrahedron of region 'fluid' of " + mesh.file + " holds it)");
  auto face = [&](int tet, int skip) {  // the face opposite vertex `skip`, sorted
    std::array<int, 3> f;
    for (int a = 0, j = 0; a < 4; ++a)
      if (a != skip) f[size_t(j++)] = mesh.tets[size_t(tet)][size_t(a)];
    std::sort(f.begin(), f.end());
    return f;
  };
  std::map<std::array<int, 3>, std::vector<int>> by_face;  // sorted face -> indices into cut
  for (size_t i = 0; i < cut.size(); ++i)
    for (int skip = 0; skip < 4; ++skip) by_face[face(cut[i], skip)].push_back(int(i));
  std::vector<char> seen(cut.size(), 0);
  std::vector<int> stack{seed};
  seen[size_t(seed)] = 1;
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    Vector3d x[4];
    tet_vertices(mesh, cut[size_t(i)], x);
    const auto poly = cut_polygon(x, s.point, s.normal);
    s.reference_area += polygon_area(poly, s.normal);
    for (const auto& q : poly) s.reach = std::max(s.reach, (q - s.point).norm());
    for (int skip = 0; skip < 4; ++skip)
      for (int k : by_face[face(cut[size_t(i)], skip)])
        if (!seen[size_t(k)]) seen[size_t(k)] = 1, stack.push_back(k);
  }
  s.reach *= 1.5;  // room for the wall's motion, short of a neighbouring vessel
}

}  // namespace

double cut_area(const Vector3d (&x)[4], const SlicePlane& plane, double reach) {
  const auto poly = cut_polygon(x, plane.point, plane.normal);
  if (poly.empty()) return 0;
  Vector3d c = Vector3d::Zero();
  for (const auto& q : poly) c += q;
  c /= double(poly.size());
  return (c - plane.point).norm() <= reach ? polygon_area(poly, plane.normal) : 0;
}

std::vector<SlicePlane> read_slices(const ConfigNode& outputs, const data::TetMesh& mesh, int fluid) {
  std::vector<SlicePlane> slices;
  if (!outputs.defined() || !outputs.has("slices")) return slices;
  const ConfigNode all = outputs.child("slices");
  for (const std::string& name : all.keys()) {
    const ConfigNode n = all.child(name);
    n.allow_only({"point", "normal"});
    SlicePlane s;
    s.name = name;
    s.point = read_vector(n, "point");
    s.normal = read_vector(n, "normal");
    if (!(s.normal.norm() > 0)) throw InputError(n.file(), "key " + n.key_path("normal"), "must not be zero");
    s.normal.normalize();
    reference_section(mesh, fluid, s, n);
    slices.push_back(s);
  }
  return slices;
}

void write_slice_summary(const std::string& file, const std::vector<SlicePlane>& slices,
                         const std::vector<double>& times, const std::vector<std::vector<double>>& areas,
                         double window_start) {
  nlohmann::json j = nlohmann::json::object();
  for (size_t s = 0; s < slices.size(); ++s) {
    double lo = INFINITY, hi = -INFINITY, t_lo = 0, t_hi = 0, first = INFINITY;
    for (size_t k = 0; k < times.size(); ++k) {
      if (times[k] < window_start - 1e-12) continue;
      first = std::min(first, times[k]);
      const double a = areas[k][s];
      if (a < lo) lo = a, t_lo = times[k];
      if (a > hi) hi = a, t_hi = times[k];
    }
    const SlicePlane& p = slices[s];
    j[p.name] = {{"point", {p.point.x(), p.point.y(), p.point.z()}},
                 {"normal", {p.normal.x(), p.normal.y(), p.normal.z()}},
                 {"reference_area", p.reference_area},
                 {"window", {std::isfinite(first) ? first : 0.0, times.empty() ? 0.0 : times.back()}},
                 {"min_area", lo}, {"min_time", t_lo}, {"max_area", hi}, {"max_time", t_hi},
                 {"relative_change", lo > 0 ? (hi - lo) / lo : 0.0}};
  }
  OutputSet out;
  write_text_file(out.add(file), j.dump(2) + "\n");
  out.commit();
}

std::vector<double> slice_areas(const fem::PartitionedMesh& pm, const std::vector<SlicePlane>& slices, int fluid,
                                Vec u) {
  std::vector<double> local(slices.size(), 0.0), area(slices.size(), 0.0);
  if (slices.empty()) return area;
  const data::TetMesh& mesh = pm.mesh();
  const fem::GhostedRead U(u);
  for (int t : pm.local_tets()) {
    if (mesh.tet_region[size_t(t)] != fluid) continue;
    Vector3d x[4];
    for (int a = 0; a < 4; ++a) {
      const int n = mesh.tets[size_t(t)][size_t(a)];
      const PetscScalar* d = U.data() + 4 * pm.local_index(pm.velocity_node(n));
      x[a] = mesh.nodes[size_t(n)] + Vector3d(d[0], d[1], d[2]);
    }
    for (size_t k = 0; k < slices.size(); ++k) local[k] += cut_area(x, slices[k], slices[k].reach);
  }
  MPI_Allreduce(local.data(), area.data(), int(slices.size()), MPI_DOUBLE, MPI_SUM, pm.comm());
  return area;
}

}  // namespace tunica::solver
