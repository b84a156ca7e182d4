// `vgas plot FILE`: a result file drawn (snapshot to scale, profiles; compare/plot_command.cpp),
// or its snapshots written as extended XYZ (--xyz) or H5MD (--h5md) for other viewers.
#include <fmt/core.h>

#include "app/command.hpp"
#include "compare/levels.hpp"
#include "core/io/h5md_trajectory.hpp"
#include "core/io/output_file.hpp"
#include "core/io/result_io.hpp"
#include "core/io/xyz_snapshot.hpp"

namespace vgas::cli {
namespace {

class PlotCommand : public Command {
 public:
  explicit PlotCommand(CLI::App& vgas) : Command(vgas, "plot", "draw a result file (snapshot to scale, profiles) as PNG and SVG") {
    app().add_option("file", options_.input, "result HDF5 file")->required();
    app().add_option("--out,-o", options_.output, "output PNG (default: beside the input)");
    app().add_option("--xyz", xyz_, "write the snapshots as extended XYZ (OVITO, VMD, ASE) to this file instead of drawing");
    app().add_option("--h5md", h5md_,
                     "write the snapshots and movie frames as H5MD 1.1 (MDAnalysis, VMD, OVITO) to this file instead of drawing")
        ->excludes("--xyz");
    app().add_flag("--movie", options_.movie,
                   "write the movie frames ([measure] movie_frames) as one animated GIF of a vibration cycle, F_movie.gif or --out X.gif")
        ->excludes("--xyz")
        ->excludes("--h5md");
  }

  int execute(const compare::CommonOptions& common) override {
    if (!xyz_.empty()) return write_xyz(common.dry_run);
    if (!h5md_.empty()) return write_h5md(common.dry_run);
    options_.dry_run = common.dry_run;
    return compare::run_plot(options_);
  }

 private:
  int write_xyz(bool dry_run) const {
    check_planned_outputs({{options_.input, "the input", OutputFormat::any, true}, {xyz_, "--xyz", OutputFormat::xyz}}, !dry_run);
    if (dry_run) return dry_run_done("plot");
    const Result r = read_result_file(options_.input, compare::scene_sections());
    write_xyz_file(xyz_, r);
    fmt::print("{}: {} snapshot(s) of {} disks as extended XYZ\n", xyz_, r.snapshots.size(), r.snapshots.front().x.size());
    return 0;
  }

  int write_h5md(bool dry_run) const {
    check_planned_outputs({{options_.input, "the input", OutputFormat::any, true}, {h5md_, "--h5md", OutputFormat::hdf5}}, !dry_run);
    if (dry_run) return dry_run_done("plot");
    const Result r = read_result_file(options_.input, compare::scene_sections());
    write_h5md_file(h5md_, r, default_h5md_author());
    fmt::print("{}: {} snapshot(s) and {} movie frame(s) as H5MD 1.1\n", h5md_, r.snapshots.size(), r.movie.size());
    return 0;
  }

  compare::PlotOptions options_;
  std::string xyz_, h5md_;
};

}  // namespace

std::unique_ptr<Command> make_plot_command(CLI::App& vgas) { return std::make_unique<PlotCommand>(vgas); }

}  // namespace vgas::cli
