#include "geometry/radius_field.hpp"

#include <algorithm>
#include <cmath>

#include <stdexcept>

namespace tunica::geometry {

RadiusField::RadiusField(const std::vector<std::vector<Section>>& branches, double slope)
    : slope_(slope), smallest_(INFINITY), largest_(0) {
  for (const auto& sections : branches) {
    if (sections.empty()) throw std::invalid_argument("RadiusField: a branch without sections");
    auto& cones = branches_.emplace_back();
    // A branch of one section is a sphere about its centroid (a cone of length 0).
    for (size_t k = 0; k + 1 < std::max<size_t>(sections.size(), 2); ++k) {
      const Section& s = sections[k];
      const Section& t = sections[std::min(k + 1, sections.size() - 1)];
      cones.push_back({s.centroid, t.centroid - s.centroid, s.radius, t.radius});
    }
    for (const Section& s : sections) smallest_ = std::min(smallest_, s.radius), largest_ = std::max(largest_, s.radius);
  }
}

double RadiusField::operator()(const Vec3& x) const {
  double best = INFINITY;
  const auto candidate = [&](const Cone& c, double t) {
    const double r = c.ra + t * (c.rb - c.ra);
    const double d = (x - c.a - t * c.axis).norm();
    best = std::min(best, r + slope_ * std::max(0.0, d - r));
  };
  for (const auto& cones : branches_) {
    double before = 0;  // the previous cone's axial parameter
    for (size_t k = 0; k < cones.size(); ++k) {
      const Cone& c = cones[k];
      const double len2 = c.axis.squaredNorm();
      const double t = len2 > 0 ? (x - c.a).dot(c.axis) / len2 : 0.0;
      if (t >= 0 && t <= 1) candidate(c, t);
      // Past a cone's start: the branch's start, or the outer side of a bend
      // (past the previous cone's end too): the section there.
      else if (t < 0 && (k == 0 || before > 1)) candidate(c, 0);
      else if (t > 1 && k + 1 == cones.size()) candidate(c, 1);
      before = t;
    }
  }
  return best;
}

}  // namespace tunica::geometry
