// The Fig. 2b claims of `vgas paper` on synthetic P(n) curves: the maximum near n = 1 is sought
// below the resonance the paper reports for n >= 4, and the resonance claim asks for a rise of P
// among the thick beds at some frequencies, not at all of them.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <cmath>

#include <string>
#include <vector>

#include "compare/levels.hpp"
#include "compare/paper_claims.hpp"
#include "core/io/scene_io.hpp"
#include "core/run/balance.hpp"

using namespace vgas;
using namespace vgas::compare;

namespace {

// P(n) rises to a maximum at n = 1 and falls; at the frequencies in `resonant` it rises again from
// n = 5 on. Standard errors 1% of P.
ScanData gravity_rv(const std::vector<double>& layers, const std::vector<double>& resonant) {
  ScanData s;
  for (double f : {10.0, 20.0, 30.0})
    for (double n : layers) {
      Result r;
      r.level = "particles";
      r.scene = default_scene({fmt::format("piston.frequency={}", f), fmt::format("grains.layers={}", n)}, compare::scene_sections());
      double P = n <= 1 ? n : 1.0 / n;
      for (double g : resonant)
        if (g == f && n >= 5) P += 0.5 * (n - 4);
      r.observables["P"] = Estimate{P, 0.01 * P};
      s.points[fmt::format("f{}_n{}", f, n)] = r;
    }
  return s;
}

std::vector<Claim> claims_2b(const ScanData& s) {
  std::vector<Claim> out;
  for (const Claim& c : evaluate_claims({{"gravity_rv", s}}, {"particles"}))
    if (c.figure == "2b") out.push_back(c);
  return out;
}

const Claim* resonance_claim(const std::vector<Claim>& claims) {
  for (const Claim& c : claims)
    if (c.statement.find("resonance") != std::string::npos) return &c;
  return nullptr;
}

}  // namespace

TEST_CASE("paper claims: Fig. 2b maximum below the resonance, and the resonance at some frequencies", "[compare][paper]") {
  const std::vector<double> full{0.25, 0.5, 1, 2, 3, 4, 5, 6};
  SECTION("a resonance at one of three frequencies: every claim agrees") {
    const auto claims = claims_2b(gravity_rv(full, {20}));
    REQUIRE(claims.size() == 4);
    for (const Claim& c : claims) CHECK(c.verdict == Verdict::agrees);
    const Claim* r = resonance_claim(claims);
    REQUIRE(r);
    CHECK(r->measured.find("1 of 3") != std::string::npos);
  }
  SECTION("no resonance, or a resonance at every frequency: the resonance claim disagrees") {
    for (const std::vector<double>& resonant : {std::vector<double>{}, std::vector<double>{10, 20, 30}}) {
      const auto claims = claims_2b(gravity_rv(full, resonant));
      const Claim* r = resonance_claim(claims);
      REQUIRE(r);
      CHECK(r->verdict == Verdict::disagrees);
      // The maxima near n = 1 stand either way.
      for (const Claim& c : claims)
        if (&c != r) CHECK(c.verdict == Verdict::agrees);
    }
  }
  SECTION("a maximum that is not near n = 1 still disagrees") {
    ScanData s = gravity_rv(full, {});
    for (auto& [key, r] : s.points)
      if (r.scene.piston.frequency == 10) r.observables["P"] = Estimate{r.scene.grains.layers, 0.01};
    int disagree = 0;
    for (const Claim& c : claims_2b(s)) disagree += c.verdict == Verdict::disagrees && c.statement.find("f = 10 Hz") != std::string::npos;
    CHECK(disagree == 1);
  }
  SECTION("a grid without thick beds (quick) makes no resonance claim") {
    const auto claims = claims_2b(gravity_rv({0.5, 1, 2, 3, 4}, {20}));
    CHECK(claims.size() == 3);
    CHECK(resonance_claim(claims) == nullptr);
  }
}

namespace {

// Points whose balances are written as a level writes them (core/run/balance.hpp): F and P with
// errors of 1% of P, the imbalance `imbalance` (in units of the sides' combined error, or absolute
// when `exact`, a level without statistical errors).
ScanData balance_points(const std::vector<double>& imbalances, bool exact = false) {
  ScanData s;
  int k = 0;
  for (double imbalance : imbalances) {
    Result r;
    r.level = "particles";
    r.complete = true;
    r.scene = default_scene({fmt::format("grains.layers={}", 1 + k)}, compare::scene_sections());
    const double P = 0.4, err = exact ? 0.0 : 0.01 * P, W = weight_per_length(r.scene);
    r.observables["P"] = Estimate{P, err};
    r.observables["piston_force"] = Estimate{P + W + (exact ? imbalance : imbalance * std::hypot(err, err)), err};
    write_balances(r.diagnostics, period_averages(r));
    s.points[fmt::format("n{}", 1 + k++)] = r;
  }
  return s;
}

const Claim& balance_claim(const ScanData& s) {
  static std::vector<Claim> claims;
  claims = evaluate_claims({{"gravity_rv", s}}, {"particles"});
  for (const Claim& c : claims)
    if (c.figure == "balance") return c;
  FAIL("no balance claim");
  return claims.front();
}

}  // namespace

TEST_CASE("paper claims: the momentum balance reads the balance every level writes", "[compare][paper]") {
  SECTION("every imbalance within 4 combined errors (one at 3.9): agrees") {
    const Claim& c = balance_claim(balance_points({0.0, -1.5, 3.9}));
    CHECK(c.verdict == Verdict::agrees);
    CHECK(c.measured.find("3 points: 0 outside") != std::string::npos);
  }
  SECTION("one imbalance at 4.5 combined errors: disagrees") {
    const Claim& c = balance_claim(balance_points({0.0, 4.5, -1.0}));
    CHECK(c.verdict == Verdict::disagrees);
    CHECK(c.measured.find("3 points: 1 outside") != std::string::npos);
  }
  SECTION("an exact level: round-off agrees, a real imbalance does not") {
    CHECK(balance_claim(balance_points({1e-13, -1e-13}, true)).verdict == Verdict::agrees);
    CHECK(balance_claim(balance_points({1e-13, 1e-6}, true)).verdict == Verdict::disagrees);
  }
  SECTION("a point without balances is not counted") {
    ScanData s = balance_points({0.0, 1.0});
    s.points.at("n1").diagnostics.clear();
    CHECK(balance_claim(s).measured.find("1 points: 0 outside") != std::string::npos);
  }
}
