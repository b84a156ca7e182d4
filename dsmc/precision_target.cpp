#include "dsmc/precision_target.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "core/scene_io.hpp"
#include "core/stopping_rule.hpp"

namespace vgas::dsmc {

void refuse_untrusted_targets(const Scene& s) {
  const auto& targets = s.run.rel_error_of;
  if (!s.run.rel_error || std::find(targets.begin(), targets.end(), obs::clustering_contrast) == targets.end()) return;
  std::vector<std::string> allowed;
  for (const std::string& name : precision_target_observables())
    if (name != obs::clustering_contrast) allowed.push_back(name);
  throw_scene_error(s, "run.rel_error_of",
                    fmt::format("clustering_contrast cannot be a DSMC precision target: runs stopped on it state errors "
                                "1.6 x below their seed-to-seed spread (docs/accuracy.md); allowed at the DSMC level: {} "
                                "(the particle level takes clustering_contrast), or fixed run.cycles",
                                fmt::join(allowed, ", ")));
}

}  // namespace vgas::dsmc
