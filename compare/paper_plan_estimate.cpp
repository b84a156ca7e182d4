#include "compare/paper_plan_estimate.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <queue>
#include <set>

#include "compare/levels.hpp"
#include "compare/scan.hpp"
#include "compare/scan_store.hpp"
#include "core/scene/errors.hpp"

namespace vgas::compare {

double replayed_makespan(const std::vector<double>& chain_costs, int slots) {
  // Free times of the slots, earliest first.
  std::priority_queue<double, std::vector<double>, std::greater<>> free_at;
  for (int i = 0; i < std::max(1, slots); ++i) free_at.push(0);
  double end = 0;
  for (double c : chain_costs) {
    const double start = free_at.top();
    free_at.pop();
    free_at.push(start + c);
    end = std::max(end, start + c);
  }
  return end;
}

PlanEstimate estimate_paper_plan(const PaperPlan& plan, const PaperCostModel& model, int ranks, int threads,
                                 const std::string& data_dir) {
  PlanEstimate e;
  e.ranks = std::max(1, ranks), e.threads = std::max(1, threads);
  const std::vector<Scene> bases = paper_base_scenes(plan);
  std::vector<ScanTask> tasks;
  std::vector<std::size_t> scan_of;
  std::vector<std::set<std::string>> stored_keys(plan.scans.size());
  for (std::size_t i = 0; i < plan.scans.size(); ++i) {
    const std::string file = data_dir + "/" + plan.scans[i].id + ".h5";
    if (std::filesystem::exists(file))
      for (auto& [key, r] : read_scan_points(file)) stored_keys[i].insert(key);
    for (const ScanPoint& p : scan_grid(plan.scans[i].levels, plan.scans[i].layers, plan.scans[i].frequencies)) {
      tasks.push_back({&bases[i], nullptr, p});
      scan_of.push_back(i);
    }
  }
  auto index_of = [&](const ScanTask& t) { return static_cast<std::size_t>(&t - tasks.data()); };
  auto stored = [&](const ScanTask& t) { return stored_keys[scan_of[index_of(t)]].count(t.point.key()) > 0; };
  std::vector<double> cost(tasks.size());
  for (std::size_t i = 0; i < tasks.size(); ++i)
    cost[i] = model.point_cpu(plan.scans[scan_of[i]].scene_file, tasks[i].point.level, tasks[i].point.scene(*tasks[i].base));

  for (const PaperScan& s : plan.scans) e.scans.push_back({s.id, {}, {}, 0});
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    ScanEstimate& s = e.scans[scan_of[i]];
    if (stored(tasks[i])) {
      ++s.stored, ++e.stored;
      continue;
    }
    const std::string& level = tasks[i].point.level;
    ++s.points[level], s.cpu_s[level] += cost[i];
    ++e.points[level], e.cpu_s[level] += cost[i];
  }
  int skipped = 0;
  std::vector<double> chain_costs;
  for (const auto& chain : plan_chains(tasks, stored, skipped)) {
    double c = 0;
    for (std::size_t entry : chain) c += cost[entry & ~warm_up_flag];  // a warm-up costs as much as a point
    chain_costs.push_back(c);
    e.longest_chain_s = std::max(e.longest_chain_s, c);
  }
  e.wall_s = replayed_makespan(chain_costs, e.ranks * e.threads);
  return e;
}

namespace {

std::string duration(double s) {
  if (s < 120) return fmt::format("{:.0f} s", s);
  if (s < 2 * 3600) return fmt::format("{:.1f} min", s / 60);
  return fmt::format("{:.1f} h", s / 3600);
}

}  // namespace

std::string plan_estimate_text(const PlanEstimate& e, const PaperOptions& o, const std::string& measured) {
  std::string md = fmt::format("# vgas paper --plan: {} resolution, levels {}\n\n",
                               o.resolution == PaperOptions::Resolution::full ? "full" : "quick", fmt::join(o.levels, ", "));
  md += "| scan | level | points | CPU (estimated) |\n|---|---|---|---|\n";
  for (const ScanEstimate& s : e.scans)
    for (auto& [level, n] : s.points) md += fmt::format("| {} | {} | {} | {} |\n", s.id, level, n, duration(s.cpu_s.at(level)));
  md += "\n| level | points | CPU (estimated) |\n|---|---|---|\n";
  double total = 0;
  int points = 0;
  for (auto& [level, n] : e.points) {
    md += fmt::format("| {} | {} | {} |\n", level, n, duration(e.cpu_s.at(level)));
    total += e.cpu_s.at(level), points += n;
  }
  md += fmt::format("| all | {} | {} |\n\n", points, duration(total));
  if (e.stored) md += fmt::format("{} points are already stored in {}/data and cost nothing (the run resumes).\n\n", e.stored, o.out_dir);
  md += fmt::format("Wall time on {} rank(s) x {} thread(s): **{}** (the scan's schedule replayed; the longest single chain "
                    "of points takes {}, so more slots cannot make it shorter). Each thread is assumed to have a core of "
                    "its own; on a shared machine the wall time grows with the load.\n\n",
                    e.ranks, e.threads, duration(e.wall_s), duration(e.longest_chain_s));
  md += "Cost model: data/paper_cost.toml (docs/paper.md, \"Planning a run\")" + (measured.empty() ? "" : ": " + measured) + ".\n";
  return md;
}

int run_paper_plan(const PaperOptions& o, int ranks) {
  const PaperPlan plan = paper_plan(o);
  const PaperCostModel model = PaperCostModel::load(cost_model_path());
  const PlanEstimate e = estimate_paper_plan(plan, model, ranks, o.common.threads, o.out_dir + "/data");
  fmt::print("{}", plan_estimate_text(e, o, model.measured()));
  return 0;
}

}  // namespace vgas::compare
