// `vgas paper [--quick|--full] [--figure ...]`: the figures and claims of McNamara & Falcon (2005)
// (compare/paper_command.cpp); `--claims` and `--plan` print and run nothing.
#include <fmt/core.h>

#include "app/command.hpp"
#include "compare/levels.hpp"
#include "compare/scan_mpi.hpp"
#include "core/io/output_file.hpp"
#include "core/scene/errors.hpp"

namespace vgas::cli {
namespace {

class PaperCommand : public Command {
 public:
  explicit PaperCommand(CLI::App& vgas) : Command(vgas, "paper", "reproduce the figures of McNamara & Falcon (2005)") {
    app().add_flag("--quick", quick_, "reduced resolution, under 10 minutes on 2 cores (default)");
    app().add_flag("--full", full_, "the paper's resolution");
    app().add_option("--figure", figures_, "only these figures (1, 2b, 2c, 2d, 3, 3.1, 4a, 4b, 4c, 4d, checks)");
    app().add_option("--levels", levels_, "comma-separated levels")->capture_default_str();
    app().add_option("--out,-o", out_, "output folder")->capture_default_str();
    app().add_flag("--claims", claims_, "print the claims checked, with their criteria (markdown), and run nothing");
    app().add_flag("--plan", plan_,
                   "print the points, their estimated CPU time per level and the wall time on --ranks x -j, and run nothing");
    app().add_option("--ranks", ranks_, "--plan: MPI ranks to estimate for (default: this job's, 1 without mpirun)")
        ->check(CLI::Range(1, 100000));
  }

  bool spreads_over_mpi() const override { return true; }

  int execute(const compare::CommonOptions& common) override {
    if (claims_) {
      fmt::print("{}", compare::claim_table_markdown());
      return 0;
    }
    if (quick_ && full_) throw InputError("paper", "--quick/--full", "give one of them, not both");
    compare::PaperOptions o;
    o.common = common;
    o.resolution = full_ ? compare::PaperOptions::Resolution::full : compare::PaperOptions::Resolution::quick;
    o.figures = figures_;
    o.levels = compare::parse_level_list(levels_);
    // --plan writes nothing.
    if (!plan_) check_output_path(out_ + "/REPORT.md", "--out", OutputFormat::text, !common.dry_run);
    o.out_dir = out_;
    if (plan_) return compare::run_paper_plan(o, ranks_ > 0 ? ranks_ : compare::mpi_world().size);
    if (common.dry_run) return dry_run_done("paper");
    return compare::run_paper(o);
  }

 private:
  bool quick_ = false, full_ = false, claims_ = false, plan_ = false;
  std::vector<std::string> figures_;
  std::string levels_ = joined_level_names(",", ","), out_ = "results/paper";
  int ranks_ = 0;
};

}  // namespace

std::unique_ptr<Command> make_paper_command(CLI::App& vgas) { return std::make_unique<PaperCommand>(vgas); }

}  // namespace vgas::cli
