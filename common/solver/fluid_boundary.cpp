#include "solver/fluid_boundary.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/error.hpp"
#include "core/progress.hpp"

namespace tunica::solver {

using Eigen::Vector3d;

Vector3d mean_normal(const data::TetMesh& mesh, const std::vector<std::array<int, 3>>& tris) {
  Vector3d n = Vector3d::Zero();
  for (const auto& t : tris) {
    const Vector3d a = (mesh.nodes[size_t(t[1])] - mesh.nodes[size_t(t[0])])
                           .cross(mesh.nodes[size_t(t[2])] - mesh.nodes[size_t(t[0])]);
    n += n.dot(a) < 0 ? Vector3d(-a) : a;
  }
  return n.normalized();
}

double face_flatness(const data::TetMesh& mesh, const std::string& face) {
  const auto& tris = mesh.faces.at(face);
  Vector3d centroid = Vector3d::Zero();
  double area = 0;
  for (const auto& t : tris) {
    const Vector3d &x0 = mesh.nodes[size_t(t[0])], &x1 = mesh.nodes[size_t(t[1])], &x2 = mesh.nodes[size_t(t[2])];
    const double a = 0.5 * (x1 - x0).cross(x2 - x0).norm();
    area += a;
    centroid += a * (x0 + x1 + x2) / 3;
  }
  if (!(area > 0)) return 0;
  centroid /= area;
  const Vector3d normal = mean_normal(mesh, tris);
  double off = 0;
  for (const auto& t : tris)
    for (int v : t) off = std::max(off, std::abs((mesh.nodes[size_t(v)] - centroid).dot(normal)));
  return off / std::sqrt(area / M_PI);
}

namespace {

// A cap lies in a plane (the mesher's caps to ~1e-2 of their radius, the
// boundary layer's rim ring included) and bounds the fluid region.
constexpr double kCapFlatness = 0.05;

class FaceChecks {
 public:
  explicit FaceChecks(const data::TetMesh& mesh) : mesh_(mesh) {}

  // InputError naming `key` of `n` unless `face` is a face of the mesh.
  void exists(const ConfigNode& n, const std::string& key, const std::string& face) const {
    if (mesh_.faces.count(face)) return;
    std::vector<std::string> names;
    std::string list;
    for (const auto& [name, t] : mesh_.faces) names.push_back(name), list += (list.empty() ? "" : ", ") + name;
    const std::string near = closest_key(face, names);
    throw InputError(n.file(), "key " + n.key_path(key),
                     "no face '" + face + "' in " + mesh_.file + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                         "; its faces: " + list);
  }
  // ... and that no other key has named it already.
  void once(const ConfigNode& n, const std::string& key, const std::string& face) {
    exists(n, key, face);
    const auto [it, fresh] = named_.emplace(face, n.key_path(key));
    if (!fresh) throw InputError(n.file(), "key " + n.key_path(key), "face '" + face + "' is already " + it->second);
  }
  // ... and that it is a cap of the fluid region.
  void cap(const ConfigNode& n, const std::string& key, const std::string& face) const {
    const double flat = face_flatness(mesh_, face);
    char why[200] = "";
    if (flat > kCapFlatness)
      std::snprintf(why, sizeof why, "its nodes lie up to %.3g equivalent radii off its mean plane", flat);
    else if (!bounds_fluid(face))
      std::snprintf(why, sizeof why, "it is not a face of the region 'fluid'");
    if (*why)
      throw InputError(n.file(), "key " + n.key_path(key),
                       "face '" + face + "' is not a cap (" + why + "): a flow is prescribed on a planar end of the lumen");
  }

 private:
  bool bounds_fluid(const std::string& face) const {
    if (fluid_node_.empty()) {
      fluid_node_.assign(mesh_.nodes.size(), 0);
      const int fluid = mesh_.region_index("fluid");
      for (size_t t = 0; t < mesh_.tets.size(); ++t)
        if (mesh_.tet_region[t] == fluid)
          for (int v : mesh_.tets[t]) fluid_node_[size_t(v)] = 1;
    }
    for (const auto& t : mesh_.faces.at(face))
      for (int v : t)
        if (!fluid_node_[size_t(v)]) return false;
    return true;
  }

  const data::TetMesh& mesh_;
  std::map<std::string, std::string> named_;  // face -> the key that named it
  mutable std::vector<char> fluid_node_;
};

FlowCap read_flow_cap(const ConfigNode& c, const std::string& face) {
  c.allow_only({"flow", "outflow", "ramp"});
  if (c.has("flow") == c.has("outflow"))
    throw InputError(c.file(), "key " + c.key_path("flow"),
                     "give either flow (into the domain) or outflow (out of it), and not both");
  FlowCap cap;
  cap.face = face;
  cap.sign = c.has("flow") ? 1 : -1;
  cap.waveform = read_waveform(c, c.has("flow") ? "flow" : "outflow", Dimension::kFlowRate, "ramp");
  return cap;
}

// The flows' mean over the longest period (steady: their values): a
// warning when the prescribed caps take out more than they bring in, which
// the free outlets must then supply as backflow.
void warn_on_net_outflow(const FluidBoundary& b) {
  double period = 0, start = 0;
  for (const auto& f : b.flows) period = std::max(period, f.waveform.period()), start = std::max(start, f.waveform.start());
  const int samples = period > 0 ? 1000 : 1;
  double net = 0;
  for (int k = 0; k < samples; ++k) {
    const double t = start + period * (k + 0.5) / samples;
    for (const auto& f : b.flows) net += f.into_domain(t) / samples;
  }
  if (b.flows.size() > 1 && net < 0 && !b.inlet_pressure) {
    char msg[200];
    std::snprintf(msg, sizeof msg, "%.4g cm^3/s", -net);
    log_warning(std::string("the prescribed flows take out ") + msg +
             " more than they bring in (mean over a period): the outlets must supply it as backflow");
  }
}

}  // namespace

FluidBoundary read_fluid_boundary(const ConfigNode& fl, const data::TetMesh& mesh) {
  FaceChecks check(mesh);
  FluidBoundary b;
  if (!fl.has("inlet"))
    throw InputError(fl.file(), "key " + fl.key_path("inlet"), "missing: {face: inlet, flow: Q cm^3/s}");
  const ConfigNode inl = fl.child("inlet");
  inl.allow_only({"face", "flow", "pressure", "ramp"});
  b.inlet = inl.text("face", "inlet");
  check.once(inl, "face", b.inlet);
  if (inl.has("flow") && inl.has("pressure"))
    throw InputError(inl.file(), "key " + inl.key_path("pressure"), "give either flow or pressure, not both");
  b.inlet_pressure = inl.has("pressure");
  if (b.inlet_pressure)
    b.inlet_value = read_waveform(inl, "pressure", Dimension::kPressure, "ramp");
  else if (inl.has("flow"))
    b.inlet_value = read_waveform(inl, "flow", Dimension::kFlowRate, "ramp");
  else
    throw InputError(inl.file(), "key " + inl.key_path("flow"), "missing: the inflow Q(t) (or a pressure)");
  if (!b.inlet_pressure) {
    check.cap(inl, "face", b.inlet);
    b.flows.push_back({b.inlet, b.inlet_value, 1});
  }

  const ConfigNode flows = fl.child("flows");
  for (const std::string& face : flows.keys()) {
    check.once(flows, face, face);
    check.cap(flows, face, face);
    b.flows.push_back(read_flow_cap(flows.child(face), face));
  }

  const ConfigNode outs = fl.child("outlets");
  b.outlets = read_outlets(outs);
  for (const auto& o : b.outlets) check.once(outs, o.face, o.face);
  if (b.outlets.empty() && !b.inlet_pressure)
    throw InputError(fl.file(), "key " + fl.key_path("outlets"),
                     "missing: at least one outlet (pressure, resistance or RCR); with a flow on every cap the "
                     "pressure is fixed only up to a constant and the flows would have to balance exactly");
  if (fl.has("walls")) {
    b.walls = fl.texts("walls");
    for (const auto& w : b.walls) check.once(fl, "walls", w);
  } else {
    for (const auto& [name, t] : mesh.faces) {
      bool other = name == b.inlet;
      for (const auto& f : b.flows) other = other || f.face == name;
      for (const auto& o : b.outlets) other = other || o.face == name;
      if (!other) b.walls.push_back(name);
    }
  }
  warn_on_net_outflow(b);
  return b;
}

}  // namespace tunica::solver
