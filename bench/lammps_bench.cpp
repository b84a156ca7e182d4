// `vgas bench lammps SCENE`: the same scene in vgas (exact hard disks) and in LAMMPS (soft Hertz
// disks, bench/lammps/), each run to the same standard error on P; prints both pressures and both
// wall times (docs/lammps.md). Without LAMMPS installed, writes the input and says it skipped.
#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "bench/bench.hpp"
#include "bench/lammps/lammps_input.hpp"
#include "compare/interrupt.hpp"
#include "compare/levels.hpp"
#include "core/io/child_process.hpp"
#include "core/io/result_io.hpp"
#include "core/io/scene_io.hpp"
#include "core/scene/errors.hpp"

namespace vgas::bench {
namespace {

namespace fs = std::filesystem;

// $VGAS_LAMMPS, else the first of lmp, lmp_serial, lmp_mpi on PATH; empty when none.
std::string find_lammps() {
  // LAMMPS runs in its output folder: a relative path is taken from here first.
  if (const char* e = std::getenv("VGAS_LAMMPS"); e && *e) return std::string(e).find('/') == std::string::npos ? e : fs::absolute(e).string();
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::vector<std::string> folders;
  for (std::string dir; std::getline(dirs, dir, ':');) folders.push_back(dir);
  for (const char* name : {"lmp", "lmp_serial", "lmp_mpi"})
    for (auto& dir : folders) {
      std::error_code ec;
      const fs::path p = fs::path(dir) / name;
      if (fs::is_regular_file(p, ec)) return p.string();
    }
  return {};
}

// Mean and standard error of the per-cycle means LAMMPS wrote (fix ave/time: "step value" lines).
Estimate read_blocks(const std::string& path, int& count) {
  std::ifstream in(path);
  if (!in) throw RuntimeFailure("LAMMPS wrote no " + path + " (see log.lammps beside it)");
  std::vector<double> v;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    double step = 0, value = 0;
    if (row >> step >> value) v.push_back(value);
  }
  count = static_cast<int>(v.size());
  if (v.size() < 2) throw RuntimeFailure(path + " holds fewer than 2 cycles; allowed: --cycles 2 or more");
  double mean = 0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double var = 0;
  for (double x : v) var += (x - mean) * (x - mean);
  var /= static_cast<double>(v.size() - 1);
  return Estimate{mean, std::sqrt(var / static_cast<double>(v.size()))};
}

// Runs `input` (written to dir/name.in) with LAMMPS; RuntimeFailure naming the log on failure.
void run_lammps_input(const std::string& lmp, const std::string& dir, const std::string& name, const std::string& input) {
  write_text_file_atomic(dir + "/" + name + ".in", input);
  const ChildOutcome run = run_child({lmp, "-in", name + ".in", "-log", name + ".log", "-screen", "none"}, "/dev/null",
                                     compare::interrupt_requested, dir);
  if (!run.succeeded()) throw RuntimeFailure("LAMMPS failed (" + run.describe() + "); see " + dir + "/" + name + ".log");
}

// The restitution LAMMPS gives two disks for a `damping tsuji` input.
double probe_restitution(const std::string& lmp, const std::string& dir, const Scene& scene, double input) {
  run_lammps_input(lmp, dir, "restitution_probe", restitution_probe_input(scene, DemMaterial{}, input));
  std::ifstream log(dir + "/restitution_probe.log");
  for (std::string line; std::getline(log, line);)
    if (line.rfind("vgas_restitution ", 0) == 0) return std::stod(line.substr(17));
  throw RuntimeFailure("LAMMPS printed no restitution; see " + dir + "/restitution_probe.log");
}

// The `damping tsuji` input whose measured restitution is r (bisection: the restitution grows
// with the input), to 1e-4.
double calibrate_damping(const std::string& lmp, const std::string& dir, const Scene& scene, double r) {
  double lo = 0.01, hi = 0.9999;
  while (hi - lo > 1e-4) {
    const double mid = 0.5 * (lo + hi);
    (probe_restitution(lmp, dir, scene, mid) < r ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

int run_lammps(const BenchOptions& o) {
  if (o.scene.empty())
    throw InputError("bench lammps", "SCENE", "is required (a scene with constant r and the sine waveform), e.g. "
                                              "bench/lammps/sine.toml");
  const Scene scene = load_scene(o.scene, o.overrides, compare::scene_sections());
  LammpsCase c = lammps_case(scene, DemMaterial{}, o.transient, o.cycles);  // refuses what LAMMPS cannot describe
  const std::string dir = o.out_dir.empty() ? "results/bench/lammps" : o.out_dir;
  fs::create_directories(dir);
  const std::string input = dir + "/in.vgas";
  const std::string lmp = o.input_only ? std::string() : find_lammps();
  const double r_scene = scene.restitution.get_if<ConstantRestitution>()->r;  // lammps_case refused any other law
  double damping = r_scene;
  if (!lmp.empty()) {
    damping = calibrate_damping(lmp, dir, scene, r_scene);
    fmt::print("damping tsuji input {:.5f} gives r = {:.5f} in LAMMPS (input r itself gives {:.5f})\n", damping,
               probe_restitution(lmp, dir, scene, damping), probe_restitution(lmp, dir, scene, r_scene));
    c = lammps_case(scene, DemMaterial{}, o.transient, o.cycles, damping);
  }
  write_text_file_atomic(input, c.input);
  fmt::print("LAMMPS input: {} ({} disks, time step {:.4g} s = Hertz contact time {:.3g} s / {}, {} steps per cycle, "
             "{} + {} cycles)\n",
             input, scene.disk_count(), c.time_step, c.contact_time, DemMaterial{}.steps_per_contact, c.steps_per_cycle,
             c.transient_cycles, c.measured_cycles);
  if (o.input_only) return 0;
  if (lmp.empty()) {
    fmt::print("skipped: LAMMPS not found (no lmp on PATH, VGAS_LAMMPS unset); install the Debian package `lammps` "
               "(apt-get install lammps) to run the comparison\n");
    return 0;
  }

  // LAMMPS first: its standard error sets the target of the vgas run.
  fs::remove(dir + "/" + c.blocks_file);
  fmt::print("running LAMMPS ({}) ...\n", lmp);
  std::fflush(stdout);
  const auto t0 = std::chrono::steady_clock::now();
  const ChildOutcome run = run_child({lmp, "-in", "in.vgas", "-log", "log.lammps", "-screen", "none"}, "/dev/null",
                                     compare::interrupt_requested, dir);
  const double lammps_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!run.succeeded()) throw RuntimeFailure("LAMMPS failed (" + run.describe() + "); see " + dir + "/log.lammps");
  int cycles = 0;
  const Estimate p_lammps = read_blocks(dir + "/" + c.blocks_file, cycles);

  // vgas to the same relative standard error on P, after the same transient.
  std::vector<std::string> overrides = scene.overrides;
  overrides.push_back(fmt::format("run.rel_error={:.6g}", std::min(0.5, p_lammps.relative_error())));
  overrides.push_back(fmt::format("run.transient={}", c.transient_cycles));
  const Scene target = parse_scene(scene.source_text, scene.source_file, overrides, compare::scene_sections());
  fmt::print("running vgas (particles) to stderr(P)/P = {:.3g} ...\n", p_lammps.relative_error());
  std::fflush(stdout);
  Progress quiet;
  const auto t1 = std::chrono::steady_clock::now();
  const Result r = compare::solver_for("particles")(target, RunControl{}, quiet);
  const double vgas_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  const Estimate p_vgas = r.get(obs::pressure);
  const double vgas_cycles = r.diagnostics.count("measured_cycles") ? r.diagnostics.at("measured_cycles") : std::nan("");

  const double sigma = std::hypot(p_lammps.stderr_, p_vgas.stderr_);
  const double distance = std::abs(p_lammps.value - p_vgas.value) / sigma;
  fmt::print("\n{:<26} {:>12} {:>11} {:>8} {:>12}\n", "code", "P (N/m)", "stderr", "cycles", "wall (s)");
  fmt::print("{:<26} {:>12.5g} {:>11.3g} {:>8} {:>12.3f}\n", "LAMMPS (soft Hertz disks)", p_lammps.value, p_lammps.stderr_,
             cycles, lammps_wall);
  fmt::print("{:<26} {:>12.5g} {:>11.3g} {:>8g} {:>12.3f}\n", "vgas (exact hard disks)", p_vgas.value, p_vgas.stderr_,
             vgas_cycles, vgas_wall);
  fmt::print("wall-time ratio LAMMPS / vgas: {:.3g}; |P_LAMMPS - P_vgas| = {:.2f} combined standard errors ({})\n",
             lammps_wall / vgas_wall, distance, distance <= 2 ? "agree within 2 sigma" : "differ by more than 2 sigma");
  if (o.json) {
    nlohmann::json j;
    j["scene"] = o.scene;
    j["disks"] = scene.disk_count();
    j["time_step"] = c.time_step;
    j["damping_tsuji_input"] = damping;
    j["lammps"] = {{"P", p_lammps.value}, {"P_stderr", p_lammps.stderr_}, {"cycles", cycles}, {"wall_s", lammps_wall}};
    j["vgas"] = {{"P", p_vgas.value}, {"P_stderr", p_vgas.stderr_}, {"cycles", vgas_cycles}, {"wall_s", vgas_wall}};
    j["wall_ratio"] = lammps_wall / vgas_wall;
    j["distance_sigma"] = distance;
    write_json_file(*o.json, j);
  }
  return 0;
}

}  // namespace vgas::bench
