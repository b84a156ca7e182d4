// `vgas accuracy [SCENE] --levels ... --observables ...`: accuracy against cost for each level
// (compare/accuracy_command.cpp).
#include "app/command.hpp"
#include "app/scene_argument.hpp"
#include "compare/accuracy_knobs.hpp"
#include "compare/levels.hpp"
#include "core/io/output_file.hpp"

namespace vgas::cli {
namespace {

class AccuracyCommand : public Command {
 public:
  explicit AccuracyCommand(CLI::App& vgas) : Command(vgas, "accuracy", "accuracy against cost for each level on a scene") {
    scene_.add_to(app(), false);
    app().add_option("--levels", levels_, "comma-separated levels")->capture_default_str();
    app().add_option("--out,-o", out_, "output folder")->capture_default_str();
    app().add_option("--observables", observables_, "comma-separated: P, N_c, dI, T_total, T_bed, piston_force, profile")
        ->capture_default_str();
  }

  int execute(const compare::CommonOptions& common) override {
    compare::AccuracyOptions o;
    o.common = common;
    o.scene = scene_.load();
    o.levels = compare::parse_level_list(levels_);
    o.observables = compare::parse_accuracy_observables(observables_);
    check_output_path(out_ + "/accuracy.md", "--out", OutputFormat::text, !common.dry_run);
    o.out_dir = out_;
    if (common.dry_run) return dry_run_done("accuracy");
    return compare::run_accuracy(o);
  }

 private:
  SceneArgument scene_;
  std::string levels_ = joined_level_names(",", ","), out_ = "results/accuracy";
  std::string observables_ = "P,T_bed,profile";
};

}  // namespace

std::unique_ptr<Command> make_accuracy_command(CLI::App& vgas) { return std::make_unique<AccuracyCommand>(vgas); }

}  // namespace vgas::cli
