// Profile distances and the Knudsen map.
#include <catch2/catch.hpp>

#include <cmath>

#include "compare/knudsen_map.hpp"
#include "compare/levels.hpp"
#include "compare/phase_comparison.hpp"
#include "compare/profile_distance.hpp"
#include "core/io/scene_io.hpp"
#include "core/model/kinetic.hpp"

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
  const vgas::Scene s = vgas::parse_scene("[gravity]\ng = 9.8\n", "kn-test", {}, vgas::compare::scene_sections());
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

namespace {
// A result with one phase set per entry of `centres`: a top-hat of n0 over [c - w, c + w] at T.
vgas::Result top_hats(const std::vector<double>& centres, double w, double n0, double T) {
  vgas::Result r;
  r.profiles.emplace_back();  // the time average (unused by the phase comparison)
  for (std::size_t k = 0; k < centres.size(); ++k) {
    vgas::ProfileSet p;
    p.phase_lo = double(k) / centres.size();
    p.phase_hi = double(k + 1) / centres.size();
    for (int b = 0; b < 100; ++b) {
      p.z.push_back(0.0005 * (b + 0.5));
      const bool in = std::abs(p.z.back() - centres[k]) < w;
      p.field["n"].push_back(in ? n0 : 0.0);
      p.field["T"].push_back(in ? T : std::nan(""));
    }
    r.profiles.push_back(p);
  }
  return r;
}
}  // namespace

TEST_CASE("the phase comparison: z_cm per phase, thermal T_bed, relative L1 distance of n", "[compare][profiles]") {
  LevelComparison c;
  c.reference = "particles";
  c.results["particles"] = top_hats({0.010, 0.020, 0.030, 0.020}, 0.004, 1e4, 2e-6);
  // Shifted by one bin (0.5 mm) at the second phase, twice as dense at the third.
  vgas::Result other = top_hats({0.010, 0.0205, 0.030, 0.020}, 0.004, 1e4, 3e-6);
  for (double& n : other.profiles[3].field["n"]) n *= 2;
  c.results["hydro"] = other;
  c.results["steady"] = vgas::Result{};  // no phase sets: left out
  const PhaseComparison p = compare_phases(c);
  REQUIRE(p.phase.size() == 4);
  CHECK(p.phase[0] == Approx(0.125));
  CHECK(p.z_cm.count("steady") == 0);
  CHECK(p.z_cm.at("particles")[1] == Approx(0.020).epsilon(1e-9));
  CHECK(p.z_cm.at("hydro")[1] == Approx(0.0205).epsilon(1e-9));
  CHECK(p.thermal_T_bed.at("particles") == Approx(2e-6));
  CHECK(p.thermal_T_bed.at("hydro") == Approx(3e-6));
  REQUIRE(p.n_distance.count("hydro"));
  CHECK(p.n_distance.count("particles") == 0);
  const auto& d = p.n_distance.at("hydro");
  CHECK(d[0] == 0.0);
  // 16 bins wide: a one-bin shift leaves one bin on each side unmatched, 2/16; doubling gives 1.
  CHECK(d[1] == Approx(2.0 / 16.0));
  CHECK(d[2] == Approx(1.0));
  CHECK(phase_markdown(p, c).find("| 0.375 |") != std::string::npos);
}
