// Profile distances and the Knudsen map.
#include <catch2/catch.hpp>

#include <cmath>

#include "compare/knudsen_map.hpp"
#include "compare/profile_distance.hpp"
#include "core/kinetic.hpp"
#include "core/scene_io.hpp"

using namespace vgas::compare;

TEST_CASE("the profile distance is zero for identical profiles and symmetric", "[compare][profiles]") {
  std::vector<double> z, a, b;
  for (int i = 0; i < 50; ++i) {
    z.push_back(0.001 * i);
    a.push_back(std::exp(-z.back() / 0.01));
    b.push_back(1.1 * std::exp(-z.back() / 0.012));
  }
  CHECK(profile_distance(z, a, z, a) == 0.0);
  const double ab = profile_distance(z, a, z, b), ba = profile_distance(z, b, z, a);
  CHECK(ab > 0.05);
  CHECK(ab == Approx(ba).epsilon(1e-12));
  // A uniform 10% scale difference gives 0.1 / 1.05.
  std::vector<double> c;
  for (double v : a) c.push_back(1.1 * v);
  CHECK(profile_distance(z, a, z, c) == Approx(0.1 / 1.05).epsilon(1e-9));
  // Different grids: b on a finer grid of the same function gives ~0 (linear interpolation error only).
  std::vector<double> zf, af;
  for (int i = 0; i < 491; ++i) zf.push_back(0.0001 * i), af.push_back(std::exp(-zf.back() / 0.01));
  CHECK(profile_distance(z, a, zf, af) < 1e-3);
}

TEST_CASE("the Knudsen map of an isothermal barometric profile is l / (T / m g)", "[compare][profiles]") {
  const vgas::Scene s = vgas::parse_scene("[gravity]\ng = 9.8\n", "kn-test");
  vgas::ProfileSet p;
  const double T = 1e-5, n0 = 1e4;  // dilute: chi ~ 1
  for (int i = 0; i < 40; ++i) {
    p.z.push_back(0.0005 * i);
    p.field["n"].push_back(n0 * std::exp(-s.grains.mass * 9.8 * p.z.back() / T));
    p.field["T"].push_back(T);
  }
  const auto kn = knudsen_profile(p, s);
  const double height = T / (s.grains.mass * 9.8);
  for (std::size_t i = 0; i < kn.size(); ++i) {
    const double nu = vgas::area_fraction_of(p.field["n"][i], s.grains.diameter);
    const double l = 1 / (std::sqrt(8.0) * p.field["n"][i] * s.grains.diameter * vgas::pair_correlation(nu));
    CHECK(kn[i] == Approx(l / height).epsilon(0.02));  // n/|n'| = T/(m g) up to the difference quotient
  }
}
