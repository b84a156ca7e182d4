#include "dsmc/precision_target.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/run/result.hpp"
#include "core/run/stopping_rule.hpp"
#include "core/scene/scene_error.hpp"
#include "dsmc/cell_columns.hpp"

namespace vgas::dsmc {

void refuse_untrusted_targets(const Scene& s) {
  const auto& targets = s.run.rel_error_of;
  if (!s.run.rel_error || std::find(targets.begin(), targets.end(), obs::clustering_contrast) == targets.end()) return;
  const std::string unresolved = unresolved_contrast_warning(s);
  if (unresolved.empty()) return;
  std::vector<std::string> allowed;
  for (const std::string& name : precision_target_observables())
    if (name != obs::clustering_contrast) allowed.push_back(name);
  throw_scene_error(s, "run.rel_error_of",
                    fmt::format("clustering_contrast is a DSMC precision target only on cells that resolve the clustering "
                                "measure; stopped on these cells, runs state errors 1.5 x below their seed-to-seed spread "
                                "(docs/accuracy.md): {}; allowed on these cells: {}, or fixed run.cycles",
                                unresolved, fmt::join(allowed, ", ")));
}

}  // namespace vgas::dsmc
