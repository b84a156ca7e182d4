// `vgas compare SCENE`: the levels side by side on one scene.
#include <fmt/core.h>

#include <filesystem>
#include <thread>

#include "compare/commands.hpp"
#include "compare/csv_table.hpp"
#include "compare/gnuplot.hpp"
#include "compare/interrupt.hpp"
#include "compare/knudsen_map.hpp"
#include "compare/level_comparison.hpp"
#include "compare/levels.hpp"
#include "compare/phase_comparison.hpp"
#include "core/io/hdf5_util.hpp"
#include "core/io/result_io.hpp"
#include "core/io/scene_io.hpp"

namespace vgas::compare {

int run_compare(const CompareOptions& o) {
  std::filesystem::create_directories(o.out_dir);
  InterruptGuard interrupt;  // Ctrl-C: the levels stop, what they measured is written and flagged
  const LevelComparison c = compare_levels(o.scene, o.levels, o.common.threads, o.common.quiet, interrupt.flag());
  const std::string stem = (std::filesystem::path(o.out_dir) / "compare").string();
  write_comparison_file(c, stem + ".h5");
  write_comparison_table(c, stem + ".csv");
  const PhaseComparison phases = compare_phases(c);
  const std::string md = comparison_markdown(c) + phase_markdown(phases, c);
  write_text_file_atomic(stem + ".md", md);
  draw_comparison_profiles(c, stem + "_profiles");
  draw_phase_profiles(phases, c, stem + "_phases");
  fmt::print("{}", md);
  fmt::print("files: {0}.h5 {0}.csv {0}.md {0}_profiles.png{1}\n", stem,
             phases.phase.empty() ? "" : fmt::format(" {}_phases.png", stem));
  for (auto& [level, why] : c.failures) fmt::print(stderr, "vgas: level {} {}\n", level, why);
  if (interrupt.fired()) {
    fmt::print(stderr, "vgas: interrupted ({}): the levels measured until then are in {}.h5 (flagged incomplete)\n",
               interrupt_signal_name(), stem);
    return 1;
  }
  bool complete = true;
  for (auto& [level, r] : c.results) complete &= r.complete;
  return c.failures.empty() && complete ? 0 : 1;
}

}  // namespace vgas::compare
