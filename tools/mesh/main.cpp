// tunica-mesh (FSI mesher, paper Sec. 2.1.2 "Volumetric mesh generation"):
// lumen.vtp + exterior.vtp -> boundary-layer fluid mesh and conforming wall
// mesh, linear tetrahedra, tagged faces (architecture.md 1).
//
// Sample runs:
//   tunica-mesh --lumen runs/straight-tube/lumen.vtp --exterior runs/straight-tube/exterior.vtp --out runs/straight-tube
//   tunica-mesh --lumen D/out/lumen.vtp --lumen-only --out D/out --size 0.05
//
// Reads <surface>.faces.json next to each .vtp. Writes <out>/mesh.msh (gmsh
// 4.1, physical groups), mesh.vtu (cell data Region: 1 fluid, 2 wall),
// mesh-faces.vtp (cell data FaceTag) and mesh-quality.json, all or nothing;
// then mesh-log.json: each step's time and peak memory.
#include <algorithm>
#include <filesystem>

#include "core/atomic_output.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/step_log.hpp"
#include "core/tool.hpp"
#include "io/vtk_io.hpp"
#include "mesh/export_simvascular.hpp"
#include "mesh/fsi_mesher.hpp"

namespace {
std::string faces_file(const std::string& vtp) {
  return (std::filesystem::path(vtp).parent_path() / std::filesystem::path(vtp).stem()).string() + ".faces.json";
}
}  // namespace

int main(int argc, char** argv) {
  std::string lumen_file, exterior_file, out_dir = ".", case_file, level = "coarse", simvascular_dir, max_memory;
  tunica::mesh::MeshOptions options, cli;
  CLI::Option *size_opt, *rel_opt, *layers_opt, *ratio_opt, *bl_opt, *wall_opt;
  return tunica::run_tool(
      "tunica-mesh", "FSI mesher: boundary-layer lumen mesh and conforming wall mesh, linear tetrahedra.", argc, argv,
      [&](CLI::App& app) {
        app.add_option("--lumen", lumen_file, "lumen.vtp (with lumen.faces.json beside it)")->required();
        app.add_option("--exterior", exterior_file, "exterior.vtp (with exterior.faces.json beside it)");
        app.add_option("--out", out_dir, "output folder")->capture_default_str();
        app.add_option("--case", case_file, "case.yaml (section mesh: size, layers, ratio, bl_thickness, wall_elements)");
        app.add_option("--level", level, "resolution level: coarse|medium|fine")->capture_default_str();
        size_opt = app.add_option("--size", cli.size, "element size, cm (default: --relative-size x the local radius)");
        rel_opt = app.add_option("--relative-size", cli.relative_size, "element size / local radius")->capture_default_str();
        layers_opt = app.add_option("--layers", cli.layers, "boundary layers")->capture_default_str();
        ratio_opt = app.add_option("--ratio", cli.ratio, "layer ratio toward the wall (decreasing)")->capture_default_str();
        bl_opt = app.add_option("--bl-thickness", cli.bl_thickness,
                                "total boundary-layer thickness, cm, uniform (default: a fraction of the local radius, see docs/mesh.md)");
        wall_opt = app.add_option("--wall-elements", cli.wall_elements,
                                  "elements across the wall thickness: the wall is extruded in this many layers (0: layers about one element size thick)")
                       ->capture_default_str();
        app.add_option("--export-simvascular", simvascular_dir,
                       "also write SimVascular mesh-complete folders DIR/fluid, DIR/solid (svMultiPhysics)");
        app.add_flag("--lumen-only", cli.lumen_only, "rigid wall: mesh the lumen only");
        app.add_option("--max-memory", max_memory,
                       "stop (exit 2) when the mesher's memory passes this, e.g. \"8 GB\" (default: mesh.max_memory, else 80 % of the machine's)");
      },
      [&] {
        // Settings: the case's mesh section for the level, then explicit options.
        if (!case_file.empty())
          options = tunica::mesh::read_mesh_options(tunica::CaseConfig::load(case_file, level).section("mesh"));
        options.lumen_only = cli.lumen_only;
        if (size_opt->count()) options.size = cli.size;
        if (rel_opt->count()) options.relative_size = cli.relative_size, options.size = size_opt->count() ? cli.size : 0;
        if (layers_opt->count()) options.layers = cli.layers;
        if (ratio_opt->count()) options.ratio = cli.ratio;
        if (bl_opt->count()) options.bl_thickness = cli.bl_thickness;
        if (wall_opt->count()) options.wall_elements = cli.wall_elements;
        if (!max_memory.empty()) {
          try {
            options.max_memory = tunica::parse_bytes(max_memory);
          } catch (const std::invalid_argument& e) {
            throw tunica::InputError("--max-memory", max_memory, e.what());
          }
        }
        if (!options.lumen_only && exterior_file.empty())
          throw tunica::InputError("--exterior", "", "an exterior surface is needed unless --lumen-only");
        // Every step logged with its time and peak memory; past the bound, exit 2.
        tunica::StepLog steps("tunica-mesh", options.max_memory > 0 ? options.max_memory
                                                                     : std::int64_t(0.8 * double(tunica::physical_memory_bytes())));
        tunica::Progress progress("meshing", 1);
        auto step = steps.step("read the surfaces");
        const auto lumen = tunica::io::read_vtp(lumen_file);
        const auto lumen_faces = tunica::mesh::read_faces(faces_file(lumen_file));
        tunica::data::PolyData exterior;
        std::vector<tunica::mesh::SurfaceFace> exterior_faces;
        if (!options.lumen_only) {
          exterior = tunica::io::read_vtp(exterior_file);
          exterior_faces = tunica::mesh::read_faces(faces_file(exterior_file));
        }
        step.close();
        const auto mesh = tunica::mesh::build_fsi_mesh(lumen, lumen_faces, lumen_file, exterior, exterior_faces,
                                                       exterior_file, options);
        progress.step();
        progress.done();
        step.then("write the mesh");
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
