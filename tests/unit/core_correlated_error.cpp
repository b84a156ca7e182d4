// The Gamma-method error of a mean and of a ratio over correlated samples (core/stats/correlated_error.hpp),
// on synthetic series whose variance of the mean is known exactly, at the short lengths of quick runs.
#include <catch2/catch.hpp>

#include <cmath>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <vector>

#include "core/run/profile_grid.hpp"
#include "core/stats/correlated_error.hpp"

using namespace vgas;

namespace {

// Exact variance of the mean of n samples of a stationary AR(1) x_i = phi x_{i-1} + e_i, Var e = 1.
double ar1_variance_of_mean(double phi, int n) {
  const double var_x = 1.0 / (1 - phi * phi);
  double s = n;
  for (int t = 1; t < n; ++t) s += 2.0 * (n - t) * std::pow(phi, t);
  return var_x * s / (double(n) * n);
}

std::vector<double> ar1(gsl_rng* rng, double phi, int n) {
  std::vector<double> x(n);
  double v = gsl_ran_gaussian(rng, 1.0 / std::sqrt(1 - phi * phi));
  for (int i = 0; i < n; ++i) x[i] = v = phi * v + gsl_ran_gaussian(rng, 1.0);
  return x;
}

}  // namespace

TEST_CASE("Gamma method: the stated variance of a correlated mean matches the actual one", "[statistics]") {
  gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 11);
  // phi = 0.6 (tau_int = 2) and 0.85 (tau_int = 6.2), n = 40 (quick) to 400 cycles.
  for (double phi : {0.0, 0.6, 0.85})
    for (int n : {40, 100, 400}) {
      const int reps = 4000;
      double stated = 0, stated2 = 0;
      for (int r = 0; r < reps; ++r) {
        const CorrelatedMean m = correlated_mean(ar1(rng, phi, n));
        stated += m.mean.stderr_ * m.mean.stderr_;
        stated2 += std::pow(m.mean.stderr_, 4);
      }
      stated /= reps;
      const double sd_of_mean_stated = std::sqrt((stated2 / reps - stated * stated) / reps);
      const double exact = ar1_variance_of_mean(phi, n);
      INFO("phi " << phi << " n " << n << ": mean stated variance / exact = " << stated / exact);
      // [measured] The bias left for tau_int / n <= 0.06 is below 15% in variance (below 7% in the
      // error): the seed-spread test on the levels runs within that range. Beyond 4 standard errors
      // of the average over 4000 series, the bias is real.
      const double tol = 0.15 + 4 * sd_of_mean_stated / exact;
      if (phi < 0.8 || n >= 100) CHECK(std::abs(stated / exact - 1) < tol);
    }
  gsl_rng_free(rng);
}

// A bed in a period-2 state (the lid hit hard every other cycle: the particles and DSMC at n = 6,
// 20 Hz, where P's lag-1 autocorrelation is ~ -1) gives an alternating series. Its autocorrelation
// sum truncated at the first lag is negative; the error of the mean is that of the pairs of cycles.
// Also a truly anticorrelated AR(1) (phi = -0.6, tau_int = 0.125). Exact variances: the AR(1)
// part's (n even, so the alternation cancels in the mean). Same tolerance as above.
TEST_CASE("Gamma method: the stated variance of alternating and anticorrelated means matches the actual one",
          "[statistics]") {
  gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 17);
  struct Case {
    double amplitude, phi;
  };
  for (const Case c : {Case{5.0, 0.0}, Case{5.0, 0.6}, Case{0.0, -0.6}})
    for (int n : {40, 100, 400}) {
      const int reps = 4000;
      double stated = 0, stated2 = 0, actual = 0;
      for (int r = 0; r < reps; ++r) {
        std::vector<double> x = ar1(rng, c.phi, n);
        const double sign = gsl_rng_uniform(rng) < 0.5 ? 1.0 : -1.0;
        for (int i = 0; i < n; ++i) x[i] += c.amplitude * (i % 2 ? sign : -sign);
        const CorrelatedMean m = correlated_mean(x);
        stated += m.mean.stderr_ * m.mean.stderr_;
        stated2 += std::pow(m.mean.stderr_, 4);
        actual += m.mean.value * m.mean.value;
      }
      stated /= reps, actual /= reps;
      const double sd_of_mean_stated = std::sqrt((stated2 / reps - stated * stated) / reps);
      const double exact = ar1_variance_of_mean(c.phi, n);
      INFO("amplitude " << c.amplitude << ", phi " << c.phi << ", n " << n << ": mean stated variance / exact = "
                        << stated / exact << " (replicas' own variance / exact " << actual / exact << ")");
      CHECK(std::abs(stated / exact - 1) < 0.15 + 4 * sd_of_mean_stated / exact);
    }
  gsl_rng_free(rng);
}

// Shorter than a quick run's 40 cycles (a precision target first tested at 2 x run.batches = 20
// cycles): a windowed autocorrelation sum that noise makes negative must not shrink the error toward
// zero. Before, with too few samples to pair (< 32), it did: the DSMC clustering contrast targeted at
// 0.2% with run.batches = 10 stopped 15 of 96 seeds at 20 cycles, whose values scattered by 9.8
// times their stated errors (one stated 0.00019 where 20 independent cycles give 0.0021;
// docs/validation/2026-12-24-short-series-error.md). Criterion (set before the numbers): over 4000
// series at n = 16, 20 and 24, fewer than 1% state an error below a third of the exact one, and
// the mean stated variance is within the tolerance of the first test case.
TEST_CASE("Gamma method: a short series' error does not collapse on a noisy negative autocorrelation", "[statistics]") {
  gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 29);
  for (double phi : {0.0, 0.3})
    for (int n : {16, 20, 24}) {
      const int reps = 4000;
      const double exact = ar1_variance_of_mean(phi, n);
      double stated = 0, stated2 = 0;
      int collapsed = 0;
      for (int r = 0; r < reps; ++r) {
        const double e = correlated_mean(ar1(rng, phi, n)).mean.stderr_;
        stated += e * e, stated2 += e * e * e * e;
        if (e < std::sqrt(exact) / 3) ++collapsed;
      }
      stated /= reps;
      const double sd_of_mean_stated = std::sqrt((stated2 / reps - stated * stated) / reps);
      INFO("phi " << phi << ", n " << n << ": " << collapsed << " of " << reps
                  << " below a third of the exact error; mean stated variance / exact " << stated / exact);
      CHECK(collapsed < reps / 100);
      CHECK(std::abs(stated / exact - 1) < 0.15 + 4 * sd_of_mean_stated / exact);
    }
  gsl_rng_free(rng);
}

TEST_CASE("Gamma method: tau_int of an AR(1) series and the edge cases", "[statistics]") {
  gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 5);
  const CorrelatedMean m = correlated_mean(ar1(rng, 0.6, 100000));
  gsl_rng_free(rng);
  // tau_int = (1 + phi) / (2 (1 - phi)) = 2; Wolff's error of tau ~ tau sqrt(4 (W + 1/2 - tau) / n) ~ 0.05.
  CHECK(m.tau_int == Approx(2.0).margin(0.1));
  CHECK(m.window > 2);
  CHECK_FALSE(correlated_mean({}).mean.known());
  CHECK(std::isnan(correlated_mean({3.0}).mean.stderr_));
  CHECK(correlated_mean({2.0, 2.0, 2.0}).mean.stderr_ == 0.0);
  CHECK(correlated_ratio({1, 2, 3}, {2, 4, 6}).mean.value == 0.5);
  CHECK(correlated_ratio({1, 2, 3}, {2, 4, 6}).mean.stderr_ == 0.0);
  CHECK_FALSE(correlated_ratio({1, 1}, {0, 0}).mean.known());
}

// The error's own relative error (Estimate::stderr_uncertainty, Wolff Eq. 42), which the stopping
// rule adds to a targeted error: it must match how much the stated error scatters over replicas.
// (A NumPy port of the method read 0.22-0.38 stated against 0.25-0.41 actual at n = 40 and within
// 3% of it at n = 400.)
TEST_CASE("Gamma method: the stated uncertainty of the error matches its scatter over replicas", "[statistics]") {
  gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 23);
  for (double phi : {0.0, 0.6, 0.85})
    for (int n : {40, 100, 400}) {
      const int reps = 2000;
      double s1 = 0, s2 = 0, u = 0;
      for (int r = 0; r < reps; ++r) {
        const Estimate e = correlated_mean(ar1(rng, phi, n)).mean;
        s1 += e.stderr_;
        s2 += e.stderr_ * e.stderr_;
        u += e.stderr_uncertainty / reps;
      }
      const double mean = s1 / reps, actual = std::sqrt(s2 / reps - mean * mean) / mean;
      INFO("phi " << phi << ", n " << n << ": stated relative error of the error " << u << ", actual " << actual);
      CHECK(u == Approx(actual).epsilon(0.2));
    }
  gsl_rng_free(rng);
}

TEST_CASE("Gamma method: a ratio's error is the delta method's for independent pairs", "[statistics]") {
  // y ~ N(10, 1), x = 0.5 y + e, e ~ N(0, 0.3^2): stderr(R) = 0.3 / (sqrt(n) 10) to first order.
  gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 3);
  const int n = 200, reps = 3000;
  double stated = 0, actual = 0;
  for (int r = 0; r < reps; ++r) {
    std::vector<double> num(n), den(n);
    for (int i = 0; i < n; ++i) den[i] = 10 + gsl_ran_gaussian(rng, 1.0), num[i] = 0.5 * den[i] + gsl_ran_gaussian(rng, 0.3);
    const CorrelatedMean m = correlated_ratio(num, den);
    stated += m.mean.stderr_ * m.mean.stderr_ / reps;
    actual += (m.mean.value - 0.5) * (m.mean.value - 0.5) / reps;
  }
  gsl_rng_free(rng);
  const double exact = 0.09 / (n * 100.0);
  CHECK(stated / exact == Approx(1.0).margin(0.05));
  CHECK(actual / exact == Approx(1.0).margin(4 * std::sqrt(2.0 / reps)));
}

TEST_CASE("profiles: merging blocks keeps every sample and bounds the memory", "[statistics]") {
  // One disk at a fixed height with v_x = +-1 alternating per cycle: T_bed = m/2 <v_x^2> = m/2 exactly,
  // over many more cycles than max_blocks.
  ProfileAccumulator acc(0.0, 1.0, 4, 1.0, 2.0);
  const int cycles = 3 * ProfileAccumulator::max_blocks + 7;
  for (int c = 0; c < cycles; ++c) {
    acc.add(0.3, c % 2 ? 1.0 : -1.0, 0.0, 1.0);
    acc.add_time(1.0);
    acc.next_batch();
  }
  acc.next_batch();
  const Estimate T = acc.bed_temperature();
  CHECK(T.value == Approx(1.0).epsilon(1e-12));
  CHECK(T.stderr_ == Approx(0.0).margin(1e-12));
  const auto p = acc.result();
  CHECK(p[0].field.at("n")[1] == Approx(1.0 / 0.25).epsilon(1e-12));  // one disk in a bin of width 0.25
  CHECK(p[0].field.at("T_x")[1] == Approx(2.0).epsilon(1e-12));
}
