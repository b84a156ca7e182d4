#pragma once
// The scan of a ScanOptions (compare/commands.hpp), as the CLI's `vgas scan` and the Python
// module's vgas.scan both run it: the checks of the grid, the precision-targeted base scenes
// (--theta-error), the tasks, the points not yet stored, the theta(n) fits stored in the scan
// file. What each does with the outcome (the CLI's CSV, figures and summary; Python's arrays) is
// its own.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "compare/commands.hpp"
#include "compare/exponents.hpp"
#include "compare/scan.hpp"
#include "compare/scan_store.hpp"

namespace vgas::compare {

// Refuses, before any work, a grid the scan cannot run (InputError naming its option): a
// --theta-error with fewer than two frequencies, --set of a scanned key, too many points, a point
// some level refuses.
void validate_scan(const ScanOptions& o);

// With --theta-error: one base scene per frequency, with the precision target its speed needs
// (a stochastic level's points only); empty without it.
std::map<double, Scene> targeted_bases(const ScanOptions& o);

// The tasks of the scan's grid, each on its base scene (the targeted one of its frequency for a
// stochastic level when `bases` has them), going to `store` (null on an MPI rank that only serves).
std::vector<ScanTask> scan_tasks(const ScanOptions& o, const std::vector<ScanPoint>& points,
                                 const std::map<double, Scene>& bases, ScanStore* store);

// The text of the settings besides the scene that change a point, stored in the scan file and
// compared on resume (compare/scan_store.hpp).
std::string point_settings(const ScanOptions& o);

struct ScanOutcome {
  ScanSummary summary;
  std::vector<ExponentFit> fits;  // over every point stored, also those of earlier runs
};

// Runs the points of `o` that `store` does not hold (threads o.common.threads, stopped early when
// `cancelled`), then fits theta(n) over every stored point and stores the fits.
ScanOutcome execute_scan_job(const ScanOptions& o, ScanStore& store, Progress& progress,
                             const std::function<bool()>& cancelled = {});

}  // namespace vgas::compare
