#include "compare/scan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <map>
#include <mutex>
#include <thread>
#include <tuple>

#include "core/errors.hpp"

namespace vgas::compare {

bool uses_continuation(const std::string& level) { return level == "hydro"; }

std::vector<ScanPoint> scan_grid(const std::vector<std::string>& levels, const std::vector<double>& layers,
                                 const std::vector<double>& frequencies) {
  std::vector<ScanPoint> points;
  for (auto& level : levels)
    for (double n : layers)
      for (double f : frequencies) points.push_back(ScanPoint{level, n, f});
  return points;
}

ScanSummary execute_scan(const Scene& base, const std::vector<ScanPoint>& points, ScanStore& store,
                         const SolverLookup& lookup, int threads, Progress& progress,
                         const std::function<bool()>& cancelled) {
  std::vector<ScanTask> tasks;
  for (const ScanPoint& p : points) tasks.push_back({&base, &store, p});
  return execute_tasks(tasks, lookup, threads, progress, cancelled);
}

ScanSummary execute_tasks(const std::vector<ScanTask>& tasks, const SolverLookup& lookup, int threads,
                          Progress& progress, const std::function<bool()>& cancelled) {
  ScanSummary summary;
  summary.requested = static_cast<int>(tasks.size());
  // Chains of tasks run in order by one thread: a continuing level's frequency sweep at one n of
  // one scan, or a single point otherwise.
  std::vector<std::vector<ScanTask>> chains;
  std::map<std::tuple<const ScanStore*, std::string, double>, std::size_t> chain_of;
  for (const ScanTask& t : tasks) {
    if (t.store->has(t.point.key())) {
      ++summary.skipped;
      continue;
    }
    if (uses_continuation(t.point.level)) {
      auto [it, fresh] = chain_of.try_emplace({t.store, t.point.level, t.point.layers}, chains.size());
      if (fresh) chains.emplace_back();
      chains[it->second].push_back(t);
    } else {
      chains.push_back({t});
    }
  }
  for (auto& c : chains)
    std::sort(c.begin(), c.end(), [](const ScanTask& a, const ScanTask& b) { return a.point.frequency < b.point.frequency; });
  // Largest beds and longest chains first keeps the threads busy to the end.
  std::stable_sort(chains.begin(), chains.end(), [](auto& a, auto& b) {
    return a.size() * a.front().point.layers > b.size() * b.front().point.layers;
  });

  const int to_run = summary.requested - summary.skipped;
  progress.set_total(to_run, "points");
  if (summary.skipped) progress.message(fmt::format("{} of {} points already stored", summary.skipped, summary.requested));

  std::atomic<std::size_t> next{0};
  std::mutex summary_mutex;
  auto worker = [&]() {
    for (std::size_t c = next++; c < chains.size(); c = next++) {
      const Result* previous = nullptr;
      Result last;
      for (const ScanTask& t : chains[c]) {
        if (cancelled && cancelled()) return;
        try {
          const Scene scene = t.point.scene(*t.base);
          RunControl control;
          control.cancelled = cancelled;
          control.previous = previous;
          Progress quiet;  // per-point progress would interleave; the scan reports points
          Result r = lookup(t.point.level)(scene, control, quiet);
          if (cancelled && cancelled()) return;  // an interrupted point is not stored
          {
            std::lock_guard lock(summary_mutex);
            ++summary.ran;
            if (!r.complete) ++summary.incomplete;
          }
          last = r;
          previous = &last;
          t.store->add(t.point.key(), std::move(r));
        } catch (const std::exception& e) {
          std::lock_guard lock(summary_mutex);
          ++summary.failed;
          summary.failures.push_back(t.point.key() + ": " + e.what());
          progress.message(fmt::format("point {} failed: {}", t.point.key(), e.what()));
          previous = nullptr;
        }
        progress.add(1);
      }
    }
  };
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(chains.size())));
  std::vector<std::thread> pool;
  for (int i = 1; i < n; ++i) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  progress.finish();
  return summary;
}

}  // namespace vgas::compare
