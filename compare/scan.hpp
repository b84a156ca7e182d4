#pragma once
// Scans over (level, n, f): every point one run, in parallel over threads, each finished point
// stored at once (ScanStore), finished points skipped on a rerun.
#include <functional>
#include <vector>

#include "compare/levels.hpp"
#include "compare/scan_point.hpp"
#include "compare/scan_store.hpp"
#include "core/run/solver.hpp"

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

// The units of work of a scan: chains of task indices run in order by one worker (a continuing
// level's frequency sweep at one n of one scan, in order of f, or a single point otherwise),
// largest beds and longest chains first. Tasks whose point is already in its store are counted in
// `skipped` and left out, except in a continuing chain with points still to run: there a stored
// point before the last one to run is rerun as a warm-up (its index carries warm_up_flag), so a
// resumed sweep continues from the same states as an uninterrupted one and gives the same points.
std::vector<std::vector<std::size_t>> plan_chains(const std::vector<ScanTask>& tasks, int& skipped);
// The same plan with "already stored" told by `stored` (tasks without a store: `vgas paper --plan`).
std::vector<std::vector<std::size_t>> plan_chains(const std::vector<ScanTask>& tasks,
                                                  const std::function<bool(const ScanTask&)>& stored, int& skipped);
inline constexpr std::size_t warm_up_flag = std::size_t(1) << 63;

// Runs one chain: each point's Result, or its failure, is handed on as soon as it is known (the
// previous Result of the chain is the next one's warm start; a warm-up's is handed on neither way). Stops early when `cancelled` (an
// interrupted point is handed on neither way). Thread-safe as long as the callbacks are.
void run_chain(const std::vector<ScanTask>& tasks, const std::vector<std::size_t>& chain, const SolverLookup& lookup,
               const std::function<bool()>& cancelled, const std::function<void(std::size_t task, Result)>& on_result,
               const std::function<void(std::size_t task, const std::string& why)>& on_failure);

// Runs the tasks whose point is not yet in its store, over one pool of threads (several scans at
// once keep the cores busy when each scan is small). Under mpirun with more than one rank, the
// chains are spread over the ranks instead (compare/scan_mpi.hpp): call this on rank 0 only.
ScanSummary execute_tasks(const std::vector<ScanTask>& tasks, const SolverLookup& lookup, int threads,
                          Progress& progress, const std::function<bool()>& cancelled = {});

// Runs the points not yet in `store`. Points of a level that continues from its neighbour (hydro)
// run in order of f at each n and receive the previous Result as a warm start.
ScanSummary execute_scan(const Scene& base, const std::vector<ScanPoint>& points, ScanStore& store,
                         const SolverLookup& lookup, int threads, Progress& progress,
                         const std::function<bool()>& cancelled = {});

// Whether a level continues along a frequency sweep (its descriptor's continues_along_scan; false
// for a name not in `levels`).
bool uses_continuation(const std::string& level, const LevelRegistry& levels = registered_levels());

}  // namespace vgas::compare
