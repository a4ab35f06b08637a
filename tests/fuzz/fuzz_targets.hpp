// The readers of outside input as fuzz targets (issue 27 D2): each takes
// bytes, writes them where the reader looks (a file in `dir`) and reads
// them as a stage would. Bad input must end in an InputError naming the
// file (exit 1 in a tool); any other exception, a crash or a sanitizer
// report is a defect. Built two ways: the libFuzzer drivers
// (tests/fuzz/libfuzzer/driver.cpp, `make -f Makefile.cases fuzz`) and the
// regression test (tests/fuzz/test_fuzz_regressions.cpp) that replays
// every kept input in the ordinary build.
#pragma once
#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/error.hpp"
#include "data/tet_mesh.hpp"
#include "geometry/tissue_wall.hpp"
#include "geometry/vessel_surface.hpp"
#include "io/curve_plot.hpp"
#include "io/fiber_file.hpp"
#include "io/msh_reader.hpp"
#include "io/prestress_file.hpp"
#include "io/simvascular.hpp"
#include "io/simvascular_bc.hpp"
#include "io/xdmf.hpp"
#include "material/material_config.hpp"
#include "mesh/fsi_mesh.hpp"
#include "mesh/mesh_options.hpp"
#include "mesh/tissue_layers.hpp"
#include "solver/outlets.hpp"
#include "solver/solver_settings.hpp"
#include "solver/waveform.hpp"

namespace tunica::fuzz {

inline std::string write_input(const std::string& dir, const std::string& name, const std::uint8_t* data,
                               std::size_t size) {
  const std::string file = (std::filesystem::path(dir) / name).string();
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return file;
}

// Each reader on its own: one that refuses (InputError) does not keep the
// others from their turn. Returns how many read it.
inline int each(const std::vector<std::function<void()>>& readers) {
  int read_it = 0;
  for (const auto& read : readers) {
    try {
      read();
      ++read_it;
    } catch (const InputError& e) {
      if (std::getenv("TUNICA_FUZZ_VERBOSE")) std::fprintf(stderr, "refused: %s\n", e.what());
    }
  }
  return read_it;
}

// case.yaml: the file at each level and variant, every section's stamp,
// and the section readers that need no mesh (units, level maps, ranges).
inline void case_yaml(const std::string& dir, const std::uint8_t* data, std::size_t size) {
  const std::string file = write_input(dir, "case.yaml", data, size);
  for (const char* level : {"coarse", "fine"}) {
    const CaseConfig c = CaseConfig::load(file, level);
    std::vector<CaseConfig> configs{c};
    for (const std::string& v : c.variants()) configs.push_back(CaseConfig::load(file, level, v));
    for (const CaseConfig& config : configs)
      each({[&] { io::read_plot_units(config.section("outputs")); },
            [&] { geometry::read_surface_settings(config.section("lumen")); },
            [&] { geometry::read_thickness_ratio(config.section("wall")); },
            [&] { mesh::read_tissue_layers(config.section("wall")); },
            [&] { mesh::read_mesh_options(config.section("mesh")); },
            [&] { material::read_materials(config.section("material")); },
            [&] { solver::read_time_settings(config.section("time")); },
            [&] { solver::read_solver_settings(config.section("solver")); },
            [&] { solver::read_outlets(config.section("fluid").child("outlets")); }});
  }
}

inline void simvascular_pth(const std::string& dir, const std::uint8_t* data, std::size_t size) {
  io::read_pth(write_input(dir, "aorta.pth", data, size));
}

inline void simvascular_ctgr(const std::string& dir, const std::uint8_t* data, std::size_t size) {
  io::read_ctgr(write_input(dir, "aorta.ctgr", data, size));
}

inline void faces_json(const std::string& dir, const std::uint8_t* data, std::size_t size) {
  mesh::read_faces(write_input(dir, "lumen.faces.json", data, size));
}

inline void mesh_msh(const std::string& dir, const std::uint8_t* data, std::size_t size) {
  io::read_msh(write_input(dir, "mesh.msh", data, size));
}

// A waveform table as case.yaml names it (SimVascular's .flow and a CSV),
// SimVascular's rcrt.dat, and any CSV the plots read: read if one of them
// takes it.
inline void waveform_table(const std::string& dir, const std::uint8_t* data, std::size_t size) {
  const std::string table = write_input(dir, "flow.csv", data, size);
  write_input(dir, "inflow.flow", data, size);
  write_input(dir, "rcrt.dat", data, size);
  const std::string yaml = (std::filesystem::path(dir) / "waveform.yaml").string();
  std::ofstream(yaml) << "name: w\nfluid:\n  table: {flow: {type: table, file: flow.csv, unit: mL/s}}\n"
                         "  flow_file: {flow: {type: simvascular, file: inflow.flow}}\n";
  const ConfigNode fluid = CaseConfig::load(yaml).section("fluid");
  if (each({[&] { solver::read_waveform(fluid.child("table"), "flow", Dimension::kFlowRate); },
            [&] { solver::read_waveform(fluid.child("flow_file"), "flow", Dimension::kFlowRate); },
            [&] { io::read_rcrt(dir + "/rcrt.dat"); }, [&] { io::read_csv_table(table); }}) == 0)
    throw InputError(table, "", "no reader took it");
}

// A mesh of two tetrahedra for the wall-field readers: tets {0,1,2,3} and
// {1,2,3,4}, the wall region.
inline const data::TetMesh& two_tet_wall() {
  static const data::TetMesh m = [] {
    data::TetMesh t;
    t.file = "two-tets.msh";
    t.nodes = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
    t.tets = {{0, 1, 2, 3}, {1, 2, 3, 4}};
    t.tet_region = {0, 0};
    t.region_names = {"wall"};
    t.region_tags = {2};
    t.original_node = {0, 1, 2, 3, 4};
    t.n_original_nodes = 5;
    t.node_tags = {1, 2, 3, 4, 5};
    return t;
  }();
  return m;
}

inline void fibers_h5(const std::string& dir, const std::uint8_t* data, std::size_t size) {
  io::read_fiber_file(write_input(dir, "fibers.h5", data, size), two_tet_wall());
}

inline void prestress_h5(const std::string& dir, const std::uint8_t* data, std::size_t size) {
  io::read_prestress_file(write_input(dir, "prestress.h5", data, size), two_tet_wall());
}

// results.xdmf (the restart's and the renderer's reader): its steps and,
// of the last, every field it names.
inline void results_xdmf(const std::string& dir, const std::uint8_t* data, std::size_t size) {
  const std::string file = write_input(dir, "results.xdmf", data, size);
  const std::vector<io::XdmfStep> steps = io::read_xdmf_steps(file);
  if (steps.empty()) return;
  for (const auto& [name, where] : steps.back().attributes) {
    std::vector<std::size_t> dims;
    io::read_xdmf_field(file, steps.back(), name, &dims);
  }
}

/// Valid inputs for the HDF5 targets, written for two_tet_wall() (fibres at
/// 30 degrees, a uniform sigma0): seeds mutations can start from, where a
/// run's own file would be refused at its mesh signature.
inline void write_h5_seeds(const std::string& fibers_file, const std::string& prestress_file) {
  const data::TetMesh& mesh = two_tet_wall();
  io::FiberField field;
  field.signature = io::fiber_mesh_signature(mesh);
  const Eigen::Vector3d a(0.5, 0, std::sqrt(0.75)), b(-0.5, 0, std::sqrt(0.75));
  for (size_t k = 0; k < mesh.tets.size() * 5; ++k) {
    material::FiberPair f;
    f.a0 = a, f.b0 = b;
    field.fibers.push_back(f);
  }
  io::write_fiber_file(fibers_file, field);
  io::write_prestress_file(prestress_file, io::wall_mesh_signature(mesh),
                           std::vector<Eigen::Matrix3d>(mesh.tets.size() * 5, 1e4 * Eigen::Matrix3d::Identity()));
}

using Target = std::function<void(const std::string&, const std::uint8_t*, std::size_t)>;
/// Every target by name (the driver's -DTUNICA_FUZZ_TARGET, the folders of
/// tests/fuzz/regressions/).
inline const std::map<std::string, Target>& targets() {
  static const std::map<std::string, Target> t = {
      {"case_yaml", case_yaml},       {"simvascular_pth", simvascular_pth}, {"simvascular_ctgr", simvascular_ctgr},
      {"faces_json", faces_json},     {"mesh_msh", mesh_msh},               {"waveform_table", waveform_table},
      {"fibers_h5", fibers_h5},       {"prestress_h5", prestress_h5},       {"results_xdmf", results_xdmf}};
  return t;
}

/// Runs `name` on the bytes: true if they were read, false if refused with
/// an InputError; anything else propagates (the finding).
inline bool run_target(const std::string& name, const std::string& dir, const std::uint8_t* data, std::size_t size) {
  try {
    targets().at(name)(dir, data, size);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace tunica::fuzz
