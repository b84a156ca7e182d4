// The closure test's measured fields (core/run/closure_sampler.hpp, core/run/closure_fields.hpp;
// docs/closure.md) at every level that measures them (the registry's measures_closure_fields: the
// particle and DSMC levels), checked by the laws they must obey. Criteria written before the runs,
// the same for every level:
// - Balances: at every node and window, the change of the hat-weighted number, z-momentum and
//   energy minus the measured fluxes and sources is zero within its error: over all nodes and
//   windows the mean square of residual / error lies in [0.6, 1.5] (1 for exact balances; the
//   band allows the Student-t tails of errors from ~20 blocks and the correlation of neighbouring
//   nodes) and no residual exceeds 5.5 errors. Dropping the collisional stress from the momentum
//   balance must break it (mean square > 100): the test can fail.
// - Elastic column at rest under gravity: in the bulk (3 d from the walls), P_zz and P_xx each equal
//   the Enskog p(n, T) = n T (1 + 2 nu chi) with the continuum level's chi: every bin within 4
//   errors, the error-weighted mean ratio within 3 errors of 1. (DSMC's own equation of state is
//   Enskog's with its chi at the weighted density: Z / Enskog 1.003-1.005 measured at 0.2-0.6,
//   docs/dsmc.md; the test requires errors below 1%, as at the particle level.)
// - Homogeneous cooling with constant r = 0.9: the measured dissipation per area equals
//   zeta n T (with the Sonine factor 1 + 3 a2 / 16) within 3 errors of the mean over cycles.
// - The DSMC level against the particles on one vibrated bed (n = 2, 20 Hz, r(v); 8 windows):
//   n(z) of every window within relative L1 D1 = sum |n - n_p| / sum n_p <= 0.04 (DSMC's measured
//   0.02-0.04 on 8 phase bins, docs/hydro.md, "Agreement with the particle level"); time-averaged
//   T_z(z) and P_zz(z) within relative L1 0.05 over the bins holding the central 90% of the
//   particles' disks (DSMC reads P 2.8% and T_bed 3.8% below the particles there, docs/dsmc.md,
//   "Against the particle level": a profile's L1 is at least that offset).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>
#include <tuple>

#include "compare/closure_test.hpp"
#include "compare/levels.hpp"
#include "core/io/scene_io.hpp"
#include "core/model/kinetic.hpp"
#include "core/run/closure_fields.hpp"
#include "core/stats/batch_means.hpp"

using namespace vgas;

namespace {

// The levels that measure the closure fields, from the registry.
std::vector<std::string> closure_levels() {
  std::vector<std::string> names;
  for (const LevelDescriptor& d : compare::registered_levels())
    if (d.measures_closure_fields) names.push_back(d.name);
  return names;
}

Result run(const std::string& level, const std::string& text, const std::vector<std::string>& overrides = {}) {
  Progress quiet;
  const Scene s = parse_scene(text, "closure test", overrides, compare::scene_sections());
  Result r = compare::solver_for(level)(s, RunControl{}, quiet);
  REQUIRE(r.complete);
  REQUIRE_FALSE(r.closure.empty());
  return r;
}

struct Check {
  int tests = 0;
  double mean_square = 0, largest = 0;
};
Check check_of(const std::vector<NodeBalance>& nodes, Estimate NodeBalance::*which, Check c) {
  for (const auto& n : nodes) {
    const Estimate& e = n.*which;
    if (!(e.stderr_ > 0)) continue;
    const double z = e.value / e.stderr_;
    c.mean_square += z * z, c.largest = std::max(c.largest, std::abs(z)), ++c.tests;
  }
  return c;
}
Check balance(const ClosureData& data, Estimate NodeBalance::*which) {
  Check c;
  for (int set = 1; set < static_cast<int>(data.sets.size()); ++set) c = check_of(node_balances(data, set), which, c);
  c.mean_square /= std::max(1, c.tests);
  return c;
}

// The default scene's physics: n = 2, 20 Hz, r(v), gravity, 8 windows.
const std::string vibrated_bed =
    "[grains]\nlayers = 2\n[piston]\nfrequency = 20\n[gravity]\ng = 9.8\n"
    "[run]\ncycles = 1500\ntransient = 20\nseed = 3\n[measure]\nclosure = { bins = 40, phase_bins = 8, samples = 16 }\n";

void check_balances(const Result& r) {
  for (auto [name, which] : {std::pair{"mass", &NodeBalance::mass}, std::pair{"momentum", &NodeBalance::momentum},
                             std::pair{"energy", &NodeBalance::energy}}) {
    const Check c = balance(r.closure, which);
    INFO(r.level << ", " << name << ": " << c.tests << " residuals, mean square of residual / error " << c.mean_square
                 << ", largest |residual| / error " << c.largest);
    CHECK(c.tests > 200);
    CHECK(c.mean_square >= 0.6);
    CHECK(c.mean_square <= 1.5);
    CHECK(c.largest <= 5.5);
  }
  // The power of the momentum check: at the bed's nodes (those holding the central 90% of each
  // window's disks) a 5% error of the largest term is 3 errors.
  std::vector<double> power;
  for (int set = 1; set < static_cast<int>(r.closure.sets.size()); ++set) {
    const auto nodes = node_balances(r.closure, set);
    const auto& w = r.closure.sets[set].sums.at("node_w");  // block-major; summed over blocks below
    const int F = r.closure.bins + 1, nb = r.closure.sets[set].blocks();
    std::vector<double> mass(F, 0.0);
    for (int b = 0; b < nb; ++b)
      for (int f = 0; f < F; ++f) mass[f] += w[static_cast<std::size_t>(b) * F + f];
    const double total = std::accumulate(mass.begin(), mass.end(), 0.0);
    double below = 0;
    for (int f = 0; f < F; ++f) {
      below += mass[f];
      if (below > 0.05 * total && below - mass[f] < 0.95 * total && nodes[f].momentum.stderr_ > 0)
        power.push_back(nodes[f].momentum_scale / nodes[f].momentum.stderr_);
    }
  }
  std::sort(power.begin(), power.end());
  INFO(r.level << ": median of momentum scale / error over the bed's nodes and the windows: " << power[power.size() / 2]);
  CHECK(power[power.size() / 2] > 60);
  // Without the collisional transfer the momentum balance fails.
  ClosureData kinetic_only = r.closure;
  for (auto& s : kinetic_only.sets) std::fill(s.sums["collisional_zz"].begin(), s.sums["collisional_zz"].end(), 0.0);
  const Check broken = balance(kinetic_only, &NodeBalance::momentum);
  INFO(r.level << ": momentum balance without the collisional stress: mean square " << broken.mean_square);
  CHECK(broken.mean_square > 100);
}

// Relative L1 distance sum |a - b| / sum |b| over bins [lo, hi), with its first-order error (the
// signs of a - b held fixed; both levels' errors independent).
Estimate relative_l1(const std::vector<Estimate>& a, const std::vector<Estimate>& b, int lo, int hi) {
  double distance = 0, scale = 0, variance = 0;
  for (int k = lo; k < hi; ++k) {
    distance += std::abs(a[k].value - b[k].value);
    scale += std::abs(b[k].value);
    variance += a[k].stderr_ * a[k].stderr_ + b[k].stderr_ * b[k].stderr_;
  }
  return {distance / scale, std::sqrt(variance) / scale};
}

// The DSMC level's n(z) per window and time-averaged T_z(z), P_zz(z) against the particles'.
void check_against_particles(const Result& particles, const Result& dsmc) {
  const ClosureData &p = particles.closure, &d = dsmc.closure;
  REQUIRE(p.bins == d.bins);
  REQUIRE(p.sets.size() == d.sets.size());
  for (int set = 1; set < static_cast<int>(p.sets.size()); ++set) {
    const Estimate D1 = relative_l1(measured_fields(d, set).at("n"), measured_fields(p, set).at("n"), 0, p.bins);
    INFO("window " << set << " (phase " << p.sets[set].phase_lo << "-" << p.sets[set].phase_hi << "): n(z) D1 = " << D1.value
                   << " +- " << D1.stderr_);
    CHECK(D1.value <= 0.04);
  }
  // The time average over the bins holding the central 90% of the particles' disks.
  const auto fp = measured_fields(p, 0), fd = measured_fields(d, 0);
  const auto& n = fp.at("n");
  double total = 0;
  for (const Estimate& e : n) total += e.value;
  int lo = 0, hi = p.bins;
  for (double below = 0; lo < p.bins && below + n[lo].value < 0.05 * total; ++lo) below += n[lo].value;
  for (double above = 0; hi > lo && above + n[hi - 1].value < 0.05 * total; --hi) above += n[hi - 1].value;
  REQUIRE(hi - lo >= 5);
  for (const char* field : {"T_z", "P_zz"}) {
    const Estimate L1 = relative_l1(fd.at(field), fp.at(field), lo, hi);
    INFO(field << " over bins " << lo << "-" << hi << " of " << p.bins << ": relative L1 " << L1.value << " +- " << L1.stderr_);
    CHECK(L1.value <= 0.05);
  }
}

}  // namespace

TEST_CASE("closure fields: balances at every node and window of a vibrated bed, and DSMC's fields against the particles'",
          "[levels][closure]") {
  std::map<std::string, Result> results;
  for (const std::string& level : closure_levels()) {
    results[level] = run(level, vibrated_bed);
    check_balances(results[level]);
  }
  // The same runs give the cross-level check.
  REQUIRE(results.count("particles") == 1);
  REQUIRE(results.count("dsmc") == 1);
  check_against_particles(results["particles"], results["dsmc"]);
}

TEST_CASE("closure fields: in an elastic column at rest P_zz = P_xx = the Enskog pressure", "[levels][closure][slow]") {
  // 120 elastic disks in a box 30 d wide, the piston at rest; T/m ~ 0.2 m^2/s^2, so the barometric
  // height T/(m g) ~ 10 d and the area fraction runs from ~0.35 at the bottom to ~0.02 at the top.
  const std::string column =
      "[box]\nwidth = 0.06\ngap = 0.05\n[grains]\nlayers = 4\n[piston]\nstroke = 0\nfrequency = 20\n"
      "[gravity]\ng = 9.8\n[restitution]\nlaw = \"constant\"\nr = 1\n[initial]\nspeed = 0.45\n"
      "[run]\ncycles = 400\ntransient = 20\nseed = 5\n[measure]\nclosure = { bins = 29, phase_bins = 1 }\n";
  for (const std::string& level : closure_levels()) {
    INFO("level " << level);
    const Result r = run(level, column);
    const ClosureData& c = r.closure;
    const auto f = measured_fields(c, 0);
    const double dz = (c.z_hi - c.z_lo) / c.bins;
    double weight_zz = 0, weight_xx = 0, sum_zz = 0, sum_xx = 0;
    int bulk = 0;
    for (int b = 0; b < c.bins; ++b) {
      const double z = c.z_lo + (b + 0.5) * dz;
      const double n = f.at("n")[b].value, T = f.at("T")[b].value;
      const double nu = area_fraction_of(n, c.diameter);
      if (z - c.z_lo < 3 * c.diameter || c.z_hi - z < 3 * c.diameter || !(nu > 0.02)) continue;
      const double p = enskog_pressure(n, T, nu, 2.0);
      for (auto [name, sum, weight] : {std::tuple{"P_zz", &sum_zz, &weight_zz}, std::tuple{"P_xx", &sum_xx, &weight_xx}}) {
        const Estimate P = f.at(name)[b];
        // The error of P / p: P's and p's errors are correlated through n; P's own error is the larger.
        const double ratio = P.value / p, err = P.stderr_ / p;
        INFO("z = " << z << " m, nu = " << nu << ", " << name << " / p = " << ratio << " +- " << err);
        CHECK(std::abs(ratio - 1) < 4 * err);
        *sum += ratio / (err * err);
        *weight += 1 / (err * err);
      }
      ++bulk;
    }
    REQUIRE(bulk >= 8);
    const double err_zz = 1 / std::sqrt(weight_zz), err_xx = 1 / std::sqrt(weight_xx);
    INFO("error-weighted mean P_zz / p = " << sum_zz / weight_zz << " +- " << err_zz << ", P_xx / p = " << sum_xx / weight_xx
                                           << " +- " << err_xx);
    CHECK(std::abs(sum_zz / weight_zz - 1) < 3 * err_zz);
    CHECK(std::abs(sum_xx / weight_xx - 1) < 3 * err_xx);
    // Sharp enough to see the collisional pressure's chi (chi - 1 = 0.18 at nu = 0.1, 0.6 at 0.25).
    CHECK(std::max(err_zz, err_xx) < 0.01);
  }
}

TEST_CASE("closure fields: a homogeneous cooling gas dissipates zeta n T", "[levels][closure][slow]") {
  // 800 disks in a box 40 d wide at area fraction ~0.1, constant r = 0.9, elastic walls, no gravity.
  const std::string cooling =
      "[box]\nwidth = 0.08\nheight = 0.314\n[grains]\nlayers = 20\n[piston]\nstroke = 0\nfrequency = 300\n"
      "[restitution]\nlaw = \"constant\"\nr = 0.9\n[wall_restitution]\nlaw = \"constant\"\nr = 1\n"
      "[initial]\nregion = \"box\"\nspeed = 1.0\n[hydro]\nsonine = true\n"
      "[run]\ncycles = 30\ntransient = 4\nbatches = 10\nseed = 9\n[measure]\nclosure = { bins = 40, phase_bins = 1 }\n";
  for (const std::string& level : closure_levels()) {
    INFO("level " << level);
    const Result r = run(level, cooling);
    const Scene& scene = r.scene;
    const ContinuumClosures closures = compare::closure_level()->continuum_closures(scene);
    const ClosureData& c = r.closure;
    const ClosureSet& set = c.sets[0];
    const double dz = (c.z_hi - c.z_lo) / c.bins;
    // Per cycle (one block each), the bulk bins (5 d from the walls) pooled: dissipation per area
    // against zeta n T at the pooled n and T.
    const int lo = static_cast<int>(std::ceil(5 * c.diameter / dz)), hi = c.bins - lo;
    std::vector<double> ratio;
    for (int k = 0; k < set.blocks(); ++k) {
      BinSums pooled{};
      pooled.time = set.time[k];
      auto at = [&](const char* name, int b) { return set.sums.at(name)[static_cast<std::size_t>(k) * c.bins + b]; };
      for (int b = lo; b < hi; ++b) {
        pooled.w += at("w", b), pooled.w_vz += at("w_vz", b), pooled.w_vx2 += at("w_vx2", b);
        pooled.w_vz2 += at("w_vz2", b), pooled.pair_loss += at("pair_loss", b), pooled.pairs += at("pairs", b);
      }
      ClosureData wide = c;  // the pooled bins as one bin of their joint height
      wide.bins = 1, wide.z_hi = c.z_lo + (hi - lo) * dz;
      const BinFields f = bin_fields(pooled, wide);
      LocalState state;
      state.n = f.n, state.T = f.T;
      ratio.push_back(f.dissipation / closures.bulk(state).cooling);
    }
    const Estimate mean = mean_and_stderr(ratio);
    const double e = 0.9, a2 = 16 * (1 - e) * (1 - 2 * e * e) / (57 - 25 * e + 30 * e * e * (1 - e));
    INFO(set.blocks() << " cycles: dissipation / (zeta n T) = " << mean.value << " +- " << mean.stderr_
                      << " (the closure includes 1 + 3 a2 / 16 = " << 1 + 3 * a2 / 16 << ")");
    CHECK(std::abs(mean.value - 1) < 3 * mean.stderr_);
    CHECK(mean.stderr_ < 0.02);
  }
}
