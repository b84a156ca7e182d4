#include "core/run/non_finite.hpp"

#include <cmath>

namespace vgas {
namespace {

void collect(const std::map<std::string, Estimate>& values, const std::string& prefix, std::string& out) {
  for (const auto& [name, e] : values) {
    const bool value = std::isfinite(e.value), error = std::isfinite(e.stderr_);
    if (value && error) continue;
    out += (out.empty() ? "" : ", ") + prefix + name + (value ? " (its error)" : error ? "" : " (and its error)");
  }
}

}  // namespace

std::string non_finite_values(const Result& r) {
  std::string out;
  collect(r.observables, "", out);
  collect(r.power, "power.", out);
  return out;
}

void flag_non_finite(Result& r) {
  const std::string bad = non_finite_values(r);
  if (bad.empty()) return;
  r.complete = false;
  r.messages["non_finite"] = "not finite (NaN or infinite), so the result is incomplete: " + bad;
}

}  // namespace vgas
