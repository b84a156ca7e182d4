// Conservation in the steady continuum solution (docs/physics.md §3, §5): mass exact, energy balance
// <Pi> = int Gamma dz + D to the solver's tolerance, injected = dissipated per box, and the
// pressure linear in the mass coordinate with slope m g (momentum balance, piston force).
#include <catch2/catch.hpp>
#include <cmath>

#include "core/io/scene_io.hpp"
#include "hydro/constitutive.hpp"
#include "hydro/solve.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;

namespace {
Result run(const std::vector<std::string>& overrides) {
  Progress progress;
  auto o = overrides;
  o.push_back("hydro.model=steady");  // the steady model's own balances
  return hydro::solve(default_scene(o, vgas_test::hydro_only()), RunControl{}, progress);
}
}  // namespace

TEST_CASE("Mass, energy and momentum balance of the steady solution", "[hydro][physics]") {
  for (const auto& overrides : std::vector<std::vector<std::string>>{
           {},
           {"grains.layers=4", "piston.frequency=26"},
           {"restitution.law=constant", "restitution.r=0.9"},
           {"hydro.bottom=lowest", "wall_restitution.law=constant", "wall_restitution.r=0.8"},
           {"piston.waveform=sine", "hydro.sonine=true", "hydro.grading=4"}}) {
    const Result r = run(overrides);
    INFO("overrides: " << (overrides.empty() ? "none" : overrides.front()) << " path " << r.messages.at("solver_path"));
    const double z_bottom = hydro::settings(r.scene).bottom == hydro::Settings::Bottom::lowest ? -0.5 * r.scene.piston.stroke : 0.0;
    CHECK(r.diagnostics.at("z_bottom") == z_bottom);
    REQUIRE(r.complete);
    const double tol = hydro::settings(r.scene).tolerance;
    CHECK(r.diagnostics.at("residual_norm") <= 10 * tol);
    CHECK(r.diagnostics.at("mass_rel_error") < 1e3 * tol);
    CHECK(r.diagnostics.at("energy_balance_rel") < 1e4 * tol);
    const double in = r.power.at("injected").value, out = r.power.at("dissipated").value;
    CHECK(in > 0);
    CHECK(std::abs(in - out) / in < 1e4 * tol);
    // The steady model's piston force and N_c are P + weight and P L / ΔI by construction
    // (hydro/result_builder.cpp): the test below checks P and the piston force against the solved fields.
  }
}

TEST_CASE("p(M) recomputed from the solved n and T is linear in M with slope m g", "[hydro][physics]") {
  const Result r = run({"measure.profiles.bins=400"});
  REQUIRE(r.complete);
  const Scene& s = r.scene;
  const hydro::GranularGas gas(s.grains.mass, s.grains.diameter, s.restitution, false);
  // Integrate the profile from the lid down: M(z) = int_z^{z_lid} n dz; and p = p(n, T).
  const auto& prof = r.profiles.front();
  const auto& n = prof.field.at("n");
  const auto& T = prof.field.at("T");
  const double dz = prof.z[1] - prof.z[0];
  // Least-squares slope of p against the mass above, over bins well inside the gas.
  double M_above = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  int count = 0;
  for (int b = int(n.size()) - 1; b >= 0; --b) {
    if (n[b] <= 0) break;
    const double M_mid = M_above + 0.5 * n[b] * dz;
    M_above += n[b] * dz;
    if (b == int(n.size()) - 1 || n[b - 1] <= 0) continue;  // the bins at the two walls are partial
    const double p = gas.pressure(n[b], T[b]);
    sx += M_mid, sy += p, sxx += M_mid * M_mid, sxy += M_mid * p, ++count;
  }
  const double slope = (count * sxy - sx * sy) / (count * sxx - sx * sx);
  // Binning averages n and T over each bin, so the recomputed p carries an O(dz^2) error; with 400
  // bins that is far below 1e-3.
  CHECK(slope == Approx(s.grains.mass * s.gravity_g()).epsilon(1e-3));
  // The line's ends are the reported lid pressure (no mass above) and the piston force (all of it).
  const double intercept = (sy - slope * sx) / count;
  CHECK(intercept == Approx(r.get("P").value).epsilon(1e-3));
  CHECK(intercept + slope * s.disk_count() / s.box.width == Approx(r.get("piston_force").value).epsilon(1e-3));
  CHECK(M_above == Approx(s.disk_count() / s.box.width).epsilon(1e-9));  // mass exact in the bins too
}

TEST_CASE("No gravity and constant r: P ~ V^2, Delta I ~ V, N_c ~ V, T ~ V^2 exactly (time rescaling)",
          "[hydro][physics]") {
  const std::vector<std::string> base{"gravity.g=0", "restitution.law=constant", "restitution.r=0.9", "grains.layers=2"};
  auto at = [&](double f) {
    auto o = base;
    o.push_back("piston.frequency=" + std::to_string(f));
    return run(o);
  };
  const Result a = at(10.0), b = at(30.0);
  REQUIRE(a.complete);
  REQUIRE(b.complete);
  const double k = b.scene.piston_speed() / a.scene.piston_speed();
  // Exact up to the interpolation of the piston's ln T table (relative 1e-5, tests/unit).
  CHECK(b.get("T_bed").value / a.get("T_bed").value == Approx(k * k).epsilon(1e-4));
  CHECK(b.get("P").value / a.get("P").value == Approx(k * k).epsilon(1e-4));
  CHECK(b.get("dI").value / a.get("dI").value == Approx(k).epsilon(1e-4));
  CHECK(b.get("N_c").value / a.get("N_c").value == Approx(k).epsilon(1e-4));
}
