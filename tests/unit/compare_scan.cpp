// Scans: resumption after an interruption, reproducible seeds, fits of theta(n).
#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <unistd.h>
#include <random>

#include "compare/exponents.hpp"
#include "compare/levels.hpp"
#include "compare/scan.hpp"
#include "core/io/scene_io.hpp"
#include "core/run/balance.hpp"

using namespace vgas;
using namespace vgas::compare;

namespace {

// A deterministic stand-in level: P = c V^2 with noise drawn from the point's seed, so a point's
// value depends only on its scene, never on the order or the thread it ran in.
Result fake_solve(const Scene& s, std::atomic<int>& calls) {
  ++calls;
  std::mt19937_64 rng(s.run.seed);
  std::normal_distribution<double> noise(0.0, 0.01);
  Result r;
  r.level = "fake";
  r.scene = s;
  const double V = s.piston_speed();
  r.observables["P"] = Estimate{3.0 * s.grains.layers * V * V * (1 + noise(rng)), 0.01};
  r.observables["T_total"] = Estimate{1e-5 * V * V * (1 + noise(rng)), 1e-7};
  return r;
}

std::string temp_path(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("vgas_tests_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto p = dir / name;
  std::filesystem::remove(p);
  return p.string();
}

}  // namespace

TEST_CASE("an interrupted scan resumes without recomputing finished points", "[compare][scan]") {
  const Scene base = parse_scene("[run]\ncycles = 40\n", "scan-test", {}, compare::scene_sections());
  const auto points = scan_grid({"fake"}, {1, 2}, {10, 15, 20, 25});
  std::atomic<int> calls{0};
  SolverLookup lookup = [&](const std::string&) -> SolveFunction {
    return [&](const Scene& s, const RunControl&, Progress&) { return fake_solve(s, calls); };
  };

  // Uninterrupted reference scan.
  const std::string ref_path = temp_path("ref.h5");
  ScanStore ref_store(ref_path, base);
  Progress quiet;
  execute_scan(base, points, ref_store, lookup, 2, quiet);
  REQUIRE(calls == 8);

  // Interrupted after 3 points, then rerun.
  const std::string path = temp_path("resumed.h5");
  calls = 0;
  {
    ScanStore store(path, base);
    auto cancel_after_three = [&] { return calls >= 3; };
    const ScanSummary s = execute_scan(base, points, store, lookup, 1, quiet, cancel_after_three);
    CHECK(s.ran + s.failed < 8);
  }
  const int done_before = [&] {
    ScanStore reopened(path, base);
    return reopened.loaded_points();
  }();
  CHECK(done_before >= 2);
  CHECK(done_before < 8);
  calls = 0;
  ScanStore store(path, base);
  const ScanSummary s = execute_scan(base, points, store, lookup, 2, quiet);
  CHECK(s.skipped == done_before);
  CHECK(calls == 8 - done_before);  // finished points were not recomputed

  // The resumed scan equals the uninterrupted one, point by point.
  const auto a = read_scan_points(ref_path), b = read_scan_points(path);
  REQUIRE(a.size() == 8);
  REQUIRE(b.size() == 8);
  for (auto& [key, r] : a) {
    REQUIRE(b.count(key));
    CHECK(b.at(key).get("P").value == r.get("P").value);
    CHECK(b.at(key).scene.run.seed == r.scene.run.seed);
  }
}

TEST_CASE("a scan file of another scene is refused", "[compare][scan]") {
  const Scene base = parse_scene("[run]\ncycles = 40\n", "scan-test", {}, compare::scene_sections());
  const std::string path = temp_path("other.h5");
  std::atomic<int> calls{0};
  SolverLookup lookup = [&](const std::string&) -> SolveFunction {
    return [&](const Scene& s, const RunControl&, Progress&) { return fake_solve(s, calls); };
  };
  {
    ScanStore store(path, base);
    Progress quiet;
    execute_scan(base, scan_grid({"fake"}, {1}, {10}), store, lookup, 1, quiet);
  }
  const Scene other = parse_scene("[run]\ncycles = 50\n", "scan-test", {}, compare::scene_sections());
  CHECK_THROWS_WITH(ScanStore(path, other), Catch::Contains("different scene"));
}

TEST_CASE("a second store on the same scan file is refused while the first holds it", "[compare][scan]") {
  const Scene base = parse_scene("[run]\ncycles = 40\n", "scan-test", {}, compare::scene_sections());
  const std::string path = temp_path("locked.h5");
  std::atomic<int> calls{0};
  {
    ScanStore first(path, base);
    CHECK(std::filesystem::exists(path + ".lock"));
    CHECK_THROWS_WITH(ScanStore(path, base), Catch::Contains("another vgas scan") && Catch::Contains("process"));
    first.add("fake/n=1,f=10", fake_solve(ScanPoint{"fake", 1, 10}.scene(base), calls));
  }
  CHECK_FALSE(std::filesystem::exists(path + ".lock"));  // released and removed with the store
  ScanStore again(path, base);                           // free again: resumes
  CHECK(again.loaded_points() == 1);
}

TEST_CASE("grid values closer than 6 significant digits are distinct points", "[compare][scan]") {
  const ScanPoint a{"particles", 1.0000001, 20}, b{"particles", 1.0000002, 20};
  CHECK(a.key() != b.key());
  CHECK(ScanPoint{"particles", 1.5, 20}.key() == "particles/n=1.5,f=20");  // ordinary keys as before
  const Scene base = parse_scene("[run]\ncycles = 40\n", "scan-test", {}, compare::scene_sections());
  const std::string path = temp_path("close.h5");
  std::atomic<int> calls{0};
  SolverLookup lookup = [&](const std::string&) -> SolveFunction {
    return [&](const Scene& s, const RunControl&, Progress&) { return fake_solve(s, calls); };
  };
  ScanStore store(path, base);
  Progress quiet;
  const ScanSummary s = execute_scan(base, scan_grid({"fake"}, {1.0000001, 1.0000002}, {20, 20.000001}), store, lookup, 1, quiet);
  CHECK(s.ran == 4);
  CHECK(store.results().size() == 4);
}

TEST_CASE("a scan resumes whatever the order of the --set flags", "[compare][scan]") {
  const std::string text = "[run]\ncycles = 40\n";
  const std::string path = temp_path("setorder.h5");
  {
    ScanStore store(path, parse_scene(text, "scan-test", {"grains.mass=4e-5", "piston.stroke=0.02"}, compare::scene_sections()));
    store.set_fits({});  // writes the file
  }
  CHECK_NOTHROW(ScanStore(path, parse_scene(text, "scan-test", {"piston.stroke = 0.02", "grains.mass=4e-5"}, compare::scene_sections())));
  CHECK_THROWS_WITH(ScanStore(path, parse_scene(text, "scan-test", {"piston.stroke=0.03", "grains.mass=4e-5"}, compare::scene_sections())),
                    Catch::Contains("different scene"));
  CHECK(canonical_overrides({"a.b=1", "c.d=2", "a.b=3"}) == canonical_overrides({"c.d = 2", "a.b=3"}));
}

TEST_CASE("point seeds depend only on the base seed and (n, f)", "[compare][scan]") {
  CHECK(point_seed(1, 2.0, 20.0) == point_seed(1, 2.0, 20.0));
  CHECK(point_seed(1, 2.0, 20.0) != point_seed(2, 2.0, 20.0));
  CHECK(point_seed(1, 2.0, 20.0) != point_seed(1, 2.0, 22.0));
  CHECK(point_seed(1, 2.0, 20.0) != point_seed(1, 2.5, 20.0));
  const Scene base = parse_scene("", "seed-test", {}, compare::scene_sections());
  const Scene s = ScanPoint{"particles", 2.5, 22}.scene(base);
  CHECK(s.grains.layers == 2.5);
  CHECK(s.piston.frequency == 22);
  CHECK(s.run.seed == point_seed(base.run.seed, 2.5, 22));
}

TEST_CASE("theta(n) fits recover the exponents of synthetic power laws", "[compare][fit]") {
  const Scene base = parse_scene("", "fit-test", {}, compare::scene_sections());
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::vector<Result> results;
  for (double n : {1.0, 2.0})
    for (double f = 10; f <= 30; f += 2) {
      Result r;
      r.level = "synthetic";
      r.scene = ScanPoint{"synthetic", n, f}.scene(base);
      const double V = r.scene.piston_speed();
      const double theta = n == 1.0 ? 2.0 : 1.3;
      r.observables["P"] = Estimate{0.7 * std::pow(V, theta) * std::exp(noise(rng)), 0.0};
      // A broken power law: a jump of 0.5 in ln X halfway through.
      r.observables["N_c"] = Estimate{50 * V * (f > 20 ? std::exp(0.5) : 1.0), 0.0};
      results.push_back(r);
    }
  const auto fits = fit_exponents(results);
  int seen = 0;
  for (auto& f : fits) {
    if (f.observable == "P") {
      ++seen;
      const double expected = f.layers == 1.0 ? 2.0 : 1.3;
      CHECK(std::abs(f.fit.theta - expected) < 3 * f.fit.theta_stderr);
      CHECK(f.fit.theta_stderr > 0);
      CHECK(f.fit.theta_stderr < 0.1);
      CHECK(f.fit.is_power_law);
      CHECK(f.fit.points == 11);
    }
    if (f.observable == "N_c") CHECK_FALSE(f.fit.is_power_law);  // the 0.25 rule fires
  }
  CHECK(seen == 2);
}

TEST_CASE("a resumed continuing sweep reruns its stored points as warm-ups and gives the same points",
          "[compare][scan]") {
  // A stand-in for a continuing level (named "hydro": compare/ continues that level along f):
  // each point's value depends on the chain before it, as a warm start does at the solver's
  // tolerance.
  const Scene base = parse_scene("[run]\ncycles = 40\n", "scan-test", {}, compare::scene_sections());
  std::atomic<int> calls{0};
  SolverLookup lookup = [&](const std::string&) -> SolveFunction {
    return [&](const Scene& s, const RunControl& control, Progress&) {
      ++calls;
      Result r;
      r.level = "hydro";
      r.scene = s;
      const double history = control.previous ? control.previous->observables.at("P").value : 0.0;
      r.observables["P"] = Estimate{s.piston_speed() + 1e-3 * history, 0.0};
      return r;
    };
  };
  Progress quiet;
  const auto all = scan_grid({"hydro"}, {1}, {10, 15, 20, 25});
  const std::string ref_path = temp_path("chain_ref.h5");
  {
    ScanStore ref(ref_path, base);
    execute_scan(base, all, ref, lookup, 1, quiet);
  }
  // Interrupted after two points of the sweep (f = 10 and 15 stored), then resumed.
  const std::string path = temp_path("chain_resumed.h5");
  {
    ScanStore partial(path, base);
    calls = 0;
    execute_scan(base, all, partial, lookup, 1, quiet, [&] { return calls >= 3; });  // the third is not stored
  }
  REQUIRE(ScanStore(path, base).loaded_points() == 2);
  calls = 0;
  ScanStore store(path, base);
  const ScanSummary s = execute_scan(base, all, store, lookup, 1, quiet);
  CHECK(s.skipped == 2);
  CHECK(s.ran == 2);
  CHECK(calls == 4);  // f = 10 and 15 again as warm-ups, then 20 and 25
  const auto a = read_scan_points(ref_path), b = read_scan_points(path);
  REQUIRE(a.size() == 4);
  REQUIRE(b.size() == 4);
  for (auto& [key, r] : a) {
    INFO(key);
    CHECK(r.observables.at("P").value == b.at(key).observables.at("P").value);
  }
}

TEST_CASE("a scan point stored with the old balance names resumes with today's balances", "[compare][scan]") {
  // As the cycle-resolved continuum level stored a point before the one balance formulation
  // (core/run/balance.hpp): unsigned relative balances and closures under its own names.
  const Scene base = parse_scene("[run]\ncycles = 40\n", "scan-test", {}, compare::scene_sections());
  Result old;
  old.level = "hydro";
  old.complete = true;
  old.scene = base;
  const double W = weight_per_length(base);
  old.observables["P"] = Estimate{0.5, 5e-5};
  old.observables["piston_force"] = Estimate{0.5 + W - 3e-5, 6e-5};
  old.power["injected"] = Estimate{0.2, 2e-5};
  old.power["dissipated"] = Estimate{0.2, 2e-5};
  old.diagnostics = {{"energy_balance_rel", 0.0}, {"momentum_balance_rel", 3e-5 / (0.5 + W)},
                     {"energy_closure_rel", 1e-6}, {"momentum_closure_rel", 1e-5}, {"cycles", 12}};
  const std::string path = temp_path("old_balances.h5");
  {
    ScanStore store(path, base);
    store.add("hydro/n=2,f=20", old);
  }
  ScanStore resumed(path, base);  // the file as a resumed scan reads it
  REQUIRE(resumed.loaded_points() == 1);
  CHECK(resumed.has("hydro/n=2,f=20"));
  const Result r = resumed.results().at("hydro/n=2,f=20");
  for (const char* name : {"energy_balance_rel", "momentum_balance_rel", "energy_closure_rel", "momentum_closure_rel"})
    CHECK(r.diagnostics.count(name) == 0);
  CHECK(r.diagnostics.at(balance::momentum.imbalance) == Approx(-3e-5).epsilon(1e-6));  // signed now
  CHECK(r.diagnostics.at(balance::momentum.stderr_) == Approx(std::hypot(5e-5, 6e-5)));
  CHECK(r.diagnostics.at(balance::momentum.relative) == Approx(-3e-5 / (0.5 + W)).epsilon(1e-6));
  CHECK(r.diagnostics.at(balance::energy.imbalance) == 0.0);
  CHECK(r.diagnostics.at("cycles") == 12);
  CHECK(read_scan_points(path).at("hydro/n=2,f=20").diagnostics == r.diagnostics);
}
