// The solver ladder (Newton full steps -> line search -> IDA pseudo-transient stages -> Newton),
// and the continuation in N, each reaching the same solution as plain Newton.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/io/scene_io.hpp"
#include "hydro/initial_guess.hpp"
#include "hydro/mass_continuation.hpp"
#include "hydro/steady_solver.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;
using namespace vgas::hydro;

namespace {
struct Setup {
  Scene scene = default_scene({"restitution.law=constant", "restitution.r=0.9", "hydro.cells=60"}, vgas_test::hydro_only());
  GranularGas gas{scene.grains.mass, scene.grains.diameter, scene.restitution, false};
  HydroModel model{gas,
                   PistonWall(scene.wall_law(), scene.piston_motion(), scene.grains.mass),
                   LidWall(scene.wall_law(), scene.grains.mass), MassGrid::graded(hydro::settings(scene).cells, 1.0),
                   ModelGeometry{scene.disk_count() / scene.box.width, 0.0, scene.lid_height(), scene.gravity_g()}};
  double T0 = *dilute_balance_temperature(model);
};
double lid_pressure(const HydroModel& model, const std::vector<double>& y) { return model.fields(y.data()).p_lid; }
}  // namespace

TEST_CASE("Pseudo-transient continuation (IDA) rescues a Newton that is given too few iterations", "[hydro][solver]") {
  Setup s;
  std::vector<double> reference = isothermal_state(s.model, s.T0);
  SteadySolver plain(s.model, SolverOptions{});
  REQUIRE(plain.solve(reference).converged);

  SolverOptions starved;
  starved.max_newton_iterations = 3;  // fails from the far guess below, converges near the solution
  std::vector<double> y = isothermal_state(s.model, 30.0 * s.T0);
  SteadySolver ladder(s.model, starved);
  const SolverStats stats = ladder.solve(y);
  INFO("path " << stats.path << " failure " << stats.failure);
  CHECK(stats.path.find("ida") != std::string::npos);
  CHECK(stats.fallbacks_used > 0);
  CHECK(stats.pseudo_steps > 0);
  REQUIRE(stats.converged);
  CHECK(lid_pressure(s.model, y) == Approx(lid_pressure(s.model, reference)).epsilon(1e-8));
}

TEST_CASE("Continuation in N reaches the same solution as plain Newton", "[hydro][solver]") {
  Setup s;
  std::vector<double> y;
  SolverStats stats;
  const auto uniform = s.model.grid().s;
  REQUIRE(continue_in_mass(s.model, SolverOptions{}, y, stats));
  CHECK(stats.fallbacks_used > 0);
  CHECK(s.model.geometry().mass_per_width == Approx(s.scene.disk_count() / s.scene.box.width));
  // The continuation regrids as it goes: compare with plain Newton on the grid it ended on.
  CHECK(s.model.grid().s != uniform);
  std::vector<double> reference = isothermal_state(s.model, s.T0);
  SteadySolver plain(s.model, SolverOptions{});
  REQUIRE(plain.solve(reference).converged);
  CHECK(lid_pressure(s.model, y) == Approx(lid_pressure(s.model, reference)).epsilon(1e-8));
}

TEST_CASE("A failed solve returns a finite best state and says why", "[hydro][solver]") {
  Setup s;
  SolverOptions hopeless;
  hopeless.max_newton_iterations = 1;
  hopeless.allow_pseudo_transient = false;
  std::vector<double> y = isothermal_state(s.model, 1e3 * s.T0);
  SteadySolver solver(s.model, hopeless);
  const SolverStats stats = solver.solve(y);
  CHECK_FALSE(stats.converged);
  CHECK_FALSE(stats.failure.empty());
  CHECK(std::isfinite(stats.residual_norm));
  for (double v : y) CHECK(std::isfinite(v));
}
