// The one stopping rule (core/run/stopping_rule.hpp): fixed length, precision target with its cap,
// wall time and cancel.
#include <catch2/catch.hpp>

#include <chrono>

#include "core/io/scene_io.hpp"
#include "core/run/stopping_rule.hpp"

using namespace vgas;

namespace {
Scene scene_with(const std::string& run) { return parse_scene("[run]\n" + run, "stopping-rule"); }
const Estimate precise{1.0, 0.001}, rough{1.0, 0.5};
}  // namespace

TEST_CASE("stopping rule: a fixed-length run ends after run.cycles measured cycles", "[core][unit]") {
  const Scene s = scene_with("cycles = 50\nbatches = 5\n");
  const RunControl control;
  const StoppingRule rule(s, control);
  Result r;
  int asked = 0;
  auto P = [&](const std::string&) { ++asked; return precise; };
  CHECK_FALSE(rule.until_precise());
  CHECK(rule.target_cycles() == 50);
  CHECK_FALSE(rule.cycles_done(49, P, r));
  CHECK(rule.cycles_done(50, P, r));
  CHECK(asked == 0);  // P is not needed without a precision target
  CHECK(r.messages.empty());
}

TEST_CASE("stopping rule: a precision target stops once stderr(P) <= rel_error |P|, capped", "[core][unit]") {
  const Scene s = scene_with("cycles = 50\nbatches = 5\nrel_error = 0.01\nmax_cycles = 300\n");
  const RunControl control;
  const StoppingRule rule(s, control);
  Result r;
  CHECK(rule.until_precise());
  CHECK(rule.target_cycles() == 300);
  CHECK_FALSE(rule.cycles_done(9, [](const std::string&) { return precise; }, r));  // fewer than 2 x batches cycles
  CHECK(rule.cycles_done(10, [](const std::string&) { return precise; }, r));
  CHECK_FALSE(rule.cycles_done(100, [](const std::string&) { return rough; }, r));
  CHECK_FALSE(rule.cycles_done(100, [](const std::string&) { return Estimate{}; }, r));  // unknown P never satisfies it
  // Beyond 200 measured cycles the target is tested every measured/100 cycles (the error's cost).
  CHECK_FALSE(rule.cycles_done(251, [](const std::string&) { return precise; }, r));
  CHECK(rule.cycles_done(252, [](const std::string&) { return precise; }, r));
  CHECK(r.messages.empty());
  CHECK(rule.cycles_done(300, [](const std::string&) { return rough; }, r));
  CHECK(r.messages.at("cap") == "run.max_cycles = 300 reached before stderr(P)/P < 0.01");
  CHECK(r.diagnostics.at("rel_error_cap_hit") == 1);
}

TEST_CASE("stopping rule: the precision target can be on another observable, named in the cap message", "[core][unit]") {
  const Scene s = scene_with("cycles = 50\nbatches = 5\nrel_error = 0.01\nrel_error_of = \"N_c\"\nmax_cycles = 300\n");
  CHECK(s.run.rel_error_of == std::vector<std::string>{"N_c"});
  const StoppingRule rule(s, RunControl{});
  Result r;
  CHECK(rule.cycles_done(10, [](const std::string&) { return precise; }, r));
  CHECK(rule.cycles_done(300, [](const std::string&) { return rough; }, r));
  CHECK(r.messages.at("cap") == "run.max_cycles = 300 reached before stderr(N_c)/N_c < 0.01");
}

// A scan targeting theta of several observables (vgas scan --theta-error) needs every one of them
// precise: the run goes on while any is not, and the cap message names the ones that missed.
TEST_CASE("stopping rule: a precision target on several observables needs all of them", "[core][unit]") {
  const Scene s = scene_with("cycles = 50\nbatches = 5\nrel_error = 0.01\nrel_error_of = [\"P\", \"N_c\", \"dI\"]\nmax_cycles = 300\n");
  CHECK(s.run.rel_error_of == std::vector<std::string>{"P", "N_c", "dI"});
  const StoppingRule rule(s, RunControl{});
  Result r;
  const auto all_but_N_c = [](const std::string& name) { return name == "N_c" ? rough : precise; };
  CHECK_FALSE(rule.cycles_done(10, all_but_N_c, r));
  CHECK(rule.cycles_done(10, [](const std::string&) { return precise; }, r));
  CHECK(r.messages.empty());
  CHECK(rule.cycles_done(300, all_but_N_c, r));
  CHECK(r.messages.at("cap") == "run.max_cycles = 300 reached before stderr(X)/X < 0.01 for X = N_c");
  // Reached exactly at the cap: complete, no cap message.
  Result reached;
  CHECK(rule.cycles_done(300, [](const std::string&) { return precise; }, reached));
  CHECK(reached.messages.empty());
  CHECK_FALSE(reached.diagnostics.count("rel_error_cap_hit"));
}

// Past its first test a run is stopped on, and states, the upper bound stderr (1 + delta) of a
// targeted error (core/run/stopping_rule.hpp): here 0.009 with delta = 0.2 against a target of 0.01.
TEST_CASE("stopping rule: past the first test the target holds for the error's upper bound, which the run states",
          "[core][unit]") {
  const Scene s = scene_with("cycles = 50\nbatches = 5\nrel_error = 0.01\nmax_cycles = 300\n");
  const StoppingRule rule(s, RunControl{});
  Estimate noisy{1.0, 0.009};
  noisy.stderr_uncertainty = 0.2;
  const auto P = [&](const std::string&) { return noisy; };
  Result r;
  CHECK(rule.cycles_done(10, P, r));        // the first test (2 x batches): the estimate, 0.009
  CHECK_FALSE(rule.cycles_done(11, P, r));  // later: 0.009 x 1.2 = 0.0108 > 0.01
  auto finished = [&](int measured, bool complete, bool cap) {
    Result out;
    out.complete = complete;
    out.observables["P"] = noisy;
    out.observables["N_c"] = noisy;  // not targeted
    out.diagnostics["measured_cycles"] = measured;
    if (cap) out.messages["cap"] = "reached";
    rule.state_targeted_errors(out);
    return out;
  };
  const Result later = finished(40, true, false);
  CHECK(later.get("P").stderr_ == Approx(0.0108));
  CHECK(later.diagnostics.at("P_stderr_upper_factor") == Approx(1.2));
  CHECK(later.get("N_c").stderr_ == 0.009);
  CHECK(finished(10, true, false).get("P").stderr_ == 0.009);   // stopped at the first test
  CHECK(finished(300, true, true).get("P").stderr_ == 0.009);   // capped: not stopped on its error
  CHECK(finished(40, false, false).get("P").stderr_ == 0.009);  // interrupted
  Result fixed_length;  // without a target nothing changes
  fixed_length.observables["P"] = noisy;
  fixed_length.diagnostics["measured_cycles"] = 40;
  StoppingRule(scene_with("cycles = 50\n"), RunControl{}).state_targeted_errors(fixed_length);
  CHECK(fixed_length.get("P").stderr_ == 0.009);
}

TEST_CASE("stopping rule: wall time (control over scene) and cancel interrupt a run", "[core][unit]") {
  const auto long_ago = StoppingRule::Clock::now() - std::chrono::seconds(10);
  const Scene s = scene_with("wall_time = 5\n");
  RunControl control;
  CHECK(StoppingRule(s, control, long_ago).interruption() == "wall time limit of 5 s reached");
  control.wall_time = 60;  // RunControl overrides the scene
  CHECK_FALSE(StoppingRule(s, control, long_ago).interruption());
  control.cancelled = [] { return true; };
  CHECK(StoppingRule(s, control, long_ago).interruption() == "cancelled");
  const Scene open = scene_with("cycles = 10\nbatches = 5\n");
  CHECK_FALSE(StoppingRule(open, RunControl{}).interruption());
}
