#include "solver/boundary_conditions.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/error.hpp"

namespace tunica::solver {

namespace {

using Eigen::Vector3d;

std::string list(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "(none)" : s;
}


Vector3d read_axis(const ConfigNode& n) {
  const Vector3d a = read_vector(n, "axis");
  if (!(a.norm() > 0)) throw InputError(n.file(), "key " + n.key_path("axis"), "the axis must not be zero");
  return a.normalized();
}

// The plane of a face: its area centroid and unit normal (the direction of
// least spread of its triangles, so the orientation of the triangles does
// not matter). InputError if the face is not planar.
void face_plane(const ConfigNode& n, const data::TetMesh& mesh, const std::string& face, Vector3d& centroid,
                Vector3d& normal) {
  double area = 0;
  centroid.setZero();
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  for (const auto& t : mesh.faces.at(face)) {
    const Vector3d &a = mesh.nodes[size_t(t[0])], &b = mesh.nodes[size_t(t[1])], &c = mesh.nodes[size_t(t[2])];
    const double A = 0.5 * (b - a).cross(c - a).norm();
    area += A;
    centroid += A * (a + b + c) / 3.0;
  }
  centroid /= area;
  for (const auto& t : mesh.faces.at(face))
    for (int v : t) {
      const Vector3d d = mesh.nodes[size_t(v)] - centroid;
      M += d * d.transpose();
    }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(M);
  const double spread = std::sqrt(std::max(eig.eigenvalues()[2], 0.0));
  if (!(std::sqrt(std::max(eig.eigenvalues()[0], 0.0)) <= 1e-6 * spread))
    throw InputError(n.file(), "key " + n.path(),
                     "face '" + face + "' is not planar: give the axis (and origin) explicitly");
  normal = eig.eigenvectors().col(0).normalized();
}

// The face's nodes on the ray from `centroid` along radial_line (made
// normal to the axis): those within half the face's mean edge length of
// the half-plane the axis and the ray span, one or two per layer of nodes.
std::vector<int> radial_line_nodes(const ConfigNode& n, const data::TetMesh& mesh, const std::string& face,
                                   const Vector3d& centroid, const Vector3d& axis) {
  const Vector3d given = read_vector(n, "radial_line");
  const Vector3d s = given - given.dot(axis) * axis;
  if (!(s.norm() > 1e-6 * given.norm()))
    throw InputError(n.file(), "key " + n.key_path("radial_line"), "must not be parallel to the axis");
  const Vector3d e_s = s.normalized(), e_t = axis.cross(e_s);
  double edges = 0;
  std::set<int> nodes;
  const auto& tris = mesh.faces.at(face);
  for (const auto& t : tris)
    for (int a = 0; a < 3; ++a) {
      nodes.insert(t[size_t(a)]);
      edges += (mesh.nodes[size_t(t[size_t(a)])] - mesh.nodes[size_t(t[size_t((a + 1) % 3)])]).norm();
    }
  const double tol = 0.5 * edges / (3.0 * double(tris.size()));
  std::vector<int> line;
  for (int v : nodes) {
    const Vector3d d = mesh.nodes[size_t(v)] - centroid;
    if (d.dot(e_s) > 0 && std::abs(d.dot(e_t)) < tol) line.push_back(v);
  }
  if (line.empty())
    throw InputError(n.file(), "key " + n.key_path("radial_line"),
                     "no node of face '" + face + "' lies on that ray from its centroid");
  return line;
}

BoundaryCondition read_one(const ConfigNode& n, const data::TetMesh& mesh, const std::string& face) {
  BoundaryCondition bc;
  bc.face = face;
  if (!n.yaml().IsMap())
    throw InputError(n.file(), "key " + n.path(), "expected a map with a `type`, e.g. {type: fixed}");
  if (!n.has("type"))
    throw InputError(n.file(), "key " + n.key_path("type"),
                     "missing: fixed, fixed_axial, radial_only, pressure, robin or traction_free");
  const std::string type =
      n.choice("type", {"fixed", "fixed_axial", "radial_only", "pressure", "robin", "traction_free"}, "");
  Vector3d centroid, normal;
  if (type == "fixed" || type == "traction_free") {
    n.allow_only({"type"});
    bc.type = type == "fixed" ? BoundaryType::kFixed : BoundaryType::kTractionFree;
  } else if (type == "fixed_axial") {
    n.allow_only({"type", "axis", "radial_line"});
    bc.type = BoundaryType::kFixedAxial;
    if (n.has("axis")) {
      bc.axis = read_axis(n);
    } else {
      face_plane(n, mesh, face, centroid, normal);
      bc.axis = normal;
    }
    if (n.has("radial_line")) {
      if (n.has("axis")) face_plane(n, mesh, face, centroid, normal);
      bc.line_nodes = radial_line_nodes(n, mesh, face, centroid, bc.axis);
      bc.origin = centroid;
    }
  } else if (type == "radial_only") {
    n.allow_only({"type", "axis", "origin"});
    bc.type = BoundaryType::kRadialOnly;
    if (!n.has("axis") || !n.has("origin")) face_plane(n, mesh, face, centroid, normal);
    bc.axis = n.has("axis") ? read_axis(n) : normal;
    bc.origin = n.has("origin") ? read_vector(n, "origin") : centroid;
  } else if (type == "pressure") {
    n.allow_only({"type", "value", "ramp", "ramp_shape"});
    bc.type = BoundaryType::kPressure;
    if (!n.has("value")) throw InputError(n.file(), "key " + n.key_path("value"), "missing (a pressure, e.g. 120 mmHg)");
    bc.pressure = n.quantity("value", Dimension::kPressure);
    bc.ramp = n.quantity("ramp", Dimension::kTime, 0.0);
    if (!(bc.ramp >= 0)) throw InputError(n.file(), "key " + n.key_path("ramp"), "must be >= 0");
    bc.cosine_ramp = n.choice("ramp_shape", {"linear", "cosine"}, "linear") == "cosine";
  } else {
    n.allow_only({"type", "stiffness", "damping"});
    bc.type = BoundaryType::kRobin;
    bc.stiffness = n.number("stiffness", 0.0);
    bc.damping = n.number("damping", 0.0);
    if (!(bc.stiffness >= 0)) throw InputError(n.file(), "key " + n.key_path("stiffness"), "must be >= 0 (dyn/cm^3)");
    if (!(bc.damping >= 0)) throw InputError(n.file(), "key " + n.key_path("damping"), "must be >= 0 (dyn s/cm^3)");
  }
  return bc;
}

}  // namespace

// A 3-vector given as [x, y, z] (plain numbers, CGS).
Vector3d read_vector(const ConfigNode& n, const std::string& key) {
  const YAML::Node v = n.yaml()[key];
  if (!v.IsSequence() || v.size() != 3)
    throw InputError(n.file(), "key " + n.key_path(key), "expected a list of 3 numbers, e.g. [0, 0, 1]");
  Vector3d x;
  for (int i = 0; i < 3; ++i) {
    try {
      x[i] = v[i].as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(n.file(), "key " + n.key_path(key), "expected a list of 3 numbers, e.g. [0, 0, 1]");
    }
    if (!std::isfinite(x[i])) throw InputError(n.file(), "key " + n.key_path(key), "not a finite number");
  }
  return x;
}

std::vector<BoundaryCondition> read_boundary_conditions(const ConfigNode& section, const data::TetMesh& mesh) {
  std::vector<BoundaryCondition> bcs;
  if (!section.defined()) return bcs;
  if (!section.yaml().IsMap())
    throw InputError(section.file(), "key " + section.path(), "expected a map: face name -> condition");
  std::vector<std::string> faces;
  for (const auto& [name, tris] : mesh.faces) faces.push_back(name);
  for (const std::string& face : section.keys()) {
    if (!mesh.faces.count(face)) {
      const std::string near = closest_key(face, faces);
      throw InputError(section.file(), "key " + section.key_path(face),
                       "no face '" + face + "' in " + mesh.file + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                           "; its faces: " + list(faces));
    }
    bcs.push_back(read_one(section.child(face), mesh, face));
  }
  return bcs;
}

fem::NodalConstraints build_constraints(const std::vector<BoundaryCondition>& bcs, const data::TetMesh& mesh) {
  fem::NodalConstraints c(int(mesh.nodes.size()));
  for (const auto& bc : bcs) {
    std::vector<int> nodes;
    for (const auto& t : mesh.faces.at(bc.face)) nodes.insert(nodes.end(), t.begin(), t.end());
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    for (int v : nodes) {
      switch (bc.type) {
        case BoundaryType::kFixed: c.fix(v); break;
        case BoundaryType::kFixedAxial: c.constrain(v, bc.axis); break;
        case BoundaryType::kRadialOnly: {
          // Free along e_r only: constrain the axis and the circumferential direction.
          const Vector3d d = mesh.nodes[size_t(v)] - bc.origin;
          const Vector3d r = d - d.dot(bc.axis) * bc.axis;
          c.constrain(v, bc.axis);
          if (r.norm() <= 1e-12 * std::max(1.0, d.norm()))
            c.fix(v);  // on the axis: no radial direction
          else
            c.constrain(v, bc.axis.cross(r));
          break;
        }
        default: break;
      }
    }
    for (int v : bc.line_nodes) {  // fixed_axial's radial line: no circumferential motion either
      const Vector3d d = mesh.nodes[size_t(v)] - bc.origin;
      c.constrain(v, bc.axis.cross(d - d.dot(bc.axis) * bc.axis).normalized());
    }
  }
  return c;
}

FaceLoads build_face_loads(const std::vector<BoundaryCondition>& bcs) {
  FaceLoads f;
  for (const auto& bc : bcs) {
    if (bc.type == BoundaryType::kPressure)
      f.kernels.push_back(std::make_unique<fem::FollowerPressure>(bc.pressure, fem::ramp(bc.ramp, bc.cosine_ramp)));
    else if (bc.type == BoundaryType::kRobin)
      f.kernels.push_back(std::make_unique<fem::RobinSupport>(bc.stiffness, bc.damping));
    else
      continue;
    f.loads.push_back({bc.face, f.kernels.back().get()});
  }
  return f;
}

}  // namespace tunica::solver
