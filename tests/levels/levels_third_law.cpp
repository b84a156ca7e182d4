// A third restitution law, defined and registered in this file only: adding a law is one type plus
// its registration (docs/architecture.md, "How to add a restitution law"). Here it is read from a
// scene, evaluated, averaged by hydro's quadrature fallback, run by a particle engine compiled for it
// here, and refused by name at load time by the levels whose hot loops were not compiled for it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <functional>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "compare/levels.hpp"
#include "core/io/scene_io.hpp"
#include "core/model/restitution.hpp"
#include "core/scene/errors.hpp"
#include "dsmc/solve.hpp"
#include "hydro/effective_restitution.hpp"
#include "particles/engine_laws.hpp"
#include "particles/solve.hpp"
#include "tests/support/same_result.hpp"

using namespace vgas;

namespace {

// r(v) = r1 - slope v, never below r_min: constant plus linear, with one kink where it meets r_min.
struct LinearRestitution {
  static constexpr const char* key = "linear";
  static constexpr auto parameters() {
    using P = LawParameter<LinearRestitution>;
    return std::array{P{"r1", &LinearRestitution::r1, 0.95, {0, 1, true, false, "0 < r1 <= 1"}},
                      P{"slope", &LinearRestitution::slope, 0.1, {0, 1e3, false, false, "0 <= slope <= 1e3 (s/m)"}},
                      P{"r_min", &LinearRestitution::r_min, 0.5, {0, 1, true, false, "0 < r_min <= 1"}}};
  }

  double r1 = 0.95, slope = 0.1, r_min = 0.5;

  double operator()(double v) const { return std::max(r_min, r1 - slope * v); }
  std::vector<double> kinks() const {
    if (slope > 0 && r1 > r_min) return {(r1 - r_min) / slope};
    return {};
  }
  std::string describe() const { return fmt::format("linear r = {:g} - {:g} v, at least {:g}", r1, slope, r_min); }
};

// The registration: the built-in list plus the new law (in the library, one line in
// core/model/restitution_laws.hpp).
using TestLaws = BuiltinLaws::with<LinearRestitution>;
const LawCatalog& test_catalog() {
  static const LawCatalog catalog = TestLaws::catalog(DefaultLaw::key);
  return catalog;
}

const std::string linear_section = "[restitution]\nlaw = \"linear\"\nr1 = 0.9\nslope = 0.2\nr_min = 0.6\n";

// A short vibrated bed (N = 50) for the runs.
Scene bed(const std::string& restitution_section) {
  return parse_scene(restitution_section, "third_law.toml",
                     {"grains.layers=0.5", "run.cycles=20", "run.transient=5", "run.batches=4", "gravity.g=9.8"},
                     compare::scene_sections(), test_catalog());
}

InputError input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no InputError");
  throw;
}

}  // namespace

TEST_CASE("A law registered in a test is read from a scene, checked and evaluated", "[laws]") {
  const Scene s = bed(linear_section);
  REQUIRE(s.restitution.get_if<LinearRestitution>());
  CHECK(s.restitution.key() == "linear");
  CHECK(s.restitution(0.5) == Approx(0.8));
  CHECK(s.restitution(10.0) == 0.6);
  REQUIRE(s.restitution.kinks().size() == 1);
  CHECK(s.restitution.kinks()[0] == Approx(1.5));
  CHECK_FALSE(s.restitution.constant());
  CHECK(describe_scene(s).find("linear r = 0.9 - 0.2 v") != std::string::npos);
  const auto j = scene_to_json(s);
  CHECK(j["restitution"]["law"] == "linear");
  CHECK(j["restitution"]["slope"] == 0.2);

  // Its parameters are range-checked and other laws' parameters named as such, with no code of its own.
  const InputError range = input_error_of([] { bed("[restitution]\nlaw = \"linear\"\nslope = -1\n"); });
  CHECK(range.key() == "restitution.slope");
  const InputError foreign = input_error_of([] { bed("[restitution]\nlaw = \"linear\"\nv0 = 0.3\n"); });
  CHECK(foreign.key() == "restitution.v0");
  CHECK(std::string(foreign.what()).find("law = \"velocity-dependent\"") != std::string::npos);
  // --set switches to it and drops the file's parameters of the law it replaces.
  const Scene switched = parse_scene("[restitution]\nlaw = \"constant\"\nr = 0.7\n", "t.toml",
                                     {"restitution.law=linear", "restitution.slope=0"}, compare::scene_sections(), test_catalog());
  CHECK(switched.restitution(3.0) == 0.95);
  // Without the registration the built-in catalogue does not know it.
  const InputError unknown = input_error_of([] { parse_scene(linear_section, "t.toml", {}, compare::scene_sections()); });
  CHECK(unknown.key() == "restitution.law");
}

TEST_CASE("Hydro averages a new law by quadrature split at its kink", "[laws]") {
  const RestitutionLaw law = LinearRestitution{0.9, 0.2, 0.6};
  // eps = 1/2 int x^3 e^{-x^2/2} (1 - r(s x)^2) dx by a fine midpoint rule, independent of GSL.
  auto midpoint = [&](double s, int k, auto h) {
    const int n = 400000;
    const double top = 40.0, dx = top / n;
    double sum = 0;
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) * dx;
      sum += std::pow(x, k) * std::exp(-0.5 * x * x) * h(law(s * x)) * dx;
    }
    return sum;
  };
  for (double s : {0.1, 1.0, 3.0, 20.0}) {
    INFO("s = " << s);
    const double eps = 0.5 * midpoint(s, 3, [](double r) { return 1 - r * r; });
    const double pf = std::sqrt(2 / M_PI) * midpoint(s, 2, [](double r) { return 1 + r; });
    CHECK(hydro::rayleigh_inelasticity(law, s) == Approx(eps).epsilon(1e-7));
    CHECK(hydro::rayleigh_pressure_factor(law, s) == Approx(pf).epsilon(1e-7));
  }
  // The tabulated form the continuum level uses.
  const hydro::EffectiveRestitution table(law, 3e-5, hydro::ImpactScale::pair);
  CHECK_FALSE(table.constant());
  const double T = 3e-5 * 0.5;  // s^2 = 2 T/m = 1
  CHECK(table.inelasticity(T) == Approx(hydro::rayleigh_inelasticity(law, 1.0)).epsilon(1e-4));
}

TEST_CASE("Levels not compiled for a law refuse it at load time, naming the key", "[laws]") {
  const Scene s = bed(linear_section);
  for (auto refuse : {particles::refuse_unusable_laws, dsmc::refuse_unusable_laws}) {
    const InputError e = input_error_of([&] { refuse(s); });
    CHECK(e.key() == "restitution.law");
    CHECK(std::string(e.what()).find("\"linear\"") != std::string::npos);
    CHECK(std::string(e.what()).find("constant, velocity-dependent") != std::string::npos);
  }
  // solve refuses before anything runs; a wall law is named by its own key.
  Progress quiet;
  CHECK(input_error_of([&] { particles::solve(s, RunControl{}, quiet); }).key() == "restitution.law");
  const Scene walls = bed("[wall_restitution]\nlaw = \"linear\"\n");
  CHECK(input_error_of([&] { dsmc::solve(walls, RunControl{}, quiet); }).key() == "wall_restitution.law");
  // The built-in laws pass.
  particles::refuse_unusable_laws(bed(""));
  dsmc::refuse_unusable_laws(bed(""));
}

TEST_CASE("A particle engine compiled for the new law runs it and with slope 0 is the constant law bit for bit",
          "[laws]") {
  Progress quiet;
  using Own = LawList<LinearRestitution>;
  const Result r = particles::run_engines_for<particles::GravityFlight, false, false, Own>(bed(linear_section), RunControl{}, quiet);
  CHECK(r.complete);
  CHECK(r.get(obs::pressure).value > 0);
  CHECK(std::abs(r.diagnostics.at("energy_imbalance_relative")) < 0.2);

  // The same hot loop: r = max(r_min, r1 - 0 v) = r1 exactly, so the run is the constant law's.
  const Scene flat = bed("[restitution]\nlaw = \"linear\"\nr1 = 0.8\nslope = 0\n");
  const Result a = particles::run_engines_for<particles::GravityFlight, false, false, Own>(flat, RunControl{}, quiet);
  const Result b = particles::solve(bed("[restitution]\nlaw = \"constant\"\nr = 0.8\n"), RunControl{}, quiet);
  vgas_test::require_same_measurements(a, b);
}
