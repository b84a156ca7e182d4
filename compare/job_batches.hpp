#pragma once
// Jobs side by side on threads, in batches (the levels of one scene, e.g. `vgas compare` and
// `vgas closure`): up to `threads` at a time, each batch joined before the next starts. A job
// catches its own errors.
#include <functional>
#include <vector>

namespace vgas::compare {

void run_in_batches(const std::vector<std::function<void()>>& jobs, int threads);

}  // namespace vgas::compare
