#include "io/simvascular.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "io_test_util.hpp"

namespace tunica::io::test {
using namespace tunica::data;  // the types these files read and write
namespace {

// ---- Independent counts from the raw text ---------------------------------

size_t count(const std::string& text, const std::string& what, size_t begin = 0,
             size_t end = std::string::npos) {
  size_t n = 0;
  for (size_t at = text.find(what, begin); at != std::string::npos && at < end;
       at = text.find(what, at + what.size()))
    ++n;
  return n;
}

// Occurrences of `what` inside every <block>...</block> of `text`.
size_t count_in(const std::string& text, const std::string& block, const std::string& what) {
  size_t n = 0;
  const std::string open = "<" + block + ">", close = "</" + block + ">";
  for (size_t at = text.find(open); at != std::string::npos; at = text.find(open, at + 1))
    n += count(text, what, at, text.find(close, at));
  return n;
}

// ---- Exact comparison -----------------------------------------------------

void expect_same(const PathPoint& a, const PathPoint& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_TRUE(a.pos == b.pos && a.tangent == b.tangent && a.rotation == b.rotation)
      << "path point " << a.id;
}

void expect_same(const Path& a, const Path& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.header, b.header);
  EXPECT_EQ(a.attributes, b.attributes);
  EXPECT_EQ(a.timestep, b.timestep);
  EXPECT_EQ(a.element_attributes, b.element_attributes);
  EXPECT_EQ(a.control_points, b.control_points);
  EXPECT_EQ(a.control_ids, b.control_ids);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (size_t i = 0; i < a.points.size(); ++i) expect_same(a.points[i], b.points[i]);
}

void expect_same(const ContourGroup& a, const ContourGroup& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.header, b.header);
  EXPECT_EQ(a.attributes, b.attributes);
  EXPECT_EQ(a.timestep, b.timestep);
  EXPECT_EQ(a.lofting_parameters, b.lofting_parameters);
  ASSERT_EQ(a.contours.size(), b.contours.size());
  for (size_t i = 0; i < a.contours.size(); ++i) {
    const Contour &x = a.contours[i], &y = b.contours[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.attributes, y.attributes);
    expect_same(x.path_point, y.path_point);
    EXPECT_EQ(x.control_points, y.control_points) << "contour " << x.id;
    EXPECT_EQ(x.control_ids, y.control_ids);
    EXPECT_EQ(x.contour_points, y.contour_points) << "contour " << x.id;
    EXPECT_EQ(x.contour_ids, y.contour_ids);
    EXPECT_EQ(x.closing_point_id, y.closing_point_id);
  }
}

const char* const kNewPath = R"(<?xml version="1.0" encoding="UTF-8" ?>
<path version="1.0" id="3" method="0" calculation_number="100" spacing="0.1" reslice_size="5">
    <timestep id="0">
        <path_element id="0" method="0" calculation_number="100" spacing="0.1">
            <control_points>
                <point id="0" x="0" y="0" z="0" />
                <point id="1" x="0.1" y="1e-300" z="-3.3333333333333335" />
            </control_points>
            <path_points>
                <path_point id="0">
                    <pos x="0" y="0" z="0" />
                    <tangent x="0.03" y="0" z="0.99954989870807264" />
                    <rotation x="0" y="1" z="0" />
                </path_point>
                <path_point id="1">
                    <pos x="0.1" y="1e-300" z="-3.3333333333333335" />
                    <tangent x="0.03" y="0" z="0.99954989870807264" />
                    <rotation x="0" y="-1" z="0" />
                </path_point>
            </path_points>
        </path_element>
    </timestep>
</path>
)";

// A contour group in the newer header, with the two types no demo file has.
const char* const kNewGroup = R"(<?xml version="1.0" encoding="UTF-8" ?>
<contourgroup path_name="vessel &amp; co" path_id="3" version="1.0">
    <timestep id="0">
        <lofting_parameters method="nurbs" sampling="60" />
        <contour id="0" type="Ellipse" method="Manual" closed="true">
            <path_point id="0">
                <pos x="0" y="0" z="0" />
                <tangent x="0" y="0" z="1" />
                <rotation x="0" y="1" z="0" />
            </path_point>
            <control_points>
                <point id="0" x="0" y="0" z="0" />
                <point id="1" x="2" y="0" z="0" />
                <point id="2" x="0" y="1" z="0" />
            </control_points>
            <contour_points>
                <point id="0" x="2" y="0" z="0" />
                <point id="1" x="0" y="1" z="0" />
                <point id="2" x="-2" y="0" z="0" />
                <point id="3" x="0" y="-1" z="0" />
            </contour_points>
        </contour>
        <contour id="1" type="TensionPolygon" method="Manual" closed="true">
            <path_point id="1">
                <pos x="0" y="0" z="1" />
                <tangent x="0" y="0" z="1" />
                <rotation x="0" y="1" z="0" />
            </path_point>
            <control_points>
                <point id="0" x="0" y="0" z="1" />
                <point id="1" x="1" y="0" z="1" />
            </control_points>
            <contour_points>
                <point id="0" x="1" y="0" z="1" />
                <point id="1" x="0" y="1" z="1" />
                <point id="2" x="-1" y="0" z="1" />
            </contour_points>
        </contour>
    </timestep>
</contourgroup>
)";

// Expects `fn` to throw an InputError; returns it.
template <class Fn>
InputError input_error(Fn fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError("", "", "");
}

class SimVascularTest : public ScratchTest {};

// ---- 1. The demo project --------------------------------------------------

TEST(SimVascularDemo, CountsMatchTheFiles) {
  for (const char* name : {"aorta", "right_iliac"}) {
    const std::string file = kDemo + "/Paths/" + name + ".pth";
    const std::string text = slurp(file);
    const Path p = read_pth(file);
    EXPECT_EQ(p.name, name);
    EXPECT_EQ(p.header, HeaderStyle::kFormatElement);
    EXPECT_EQ(p.points.size(), count_in(text, "path_points", "<path_point ")) << file;
    EXPECT_EQ(p.control_points.size(), count_in(text, "control_points", "<point ")) << file;
    EXPECT_EQ(p.control_ids.size(), p.control_points.size());
    EXPECT_EQ(attribute(p.attributes, "version", "none"), "none");
  }
  const Path aorta = read_pth(kDemo + "/Paths/aorta.pth");
  EXPECT_EQ(aorta.control_points[0], Vec3(-2.24526097931416, -2.03248293794249, 13.538274999999999));
  EXPECT_EQ(attribute(aorta.attributes, "spacing"), "0.078125");

  const std::vector<std::string> files = {"aorta",    "right_iliac", "circle",     "polygon",
                                          "levelset", "threshold",   "spline-poly"};
  for (const std::string& name : files) {
    const std::string file = kDemo + "/Segmentations/" + name + ".ctgr";
    const std::string text = slurp(file);
    const ContourGroup g = read_ctgr(file);
    EXPECT_EQ(g.contours.size(), count(text, "<contour ")) << file;
    size_t points = 0, controls = 0;
    for (const Contour& c : g.contours) {
      points += c.contour_points.size() + (c.closing_point_id >= 0 ? 1 : 0);
      controls += c.control_points.size();
      EXPECT_GE(c.contour_points.size(), 3u);
      EXPECT_NE(c.contour_points.front(), c.contour_points.back());
    }
    EXPECT_EQ(points, count_in(text, "contour_points", "<point ")) << file;
    EXPECT_EQ(controls, count_in(text, "control_points", "<point ")) << file;
    EXPECT_EQ(count(text, "<lofting_parameters "), 1u);
    EXPECT_FALSE(g.lofting_parameters.empty());
  }
  EXPECT_EQ(read_ctgr(kDemo + "/Segmentations/aorta.ctgr").contours.size(), 39u);
  EXPECT_EQ(read_ctgr(kDemo + "/Segmentations/right_iliac.ctgr").contours.size(), 24u);
  // threshold.ctgr contour 1 repeats its first point at the end.
  EXPECT_EQ(read_ctgr(kDemo + "/Segmentations/threshold.ctgr").contours[1].closing_point_id, 137);
}

TEST(SimVascularDemo, ReadProject) {
  const auto branches = read_project(kDemo + "/Paths", kDemo + "/Segmentations",
                                     {"right_iliac", "aorta.ctgr"});
  ASSERT_EQ(branches.size(), 2u);
  EXPECT_EQ(branches[0].name, "right_iliac");
  EXPECT_EQ(branches[0].path.name, "right_iliac");
  EXPECT_EQ(branches[0].contours.contours.size(), 24u);
  EXPECT_EQ(branches[1].name, "aorta");
  EXPECT_EQ(branches[1].path.name, "aorta");
  EXPECT_EQ(branches[1].contours.path_name(), "aorta");
  EXPECT_EQ(fs::path(branches[1].path_file).filename(), "aorta.pth");

  const auto all = read_project(kDemo + "/Paths", kDemo + "/Segmentations");
  std::vector<std::string> names;
  for (const Branch& b : all) names.push_back(b.name);
  EXPECT_EQ(names, (std::vector<std::string>{"aorta", "circle", "levelset", "polygon",
                                             "right_iliac", "spline-poly", "threshold"}));
}

// ---- 2. Round trips -------------------------------------------------------

TEST_F(SimVascularTest, DemoFilesRoundTripExactly) {
  for (const auto& entry : fs::directory_iterator(kDemo + "/Paths")) {
    const Path a = read_pth(entry.path().string());
    const std::string out = at(entry.path().filename().string());
    write_pth(out, a);
    EXPECT_NE(slurp(out).find("\n<format version=\"1.0\" />\n<path id="), std::string::npos);
    expect_same(a, read_pth(out));
  }
  for (const auto& entry : fs::directory_iterator(kDemo + "/Segmentations")) {
    if (entry.path().extension() != ".ctgr") continue;
    const ContourGroup a = read_ctgr(entry.path().string());
    const std::string out = at(entry.path().filename().string());
    write_ctgr(out, a);
    const std::string text = slurp(out);
    EXPECT_NE(text.find("\n<format version=\"1.0\" />\n<contourgroup path_name="),
              std::string::npos);
    EXPECT_NE(text.find("\n        <lofting_parameters "), std::string::npos);  // 4-space indent
    expect_same(a, read_ctgr(out));
  }
}

TEST_F(SimVascularTest, NewerHeaderReads) {
  spit(at("vessel.pth"), kNewPath);
  const Path p = read_pth(at("vessel.pth"));
  EXPECT_EQ(p.header, HeaderStyle::kVersionAttribute);
  EXPECT_EQ(attribute(p.attributes, "version", "none"), "none");
  EXPECT_EQ(attribute(p.attributes, "id"), "3");
  ASSERT_EQ(p.points.size(), 2u);
  EXPECT_EQ(p.points[1].pos, Vec3(0.1, 1e-300, -3.3333333333333335));
  EXPECT_EQ(p.points[1].rotation, Vec3(0, -1, 0));
  EXPECT_THROW(write_pth(at("no-such-folder/vessel.pth"), p), std::runtime_error);
}

TEST_F(SimVascularTest, NewerHeaderWritesVersionAttribute) {
  spit(at("vessel.pth"), kNewPath);
  spit(at("group.ctgr"), kNewGroup);
  const Path p = read_pth(at("vessel.pth"));
  const ContourGroup g = read_ctgr(at("group.ctgr"));
  EXPECT_EQ(g.header, HeaderStyle::kVersionAttribute);
  EXPECT_EQ(g.path_name(), "vessel & co");
  fs::create_directory(at("out"));
  write_pth(at("out/vessel.pth"), p);
  write_ctgr(at("out/group.ctgr"), g);
  for (const char* f : {"out/vessel.pth", "out/group.ctgr"}) {
    const std::string text = slurp(at(f));
    EXPECT_EQ(text.find("<format"), std::string::npos) << f;
    EXPECT_EQ(count(text, "version=\"1.0\""), 2u) << f;  // the declaration and the root
  }
  EXPECT_NE(slurp(at("out/group.ctgr")).find("path_name=\"vessel &amp; co\""), std::string::npos);
  expect_same(p, read_pth(at("out/vessel.pth")));
  expect_same(g, read_ctgr(at("out/group.ctgr")));
}

// ---- 3. Contour types -----------------------------------------------------

TEST(SimVascularDemo, EachContourTypeReads) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"circle", "Circle"}, {"polygon", "Polygon"},   {"spline-poly", "SplinePolygon"},
      {"levelset", "Contour"}, {"threshold", "Contour"}};
  for (const auto& [name, type] : cases) {
    const ContourGroup g = read_ctgr(kDemo + "/Segmentations/" + name + ".ctgr");
    ASSERT_FALSE(g.contours.empty()) << name;
    for (const Contour& c : g.contours) {
      EXPECT_EQ(c.type(), type) << name << " contour " << c.id;
      EXPECT_GE(c.contour_points.size(), 3u);
      EXPECT_GE(c.control_points.size(), 2u);  // centre and size handle at least
    }
  }
}

TEST_F(SimVascularTest, EllipseAndTensionPolygonRead) {
  spit(at("group.ctgr"), kNewGroup);
  const ContourGroup g = read_ctgr(at("group.ctgr"));
  ASSERT_EQ(g.contours.size(), 2u);
  EXPECT_EQ(g.contours[0].type(), "Ellipse");
  EXPECT_EQ(g.contours[0].contour_points.size(), 4u);
  EXPECT_EQ(g.contours[0].control_points[1], Vec3(2, 0, 0));
  EXPECT_EQ(g.contours[1].type(), "TensionPolygon");
  EXPECT_EQ(g.contours[1].id, 1);
  EXPECT_EQ(g.contours[1].path_point.pos, Vec3(0, 0, 1));
  EXPECT_EQ(g.contours[1].contour_points[2], Vec3(-1, 0, 1));
  EXPECT_EQ(attribute(g.lofting_parameters, "sampling"), "60");
}

// ---- 4. Bad input ---------------------------------------------------------

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST_F(SimVascularTest, MalformedXmlNamesFileAndLine) {
  spit(at("bad.pth"), replace(kNewPath, "            </path_points>\n", ""));
  const InputError e = input_error([&] { read_pth(at("bad.pth")); });
  EXPECT_NE(std::string(e.what()).find(at("bad.pth")), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("line"), std::string::npos) << e.what();
  EXPECT_EQ(e.record().rfind("line ", 0), 0u) << e.record();
}

TEST_F(SimVascularTest, ContourWithTwoPoints) {
  spit(at("two.ctgr"), replace(kNewGroup, "                <point id=\"2\" x=\"-1\" y=\"0\" z=\"1\" />\n", ""));
  const InputError e = input_error([&] { read_ctgr(at("two.ctgr")); });
  EXPECT_EQ(e.record(), "contour 1");
  EXPECT_NE(std::string(e.what()).find("has 2 contour points; a contour needs at least 3"),
            std::string::npos)
      << e.what();
  EXPECT_NE(std::string(e.what()).find("two.ctgr"), std::string::npos);
}

TEST_F(SimVascularTest, NonNumericCoordinate) {
  spit(at("nan.pth"), replace(kNewPath, "<pos x=\"0.1\"", "<pos x=\"0.1cm\""));
  EXPECT_EQ(input_error([&] { read_pth(at("nan.pth")); }).record(), "path point 1");
  spit(at("nan.ctgr"), replace(kNewGroup, "x=\"-2\"", "x=\"\""));
  EXPECT_EQ(input_error([&] { read_ctgr(at("nan.ctgr")); }).record(), "contour 0");
}

TEST_F(SimVascularTest, MissingElement) {
  spit(at("missing.ctgr"), replace(kNewGroup, "<tangent x=\"0\" y=\"0\" z=\"1\" />", ""));
  const InputError e = input_error([&] { read_ctgr(at("missing.ctgr")); });
  EXPECT_EQ(e.record(), "contour 0");
  EXPECT_NE(std::string(e.what()).find("tangent"), std::string::npos) << e.what();
  spit(at("empty.pth"), "<?xml version=\"1.0\" ?>\n<format version=\"1.0\" />\n");
  EXPECT_NE(std::string(input_error([&] { read_pth(at("empty.pth")); }).what()).find("<path>"),
            std::string::npos);
}

TEST_F(SimVascularTest, MissingFileAndFolder) {
  const InputError e = input_error([&] { read_ctgr(at("none.ctgr")); });
  EXPECT_EQ(e.file(), at("none.ctgr"));
  EXPECT_EQ(e.record(), "");
  EXPECT_NE(std::string(e.what()).find("file not found"), std::string::npos);
  EXPECT_EQ(input_error([&] { read_pth(at("none.pth")); }).file(), at("none.pth"));
  EXPECT_EQ(input_error([&] { read_project(at("p"), at("s")); }).file(), at("p"));
}

TEST_F(SimVascularTest, ProjectMatchesByNameThenId) {
  fs::create_directories(at("Paths"));
  fs::create_directories(at("Segmentations"));
  spit(at("Paths/main.pth"), kNewPath);  // path id 3
  spit(at("Segmentations/a.ctgr"), replace(kNewGroup, "vessel &amp; co", "main"));
  spit(at("Segmentations/b.ctgr"), kNewGroup);  // no such name: matched by path_id 3
  const auto branches = read_project(at("Paths"), at("Segmentations"));
  ASSERT_EQ(branches.size(), 2u);
  EXPECT_EQ(branches[0].name, "a");
  EXPECT_EQ(branches[1].name, "b");
  for (const Branch& b : branches) {
    EXPECT_EQ(b.path_file, at("Paths/main.pth"));
    EXPECT_EQ(b.path.points.size(), 2u);
  }

  spit(at("Segmentations/c.ctgr"), replace(kNewGroup, "path_id=\"3\"", "path_id=\"9\""));
  const InputError e = input_error([&] { read_project(at("Paths"), at("Segmentations")); });
  EXPECT_EQ(e.file(), at("Segmentations/c.ctgr"));
  EXPECT_EQ(e.record(), "path_name vessel & co");
  EXPECT_NE(std::string(e.what()).find("c.ctgr"), std::string::npos);
  EXPECT_NE(std::string(e.what()).find("matches no path in"), std::string::npos);
  EXPECT_EQ(read_project(at("Paths"), at("Segmentations"), {"b"}).size(), 1u);
}

}  // namespace
}  // namespace tunica::io::test
