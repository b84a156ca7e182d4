// The particle engine's machinery: the event tree, the cell grid, the collision rules, the start,
// and the whole engine against an O(N^2) brute-force event-driven oracle (OpenMM-style: one test
// body, a simple independent implementation as the reference).
#include <catch2/catch.hpp>
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <tuple>

#include "core/io/scene_io.hpp"
#include "core/model/collision_maps.hpp"
#include "core/model/flight.hpp"
#include "core/model/restitution_laws.hpp"
#include "particles/cell_grid.hpp"
#include "particles/engine.hpp"
#include "particles/event_tree.hpp"
#include "particles/initial_state.hpp"
#include "particles/solve.hpp"
#include "tests/support/level_sections.hpp"
#include "tests/support/rising_ceiling.hpp"

using namespace vgas;
using namespace vgas::particles;

TEST_CASE("event tree: the root is always the earliest leaf", "[particles][unit]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (int n : {1, 2, 3, 7, 64, 1000}) {
    EventTree tree(n);
    std::vector<double> t(n, std::numeric_limits<double>::infinity());
    for (int k = 0; k < 5000; ++k) {
      const int i = static_cast<int>(rng() % n);
      t[i] = u(rng) < 0.1 ? std::numeric_limits<double>::infinity() : u(rng);
      tree.set(i, t[i]);
      const auto it = std::min_element(t.begin(), t.end());
      REQUIRE(tree.top_time() == *it);
      REQUIRE(t[tree.top()] == *it);
    }
  }
}

TEST_CASE("cell grid: insertion, removal and iteration", "[particles][unit]") {
  CellGrid grid(0.02, -0.01, 0.03, 0.002, 50);
  CHECK(grid.columns() == 10);
  CHECK(grid.rows() == 20);
  CHECK(grid.cell_width() >= 0.002);
  CHECK(grid.cell_height() >= 0.002);
  std::vector<int> cell_of(50);
  for (int i = 0; i < 50; ++i) grid.insert(i, cell_of[i] = i % 7);
  for (int i = 0; i < 50; i += 3) grid.remove(i), grid.insert(i, cell_of[i] = 9);
  for (int c = 0; c < 10; ++c) {
    std::vector<int> listed;
    for (int j = grid.first(c); j >= 0; j = grid.next(j)) listed.push_back(j);
    std::vector<int> expected;
    for (int i = 0; i < 50; ++i)
      if (cell_of[i] == c) expected.push_back(i);
    std::sort(listed.begin(), listed.end());
    CHECK(listed == expected);
  }
}

TEST_CASE("cell size: one diameter in dense boxes, larger in dilute ones, never below d or above 3 d", "[particles][unit]") {
  const double d = 0.002;
  CHECK(cell_size_for(d, 0.1) == d);
  CHECK(cell_size_for(d, 0.5) == d);
  CHECK(cell_size_for(d, 0.025) == Approx(2 * d).epsilon(1e-14));
  CHECK(cell_size_for(d, 0.001) == 3 * d);
  CHECK(cell_size_for(d, 0.0) == 3 * d);
  double previous = 3 * d;
  for (double phi = 0.005; phi < 0.9; phi *= 1.1) {  // monotone: denser boxes never get larger cells
    const double size = cell_size_for(d, phi);
    CHECK(size >= d);
    CHECK(size <= previous);
    previous = size;
  }
  CellGrid grid(0.2, -0.0125, 0.03, cell_size_for(d, 0.014), 50);
  CHECK(grid.cell_width() >= cell_size_for(d, 0.014));
  CHECK(grid.cell_height() >= cell_size_for(d, 0.014));
}

TEST_CASE("collision rules: momentum, restitution and energy (docs/physics.md §2)", "[particles][unit]") {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0, 1);
  for (int k = 0; k < 200; ++k) {
    const double phi = g(rng);
    const double nx = std::cos(phi), nz = std::sin(phi);
    Motion a{g(rng), g(rng), 10 * g(rng)}, b{g(rng), g(rng), 10 * g(rng)};
    double gn = (a.vx - b.vx) * nx + (a.vz - b.vz) * nz;
    if (gn >= 0) std::swap(a, b), gn = -gn;
    const Motion a0 = a, b0 = b;
    const double r = 0.7;
    collide_disks<false>(a, b, nx, nz, gn, r, RoughParams{}, true);
    CHECK(a.vx + b.vx == Approx(a0.vx + b0.vx).margin(1e-12));
    CHECK(a.vz + b.vz == Approx(a0.vz + b0.vz).margin(1e-12));
    const double gn_after = (a.vx - b.vx) * nx + (a.vz - b.vz) * nz;
    CHECK(gn_after == Approx(-r * gn).margin(1e-12));
    const double e0 = 0.5 * (a0.vx * a0.vx + a0.vz * a0.vz + b0.vx * b0.vx + b0.vz * b0.vz);
    const double e1 = 0.5 * (a.vx * a.vx + a.vz * a.vz + b.vx * b.vx + b.vz * b.vz);
    CHECK(e0 - e1 == Approx(0.25 * (1 - r * r) * gn * gn).margin(1e-12));  // per unit mass

    // Rough, r = 1, r_t = +1: the contact velocity is reversed and the energy (with spin) kept.
    const RoughParams rp{1.0, 0.5, 0.001};
    Motion c = a0, e = b0;
    collide_disks<true>(c, e, nx, nz, gn, 1.0, rp, true);
    const double tx = -nz, tz = nx;
    const double gt0 = (a0.vx - b0.vx) * tx + (a0.vz - b0.vz) * tz - rp.radius * (a0.spin + b0.spin);
    const double gt1 = (c.vx - e.vx) * tx + (c.vz - e.vz) * tz - rp.radius * (c.spin + e.spin);
    CHECK(gt1 == Approx(-gt0).margin(1e-9));
    const double I = rp.q * rp.radius * rp.radius;
    const double E0 = e0 + 0.5 * I * (a0.spin * a0.spin + b0.spin * b0.spin);
    const double E1 = 0.5 * (c.vx * c.vx + c.vz * c.vz + e.vx * e.vx + e.vz * e.vz) + 0.5 * I * (c.spin * c.spin + e.spin * e.spin);
    CHECK(E1 == Approx(E0).epsilon(1e-12));

    // Wall: v_n' = u - r (v_n - u).
    Motion w{a0.vx, -std::abs(a0.vz) - 1.0, 0.0};
    const double vz0 = w.vz, uw = 0.3;
    collide_wall<false>(w, +1.0, uw, r, RoughParams{}, true);
    CHECK(w.vz == Approx(uw - r * (vz0 - uw)));
    CHECK(w.vx == a0.vx);
  }
}

TEST_CASE("initial state: no overlap, inside the box, zero x-momentum, reproducible", "[particles][unit]") {
  for (const char* region : {"bed", "box"}) {
    const Scene s = default_scene({std::string("initial.region=") + region, "grains.layers=4"}, vgas_test::particles_only());
    std::mt19937_64 rng(1), rng2(1);
    const InitialDisks a = initial_disks(s, rng), b = initial_disks(s, rng2);
    const int N = s.disk_count();
    REQUIRE(static_cast<int>(a.x.size()) == N);
    CHECK(a.x == b.x);
    CHECK(a.vz == b.vz);
    const double d = s.grains.diameter, L = s.box.width;
    double px = 0, worst = 1e9;
    for (int i = 0; i < N; ++i) {
      px += a.vx[i];
      CHECK(a.z[i] >= -0.5 * s.piston.stroke + 0.5 * d);
      CHECK(a.z[i] <= s.lid_height() - 0.5 * d);
      for (int j = i + 1; j < N; ++j) {
        double dx = a.x[i] - a.x[j];
        dx -= L * std::round(dx / L);
        worst = std::min(worst, std::hypot(dx, a.z[i] - a.z[j]));
      }
    }
    CHECK(worst > d);
    CHECK(std::abs(px) < 1e-12);
  }
}

namespace {
// The oracle: all pairs and all periodic images, walls solved with the core contact solvers (and a
// test-only third wall, if given, with its own); straight or parabolic flights, constant r.
// Advances the disks to time t_end.
template <class Ceiling = vgas_test::RisingCeiling>
struct Oracle {
  double L, d, g, z_lid, r_disk, r_wall;
  ParabolicPiston piston;
  std::vector<double> t, x, z, vx, vz;
  std::optional<Ceiling> ceiling = std::nullopt;
  long ceiling_hits = 0;
  int N() const { return static_cast<int>(x.size()); }
  void bring(int i, double now) {
    const double tau = now - t[i];
    x[i] += vx[i] * tau;
    z[i] += vz[i] * tau - 0.5 * g * tau * tau;
    vz[i] -= g * tau;
    t[i] = now;
  }
  void run(double t_end) {
    double now = 0;
    for (;;) {
      double best = t_end;
      int kind = 0, bi = -1, bj = -1;
      for (int i = 0; i < N(); ++i) bring(i, now);
      for (int i = 0; i < N(); ++i) {
        const Flight f{now, z[i], vz[i], g};
        const double tp = next_piston_contact(f, 0.5 * d, piston, best);
        if (tp < best) best = tp, kind = 1, bi = i;
        const double tl = next_lid_contact(f, 0.5 * d, z_lid, best);
        if (tl < best) best = tl, kind = 2, bi = i;
        const double tc = ceiling ? ceiling->contact(f, 0.5 * d, best) : no_contact;
        if (tc < best) best = tc, kind = 4, bi = i;
        for (int j = i + 1; j < N(); ++j)
          for (double shift : {-L, 0.0, L}) {
            const double rx = x[i] - x[j] + shift, rz = z[i] - z[j];
            const double wx = vx[i] - vx[j], wz = vz[i] - vz[j];
            const double tau = first_closing_root(rx * rx + rz * rz - d * d, 2 * (rx * wx + rz * wz), wx * wx + wz * wz,
                                                  best - now, 2e-10 * d * d);
            if (now + tau < best) best = now + tau, kind = 3, bi = i, bj = j;
          }
      }
      if (kind == 0) {
        for (int i = 0; i < N(); ++i) bring(i, t_end);
        return;
      }
      now = best;
      bring(bi, now);
      if (kind == 1) {
        const double u = piston.velocity(now);
        vz[bi] = u - r_wall * (vz[bi] - u);
      } else if (kind == 2) {
        vz[bi] = -r_wall * vz[bi];
      } else if (kind == 4) {
        const double u = ceiling->velocity(now);
        vz[bi] = u - r_wall * (vz[bi] - u);
        ++ceiling_hits;
      } else {
        bring(bj, now);
        double rx = x[bi] - x[bj];
        rx -= L * std::round(rx / L);
        const double rz = z[bi] - z[bj], dist = std::hypot(rx, rz), nx = rx / dist, nz = rz / dist;
        const double gn = (vx[bi] - vx[bj]) * nx + (vz[bi] - vz[bj]) * nz;
        const double j = -0.5 * (1 + r_disk) * gn;
        vx[bi] += j * nx, vz[bi] += j * nz, vx[bj] -= j * nx, vz[bj] -= j * nz;
      }
    }
  }
};

// A bed on a vibrating piston, with gravity or without: pair, piston and lid collisions and many
// cell crossings.
Scene oracle_bed(const char* width, const char* layers, double r_const, bool gravity, const char* structure) {
  const std::string text = std::string(R"(
[box]
width = )") + width + R"(
height = 0.016
[grains]
layers = )" + layers + R"(
[piston]
stroke = 0.004
frequency = 40
[restitution]
law = "constant"
r = )" + fmt::format("{}", r_const) + R"(
[run]
cycles = 1
transient = 0
batches = 1
[measure]
snapshots = { phase = 0.3, count = 1 }
)" + std::string(gravity ? "[gravity]\ng = 9.8\n" : "");
  return parse_scene(text, "oracle", {"run.batches=2", "run.cycles=2", std::string("particles.neighbours=") + structure}, vgas_test::particles_only());
}

// The oracle from the scene's initial disks (the engine's, from the same seed).
template <class Ceiling = vgas_test::RisingCeiling>
Oracle<Ceiling> oracle_for(const Scene& s, double r_const) {
  std::mt19937_64 rng(s.run.seed);
  const InitialDisks start = initial_disks(s, rng);
  return Oracle<Ceiling>{s.box.width, s.grains.diameter, s.gravity_g(), s.lid_height(), r_const, r_const,
                         ParabolicPiston{s.piston.stroke, s.piston.frequency}, std::vector<double>(start.x.size(), 0.0),
                         start.x, start.z, start.vx, start.vz};
}

// The largest difference of a disk's position between the oracle and the engine's snapshot (m).
template <class O>
double largest_difference(const O& o, const Snapshot& snap) {
  double worst = 0;
  for (int i = 0; i < o.N(); ++i) {
    double dx = o.x[i] - snap.x[i];
    dx -= o.L * std::round(dx / o.L);
    worst = std::max({worst, std::abs(dx), std::abs(o.z[i] - snap.z[i])});
  }
  return worst;
}

// The engine with `structure` ("cells" or "lists") against the oracle in four vibrated boxes.
void follow_oracle_in_beds(const char* structure) {
  // 10 columns; 3 (both periodic images are neighbours); dilute boxes with cells of 1.5 d and 1.9 d,
  // elastic there: with r = 0.8 a sparse bed collapses into a cluster (1216 collisions of 15 disks
  // in two cycles), which the oracle, without the engine's rebound floor, did not finish in minutes.
  const std::tuple<const char*, const char*, double> boxes[] = {
      {"0.02", "2", 0.8}, {"0.007", "2", 0.8}, {"0.06", "0.5", 1.0}, {"0.1", "0.3", 1.0}};
  for (const auto& [width, layers, r_const] : boxes)
  for (const bool gravity : {false, true}) {
    const Scene s = oracle_bed(width, layers, r_const, gravity, structure);
    Progress quiet;
    const Result r = particles::solve(s, RunControl{}, quiet);
    REQUIRE(r.snapshots.size() == 1);
    const Snapshot& snap = r.snapshots[0];
    Oracle o = oracle_for(s, r_const);
    o.run(snap.time);
    const double worst = largest_difference(o, snap);
    INFO("width " << width << ", layers " << layers << " (cells " << cell_size_for(s.grains.diameter, s.area_fraction()) / s.grains.diameter
                  << " d), gravity: " << (gravity ? "on" : "off") << ", neighbours " << structure << ", collisions " << r.diagnostics.at("collisions")
                     << ", largest position difference " << worst << " m at t = " << snap.time);
    CHECK(r.diagnostics.at("collisions") > 50);
    CHECK(r.diagnostics.at("neighbour_lists") == (std::string(structure) == "lists" ? 1 : 0));
    CHECK(worst < 1e-9);
  }
}

// The same in a dilute gas under gravity, where lists are rebuilt at every flight.
void follow_oracle_in_dilute_gas(const char* structure) {
  // The equilibrium test's gas (200 disks, L = 2 m, mean free path ~70 d) for 0.15 s: about one
  // collision per disk, few enough that round-off has not grown beyond 1e-9 m.
  const std::string text = R"(
[box]
width = 2.0
height = 0.08
[grains]
layers = 0.2
[piston]
stroke = 0
frequency = 1
[gravity]
g = 9.8
[restitution]
law = "constant"
r = 1
[initial]
region = "box"
speed = 0.5
[run]
cycles = 2
transient = 0
batches = 2
[measure]
snapshots = { phase = 0.15, count = 2 }  # the first at t = 0.15 s
)";
  {
    const Scene s = parse_scene(text, "oracle", {std::string("particles.neighbours=") + structure}, vgas_test::particles_only());
    Progress quiet;
    const Result r = particles::solve(s, RunControl{}, quiet);
    REQUIRE(r.snapshots.size() == 2);
    const Snapshot& snap = r.snapshots[0];
    Oracle o = oracle_for(s, 1.0);
    o.run(snap.time);
    const double worst = largest_difference(o, snap);
    INFO(structure << ": largest position difference " << worst << " m at t = " << snap.time);
    CHECK(r.diagnostics.at("neighbour_lists") == (std::string(structure) == "lists" ? 1 : 0));
    CHECK(worst < 1e-9);
  }
}
}  // namespace

TEST_CASE("the engine follows the brute-force oracle disk by disk", "[particles][unit]") { follow_oracle_in_beds("cells"); }

TEST_CASE("the engine follows the oracle in a dilute gas under gravity", "[particles][unit]") {
  follow_oracle_in_dilute_gas("cells");
}

// [lists]: the list engines, built only with VGAS_NEIGHBOUR_LISTS=ON (else listed by ctest as not run).
TEST_CASE("the engine with neighbour lists follows the brute-force oracle disk by disk", "[particles][unit][lists]") {
  follow_oracle_in_beds("lists");
}

TEST_CASE("the engine with neighbour lists follows the oracle in a dilute gas under gravity, where lists are rebuilt "
          "at every flight",
          "[particles][unit][lists]") {
  follow_oracle_in_dilute_gas("lists");
}

namespace {
// A third wall, known to this test only (tests/support/rising_ceiling.hpp), through the engine: a
// ceiling that starts at 60% of the lid's height, above the bed, and rises at 0.1 m/s, so that it
// stays below the lid over the two cycles. It has no engine policy of its own, so the engine drives
// it through the default one (particles/engine_wall.hpp): every disk predicts it.
struct OpeningCeiling : vgas_test::RisingCeiling {
  static OpeningCeiling for_scene(const Scene& s) { return {{{0.6 * s.lid_height()}, 0.1}}; }
};
// The registration: the box's walls and the test's, in one tuple.
using BoxWithCeiling = std::tuple<walls::Lid, walls::Piston, OpeningCeiling>;

template <class Flight>
Result run_with_ceiling(const Scene& s) {
  using E = Effects<Flight, false, false, ConstantRestitution, BuiltinLaws, false, BoxWithCeiling>;
  Progress quiet;
  const RunControl control{};
  return Engine<E>(s, control, quiet).run();
}
}  // namespace

TEST_CASE("a test-only third wall runs through the engine: disk by disk as the oracle with that wall",
          "[particles][unit]") {
  for (const bool gravity : {false, true}) {
    const Scene s = oracle_bed("0.02", "2", 0.8, gravity, "cells");
    const OpeningCeiling ceiling = OpeningCeiling::for_scene(s);
    std::mt19937_64 rng(s.run.seed);
    const InitialDisks start = initial_disks(s, rng);
    REQUIRE(*std::max_element(start.z.begin(), start.z.end()) < ceiling.touching_centre(0.0, 0.5 * s.grains.diameter));
    const Result r = gravity ? run_with_ceiling<GravityFlight>(s) : run_with_ceiling<StraightFlight>(s);
    REQUIRE(r.complete);
    REQUIRE(r.snapshots.size() == 1);
    const Snapshot& snap = r.snapshots[0];
    // Below the ceiling at the snapshot, whose surface is then under the lid's.
    REQUIRE(ceiling.position(snap.time) < s.lid_height());
    for (double z : snap.z) CHECK(z <= ceiling.touching_centre(snap.time, 0.5 * s.grains.diameter) + 1e-12);
    Oracle<OpeningCeiling> o = oracle_for<OpeningCeiling>(s, 0.8);
    o.ceiling = ceiling;
    o.run(snap.time);
    const double worst = largest_difference(o, snap);
    INFO("gravity: " << (gravity ? "on" : "off") << ", ceiling contacts before t = " << snap.time << ": " << o.ceiling_hits
                     << " (the engine's run: " << r.diagnostics.at("events_lid") << " lid and ceiling contacts), largest position difference " << worst << " m");
    CHECK(o.ceiling_hits >= 10);
    CHECK(r.diagnostics.at("events_lid") >= o.ceiling_hits);
    CHECK(worst < 1e-9);
  }
}
