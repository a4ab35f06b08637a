// A SimVascular segmentation as data: paths (.pth) and their contour groups
// (.ctgr), every attribute kept as text in file order so that io/simvascular
// writes back what it read; a branch pairs a path with its contours.
#pragma once
#include <Eigen/Core>

#include <string>
#include <utility>
#include <vector>

namespace tunica::data {

using Vec3 = Eigen::Vector3d;
/// Attributes of an XML element, in file order, values verbatim.
using Attributes = std::vector<std::pair<std::string, std::string>>;

/// Value of attribute `name`, or `fallback`.
std::string attribute(const Attributes& a, const std::string& name,
                      const std::string& fallback = "");
void set_attribute(Attributes& a, const std::string& name, const std::string& value);

enum class HeaderStyle { kFormatElement, kVersionAttribute };

struct PathPoint {
  int id = 0;
  Vec3 pos = Vec3::Zero();
  Vec3 tangent = Vec3::Zero();
  Vec3 rotation = Vec3::Zero();  // a perpendicular to tangent; not transported, may flip
};

struct Path {
  std::string name;               // from the file name (aorta.pth -> "aorta")
  HeaderStyle header = HeaderStyle::kFormatElement;
  Attributes attributes;          // of <path> (id, method, spacing, ...; "version" excluded)
  int timestep = 0;
  Attributes element_attributes;  // of <path_element>
  std::vector<Vec3> control_points;
  std::vector<int> control_ids;
  std::vector<PathPoint> points;  // <path_points>
};

struct Contour {
  int id = 0;
  Attributes attributes;        // of <contour> (id, type, method, closed, ...)
  PathPoint path_point;         // the path point whose plane it lies on
  std::vector<Vec3> control_points;
  std::vector<int> control_ids;
  std::vector<Vec3> contour_points;  // the sampled closed contour (no repeated end point)
  std::vector<int> contour_ids;
  // Some SimVascular files repeat contour_points[0] at the end; the reader drops
  // that point and keeps its id here so the writer restores it (-1: none).
  int closing_point_id = -1;
  std::string type() const { return attribute(attributes, "type"); }
};

struct ContourGroup {
  std::string name;                   // from the file name
  HeaderStyle header = HeaderStyle::kFormatElement;
  Attributes attributes;              // of <contourgroup> (path_name, path_id, ...)
  int timestep = 0;
  Attributes lofting_parameters;      // of <lofting_parameters>
  std::vector<Contour> contours;
  std::string path_name() const { return attribute(attributes, "path_name"); }
};

/// One vessel branch: a path and its contours.
struct Branch {
  std::string name;
  Path path;
  ContourGroup contours;
  std::string path_file, ctgr_file;
};

}  // namespace tunica::data
