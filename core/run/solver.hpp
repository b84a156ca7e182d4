#pragma once
// The contract every level implements (docs/architecture.md):
//   Result <level>::solve(const Scene&, const RunControl&, Progress&);
#include <functional>
#include <optional>
#include <string>

#include "core/run/progress.hpp"
#include "core/run/result.hpp"
#include "core/scene/scene.hpp"

namespace vgas {

// How to run, as opposed to what to simulate (the Scene).
struct RunControl {
  int threads = 1;                      // a level may use several threads for one run
  std::optional<double> wall_time;      // s; overrides scene.run.wall_time
  std::function<bool()> cancelled;      // polled now and then; true stops the run (flagged incomplete)
  // Warm start for continuation (a level whose descriptor continues along a scan, today hydro):
  // the previous Result of a neighbouring scene at the same level, or null. A level takes from it
  // only what matches (its own level name, same disk count), else starts cold.
  const Result* previous = nullptr;
};

using SolveFunction = std::function<Result(const Scene&, const RunControl&, Progress&)>;

}  // namespace vgas
