#pragma once
// Scans over (level, n, f): every point one run, in parallel over threads, each finished point
// stored at once (ScanStore), finished points skipped on a rerun.
#include <functional>
#include <vector>

#include "compare/scan_point.hpp"
#include "compare/scan_store.hpp"
#include "core/solver.hpp"

namespace vgas::compare {

using SolverLookup = std::function<SolveFunction(const std::string& level)>;

struct ScanSummary {
  int requested = 0, skipped = 0, ran = 0, incomplete = 0, failed = 0;
  std::vector<std::string> failures;  // "key: why"
};

// The points of a grid, ordered level, n, f.
std::vector<ScanPoint> scan_grid(const std::vector<std::string>& levels, const std::vector<double>& layers,
                                 const std::vector<double>& frequencies);

// One point of one scan: its base scene and the store it goes to.
struct ScanTask {
  const Scene* base;
  ScanStore* store;
  ScanPoint point;
};

// Runs the tasks whose point is not yet in its store, over one pool of threads (several scans at
// once keep the cores busy when each scan is small).
ScanSummary execute_tasks(const std::vector<ScanTask>& tasks, const SolverLookup& lookup, int threads,
                          Progress& progress, const std::function<bool()>& cancelled = {});

// Runs the points not yet in `store`. Points of a level that continues from its neighbour (hydro)
// run in order of f at each n and receive the previous Result as a warm start.
ScanSummary execute_scan(const Scene& base, const std::vector<ScanPoint>& points, ScanStore& store,
                         const SolverLookup& lookup, int threads, Progress& progress,
                         const std::function<bool()>& cancelled = {});

// Whether a level benefits from continuation along a frequency sweep.
bool uses_continuation(const std::string& level);

}  // namespace vgas::compare
