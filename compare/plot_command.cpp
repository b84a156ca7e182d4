// `vgas plot F.h5`: snapshots to scale and profiles of one result file; `--movie`: its movie frames
// as an animated GIF.
#include <fmt/core.h>

#include <filesystem>

#include "compare/commands.hpp"
#include "compare/interrupt.hpp"
#include "compare/levels.hpp"
#include "compare/movie_figure.hpp"
#include "compare/snapshot_figure.hpp"
#include "core/io/output_file.hpp"
#include "core/io/result_io.hpp"
#include "core/scene/errors.hpp"

namespace vgas::compare {

int run_plot(const PlotOptions& o) {
  const Result r = read_result_file(o.input, scene_sections());
  InterruptGuard interrupt;  // Ctrl-C stops gnuplot (compare/gnuplot.cpp) and the figures not drawn yet
  std::filesystem::path out = o.output.empty() ? std::filesystem::path(o.input).replace_extension("") : std::filesystem::path(o.output);
  if (o.movie) {
    // Beside the input as F_movie.gif (F.gif's script and data would clash with F.png's), or --out X.gif.
    const std::string stem = o.output.empty() ? out.string() + "_movie" : out.replace_extension("").string();
    check_planned_outputs({{o.input, "the input", OutputFormat::any, true},
                           {stem + ".gif", "--out", OutputFormat::gif},
                           {stem + ".gp", "the movie's gnuplot script", OutputFormat::text},
                           {stem + ".dat", "the movie's data", OutputFormat::text}},
                          !o.dry_run);
    if (o.dry_run) return 0;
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
  std::vector<PlannedOutput> planned{{o.input, "the input", OutputFormat::any, true}};
  auto plan_figure = [&](const std::string& name) {
    planned.push_back({name + ".png", "--out", OutputFormat::png});
    planned.push_back({name + ".svg", "the SVG beside " + name + ".png", OutputFormat::svg});
    planned.push_back({name + ".gp", "the gnuplot script of " + name + ".png", OutputFormat::text});
    planned.push_back({name + ".dat", "the data of " + name + ".png", OutputFormat::text});
  };
  auto snapshot_name = [&](std::size_t i) { return r.snapshots.size() == 1 ? stem : fmt::format("{}_snapshot{}", stem, i); };
  for (std::size_t i = 0; i < r.snapshots.size(); ++i) plan_figure(snapshot_name(i));
  if (!r.profiles.empty()) plan_figure(stem + "_profiles");
  check_planned_outputs(planned, !o.dry_run);
  if (o.dry_run) return 0;
  bool ok = true;
  for (std::size_t i = 0; i < r.snapshots.size() && !interrupt.fired(); ++i) {
    const Snapshot& s = r.snapshots[i];
    const std::string name = snapshot_name(i);
    const std::string title = fmt::format("{} level, n = {:g}, f = {:g} Hz, t = {:.4f} s, piston phase {:.2f}", r.level,
                                          r.scene.grains.layers, r.scene.piston.frequency, s.time, s.phase);
    ok &= draw_snapshot(s, r.scene, name, title);
    fmt::print("{}.png\n", name);
  }
  if (!r.profiles.empty() && !interrupt.fired()) {
    ok &= draw_profiles(r, stem + "_profiles");
    fmt::print("{}_profiles.png\n", stem);
  }
  if (interrupt.fired()) {
    fmt::print(stderr, "vgas: interrupted ({}): the figures listed above are drawn, no other\n", interrupt_signal_name());
    return 1;
  }
  if (!ok) throw RuntimeFailure("gnuplot failed; the .gp scripts and .dat files are beside " + stem);
  return 0;
}

}  // namespace vgas::compare
