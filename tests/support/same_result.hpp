#pragma once
// Whether two runs measured the same thing bit for bit: observables, power, profiles, snapshots,
// time series and the diagnostics, less the wall and CPU times (which no two runs share).
#include <catch2/catch.hpp>

#include <string>

#include "core/run/result.hpp"
#include "tests/support/bitwise_equal.hpp"

namespace vgas_test {

inline void require_same_measurements(const vgas::Result& a, const vgas::Result& b) {
  auto same_estimates = [](const auto& x, const auto& y) {
    REQUIRE(x.size() == y.size());
    for (auto& [k, e] : x) {
      INFO(k);
      REQUIRE(y.count(k));
      CHECK(same(e.value, y.at(k).value));
      CHECK(same(e.stderr_, y.at(k).stderr_));
    }
  };
  same_estimates(a.observables, b.observables);
  same_estimates(a.power, b.power);
  REQUIRE(a.diagnostics.size() == b.diagnostics.size());
  for (auto& [k, v] : a.diagnostics) {
    if (k.find("wall") != std::string::npos || k.find("cpu") != std::string::npos) continue;
    INFO(k);
    REQUIRE(b.diagnostics.count(k));
    CHECK(same(v, b.diagnostics.at(k)));
  }
  REQUIRE(a.profiles.size() == b.profiles.size());
  for (std::size_t i = 0; i < a.profiles.size(); ++i)
    for (auto& [k, v] : a.profiles[i].field) {
      INFO("profile " << i << " " << k);
      CHECK(same(v, b.profiles[i].field.at(k)));
    }
  REQUIRE(a.snapshots.size() == b.snapshots.size());
  for (std::size_t i = 0; i < a.snapshots.size(); ++i) {
    CHECK(same(a.snapshots[i].time, b.snapshots[i].time));
    CHECK(same(a.snapshots[i].x, b.snapshots[i].x));
    CHECK(same(a.snapshots[i].z, b.snapshots[i].z));
  }
  CHECK(same(a.time_series.t, b.time_series.t));
  CHECK(a.messages == b.messages);
  CHECK(a.complete == b.complete);
  CHECK(a.cost.events == b.cost.events);
  CHECK(a.cost.steps == b.cost.steps);
}

}  // namespace vgas_test
