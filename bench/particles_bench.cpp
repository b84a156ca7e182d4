// `vgas bench particles`: events and collisions per second of the event-driven engine on one core
// (issue 3, "Speed"): n = 1, 3, 6 at f = 20 Hz with r(v) and gravity; the N-scaling at n = 3 for
// L = 0.1 ... 12.8 m (N = 150 ... 19200); memory per disk; and the cost of each effect alone against the plainest scene.
// Collisions are disk-disk and disk-wall collisions; cell crossings and other bookkeeping events
// are counted separately. The paper's dense states (issue 17): n = 6 r(v), n = 3 r = 0.7, n = 10.
// The elastic gas (issue 17) in a square box at area fractions 0.05-0.7, N = 300 and 10^4, rated by
// pair collisions only (the walls' share printed apart), as other event-driven codes are compared.
// --neighbours sets [particles] neighbours for every row. Prints figures, never fails a build.
#include <fmt/core.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/bench.hpp"
#include "compare/interrupt.hpp"
#include "core/io/result_io.hpp"
#include "core/io/scene_io.hpp"
#include "particles/settings.hpp"
#include "particles/solve.hpp"

namespace vgas::bench {
namespace {

// A benchmark of one level reads its scenes with that level's section alone.
SceneSections own_section() { return {particles::settings_section()}; }

struct Row {
  std::string group, label;
  double layers = 0;
  int N = 0;
  double events_per_s = 0, collisions_per_s = 0, bytes_per_disk = 0, wall_s = 0, crossings_per_collision = 0;
  double pairs_per_s = 0, wall_share = 0, rebuilds_per_collision = 0, stale_per_collision = 0;
  bool lists = false;
  long long events = 0, collisions = 0, pairs = 0;
};

// The paper's box (docs/physics.md §1) with the given effects; `cycles` measured after `transient`.
std::string scene_text(double layers, double width, bool gravity, bool rv, bool rotation, bool profiles, int cycles,
                       int transient, double r = 0.95) {
  std::string t = fmt::format("[box]\nwidth = {}\ngap = 0.015\n[grains]\nlayers = {}\n[piston]\nfrequency = 20\n", width, layers);
  if (gravity) t += "[gravity]\ng = 9.8\n";
  t += rv ? "[restitution]\nlaw = \"velocity-dependent\"\n" : fmt::format("[restitution]\nlaw = \"constant\"\nr = {}\n", r);
  if (rotation) t += "[rotation]\ntangential = 0.5\ninertia = 0.5\n";
  t += fmt::format("[run]\ncycles = {}\ntransient = {}\nbatches = 2\n", cycles, transient);
  if (profiles) t += "[measure]\nprofiles = { bins = 60 }\n";
  return t;
}

// An elastic hard-disk gas of N disks at area fraction phi in a square box (periodic in x, the
// resting piston and the lid as walls in z): no gravity, disks spread over the box at the start;
// the state in which event-driven codes are usually compared.
std::string gas_text(double phi, int N, int cycles, int transient) {
  const double d = 0.002;
  const double L = std::sqrt(N * std::acos(-1.0) / 4 * d * d / phi);  // phi = N (pi d^2 / 4) / L^2
  const double layers = N * d / L, bed = layers * d;                   // N = n L / d; h = h0 + gap = L
  return fmt::format("[box]\nwidth = {}\ngap = {}\n[grains]\nlayers = {}\n[piston]\nfrequency = 20\nstroke = 0\n"
                     "[restitution]\nlaw = \"constant\"\nr = 1\n[initial]\nregion = \"box\"\n"
                     "[run]\ncycles = {}\ntransient = {}\nbatches = 2\n",
                     L, L - bed, layers, cycles, transient);
}

std::string neighbours_ = "auto";  // set by run_particles from --neighbours

Row measure_text(const std::string& group, const std::string& label, double layers, const std::string& text) {
  const Scene s = parse_scene(text + "[particles]\nneighbours = \"" + neighbours_ + "\"\n", "bench", {}, own_section());
  Progress quiet;
  const Result r = particles::solve(s, interruptible_run(), quiet);
  Row row;
  row.group = group;
  row.label = label;
  row.layers = layers;
  row.N = s.disk_count();
  row.wall_s = r.cost.wall_s;
  row.events = r.cost.events;
  row.collisions = static_cast<long long>(r.diagnostics.at("collisions"));
  // Rates per second of the run's own CPU time (one core): fair on a machine shared with other jobs.
  row.events_per_s = r.diagnostics.at("events_per_cpu_s");
  row.collisions_per_s = r.diagnostics.at("collisions_per_cpu_s");
  row.wall_s = r.diagnostics.at("cpu_s");
  row.bytes_per_disk = r.diagnostics.at("bytes_per_disk");
  const double per = std::max(1.0, r.diagnostics.at("collisions"));
  row.crossings_per_collision = r.diagnostics.at("events_cell_crossing") / per;
  row.lists = r.diagnostics.count("neighbour_lists") && r.diagnostics.at("neighbour_lists") > 0;
  row.rebuilds_per_collision = r.diagnostics.count("events_list_rebuild") ? r.diagnostics.at("events_list_rebuild") / per : 0.0;
  row.stale_per_collision = r.diagnostics.at("events_stale") / per;
  row.pairs = static_cast<long long>(r.diagnostics.at("events_pair"));
  row.pairs_per_s = row.wall_s > 0 ? row.pairs / row.wall_s : 0.0;
  row.wall_share = 1.0 - row.pairs / per;
  if (!r.complete) row.label += " (" + r.messages.at("stopped").substr(0, 40) + ")";
  return row;
}

Row measure(const std::string& group, const std::string& label, double layers, double width, bool gravity, bool rv,
            bool rotation, bool profiles, int cycles, int transient, double r = 0.95) {
  return measure_text(group, label, layers, scene_text(layers, width, gravity, rv, rotation, profiles, cycles, transient, r));
}

void print(const Row& r) {
  const std::string structure = r.lists ? fmt::format("lists {:>4.2f} rebuilds", r.rebuilds_per_collision)
                                        : fmt::format("cells {:>4.2f} crossings", r.crossings_per_collision);
  if (r.group == "gas") {
    fmt::print("  {:<16} N = {:<5d} {:>9.3g} pair collisions/s {:>6.0f} ns/pair (walls {:>4.1f}% of collisions apart) "
               "{}/collision {:>4.2f} stale {:>4.0f} B/disk ({:.2f} s CPU, {} pairs)\n",
               r.label, r.N, r.pairs_per_s, 1e9 / std::max(r.pairs_per_s, 1.0), 100 * r.wall_share, structure,
               r.stale_per_collision, r.bytes_per_disk, r.wall_s, r.pairs);
  } else {
    fmt::print("  {:<16} n = {:<3g} N = {:<5d} {:>9.3g} events/s {:>9.3g} collisions/s {:>6.0f} ns/collision "
               "{}/collision {:>4.0f} B/disk ({:.2f} s CPU, {} collisions)\n",
               r.label, r.layers, r.N, r.events_per_s, r.collisions_per_s, 1e9 / std::max(r.collisions_per_s, 1.0),
               structure, r.bytes_per_disk, r.wall_s, r.collisions);
  }
  std::fflush(stdout);
}

}  // namespace

int run_particles(const BenchOptions& options) {
  const bool quick = options.quick;
  neighbours_ = options.neighbours;
  auto wanted = [&options](const char* g) {
    return options.groups.empty() || std::find(options.groups.begin(), options.groups.end(), g) != options.groups.end();
  };
  std::vector<Row> rows;
  auto add = [&rows](Row r) {
    if (compare::interrupt_requested()) return;  // cut short: dropped
    print(r);
    rows.push_back(std::move(r));
  };
  const int cyc = quick ? 4 : 150, tr = quick ? 2 : 20;
  fmt::print("vgas bench particles: one core (rates per CPU second of the run), f = 20 Hz, A = 25 mm, h - h0 = 15 mm, "
             "d = 2 mm, neighbours = {}{}\n",
             options.neighbours, quick ? " (quick)" : "");
  if (wanted("layers")) {
  fmt::print("layers, r(v) and gravity, L = 0.2 m:\n");
  for (double n : {1.0, 3.0, 6.0}) add(measure("layers", "r(v), gravity", n, 0.2, true, true, false, false, cyc, tr));
  }
  if (wanted("dense")) {
    fmt::print("the paper's dense states, gravity, L = 0.2 m (n = 6 r(v) is the last layers row):\n");
    // Fig. 3b's cluster at the lid (f = 30 Hz, TC against inelastic collapse, as data/scenes/fig3b.toml).
    std::string fig3b = scene_text(3.0, 0.2, true, false, false, false, cyc, tr, 0.7) + "[tc]\ntime = 1e-5\n";
    fig3b.replace(fig3b.find("frequency = 20"), 14, "frequency = 30");
    add(measure_text("dense", "r = 0.7, 30 Hz, TC", 3.0, fig3b));
    add(measure("dense", "r(v), gravity", 10.0, 0.2, true, true, false, false, quick ? cyc : cyc / 2, tr));
  }
  if (wanted("scaling")) {
  fmt::print("N-scaling at n = 3 (r(v), gravity):\n");
  std::vector<double> widths{0.1, 0.2, 0.4, 0.8, 1.6, 3.2, 6.4, 12.8};
  if (quick) widths = {0.1, 0.4, 1.6};
  for (double L : widths) {
    // About the same number of measured collisions per row, after the same transient, so that every
    // width is measured in the same steady state (same crossings per collision).
    const int scale = std::max(1, static_cast<int>(L / 0.2));
    const int floor_cycles = quick ? 2 : 5;
    add(measure("scaling", fmt::format("L = {:g} m", L), 3.0, L, true, true, false, false,
                std::max(floor_cycles, cyc / scale), tr));
  }
  }
  if (wanted("effects")) {
  fmt::print("effects one at a time at n = 3, L = 0.2 m, against the plainest scene (no gravity, r = 0.95, smooth, no profiles):\n");
  add(measure("effects", "plainest", 3.0, 0.2, false, false, false, false, cyc, tr));
  add(measure("effects", "+ gravity", 3.0, 0.2, true, false, false, false, cyc, tr));
  add(measure("effects", "+ rotation", 3.0, 0.2, false, false, true, false, cyc, tr));
  add(measure("effects", "+ r(v)", 3.0, 0.2, false, true, false, false, cyc, tr));
  add(measure("effects", "+ profiles", 3.0, 0.2, false, false, false, true, cyc, tr));
  }
  if (wanted("gas")) {
    fmt::print("elastic gas in a square box (r = 1, piston at rest, no gravity, speeds ~0.1 m/s) by area fraction:\n");
    for (int N : {300, 10000})
      for (double phi : {0.05, 0.2, 0.4, 0.6, 0.7}) {
        // About 1e5 (phi = 0.05) to 1e6 (0.6) pair collisions per row at either N: rates grow with phi.
        const int cycles = quick ? 4 : std::max(4, static_cast<int>(60 / phi * 300 / N));
        add(measure_text("gas", fmt::format("phi = {:g}", phi), 0.0, gas_text(phi, N, cycles, quick ? 2 : std::max(1, cycles / 10))));
      }
  }
  if (options.json) {
    nlohmann::json j = nlohmann::json::array();
    for (const Row& r : rows)
      j.push_back({{"group", r.group}, {"label", r.label}, {"layers", r.layers}, {"N", r.N},
                   {"events_per_s", r.events_per_s}, {"collisions_per_s", r.collisions_per_s},
                   {"bytes_per_disk", r.bytes_per_disk}, {"crossings_per_collision", r.crossings_per_collision},
                   {"cpu_s", r.wall_s}, {"events", r.events}, {"collisions", r.collisions}, {"pairs", r.pairs},
                   {"pair_collisions_per_s", r.pairs_per_s}, {"wall_share", r.wall_share},
                   {"neighbour_lists", r.lists}, {"rebuilds_per_collision", r.rebuilds_per_collision},
                   {"stale_per_collision", r.stale_per_collision}});
    write_json_file(*options.json, j);
    fmt::print("rows written to {}\n", *options.json);
  }
  if (compare::interrupt_requested()) {
    fmt::print(stderr, "vgas: interrupted: the {} rows finished are above{}\n", rows.size(), options.json ? " and in --json" : "");
    return 1;
  }
  return 0;
}

}  // namespace vgas::bench
