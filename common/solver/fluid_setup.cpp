#include "solver/fluid_setup.hpp"

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "core/error.hpp"

namespace tunica::solver {

using Eigen::Vector3d;

std::vector<double> inflow_profile(const data::TetMesh& mesh, const std::vector<std::array<int, 3>>& faces) {
  // Rim: inlet nodes on any other face.
  std::set<int> inlet_nodes, rim;
  for (const auto& t : faces) inlet_nodes.insert(t.begin(), t.end());
  for (const auto& [name, tris] : mesh.faces) {
    if (&tris == &faces) continue;
    for (const auto& t : tris)
      for (int v : t)
        if (inlet_nodes.count(v)) rim.insert(v);
  }
  std::vector<int> index(mesh.nodes.size(), -1);
  int n = 0;
  for (int v : inlet_nodes)
    if (!rim.count(v)) index[size_t(v)] = n++;
  // P1 Poisson -lap w = 1, w = 0 on the rim, on the triangles.
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
  for (const auto& t : faces) {
    const Vector3d &x0 = mesh.nodes[size_t(t[0])], &x1 = mesh.nodes[size_t(t[1])], &x2 = mesh.nodes[size_t(t[2])];
    const Vector3d nrm = (x1 - x0).cross(x2 - x0);
    const double A = 0.5 * nrm.norm();
    const Vector3d e[3] = {x2 - x1, x0 - x2, x1 - x0};  // opposite edges
    const Vector3d u = nrm.normalized();
    Vector3d g[3];
    for (int a = 0; a < 3; ++a) g[a] = u.cross(e[a]) / (2 * A);  // grad N_a (up to a common sign)
    for (int a = 0; a < 3; ++a) {
      const int ia = index[size_t(t[size_t(a)])];
      if (ia < 0) continue;
      f[ia] += A / 3;
      for (int b = 0; b < 3; ++b) {
        const int ib = index[size_t(t[size_t(b)])];
        if (ib >= 0) trip.emplace_back(ia, ib, A * g[a].dot(g[b]));
      }
    }
  }
  Eigen::SparseMatrix<double> K(n, n);
  K.setFromTriplets(trip.begin(), trip.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(K);
  const Eigen::VectorXd w = n > 0 ? Eigen::VectorXd(ldlt.solve(f)) : Eigen::VectorXd();
  // The velocity is w along the face's mean normal n; an inlet that is not
  // exactly planar (the boundary layer's side ring tilts its rim triangles)
  // passes int w (n . n_t) dA through it, the projected area, exact for P1.
  const Vector3d normal = mean_normal(mesh, faces);
  double flux = 0;
  for (const auto& t : faces) {
    const Vector3d &x0 = mesh.nodes[size_t(t[0])], &x1 = mesh.nodes[size_t(t[1])], &x2 = mesh.nodes[size_t(t[2])];
    const double A = 0.5 * std::abs((x1 - x0).cross(x2 - x0).dot(normal));
    for (int v : t)
      if (index[size_t(v)] >= 0) flux += A / 3 * w[index[size_t(v)]];
  }
  std::vector<double> profile(mesh.nodes.size(), 0.0);
  if (!(flux > 0)) return profile;
  for (int v : inlet_nodes)
    if (index[size_t(v)] >= 0) profile[size_t(v)] = w[index[size_t(v)]] / flux;
  return profile;
}

fem::FluidStabilization read_stabilization(const ConfigNode& fluid) {
  fem::FluidStabilization stab;
  if (!fluid.has("stabilization")) return stab;
  const ConfigNode s = fluid.child("stabilization");
  s.allow_only({"c_t", "c_i", "c_tauc"});
  stab.c_t = s.number("c_t", 4), stab.c_i = s.number("c_i", 36), stab.c_tauc = s.number("c_tauc", 1);
  if (!(stab.c_t >= 0 && stab.c_i >= 0 && stab.c_tauc >= 0))
    throw InputError(s.file(), "key " + s.path(), "constants must be >= 0");
  return stab;
}

std::vector<OutletSpec> outlet_faces(const FluidBoundary& bc) {
  std::vector<OutletSpec> faces = bc.outlets;
  if (bc.inlet_pressure) {  // a traction inlet: a pressure face, no backflow term
    faces.emplace_back();
    faces.back().face = bc.inlet;
    faces.back().pressure = bc.inlet_value;
    faces.back().backflow = 0;
  }
  return faces;
}

nlohmann::json outlet_physics(const std::vector<OutletSpec>& faces) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& o : faces) {
    const char* type = o.type == OutletSpec::Type::kPressure     ? "pressure"
                       : o.type == OutletSpec::Type::kResistance ? "resistance"
                                                                 : "rcr";
    j[o.face] = {{"type", type}, {"backflow", o.backflow}};
  }
  return j;
}

nlohmann::json flow_physics(const FluidBoundary& bc) {
  nlohmann::json j = nlohmann::json::object();
  for (const FlowCap& cap : bc.flows)
    j[cap.face] = {{"direction", cap.sign > 0 ? "in" : "out"}, {"waveform", cap.waveform.describe()}};
  return j;
}

std::vector<std::string> measured_faces(const FluidBoundary& bc) {
  std::vector<std::string> faces{bc.inlet};
  for (const FlowCap& cap : bc.flows)
    if (cap.face != bc.inlet) faces.push_back(cap.face);
  for (const auto& o : bc.outlets) faces.push_back(o.face);
  return faces;
}

std::vector<std::set<int>> flow_cap_nodes(const data::TetMesh& mesh, const FluidBoundary& bc,
                                          const std::set<int>& moving) {
  std::vector<std::set<int>> nodes;
  for (const FlowCap& cap : bc.flows) {
    nodes.emplace_back();
    for (const auto& t : mesh.faces.at(cap.face))
      for (int v : t)
        if (!moving.count(v)) nodes.back().insert(v);
  }
  return nodes;
}

std::vector<std::set<int>> constrain_flow_caps(const data::TetMesh& mesh, const FluidBoundary& bc,
                                               fem::NodalConstraints& constraints, const std::set<int>& moving) {
  std::vector<std::set<int>> nodes = flow_cap_nodes(mesh, bc, moving);
  for (const auto& cap : nodes)
    for (int v : cap) constraints.fix(v);
  return nodes;
}

namespace {

// v = Q(t) w (-n_out) of one cap at `nodes`: its prescription index.
int prescribe_flow(UnifiedState& state, const fem::Assembler& assembler, const FlowCap& cap,
                   const std::set<int>& nodes) {
  const fem::PartitionedMesh& pm = assembler.mesh();
  const data::TetMesh& mesh = pm.mesh();
  const std::vector<double> profile = inflow_profile(mesh, mesh.faces.at(cap.face));
  Vector3d n_out = Vector3d::Zero();  // from the oriented faces
  for (const auto& f : pm.faces(cap.face)) {
    const Vector3d &x0 = mesh.nodes[size_t(f.nodes[0])], &x1 = mesh.nodes[size_t(f.nodes[1])],
                   &x2 = mesh.nodes[size_t(f.nodes[2])];
    n_out += (x1 - x0).cross(x2 - x0);
  }
  n_out.normalize();
  fem::PetscVec base = assembler.create_vector(), mask = assembler.create_vector();
  PetscScalar *b, *m;
  TUNICA_PETSC(VecGetArray(base, &b));
  TUNICA_PETSC(VecGetArray(mask, &m));
  for (size_t i = 0; i < pm.owned_nodes().size(); ++i) {
    const int node = pm.owned_nodes()[i];
    if (!nodes.count(node)) continue;
    for (int c = 0; c < 3; ++c) {
      b[4 * i + c] = -profile[size_t(node)] * n_out[c];  // unit flux along -n_out (inflow_profile)
      m[4 * i + c] = 1;
    }
  }
  TUNICA_PETSC(VecRestoreArray(base, &b));
  TUNICA_PETSC(VecRestoreArray(mask, &m));
  return state.prescribe(base, mask, [cap](double t) { return cap.into_domain(t); });
}

}  // namespace

std::vector<int> prescribe_flows(UnifiedState& state, const fem::Assembler& assembler, const FluidBoundary& bc,
                                 const std::vector<std::set<int>>& nodes) {
  std::vector<int> index;
  for (size_t k = 0; k < bc.flows.size(); ++k) index.push_back(prescribe_flow(state, assembler, bc.flows[k], nodes[k]));
  return index;
}

}  // namespace tunica::solver
