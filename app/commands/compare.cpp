// `vgas compare [SCENE] --levels ...`: the levels side by side on one scene (compare/compare_command.cpp).
#include "app/command.hpp"
#include "app/scene_argument.hpp"
#include "compare/levels.hpp"
#include "core/io/output_file.hpp"

namespace vgas::cli {
namespace {

class CompareCommand : public Command {
 public:
  explicit CompareCommand(CLI::App& vgas) : Command(vgas, "compare", "the levels side by side on one scene") {
    scene_.add_to(app(), false);
    app().add_option("--levels", levels_, "comma-separated levels")->capture_default_str();
    app().add_option("--out,-o", out_, "output folder")->capture_default_str();
  }

  int execute(const compare::CommonOptions& common) override {
    compare::CompareOptions o;
    o.common = common;
    o.scene = scene_.load();
    o.levels = compare::parse_level_list(levels_);
    check_output_path(out_ + "/compare.h5", "--out", OutputFormat::hdf5, !common.dry_run);  // the folder, before the runs
    o.out_dir = out_;
    if (common.dry_run) return dry_run_done("compare");
    return compare::run_compare(o);
  }

 private:
  SceneArgument scene_;
  std::string levels_ = joined_level_names(",", ","), out_ = "results/compare";
};

}  // namespace

std::unique_ptr<Command> make_compare_command(CLI::App& vgas) { return std::make_unique<CompareCommand>(vgas); }

}  // namespace vgas::cli
