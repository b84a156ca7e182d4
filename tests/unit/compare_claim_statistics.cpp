// The statistics of the paper's claims on cases whose answers are known in closed form:
// Holm's step-down procedure, the weighted trend, the chi-square test of constancy and the vertex
// of a maximum.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "compare/claim_statistics.hpp"

using namespace vgas::compare;

TEST_CASE("claim statistics: Holm-Bonferroni rejects step-down and stops at the first retained", "[compare][paper]") {
  // Sorted 0.005, 0.01, 0.03, 0.04 against 0.05/4, 0.05/3, 0.05/2, 0.05/1: the first two fall.
  CHECK(holm_rejections({0.01, 0.04, 0.03, 0.005}, 0.05) == 2);
  // Plain Bonferroni would reject only the first (0.01 > 0.0125); Holm also the second.
  CHECK(holm_rejections({0.005, 0.015}, 0.05) == 2);
  CHECK(holm_rejections({0.02, 0.03}, 0.05) == 2);  // 0.02 <= 0.025, then 0.03 <= 0.05
  CHECK(holm_rejections({0.03, 0.04}, 0.05) == 0);  // 0.03 > 0.025: none
  CHECK(holm_rejections({}, 0.05) == 0);
  // At the claims' family level, a 3.5-sigma tail among 16 tests survives nothing; 5 sigma does.
  CHECK(holm_rejections(std::vector<double>(16, one_sided_p(3.5))) == 0);
  CHECK(holm_rejections({one_sided_p(5), 0.5, 0.5}) == 1);
  CHECK(one_sided_p(3) == Approx(family_alpha).epsilon(0.01));
}

TEST_CASE("claim statistics: the weighted trend of a straight line and its standard error", "[compare][paper]") {
  const Trend t = weighted_trend({0, 1, 2, 3}, {1, -1, -3, -5}, {0.1, 0.1, 0.1, 0.1});
  CHECK(t.slope == Approx(-2).margin(1e-12));
  // Equal errors: var(slope) = sigma^2 / sum (x - mean)^2 = 0.01 / 5.
  CHECK(t.slope_stderr == Approx(std::sqrt(0.01 / 5)));
  CHECK_THROWS(weighted_trend({0, 1}, {0, 1}, {1, 1}));
}

TEST_CASE("claim statistics: chi-square test of a constant", "[compare][paper]") {
  CHECK(constancy_p({1, 1, 1}, {0.1, 0.1, 0.1}) == Approx(1));
  // chi^2 = 50 on 1 degree of freedom.
  CHECK(constancy_p({0, 1}, {0.1, 0.1}) < 1e-10);
  // chi^2 = 2 on 1 degree of freedom: p = 0.157.
  CHECK(constancy_p({0, 0.2}, {0.1, 0.1}) == Approx(0.1573).epsilon(1e-3));
}

TEST_CASE("claim statistics: the vertex of a parabola through three points, with its errors", "[compare][paper]") {
  const double x[3] = {-1, 0, 1}, y[3] = {2 - 1.69, 2 - 0.09, 2 - 0.49}, e[3] = {0.01, 0.01, 0.01};
  const Vertex v = parabola_vertex(x, y, e);
  REQUIRE(v.valid);
  CHECK(v.x == Approx(0.3));
  CHECK(v.y == Approx(2));
  // x* = (y+ - y-) / (2 (2 y0 - y+ - y-)) for x = -1, 0, 1: d x*/d y+ etc. at curvature 2 y0 - y+ - y- = 2.
  const double c = 2 * y[1] - y[2] - y[0], dp = (1 / (2 * c)) + (y[2] - y[0]) / (2 * c * c), dm = -(1 / (2 * c)) + (y[2] - y[0]) / (2 * c * c),
               d0 = -2 * (y[2] - y[0]) / (2 * c * c);
  CHECK(v.x_stderr == Approx(0.01 * std::sqrt(dp * dp + dm * dm + d0 * d0)).epsilon(1e-4));
  const double up[3] = {0, 1, 3};
  CHECK_FALSE(parabola_vertex(x, up, e).valid);
}
