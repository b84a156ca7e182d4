// `vgas closure SCENE`: the continuum level's constitutive relations tested a priori against the
// fields a counting level measures (compare/closure_test.hpp, docs/closure.md).
#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <mutex>
#include <thread>

#include "compare/closure_report.hpp"
#include "compare/commands.hpp"
#include "compare/interrupt.hpp"
#include "compare/levels.hpp"
#include "core/errors.hpp"
#include "core/hdf5_util.hpp"
#include "core/result_io.hpp"
#include "core/scene_io.hpp"

namespace vgas::compare {
namespace {

// The scene with its closure fields asked for: the scene's own [measure] closure, or P windows.
Scene with_closure_fields(const Scene& s, int phase_bins) {
  if (s.measure.closure) return s;
  std::vector<std::string> overrides = s.overrides;
  overrides.push_back(fmt::format("measure.closure.phase_bins={}", phase_bins));
  return parse_scene(s.source_text, s.source_file, overrides, scene_sections());
}

}  // namespace

int run_closure(const ClosureOptions& o) {
  const LevelDescriptor* continuum = closure_level();
  if (!continuum) throw InputError("closure", "--levels", "no registered level declares continuum closures");
  std::vector<std::string> measuring;
  for (const LevelDescriptor& d : registered_levels())
    if (d.measures_closure_fields) measuring.push_back(d.name);
  for (const auto& level : o.levels)
    if (std::find(measuring.begin(), measuring.end(), level) == measuring.end())
      throw InputError("closure", "--levels",
                       fmt::format("{} does not measure the closure fields (docs/closure.md); allowed: {}", level,
                                   fmt::join(measuring, ", ")));
  const Scene scene = with_closure_fields(o.scene, o.phase_bins);
  const ContinuumClosures closures = continuum->continuum_closures(scene);
  std::filesystem::create_directories(o.out_dir);

  // The counting levels side by side (one thread each, up to --threads); Ctrl-C stops them at their
  // next cycle end and the closure test reads what they measured.
  InterruptGuard interrupt;
  std::map<std::string, Result> results;
  std::map<std::string, std::string> failures;
  std::mutex m;
  auto run_one = [&](const std::string& level) {
    try {
      Progress progress = Progress::for_stderr(o.common.quiet, level);
      RunControl control;
      control.cancelled = interrupt.flag();
      Result r = solver_for(level)(scene, control, progress);
      progress.finish();
      std::lock_guard lock(m);
      if (r.closure.empty()) failures[level] = "the " + level + " level measured no closure fields";
      else results[level] = std::move(r);
    } catch (const std::exception& e) {
      std::lock_guard lock(m);
      failures[level] = e.what();
    }
  };
  // The continuum model itself too, for its P against the counting levels'.
  std::map<std::string, Result> model;
  auto run_model = [&] {
    try {
      Progress progress = Progress::for_stderr(o.common.quiet, continuum->name);
      RunControl control;
      control.cancelled = interrupt.flag();
      Result r = continuum->solve(scene, control, progress);
      progress.finish();
      std::lock_guard lock(m);
      model[continuum->name] = std::move(r);
    } catch (const std::exception& e) {
      std::lock_guard lock(m);
      failures[continuum->name] = e.what();
    }
  };
  std::vector<std::function<void()>> jobs;
  for (const auto& level : o.levels) jobs.emplace_back([&, level] { run_one(level); });
  jobs.emplace_back(run_model);
  std::size_t next = 0;
  while (next < jobs.size()) {
    std::vector<std::thread> pool;
    for (int t = 0; t < std::max(1, o.common.threads) && next < jobs.size(); ++t) pool.emplace_back(jobs[next++]);
    for (auto& t : pool) t.join();
  }

  ClosureTests tests;
  for (const auto& [level, r] : results) tests[level] = closure_test(r, closures);
  std::map<std::string, Result> all = results;
  for (auto& [level, r] : model) all[level] = r;
  const std::string stem = (std::filesystem::path(o.out_dir) / "closure").string();
  h5::write_file_atomic(stem + ".h5", [&](hid_t file) {
    h5::write_attr(file, "kind", std::string("closure"));
    for (auto& [level, r] : results) {
      auto g = h5::create_group(file, level);
      write_result(g.id(), r);
    }
    write_closure_terms(file, tests);
  });
  write_json_file(stem + ".json", closure_json(scene, tests, all));
  const std::string md = closure_markdown(scene, tests, all);
  write_text_file_atomic(stem + ".md", md);
  const bool drawn = draw_closure_figures(scene, tests, stem);
  fmt::print("{}", md);
  for (const auto& [level, why] : failures) fmt::print(stderr, "vgas: closure: {} failed: {}\n", level, why);
  fmt::print("files: {0}.h5 {0}.json {0}.md {0}_<term>.png {0}_<term>_map.png{1} {0}_walls.png{2}\n", stem,
             results.size() > 1 ? fmt::format(" {}_<term>_map_<level>.png", stem) : "",
             drawn ? "" : " (some figures failed: see the .gnuplot.log beside them)");
  bool complete = true;
  for (const auto& [level, r] : results) complete = complete && r.complete;
  if (interrupt.fired()) fmt::print(stderr, "vgas: interrupted: the closure test read what was measured until then\n");
  return failures.empty() && complete && !interrupt.fired() && drawn ? 0 : 1;
}

}  // namespace vgas::compare
