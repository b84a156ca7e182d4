// Batch means, the ratio estimator, the power-law fit and its 0.25 rule (docs/physics.md §3), and value
// ranges for scans, on synthetic data whose mean, variance and exponent are known.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "core/scene/errors.hpp"
#include "core/scene/value_range.hpp"
#include "core/stats/batch_means.hpp"
#include "core/stats/power_law_fit.hpp"

using namespace vgas;

namespace {

// Mean and its standard error over repetitions (to compare estimated quantities with known ones).
struct Running {
  double sum = 0, sum2 = 0;
  long n = 0;
  void add(double x) { sum += x, sum2 += x * x, ++n; }
  double mean() const { return sum / n; }
  double variance() const { return (sum2 - sum * sum / n) / (n - 1); }
  double stderr_of_mean() const { return std::sqrt(variance() / n); }
};

}  // namespace

TEST_CASE("cycle means: known mean and standard error of independent cycles", "[statistics]") {
  std::mt19937_64 rng(42);
  const double mu = 3.5, sigma = 2.0;
  std::normal_distribution<double> X(mu, sigma);
  const int n = 2000, repetitions = 2000;
  Running squared_error, reported_variance, value_error;
  for (int r = 0; r < repetitions; ++r) {
    CycleSeries s;
    for (int i = 0; i < n; ++i) s.add(X(rng));
    const Estimate e = s.mean();
    squared_error.add((e.value - mu) * (e.value - mu));
    reported_variance.add(e.stderr_ * e.stderr_);
    value_error.add(e.value - mu);
  }
  const double exact_variance = sigma * sigma / n;
  // Unbiased: the mean error is 0 within its own standard error (4 of them).
  CHECK(std::abs(value_error.mean()) < 4 * value_error.stderr_of_mean());
  // The reported stderr^2 averages to sigma^2 / n (the Gamma method, bias-corrected).
  CHECK(reported_variance.mean() / exact_variance == Approx(1.0).margin(4 * reported_variance.stderr_of_mean() / exact_variance));
  CHECK(reported_variance.mean() / exact_variance == Approx(1.0).margin(0.04));
  // And equals the actual scatter of the estimate.
  CHECK(squared_error.mean() / exact_variance == Approx(1.0).margin(4 * squared_error.stderr_of_mean() / exact_variance));
}

TEST_CASE("cycle means: correlated cycles (AR(1)) get the correlated standard error", "[statistics]") {
  // x_i = phi x_{i-1} + e_i: Var(mean) -> sigma_x^2 (1 + phi) / (1 - phi) / n.
  std::mt19937_64 rng(7);
  const double phi = 0.6, sigma_e = 1.0;
  std::normal_distribution<double> E(0.0, sigma_e);
  const int n = 20000, repetitions = 400;
  const double var_x = sigma_e * sigma_e / (1 - phi * phi);
  const double exact_variance = var_x * (1 + phi) / (1 - phi) / n;
  Running reported, naive;
  for (int r = 0; r < repetitions; ++r) {
    CycleSeries s;
    double x = E(rng) * std::sqrt(var_x) / sigma_e;  // stationary start
    for (int i = 0; i < n; ++i) {
      x = phi * x + E(rng);
      s.add(x);
    }
    const Estimate e = s.mean();
    reported.add(e.stderr_ * e.stderr_);
    naive.add(mean_and_stderr(s.values()).stderr_ * mean_and_stderr(s.values()).stderr_);
  }
  // n = 20000 >> the correlation time 2: the window's truncation and bias are below 1%.
  CHECK(reported.mean() / exact_variance ==
        Approx(1.0).margin(4 * reported.stderr_of_mean() / exact_variance + 0.01));
  // The naive (independent-sample) error would be 4 times too small in variance.
  CHECK(naive.mean() / exact_variance == Approx((1 - phi) / (1 + phi)).epsilon(0.05));
}

TEST_CASE("batch means: batch layout and edge cases", "[statistics]") {
  CycleSeries s;
  for (int i = 1; i <= 12; ++i) s.add(i);
  const auto b = s.batch_means(4);  // batches {1,2,3} {4,5,6} {7,8,9} {10,11,12}
  REQUIRE(b.size() == 4);
  CHECK(b[0] == 2.0);
  CHECK(b[1] == 5.0);
  CHECK(b[2] == 8.0);
  CHECK(b[3] == 11.0);
  const Estimate e = mean_and_stderr(s.batch_means(4));
  CHECK(e.value == 6.5);
  CHECK(e.stderr_ == Approx(std::sqrt(15.0 / 4.0)).epsilon(1e-14));  // sd of {2,5,8,11} = sqrt(15), / sqrt(4)
  CHECK(s.batch_means(100).size() == 12);  // at most one batch per cycle
  CHECK(s.batch_means(0).size() == 1);
  CHECK(CycleSeries{}.batch_means(10).empty());
  CHECK_FALSE(CycleSeries{}.mean().known());
  CycleSeries one;
  one.add(4.0);
  CHECK(one.mean().value == 4.0);
  CHECK(std::isnan(one.mean().stderr_));
  // Unequal batches (13 cycles in 4) still cover every cycle once.
  s.add(13);
  const auto u = s.batch_means(4);
  REQUIRE(u.size() == 4);
  CHECK(scaled(Estimate{2.0, 0.5}, -3.0).value == -6.0);
  CHECK(scaled(Estimate{2.0, 0.5}, -3.0).stderr_ == 1.5);
}

TEST_CASE("ratio of means: value and delta-method standard error", "[statistics]") {
  // y ~ N(10, 1), x = 0.5 y + e, e ~ N(0, 0.3^2): R = 0.5, Var(x - R y) = 0.09,
  // so stderr(R) = 0.3 / (sqrt(n) * 10) to first order.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> Y(10.0, 1.0), E(0.0, 0.3);
  const int n = 50, repetitions = 4000;
  const double exact_variance = 0.09 / (n * 100.0);
  Running reported, squared_error, error;
  for (int r = 0; r < repetitions; ++r) {
    std::vector<double> num(n), den(n);
    for (int i = 0; i < n; ++i) {
      den[i] = Y(rng);
      num[i] = 0.5 * den[i] + E(rng);
    }
    const Estimate e = ratio_of_means(num, den);
    reported.add(e.stderr_ * e.stderr_);
    squared_error.add((e.value - 0.5) * (e.value - 0.5));
    error.add(e.value - 0.5);
  }
  CHECK(std::abs(error.mean()) < 4 * error.stderr_of_mean());
  CHECK(reported.mean() / exact_variance == Approx(1.0).margin(0.03));
  CHECK(squared_error.mean() / exact_variance == Approx(1.0).margin(4 * squared_error.stderr_of_mean() / exact_variance));
  // Edge cases.
  CHECK(ratio_of_means({1, 2, 3}, {2, 4, 6}).value == 0.5);
  CHECK(ratio_of_means({1, 2, 3}, {2, 4, 6}).stderr_ == 0.0);
  CHECK_FALSE(ratio_of_means({}, {}).known());
  CHECK_FALSE(ratio_of_means({1, 1}, {0, 0}).known());
}

TEST_CASE("power-law fit: theta recovered within its standard error", "[statistics]") {
  // X = C V^theta exp(eps), eps ~ N(0, s^2), V = 4 A f for f = 10, 12, ..., 30 Hz (docs/physics.md §3).
  std::vector<double> V;
  for (double f = 10; f <= 30; f += 2) V.push_back(4 * 0.025 * f);
  REQUIRE(V.size() == 11);
  double mean_lv = 0;
  for (double v : V) mean_lv += std::log(v) / V.size();
  double sxx = 0;
  for (double v : V) sxx += (std::log(v) - mean_lv) * (std::log(v) - mean_lv);

  SECTION("exact power law") {
    for (double theta : {-1.0, 0.5, 1.0, 2.0, 1.37}) {
      std::vector<double> X;
      for (double v : V) X.push_back(0.3 * std::pow(v, theta));
      const PowerLawFit fit = fit_power_law(V, X);
      CHECK(fit.theta == Approx(theta).margin(1e-12));
      CHECK(fit.theta_stderr < 1e-10);
      CHECK(std::exp(fit.intercept) == Approx(0.3).epsilon(1e-12));
      CHECK(fit.max_log_residual < 1e-12);
      CHECK(fit.is_power_law);
      CHECK(fit.points == 11);
    }
  }
  SECTION("noisy power laws") {
    std::mt19937_64 rng(17);
    const double theta = 1.6, s = 0.05;
    std::normal_distribution<double> noise(0.0, s);
    const int repetitions = 4000;
    Running error, reported, squared_error;
    int covered = 0;
    for (int r = 0; r < repetitions; ++r) {
      std::vector<double> X;
      for (double v : V) X.push_back(2.0 * std::pow(v, theta) * std::exp(noise(rng)));
      const PowerLawFit fit = fit_power_law(V, X);
      error.add(fit.theta - theta);
      reported.add(fit.theta_stderr * fit.theta_stderr);
      squared_error.add((fit.theta - theta) * (fit.theta - theta));
      if (std::abs(fit.theta - theta) <= 2 * fit.theta_stderr) ++covered;
      CHECK(fit.is_power_law == (fit.max_log_residual < 0.25));
    }
    const double exact_variance = s * s / sxx;
    CHECK(std::abs(error.mean()) < 4 * error.stderr_of_mean());
    CHECK(reported.mean() / exact_variance == Approx(1.0).margin(0.03));
    CHECK(squared_error.mean() / exact_variance == Approx(1.0).margin(4 * squared_error.stderr_of_mean() / exact_variance));
    // |t| <= 2 with 9 degrees of freedom: probability 0.923.
    CHECK(double(covered) / repetitions == Approx(0.923).margin(0.02));
  }
  SECTION("the 0.25 rule fires on a broken power law") {
    // X = V^2 up to V = 2 m/s, then X = 4 (V/2)^-3: no single power law.
    std::vector<double> X;
    for (double v : V) X.push_back(v <= 2 ? v * v : 4 * std::pow(v / 2, -3.0));
    const PowerLawFit fit = fit_power_law(V, X);
    // Residuals from an independent least-squares fit.
    double mean_lx = 0;
    for (double x : X) mean_lx += std::log(x) / X.size();
    double sxy = 0;
    for (std::size_t i = 0; i < V.size(); ++i) sxy += (std::log(V[i]) - mean_lv) * (std::log(X[i]) - mean_lx);
    const double slope = sxy / sxx, icpt = mean_lx - slope * mean_lv;
    double worst = 0;
    for (std::size_t i = 0; i < V.size(); ++i)
      worst = std::max(worst, std::abs(std::log(X[i]) - icpt - slope * std::log(V[i])));
    CHECK(fit.theta == Approx(slope).epsilon(1e-12));
    CHECK(fit.max_log_residual == Approx(worst).epsilon(1e-12));
    REQUIRE(worst >= 0.25);
    CHECK_FALSE(fit.is_power_law);
    // The threshold is configurable.
    CHECK(fit_power_law(V, X, worst * 1.01).is_power_law);
    CHECK_FALSE(fit_power_law(V, X, worst * 0.99).is_power_law);
  }
  SECTION("a single outlier beyond 0.25 in ln X also fires the rule") {
    std::vector<double> X;
    for (double v : V) X.push_back(std::pow(v, 2.0));
    X[5] *= std::exp(0.4);
    CHECK_FALSE(fit_power_law(V, X).is_power_law);
  }
  SECTION("bad input") {
    CHECK_THROWS_AS(fit_power_law({1, 2}, {1, 2}), std::invalid_argument);
    CHECK_THROWS_AS(fit_power_law({1, 2, 3}, {1, 2}), std::invalid_argument);
    CHECK_THROWS_AS(fit_power_law({1, 2, 3}, {1, 0, 2}), std::invalid_argument);
    CHECK_THROWS_AS(fit_power_law({1, -2, 3}, {1, 1, 2}), std::invalid_argument);
  }
}

TEST_CASE("value ranges for scans", "[statistics]") {
  const auto f = parse_value_range("10:30:2", "--freq");
  REQUIRE(f.size() == 11);
  for (int i = 0; i < 11; ++i) CHECK(f[i] == Approx(10 + 2 * i).epsilon(1e-14));
  const auto n = parse_value_range("0.5:3:0.5", "--layers");
  REQUIRE(n.size() == 6);
  CHECK(n.back() == Approx(3.0).epsilon(1e-14));
  CHECK(parse_value_range("0.1:0.3:0.1", "--layers").size() == 3);  // round-off does not drop the end
  CHECK(parse_value_range("5", "--freq") == std::vector<double>{5});
  CHECK(parse_value_range("1,2.5,4", "--layers") == std::vector<double>{1, 2.5, 4});
  CHECK(parse_value_range("20:20:1", "--freq") == std::vector<double>{20});
  for (const char* bad : {"abc", "10:30", "10:30:0", "30:10:2", "10:30:-2", "1:2:3:4", "", "1,,2", "-1", "0",
                          "1,x", "10:30:2x", "nan", "inf"}) {
    INFO("\"" << bad << "\"");
    try {
      parse_value_range(bad, "--freq");
      FAIL("accepted");
    } catch (const InputError& e) {
      CHECK(e.key() == "--freq");
      CHECK_THAT(std::string(e.what()), Catch::Matchers::Contains("allowed") || Catch::Matchers::Contains("> 0"));
    }
  }
}
