#include "report/case_report.hpp"

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <tuple>
#include <set>

#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "io/surface_render.hpp"
#include "io/vtk_io.hpp"
#include "io/xdmf.hpp"
#include "report/figures.hpp"
#include "report/html.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace tunica::report {
namespace {

std::string fixed(double v, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

json read_json(const fs::path& file) {
  std::ifstream in(file);
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw InputError(file.string(), "", std::string("not JSON: ") + e.what());
  }
}

// What the sections share: the request, the page, the files being written
// (committed together) and the view every picture of the vessel takes.
struct Report {
  const ReportRequest& request;
  HtmlPage page;
  OutputSet files;
  io::SurfaceView view;

  fs::path run(const std::string& name) const { return fs::path(request.run) / name; }
  fs::path variant(const std::string& name) const { return fs::path(request.variant_run) / name; }
  // Renders `scene` into out/<name> and returns the name (the page's link).
  std::string picture(const std::string& name, io::SurfaceScene scene, const std::string& title,
                      const io::SurfaceView* along = nullptr) {
    scene.title = title;
    io::SurfaceView v = along ? *along : view;
    v.width = request.width, v.height = request.width * 2 / 3;
    io::write_surface_png(files.add((fs::path(request.out) / name).string()), scene, v);
    return name;
  }
  std::string plot(const std::string& name, const std::vector<io::PlotPanel>& panels) {
    io::write_png_plot(files.add((fs::path(request.out) / name).string()), panels, request.width, 300);
    return name;
  }
  void missing(const std::string& what) { page.paragraph("Not in this run: " + what + "."); }
};

// Per tool that ran: its folder, wall time, peak memory, warnings.
void stages_section(Report& r) {
  r.page.heading("Stages");
  const std::vector<std::pair<std::string, fs::path>> folders = {
      {"", r.run("input")}, {"", r.run("")}, {"", r.variant("")}, {"initial flow", r.variant("initial-flow")},
      {"", r.variant("solve")}};
  static const std::vector<std::string> kOrder = {"tunica-case",  "tunica-spline",     "tunica-wall",
                                                  "tunica-mesh",  "tunica-centerline", "tunica-fiber",
                                                  "tunica-solve", "tunica-prestress"};
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> warnings;
  double total = 0;
  std::set<fs::path> seen;
  for (const auto& [label, folder] : folders) {
    const fs::path log = folder / "tool-log.json";
    if (!fs::exists(log) || !seen.insert(fs::weakly_canonical(log)).second) continue;
    const json entries = read_json(log);
    for (const std::string& tool : kOrder) {
      if (!entries.contains(tool)) continue;
      const json& e = entries[tool];
      const double s = e.value("seconds", 0.0);
      total += s;
      const std::string where = fs::relative(folder, r.request.run).lexically_normal().string();
      rows.push_back({tool + (label.empty() ? "" : " (" + label + ")"), where == "." ? "" : where, format_seconds(s),
                      fixed(e.value("peak_memory_mb", 0.0), 4) + " MB",
                      std::to_string(e.value("warnings", json::array()).size())});
      for (const auto& w : e.value("warnings", json::array())) warnings.push_back(tool + ": " + w.get<std::string>());
    }
  }
  if (rows.empty()) return r.missing("tool-log.json (the stages' times)");
  rows.push_back({"all", "", format_seconds(total), "", std::to_string(warnings.size())});
  r.page.table({"stage", "folder", "wall time", "peak memory", "warnings"}, rows);
  if (!warnings.empty()) r.page.list(warnings);
}

void surfaces_section(Report& r) {
  r.page.heading("Lumen and wall");
  std::vector<std::pair<std::string, std::string>> figs;
  for (const auto& [file, what] : std::vector<std::pair<std::string, std::string>>{{"lumen.vtp", "lumen"},
                                                                                  {"exterior.vtp", "exterior wall"}}) {
    if (!fs::exists(r.run(file))) continue;
    const data::PolyData s = io::read_vtp(r.run(file).string());
    figs.push_back({r.picture(fs::path(file).replace_extension(".png").string(), surface_figure(s, "LocalRadius"),
                              what + " (" + file + ")"),
                    what + ": " + std::to_string(s.triangles.size()) +
                        " triangles, coloured by the local vessel radius; black: the rims of its faces"});
  }
  if (figs.empty()) return r.missing("lumen.vtp");
  r.page.figures(figs);
  if (fs::exists(r.run("lumen.faces.json"))) {
    std::vector<std::vector<std::string>> rows;
    const json faces = read_json(r.run("lumen.faces.json"));
    for (const auto& f : faces["faces"])
      rows.push_back({f.value("name", ""), f.contains("radius") ? fixed(f["radius"].get<double>(), 4) + " cm" : ""});
    r.page.table({"lumen face", "cap radius"}, rows);
  }
}

// The inlet cap's centre, outward normal and radius (lumen.faces.json).
std::optional<std::tuple<Eigen::Vector3d, Eigen::Vector3d, double>> inlet_cap(const fs::path& faces_file) {
  if (!fs::exists(faces_file)) return std::nullopt;
  const json faces = read_json(faces_file);
  for (const auto& f : faces.value("faces", json::array()))
    if (f.value("name", "") == "inlet" && f.contains("center") && f.contains("normal") && f.contains("radius")) {
      const auto c = f["center"].get<std::vector<double>>(), n = f["normal"].get<std::vector<double>>();
      if (c.size() == 3 && n.size() == 3)
        return std::make_tuple(Eigen::Vector3d(c[0], c[1], c[2]), Eigen::Vector3d(n[0], n[1], n[2]).normalized(),
                               f["radius"].get<double>());
    }
  return std::nullopt;
}

// The dihedral-angle histograms of mesh-quality.json's regions, as steps.
std::vector<io::PlotPanel> quality_panels(const json& quality) {
  io::PlotPanel panel{"smallest dihedral angle of each tetrahedron", "angle (deg)", "tetrahedra", {}};
  for (const auto& [region, q] : quality["regions"].items()) {
    if (!q.contains("dihedral_histogram_10deg")) continue;
    io::Curve c{region, {}, {}};
    const double lo = 0, w = 10;  // bins of 10 degrees from 0 (mesh/quality.hpp)
    const auto counts = q["dihedral_histogram_10deg"].get<std::vector<double>>();
    for (size_t k = 0; k < counts.size(); ++k) {
      c.x.push_back(lo + w * double(k)), c.y.push_back(counts[k]);
      c.x.push_back(lo + w * double(k + 1)), c.y.push_back(counts[k]);
    }
    panel.curves.push_back(c);
  }
  return {panel};
}

void mesh_section(Report& r) {
  r.page.heading("Mesh");
  if (!fs::exists(r.run("mesh-faces.vtp")) || !fs::exists(r.run("mesh.vtu"))) return r.missing("mesh.msh");
  const data::PolyData faces = io::read_vtp(r.run("mesh-faces.vtp").string());
  std::string tags;  // FaceTag k is FaceNames[k - 1]
  if (faces.field_data.count("FaceNames"))
    for (size_t k = 0; k < faces.field_data.at("FaceNames").size(); ++k)
      tags += (k ? ", " : ": ") + std::to_string(k + 1) + " " + faces.field_data.at("FaceNames")[k];
  std::vector<std::pair<std::string, std::string>> figs = {
      {r.picture("mesh.png", mesh_surface_figure(faces), "mesh boundary (mesh-faces.vtp)"),
       std::to_string(faces.triangles.size()) + " boundary triangles, coloured by their face tag" + tags}};
  if (const auto inlet = inlet_cap(r.run("lumen.faces.json"))) {
    // Across the vessel one inlet radius in: the boundary layers and the wall's elements.
    const auto& [centre, normal, radius] = *inlet;
    io::SurfaceView along;
    along.direction = normal, along.up = normal.unitOrthogonal();
    const data::UnstructuredGrid grid = io::read_vtu(r.run("mesh.vtu").string());
    figs.push_back({r.picture("mesh-section.png", mesh_section_figure(grid, centre - radius * normal, normal, 3 * radius),
                              "mesh section one radius inside the inlet", &along),
                    "the tetrahedra cut by a plane across the vessel, each coloured by its smallest dihedral angle"});
  }
  if (fs::exists(r.run("mesh-quality.json"))) {
    const json q = read_json(r.run("mesh-quality.json"));
    figs.push_back({r.plot("mesh-quality.png", quality_panels(q)), "quality histogram (mesh-quality.json)"});
    std::vector<std::vector<std::string>> rows;
    for (const auto& [region, rq] : q["regions"].items())
      rows.push_back({region, std::to_string(rq.value("tetrahedra", 0L)), std::to_string(rq.value("nodes", 0L)),
                      fixed(rq.value("min_dihedral_deg", 0.0)), fixed(rq.value("min_scaled_jacobian", 0.0))});
    r.page.figures(figs);
    r.page.table({"region", "tetrahedra", "nodes", "min dihedral (deg)", "min scaled Jacobian"}, rows);
    if (q.contains("wall_elements_across")) {
      const json& w = q["wall_elements_across"];
      r.page.paragraph("Elements across the wall along the lumen normals: min " + fixed(w.value("min", 0.0)) +
                       ", mean " + fixed(w.value("mean", 0.0)) + " (" + std::to_string(w.value("samples", 0L)) +
                       " rays).");
    }
  } else {
    r.page.figures(figs);
  }
  if (fs::exists(r.run("mesh-log.json"))) {
    std::vector<std::vector<std::string>> rows;
    const json log = read_json(r.run("mesh-log.json"));
    for (const auto& s : log["steps"])
      rows.push_back({s.value("step", ""), format_seconds(s.value("seconds", 0.0)),
                      fixed(s.value("peak_memory_mb", 0.0), 4) + " MB"});
    r.page.table({"mesher step", "time", "peak memory"}, rows);
  }
}

void centerline_section(Report& r) {
  r.page.heading("Centerlines");
  if (!fs::exists(r.run("centerlines.vtp"))) return r.missing("centerlines.vtp (made for a GOH wall's fibres)");
  const data::PolyData lines = io::read_vtp(r.run("centerlines.vtp").string());
  const fs::path surface = fs::exists(r.run("exterior.vtp")) ? r.run("exterior.vtp") : r.run("lumen.vtp");
  r.page.figure(r.picture("centerlines.png", centerline_figure(lines, io::read_vtp(surface.string())),
                          "centerlines (centerlines.vtp)"),
                std::to_string(lines.lines.size()) +
                    " lines, coloured by the maximum inscribed sphere radius; black: the vessel's caps");
}

void fiber_section(Report& r) {
  r.page.heading("Fibres");
  if (!fs::exists(r.variant("fibers.vtu"))) return r.missing("fibers.vtu (a GOH wall's)");
  const data::UnstructuredGrid fibres = io::read_vtu(r.variant("fibers.vtu").string());
  r.page.figure(r.picture("fibres.png", fiber_figure(fibres, 2500), "fibre family a0 on the wall (fibers.vtu)"),
                "the first fibre family at about 2500 nodes of the wall's surface, each stroke coloured by its angle "
                "to the local axis e_a (the paper's theta); the second family is its mirror");
}

void prestress_section(Report& r) {
  const fs::path log = r.variant("prestress-log.json");
  if (!fs::exists(log)) return;
  r.page.heading("Prestress");
  const json p = read_json(log);
  io::PlotPanel panel{"Algorithm 3: the largest displacement of each iteration", "iteration", "max |u| (cm)", {}};
  io::Curve c{"max |u|", {}, {}};
  int k = 0;
  for (const auto& it : p["iterations"]) c.x.push_back(++k), c.y.push_back(it.value("displacement_inf", 0.0));
  panel.curves.push_back(c);
  r.page.figure(r.plot("prestress.png", {panel}), "prestress-log.json");
  r.page.paragraph(std::to_string(k) + " iterations, tolerance " + fixed(p.value("tolerance", 0.0)) + " cm, " +
                   (p.value("converged", false) ? "converged" : "not converged") + ".");
}

// The solve's fields on the vessel at each time asked: a wall's
// displacement and von Mises stress on the moved wall, or a rigid wall's
// lumen pressure.
void field_pictures(Report& r, const fs::path& xdmf) {
  const std::vector<io::XdmfStep> steps = io::read_xdmf_steps(xdmf.string());
  if (steps.empty()) return r.missing("a complete step in " + xdmf.string());
  const bool wall = steps.back().attributes.count("von_mises") > 0;
  std::vector<std::pair<std::string, std::string>> fields =
      wall ? std::vector<std::pair<std::string, std::string>>{{"displacement", "|u|"}, {"von_mises", "von Mises"}}
           : std::vector<std::pair<std::string, std::string>>{{"pressure", "p"}};
  if (steps.back().attributes.count("fiber_invariant_a0")) fields.push_back({"fiber_invariant_a0", "fibre invariant"});
  std::vector<double> times = r.request.times;
  if (times.empty()) times.push_back(std::numeric_limits<double>::infinity());
  for (size_t k = 0; k < times.size(); ++k) {
    std::vector<std::pair<std::string, std::string>> figs;
    for (const auto& [field, label] : fields) {
      io::ResultsView v;
      v.xdmf = xdmf.string(), v.time = times[k], v.field = field, v.region = wall ? 2 : 1;
      double t = 0;
      io::SurfaceScene scene = io::results_scene(v, &t);
      // In the plots' units (outputs.units): the column_unit of a like column.
      const std::string column = field == "pressure" ? "lumen_pressure" : field;
      io::ColumnUnit unit = io::column_unit(column, r.request.units);
      if (field == "displacement") unit = {column + " (cm)", 1};
      for (double& x : scene.values) x /= unit.divisor;
      scene.label = label + unit.label.substr(column.size());
      const std::string name = "results-" + field + "-" + std::to_string(k + 1) + ".png";
      figs.push_back({r.picture(name, scene, field + " at t = " + fixed(t, 4) + " s"),
                      (wall ? "the moved wall" : "the lumen's boundary") + std::string(", t = ") + fixed(t, 4) + " s"});
    }
    r.page.figures(figs);
  }
}

// Newton iterations and wall time of each step (solver-log.json).
std::vector<io::PlotPanel> step_panels(const json& log) {
  io::PlotPanel newton{"Newton iterations per step", "t (s)", "iterations", {}};
  io::PlotPanel seconds{"wall time per step", "t (s)", "s", {}};
  io::Curve n{"Newton", {}, {}}, s{"wall time", {}, {}};
  for (const auto& step : log.value("steps", json::array())) {
    const double t = step.value("time", 0.0);
    n.x.push_back(t), n.y.push_back(step.value("newton_iterations", 0.0));
    s.x.push_back(t), s.y.push_back(step.value("seconds", 0.0));
  }
  newton.curves.push_back(n), seconds.curves.push_back(s);
  return {newton, seconds};
}

void results_section(Report& r) {
  r.page.heading("Results");
  const fs::path solve = r.variant("solve");
  if (!fs::exists(solve / "results.xdmf")) return r.missing("the solve (solve/results.xdmf)");
  field_pictures(r, solve / "results.xdmf");
  std::vector<std::pair<std::string, std::string>> figs;
  if (fs::exists(solve / "outlets.csv")) {
    const std::string name = "outlets.png";
    io::plot_outlets_csv((solve / "outlets.csv").string(), r.files.add((fs::path(r.request.out) / name).string()),
                         r.request.units);
    figs.push_back({name, "flow, mean pressure and area of each face (solve/outlets.csv)"});
  }
  if (fs::exists(solve / "solver-log.json")) {
    const json log = read_json(solve / "solver-log.json");
    figs.push_back({r.plot("solver-steps.png", step_panels(log)), "the solver's steps (solve/solver-log.json)"});
    r.page.figures(figs);
    const size_t n = log.value("steps", json::array()).size();
    r.page.paragraph(std::to_string(n) + " steps, status " + log.value("status", std::string("?")) + ", " +
                     format_seconds(log.value("wall_seconds", 0.0)) + " of wall time, peak memory " +
                     fixed(log.value("peak_memory_mb", 0.0), 4) + " MB.");
  } else {
    r.page.figures(figs);
  }
}

}  // namespace

std::vector<std::string> write_case_report(const ReportRequest& request) {
  if (!fs::is_directory(request.run)) throw InputError(request.run, "", "no such run folder");
  Report r{request, HtmlPage(request.title), {}, {}};
  for (const char* f : {"lumen.vtp", "exterior.vtp"})
    if (fs::exists(r.run(f))) {
      r.view = io::face_on_view(io::read_vtp(r.run(f).string()).points);
      break;
    }
  r.page.paragraph("Tunica's report of the run in " + request.run +
                   (request.variant_run != request.run ? " (variant folder " + request.variant_run + ")" : "") + ".");
  stages_section(r);
  surfaces_section(r);
  mesh_section(r);
  centerline_section(r);
  fiber_section(r);
  prestress_section(r);
  results_section(r);
  write_text_file(r.files.add((fs::path(request.out) / "index.html").string()), r.page.text());
  r.files.commit();
  return r.files.final_paths();
}

}  // namespace tunica::report
