// Pair correlation at contact and area fraction (docs/physics.md §4), and the scene's Knudsen estimate.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "core/io/scene_io.hpp"
#include "core/model/kinetic.hpp"

using namespace vgas;

TEST_CASE("Henderson's chi below freezing, a form diverging at random close packing above", "[kinetic]") {
  auto henderson = [](double nu) { return (1 - 7 * nu / 16) / ((1 - nu) * (1 - nu)); };
  CHECK(pair_correlation(0.0) == 1.0);
  for (double nu : {0.01, 0.1, 0.3, 0.5, 0.68}) CHECK(pair_correlation(nu) == Approx(henderson(nu)).epsilon(1e-15));
  // Dilute limit: chi = 1 + (25/16) nu + O(nu^2).
  CHECK((pair_correlation(1e-6) - 1) / 1e-6 == Approx(25.0 / 16.0).epsilon(1e-5));
  // Continuous at nu_f = 0.69.
  const double below = pair_correlation(std::nextafter(freezing_fraction, 0.0)),
               above = pair_correlation(freezing_fraction);
  CHECK(above == Approx(below).epsilon(1e-12));
  CHECK(above == Approx(henderson(0.69)).epsilon(1e-12));
  // Above: chi_H(nu_f) (nu_c - nu_f) / (nu_c - nu), diverging at nu_c = 0.82.
  CHECK(pair_correlation(0.75) == Approx(henderson(0.69) * 0.13 / 0.07).epsilon(1e-12));
  CHECK(pair_correlation(0.82 - 1e-9) > 1e8);
  // Monotone increasing, so the equation of state can be inverted.
  double previous = 0;
  for (double nu = 0; nu < 0.8199; nu += 0.001) {
    CHECK(pair_correlation(nu) > previous);
    previous = pair_correlation(nu);
  }
  CHECK(area_fraction_of(1e5, 0.002) == Approx(std::numbers::pi * 1e5 * 4e-6 / 4).epsilon(1e-15));
}

TEST_CASE("the scene's Knudsen estimate: mean free path at mean density over the box height", "[kinetic]") {
  const Scene s = parse_scene("[grains]\nlayers = 2\n", "k.toml");
  const double d = 0.002, z_lid = 0.0125 + 0.004 + 0.015, n = 200 / (0.2 * z_lid);
  const double nu = std::numbers::pi * n * d * d / 4;
  CHECK(s.area_fraction() == Approx(nu).epsilon(1e-14));
  const double l = 1 / (std::sqrt(8.0) * n * d * pair_correlation(nu));
  CHECK(s.knudsen_estimate() == Approx(l / z_lid).epsilon(1e-14));
  // Fewer layers: more dilute, larger Knudsen number.
  CHECK(parse_scene("[grains]\nlayers = 0.25\n", "k.toml").knudsen_estimate() > 4 * s.knudsen_estimate());
}
