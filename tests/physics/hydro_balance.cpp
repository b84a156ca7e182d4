// Conservation in the steady continuum solution (docs/physics.md §3, §5), computed from the solved
// fields: mass exact, injected = dissipated per box to the solver's tolerance with the collisional
// loss recomputed from the profile, and the pressure linear in the mass coordinate with slope m g,
// whose ends are P and the piston force (the momentum balance).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <utility>

#include "core/io/scene_io.hpp"
#include "core/run/balance.hpp"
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

// The solved profile as read back: n and T per bin (400 bins here), the bins' width, and the
// gas's closures for p(n, T) and zeta(n, T).
struct SolvedProfile {
  hydro::GranularGas gas;
  const std::vector<double>& n;
  const std::vector<double>& T;
  double dz, width;
  explicit SolvedProfile(const Result& r)
      : gas(r.scene.grains.mass, r.scene.grains.diameter, r.scene.restitution, hydro::settings(r.scene).sonine),
        n(r.profiles.front().field.at("n")), T(r.profiles.front().field.at("T")),
        dz(r.profiles.front().z[1] - r.profiles.front().z[0]), width(r.scene.box.width) {}
};

// p(M) recomputed from the profile, p = p(n, T), mass M counted from the lid down: its
// least-squares line over the bins inside the gas (the bins at the two walls are partial).
struct PressureLine {
  double slope = 0, intercept = 0, mass = 0;  // mass: the whole column, N / L from the bins
};
PressureLine pressure_line(const SolvedProfile& f) {
  double M_above = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  int count = 0;
  for (int b = int(f.n.size()) - 1; b >= 0; --b) {
    if (f.n[b] <= 0) break;
    const double M_mid = M_above + 0.5 * f.n[b] * f.dz;
    M_above += f.n[b] * f.dz;
    if (b == int(f.n.size()) - 1 || b == 0 || f.n[b - 1] <= 0) continue;
    const double p = f.gas.pressure(f.n[b], f.T[b]);
    sx += M_mid, sy += p, sxx += M_mid * M_mid, sxy += M_mid * p, ++count;
  }
  PressureLine line;
  line.slope = (count * sxy - sx * sy) / (count * sxx - sx * sx);
  line.intercept = (sy - line.slope * sx) / count;
  line.mass = M_above;
  return line;
}

// The collisional loss recomputed from the profile, L * sum n zeta(n, T) T dz (W), and the share
// of it in the bins at the two ends of the gas, which are partial (their n is a bin's average).
std::pair<double, double> bulk_loss(const SolvedProfile& f) {
  double total = 0, edges = 0;
  for (std::size_t b = 0; b < f.n.size(); ++b) {
    if (!(f.n[b] > 0)) continue;
    const double loss = f.n[b] * f.gas.transport(f.n[b], f.T[b]).zeta * f.T[b] * f.dz * f.width;
    total += loss;
    const bool edge = b == 0 || b + 1 == f.n.size() || !(f.n[b - 1] > 0) || !(f.n[b + 1] > 0);
    if (edge) edges += loss;
  }
  return {total, edges};
}
}  // namespace

// Computed from the solved fields, not from what the result builder states: the piston force and
// P are the ends of the recomputed p(M) line, whose slope is m g; the collisional loss is the
// recomputed integral. The binning averages n and T over each bin, an O(dz^2) error below 1e-3
// with 400 bins; the loss integral also differs from the model's own quadrature on its cells by
// up to 1e-3 (measured: 0 to 1.1e-3 over the five scenes), and the two partial bins at the ends of
// the gas can misstate up to their own share of it (0.2-0.4%).
TEST_CASE("Mass, energy and momentum balance of the steady solution, from its fields", "[hydro][physics]") {
  for (const auto& overrides : std::vector<std::vector<std::string>>{
           {},
           {"grains.layers=4", "piston.frequency=26"},
           {"restitution.law=constant", "restitution.r=0.9"},
           {"hydro.bottom=lowest", "wall_restitution.law=constant", "wall_restitution.r=0.8"},
           {"piston.waveform=sine", "hydro.sonine=true", "hydro.grading=4"}}) {
    auto o = overrides;
    o.push_back("measure.profiles.bins=400");
    const Result r = run(o);
    INFO("overrides: " << (overrides.empty() ? "none" : overrides.front()) << " path " << r.messages.at("solver_path"));
    const double z_bottom = hydro::settings(r.scene).bottom == hydro::Settings::Bottom::lowest ? -0.5 * r.scene.piston.stroke : 0.0;
    CHECK(r.diagnostics.at("z_bottom") == z_bottom);
    REQUIRE(r.complete);
    const double tol = hydro::settings(r.scene).tolerance;
    CHECK(r.diagnostics.at("residual_norm") <= 10 * tol);
    CHECK(r.diagnostics.at("mass_rel_error") < 1e3 * tol);
    const Scene& s = r.scene;
    const double weight = s.disk_count() * s.grains.mass * s.gravity_g() / s.box.width;

    // Momentum: F_piston = P + N m g / L, with both sides read off the fields.
    const SolvedProfile fields(r);
    const PressureLine line = pressure_line(fields);
    CHECK(line.mass == Approx(s.disk_count() / s.box.width).epsilon(1e-9));  // mass exact in the bins
    CHECK(line.slope == Approx(s.grains.mass * s.gravity_g()).epsilon(1e-3));
    const double F_fields = line.intercept + line.slope * line.mass, P_fields = line.intercept;
    INFO("from the fields: F_piston " << F_fields << ", P " << P_fields << ", weight " << weight);
    CHECK(P_fields == Approx(r.get("P").value).epsilon(1e-3));
    CHECK(F_fields == Approx(r.get("piston_force").value).epsilon(1e-3));
    CHECK(std::abs(F_fields - P_fields - weight) < 1e-3 * F_fields);
    // The level states the same balance through the shared formulation: exact by construction.
    const auto& d = r.diagnostics;
    CHECK(std::abs(d.at(balance::momentum.relative)) < 1e-12);
    CHECK(d.at(balance::weight) == Approx(weight).epsilon(1e-14));

    // Energy: injected = dissipated to the solver's tolerance, the collisional part recomputed.
    const double in = r.power.at("injected").value, out = r.power.at("dissipated").value;
    CHECK(in > 0);
    CHECK(std::abs(in - out) / std::max(in, out) < 1e4 * tol);
    CHECK(d.at(balance::energy.relative) == Approx((in - out) / std::max(in, out)).margin(1e-15));
    CHECK(d.at(balance::energy.imbalance) == Approx(in - out).margin(1e-15 * in));
    const auto [bulk, edges] = bulk_loss(fields);
    INFO("collisional loss from the fields " << bulk << " W (" << edges << " W in the two edge bins), stated "
                                              << r.power.at("dissipated_disks").value << " W");
    CHECK(std::abs(bulk - r.power.at("dissipated_disks").value) <= edges + 1e-3 * bulk);
  }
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
