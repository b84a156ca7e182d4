#include "compare/job_batches.hpp"

#include <algorithm>
#include <thread>

namespace vgas::compare {

void run_in_batches(const std::vector<std::function<void()>>& jobs, int threads) {
  std::size_t next = 0;
  while (next < jobs.size()) {
    std::vector<std::thread> batch;
    for (int t = 0; t < std::max(1, threads) && next < jobs.size(); ++t) batch.emplace_back(jobs[next++]);
    for (auto& t : batch) t.join();
  }
}

}  // namespace vgas::compare
