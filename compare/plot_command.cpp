// `vgas plot F.h5`: snapshots to scale and profiles of one result file; `--movie`: its movie frames
// as an animated GIF.
#include <fmt/core.h>

#include <filesystem>

#include "compare/commands.hpp"
#include "compare/levels.hpp"
#include "compare/movie_figure.hpp"
#include "compare/snapshot_figure.hpp"
#include "core/errors.hpp"
#include "core/output_file.hpp"
#include "core/result_io.hpp"

namespace vgas::compare {

int run_plot(const PlotOptions& o) {
  const Result r = read_result_file(o.input, scene_sections());
  std::filesystem::path out = o.output.empty() ? std::filesystem::path(o.input).replace_extension("") : std::filesystem::path(o.output);
  if (o.movie) {
    // Beside the input as F_movie.gif (F.gif's script and data would clash with F.png's), or --out X.gif.
    const std::string stem = o.output.empty() ? out.string() + "_movie" : out.replace_extension("").string();
    check_output_path(stem + ".gif", "--out");
    write_movie(r, stem, o.input);
    const int asked = r.scene.measure.movie_frames;
    if (static_cast<int>(r.movie.size()) < asked)  // a run stopped early (wall time, Ctrl-C) keeps what it drew
      fmt::print("{}.gif  ({} of the {} frames of one cycle: the run ended first)\n", stem, r.movie.size(), asked);
    else
      fmt::print("{}.gif  ({} frames of one cycle)\n", stem, r.movie.size());
    return 0;
  }
  if (out.extension() == ".png" || out.extension() == ".svg") out.replace_extension("");
  const std::string stem = out.string();
  if (r.snapshots.empty() && r.profiles.empty())
    throw InputError(o.input, "", std::string("has neither snapshots nor profiles to draw") +
                                      (r.movie.empty() ? "" : " (it has movie frames: add --movie)") +
                                      "; allowed: a result of a scene whose [measure] asks for snapshots or profiles");
  bool ok = true;
  for (std::size_t i = 0; i < r.snapshots.size(); ++i) {
    const Snapshot& s = r.snapshots[i];
    const std::string name = r.snapshots.size() == 1 ? stem : fmt::format("{}_snapshot{}", stem, i);
    const std::string title = fmt::format("{} level, n = {:g}, f = {:g} Hz, t = {:.4f} s, piston phase {:.2f}", r.level,
                                          r.scene.grains.layers, r.scene.piston.frequency, s.time, s.phase);
    ok &= draw_snapshot(s, r.scene, name, title);
    fmt::print("{}.png\n", name);
  }
  if (!r.profiles.empty()) {
    ok &= draw_profiles(r, stem + "_profiles");
    fmt::print("{}_profiles.png\n", stem);
  }
  if (!ok) throw RuntimeFailure("gnuplot failed; the .gp scripts and .dat files are beside " + stem);
  return 0;
}

}  // namespace vgas::compare
