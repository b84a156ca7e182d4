// `vgas run [SCENE] --level L [--out F.h5] [--json F.json]`: one level on a scene, its summary
// printed, its result written.
#include <fmt/core.h>

#include <cstdio>

#include "app/command.hpp"
#include "app/scene_argument.hpp"
#include "compare/interrupt.hpp"
#include "compare/levels.hpp"
#include "core/io/output_file.hpp"
#include "core/io/result_io.hpp"
#include "core/run/units.hpp"
#include "core/scene/errors.hpp"

namespace vgas::cli {
namespace {

// The outputs of a run, refused before any work (issue 14: an unwritable --out used to be found
// only after the whole run, and a --json on the same path overwrote the HDF5 file).
// `force`: --out may replace a file of any format (run --force).
void check_outputs(const std::string& out, const std::string& json, const std::string& scene_file, bool probe, bool force) {
  std::vector<PlannedOutput> planned;
  if (!scene_file.empty()) planned.push_back({scene_file, "the scene file", OutputFormat::any, true});
  if (!out.empty()) planned.push_back({out, "--out", force ? OutputFormat::any : OutputFormat::hdf5});
  if (!json.empty()) planned.push_back({json, "--json", OutputFormat::json});
  check_planned_outputs(planned, probe);
}

// `vgas run --out` replaces an earlier run result, never a file of another kind (a scan holds
// hours of points) unless --force says so.
void check_run_out_kind(const std::string& out, bool force) {
  if (out.empty() || force) return;
  const std::string kind = output_file_kind(out);
  if (kind.empty() || kind == "run") return;
  const std::string what = kind == "other" ? "a file that is not HDF5" : kind == "hdf5" ? "an HDF5 file not written by vgas"
                                                                                       : "a vgas " + kind + " file";
  throw InputError(out, "--out", "exists and is " + what + "; allowed: a new path, an earlier run result, or --force to replace it");
}

// Writes what a run produced. Each output is tried even if the other failed, so one bad disk does
// not cost both; the failures are reported together.
void write_run_outputs(const Result& r, const std::string& out, const std::string& json) {
  std::string failures;
  if (!out.empty()) try {
      write_result_file(out, r);
    } catch (const std::exception& e) {
      failures += std::string(failures.empty() ? "" : "; ") + e.what();
    }
  if (!json.empty()) try {
      write_json_file(json, result_to_json(r));
    } catch (const std::exception& e) {
      failures += std::string(failures.empty() ? "" : "; ") + e.what();
    }
  if (!failures.empty()) throw RuntimeFailure(failures);
}

void print_result(const Result& r) {
  fmt::print("level {}  ({} disks, n = {:g}, f = {:g} Hz, V = {:.3g} m/s){}\n", r.level, r.scene.disk_count(),
             r.scene.grains.layers, r.scene.piston.frequency, r.scene.piston_speed(), r.complete ? "" : "  INCOMPLETE");
  // SI units beside every value (core/run/units.hpp; "1" for a ratio).
  std::size_t width = 14;
  for (auto& [k, e] : r.observables) width = std::max(width, k.size());
  for (auto& [k, e] : r.power) width = std::max(width, k.size() + 6);
  for (auto& [k, e] : r.observables)
    fmt::print("  {:<{}} {:>12.5g} +- {:<10.3g} {}\n", k, width, e.value, e.stderr_, unit_of(k));
  for (auto& [k, e] : r.power)
    fmt::print("  {:<{}} {:>12.5g} +- {:<10.3g} {}\n", "power." + k, width, e.value, e.stderr_, power_unit());
  fmt::print("  cost: {:.3f} s wall, {} events, {} steps\n", r.cost.wall_s, r.cost.events, r.cost.steps);
  for (auto& [k, m] : r.messages) fmt::print("  {}: {}\n", k, m);
}

class RunCommand : public Command {
 public:
  explicit RunCommand(CLI::App& vgas) : Command(vgas, "run", "run one level on a scene") {
    scene_.add_to(app(), false);
    app().add_option("--level,-l", level_, joined_level_names(", ", " or "))->capture_default_str();
    app().add_option("--out,-o", out_, "HDF5 result file");
    app().add_option("--json", json_, "JSON summary file");
    app().add_flag("--force", force_, "replace --out even if it holds a file of another kind (e.g. a scan)");
  }

  int execute(const compare::CommonOptions& common) override {
    const Scene scene = scene_.load();
    auto solve = compare::solver_for(level_);
    check_outputs(out_, json_, scene_.path, !common.dry_run, force_);
    check_run_out_kind(out_, force_);
    if (common.dry_run) return dry_run_done("run");
    Progress progress = Progress::for_stderr(common.quiet, level_);
    // Ctrl-C or SIGTERM stops the run at the level's next check (a cycle end) and keeps what was
    // measured; a second signal kills as usual.
    compare::InterruptGuard interrupt;
    RunControl control;
    control.cancelled = interrupt.flag();
    Result r = solve(scene, control, progress);
    progress.finish();
    if (interrupt.fired()) compare::flag_interrupted(r);
    print_result(r);  // first: a failed write below must not cost the summary too
    write_run_outputs(r, out_, json_);
    if (interrupt.fired()) return report_interrupted();
    return r.complete ? 0 : 1;
  }

 private:
  // Where the partial result of an interrupted run is; exit 1.
  int report_interrupted() const {
    const std::string files = out_ + (!out_.empty() && !json_.empty() ? " and " : "") + json_;
    std::fflush(stdout);  // the summary first, then the line that says where it is
    if (files.empty()) fmt::print(stderr, "vgas: interrupted: the partial result is only the summary above (no --out or --json given)\n");
    else fmt::print(stderr, "vgas: interrupted: the partial result (flagged incomplete) is in {}\n", files);
    return 1;
  }

  SceneArgument scene_;
  std::string level_ = "particles", out_, json_;
  bool force_ = false;
};

}  // namespace

std::unique_ptr<Command> make_run_command(CLI::App& vgas) { return std::make_unique<RunCommand>(vgas); }

}  // namespace vgas::cli
