// `vgas closure [SCENE] --levels ...`: every continuum closure tested against the fields a
// counting level measures (compare/closure_command.cpp, docs/closure.md).
#include "app/command.hpp"
#include "app/scene_argument.hpp"
#include "compare/levels.hpp"
#include "core/io/output_file.hpp"

namespace vgas::cli {
namespace {

class ClosureCommand : public Command {
 public:
  explicit ClosureCommand(CLI::App& vgas)
      : Command(vgas, "closure", "every continuum closure tested against the fields the particles (or DSMC) measure (docs/closure.md)") {
    scene_.add_to(app(), false);
    app().add_option("--levels", levels_, "comma-separated counting levels whose fields are measured (particles, dsmc)")->capture_default_str();
    app().add_option("--phase-bins", phase_bins_, "windows of the piston phase (unless the scene sets measure.closure)")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    app().add_option("--out,-o", out_, "output folder")->capture_default_str();
  }

  int execute(const compare::CommonOptions& common) override {
    compare::ClosureOptions o;
    o.common = common;
    o.scene = scene_.load();
    o.levels = compare::parse_level_list(levels_);
    o.phase_bins = phase_bins_;
    check_output_path(out_ + "/closure.h5", "--out", OutputFormat::hdf5, !common.dry_run);
    o.out_dir = out_;
    if (common.dry_run) return dry_run_done("closure");
    return compare::run_closure(o);
  }

 private:
  SceneArgument scene_;
  std::string levels_ = "particles", out_ = "results/closure";
  int phase_bins_ = 16;
};

}  // namespace

std::unique_ptr<Command> make_closure_command(CLI::App& vgas) { return std::make_unique<ClosureCommand>(vgas); }

}  // namespace vgas::cli
