#include "core/run/stopping_rule.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "core/run/cycle_ledger.hpp"

namespace vgas {

const std::vector<std::string>& precision_target_observables() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out = CycleLedger::target_observables();
    out.push_back(obs::T_bed);
    out.push_back(obs::clustering_contrast);
    return out;
  }();
  return names;
}

StoppingRule::StoppingRule(const Scene& scene, const RunControl& control, Clock::time_point start)
    : cancelled_(control.cancelled),
      start_(start),
      wall_limit_(control.wall_time ? control.wall_time : scene.run.wall_time),
      rel_error_(scene.run.rel_error),
      targets_(scene.run.rel_error_of),
      target_(scene.run.rel_error ? scene.run.max_cycles : scene.run.cycles),
      max_cycles_(scene.run.max_cycles),
      min_cycles_for_error_(2 * scene.run.batches) {}

std::optional<std::string> StoppingRule::interruption() const {
  if (wall_limit_ && std::chrono::duration<double>(Clock::now() - start_).count() > *wall_limit_)
    return fmt::format("wall time limit of {:g} s reached", *wall_limit_);
  if (cancelled_ && cancelled_()) return std::string("cancelled");
  return std::nullopt;
}

double StoppingRule::stated_error(const Estimate& X, int measured) const {
  return measured > min_cycles_for_error_ ? X.stderr_ * (1 + X.stderr_uncertainty) : X.stderr_;
}

bool StoppingRule::within_target(const Estimate& X, int measured) const {
  return X.known() && std::isfinite(X.stderr_) && stated_error(X, measured) <= *rel_error_ * std::abs(X.value);
}

void StoppingRule::state_targeted_errors(Result& out) const {
  if (!rel_error_ || !out.complete || out.messages.count("cap")) return;
  const auto measured = out.diagnostics.find("measured_cycles");
  if (measured == out.diagnostics.end()) return;
  for (const std::string& name : targets_) {
    const auto it = out.observables.find(name);
    if (it == out.observables.end()) continue;
    const double stated = stated_error(it->second, static_cast<int>(measured->second));
    if (it->second.stderr_ > 0) out.diagnostics[name + "_stderr_upper_factor"] = stated / it->second.stderr_;
    it->second.stderr_ = stated;
  }
}

bool StoppingRule::cycles_done(int measured, const Observable& observable, Result& out) const {
  if (measured >= target_) {
    if (rel_error_) {
      std::string missed;  // the targets not reached (all of them when nothing was measured)
      for (const std::string& name : targets_)
        if (!within_target(observable(name), measured)) missed += (missed.empty() ? "" : ", ") + name;
      if (missed.empty()) return true;  // reached exactly at the cap
      out.messages["cap"] = targets_.size() == 1
                                ? fmt::format("run.max_cycles = {} reached before stderr({})/{} < {:g}", max_cycles_,
                                              missed, missed, *rel_error_)
                                : fmt::format("run.max_cycles = {} reached before stderr(X)/X < {:g} for X = {}",
                                              max_cycles_, *rel_error_, missed);
      out.diagnostics["rel_error_cap_hit"] = 1;
    }
    return true;
  }
  // The error costs O(measured x window) (core/stats/correlated_error.cpp): tested every cycle up to
  // 200 measured cycles, then every measured/100 cycles (at most 1% more cycles than needed), so a
  // long targeted run does not spend quadratic time on its own error bars.
  const bool test_now = measured % std::max(1, measured / 100) == 0;
  if (!rel_error_ || measured < min_cycles_for_error_ || !test_now) return false;
  return std::all_of(targets_.begin(), targets_.end(),
                     [&](const std::string& name) { return within_target(observable(name), measured); });
}

}  // namespace vgas
