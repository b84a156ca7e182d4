// Honest error bars (issue 13): over many fixed seeds of one scene, the standard error a run
// reports for P, T_bed, N_c and the clustering contrast must match the seed-to-seed spread.
//
// The statistic: k runs with values x_s and stated errors e_s. If the errors are honest, the
// sample variance of the x_s, s^2, estimates the mean stated variance sigma^2 = <e_s^2>, and
// (k - 1) s^2 / sigma^2 is chi^2 with k - 1 degrees of freedom (the stated errors themselves,
// averaged over k runs of many effective samples each, scatter far less). So s / sigma must lie
// in [sqrt(chi2_{k-1}(0.005) / (k - 1)), sqrt(chi2_{k-1}(0.995) / (k - 1))]: for k = 24 seeds
// [0.63, 1.39], a 1% chance of a false alarm per observable and level. The run lengths are short
// (the case: short runs are where batch means of correlated cycles understate errors).
//
// Confirmation: an observable outside that band is judged again on 96 fresh seeds (the band
// [0.82, 1.19], 1% again) and fails only if it is outside there too. The seeds are fixed, so a false
// alarm would otherwise stay until the random stream changes: DSMC's N_c targeted at 2% read 1.53 on
// seeds 2001-2024 after the dense-gas time step (2026-12-24), 1.025 +- 0.013 over 3000 seeds
// (main: 1.012 +- 0.013; 4 of 125 disjoint groups of 24 outside the band, main 2). The two stages
// together raise a false alarm for an honest error with probability ~1e-4, and fail an error stated
// 1.5x too small as often as the first stage alone (~70%).
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_statistics_double.h>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "compare/levels.hpp"
#include "core/io/scene_io.hpp"
#include "tests/support/vibrated_bed.hpp"

using namespace vgas;

namespace {

constexpr int seeds = 24;
constexpr int confirmation_seeds = 96;

struct Spread {
  double ratio = 0;  // seed-to-seed standard deviation / rms stated error
  double lo = 0, hi = 0;
};

Spread spread_over_error(const std::vector<double>& values, const std::vector<double>& errors) {
  const std::size_t k = values.size();
  double mean_var = 0;
  for (double e : errors) mean_var += e * e / double(k);
  Spread s;
  s.ratio = gsl_stats_sd(values.data(), 1, k) / std::sqrt(mean_var);
  const double dof = double(k - 1);
  s.lo = std::sqrt(gsl_cdf_chisq_Pinv(0.005, dof) / dof);
  s.hi = std::sqrt(gsl_cdf_chisq_Pinv(0.995, dof) / dof);
  return s;
}

using Samples = std::map<std::string, std::vector<double>>;
// Runs seeds first_seed .. first_seed + count - 1, filling values and errors of each observable.
using Collect = std::function<void(int first_seed, int count, Samples& values, Samples& errors)>;

// The two-stage judgement (header): seeds base + 1 .. base + 24, then, for the observables outside
// the band, base + 25 .. base + 120.
void judge(const std::string& what, int base, const std::vector<std::string>& observables, const Collect& collect) {
  Samples values, errors;
  collect(base + 1, seeds, values, errors);
  std::vector<std::string> alarmed;
  for (auto& name : observables) {
    const Spread s = spread_over_error(values[name], errors[name]);
    const bool inside = s.ratio >= s.lo && s.ratio <= s.hi;
    std::cout << what << " " << name << ": spread / stated error = " << s.ratio << " (allowed " << s.lo << " .. " << s.hi
              << ", " << seeds << " seeds" << (inside ? ")\n" : "; confirming on 96 more)\n");
    if (!inside) alarmed.push_back(name);
  }
  if (alarmed.empty()) return;
  Samples more_values, more_errors;
  collect(base + seeds + 1, confirmation_seeds, more_values, more_errors);
  for (auto& name : alarmed) {
    const Spread s = spread_over_error(more_values[name], more_errors[name]);
    std::cout << what << " " << name << ": on " << confirmation_seeds << " more seeds " << s.ratio << " (allowed " << s.lo
              << " .. " << s.hi << ")\n";
    INFO(what << " " << name << ": seed-to-seed spread / rms stated error = " << s.ratio << " on " << confirmation_seeds
              << " seeds, after " << seeds << " outside their band");
    CHECK(s.ratio >= s.lo);
    CHECK(s.ratio <= s.hi);
  }
}

void check_level(const std::string& level, const std::string& scene_text, const std::vector<std::string>& observables) {
  judge(level, 1000, observables, [&](int first, int count, Samples& values, Samples& errors) {
    for (int seed = first; seed < first + count; ++seed) {
      const Scene s = parse_scene(scene_text, "error-bars", {"run.seed=" + std::to_string(seed)}, compare::scene_sections());
      Progress quiet;
      const Result r = compare::solver_for(level)(s, RunControl{}, quiet);
      REQUIRE(r.complete);
      for (auto& name : observables) {
        const Estimate e = r.get(name);
        REQUIRE(e.known());
        REQUIRE(std::isfinite(e.stderr_));
        values[name].push_back(e.value);
        errors[name].push_back(e.stderr_);
      }
    }
  });
}

// The default scene's physics (n = 2, f = 20 Hz, r(v), gravity) with the clustering measure.
std::string bed(int cycles, int transient) {
  return vgas_test::vibrated_bed_toml() + "[restitution]\nlaw = \"velocity-dependent\"\n[measure]\nclustering = true\n[run]\ncycles = " +
         std::to_string(cycles) + "\ntransient = " + std::to_string(transient) + "\n";
}

}  // namespace

TEST_CASE("particles: stated errors of P, T_bed, N_c and contrast match the spread over 24 seeds", "[levels][slow]") {
  check_level("particles", bed(60, 30), {"P", "T_bed", "N_c", "clustering_contrast"});
}

TEST_CASE("dsmc: stated errors of P, T_bed and N_c match the spread over 24 seeds", "[levels][slow]") {
  check_level("dsmc", bed(40, 20) + "[dsmc]\nsim_per_real = 1\n", {"P", "T_bed", "N_c"});
}

// T_bed was a known failure until 2026-12-19 (48 seeds: 1.88; at 400 measured cycles 3.81, the
// spread not shrinking with the run): the DSMC level drew its initial velocities without removing
// the centre-of-mass x-velocity, which smooth walls and pair collisions then kept for the whole run,
// a per-seed offset of T no estimator inside a run can see. With it removed (as at the particle
// level) T_bed reads 0.93 (24 seeds), 0.99 (96), 1.04 (48 seeds at 400 cycles).
//
// The clustering contrast at 40 measured cycles, on cells as narrow as the measure's 20 columns of 5 d
// (sim_per_real = 16: 3200 / (8 * 20) = 20 columns): 1.05 over 96 seeds (1001-1096), 0.85 on these
// 24. On wider cells the contrast is biased and its stated error low, and the result says so
// (dsmc/cell_columns.hpp): at the level's own sim_per_real = 4 (5 columns) 1.18 over 96 seeds (1.62
// on these 24), at sim_per_real = 16 with cells_x = 5 pinned 1.37, at sim_per_real = 1 (one column)
// 1.33 (docs/accuracy.md, "Cells as narrow as the measure's columns").
TEST_CASE("dsmc: the clustering contrast's stated error matches the spread over 24 seeds", "[levels][slow]") {
  check_level("dsmc", bed(40, 20) + "[dsmc]\nsim_per_real = 16\n", {"clustering_contrast"});
}

namespace {
// Fig. 3b (n = 3, f = 30 Hz, r = 0.7, TC) at the quick resolution of `vgas paper --quick`: the
// issue found the contrast's stated error ~4x below the spread there.
std::string fig3b_quick() {
  return "[grains]\nlayers = 3\n[piston]\nfrequency = 30\n[gravity]\ng = 9.8\n[restitution]\nlaw = \"constant\"\nr = 0.7\n"
         "[tc]\ntime = 1e-5\n[measure]\nclustering = true\n[run]\ncycles = 40\ntransient = 20\nbatches = 10\n";
}
}  // namespace

TEST_CASE("particles, Fig. 3b quick: stated errors match the spread over 24 seeds", "[levels][slow]") {
  check_level("particles", fig3b_quick(), {"P", "T_bed", "N_c", "clustering_contrast"});
}

TEST_CASE("dsmc, Fig. 3b quick: stated errors match the spread over 24 seeds", "[levels][slow]") {
  check_level("dsmc", fig3b_quick() + "[dsmc]\nsim_per_real = 1\n", {"P", "T_bed"});
}

// [known failure, issue 13] DSMC's N_c at 40 measured cycles after 20, sim_per_real = 1: spread /
// stated error over 96 seeds (1001-1096; the 99% band is 0.82-1.19), after the centre-of-mass drift
// fix, 1.23, while P reads 1.06 and T_bed 1.05 (T_bed read 1.39-1.68 before the fix). One cell column:
// the r = 0.7 cluster does not form (contrast 0.99 over 2 x 10^4 cycles, particles 2.42), so the
// contrast is not tested here. At sim_per_real = 4 (7 columns) it forms, but 20 transient cycles
// leave each seed at its own stage (contrast 1.54 against 2.56 steady): over 96 seeds P reads 1.68,
// T_bed 1.94, N_c 1.31, contrast 2.74, a transient error (docs/accuracy.md). Kept visible, not loosened.
TEST_CASE("dsmc, Fig. 3b quick: N_c's stated error matches the spread over 24 seeds", "[levels][slow][!mayfail]") {
  check_level("dsmc", fig3b_quick() + "[dsmc]\nsim_per_real = 1\n", {"N_c"});
}

namespace {

// A run with run.rel_error stops once its stated errors of the targeted observables (P unless
// named) are within the target: over 24 seeds every run must end within it (or report the cap),
// and the stated errors must be honest by the same chi^2 test (stopping when the error estimate
// happens to be low would show as spread > error).
void check_precision_target(const std::string& level, const std::string& scene_text, double target,
                            const std::vector<std::string>& observables = {"P"}) {
  std::string names;  // a TOML array
  for (auto& X : observables) names += (names.empty() ? "\"" : ", \"") + X + "\"";
  const std::string what = level + " with rel_error = " + std::to_string(target) + " on " + names;
  judge(what, 2000, observables, [&](int first, int count, Samples& values, Samples& errors) {
    for (int seed = first; seed < first + count; ++seed) {
      const Scene s = parse_scene(scene_text, "precision-target",
                                  {"run.seed=" + std::to_string(seed), "run.rel_error=" + std::to_string(target),
                                   "run.rel_error_of=[" + names + "]"}, compare::scene_sections());
      Progress quiet;
      const Result r = compare::solver_for(level)(s, RunControl{}, quiet);
      REQUIRE(r.complete);
      REQUIRE_FALSE(r.messages.count("cap"));
      for (auto& X : observables) {
        const Estimate x = r.get(X);
        INFO(X << " of seed " << seed);
        CHECK(x.stderr_ <= target * std::abs(x.value));
        values[X].push_back(x.value);
        errors[X].push_back(x.stderr_);
      }
    }
  });
}

}  // namespace

TEST_CASE("particles: a precision-targeted run stops within its target with an honest error", "[levels][slow]") {
  check_precision_target("particles", bed(60, 30), 0.01);
}

TEST_CASE("dsmc: a precision-targeted run stops within its target with an honest error", "[levels][slow]") {
  check_precision_target("dsmc", bed(40, 20) + "[dsmc]\nsim_per_real = 1\n", 0.02);
}

// The target on another observable of the cycle ledger: the lid collision rate at both levels.
TEST_CASE("particles: a run targeted on N_c stops within its target with an honest error", "[levels][slow]") {
  check_precision_target("particles", bed(60, 30), 0.01, {"N_c"});
}

TEST_CASE("dsmc: a run targeted on N_c stops within its target with an honest error", "[levels][slow]") {
  check_precision_target("dsmc", bed(40, 20) + "[dsmc]\nsim_per_real = 1\n", 0.02, {"N_c"});
}

// Targeted on T_total: a known failure until the centre-of-mass drift fix of 2026-12-19 (spread over
// the 24 seeds 1.47 x the stated error, the same excess as T_bed's above).
TEST_CASE("dsmc: a run targeted on T_total stops within its target with an honest error", "[levels][slow]") {
  check_precision_target("dsmc", bed(40, 20) + "[dsmc]\nsim_per_real = 1\n", 0.02, {"T_total"});
}

// Targeted on T_bed, which each level keeps in its profile sampler's blocks of cycles, not in the
// ledger: the stopping rule reads the same estimate the Result reports.
TEST_CASE("particles: a run targeted on T_bed stops within its target with an honest error", "[levels][slow]") {
  check_precision_target("particles", bed(60, 30), 0.01, {"T_bed"});
}

TEST_CASE("dsmc: a run targeted on T_bed stops within its target with an honest error", "[levels][slow]") {
  check_precision_target("dsmc", bed(40, 20) + "[dsmc]\nsim_per_real = 1\n", 0.02, {"T_bed"});
}

// Targeted on the clustering contrast (the samplers' per-cycle series), at the particle level: 1.15
// on these 24 seeds, 1.01 over 96 (2001-2096; 99% band 0.82-1.19). Before the rule stated the
// error's upper bound past its first test (core/run/stopping_rule.hpp) 1.25 and 1.18: stopping at the
// first look whose error is within the target selects low error estimates.
TEST_CASE("particles: a run targeted on the clustering contrast stops within its target with an honest error",
          "[levels][slow]") {
  check_precision_target("particles", bed(60, 30), 0.02, {"clustering_contrast"});
}

// At the DSMC level on cells as narrow as the measure's columns (sim_per_real = 16, 20 columns): 1.02
// on these 24 seeds, 1.09 over 96 (2001-2096), median 168 cycles at 0.15% (its contrast of the real
// bed, ~1.00, is near the random value, so its errors are small; before the upper-bound rule 0.84,
// 1.10 and 108 cycles). On the default 5 columns the level
// refuses the target (dsmc/precision_target.hpp: 1.46 over 96 seeds at 0.6%). Its cheaper variant,
// 0.2% with run.batches = 10 (first test at 20 cycles), reads 1.20 over 96 seeds (1.26 before the
// short-series fix of the Gamma method): runs stopped that early state errors low
// (docs/validation/2026-12-24-short-series-error.md), so the test keeps this operating point.
TEST_CASE("dsmc: a run targeted on the clustering contrast on resolving cells stops within its target, honestly",
          "[levels][slow]") {
  check_precision_target("dsmc", bed(40, 20) + "[dsmc]\nsim_per_real = 16\n", 0.0015, {"clustering_contrast"});
}

// Targeted on several observables at once (vgas scan --theta-error on every ledger exponent): the
// run goes on until the last of them is precise, so each ends within the target; stopping on the
// slowest one must not make any of the stated errors dishonest. Each states its upper bound, so those
// that did not decide the stop read conservative: 0.87, 0.90, 0.89 over 96 seeds (2001-2096), 0.78,
// 0.80, 0.73 on these 24 (before the upper-bound rule 1.12, 1.03, 1.10).
TEST_CASE("particles: a run targeted on P, N_c and T_total at once ends with all three within it, honestly",
          "[levels][slow]") {
  check_precision_target("particles", bed(60, 30), 0.01, {"P", "N_c", "T_total"});
}
