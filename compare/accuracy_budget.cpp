#include "compare/accuracy_budget.hpp"

#include <cmath>

#include "compare/profile_distance.hpp"

namespace vgas::compare {

namespace {

const std::vector<double>* density(const Result& r) {
  if (r.profiles.empty()) return nullptr;
  auto it = r.profiles[0].field.find("n");
  return it == r.profiles[0].field.end() ? nullptr : &it->second;
}

double profile_gap(const Result& a, const Result& b) {
  const auto *na = density(a), *nb = density(b);
  if (!na || !nb) return NAN;
  return profile_distance(a.profiles[0].z, *na, b.profiles[0].z, *nb);
}

double finite_or_zero(double x) { return std::isfinite(x) ? x : 0.0; }

}  // namespace

RungError rung_error(const Result& run, const Result& finest, const Result* reference, const std::string& observable) {
  RungError e;
  if (observable == "profile") {
    e.to_finest = &run == &finest ? 0.0 : profile_gap(run, finest);
    if (reference) e.to_reference = profile_gap(run, *reference);
    return e;
  }
  const Estimate x = run.get(observable), f = finest.get(observable);
  if (!x.known()) return e;
  e.value = x.value;
  e.own = std::abs(x.stderr_ / x.value);
  if (f.known()) {
    e.to_finest = std::abs(x.value / f.value - 1);
    // The difference of two independent runs (0 for the finest run itself).
    e.to_finest_sigma = &run == &finest ? 0.0 : std::hypot(finite_or_zero(x.stderr_), finite_or_zero(f.stderr_)) / std::abs(f.value);
  }
  if (reference && reference->get(observable).known()) {
    const Estimate r = reference->get(observable);
    e.to_reference = std::abs(x.value / r.value - 1);
    e.to_reference_sigma = &run == reference ? 0.0 : std::hypot(finite_or_zero(x.stderr_), finite_or_zero(r.stderr_)) / std::abs(r.value);
  }
  return e;
}

Convergence convergence(const Knob& knob, const std::vector<KnobRun>& runs, const std::string& observable) {
  Convergence c;
  if (runs.size() < 3 || observable == "profile") return c;
  const std::size_t n = runs.size();
  const Estimate f1 = runs[n - 3].result.get(observable), f2 = runs[n - 2].result.get(observable),
                 f3 = runs[n - 1].result.get(observable);
  double h1, h2, h3;
  try {
    h1 = std::stod(runs[n - 3].value), h2 = std::stod(runs[n - 2].value), h3 = std::stod(runs[n - 1].value);
  } catch (const std::exception&) {
    return c;  // not a numeric knob (a model)
  }
  if (!f1.known() || !f2.known() || !f3.known() || !(h1 > 0 && h2 > 0 && h3 > 0)) return c;
  const double d12 = f1.value - f2.value, d23 = f2.value - f3.value;
  const double s23 = std::hypot(finite_or_zero(f2.stderr_), finite_or_zero(f3.stderr_));
  c.resolved = std::abs(d23) > 2 * s23;
  // Knob values may grow with resolution (cells) or shrink (time step): the step is h or 1/h.
  const double r = std::abs(std::log(h2 / h3)) > 0 ? std::max(h2 / h3, h3 / h2) : 0;
  if (r > 1 && d12 != 0 && d23 != 0 && d12 / d23 > 0) c.observed_order = std::log(d12 / d23) / std::log(r);
  if (knob.order && r > 1) c.extrapolated = f3.value - d23 / (std::pow(r, *knob.order) - 1);
  return c;
}

std::string ErrorBudget::dominant() const {
  std::string best = "statistical";
  double top = finite_or_zero(statistical);
  for (auto [name, v] : {std::pair{"transient", transient}, std::pair{"discretisation", discretisation}, std::pair{"model", model}})
    if (finite_or_zero(v) > top) top = v, best = name;
  return best;
}

ErrorBudget error_budget(const LevelSweep& sweep, const Result* reference, const std::string& observable) {
  ErrorBudget b;
  if (!sweep.scene_default) return b;
  const Result& def = *sweep.scene_default;
  const RungError self = rung_error(def, def, reference, observable);
  b.statistical = self.own;
  double budget_sigma = std::isfinite(self.own) ? self.own : 0.0;
  for (auto& [knob, runs] : sweep.knobs) {
    if (runs.empty()) continue;
    if (knob.kind == KnobKind::transient) {
      const RungError e = rung_error(def, runs.back().result, reference, observable);
      b.transient = e.to_finest > 2 * e.to_finest_sigma ? e.to_finest : 0.0;
    }
    if (knob.kind != KnobKind::discretisation) continue;
    RungError e = rung_error(def, runs.back().result, reference, observable);
    const Convergence c = convergence(knob, runs, observable);
    if (c.extrapolated && c.resolved && std::isfinite(e.value)) e.to_finest = std::abs(e.value / *c.extrapolated - 1);
    const double d = e.to_finest > 2 * e.to_finest_sigma || observable == "profile" ? e.to_finest : 0.0;
    if (std::isfinite(d) && !(d <= b.discretisation)) b.discretisation = d, b.discretisation_knob = knob.key;
  }
  if (reference) {
    const double sigma = std::isfinite(self.to_reference_sigma) ? self.to_reference_sigma : budget_sigma;
    const double explained = std::hypot(2 * sigma, std::isfinite(b.discretisation) ? b.discretisation : 0.0);
    b.model = self.to_reference > explained ? self.to_reference : 0.0;
  }
  return b;
}

}  // namespace vgas::compare
