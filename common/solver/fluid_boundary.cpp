#include "solver/fluid_boundary.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace tunica::solver {

FluidBoundary read_fluid_boundary(const ConfigNode& fl, const data::TetMesh& mesh) {
  auto need_face = [&](const ConfigNode& n, const std::string& key, const std::string& face) {
    if (mesh.faces.count(face)) return;
    std::vector<std::string> names;
    for (const auto& [name, t] : mesh.faces) names.push_back(name);
    std::string list;
    for (const auto& n2 : names) list += (list.empty() ? "" : ", ") + n2;
    const std::string near = closest_key(face, names);
    throw InputError(n.file(), "key " + n.key_path(key),
                     "no face '" + face + "' in " + mesh.file + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                         "; its faces: " + list);
  };
  FluidBoundary b;
  if (!fl.has("inlet"))
    throw InputError(fl.file(), "key " + fl.key_path("inlet"), "missing: {face: inlet, flow: Q cm^3/s}");
  const ConfigNode inl = fl.child("inlet");
  inl.allow_only({"face", "flow", "pressure", "ramp"});
  b.inlet = inl.text("face", "inlet");
  need_face(inl, "face", b.inlet);
  if (inl.has("flow") && inl.has("pressure"))
    throw InputError(inl.file(), "key " + inl.key_path("pressure"), "give either flow or pressure, not both");
  b.inlet_pressure = inl.has("pressure");
  if (b.inlet_pressure)
    b.inlet_value = read_waveform(inl, "pressure", Dimension::kPressure, "ramp");
  else if (inl.has("flow"))
    b.inlet_value = read_waveform(inl, "flow", Dimension::kFlowRate, "ramp");
  else
    throw InputError(inl.file(), "key " + inl.key_path("flow"), "missing: the inflow Q(t) (or a pressure)");

  const ConfigNode outs = fl.child("outlets");
  b.outlets = read_outlets(outs);
  for (const auto& o : b.outlets) {
    need_face(outs, o.face, o.face);
    if (o.face == b.inlet) throw InputError(outs.file(), "key " + outs.key_path(o.face), "is the inlet face");
  }
  if (b.outlets.empty()) throw InputError(fl.file(), "key " + fl.key_path("outlets"), "missing: at least one outlet face");
  if (fl.has("walls")) {
    b.walls = fl.texts("walls");
    for (const auto& w : b.walls) need_face(fl, "walls", w);
  } else {
    for (const auto& [name, t] : mesh.faces) {
      bool other = name == b.inlet;
      for (const auto& o : b.outlets) other = other || o.face == name;
      if (!other) b.walls.push_back(name);
    }
  }
  return b;
}

}  // namespace tunica::solver
