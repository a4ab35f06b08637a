#include "fem/quadrature.hpp"

#include <cmath>
#include <stdexcept>

namespace tunica::fem {
namespace {

// Points are given by barycentric coordinates (l0, l1, l2, l3), xi = (l1, l2, l3);
// a rule is a list of orbits: all distinct permutations of one point, one weight.
class TetBuilder {
 public:
  TetBuilder(const char* name, int degree) {
    q_.name = name;
    q_.degree = degree;
  }
  TetBuilder& centroid(double w) { return add(Vec3::Constant(0.25), w); }
  // (a, b, b, b) and permutations: 4 points.
  TetBuilder& orbit4(double a, double w) {
    const double b = (1.0 - a) / 3.0;
    add({b, b, b}, w);
    add({a, b, b}, w);
    add({b, a, b}, w);
    return add({b, b, a}, w);
  }
  // (a, a, b, b) and permutations: 6 points.
  TetBuilder& orbit6(double a, double w) {
    const double b = 0.5 - a;
    add({a, b, b}, w);  // l0 = a
    add({b, a, b}, w);
    add({b, b, a}, w);
    add({b, a, a}, w);  // l0 = b
    add({a, b, a}, w);
    return add({a, a, b}, w);
  }
  TetQuadrature done() const { return q_; }

 private:
  TetBuilder& add(const Vec3& xi, double w) {
    const auto i = size_t(q_.n_points++);
    q_.xi.at(i) = xi;
    q_.weight[i] = w;
    q_.shape[i] = tet_shape(xi);
    return *this;
  }
  TetQuadrature q_;
};

TetQuadrature make_tet(TetRule rule) {
  constexpr double v = 1.0 / 6.0;  // reference volume
  switch (rule) {
    case TetRule::kPoints1:
      return TetBuilder("tet-1", 1).centroid(v).done();
    case TetRule::kPoints4:  // a = (5 + 3 sqrt 5)/20
      return TetBuilder("tet-4", 2).orbit4((5.0 + 3.0 * std::sqrt(5.0)) / 20.0, v / 4.0).done();
    case TetRule::kPoints5:  // (1/2, 1/6, 1/6, 1/6)
      return TetBuilder("tet-5", 3).centroid(-0.8 * v).orbit4(0.5, 0.45 * v).done();
    case TetRule::kPoints11: {  // Keast's 11-point rule: a6 = (1 + sqrt(5/14))/4
      const double a6 = (1.0 + std::sqrt(5.0 / 14.0)) / 4.0;
      return TetBuilder("tet-11", 4)
          .centroid(-74.0 / 5625.0)
          .orbit4(11.0 / 14.0, 343.0 / 45000.0)
          .orbit6(a6, 56.0 / 2250.0)
          .done();
    }
  }
  throw std::out_of_range("unknown tetrahedron rule");
}

TriQuadrature make_tri(TriRule rule) {
  TriQuadrature q;
  auto add = [&q](double x, double y, double w) {
    const auto i = size_t(q.n_points++);
    q.xi.at(i) = {x, y};
    q.weight[i] = w;
    q.shape[i] = tri_shape(q.xi[i]);
  };
  switch (rule) {
    case TriRule::kPoints1:
      q.name = "tri-1", q.degree = 1;
      add(1.0 / 3.0, 1.0 / 3.0, 0.5);
      return q;
    case TriRule::kPoints3:
      q.name = "tri-3", q.degree = 2;
      add(1.0 / 6.0, 1.0 / 6.0, 1.0 / 6.0);
      add(2.0 / 3.0, 1.0 / 6.0, 1.0 / 6.0);
      add(1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0);
      return q;
  }
  throw std::out_of_range("unknown triangle rule");
}

}  // namespace

const TetQuadrature& tet_quadrature(TetRule rule) {
  // Built once, thread-safe (magic statics), never modified.
  static const std::array<TetQuadrature, 4> rules = {make_tet(TetRule::kPoints1), make_tet(TetRule::kPoints4),
                                                     make_tet(TetRule::kPoints5), make_tet(TetRule::kPoints11)};
  return rules.at(size_t(rule));
}

const TetQuadrature& tet_quadrature_for_degree(int degree) {
  static constexpr TetRule by_degree[] = {TetRule::kPoints1, TetRule::kPoints1, TetRule::kPoints4,
                                          TetRule::kPoints5, TetRule::kPoints11};
  if (degree < 0 || degree > 4)
    throw std::out_of_range("no tetrahedron rule of degree " + std::to_string(degree) + " (0..4)");
  return tet_quadrature(by_degree[degree]);
}

const TriQuadrature& tri_quadrature(TriRule rule) {
  static const std::array<TriQuadrature, 2> rules = {make_tri(TriRule::kPoints1), make_tri(TriRule::kPoints3)};
  return rules.at(size_t(rule));
}

}  // namespace tunica::fem
