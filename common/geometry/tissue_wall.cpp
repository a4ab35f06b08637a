#include "geometry/tissue_wall.hpp"

#include <cstdlib>

#include "core/error.hpp"

namespace tunica::geometry {

double ThicknessRatio::of(const std::string& branch_name, int contour_id) const {
  if (auto b = contour.find(branch_name); b != contour.end())
    if (auto c = b->second.find(contour_id); c != b->second.end()) return c->second;
  if (auto b = branch.find(branch_name); b != branch.end()) return b->second;
  return global;
}

void ThicknessRatio::check_names(const std::vector<data::Branch>& branches,
                                 const std::string& case_file) const {
  auto find = [&](const std::string& name, const std::string& key) -> const data::Branch& {
    std::string known;
    for (const auto& b : branches) {
      if (b.name == name) return b;
      known += (known.empty() ? "" : ", ") + b.name;
    }
    throw InputError(case_file, "key " + key, "no branch named '" + name + "' (branches: " + known + ")");
  };
  for (const auto& [name, d] : branch) find(name, "wall.branches." + name);
  for (const auto& [name, ids] : contour) {
    const auto& b = find(name, "wall.contours." + name);
    for (const auto& [id, d] : ids) {
      bool found = false;
      for (const auto& c : b.contours.contours) found = found || c.id == id;
      if (!found)
        throw InputError(case_file, "key wall.contours." + name + "." + std::to_string(id),
                         "branch " + name + " has no contour with id " + std::to_string(id) + " in " + b.ctgr_file);
    }
  }
}

ThicknessRatio read_thickness_ratio(const ConfigNode& wall) {
  wall.allow_only({"delta", "branches", "contours", "layers"});  // layers: the mesher's (mesh/tissue_layers.hpp)
  auto positive = [&](const ConfigNode& node, const std::string& key) {
    const double d = node.number(key, 0.0);
    if (!(d > 0))
      throw InputError(node.file(), "key " + node.key_path(key),
                       "the thickness ratio delta must be > 0 (got " + std::to_string(d) + ")");
    return d;
  };
  ThicknessRatio t;
  if (wall.has("delta")) t.global = positive(wall, "delta");
  const ConfigNode branches = wall.child("branches");
  for (const auto& name : branches.keys()) t.branch[name] = positive(branches, name);
  const ConfigNode contours = wall.child("contours");
  for (const auto& name : contours.keys()) {
    const ConfigNode per = contours.child(name);
    for (const auto& id : per.keys()) {
      char* end = nullptr;
      const long cid = std::strtol(id.c_str(), &end, 10);
      if (id.empty() || *end != '\0')
        throw InputError(wall.file(), "key " + per.key_path(id),
                         "a contour key must be the contour's id (an integer) in the .ctgr");
      t.contour[name][int(cid)] = positive(per, id);
    }
  }
  return t;
}

std::vector<data::Branch> exterior_branches(const std::vector<data::Branch>& lumen,
                                          const ThicknessRatio& delta) {
  std::vector<data::Branch> out = lumen;
  for (auto& b : out) {
    for (auto& c : b.contours.contours) {
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (const auto& p : c.contour_points) centroid += p;
      centroid /= double(c.contour_points.size());
      const double scale = 1.0 + delta.of(b.name, c.id);
      for (auto& p : c.contour_points) p = centroid + scale * (p - centroid);
      for (size_t i = 1; i < c.control_points.size(); ++i)  // index 0 is the centre
        c.control_points[i] = centroid + scale * (c.control_points[i] - centroid);
    }
  }
  return out;
}

}  // namespace tunica::geometry
