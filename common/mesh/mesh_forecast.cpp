#include "mesh/mesh_forecast.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "mesh/mesher_steps.hpp"

namespace tunica::mesh {
using Eigen::Vector3d;

namespace {

// Volume per tetrahedron over h^3 for gmsh's Delaunay (HXT) tets sized h in
// the core: 0.17 (the regular tet's 1 / (6 sqrt 2) is 0.118), and the area
// of gmsh's triangles asked for a size h, over h^2: 0.38 (the equilateral's
// is 0.433); both measured on the shipped cases (bench/mesh-cost.sh).
constexpr double kCoreTetVolume = 0.17;
constexpr double kTriangleArea = 0.38;
// Where the interface is finer than the core (h_i < h_f), the core's tets
// grade out from the layer's top: about this many more per top triangle.
constexpr double kGradingTets = 2;
// A core only a few of its elements across (a small branch sized 0.4 r)
// holds more tets than its volume over 0.17 h^3: about this many more per
// top triangle, times h_f over the core's radius (fitted with the shipped
// cases at coarse: visceral-aorta 0.79 -> 0.94 of the fluid tets made, the
// others 1.01-1.10).
constexpr double kThinCoreTets = 2;

// One third of the area of the triangles around each vertex.
std::vector<double> vertex_areas(const data::PolyData& s) {
  std::vector<double> area(s.points.size(), 0);
  for (const auto& t : s.triangles) {
    const Vector3d& a = s.points[size_t(t[0])];
    const double third = (s.points[size_t(t[1])] - a).cross(s.points[size_t(t[2])] - a).norm() / 6;
    for (int v : t) area[size_t(v)] += third;
  }
  return area;
}

}  // namespace

// Each lumen wall vertex stands for its share A of the wall and, as on a
// tube of its local radius r, for the lumen volume A r / 2 between it and
// the axis: the layer of thickness b takes A b (1 - b / 2r) of it, the core
// the rest. The layer and the wall (extruded, or Delaunay bisected to n
// across: a column of n elements over each interface triangle either way)
// are 3 tets per triangle and layer.
MeshForecast forecast_mesh(const MesherInput& in, const SizeField& sizes, const FsiMesh& plan, bool extrude) {
  MeshForecast f;
  f.lumen_triangles = long(in.lumen.triangles.size());
  f.exterior_triangles = long(in.exterior.triangles.size());
  f.extruded_wall = in.wall && extrude;
  const std::vector<double> area = vertex_areas(in.lumen_wall);
  double core_tets = 0;
  for (size_t v = 0; v < area.size(); ++v) {
    const Vector3d& x = in.lumen_wall.points[v];
    const double r = sizes.radii()[v], h_i = sizes.size(x, SizeRegion::interface);
    const double h_f = sizes.size(x, SizeRegion::fluid);
    const double b = std::min(0.9 * r, plan.bl_scaled ? plan.bl_thickness * r / plan.bl_reference_radius : plan.bl_thickness);
    const double triangles = area[v] / (kTriangleArea * h_i * h_i);
    f.interface_triangles += triangles;
    core_tets += area[v] * (r - b) * (r - b) / (2 * r) / (kCoreTetVolume * h_f * h_f * h_f) +
                 kGradingTets * triangles * std::max(0.0, 1 - std::pow(h_i / h_f, 3)) +
                 kThinCoreTets * triangles * std::min(1.0, h_f / std::max(r - b, 1e-12));
  }
  f.fluid_tetrahedra = 3.0 * double(plan.heights.size()) * f.interface_triangles + core_tets;
  const int across = extrude ? sizes.wall_layers() * std::max(1, int(plan.tissue_layers.size()))
                             : std::max(1, plan.wall_elements);
  if (in.wall) f.wall_tetrahedra = 3.0 * across * f.interface_triangles;
  return f;
}

// Seconds per element of each step on the reference machine
// (bench/results/mesh-cost.csv, fitted by bench/lib/fit_mesh_cost.py).
namespace rate {
constexpr double checks = 3.2e-6, size_field = 2.3e-6;     // per input triangle
constexpr double classification = 3.8e-5;                  // per classified triangle
constexpr double volumes = 2.9e-5, tags = 1.1e-6, quality = 3.9e-6, write = 3.8e-6;  // per tetrahedron
constexpr double columns = 6.3e-6;                         // per wall tetrahedron
}  // namespace rate

std::vector<std::pair<std::string, double>> forecast_step_seconds(const MeshForecast& f) {
  const double input = double(f.lumen_triangles + f.exterior_triangles);
  // gmsh classifies the lumen, and the exterior too where the wall is its volume.
  const double classified = double(f.lumen_triangles + (f.extruded_wall ? 0 : f.exterior_triangles));
  const double tets = f.fluid_tetrahedra + f.wall_tetrahedra;
  std::vector<std::pair<std::string, double>> s = {{steps::checks, rate::checks * input},
                                                   {steps::size_field, rate::size_field * input},
                                                   {steps::classification, rate::classification * classified},
                                                   {steps::volumes, rate::volumes * tets}};
  if (f.extruded_wall) s.emplace_back(steps::columns, rate::columns * f.wall_tetrahedra);
  s.emplace_back(steps::tags, rate::tags * tets);
  s.emplace_back(steps::quality, rate::quality * tets);
  s.emplace_back(steps::write, rate::write * tets);
  return s;
}

}  // namespace tunica::mesh
