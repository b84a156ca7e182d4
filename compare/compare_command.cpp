// `vgas compare SCENE`: the levels side by side on one scene.
#include <fmt/core.h>

#include <filesystem>
#include <thread>

#include "compare/commands.hpp"
#include "compare/csv_table.hpp"
#include "compare/gnuplot.hpp"
#include "compare/knudsen_map.hpp"
#include "compare/level_comparison.hpp"
#include "compare/levels.hpp"
#include "compare/phase_comparison.hpp"
#include "core/hdf5_util.hpp"
#include "core/result_io.hpp"
#include "core/scene_io.hpp"

namespace vgas::compare {

int run_compare(const CompareOptions& o) {
  std::filesystem::create_directories(o.out_dir);
  const LevelComparison c = compare_levels(o.scene, o.levels, o.common.threads, o.common.quiet);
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
  return c.failures.empty() ? 0 : 1;
}

}  // namespace vgas::compare
