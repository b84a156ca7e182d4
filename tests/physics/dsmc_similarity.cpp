// Similarity under gravity with a constant r (tests/physics/particles_similarity.cpp): g -> k^2 g and
// f -> k f at fixed stroke keep every length and scale speeds by k and times by 1/k. The DSMC's
// cells (from densities) and time step (from collision times and the period) follow the same
// rescaling, so P, T scale by k^2 and N_c, dI by k within the statistical errors.
#include <catch2/catch.hpp>

#include <fmt/core.h>

#include <cmath>

#include "core/io/scene_io.hpp"
#include "dsmc/solve.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;

TEST_CASE("dsmc: g x k^2 with f x k at fixed stroke scales P and T by k^2, N_c and dI by k (constant r)",
          "[dsmc][physics]") {
  const std::string text =
      "[box]\nwidth = 0.1\n[grains]\nlayers = 1.5\n[piston]\nfrequency = 16\n[gravity]\ng = 9.8\n"
      "[restitution]\nlaw = \"constant\"\nr = 0.9\n[run]\ncycles = 100\ntransient = 20\n";
  const double k = 1.5;
  Progress quiet;
  const Result a = dsmc::solve(parse_scene(text, "similarity", {}, vgas_test::dsmc_only()), RunControl{}, quiet);
  const Result b = dsmc::solve(
      parse_scene(text, "similarity", {fmt::format("gravity.g={}", 9.8 * k * k), fmt::format("piston.frequency={}", 16 * k)}, vgas_test::dsmc_only()),
      RunControl{}, quiet);
  REQUIRE(a.complete);
  REQUIRE(b.complete);
  for (auto [name, power] : {std::pair{obs::pressure, 2.0}, std::pair{obs::T_total, 2.0}, std::pair{obs::T_bed, 2.0},
                             std::pair{obs::lid_rate, 1.0}, std::pair{obs::lid_impulse, 1.0}}) {
    const Estimate x = a.get(name), y = b.get(name);
    const double ratio = y.value / x.value, expected = std::pow(k, power);
    const double err = ratio * std::hypot(x.relative_error(), y.relative_error());
    INFO(name << ": ratio " << ratio << " +- " << err << ", expected " << expected);
    CHECK(std::abs(ratio - expected) < 3 * err);
    CHECK(err < 0.05 * expected);  // the check means something
  }
}
