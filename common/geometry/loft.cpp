#include "geometry/loft.hpp"

#include <gmsh.h>

#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "core/gmsh_session.hpp"
#include "geometry/bspline.hpp"
#include "geometry/surface_ops.hpp"

namespace tunica::geometry {
namespace occ = gmsh::model::occ;

namespace {

double perimeter(const Section& s) {
  double p = 0;
  for (size_t i = 0; i < s.points.size(); ++i)
    p += (s.points[(i + 1) % s.points.size()] - s.points[i]).norm();
  return p;
}

}  // namespace

// gmsh's default knots for a periodic B-spline have end multiplicity degree-1
// (only C1 at the seam); we pass the uniform periodic knot vector (all
// multiplicities 1) so OpenCASCADE holds exactly our C2 curve.
int add_periodic_bspline(const std::vector<int>& pole_tags, int degree) {
  const size_t n = pole_tags.size() - 1;  // distinct poles; last tag repeats the first
  std::vector<double> knots(n + 1);
  for (size_t i = 0; i <= n; ++i) knots[i] = double(i) / double(n);
  return occ::addBSpline(pole_tags, -1, degree, std::vector<double>(n + 1, 1.0), knots,
                         std::vector<int>(n + 1, 1));
}

namespace {

// Skinning (Piegl & Tiller, The NURBS Book, sec. 10.3): the compatible section
// curves share the u knots, so the surface interpolates, for every pole index,
// the poles of the sections along v. "nurbs": centripetal parameters averaged
// over the pole columns, degree `v_degree` (2, as SimVascular's NURBS loft)
// with end derivatives from the data (two sections: a ruled surface).
// "spline": SimVascular's spline loft, the Catmull-Rom cubic on the section
// index. Interpolation is linear in the data, so interpolating the section
// poles interpolates the section curves. The surface, closed by the two planar
// end caps, bounds the branch solid.
int loft_branch(const LoftBranch& b, const std::string& method, int v_degree) {
  const size_t K = b.sections.size();
  std::vector<PeriodicBSpline> curves;
  for (const auto& s : b.sections) curves.push_back(interpolate_periodic(s.points));
  const size_t n = curves[0].poles.size();
  std::vector<double> v(K, 0.0);
  for (size_t i = 0; i < n; ++i) {
    std::vector<double> chord(K, 0.0);
    for (size_t k = 1; k < K; ++k)
      chord[k] = chord[k - 1] + std::sqrt((b.sections[k].points[i] - b.sections[k - 1].points[i]).norm());
    for (size_t k = 1; k < K; ++k) v[k] += chord[k] / chord[K - 1] / double(n);
  }
  v[K - 1] = 1.0;
  const bool spline = method == "spline";
  const int q = spline ? 3 : std::min<int>(v_degree, int(K) - 1);
  const bool ends = !spline && K > 2;
  const auto knots = spline || ends ? std::vector<double>() : averaged_knots(v, q);
  auto across = [&](const std::vector<Vec3>& column) {
    if (spline) return interpolate_catmull_rom(column);
    return ends ? interpolate_with_end_derivatives(column, v, q)
                : interpolate_clamped(column, v, knots, q);
  };
  const size_t poles_v = spline ? 2 * K : ends ? K + 2 : K;
  // gmsh 4.8 takes a net with as many poles along v as along u (closing pole
  // included) for periodic in v too: one inserted knot (same surface) avoids it.
  const bool square = poles_v == n + 1;
  const double extra_knot = spline ? (double(K / 2) - 0.75) / double(K - 1)
                                   : 0.75 * v[K / 2 - 1] + 0.25 * v[K / 2];
  const size_t J = poles_v + (square ? 1 : 0);
  std::vector<std::vector<int>> tags(J, std::vector<int>(n));  // tags[j][i]: pole j along v, i along u
  std::vector<double> net_knots;
  for (size_t i = 0; i < n; ++i) {
    std::vector<Vec3> column;
    for (const auto& c : curves) column.push_back(c.poles[i]);
    auto net = across(column);
    if (square) net = insert_knot(net, extra_knot);
    net_knots = net.knots;
    for (size_t j = 0; j < J; ++j)
      tags[j][i] = occ::addPoint(net.poles[j].x(), net.poles[j].y(), net.poles[j].z());
  }
  std::vector<int> grid;  // u fastest; each row repeats its first tag: periodic in u
  for (const auto& row : tags) {
    grid.insert(grid.end(), row.begin(), row.end());
    grid.push_back(row.front());
  }
  std::vector<double> knots_u(n + 1), knots_v;
  for (size_t i = 0; i <= n; ++i) knots_u[i] = double(i) / double(n);
  std::vector<int> mult_v;
  for (double k : net_knots) {
    if (!knots_v.empty() && k == knots_v.back()) ++mult_v.back();
    else knots_v.push_back(k), mult_v.push_back(1);
  }
  const int side = occ::addBSplineSurface(grid, int(n) + 1, -1, curves[0].degree, q,
                                          std::vector<double>(grid.size(), 1.0), knots_u, knots_v,
                                          std::vector<int>(n + 1, 1), mult_v);
  std::vector<int> faces = {side};
  for (size_t j : {size_t(0), J - 1}) {  // clamped in v: the end rows are the end sections
    std::vector<int> row = tags[j];
    row.push_back(row.front());
    faces.push_back(occ::addPlaneSurface({occ::addWire({add_periodic_bspline(row, curves[0].degree)})}));
  }
  const int volume = occ::addVolume({occ::addSurfaceLoop(faces, -1, true)});
  if (volume < 0)
    throw NumericalError("loft of branch " + b.name, NAN,
                         "OpenCASCADE returned no solid for the sections of " + b.file,
                         "check the contours for folds; try fewer lumen.contour_samples");
  return volume;
}

// Never trust a loft for the absence of an error (TOOLCHAIN.md): its side
// area must match the area swept by the sections.
void check_loft_area(const LoftBranch& b, int volume) {
  occ::synchronize();
  gmsh::vectorpair faces;
  gmsh::model::getBoundary({{3, volume}}, faces, false, false, false);
  double side = 0;
  for (const auto& f : faces) {
    std::string type;
    gmsh::model::getType(2, std::abs(f.second), type);
    if (type == "Plane") continue;
    double a = 0;
    occ::getMass(2, std::abs(f.second), a);
    side += a;
  }
  double expected = 0;
  for (size_t k = 0; k + 1 < b.sections.size(); ++k)
    expected += 0.5 * (perimeter(b.sections[k]) + perimeter(b.sections[k + 1])) *
                (b.sections[k + 1].centroid - b.sections[k].centroid).norm();
  const double ratio = side / expected;
  if (!(ratio > 0.7 && ratio < 1.6)) {
    std::ostringstream m;
    m << "the lofted side area of " << b.name << " is " << side << " cm^2, but its sections sweep "
      << expected << " cm^2";
    throw NumericalError("loft of branch " + b.name, ratio, m.str(),
                         "the sections may twist or fold; check contour order and orientation");
  }
}

// The faces, curves and points that bound `volume` (getBoundary's recursive
// mode returns the points only, so we descend one dimension at a time).
std::set<std::pair<int, int>> closure(int volume) {
  std::set<std::pair<int, int>> all = {{3, volume}};
  gmsh::vectorpair level = {{3, volume}};
  for (int dim = 3; dim > 0; --dim) {
    gmsh::vectorpair down;
    gmsh::model::getBoundary(level, down, false, false, false);
    level.clear();
    for (auto [d, t] : down)
      if (all.insert({d, std::abs(t)}).second) level.push_back({d, std::abs(t)});
  }
  return all;
}

// Removes what the loft leaves behind (pole points, section curves): they would
// be meshed as orphan nodes.
void remove_free_entities(int volume) {
  occ::synchronize();
  const auto kept = closure(volume);
  gmsh::vectorpair all, drop;
  gmsh::model::getEntities(all);
  for (auto e : all)
    if (!kept.count(e)) drop.push_back(e);
  // Highest dimension first, so nothing is removed while still used.
  std::sort(drop.begin(), drop.end(), [](auto a, auto b) { return a.first > b.first; });
  if (!drop.empty()) occ::remove(drop, false);
  occ::synchronize();
}

struct CapMatch {
  std::string name;
  double distance = INFINITY;
};

}  // namespace

UnitedSurface loft_and_unite(const std::vector<LoftBranch>& branches, const LoftOptions& options) {
  core::GmshSession session("tunica");
  try {
    // Step 2: loft each branch into a capped solid.
    std::vector<int> volumes;
    for (const auto& b : branches) {
      volumes.push_back(loft_branch(b, options.method, options.max_degree));
      check_loft_area(b, volumes.back());
    }
    // Step 4: boolean union.
    int united = volumes[0];
    if (branches.size() > 1) {
      gmsh::vectorpair tools, out;
      for (size_t i = 1; i < volumes.size(); ++i) tools.push_back({3, volumes[i]});
      std::vector<gmsh::vectorpair> map;
      occ::fuse({{3, volumes[0]}}, tools, out, map);
      std::vector<int> result;
      for (auto [d, t] : out)
        if (d == 3) result.push_back(t);
      if (result.empty())
        throw NumericalError("union", NAN, "the boolean union returned no solid");
      if (result.size() > 1) {
        // Name the branches that ended up apart from the first branch.
        const int main_volume = map[0].empty() ? result[0] : map[0][0].second;
        std::string apart;
        for (size_t i = 1; i < branches.size(); ++i)
          if (!map[i].empty() && map[i][0].second != main_volume)
            apart += (apart.empty() ? "" : ", ") + branches[i].file;
        throw InputError(apart.empty() ? branches.back().file : apart, "first contour",
                         "this branch's loft does not meet the other branches: the union "
                         "falls apart into " + std::to_string(result.size()) + " pieces");
      }
      united = result[0];
    }
    remove_free_entities(united);
    if (!options.brep_file.empty()) gmsh::write(options.brep_file);

    // Caps: the planar faces, matched to the first/last sections by position.
    UnitedSurface us;
    us.face_names.push_back("wall");
    gmsh::vectorpair faces;
    gmsh::model::getBoundary({{3, united}}, faces, false, false, false);
    std::map<int, int> face_id;  // gmsh surface -> ModelFaceID
    for (auto [d, t] : faces) {
      const int s = std::abs(t);
      double area = 0;
      occ::getMass(2, s, area);
      us.cad_area += area;
      std::string type;
      gmsh::model::getType(2, s, type);
      face_id[s] = 1;
      if (type != "Plane") continue;
      double x, y, z;
      occ::getCenterOfMass(2, s, x, y, z);
      const Vec3 com(x, y, z);
      CapMatch best;
      for (size_t i = 0; i < branches.size(); ++i) {
        const auto& secs = branches[i].sections;
        const double d0 = (com - secs.front().centroid).norm() / secs.front().radius;
        const double d1 = (com - secs.back().centroid).norm() / secs.back().radius;
        if (d0 < best.distance) best = {i == 0 ? "inlet" : "inlet_" + branches[i].name, d0};
        if (d1 < best.distance) best = {"outlet_" + branches[i].name, d1};
      }
      if (best.distance > 0.5) continue;  // a planar piece of wall, not a cap
      us.face_names.push_back(best.name);
      face_id[s] = int(us.face_names.size());
    }
    // Junction curves: shared by two different wall faces.
    std::set<int> junction_curves;
    for (auto [d, c] : closure(united)) {
      if (d != 1) continue;
      std::vector<int> up, down;
      gmsh::model::getAdjacencies(1, c, up, down);
      std::set<int> walls;
      for (int s : up)
        if (face_id.count(s) && face_id[s] == 1) walls.insert(s);
      if (walls.size() >= 2) junction_curves.insert(c);
    }

    // Step 3: tessellation.
    gmsh::option::setNumber("Mesh.MeshSizeMax", options.max_size);
    gmsh::option::setNumber("Mesh.MeshSizeMin", options.max_size / 50);
    gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", options.elements_per_circle);
    gmsh::option::setNumber("Mesh.Algorithm", 6);
    if (options.size_at)
      gmsh::model::mesh::setSizeCallback(
          [&](int, int, double x, double y, double z) { return options.size_at(Vec3(x, y, z)); });
    gmsh::model::mesh::generate(2);
    if (options.size_at) gmsh::model::mesh::removeSizeCallback();

    std::map<std::size_t, Vec3> coords;  // every gmsh node, by tag
    {
      std::vector<std::size_t> tags;
      std::vector<double> xyz, uvw;
      gmsh::model::mesh::getNodes(tags, xyz, uvw, -1, -1, false, false);
      for (size_t i = 0; i < tags.size(); ++i)
        coords[tags[i]] = Vec3(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    }
    std::map<std::size_t, int> index;  // gmsh node tag -> point index (used nodes only)
    auto point_of = [&](std::size_t tag) {
      auto it = index.find(tag);
      if (it != index.end()) return it->second;
      us.surface.points.push_back(coords.at(tag));
      return index[tag] = int(us.surface.points.size()) - 1;
    };
    auto& ids = us.surface.cell_data["ModelFaceID"];
    ids.integer = true;
    for (auto [s, id] : face_id) {
      std::vector<std::size_t> elements, nodes;
      gmsh::model::mesh::getElementsByType(2, elements, nodes, s);
      for (size_t e = 0; e < elements.size(); ++e) {
        us.surface.triangles.push_back(
            {point_of(nodes[3 * e]), point_of(nodes[3 * e + 1]), point_of(nodes[3 * e + 2])});
        ids.values.push_back(id);
      }
    }
    for (int c : junction_curves) {
      std::vector<std::size_t> tags;
      std::vector<double> xyz, uvw;
      gmsh::model::mesh::getNodes(tags, xyz, uvw, 1, c, true, false);
      for (auto t : tags)
        if (index.count(t)) us.junction_vertices.push_back(index[t]);
    }
    orient_outward(us.surface);
    return us;
  } catch (const std::string& e) {  // gmsh 4.8 API errors
    throw NumericalError("gmsh", NAN, e);
  }
}

}  // namespace tunica::geometry
