// The steady model's walls as objects (hydro/boundary.hpp): each wall's operations against its
// formula, and a test-only wall taken through the same generic path as the registered ones (adding a
// wall is its file and its entry in hydro/wall_flux.hpp; the model asks only `Boundary`).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <optional>

#include "hydro/wall_flux.hpp"

using namespace vgas;
using namespace vgas::hydro;

namespace {
constexpr double m = 3e-5;

// A test-only wall: a heater that feeds a fixed power Q into the gas whatever its state, loses
// nothing, and reflects elastically.
struct HeaterWall {
  double Q;
  double power_into_gas(double, double) const { return Q; }
  WallPower power_split(double, double) const { return {Q, 0.0}; }
  std::optional<double> fixed_temperature() const { return std::nullopt; }
  double mean_impulse(double T, double mass) const { return 2.0 * std::sqrt(mass * T) * std::sqrt(std::numbers::pi / 2.0); }
};
}  // namespace

static_assert(SteadyWall<PistonWall> && !SteadyLid<PistonWall>);
static_assert(SteadyLid<LidWall> && SteadyLid<IsothermalWall> && SteadyLid<HeaterWall>);
// A lid observable is asked only of walls that can give it.
template <class B>
concept GivesImpulse = requires(const B& w) { w.mean_impulse(1.0, 1.0); };
static_assert(GivesImpulse<TopWall> && !GivesImpulse<BottomWall>);

TEST_CASE("The piston wall: its boundary term is n <Pi>, split into work and loss", "[hydro][walls]") {
  const BottomWall bottom = PistonWall(VelocityDependentRestitution{0.95, 0.3}, ParabolicPiston{0.5, 1.0}, m);
  const auto& wall = std::get<PistonWall>(bottom.variant());
  for (double T_over_m : {1e-4, 0.05, 2.0}) {
    const double T = m * T_over_m, n = 2e4;
    const auto pd = wall.per_density(T);
    CHECK(bottom.power_into_gas(n, T) == n * pd.net());
    CHECK(bottom.power_split(n, T).work == n * pd.work);
    CHECK(bottom.power_split(n, T).loss == n * pd.loss);
  }
  CHECK(!bottom.fixed_temperature());
}

TEST_CASE("The lid: the loss D leaves the gas, Delta I is its impulse per collision", "[hydro][walls]") {
  const LidWall lid(ConstantRestitution{0.7}, m);
  const TopWall top = lid;
  const double n = 1e4, T = 2e-6;
  const double D = 0.51 * n * T * std::sqrt(T / (2 * std::numbers::pi * m));
  CHECK(top.power_into_gas(n, T) == Approx(-D));
  CHECK(top.power_split(n, T).work == 0.0);
  CHECK(top.power_split(n, T).loss == Approx(D));
  CHECK(top.mean_impulse(T, m) == lid.impulse_per_collision(T));
  CHECK(!top.fixed_temperature());
}

TEST_CASE("The isothermal wall fixes the temperature and adds no boundary term", "[hydro][walls]") {
  const TopWall top = IsothermalWall{4e-6};
  const BottomWall bottom = IsothermalWall{4e-6};
  REQUIRE(top.fixed_temperature());
  CHECK(*top.fixed_temperature() == 4e-6);
  CHECK(*bottom.fixed_temperature() == 4e-6);
  CHECK(bottom.power_into_gas(1e4, 1e-6) == 0.0);
  CHECK(bottom.power_split(1e4, 1e-6).work == 0.0);
  // Specular reflection: the elastic lid's Delta I.
  const double T = 5e-6;
  CHECK(top.mean_impulse(T, m) == Approx(LidWall(ConstantRestitution{1.0}, m).impulse_per_collision(T)).epsilon(1e-14));
}

TEST_CASE("A new wall type goes through the generic path with no other code", "[hydro][walls]") {
  using Walls = Boundary<HeaterWall, LidWall, IsothermalWall>;
  const Walls heater = HeaterWall{0.25};
  CHECK(heater.power_into_gas(1e4, 1e-6) == 0.25);
  CHECK(heater.power_split(1e4, 1e-6).work == 0.25);
  CHECK(!heater.fixed_temperature());
  CHECK(heater.mean_impulse(1e-6, m) == Approx(2.0 * std::sqrt(m * 1e-6) * std::sqrt(std::numbers::pi / 2.0)));
  // The registered walls behave the same behind the wider list.
  const LidWall lid(ConstantRestitution{0.7}, m);
  const Walls as_lid = lid;
  CHECK(as_lid.power_into_gas(1e4, 2e-6) == -lid.loss(1e4, 2e-6));
  CHECK(*Walls(IsothermalWall{3e-6}).fixed_temperature() == 3e-6);
}
