#include "compare/scan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <map>
#include <mutex>
#include <thread>
#include <tuple>

#include "compare/levels.hpp"
#include "compare/scan_mpi.hpp"
#include "core/scene/errors.hpp"

namespace vgas::compare {

bool uses_continuation(const std::string& level, const LevelRegistry& levels) {
  const LevelDescriptor* l = find_level(level, levels);
  return l && l->continues_along_scan;
}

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

std::vector<std::vector<std::size_t>> plan_chains(const std::vector<ScanTask>& tasks, int& skipped) {
  return plan_chains(tasks, [](const ScanTask& t) { return t.store->has(t.point.key()); }, skipped);
}

std::vector<std::vector<std::size_t>> plan_chains(const std::vector<ScanTask>& tasks,
                                                  const std::function<bool(const ScanTask&)>& is_stored, int& skipped) {
  std::vector<std::vector<std::size_t>> chains;
  std::map<std::tuple<const ScanStore*, std::string, double>, std::size_t> chain_of;
  skipped = 0;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const ScanTask& t = tasks[i];
    const bool stored = is_stored(t);
    skipped += stored;
    if (uses_continuation(t.point.level)) {
      auto [it, fresh] = chain_of.try_emplace({t.store, t.point.level, t.point.layers}, chains.size());
      if (fresh) chains.emplace_back();
      chains[it->second].push_back(stored ? i | warm_up_flag : i);
    } else if (!stored) {
      chains.push_back({i});
    }
  }
  auto task_of = [&](std::size_t entry) -> const ScanTask& { return tasks[entry & ~warm_up_flag]; };
  for (auto& c : chains) {
    std::sort(c.begin(), c.end(),
              [&](std::size_t a, std::size_t b) { return task_of(a).point.frequency < task_of(b).point.frequency; });
    // Stored points after the last one to run are not needed as warm-ups.
    while (!c.empty() && (c.back() & warm_up_flag)) c.pop_back();
  }
  std::erase_if(chains, [](const auto& c) { return c.empty(); });
  // Largest beds and longest chains first keeps the workers busy to the end.
  std::stable_sort(chains.begin(), chains.end(), [&](auto& a, auto& b) {
    return a.size() * task_of(a.front()).point.layers > b.size() * task_of(b.front()).point.layers;
  });
  return chains;
}

void run_chain(const std::vector<ScanTask>& tasks, const std::vector<std::size_t>& chain, const SolverLookup& lookup,
               const std::function<bool()>& cancelled, const std::function<void(std::size_t, Result)>& on_result,
               const std::function<void(std::size_t, const std::string&)>& on_failure) {
  const Result* previous = nullptr;
  Result last;
  for (std::size_t entry : chain) {
    const std::size_t i = entry & ~warm_up_flag;
    const bool warm_up = entry & warm_up_flag;
    const ScanTask& t = tasks[i];
    if (cancelled && cancelled()) return;
    try {
      const Scene scene = t.point.scene(*t.base);
      RunControl control;
      control.cancelled = cancelled;
      control.previous = previous;
      Progress quiet;  // per-point progress would interleave; the scan reports points
      Result r = lookup(t.point.level)(scene, control, quiet);
      if (cancelled && cancelled()) return;  // an interrupted point is not stored
      last = r;
      previous = &last;
      if (!warm_up) on_result(i, std::move(r));
    } catch (const std::exception& e) {
      if (!warm_up) on_failure(i, e.what());
      previous = nullptr;
    }
  }
}

ScanSummary execute_tasks(const std::vector<ScanTask>& tasks, const SolverLookup& lookup, int threads,
                          Progress& progress, const std::function<bool()>& cancelled) {
  if (mpi_world().size > 1) return execute_tasks_mpi(tasks, lookup, threads, progress, cancelled);
  ScanSummary summary;
  summary.requested = static_cast<int>(tasks.size());
  const auto chains = plan_chains(tasks, summary.skipped);

  const int to_run = summary.requested - summary.skipped;
  progress.set_total(to_run, "points");
  if (summary.skipped) progress.message(fmt::format("{} of {} points already stored", summary.skipped, summary.requested));

  std::atomic<std::size_t> next{0};
  std::mutex summary_mutex;
  auto on_result = [&](std::size_t i, Result r) {
    {
      std::lock_guard lock(summary_mutex);
      ++summary.ran;
      if (!r.complete) ++summary.incomplete;
    }
    tasks[i].store->add(tasks[i].point.key(), std::move(r));
    progress.add(1);
  };
  auto on_failure = [&](std::size_t i, const std::string& why) {
    {
      std::lock_guard lock(summary_mutex);
      ++summary.failed;
      summary.failures.push_back(tasks[i].point.key() + ": " + why);
    }
    progress.message(fmt::format("point {} failed: {}", tasks[i].point.key(), why));
    progress.add(1);
  };
  auto worker = [&]() {
    for (std::size_t c = next++; c < chains.size(); c = next++) run_chain(tasks, chains[c], lookup, cancelled, on_result, on_failure);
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
