// The drift test between the two halves of a measurement (core/stats/measurement_drift.hpp).
#include <catch2/catch.hpp>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "core/stats/measurement_drift.hpp"

using namespace vgas;

TEST_CASE("a steady noisy rate shows no drift, and a ramp shows its size", "[core][unit]") {
  gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 7);
  const int n = 400;
  std::vector<double> steady(n), ramp(n), dt(n, 0.05);
  for (int i = 0; i < n; ++i) {
    const double noise = gsl_ran_gaussian(rng, 0.1);
    steady[i] = 0.05 * (1.0 + noise);
    // From 1 to 1.2 over the run: the second half's mean is 10% above the first's (relative to the mean, 1.1).
    ramp[i] = 0.05 * (1.0 + 0.2 * (i + 0.5) / n + noise);
  }
  gsl_rng_free(rng);
  const auto s = drift_between_halves(steady, dt, 20);
  REQUIRE(s);
  // 400 cycles of 10% noise: each half's mean is known to 0.1/sqrt(200) = 0.7%, the difference to 1%.
  CHECK(std::abs(s->sigma()) < drift_alarm_sigma);
  CHECK(s->relative_stderr == Approx(0.01).epsilon(0.35));
  const auto r = drift_between_halves(ramp, dt, 20);
  REQUIRE(r);
  CHECK(r->relative == Approx(0.1 / 1.1).margin(3 * r->relative_stderr));
  CHECK(r->sigma() > drift_alarm_sigma);
}

TEST_CASE("the drift test needs two batches in each half", "[core][unit]") {
  const std::vector<double> t(10, 1.0), dt(10, 1.0);
  CHECK_FALSE(drift_between_halves(t, dt, 3));
  CHECK(drift_between_halves(t, dt, 4));
  CHECK_FALSE(drift_between_halves(std::vector<double>(10, 0.0), dt, 4));  // a rate of 0: nothing to compare
}
