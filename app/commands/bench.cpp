// `vgas bench LEVEL`: a level's benchmarks, or vgas against LAMMPS (bench/benches.cpp lists them);
// figures, never a pass/fail.
#include "app/command.hpp"
#include "bench/benches.hpp"
#include "compare/interrupt.hpp"
#include "core/io/output_file.hpp"
#include "core/scene/errors.hpp"

namespace vgas::cli {
namespace {

// Each benchmark's name and line, from bench/benches.cpp (the one list).
std::string benchmarks_help() {
  std::string help;
  for (const auto& b : bench::benchmarks()) help += (help.empty() ? "" : "; ") + b.name + ": " + b.what;
  return help;
}

class BenchCommand : public Command {
 public:
  explicit BenchCommand(CLI::App& vgas)
      : Command(vgas, "bench", "benchmarks of a level, or vgas against LAMMPS (figures, never a pass/fail)") {
    app().add_option("level", options_.level, benchmarks_help())->required()->check(CLI::IsMember(bench::benchmark_names()));
    app().add_option("scene", options_.scene, "bench lammps: the scene (constant r, sine waveform), e.g. bench/lammps/sine.toml");
    app().add_option("--set", options_.overrides, "bench lammps: override a scene value")->type_name("KEY=VALUE");
    app().add_option("--cycles", options_.cycles, "bench lammps: LAMMPS's measured cycles (default: the scene's run.cycles)")
        ->check(CLI::Range(2, 100000));
    app().add_option("--transient", options_.transient, "bench lammps: cycles discarded first (default: the scene's run.transient)")
        ->check(CLI::Range(0, 100000));
    app().add_option("--out,-o", options_.out_dir, "bench lammps: folder for the LAMMPS input, log and data (default results/bench/lammps)");
    app().add_flag("--input-only", options_.input_only, "bench lammps: write the LAMMPS input, run nothing");
    app().add_option("--json", json_, "write the rows as JSON");
    app().add_flag("--quick", options_.quick, "fewer, shorter rows");
    app().add_option("--neighbours", options_.neighbours, "bench particles: the neighbour structure of every row")
        ->check(CLI::IsMember({"auto", "cells", "lists"}))
        ->capture_default_str();
    app().add_option("--group", options_.groups, "bench particles: only these groups (layers, dense, scaling, effects, gas)")
        ->check(CLI::IsMember({"layers", "dense", "scaling", "effects", "gas"}));
  }

  int execute(const compare::CommonOptions& common) override {
    if (!json_.empty()) options_.json = json_;
    const bench::Benchmark& b = *bench::find_benchmark(options_.level);  // CLI checked the name
    if (!b.takes_scene && (!options_.scene.empty() || !options_.overrides.empty() || !options_.out_dir.empty()))
      throw InputError("bench " + b.name, "scene", "only `bench lammps` takes a scene, --set and --out");
    if (!options_.out_dir.empty()) check_output_path(options_.out_dir + "/in.vgas", "--out", OutputFormat::any, !common.dry_run);
    if (!json_.empty()) check_output_path(json_, "--json", OutputFormat::json, !common.dry_run);
    if (common.dry_run) return dry_run_done("bench");
    compare::InterruptGuard interrupt;  // the benchmarks stop their rows on it (bench/bench.hpp)
    return b.run(options_);
  }

 private:
  bench::BenchOptions options_;
  std::string json_;
};

}  // namespace

std::unique_ptr<Command> make_bench_command(CLI::App& vgas) { return std::make_unique<BenchCommand>(vgas); }

}  // namespace vgas::cli
