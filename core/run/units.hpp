#pragma once
// The SI unit of each observable a Result holds (core/run/result.hpp), in one place for everything that
// prints or tabulates them: the run summary, the level comparison.
#include <string>

#include "core/run/result.hpp"

namespace vgas {

// "N/m", "1/s", ...; "1" for a ratio; "" for a name no level fills (printed without a unit).
inline std::string unit_of(const std::string& observable) {
  if (observable == obs::pressure || observable == obs::piston_force) return "N/m";
  if (observable == obs::lid_rate) return "1/s";
  if (observable == obs::lid_impulse) return "N s";
  if (observable == obs::T_total || observable == obs::T_bed) return "J";
  if (observable == "clustering_contrast" || observable == "densest_quarter_fraction") return "1";
  return "";
}

// Every entry of Result::power is a power per box.
inline std::string power_unit() { return "W"; }

}  // namespace vgas
