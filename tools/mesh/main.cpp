// tunica-mesh (FSI mesher, paper Sec. 2.1.2 "Volumetric mesh generation"):
// lumen.vtp + exterior.vtp -> boundary-layer fluid mesh and conforming wall
// mesh, linear tetrahedra, tagged faces (architecture.md 1).
//
// Sample runs:
//   tunica-mesh --case cases/curved-tube/case.yaml --lumen runs/curved-tube/lumen.vtp --exterior runs/curved-tube/exterior.vtp --out runs/curved-tube
//   tunica-mesh --lumen runs/curved-tube/lumen.vtp --lumen-only --out runs/curved-tube/rigid --size 0.05
//
// Reads <surface>.faces.json next to each .vtp. Writes <out>/mesh.msh (gmsh
// 4.1, physical groups), mesh.vtu (cell data Region: 1 fluid, 2 wall),
// mesh-faces.vtp (cell data FaceTag) and mesh-quality.json, all or nothing;
// then mesh-log.json: each step's time and peak memory.
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

#include "core/atomic_output.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/step_log.hpp"
#include "core/tool.hpp"
#include "io/vtk_io.hpp"
#include "mesh/export_simvascular.hpp"
#include "mesh/fsi_mesher.hpp"
#include "mesh/tissue_layers.hpp"

namespace {
std::string shortest(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string faces_file(const std::string& vtp) {
  return (std::filesystem::path(vtp).parent_path() / std::filesystem::path(vtp).stem()).string() + ".faces.json";
}

// Why the process before this one gave the wall's columns up.
constexpr const char* kWallFallback = "TUNICA_WALL_FALLBACK";

// Where the wall's columns fail, the tool starts itself again, the same
// command with --wall-mesh delaunay: gmsh's second mesh in one process
// differs from run to run (docs/reliability.md, "Deterministic outputs").
[[noreturn]] void restart_with_delaunay_wall(int argc, char** argv, const std::string& why) {
  std::vector<std::string> args;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--wall-mesh") ++i;
    else if (a.rfind("--wall-mesh=", 0) != 0) args.push_back(a);
  }
  args.insert(args.end(), {"--wall-mesh", "delaunay"});
  std::vector<char*> c;
  for (auto& a : args) c.push_back(a.data());
  c.push_back(nullptr);
  tunica::log_info("wall extrusion: " + why + "; meshing the wall by Delaunay, in a fresh process");
  ::setenv(kWallFallback, why.c_str(), 1);
  std::cerr.flush();
  ::execv("/proc/self/exe", c.data());
  throw std::runtime_error(std::string("could not start tunica-mesh again: ") + std::strerror(errno));
}
}  // namespace

int main(int argc, char** argv) {
  std::string lumen_file, exterior_file, out_dir = ".", case_file, level = "coarse", simvascular_dir, relative_size;
  std::map<std::string, std::string> flags;  // keys of the mesh section given on the command line
  bool lumen_only = false;
  tunica::mesh::MeshOptions options;
  return tunica::run_tool(
      "tunica-mesh", "FSI mesher: boundary-layer lumen mesh and conforming wall mesh, linear tetrahedra.", argc, argv,
      [&](CLI::App& app) {
        const tunica::mesh::MeshOptions d;
        app.add_option("--lumen", lumen_file, "lumen.vtp (with lumen.faces.json beside it)")->required();
        app.add_option("--exterior", exterior_file, "exterior.vtp (with exterior.faces.json beside it)");
        app.add_option("--out", out_dir, "output folder")->capture_default_str();
        app.add_option("--case", case_file, "case.yaml (section mesh: size, layers, ratio, bl_thickness, wall_elements)");
        app.add_option("--level", level, "resolution level: coarse|medium|fine")->capture_default_str();
        // Each flag stands for the mesh section's key of its name, over the case's.
        app.add_option("--size", flags["size"], "mesh.size: element size, cm (default: --relative-size x the local radius)");
        app.add_option("--relative-size", relative_size,
                       "mesh.size: {relative: f}, element size / local radius (default " + shortest(d.relative_size) + ")");
        app.add_option("--layers", flags["layers"], "mesh.layers: boundary layers (default " + std::to_string(d.layers) + ")");
        app.add_option("--ratio", flags["ratio"],
                       "mesh.ratio: layer ratio toward the wall (decreasing; default " + shortest(d.ratio) + ")");
        app.add_option("--bl-thickness", flags["bl_thickness"],
                       "mesh.bl_thickness: total boundary-layer thickness, cm, uniform (default: a fraction of the local radius, see docs/mesh.md)");
        app.add_option("--wall-elements", flags["wall_elements"],
                       "mesh.wall_elements: elements across the wall thickness: the wall is extruded in this many layers (default 0: layers about one element size thick)");
        app.add_option("--wall-layer-aspect", flags["wall_layer_aspect"],
                       "mesh.wall_layer_aspect: an extruded wall layer is at least this times the interface size (default " +
                           shortest(d.wall_layer_aspect) + "; lower: coarser interfaces, flatter prisms)");
        app.add_option("--export-simvascular", simvascular_dir,
                       "also write SimVascular mesh-complete folders DIR/fluid, DIR/solid (svMultiPhysics)");
        app.add_flag("--lumen-only", lumen_only, "rigid wall: mesh the lumen only");
        app.add_option("--max-memory", flags["max_memory"],
                       "mesh.max_memory: stop (exit 2) when the mesher's memory passes this, e.g. \"8 GB\" (default: 80 % of the machine's)");
        app.add_option("--volume-mesher", flags["volume_mesher"],
                       "mesh.volume_mesher: delaunay (gmsh's, reproducible; default) or hxt (faster on large meshes, not reproducible)");
        app.add_option("--wall-mesh", flags["wall_mesh"],
                       "mesh.wall_mesh: layers (columns across the wall, the Delaunay wall where they fail; default) or delaunay (at once)");
      },
      [&] {
        // Settings: the case's mesh section for the level, then each flag over
        // it as the key it stands for, read and checked as the case's is.
        if (!case_file.empty()) {
          const tunica::CaseConfig config = tunica::CaseConfig::load(case_file, level);
          options = tunica::mesh::read_mesh_options(config.section("mesh"));
          options.tissue_layers = tunica::mesh::read_tissue_layers(config.section("wall"));  // wall.layers
        }
        auto over = [&](const std::string& flag, const YAML::Node& section) {
          options = tunica::mesh::read_mesh_options(tunica::ConfigNode(section, flag, "mesh", level), options);
        };
        for (const auto& [key, value] : flags) {
          if (value.empty()) continue;
          std::string flag = "--" + key;
          std::replace(flag.begin(), flag.end(), '_', '-');
          YAML::Node section;
          section[key] = value;
          over(flag, section);
        }
        YAML::Node relative;
        relative["size"]["relative"] = relative_size;
        if (!relative_size.empty() && flags["size"].empty()) over("--relative-size", relative);
        options.lumen_only = lumen_only;
        options.restart_for_delaunay_wall = true;
        if (const char* why = std::getenv(kWallFallback)) {
          if (options.wall_mesh == "delaunay") options.wall_fallback = why;
          ::unsetenv(kWallFallback);
        }
        if (!options.lumen_only && exterior_file.empty())
          throw tunica::InputError("--exterior", "", "an exterior surface is needed unless --lumen-only");
        // Every step logged with its time and peak memory; past the bound, exit 2.
        tunica::StepLog steps("tunica-mesh", options.max_memory > 0 ? options.max_memory
                                                                     : std::int64_t(0.8 * double(tunica::physical_memory_bytes())));
        auto step = steps.step(tunica::mesh::steps::read);
        const auto lumen = tunica::io::read_vtp(lumen_file);
        const auto lumen_faces = tunica::mesh::read_faces(faces_file(lumen_file));
        tunica::data::PolyData exterior;
        std::vector<tunica::mesh::SurfaceFace> exterior_faces;
        if (!options.lumen_only) {
          exterior = tunica::io::read_vtp(exterior_file);
          exterior_faces = tunica::mesh::read_faces(faces_file(exterior_file));
        }
        step.close();
        tunica::mesh::FsiMesh mesh;
        try {
          mesh = tunica::mesh::build_fsi_mesh(lumen, lumen_faces, lumen_file, exterior, exterior_faces, exterior_file,
                                              options);
        } catch (const tunica::mesh::WallColumnsFailed& e) {
          restart_with_delaunay_wall(argc, argv, e.what());
        }
        step.then(tunica::mesh::steps::write);
        tunica::OutputSet out;
        tunica::mesh::write_msh(out.add(out_dir + "/mesh.msh"), mesh);
        tunica::mesh::write_vtu(out.add(out_dir + "/mesh.vtu"), mesh);
        tunica::mesh::write_faces_vtp(out.add(out_dir + "/mesh-faces.vtp"), mesh);
        tunica::mesh::write_quality_json(out.add(out_dir + "/mesh-quality.json"), mesh);
        if (!simvascular_dir.empty()) tunica::mesh::export_simvascular(mesh, simvascular_dir, out);
        out.commit();
        step.close();
        steps.write_json(out_dir + "/mesh-log.json");
        const long wall = std::count(mesh.region.begin(), mesh.region.end(), 2);
        tunica::log_info("wrote " + out_dir + "/mesh.msh: " + std::to_string(mesh.nodes.size()) + " nodes, " +
                         std::to_string(mesh.tets.size() - size_t(wall)) + " fluid and " + std::to_string(wall) +
                         " wall tetrahedra (" + std::to_string(mesh.prisms) + " layer prisms split), " +
                         std::to_string(mesh.faces.size()) + " tagged triangles");
      });
}
