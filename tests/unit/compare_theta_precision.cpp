// Precision-targeted scans (compare/theta_precision.hpp): the per-point errors that --theta-error
// allocates give theta its target error, on a synthetic level with known noise.
#include <catch2/catch.hpp>

#include <cmath>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <vector>

#include "compare/theta_precision.hpp"
#include "core/scene/errors.hpp"
#include "core/stats/power_law_fit.hpp"

using namespace vgas;
using namespace vgas::compare;

TEST_CASE("theta precision: the allocated point errors give theta its target on a synthetic level", "[compare][unit]") {
  // The paper's sweep: f = 10 ... 30 Hz, V = 4 A f with A = 25 mm.
  std::vector<double> V;
  for (int f = 10; f <= 30; f += 2) V.push_back(4 * 0.025 * f);
  const double E = 0.01;
  const auto e = relative_errors_for_theta(V, E);
  REQUIRE(e.size() == V.size());
  // The ends carry the slope: they get the smallest errors (the most cycles); none above the cap.
  CHECK(e.front() < e[5]);
  CHECK(e.back() < e[5]);
  for (double x : e) CHECK(x <= max_relative_error);
  CHECK(theta_stderr_from_points(V, e) <= E * (1 + 1e-12));
  // A synthetic level: P = 0.3 V^1.2 (1 + e_i g), g ~ N(0, 1). The fitted theta scatters by E.
  gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 17);
  const int reps = 4000;
  double sum = 0, sum2 = 0;
  for (int r = 0; r < reps; ++r) {
    std::vector<double> P;
    for (std::size_t i = 0; i < V.size(); ++i) P.push_back(0.3 * std::pow(V[i], 1.2) * (1 + e[i] * gsl_ran_gaussian(rng, 1.0)));
    const double theta = fit_power_law(V, P).theta;
    sum += theta, sum2 += theta * theta;
  }
  gsl_rng_free(rng);
  const double mean = sum / reps, sd = std::sqrt((sum2 - sum * sum / reps) / (reps - 1));
  CHECK(std::abs(mean - 1.2) < 4 * sd / std::sqrt(double(reps)));
  // sd of a sample sd over 4000 repetitions: sd / sqrt(2 * 3999) ~ 1.1%; 4 of them, plus the
  // second-order term of ln(1 + e g) (e <= 0.05: < 0.2%).
  const double predicted = theta_stderr_from_points(V, e);
  CHECK(sd / predicted == Approx(1.0).margin(4 / std::sqrt(2.0 * (reps - 1)) + 0.002));
  // With no cap in play the target is met exactly.
  CHECK(predicted == Approx(E).epsilon(1e-9));
  CHECK_THROWS(relative_errors_for_theta({1.0, 1.0}, 0.01));
  CHECK_THROWS(relative_errors_for_theta(V, 0.0));
}

TEST_CASE("theta precision: --theta-of names every exponent observable, T_bed included, and refuses others",
          "[compare][unit]") {
  CHECK(targetable_theta_observables() == std::vector<std::string>{"T_total", "T_bed", "N_c", "dI", "P"});
  CHECK(parse_theta_observables("P") == std::vector<std::string>{"P"});
  CHECK(parse_theta_observables("N_c,P,N_c") == std::vector<std::string>{"N_c", "P"});
  CHECK(parse_theta_observables("T_bed,P") == std::vector<std::string>{"T_bed", "P"});
  try {
    parse_theta_observables("P,clustering_contrast");
    FAIL("clustering_contrast accepted");
  } catch (const InputError& e) {
    CHECK(e.file() == "--theta-of");
    CHECK(std::string(e.what()).find("\"clustering_contrast\" cannot be targeted") != std::string::npos);
    CHECK(std::string(e.what()).find("allowed: T_total, T_bed, N_c, dI, P") != std::string::npos);
  }
  CHECK_THROWS_AS(parse_theta_observables(""), InputError);
}

TEST_CASE("theta precision: the report has a row per exponent observable, targeted ones with the target",
          "[compare][unit]") {
  std::vector<Result> results;
  for (double f : {10.0, 20.0, 30.0}) {
    Result r;
    r.level = "particles";
    r.scene.piston.frequency = f;
    r.observables["P"] = {f, 0.01 * f};
    r.observables["N_c"] = {2 * f, 0.02 * f};
    r.diagnostics["measured_cycles"] = 100;
    r.cost.wall_s = 1;
    results.push_back(r);
  }
  const std::string md = theta_precision_report(results, {}, 0.05, {"P"});
  CHECK(md.find("| particles | 1 | P | – | ") != std::string::npos);
  CHECK(md.find("| 0.05 | 0 | 300 | 3 |") != std::string::npos);       // P: targeted, 3 points, 1 s each
  CHECK(md.find("| N_c | – | ") != std::string::npos);
  CHECK(md.find("| not targeted |") != std::string::npos);               // N_c, T_total, T_bed, dI
}
