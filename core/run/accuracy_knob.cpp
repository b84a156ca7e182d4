#include "core/run/accuracy_knob.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace vgas {

namespace {

std::string num(double v) { return fmt::format("{:g}", v); }

}  // namespace

Knob ladder(std::string key, double value, std::vector<double> factors, bool finer_is_larger, KnobKind kind,
            double lo, double hi, bool integer, std::optional<double> order) {
  std::vector<double> v;
  for (double f : factors) {
    double x = value * f;
    if (integer) x = std::round(x);
    if (x >= lo && x <= hi) v.push_back(x);
  }
  v.push_back(value);
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  if (!finer_is_larger) std::reverse(v.begin(), v.end());
  Knob k{std::move(key), {}, num(value), kind, order, {}};
  for (double x : v) k.values.push_back(num(x));
  return k;
}

const char* kind_name(KnobKind k) {
  switch (k) {
    case KnobKind::statistical: return "statistical";
    case KnobKind::transient: return "transient";
    case KnobKind::discretisation: return "discretisation";
    case KnobKind::model: return "model";
  }
  return "?";
}

}  // namespace vgas
