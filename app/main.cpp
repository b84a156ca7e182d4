// The `vgas` command line: thin, no physics (docs/architecture.md). Exit codes: 0 success, 2 bad input,
// 1 runtime failure.
#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <thread>

#include "bench/benches.hpp"
#include "compare/accuracy_knobs.hpp"
#include "compare/commands.hpp"
#include "compare/gnuplot.hpp"
#include "compare/interrupt.hpp"
#include "compare/levels.hpp"
#include "compare/scan_mpi.hpp"
#include "core/errors.hpp"
#include "core/h5md_trajectory.hpp"
#include "core/memory_estimate.hpp"
#include "core/output_file.hpp"
#include "core/result_io.hpp"
#include "core/scene_io.hpp"
#include "core/units.hpp"
#include "core/value_range.hpp"
#include "core/xyz_snapshot.hpp"
#include "build_info.hpp"

using namespace vgas;

namespace {

struct SceneArgs {
  std::string path;  // empty: the embedded default scene
  std::vector<std::string> overrides;
  void add_to(CLI::App* cmd, bool required) {
    auto* opt = cmd->add_option("scene", path, "scene TOML file" + std::string(required ? "" : " (default: the embedded default scene)"));
    if (required) opt->required();
    cmd->add_option("--set", overrides, "override a scene value, e.g. --set piston.frequency=20")->type_name("KEY=VALUE");
  }
  // Every scene is read with the registered levels' sections ([particles], [dsmc], [hydro]).
  Scene load() const {
    const SceneSections sections = compare::scene_sections();
    return path.empty() ? default_scene(overrides, sections) : load_scene(path, overrides, sections);
  }
};

// Each level's memory estimate, then the first refusal: `vgas check` refuses what `vgas run` would
// refuse at some level, the same way (a level's solve applies its refusal before allocating).
void print_memory_estimates(const Scene& scene) {
  std::optional<InputError> refused;
  for (const auto& level : compare::registered_levels()) {
    const MemoryEstimate m = level.estimate_memory(scene);
    fmt::print("  {:<26} about {} (largest: {}, {})\n", "memory, " + level.name + " level", format_bytes(m.bytes()),
               m.largest().what, format_bytes(m.largest().bytes));
    try {
      level.refuse_if_too_large(scene, physical_memory_bytes());
    } catch (const InputError& e) {
      if (!refused) refused = e;
    }
  }
  if (refused) throw *refused;
}

// The outputs of a command, refused before any work (issue 14: an unwritable --out used to be found
// only after the whole run, and a --json on the same path overwrote the HDF5 file).
// `force`: --out may replace a file of any format (run --force).
void check_outputs(const std::string& out, const std::string& json, const std::string& scene_file, bool probe, bool force) {
  std::vector<PlannedOutput> planned;
  if (!scene_file.empty()) planned.push_back({scene_file, "the scene file", OutputFormat::any, true});
  if (!out.empty()) planned.push_back({out, "--out", force ? OutputFormat::any : OutputFormat::hdf5});
  if (!json.empty()) planned.push_back({json, "--json", OutputFormat::json});
  check_planned_outputs(planned, probe);
}

// `--dry-run`: every input and output checked, nothing run or written.
int dry_run_done(const std::string& command) {
  fmt::print("dry run: the {} command line, its scene and its outputs are valid; nothing was run or written\n", command);
  return 0;
}

// An option given with an empty value (`--out ''`) is refused, not taken for "not given" (issue
// 29: `run --out ''` wrote nothing with exit 0, `scan --out ''` ran every point, then failed).
void refuse_empty_values(const CLI::App* command) {
  for (const CLI::Option* option : command->get_options())
    if (option->count() > 0 && option->get_expected_min() > 0)
      for (const std::string& value : option->results())
        if (value.empty()) throw InputError("command line", option->get_name(), "is empty; allowed: a value");
}

// `vgas frobnicate`: the word named, with the commands there are (CLI11 said only that a
// subcommand was required, or that the word was not expected).
void refuse_unknown_command(const CLI::App& app, int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word.front() == '-') {
      if (word == "--threads" || word == "-j") ++i;  // the only option before a command that takes a value
      continue;
    }
    std::string known;
    for (const CLI::App* sub : app.get_subcommands({})) {
      if (sub->get_name() == word) return;
      known += (known.empty() ? "" : ", ") + sub->get_name();
    }
    throw InputError("command line", "command", "'" + word + "' is not a vgas command; allowed: " + known);
  }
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

std::string version_text() {
  return fmt::format("vgas {}\n  git commit  {}{}\n  build type  {}\n  compiler    {}\n  MPI         {}\n",
                     build_info::version, build_info::git_commit, build_info::git_dirty, build_info::build_type,
                     build_info::compiler, compare::mpi_description());
}

// Scans default to the machine's cores, shared between the MPI ranks on it.
int default_threads() {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, cores / std::max(1, compare::mpi_world().local_size));
}

int print_result(const Result& r) {
  fmt::print("level {}  ({} disks, n = {:g}, f = {:g} Hz, V = {:.3g} m/s){}\n", r.level, r.scene.disk_count(),
             r.scene.grains.layers, r.scene.piston.frequency, r.scene.piston_speed(), r.complete ? "" : "  INCOMPLETE");
  // SI units beside every value (core/units.hpp; "1" for a ratio).
  std::size_t width = 14;
  for (auto& [k, e] : r.observables) width = std::max(width, k.size());
  for (auto& [k, e] : r.power) width = std::max(width, k.size() + 6);
  for (auto& [k, e] : r.observables)
    fmt::print("  {:<{}} {:>12.5g} +- {:<10.3g} {}\n", k, width, e.value, e.stderr_, unit_of(k));
  for (auto& [k, e] : r.power)
    fmt::print("  {:<{}} {:>12.5g} +- {:<10.3g} {}\n", "power." + k, width, e.value, e.stderr_, power_unit());
  fmt::print("  cost: {:.3f} s wall, {} events, {} steps\n", r.cost.wall_s, r.cost.events, r.cost.steps);
  for (auto& [k, m] : r.messages) fmt::print("  {}: {}\n", k, m);
  return 0;
}

// "particles,dsmc,hydro" (a --levels default: every registered level) or "particles, dsmc or hydro".
std::string joined_level_names(const std::string& separator, const std::string& last_separator) {
  const auto names = compare::level_names();
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? last_separator : separator) + names[i];
  return out;
}

}  // namespace

int run_vgas(int argc, char** argv);

#ifndef VGAS_NO_MAIN  // fuzz/fuzz_cli_argv.cpp calls run_vgas itself
int main(int argc, char** argv) {
  compare::MpiSession mpi;  // MPI only when started by mpirun / srun (compare/scan_mpi.hpp)
  int code = run_vgas(argc, argv);
  // A figure not drawn was said when it failed (compare/gnuplot.hpp); the command did not do all it
  // was asked, whatever else it did.
  if (code == 0 && compare::failed_figures() > 0) {
    fmt::print(stderr, "vgas: {} figure(s) could not be drawn (see above); exit 1\n", compare::failed_figures());
    code = 1;
  }
  // A rank that fails or is interrupted alone would leave the others of an MPI job waiting for it
  // (or hang in MPI_Finalize): the job ends with it, with its exit code.
  if (code != 0 && compare::mpi_world().size > 1) compare::mpi_abort(code);
  return code;
}
#endif

int run_vgas(int argc, char** argv) {
  CLI::App app{"vgas: strongly vibrated granular gases at three levels (particles, DSMC, hydrodynamics)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", version_text, "version, git commit, build type and features (MPI)");
  app.fallthrough();  // --quiet and --threads also after the subcommand
  bool quiet = false;
  int threads = 0;
  app.add_flag("--quiet,-q", quiet, "no progress output");
  app.add_option("--threads,-j", threads, "threads for scans (default: all cores)")->check(CLI::Range(1, 4096));
  bool dry_run = false;
  app.add_flag("--dry-run", dry_run, "check the command line, the scene and every output, then stop: nothing is run or written");

  SceneArgs check_args;
  auto* check = app.add_subcommand("check", "print a scene's derived quantities and effects, or its error");
  check_args.add_to(check, false);

  SceneArgs run_args;
  std::string run_level = "particles", run_out, run_json;
  bool run_force = false;
  auto* run = app.add_subcommand("run", "run one level on a scene");
  run_args.add_to(run, false);
  run->add_option("--level,-l", run_level, joined_level_names(", ", " or "))->capture_default_str();
  run->add_option("--out,-o", run_out, "HDF5 result file");
  run->add_option("--json", run_json, "JSON summary file");
  run->add_flag("--force", run_force, "replace --out even if it holds a file of another kind (e.g. a scan)");

  SceneArgs scan_args;
  std::string scan_layers = "0.5:3:0.5", scan_freq = "10:30:2", scan_levels = "particles", scan_out = "scan.h5", scan_json;
  auto* scan = app.add_subcommand("scan", "scan (n, f) on one or more levels; resumable; fits theta(n)");
  scan_args.add_to(scan, true);
  scan->add_option("--layers", scan_layers, "layers n as A:B:STEP or a list")->capture_default_str();
  scan->add_option("--freq", scan_freq, "frequencies f (Hz) as A:B:STEP or a list")->capture_default_str();
  scan->add_option("--levels", scan_levels, "comma-separated levels")->capture_default_str();
  scan->add_option("--out,-o", scan_out, "scan HDF5 file")->capture_default_str();
  scan->add_option("--json", scan_json, "JSON summary of the fits");
  std::optional<double> scan_theta_error;
  scan->add_option("--theta-error", scan_theta_error,
                   "target statistical error of theta: each particle/DSMC point runs until the observables of --theta-of are as "
                   "precise as the fit needs")
      ->check(CLI::Range(1e-6, 10.0));
  std::string scan_theta_of = fmt::format("{}", fmt::join(compare::targetable_theta_observables(), ","));
  scan->add_option("--theta-of", scan_theta_of, "comma-separated observables whose theta --theta-error targets")
      ->capture_default_str();
  bool scan_keep_incomplete = false;
  scan->add_flag("--keep-incomplete", scan_keep_incomplete,
                 "count a stored incomplete point as done (by default it is computed again on resume)");

  SceneArgs compare_args;
  std::string compare_levels = joined_level_names(",", ","), compare_out = "results/compare";
  auto* compare = app.add_subcommand("compare", "the levels side by side on one scene");
  compare_args.add_to(compare, false);
  compare->add_option("--levels", compare_levels, "comma-separated levels")->capture_default_str();
  compare->add_option("--out,-o", compare_out, "output folder")->capture_default_str();

  SceneArgs closure_args;
  std::string closure_levels = "particles", closure_out = "results/closure";
  int closure_phase_bins = 16;
  auto* closure = app.add_subcommand("closure", "every continuum closure tested against the fields the particles (or DSMC) measure (docs/closure.md)");
  closure_args.add_to(closure, false);
  closure->add_option("--levels", closure_levels, "comma-separated counting levels whose fields are measured (particles, dsmc)")->capture_default_str();
  closure->add_option("--phase-bins", closure_phase_bins, "windows of the piston phase (unless the scene sets measure.closure)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  closure->add_option("--out,-o", closure_out, "output folder")->capture_default_str();

  bool paper_quick = false, paper_full = false, paper_claims = false;
  std::vector<std::string> paper_figures;
  std::string paper_levels = joined_level_names(",", ","), paper_out = "results/paper";
  auto* paper = app.add_subcommand("paper", "reproduce the figures of McNamara & Falcon (2005)");
  paper->add_flag("--quick", paper_quick, "reduced resolution, under 10 minutes on 2 cores (default)");
  paper->add_flag("--full", paper_full, "the paper's resolution");
  paper->add_option("--figure", paper_figures, "only these figures (1, 2b, 2c, 2d, 3, 3.1, 4a, 4b, 4c, 4d, checks)");
  paper->add_option("--levels", paper_levels, "comma-separated levels")->capture_default_str();
  paper->add_option("--out,-o", paper_out, "output folder")->capture_default_str();
  paper->add_flag("--claims", paper_claims, "print the claims checked, with their criteria (markdown), and run nothing");
  bool paper_plan = false;
  int paper_ranks = 0;
  paper->add_flag("--plan", paper_plan,
                  "print the points, their estimated CPU time per level and the wall time on --ranks x -j, and run nothing");
  paper->add_option("--ranks", paper_ranks, "--plan: MPI ranks to estimate for (default: this job's, 1 without mpirun)")
      ->check(CLI::Range(1, 100000));

  SceneArgs accuracy_args;
  std::string accuracy_levels = joined_level_names(",", ","), accuracy_out = "results/accuracy";
  auto* accuracy = app.add_subcommand("accuracy", "accuracy against cost for each level on a scene");
  accuracy_args.add_to(accuracy, false);
  accuracy->add_option("--levels", accuracy_levels, "comma-separated levels")->capture_default_str();
  accuracy->add_option("--out,-o", accuracy_out, "output folder")->capture_default_str();
  std::string accuracy_observables = "P,T_bed,profile";
  accuracy->add_option("--observables", accuracy_observables, "comma-separated: P, N_c, dI, T_total, T_bed, piston_force, profile")
      ->capture_default_str();

  bench::BenchOptions bench_opts;
  std::string bench_json;
  auto* bench = app.add_subcommand("bench", "benchmarks of a level, or vgas against LAMMPS (figures, never a pass/fail)");
  std::string bench_help;  // from bench/benches.cpp, the one list
  for (const auto& b : bench::benchmarks()) bench_help += (bench_help.empty() ? "" : "; ") + b.name + ": " + b.what;
  bench->add_option("level", bench_opts.level, bench_help)->required()->check(CLI::IsMember(bench::benchmark_names()));
  bench->add_option("scene", bench_opts.scene, "bench lammps: the scene (constant r, sine waveform), e.g. bench/lammps/sine.toml");
  bench->add_option("--set", bench_opts.overrides, "bench lammps: override a scene value")->type_name("KEY=VALUE");
  bench->add_option("--cycles", bench_opts.cycles, "bench lammps: LAMMPS's measured cycles (default: the scene's run.cycles)")
      ->check(CLI::Range(2, 100000));
  bench->add_option("--transient", bench_opts.transient, "bench lammps: cycles discarded first (default: the scene's run.transient)")
      ->check(CLI::Range(0, 100000));
  bench->add_option("--out,-o", bench_opts.out_dir, "bench lammps: folder for the LAMMPS input, log and data (default results/bench/lammps)");
  bench->add_flag("--input-only", bench_opts.input_only, "bench lammps: write the LAMMPS input, run nothing");
  bench->add_option("--json", bench_json, "write the rows as JSON");
  bench->add_flag("--quick", bench_opts.quick, "fewer, shorter rows");
  bench->add_option("--neighbours", bench_opts.neighbours, "bench particles: the neighbour structure of every row")
      ->check(CLI::IsMember({"auto", "cells", "lists"}))
      ->capture_default_str();
  bench->add_option("--group", bench_opts.groups, "bench particles: only these groups (layers, dense, scaling, effects, gas)")
      ->check(CLI::IsMember({"layers", "dense", "scaling", "effects", "gas"}));

  compare::PlotOptions plot_opts;
  auto* plot = app.add_subcommand("plot", "draw a result file (snapshot to scale, profiles) as PNG and SVG");
  plot->add_option("file", plot_opts.input, "result HDF5 file")->required();
  plot->add_option("--out,-o", plot_opts.output, "output PNG (default: beside the input)");
  std::string plot_xyz;
  plot->add_option("--xyz", plot_xyz, "write the snapshots as extended XYZ (OVITO, VMD, ASE) to this file instead of drawing");
  std::string plot_h5md;
  plot->add_option("--h5md", plot_h5md,
                   "write the snapshots and movie frames as H5MD 1.1 (MDAnalysis, VMD, OVITO) to this file instead of drawing")
      ->excludes("--xyz");
  plot->add_flag("--movie", plot_opts.movie,
                 "write the movie frames ([measure] movie_frames) as one animated GIF of a vibration cycle, F_movie.gif or --out X.gif")
      ->excludes("--xyz")
      ->excludes("--h5md");

  try {
    refuse_unknown_command(app, argc, argv);
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const InputError& e) {
    fmt::print(stderr, "vgas: error: {}\n", e.what());
    return 2;
  }

  try {
    refuse_empty_values(app.get_subcommands().front());
    if (compare::mpi_world().size > 1 && !*scan && !*paper)
      throw InputError("mpirun", app.get_subcommands().front()->get_name(),
                       "only `scan` and `paper` spread over MPI ranks; allowed: run it without mpirun");
    compare::CommonOptions common{threads > 0 ? threads : default_threads(), quiet, dry_run};
    if (*check) {
      const Scene scene = check_args.load();
      fmt::print("{}", describe_scene(scene, compare::scene_sections()));
      print_memory_estimates(scene);
      // A law a level is not compiled for is refused here, naming the key, not inside a run.
      for (const auto& level : compare::registered_levels())
        if (level.refuse_unusable_laws) level.refuse_unusable_laws(scene);
      return 0;
    }
    if (*run) {
      const Scene scene = run_args.load();
      auto solve = compare::solver_for(run_level);
      check_outputs(run_out, run_json, run_args.path, !dry_run, run_force);
      check_run_out_kind(run_out, run_force);
      if (dry_run) return dry_run_done("run");
      Progress progress = Progress::for_stderr(quiet, run_level);
      // Ctrl-C or SIGTERM stops the run at the level's next check (a cycle end) and keeps what was
      // measured; a second signal kills as usual.
      compare::InterruptGuard interrupt;
      RunControl control;
      control.cancelled = interrupt.flag();
      Result r = solve(scene, control, progress);
      progress.finish();
      if (interrupt.fired()) compare::flag_interrupted(r);
      print_result(r);  // first: a failed write below must not cost the summary too
      write_run_outputs(r, run_out, run_json);
      if (interrupt.fired()) {
        const std::string files = run_out + (!run_out.empty() && !run_json.empty() ? " and " : "") + run_json;
        std::fflush(stdout);  // the summary first, then the line that says where it is
        if (files.empty()) fmt::print(stderr, "vgas: interrupted: the partial result is only the summary above (no --out or --json given)\n");
        else fmt::print(stderr, "vgas: interrupted: the partial result (flagged incomplete) is in {}\n", files);
        return 1;
      }
      return r.complete ? 0 : 1;
    }
    if (*scan) {
      compare::ScanOptions o;
      o.common = common;
      o.scene = scan_args.load();
      o.layers = parse_value_range(scan_layers, "--layers");
      o.frequencies = parse_value_range(scan_freq, "--freq");
      o.levels = compare::parse_level_list(scan_levels);
      o.out = scan_out;
      if (!scan_json.empty()) o.json = scan_json;
      o.theta_error = scan_theta_error;
      o.theta_of = compare::parse_theta_observables(scan_theta_of);
      o.keep_incomplete = scan_keep_incomplete;  // the outputs are checked by run_scan, after the grid
      return compare::run_scan(o);
    }
    if (*compare) {
      compare::CompareOptions o;
      o.common = common;
      o.scene = compare_args.load();
      o.levels = compare::parse_level_list(compare_levels);
      check_output_path(compare_out + "/compare.h5", "--out", OutputFormat::hdf5, !dry_run);  // the folder, before the runs
      o.out_dir = compare_out;
      if (dry_run) return dry_run_done("compare");
      return compare::run_compare(o);
    }
    if (*closure) {
      compare::ClosureOptions o;
      o.common = common;
      o.scene = closure_args.load();
      o.levels = compare::parse_level_list(closure_levels);
      o.phase_bins = closure_phase_bins;
      check_output_path(closure_out + "/closure.h5", "--out", OutputFormat::hdf5, !dry_run);
      o.out_dir = closure_out;
      if (dry_run) return dry_run_done("closure");
      return compare::run_closure(o);
    }
    if (*paper) {
      if (paper_claims) {
        fmt::print("{}", compare::claim_table_markdown());
        return 0;
      }
      if (paper_quick && paper_full) throw InputError("paper", "--quick/--full", "give one of them, not both");
      compare::PaperOptions o;
      o.common = common;
      o.resolution = paper_full ? compare::PaperOptions::Resolution::full : compare::PaperOptions::Resolution::quick;
      o.figures = paper_figures;
      o.levels = compare::parse_level_list(paper_levels);
      // --plan writes nothing.
      if (!paper_plan) check_output_path(paper_out + "/REPORT.md", "--out", OutputFormat::text, !dry_run);
      o.out_dir = paper_out;
      if (paper_plan) return compare::run_paper_plan(o, paper_ranks > 0 ? paper_ranks : compare::mpi_world().size);
      if (dry_run) return dry_run_done("paper");
      return compare::run_paper(o);
    }
    if (*accuracy) {
      compare::AccuracyOptions o;
      o.common = common;
      o.scene = accuracy_args.load();
      o.levels = compare::parse_level_list(accuracy_levels);
      o.observables = compare::parse_accuracy_observables(accuracy_observables);
      check_output_path(accuracy_out + "/accuracy.md", "--out", OutputFormat::text, !dry_run);
      o.out_dir = accuracy_out;
      if (dry_run) return dry_run_done("accuracy");
      return compare::run_accuracy(o);
    }
    if (*bench) {
      if (!bench_json.empty()) bench_opts.json = bench_json;
      const bench::Benchmark& b = *bench::find_benchmark(bench_opts.level);  // CLI checked the name
      if (!b.takes_scene && (!bench_opts.scene.empty() || !bench_opts.overrides.empty() || !bench_opts.out_dir.empty()))
        throw InputError("bench " + b.name, "scene", "only `bench lammps` takes a scene, --set and --out");
      if (!bench_opts.out_dir.empty()) check_output_path(bench_opts.out_dir + "/in.vgas", "--out", OutputFormat::any, !dry_run);
      if (!bench_json.empty()) check_output_path(bench_json, "--json", OutputFormat::json, !dry_run);
      if (dry_run) return dry_run_done("bench");
      compare::InterruptGuard interrupt;  // the benchmarks stop their rows on it (bench/bench.hpp)
      return b.run(bench_opts);
    }
    if (*plot && !plot_xyz.empty()) {
      check_planned_outputs({{plot_opts.input, "the input", OutputFormat::any, true}, {plot_xyz, "--xyz", OutputFormat::xyz}},
                            !dry_run);
      if (dry_run) return dry_run_done("plot");
      const Result r = read_result_file(plot_opts.input, compare::scene_sections());
      write_xyz_file(plot_xyz, r);
      fmt::print("{}: {} snapshot(s) of {} disks as extended XYZ\n", plot_xyz, r.snapshots.size(),
                 r.snapshots.front().x.size());
      return 0;
    }
    if (*plot && !plot_h5md.empty()) {
      check_planned_outputs({{plot_opts.input, "the input", OutputFormat::any, true}, {plot_h5md, "--h5md", OutputFormat::hdf5}},
                            !dry_run);
      if (dry_run) return dry_run_done("plot");
      const Result r = read_result_file(plot_opts.input, compare::scene_sections());
      write_h5md_file(plot_h5md, r, default_h5md_author());
      fmt::print("{}: {} snapshot(s) and {} movie frame(s) as H5MD 1.1\n", plot_h5md, r.snapshots.size(), r.movie.size());
      return 0;
    }
    plot_opts.dry_run = dry_run;
    if (*plot) return compare::run_plot(plot_opts);
  } catch (const InputError& e) {
    fmt::print(stderr, "vgas: error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "vgas: failed: {}\n", e.what());
    return 1;
  }
  return 0;
}
