#include "compare/theta_precision.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <numeric>
#include <stdexcept>

#include "compare/levels.hpp"
#include "core/run/stopping_rule.hpp"
#include "core/scene/errors.hpp"

namespace vgas::compare {

namespace {

std::vector<double> centred_logs(const std::vector<double>& V) {
  std::vector<double> w(V.size());
  for (std::size_t i = 0; i < V.size(); ++i) w[i] = std::log(V[i]);
  const double mean = std::accumulate(w.begin(), w.end(), 0.0) / double(w.size());
  for (double& x : w) x -= mean;
  return w;
}

}  // namespace

const std::vector<std::string>& targetable_theta_observables() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    const auto& targets = precision_target_observables();
    for (auto& X : exponent_observables())
      if (std::find(targets.begin(), targets.end(), X) != targets.end()) out.push_back(X);
    return out;
  }();
  return names;
}

std::vector<std::string> parse_theta_observables(const std::string& list) {
  const auto& allowed = targetable_theta_observables();
  const std::string allowed_text = fmt::format("{}", fmt::join(allowed, ", "));
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string X = list.substr(start, comma - start);
    if (std::find(allowed.begin(), allowed.end(), X) == allowed.end())
      throw InputError("--theta-of", "theta-of",
                       fmt::format("\"{}\" cannot be targeted; allowed: {}", X, allowed_text));
    if (std::find(out.begin(), out.end(), X) == out.end()) out.push_back(X);
    start = comma + 1;
  }
  return out;
}

std::vector<double> relative_errors_for_theta(const std::vector<double>& V, double theta_error) {
  const auto w = centred_logs(V);
  double S = 0, sum_abs = 0;
  for (double x : w) S += x * x, sum_abs += std::abs(x);
  if (!(theta_error > 0) || !(S > 0)) throw std::invalid_argument("relative_errors_for_theta: needs E > 0 and two distinct speeds");
  // e_i = k |w_i|^(-1/2): Var(theta) = k^2 sum |w_i| / S^2 = E^2.
  const double k = theta_error * S / std::sqrt(sum_abs);
  std::vector<double> e(w.size());
  for (std::size_t i = 0; i < w.size(); ++i)
    e[i] = std::abs(w[i]) > 0 ? std::min(max_relative_error, k / std::sqrt(std::abs(w[i]))) : max_relative_error;
  return e;
}

double theta_stderr_from_points(const std::vector<double>& V, const std::vector<double>& e) {
  const auto w = centred_logs(V);
  double S = 0, var = 0;
  for (std::size_t i = 0; i < w.size(); ++i) S += w[i] * w[i], var += w[i] * w[i] * e[i] * e[i];
  return S > 0 ? std::sqrt(var) / S : NAN;
}

std::string theta_precision_report(const std::vector<Result>& results, const std::vector<ExponentFit>& fits,
                                   double theta_error, const std::vector<std::string>& targeted) {
  struct Sweep {
    std::vector<double> V;
    std::map<std::string, std::vector<double>> e;  // relative errors per exponent observable
    double wall = 0, cycles = 0;
    int capped = 0;
  };
  std::map<std::pair<std::string, double>, Sweep> sweeps;
  for (const Result& r : results) {
    Sweep& s = sweeps[{r.level, r.scene.grains.layers}];
    s.V.push_back(r.scene.piston_speed());
    for (auto& X : exponent_observables()) {
      const Estimate x = r.get(X);
      s.e[X].push_back(x.known() ? x.relative_error() : NAN);
    }
    s.wall += r.cost.wall_s;
    if (auto it = r.diagnostics.find("measured_cycles"); it != r.diagnostics.end()) s.cycles += it->second;
    if (r.diagnostics.count("rel_error_cap_hit")) ++s.capped;
  }
  std::string md = "| level | n | X | theta(X) ± fit error | statistical error from the points | target | points at "
                   "the cycle cap | measured cycles (sweep) | wall s (sweep) |\n|---|---|---|---|---|---|---|---|---|\n";
  for (auto& [key, s] : sweeps)
    for (auto& X : exponent_observables()) {
      const ExponentFit* fit = nullptr;
      for (auto& f : fits)
        if (f.level == key.first && f.layers == key.second && f.observable == X) fit = &f;
      const LevelDescriptor* level = find_level(key.first);
      const bool deterministic = level && !level->stochastic;  // its points take no target (scan_command.cpp)
      const bool is_target = std::find(targeted.begin(), targeted.end(), X) != targeted.end();
      md += fmt::format("| {} | {:g} | {} | {} | {:.3g} | {} | {} | {:.0f} | {:.3g} |\n", key.first, key.second, X,
                        fit ? fmt::format("{:.3f} ± {:.3f}", fit->fit.theta, fit->fit.theta_stderr) : "–",
                        theta_stderr_from_points(s.V, s.e.at(X)),
                        deterministic ? std::string("– (deterministic)")
                        : is_target   ? fmt::format("{:g}", theta_error)
                                      : std::string("not targeted"),
                        s.capped, s.cycles,
                        s.wall);
    }
  return md;
}

}  // namespace vgas::compare
