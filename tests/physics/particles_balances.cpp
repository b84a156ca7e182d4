// Momentum and energy balances in steady vibrated runs with gravity (docs/physics.md §3): the mean
// piston force per length equals P + N m g / L, and the power injected by the piston equals the
// power dissipated, within the runs' standard errors. Also the exact bookkeeping identities.
#include <catch2/catch.hpp>

#include "particles_support.hpp"
#include "tests/support/vibrated_bed.hpp"

using namespace vgas;
using namespace particles_test;

namespace {
std::string steady_scene(const std::string& law) {
  return vgas_test::vibrated_bed_toml() + law + R"(
[run]
cycles = 200
transient = 30
batches = 20
)";
}
void check_balances(const Result& r) {
  REQUIRE(r.complete);
  const Estimate F = r.get(obs::piston_force), P = r.get(obs::pressure);
  const double weight = r.diagnostics.at("weight_per_length");
  const double mom = r.diagnostics.at("momentum_imbalance"), mom_err = r.diagnostics.at("momentum_imbalance_stderr");
  INFO("piston force " << F.value << " +- " << F.stderr_ << ", P + N m g / L = " << P.value + weight << " (P = " << P.value
                       << " +- " << P.stderr_ << "), imbalance " << mom << " +- " << mom_err);
  CHECK(std::abs(mom) < 4 * mom_err);
  CHECK(mom_err < 0.02 * F.value);  // enough power to see a 10% violation
  const double en = r.diagnostics.at("energy_imbalance"), en_err = r.diagnostics.at("energy_imbalance_stderr");
  const Estimate inj = r.power.at(power::injected), dis = r.power.at(power::dissipated);
  INFO("injected " << inj.value << " +- " << inj.stderr_ << " W, dissipated " << dis.value << " +- " << dis.stderr_
                   << " W (disks " << r.power.at(power::disks).value << ", lid " << r.power.at(power::lid).value
                   << ", piston " << r.power.at(power::piston).value << "), imbalance " << en << " +- " << en_err);
  CHECK(std::abs(en) < 4 * en_err);
  CHECK(en_err < 0.02 * inj.value);
  CHECK(r.power.at(power::disks).value > 0);
  CHECK(r.power.at(power::lid).value > 0);
  CHECK(r.power.at(power::piston).value > 0);
  // Bookkeeping: impulses equal the momentum change, work equals losses plus stored energy (round-off).
  CHECK(std::abs(r.diagnostics.at("momentum_identity_residual")) < 1e-10);
  CHECK(std::abs(r.diagnostics.at("energy_identity_residual")) < 1e-10);
}
}  // namespace

TEST_CASE("particles: momentum and energy balances with r(v)", "[particles][physics]") {
  check_balances(run_scene(steady_scene("[restitution]\nlaw = \"velocity-dependent\"\n")));
}

TEST_CASE("particles: momentum and energy balances with r = 0.95", "[particles][physics]") {
  check_balances(run_scene(steady_scene("[restitution]\nlaw = \"constant\"\nr = 0.95\n")));
}

TEST_CASE("particles: momentum and energy balances with the sine waveform", "[particles][physics]") {
  check_balances(run_scene(steady_scene("[restitution]\nlaw = \"velocity-dependent\"\n"), {"piston.waveform=sine"}));
}
