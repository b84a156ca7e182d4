// `vgas bench hydro`: the time of one steady solve at 200 cells and of one cycle-resolved
// periodic-state solve (n = 2, f = 20 Hz, 200 cells, from scratch), and of a whole theta(n) scan
// (n = 0.5 ... 6 in steps of 0.5, f = 10 ... 30 Hz in steps of 2) with each model, with
// continuation (each point starts from its neighbour's solution through RunControl::previous).
// Prints figures, never fails; --json writes solve_ms, cycle_solve_s, scan_s, cycle_scan_s (and
// the details).
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "bench/bench.hpp"
#include "compare/interrupt.hpp"
#include "core/io/result_io.hpp"
#include "core/io/scene_io.hpp"
#include "core/stats/power_law_fit.hpp"
#include "hydro/settings.hpp"
#include "hydro/solve.hpp"

namespace vgas::bench {
namespace {

// A benchmark of one level reads its scenes with that level's section alone.
SceneSections own_section() { return {hydro::settings_section()}; }

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Scene scan_scene(double layers, double frequency, const std::string& model) {
  // The paper's Fig. 2b/4d setup; profiles on so that continuation can hand the profile on.
  return default_scene({fmt::format("grains.layers={}", layers), fmt::format("piston.frequency={}", frequency),
                        "measure.profiles.bins=60", "hydro.cells=200", "hydro.model=" + model}, own_section());
}

// One steady solve from scratch (tables, dilute isothermal guess, Newton), and warm-started.
void bench_steady_solve(const BenchOptions& options, nlohmann::json& out) {
  Progress quiet;
  const int repeats = options.quick ? 3 : 15;
  const Scene one = default_scene({"hydro.cells=200", "hydro.model=steady"}, own_section());
  std::vector<double> ms;
  Result last;
  const double cpu0 = process_cpu_seconds();
  for (int k = 0; k < repeats; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    last = hydro::solve(one, interruptible_run(), quiet);
    ms.push_back(1e3 * seconds_since(t0));
  }
  const double solve_cpu_ms = 1e3 * (process_cpu_seconds() - cpu0) / repeats;
  std::sort(ms.begin(), ms.end());
  const double solve_ms = ms[ms.size() / 2];
  // The same solve warm-started from its own solution (the cost of Newton alone, as in a scan).
  std::vector<double> warm;
  for (int k = 0; k < repeats; ++k) {
    RunControl c;
    c.previous = &last;
    const auto t0 = std::chrono::steady_clock::now();
    hydro::solve(one, c, quiet);
    warm.push_back(1e3 * seconds_since(t0));
  }
  std::sort(warm.begin(), warm.end());
  fmt::print("hydro bench (1 core)\n");
  fmt::print("  one steady solve, 200 cells, default scene (n = 2, f = 20 Hz, r(v), gravity):\n");
  fmt::print("    from scratch  {:8.2f} ms wall (median of {}), {:.2f} ms CPU (mean); {} Newton iterations, path {}\n",
             solve_ms, repeats, solve_cpu_ms, last.diagnostics.at("newton_iterations"), last.messages.at("solver_path"));
  fmt::print("    warm start    {:8.2f} ms (previous solution as the guess)\n", warm[warm.size() / 2]);
  out["solve_ms"] = solve_ms;
  out["solve_cpu_ms"] = solve_cpu_ms;
  out["solve_warm_ms"] = warm[warm.size() / 2];
  out["solve_newton_iterations"] = last.diagnostics.at("newton_iterations");

}

// One cycle-resolved periodic state from scratch (steady start, then the cycles), and warm-started
// from the 19 Hz state as along a scan's frequency sweep.
void bench_cycle_solve(const BenchOptions& options, nlohmann::json& out) {
  Progress quiet;
  const Scene cycle = default_scene({"hydro.cells=200", "hydro.model=cycle"}, own_section());
  std::vector<double> s;
  Result r;
  for (int k = 0; k < (options.quick ? 1 : 3); ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    r = hydro::solve(cycle, interruptible_run(), quiet);
    s.push_back(seconds_since(t0));
  }
  std::sort(s.begin(), s.end());
  fmt::print("  one cycle-resolved periodic state, 200 cells, same scene, from scratch:\n");
  fmt::print("    {:8.3f} s wall (median of {}); {} cycles, {} steps per cycle, path {}; P = {:.5g} N/m\n", s[s.size() / 2],
             s.size(), r.diagnostics.at("cycles"), r.diagnostics.at("steps_per_cycle"), r.messages.at("solver_path"),
             r.get("P").value);
  // Warm-started from the periodic state at 19 Hz, as along a scan's frequency sweep.
  std::vector<double> ws;
  Result w;
  const Result from19 = hydro::solve(default_scene({"hydro.cells=200", "hydro.model=cycle", "piston.frequency=19"}, own_section()),
                                     RunControl{}, quiet);
  RunControl warm;
  warm.previous = &from19;
  for (int k = 0; k < (options.quick ? 1 : 3); ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    w = hydro::solve(default_scene({"hydro.cells=200", "hydro.model=cycle"}, own_section()), warm, quiet);
    ws.push_back(seconds_since(t0));
  }
  std::sort(ws.begin(), ws.end());
  fmt::print("    {:8.3f} s wall warm-started from the 19 Hz periodic state (median of {}); {} cycles\n",
             ws[ws.size() / 2], ws.size(), w.diagnostics.at("cycles"));
  out["cycle_solve_s"] = s[s.size() / 2];
  out["cycle_warm_solve_s"] = ws[ws.size() / 2];
  out["cycle_warm_cycles"] = w.diagnostics.at("cycles");
  out["cycle_cycles"] = r.diagnostics.at("cycles");
  out["cycle_steps_per_cycle"] = r.diagnostics.at("steps_per_cycle");
}

// The theta(n) scan with continuation (each point from its neighbour's solution) with one model.
void bench_theta_scan(const BenchOptions& options, const std::string& model, const std::string& prefix,
                      nlohmann::json& out) {
  Progress quiet;
  std::vector<double> layers, freqs;
  if (options.quick) layers = {1.0, 3.0}, freqs = {10, 20, 30};
  else {
    for (double n = 0.5; n <= 6.0001; n += 0.5) layers.push_back(n);
    for (double f = 10; f <= 30.0001; f += 2) freqs.push_back(f);
  }
  const auto t0 = std::chrono::steady_clock::now();
  const double scan_cpu0 = process_cpu_seconds();
  int failures = 0;
  long newton = 0, cycles = 0;
  nlohmann::json rows = nlohmann::json::array();
  Result first_of_previous_n;
  bool have_first = false;
  fmt::print("  theta(n) scan, {} model, {} n x {} f = {} solves with continuation:\n", model, layers.size(),
             freqs.size(), layers.size() * freqs.size());
  fmt::print("    {:>5} {:>9} {:>9} {:>9} {:>9} {:>8}\n", "n", "theta_T", "theta_P", "theta_Nc", "theta_dI", "failed");
  for (double n : layers) {
    std::vector<double> V, T, P, Nc, dI;
    Result previous;
    bool have_previous = false;
    int failed_here = 0;
    for (double f : freqs) {
      RunControl control;
      if (have_previous) control.previous = &previous;
      else if (have_first) control.previous = &first_of_previous_n;
      Result r = hydro::solve(scan_scene(n, f, model), control, quiet);
      // Newton iterations of the steady solves (the cycle model's steady start included).
      const auto& d = r.diagnostics;
      newton += static_cast<long>(d.count("newton_iterations") ? d.at("newton_iterations")
                                                                : d.count("steady_newton_iterations")
                                                                      ? d.at("steady_newton_iterations")
                                                                      : 0.0);
      if (d.count("cycles")) cycles += static_cast<long>(d.at("cycles"));
      if (!r.complete) ++failures, ++failed_here;
      V.push_back(r.scene.piston_speed());
      T.push_back(r.get("T_bed").value);
      P.push_back(r.get("P").value);
      Nc.push_back(r.get("N_c").value);
      dI.push_back(r.get("dI").value);
      if (!have_previous) first_of_previous_n = r, have_first = true;
      previous = std::move(r);
      have_previous = true;
    }
    auto theta = [&](const std::vector<double>& X) {
      try {
        const auto fit = fit_power_law(V, X, 0.25);
        return fit.is_power_law ? fmt::format("{:9.3f}", fit.theta) : fmt::format("{:>9}", "(none)");
      } catch (const std::exception&) {
        return fmt::format("{:>9}", "-");
      }
    };
    fmt::print("    {:5.1f} {} {} {} {} {:8d}\n", n, theta(T), theta(P), theta(Nc), theta(dI), failed_here);
    rows.push_back({{"n", n}, {"V", V}, {"T_bed", T}, {"P", P}, {"N_c", Nc}, {"dI", dI}, {"failed", failed_here}});
  }
  const double scan_s = seconds_since(t0), scan_cpu_s = process_cpu_seconds() - scan_cpu0;
  fmt::print("    whole scan    {:8.3f} s wall, {:.3f} s CPU ({:.2f} ms per solve, {} Newton iterations, {} cycles in "
             "all, {} not converged)\n",
             scan_s, scan_cpu_s, 1e3 * scan_s / double(layers.size() * freqs.size()), newton, cycles, failures);
  out[prefix + "scan_s"] = scan_s;
  out[prefix + "scan_cpu_s"] = scan_cpu_s;
  out[prefix + "scan_points"] = layers.size() * freqs.size();
  out[prefix + "scan_failures"] = failures;
  out[prefix + "scan_newton_iterations"] = newton;
  out[prefix + "scan_cycles"] = cycles;
  out[prefix + "scan"] = rows;
}

}  // namespace

int run_hydro(const BenchOptions& options) {
  nlohmann::json out;
  bench_steady_solve(options, out);
  bench_cycle_solve(options, out);
  bench_theta_scan(options, "steady", "", out);
  bench_theta_scan(options, "cycle", "cycle_", out);
  out["quick"] = options.quick;
  // The figures are not independent rows: interrupted, they are all suspect and the JSON says so.
  if (compare::interrupt_requested()) out["interrupted"] = true;
  if (options.json) write_json_file(*options.json, out);
  if (compare::interrupt_requested()) {
    fmt::print(stderr, "vgas: interrupted: the figures above were cut short{}\n", options.json ? " (--json says \"interrupted\")" : "");
    return 1;
  }
  return 0;
}

}  // namespace vgas::bench
