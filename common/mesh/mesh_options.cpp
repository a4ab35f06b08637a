#include "mesh/mesh_options.hpp"

#include <stdexcept>

#include "core/error.hpp"
#include "core/step_log.hpp"

namespace tunica::mesh {

MeshOptions read_mesh_options(const ConfigNode& mesh, MeshOptions o) {
  mesh.allow_only({"size", "layers", "ratio", "bl_thickness", "wall_elements", "wall_layer_aspect", "max_memory",
                   "volume_mesher", "wall_mesh"});
  const auto size = mesh.length_or_relative("size", {o.size, o.relative_size, o.min_size, o.max_size});
  o.size = size.absolute, o.relative_size = size.absolute > 0 ? o.relative_size : size.relative;
  o.min_size = size.min, o.max_size = size.max;
  const auto bl = mesh.length_or_relative("bl_thickness", {o.bl_thickness, o.bl_relative});
  o.bl_thickness = bl.absolute, o.bl_relative = bl.absolute > 0 ? o.bl_relative : bl.relative;
  o.layers = int(mesh.integer("layers", o.layers));
  if (o.layers < 1) throw InputError(mesh.file(), "key " + mesh.key_path("layers"), "at least one boundary layer is needed");
  o.ratio = mesh.number("ratio", o.ratio);
  if (!(o.ratio > 0 && o.ratio <= 1)) throw InputError(mesh.file(), "key " + mesh.key_path("ratio"), "must be in (0, 1]");
  o.wall_elements = int(at_least(mesh, "wall_elements", mesh.integer("wall_elements", o.wall_elements), 0));
  // Flatter layers than 0.1 of their side split into prisms of a few degrees.
  o.wall_layer_aspect = mesh.number("wall_layer_aspect", o.wall_layer_aspect);
  if (!(o.wall_layer_aspect >= 0.1 && o.wall_layer_aspect <= 1))
    throw InputError(mesh.file(), "key " + mesh.key_path("wall_layer_aspect"), "must be in [0.1, 1]");
  o.volume_mesher = mesh.text("volume_mesher", o.volume_mesher);
  if (o.volume_mesher != "delaunay" && o.volume_mesher != "hxt")
    throw InputError(mesh.file(), "key " + mesh.key_path("volume_mesher"),
                     "'" + o.volume_mesher + "': delaunay (reproducible) or hxt (faster, not reproducible)");
  o.wall_mesh = mesh.text("wall_mesh", o.wall_mesh);
  if (o.wall_mesh != "layers" && o.wall_mesh != "delaunay")
    throw InputError(mesh.file(), "key " + mesh.key_path("wall_mesh"),
                     "'" + o.wall_mesh + "': layers (columns, the Delaunay wall where they fail) or delaunay");
  if (mesh.has("max_memory")) {
    const std::string text = mesh.text("max_memory");
    try {
      o.max_memory = parse_bytes(text);
    } catch (const std::invalid_argument& e) {
      throw InputError(mesh.file(), "key " + mesh.key_path("max_memory"),
                       "'" + text + "': " + e.what() + " (e.g. 8 GB, 500 MB)");
    }
  }
  return o;
}

std::vector<double> layer_heights(int layers, double ratio, double thickness) {
  std::vector<double> h(static_cast<size_t>(layers), 0.0);
  double sum = 0, w = 1;
  for (int k = 0; k < layers; ++k) h[size_t(k)] = w, sum += w, w /= ratio;
  for (auto& x : h) x *= thickness / sum;
  return h;
}

}  // namespace tunica::mesh
