// `vgas scan SCENE --layers ... --freq ... --levels ...`: the (n, f) grid on one or more levels,
// resumable, with the fits of theta(n) (compare/scan_command.cpp).
#include <fmt/format.h>

#include <optional>

#include "app/command.hpp"
#include "app/scene_argument.hpp"
#include "compare/levels.hpp"
#include "core/scene/value_range.hpp"

namespace vgas::cli {
namespace {

class ScanCommand : public Command {
 public:
  explicit ScanCommand(CLI::App& vgas) : Command(vgas, "scan", "scan (n, f) on one or more levels; resumable; fits theta(n)") {
    scene_.add_to(app(), true);
    app().add_option("--layers", layers_, "layers n as A:B:STEP or a list")->capture_default_str();
    app().add_option("--freq", frequencies_, "frequencies f (Hz) as A:B:STEP or a list")->capture_default_str();
    app().add_option("--levels", levels_, "comma-separated levels")->capture_default_str();
    app().add_option("--out,-o", out_, "scan HDF5 file")->capture_default_str();
    app().add_option("--json", json_, "JSON summary of the fits");
    app().add_option("--theta-error", theta_error_,
                     "target statistical error of theta: each particle/DSMC point runs until the observables of --theta-of are as "
                     "precise as the fit needs")
        ->check(CLI::Range(1e-6, 10.0));
    app().add_option("--theta-of", theta_of_, "comma-separated observables whose theta --theta-error targets")->capture_default_str();
    app().add_flag("--keep-incomplete", keep_incomplete_,
                   "count a stored incomplete point as done (by default it is computed again on resume)");
  }

  bool spreads_over_mpi() const override { return true; }

  int execute(const compare::CommonOptions& common) override {
    compare::ScanOptions o;
    o.common = common;
    o.scene = scene_.load();
    o.layers = parse_value_range(layers_, "--layers");
    o.frequencies = parse_value_range(frequencies_, "--freq");
    o.levels = compare::parse_level_list(levels_);
    o.out = out_;
    if (!json_.empty()) o.json = json_;
    o.theta_error = theta_error_;
    o.theta_of = compare::parse_theta_observables(theta_of_);
    o.keep_incomplete = keep_incomplete_;  // the outputs are checked by run_scan, after the grid
    return compare::run_scan(o);
  }

 private:
  SceneArgument scene_;
  std::string layers_ = "0.5:3:0.5", frequencies_ = "10:30:2", levels_ = "particles", out_ = "scan.h5", json_;
  std::optional<double> theta_error_;
  std::string theta_of_ = fmt::format("{}", fmt::join(compare::targetable_theta_observables(), ","));
  bool keep_incomplete_ = false;
};

}  // namespace

std::unique_ptr<Command> make_scan_command(CLI::App& vgas) { return std::make_unique<ScanCommand>(vgas); }

}  // namespace vgas::cli
