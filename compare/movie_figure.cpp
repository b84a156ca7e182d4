#include "compare/movie_figure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "compare/gnuplot.hpp"
#include "compare/interrupt.hpp"
#include "compare/snapshot_figure.hpp"
#include "core/io/child_process.hpp"
#include "core/io/output_file.hpp"
#include "core/io/result_io.hpp"
#include "core/scene/errors.hpp"

namespace vgas::compare {
namespace {

// gnuplot's gif terminal flushes the file at `set output`; a GIF whose last byte is not the
// trailer (0x3B) was cut short (a full disk), which gnuplot does not report.
bool complete_gif(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in || in.tellg() < 14) return false;
  in.seekg(-1, std::ios::end);
  return in.get() == 0x3B;
}

}  // namespace

int movie_frame_delay(int frames) { return std::clamp(200 / std::max(frames, 1), 2, 50); }

void write_movie(const Result& r, const std::string& stem, const std::string& source) {
  if (r.movie.empty())
    throw InputError(source, "--movie",
                     fmt::format("has no movie frames ({} level); allowed: a particles or dsmc result of a scene with "
                                 "[measure] movie_frames = 1..{}",
                                 r.level, MeasureSpec::max_movie_frames));
  const std::filesystem::path p(stem);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  const int frames = static_cast<int>(r.movie.size());

  std::string data = fmt::format("# {} movie frames of one vibration cycle; x z radius (m), one block per frame\n", frames);
  for (int k = 0; k < frames; ++k) {
    const Snapshot& s = r.movie[k];
    data += fmt::format("# frame {}: t = {:.9g} s, phase {:.6g}, piston_z = {:.9g} m\n", k, s.time, s.phase, s.piston_z);
    data += snapshot_rows(s, r.scene) + "\n\n";
  }
  write_text_file_atomic(stem + ".dat", data);

  const auto [width, height] = snapshot_picture_size(r.scene, 1400);
  std::string script = fmt::format(
      "# vgas movie: {} frames of one vibration cycle; run `gnuplot {}.gp` to redraw\n"
      "movie_output = {}\nif (ARGC >= 1) {{ movie_output = ARG1 }}\n"
      "set terminal gif animate delay {} loop 0 optimize size {},{}\nset output movie_output\n",
      frames, gp_comment(p.filename().string()), gp_quote(stem + ".gif"), movie_frame_delay(frames), width, height);
  for (int k = 0; k < frames; ++k) {
    const Snapshot& s = r.movie[k];
    // The disk count, because DSMC frames hold its simulated disks (dsmc.sim_per_real times N).
    const std::string title = fmt::format("{} level, {} disks, n = {:g}, f = {:g} Hz: frame {}/{}, piston phase {:.3f}, t = {:.4f} s",
                                          r.level, s.x.size(), r.scene.grains.layers, r.scene.piston.frequency, k + 1, frames,
                                          s.phase, s.time);
    script += snapshot_commands(s, r.scene, stem + ".dat", title, k);
  }
  script += "set output\n";
  write_text_file_atomic(stem + ".gp", script);

  AtomicOutput gif(stem + ".gif");
  const std::string log = stem + ".gnuplot.log";
  // Without a shell, the temporary as ARG1 (compare/gnuplot.hpp); an interrupt stops gnuplot.
  const ChildOutcome run = run_child({"gnuplot", "-c", argument_path(stem + ".gp"), argument_path(gif.temp_path())}, log,
                                     signal_since_now());
  if (run.interrupted)
    throw RuntimeFailure(fmt::format("interrupted while gnuplot drew the movie {}.gif; nothing was written under that name", stem));
  if (!run.succeeded() || !complete_gif(gif.temp_path()))
    throw RuntimeFailure(fmt::format("gnuplot failed to draw the movie {}.gif ({}); its script, data and log ({}) are beside it",
                                     stem, run.succeeded() ? "an incomplete GIF: a full disk?" : "gnuplot " + run.describe(), log));
  gif.commit();
  std::filesystem::remove(log);
}

}  // namespace vgas::compare
