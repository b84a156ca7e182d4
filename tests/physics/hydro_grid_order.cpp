// Hydro grid error at the design order (issue 13), on the default scene (n = 2, 20 Hz, r(v)):
// the steady model's trapezoid collocation is second order; the cycle-resolved model's shock
// capturing (artificial viscosity spreading the shock the piston drives each cycle over a few
// cells) is first order. The order seen on three grids doubling in cells, from P and T_bed.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "core/io/scene_io.hpp"
#include "hydro/solve.hpp"
#include "tests/support/level_sections.hpp"
#include "tests/support/vibrated_bed.hpp"

using namespace vgas;

namespace {

Result run(const std::string& model, int cells, const std::string& walls = "normal") {
  const Scene s = parse_scene(vgas_test::vibrated_bed_toml() + "[restitution]\nlaw = \"velocity-dependent\"\n", "grid-order",
                              {"hydro.model=\"" + model + "\"", "hydro.cells=" + std::to_string(cells),
                               "hydro.wall_temperature=\"" + walls + "\""},
                              vgas_test::hydro_only());
  Progress quiet;
  return hydro::solve(s, RunControl{}, quiet);
}

// log2 of the ratio of successive differences on cells, 2 cells, 4 cells.
double observed_order(const std::string& model, int cells, const std::string& observable,
                      const std::string& walls = "normal") {
  const double f1 = run(model, cells, walls).get(observable).value, f2 = run(model, 2 * cells, walls).get(observable).value,
               f3 = run(model, 4 * cells, walls).get(observable).value;
  INFO(model << " " << observable << ": " << f1 << " " << f2 << " " << f3);
  REQUIRE(std::abs(f2 - f3) > 0);
  return std::log2((f1 - f2) / (f2 - f3));
}

}  // namespace

TEST_CASE("hydro steady: the grid error falls at second order", "[hydro][physics]") {
  // Measured: P 2.004, T_bed 2.000 (100, 200, 400 cells). The solver tolerance (1e-10) is far below
  // the differences (5e-7 relative at 200 -> 400 cells), so the order is the scheme's.
  for (const std::string ob : {"P", "T_bed"}) {
    const double p = observed_order("steady", 100, ob);
    INFO(ob << " observed order " << p);
    CHECK(std::abs(p - 2.0) < 0.1);
  }
}

TEST_CASE("hydro cycle-resolved: the grid error falls at first order", "[hydro][physics][slow]") {
  // The scheme's order, with walls that see the cell's T (a closure independent of the grid):
  // measured P 0.92, T_bed 1.11 (25, 50, 100 cells; `vgas accuracy`: 0.89 and 1.0 on 100, 200,
  // 400). The periodic
  // tolerance (1e-4 relative per cycle) is below the differences (0.4% relative between 50 and 100).
  for (const std::string ob : {"P", "T_bed"}) {
    const double p = observed_order("cycle", 25, ob, "isotropic");
    INFO(ob << " observed order " << p);
    CHECK(std::abs(p - 1.0) < 0.3);
  }
}

TEST_CASE("hydro cycle-resolved: with the walls at the normal temperature, grid doubling moves P and T_bed < 1%",
          "[hydro][physics][slow]") {
  // The default walls see the T_z the edge cell's velocity gradient implies, which the grid resolves
  // better as it is refined: the differences must fall and each doubling move P and T_bed < 1% (the
  // continuum's grid criterion, docs/hydro.md). Measured (the default scene): P 0.50187, 0.50253,
  // 0.50274, 0.50278 at 50, 100, 200, 400 cells (observed order 1.7-2.7), T_bed order 0.9-1.1.
  for (const std::string ob : {"P", "T_bed"}) {
    const double f1 = run("cycle", 50).get(ob).value, f2 = run("cycle", 100).get(ob).value,
                 f3 = run("cycle", 200).get(ob).value;
    INFO(ob << ": " << f1 << " " << f2 << " " << f3);
    CHECK(std::abs(f2 / f1 - 1) < 0.01);
    CHECK(std::abs(f3 / f2 - 1) < 0.01);
    CHECK(std::abs(f3 - f2) < std::abs(f2 - f1));
  }
}
