#include "geometry/vessel_surface.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "io/vtk_io.hpp"

namespace tunica::geometry {

SurfaceSettings read_surface_settings(const ConfigNode& lumen) {
  lumen.allow_only({"contour_samples", "loft", "surface_size", "elements_per_circle", "smoothing"});
  SurfaceSettings s;
  s.contour_samples = int(lumen.integer("contour_samples", s.contour_samples));
  if (s.contour_samples < 8)
    throw InputError(lumen.file(), "key " + lumen.key_path("contour_samples"),
                     "must be at least 8");
  s.loft = lumen.choice("loft", {"nurbs", "spline"}, s.loft);
  s.size = lumen.length_or_relative("surface_size", s.size);
  s.elements_per_circle = int(lumen.integer("elements_per_circle", s.elements_per_circle));
  const ConfigNode sm = lumen.child("smoothing");
  sm.allow_only({"method", "radius", "iterations"});
  s.smoothing.method = sm.choice("method", {"taubin", "laplacian", "none"}, s.smoothing.method);
  s.smoothing.iterations = int(sm.integer("iterations", s.smoothing.iterations));
  s.smoothing_radius = sm.number("radius", s.smoothing_radius);
  return s;
}

double local_radius(const std::vector<LoftBranch>& branches, const Eigen::Vector3d& x,
                    int branch) {
  double best = INFINITY, r = 0;
  for (size_t b = 0; b < branches.size(); ++b) {
    if (branch >= 0 && int(b) != branch) continue;
    for (const auto& s : branches[b].sections) {
      const double d = (x - s.centroid).norm();
      if (d < best) best = d, r = s.radius;
    }
  }
  return r;
}

namespace {

// Vertices within `factor` local radii of a junction curve, caps excluded. The
// local radius of a junction point is that of the thinner branch meeting there.
std::vector<bool> smoothing_neighbourhood(const UnitedSurface& u,
                                          const std::vector<LoftBranch>& branches, double factor) {
  const auto& pts = u.surface.points;
  std::vector<bool> movable(pts.size(), false);
  if (u.junction_vertices.empty() || factor <= 0) return movable;
  std::vector<Eigen::Vector3d> junction;
  std::vector<double> radius;
  for (int v : u.junction_vertices) {
    junction.push_back(pts[size_t(v)]);
    double r = INFINITY;
    for (size_t b = 0; b < branches.size(); ++b)
      r = std::min(r, local_radius(branches, pts[size_t(v)], int(b)));
    radius.push_back(r);
  }
  std::vector<int> nearest;
  const auto d = nearest_distances(junction, pts, &nearest);
  for (size_t i = 0; i < pts.size(); ++i) movable[i] = d[i] < factor * radius[size_t(nearest[i])];
  // Caps stay planar: their vertices (and the rims) never move.
  const auto& ids = u.surface.cell_data.at("ModelFaceID").values;
  for (size_t t = 0; t < u.surface.triangles.size(); ++t)
    if (ids[t] != 1)
      for (int v : u.surface.triangles[t]) movable[size_t(v)] = false;
  return movable;
}

}  // namespace

VesselSurface build_vessel_surface(const std::vector<data::Branch>& branches,
                                   const SurfaceSettings& settings, const std::string& brep_file) {
  VesselSurface out;
  Progress progress("sections", long(branches.size()));
  std::vector<std::vector<Section>> sections;
  for (const auto& b : branches) {
    out.branches.push_back({b.name, b.ctgr_file, prepare_sections(b, settings.contour_samples)});
    sections.push_back(out.branches.back().sections);
    progress.step();
  }
  progress.done();
  out.radius = std::make_shared<const RadiusField>(sections, kSurfaceRadiusSlope);
  LoftOptions lo;
  lo.max_size = settings.size.at(out.radius->largest());
  lo.size_at = [radius = out.radius, size = settings.size](const Vec3& x) { return size.at((*radius)(x)); };
  lo.elements_per_circle = settings.elements_per_circle;
  lo.method = settings.loft;
  lo.brep_file = brep_file;
  Progress loft("loft, union and tessellation", 1);
  out.united = loft_and_unite(out.branches, lo);
  loft.step();
  loft.done();

  Progress smoothing("smoothing near junctions", 1);
  out.smoothed = smoothing_neighbourhood(out.united, out.branches, settings.smoothing_radius);
  const auto before = out.united.surface.points;
  smooth_vertices(out.united.surface, out.smoothed, settings.smoothing);
  for (size_t i = 0; i < before.size(); ++i)
    out.max_move = std::max(out.max_move, (out.united.surface.points[i] - before[i]).norm());
  smoothing.step();
  smoothing.done();

  Progress checking("surface checks", 1);
  const SurfaceReport report = check_surface(out.united.surface);
  checking.step();
  checking.done();
  if (!report.problems().empty())
    throw NumericalError("surface check", NAN, "the united surface is " + report.problems(),
                         "try a smaller lumen.surface_size or a smaller smoothing radius");
  return out;
}

void write_vessel_surface(const VesselSurface& s, const std::string& vtp_file,
                          const std::string& faces_file) {
  data::PolyData poly = s.united.surface;
  auto& smoothed = poly.point_data["Smoothed"];
  smoothed.integer = true;
  for (bool m : s.smoothed) smoothed.values.push_back(m ? 1 : 0);
  auto& radius = poly.point_data["LocalRadius"];
  for (const auto& x : poly.points) radius.values.push_back((*s.radius)(x));
  poly.field_data["FaceNames"] = s.united.face_names;
  io::write_vtp(vtp_file, poly);

  nlohmann::json faces = nlohmann::json::array();
  for (size_t i = 0; i < s.united.face_names.size(); ++i) {
    const std::string& name = s.united.face_names[i];
    nlohmann::json f = {{"id", i + 1}, {"name", name}};
    // A cap: the first or last section of its branch.
    for (const auto& b : s.branches) {
      const bool first = name == "inlet" ? &b == &s.branches.front() : name == "inlet_" + b.name;
      const bool last = name == "outlet_" + b.name;
      if (!first && !last) continue;
      const Section& sec = first ? b.sections.front() : b.sections.back();
      const Eigen::Vector3d n = first ? -sec.normal : sec.normal;  // outward
      f["branch"] = b.name;
      f["contour_id"] = sec.contour_id;
      f["center"] = {sec.centroid.x(), sec.centroid.y(), sec.centroid.z()};
      f["normal"] = {n.x(), n.y(), n.z()};
      f["radius"] = sec.radius;
    }
    faces.push_back(f);
  }
  write_text_file(faces_file, nlohmann::json{{"faces", faces}}.dump(2) + "\n");
}

}  // namespace tunica::geometry
