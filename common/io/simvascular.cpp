#include "io/simvascular.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>

#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "core/markup.hpp"

namespace tunica::io {

using data::PathPoint;
using data::ContourGroup;
using data::Contour;
using data::Branch;
using data::HeaderStyle;
using data::Attributes;
using data::Path;
using data::Vec3;
using data::attribute;
using data::set_attribute;

namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

// ---- Reading --------------------------------------------------------------

// Everything a reader needs to say where a problem is.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  // Loads the file; returns the top-level element `root_name` and the header style.
  const XMLElement& load(const char* root_name, HeaderStyle& header) {
    if (!fs::is_regular_file(file_)) throw InputError(file_, "", "file not found");
    const tinyxml2::XMLError err = doc_.LoadFile(file_.c_str());
    if (err == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED ||
        err == tinyxml2::XML_ERROR_FILE_READ_ERROR)
      throw InputError(file_, "", "cannot be read");
    if (err != tinyxml2::XML_SUCCESS) {
      const int line = doc_.ErrorLineNum();
      throw InputError(file_, line > 0 ? "line " + std::to_string(line) : "",
                       std::string("malformed XML: ") + doc_.ErrorStr());
    }
    // The older header is a separate <format> element: several top-level elements.
    bool format_element = false;
    const XMLElement* root = nullptr;
    for (const XMLElement* e = doc_.FirstChildElement(); e; e = e->NextSiblingElement()) {
      if (std::string(e->Name()) == "format") format_element = true;
      if (!root && std::string(e->Name()) == root_name) root = e;
    }
    if (!root) fail("", std::string("no <") + root_name + "> element");
    header = format_element ? HeaderStyle::kFormatElement : HeaderStyle::kVersionAttribute;
    return *root;
  }

  [[noreturn]] void fail(const std::string& record, const std::string& what) const {
    throw InputError(file_, record, what);
  }

  static std::string line(const XMLElement& e) { return "line " + std::to_string(e.GetLineNum()); }

  const XMLElement& child(const XMLElement& e, const char* name, const std::string& record) const {
    const XMLElement* c = e.FirstChildElement(name);
    if (!c) fail(record, std::string("<") + e.Name() + "> has no <" + name + ">");
    return *c;
  }

  // The only child `name` (a second one has no place in the data structures).
  const XMLElement& single(const XMLElement& e, const char* name, const std::string& record) const {
    const XMLElement& c = child(e, name, record);
    if (const XMLElement* extra = c.NextSiblingElement(name))
      fail(line(*extra), std::string("a second <") + name + "> is not supported");
    return c;
  }

  double number(const XMLElement& e, const char* name, const std::string& record) const {
    const char* s = e.Attribute(name);
    if (!s) fail(record, std::string("<") + e.Name() + "> has no attribute " + name);
    char* end = nullptr;
    const double v = std::strtod(s, &end);
    if (end == s || *end != '\0' || !std::isfinite(v))
      fail(record, std::string("<") + e.Name() + "> " + name + "=\"" + s + "\" is not a number");
    return v;
  }

  int integer(const XMLElement& e, const char* name, const std::string& record) const {
    const char* s = e.Attribute(name);
    if (!s) fail(record, std::string("<") + e.Name() + "> has no attribute " + name);
    char* end = nullptr;
    const long v = std::strtol(s, &end, 10);
    if (end == s || *end != '\0' || v != static_cast<int>(v))
      fail(record, std::string("<") + e.Name() + "> " + name + "=\"" + s + "\" is not an integer");
    return static_cast<int>(v);
  }

  Vec3 vec(const XMLElement& e, const std::string& record) const {
    return {number(e, "x", record), number(e, "y", record), number(e, "z", record)};
  }

  // The <point id x y z/> children of `list`.
  void points(const XMLElement& list, const std::string& record, std::vector<Vec3>& pts,
              std::vector<int>& ids) const {
    for (const XMLElement* p = list.FirstChildElement("point"); p;
         p = p->NextSiblingElement("point")) {
      ids.push_back(integer(*p, "id", record));
      pts.push_back(vec(*p, record));
    }
  }

  PathPoint path_point(const XMLElement& e, const std::string& record) const {
    PathPoint p;
    p.id = integer(e, "id", record);
    p.pos = vec(child(e, "pos", record), record);
    p.tangent = vec(child(e, "tangent", record), record);
    p.rotation = vec(child(e, "rotation", record), record);
    return p;
  }

 private:
  std::string file_;
  tinyxml2::XMLDocument doc_;
};

Attributes attributes_of(const XMLElement& e, bool drop_version = false) {
  Attributes a;
  for (const tinyxml2::XMLAttribute* at = e.FirstAttribute(); at; at = at->Next())
    if (!(drop_version && std::string(at->Name()) == "version"))
      a.emplace_back(at->Name(), at->Value());
  return a;
}

std::string stem(const std::string& file) { return fs::path(file).stem().string(); }

// ---- Writing --------------------------------------------------------------

std::string escape(const std::string& s) { return escape_markup(s); }

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// A text writer with SimVascular's layout: 4-space indentation, " />" closings.
class Writer {
 public:
  explicit Writer(const std::string& file) : file_(file), out_(file) {
    if (!out_) write_error(file);
    out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n";
  }

  void open(const std::string& name, const Attributes& a) {
    indent() << '<' << name << attrs(a) << ">\n";
    stack_.push_back(name);
  }
  void close() {
    const std::string name = stack_.back();
    stack_.pop_back();
    indent() << "</" << name << ">\n";
  }
  void empty(const std::string& name, const Attributes& a) {
    indent() << '<' << name << attrs(a) << " />\n";
  }
  void vec(const char* name, const Vec3& v) {
    empty(name, {{"x", num(v.x())}, {"y", num(v.y())}, {"z", num(v.z())}});
  }
  void point(int id, const Vec3& v) {
    empty("point", {{"id", std::to_string(id)}, {"x", num(v.x())}, {"y", num(v.y())},
                    {"z", num(v.z())}});
  }
  void points(const char* name, const std::vector<Vec3>& pts, const std::vector<int>& ids,
              int closing_id = -1) {
    open(name, {});
    const bool have_ids = ids.size() == pts.size();
    for (size_t i = 0; i < pts.size(); ++i)
      point(have_ids ? ids[i] : static_cast<int>(i), pts[i]);
    if (closing_id >= 0 && !pts.empty()) point(closing_id, pts.front());
    close();
  }
  void path_point(const PathPoint& p) {
    open("path_point", {{"id", std::to_string(p.id)}});
    vec("pos", p.pos);
    vec("tangent", p.tangent);
    vec("rotation", p.rotation);
    close();
  }
  void finish() {
    close_checked(out_, file_);
  }

 private:
  std::ostream& indent() { return out_ << std::string(4 * stack_.size(), ' '); }
  static std::string attrs(const Attributes& a) {
    std::string s;
    for (const auto& [k, v] : a) s += ' ' + k + "=\"" + escape(v) + '"';
    return s;
  }

  std::string file_;
  std::ofstream out_;
  std::vector<std::string> stack_;
};

// Opens the root element in the header style of the file that was read.
void open_root(Writer& w, const char* name, HeaderStyle header, Attributes a) {
  if (header == HeaderStyle::kFormatElement) {
    w.empty("format", {{"version", "1.0"}});
  } else {
    a.insert(a.begin(), {"version", "1.0"});
  }
  w.open(name, a);
}

// What a .pth and a .ctgr start with: the root element `tag` (its
// attributes and the header form), its one timestep; returns that timestep.
template <class Item>
const XMLElement& read_timestep(Reader& r, const std::string& file, const char* tag, Item& item) {
  item.name = stem(file);
  const XMLElement& root = r.load(tag, item.header);
  item.attributes = attributes_of(root, true);
  const XMLElement& ts = r.single(root, "timestep", Reader::line(root));
  item.timestep = r.integer(ts, "id", Reader::line(ts));
  return ts;
}

}  // namespace

Path read_pth(const std::string& file) {
  Reader r(file);
  Path path;
  const XMLElement& ts = read_timestep(r, file, "path", path);
  const XMLElement& el = r.single(ts, "path_element", Reader::line(ts));
  path.element_attributes = attributes_of(el);
  if (const XMLElement* cps = el.FirstChildElement("control_points")) {
    for (const XMLElement* p = cps->FirstChildElement("point"); p;
         p = p->NextSiblingElement("point")) {
      const int id = r.integer(*p, "id", Reader::line(*p));
      path.control_ids.push_back(id);
      path.control_points.push_back(r.vec(*p, "control point " + std::to_string(id)));
    }
  }
  const XMLElement& pps = r.child(el, "path_points", Reader::line(el));
  for (const XMLElement* p = pps.FirstChildElement("path_point"); p;
       p = p->NextSiblingElement("path_point")) {
    const std::string record = "path point " + std::to_string(r.integer(*p, "id", Reader::line(*p)));
    path.points.push_back(r.path_point(*p, record));
  }
  return path;
}

ContourGroup read_ctgr(const std::string& file) {
  Reader r(file);
  ContourGroup group;
  const XMLElement& ts = read_timestep(r, file, "contourgroup", group);
  if (const XMLElement* lp = ts.FirstChildElement("lofting_parameters"))
    group.lofting_parameters = attributes_of(*lp);
  for (const XMLElement* e = ts.FirstChildElement("contour"); e;
       e = e->NextSiblingElement("contour")) {
    Contour c;
    c.id = r.integer(*e, "id", Reader::line(*e));
    const std::string record = "contour " + std::to_string(c.id);
    c.attributes = attributes_of(*e);
    c.path_point = r.path_point(r.child(*e, "path_point", record), record);
    if (const XMLElement* cps = e->FirstChildElement("control_points"))
      r.points(*cps, record, c.control_points, c.control_ids);
    r.points(r.child(*e, "contour_points", record), record, c.contour_points, c.contour_ids);
    if (c.contour_points.size() > 1 && c.contour_points.back() == c.contour_points.front()) {
      c.closing_point_id = c.contour_ids.back();
      c.contour_points.pop_back();
      c.contour_ids.pop_back();
    }
    if (c.contour_points.size() < 3)
      r.fail(record, "has " + std::to_string(c.contour_points.size()) +
                         " contour points; a contour needs at least 3");
    group.contours.push_back(std::move(c));
  }
  return group;
}

void write_pth(const std::string& file, const Path& path) {
  Writer w(file);
  open_root(w, "path", path.header, path.attributes);
  w.open("timestep", {{"id", std::to_string(path.timestep)}});
  w.open("path_element", path.element_attributes);
  w.points("control_points", path.control_points, path.control_ids);
  w.open("path_points", {});
  for (const PathPoint& p : path.points) w.path_point(p);
  w.close();
  w.close();
  w.close();
  w.close();
  w.finish();
}

void write_ctgr(const std::string& file, const ContourGroup& group) {
  Writer w(file);
  open_root(w, "contourgroup", group.header, group.attributes);
  w.open("timestep", {{"id", std::to_string(group.timestep)}});
  w.empty("lofting_parameters", group.lofting_parameters);
  for (const Contour& c : group.contours) {
    Attributes a = c.attributes;
    set_attribute(a, "id", std::to_string(c.id));  // the field wins over the stored text
    w.open("contour", a);
    w.path_point(c.path_point);
    w.points("control_points", c.control_points, c.control_ids);
    w.points("contour_points", c.contour_points, c.contour_ids, c.closing_point_id);
    w.close();
  }
  w.close();
  w.close();
  w.finish();
}

std::vector<Branch> read_project(const std::string& paths_dir,
                                 const std::string& segmentations_dir,
                                 const std::vector<std::string>& names) {
  for (const std::string* dir : {&paths_dir, &segmentations_dir})
    if (!fs::is_directory(*dir)) throw InputError(*dir, "", "folder not found");

  std::vector<fs::path> ctgrs;
  if (names.empty()) {
    for (const auto& entry : fs::directory_iterator(segmentations_dir))
      if (entry.is_regular_file() && entry.path().extension() == ".ctgr")
        ctgrs.push_back(entry.path());
    std::sort(ctgrs.begin(), ctgrs.end());
    if (ctgrs.empty()) throw InputError(segmentations_dir, "", "holds no .ctgr file");
  } else {
    for (const std::string& name : names) {
      fs::path p = fs::path(segmentations_dir) / name;
      if (p.extension() != ".ctgr") p += ".ctgr";
      ctgrs.push_back(p);
    }
  }

  // Every .pth of paths_dir, read only if some ctgr must be matched by path_id.
  std::optional<std::vector<std::pair<std::string, Path>>> all_paths;
  auto by_id = [&](const std::string& id) -> const std::pair<std::string, Path>* {
    if (!all_paths) {
      std::vector<fs::path> files;
      for (const auto& entry : fs::directory_iterator(paths_dir))
        if (entry.is_regular_file() && entry.path().extension() == ".pth")
          files.push_back(entry.path());
      std::sort(files.begin(), files.end());
      all_paths.emplace();
      for (const fs::path& f : files) all_paths->emplace_back(f.string(), read_pth(f.string()));
    }
    for (const auto& entry : *all_paths)
      if (attribute(entry.second.attributes, "id") == id) return &entry;
    return nullptr;
  };

  std::vector<Branch> branches;
  for (const fs::path& ctgr : ctgrs) {
    Branch b;
    b.name = ctgr.stem().string();
    b.ctgr_file = ctgr.string();
    b.contours = read_ctgr(b.ctgr_file);
    const std::string path_name = b.contours.path_name();
    const fs::path pth = fs::path(paths_dir) / (path_name + ".pth");
    const std::string path_id = attribute(b.contours.attributes, "path_id");
    if (!path_name.empty() && fs::is_regular_file(pth)) {
      b.path_file = pth.string();
      b.path = read_pth(b.path_file);
    } else if (const auto* match = path_id.empty() ? nullptr : by_id(path_id)) {
      b.path_file = match->first;
      b.path = match->second;
    } else {
      throw InputError(b.ctgr_file, "path_name " + path_name, "matches no path in " + paths_dir);
    }
    branches.push_back(std::move(b));
  }
  return branches;
}

}  // namespace tunica::io
