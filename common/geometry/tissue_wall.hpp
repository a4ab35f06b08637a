// Tissue surface creation (paper Sec. 2.1.2): on every segmentation plane the
// exterior contour points lie on the rays from the lumen centroid (the mean
// of the contour points) through the lumen contour points, at (1 + delta)
// times the lumen distance. delta is the thickness-to-radius ratio, global,
// per branch or per contour.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "data/segmentation.hpp"

namespace tunica::geometry {

struct ThicknessRatio {
  double global = 0.1;
  std::map<std::string, double> branch;                     // branch -> delta
  std::map<std::string, std::map<int, double>> contour;     // branch -> contour id -> delta
  /// The most specific delta of a contour.
  double of(const std::string& branch_name, int contour_id) const;
  /// InputError (naming `case_file` and the key) for a branch or contour that
  /// the case does not have: a typo must not fall back to the global delta.
  void check_names(const std::vector<data::Branch>& branches, const std::string& case_file) const;
};

/// Reads case.yaml's `wall` section; every delta must be > 0 (InputError
/// naming the key otherwise).
ThicknessRatio read_thickness_ratio(const ConfigNode& wall);

/// The exterior contours: same paths, same planes, same contour ids and
/// attributes; points scaled from the centroid by (1 + delta). The groups are
/// named after the lumen ones.
std::vector<data::Branch> exterior_branches(const std::vector<data::Branch>& lumen,
                                          const ThicknessRatio& delta);

}  // namespace tunica::geometry
