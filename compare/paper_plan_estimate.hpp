#pragma once
// `vgas paper --plan`: what a paper run would do and what it would cost, without running it — the
// points of every scan, their CPU time per level from the cost model (compare/paper_cost_model.hpp),
// and the wall time on K ranks x T threads, found by replaying the scan's own schedule (the chains
// of plan_chains handed out in order to whichever slot is free first, as execute_tasks and the MPI
// ranks do). Points already stored in the output folder cost nothing, as on a resumed run.
#include <map>
#include <string>
#include <vector>

#include "compare/commands.hpp"
#include "compare/paper_cost_model.hpp"
#include "compare/paper_plan.hpp"

namespace vgas::compare {

struct ScanEstimate {
  std::string id;
  std::map<std::string, int> points;       // by level, still to run
  std::map<std::string, double> cpu_s;     // by level
  int stored = 0;                          // points already in the scan file
};

struct PlanEstimate {
  std::vector<ScanEstimate> scans;
  std::map<std::string, int> points;    // by level, totals
  std::map<std::string, double> cpu_s;  // by level, totals
  int stored = 0;
  int ranks = 1, threads = 1;
  double wall_s = 0;                    // the replayed schedule's makespan
  double longest_chain_s = 0;           // no number of slots makes the run shorter than this
};

// The longest finish time when `chain_costs` are handed out in order, each to the slot free first.
double replayed_makespan(const std::vector<double>& chain_costs, int slots);

PlanEstimate estimate_paper_plan(const PaperPlan& plan, const PaperCostModel& model, int ranks, int threads,
                                 const std::string& data_dir);
std::string plan_estimate_text(const PlanEstimate& e, const PaperOptions& o, const std::string& measured);

}  // namespace vgas::compare
