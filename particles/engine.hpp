#pragma once
// The event-driven hard-disk engine (docs/physics.md §1-3; design in docs/particles.md).
//
// One template instantiation per combination of effects (flight policy, smooth/rough, TC on/off,
// the disk restitution law), chosen once per run in engine_dispatch.cpp: the hot loop never
// branches on scene options. The wall law is the one exception, visited at each wall contact.
//
// Machinery: one pending event per disk in a tournament tree; each disk keeps its state at its own
// last event time (lazy update) and an invalidation counter bumped whenever its trajectory
// changes; a pair event stores the partner's counter and is discarded when it no longer matches.
// A disk's plan holds its earliest "hit" (pair or wall contact) and, separately, its next cell
// crossing, so a crossing only searches the newly adjacent cells. The walls are a tuple of engine
// walls (particles/engine_wall.hpp) built from E::walls (walls::BoxWalls): a hit names the wall by its
// place there, and the prediction and the dispatch run over the tuple at compile time. Which disks
// predict a wall is its `reach`: only disks in rows the piston can reach predict piston contacts (up
// to their next crossing, which bounds the search over the piston's constant-acceleration segments);
// only disks in the top row predict lid contacts.
// With neighbour lists (E::lists, docs/particles.md "Neighbour structures") the crossing is the exit
// from the disk's displacement shell instead: it rebuilds the disk's list and searches only the
// disks new to it; pair predictions run over the list instead of the 3 x 3 cells.
//
// The parts (docs/architecture.md, "The particle engine: its parts"): the hot state and the event machinery
// live here (prediction, processing) and in engine_lists.hpp, the run loop in engine_run.hpp. The
// event counters (event_counters.hpp), the energy and momentum bookkeeping (bookkeeping.hpp), the
// measurement operations (samplers.hpp), the invariant checks (invariants.hpp) and the Result
// assembly (result_assembly.hpp) are plain data and non-template code, compiled once: the engine
// hands them every disk brought to one time (disks_at), the only thing they need from the flight.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <tuple>
#include <utility>
#include <vector>

#include <fmt/core.h>

#include "core/model/collision_maps.hpp"
#include "core/model/flight.hpp"
#include "core/model/law_list.hpp"
#include "core/run/cycle_ledger.hpp"
#include "core/run/solver.hpp"
#include "core/run/walls.hpp"
#include "core/scene/errors.hpp"
#include "particles/bookkeeping.hpp"
#include "particles/cell_grid.hpp"
#include "particles/disk_state.hpp"
#include "particles/engine_wall.hpp"
#include "particles/event_counters.hpp"
#include "particles/event_tree.hpp"
#include "particles/flight_policy.hpp"
#include "particles/initial_state.hpp"
#include "particles/lid_wall.hpp"
#include "particles/neighbour_lists.hpp"
#include "particles/piston_wall.hpp"
#include "core/run/run_clock.hpp"
#include "core/run/run_cycles.hpp"
#include "core/run/run_schedule.hpp"
#include "particles/samplers.hpp"
#include "particles/zeno_guard.hpp"

// Event tracing for debugging (compiled out unless VGAS_PARTICLES_TRACE is defined).
#ifdef VGAS_PARTICLES_TRACE
#include <cstdio>
#define VGAS_TRACE(...) std::fprintf(stderr, __VA_ARGS__)
#else
#define VGAS_TRACE(...) ((void)0)
#endif

namespace vgas::particles {

// The disk law is a compile-time type (r(v) inlined in the pair collision, the hottest path); the
// wall law is any law of the list `Laws`, held as its std::variant and visited at each wall contact
// (core/model/law_list.hpp `restitution`, as DSMC's wall streamer does): one jump per wall collision, and
// the instantiations grow with the number of laws, not with its square (docs/particles.md,
// "Compile-time effects", with the measurement). The walls are core's (walls::BoxWalls; a test
// passes a tuple of its own, which holds the box's piston and lid and may add walls).
template <class FlightT, bool Rough, bool Tc, class DiskLaw, class Laws, bool Lists = false,
          class Walls = walls::BoxWalls>
struct Effects {
  using Flight = FlightT;
  static constexpr bool rough = Rough;
  static constexpr bool tc = Tc;
  static constexpr bool lists = Lists;  // neighbour lists with a displacement shell instead of cells
  using disk_law = DiskLaw;
  using laws = Laws;  // the wall law is one of these, chosen at run time
  using walls = Walls;
};

template <class E>
class Engine {
  using Flight = typename E::Flight;
  static constexpr bool kRough = E::rough;
  static constexpr bool kTc = E::tc;
  static constexpr bool kLists = E::lists;
  static constexpr double inf = std::numeric_limits<double>::infinity();
  using Walls = engine_walls_t<typename E::walls>;  // particles/engine_wall.hpp

 public:
  Engine(const Scene& scene, const RunControl& control, Progress& progress);
  Result run();

 private:
  // ---- state (Disk and Anchor: particles/disk_state.hpp) ----
  // A hit is a pair, none, or the wall at place k of Walls (hit_wall + k).
  enum Hit : std::int8_t { hit_none, hit_pair, hit_wall };
  static constexpr Hit wall_hit(std::size_t k) { return static_cast<Hit>(hit_wall + k); }
  static constexpr auto wall_places = std::make_index_sequence<std::tuple_size_v<Walls>>{};
  enum Cross : std::int8_t { cross_none, cross_right, cross_left, cross_up, cross_down, cross_recheck, cross_shell };
  struct Plan {
    double t_hit = inf, t_cross = inf;
    std::int32_t partner = -1;
    std::uint32_t partner_counter = 0;
    Hit hit = hit_none;
    Cross cross = cross_none;
  };

  // ---- kinematics ----
  double x_at(const Disk& a, double t) const { return a.x + a.vx * (t - a.t); }
  double z_at(const Disk& a, double t) const { return flight_.height(a.z, a.vz, t - a.t); }
  double vz_at(const Disk& a, double t) const { return flight_.vertical_speed(a.vz, t - a.t); }
  void bring_to(Disk& a, double t) {
    a.x = x_at(a, t);
    a.z = z_at(a, t);
    a.vz = vz_at(a, t);
    a.t = t;
  }
  // The box's piston and lid: the grid, the rows, the samplers and the guard are built on them.
  const PistonWall& piston() const { return std::get<PistonWall>(walls_); }
  const LidWall& lid() const { return std::get<LidWall>(walls_); }
  double piston_z(double t) const { return piston().position(t); }
  // A disk's position and vertical speed now, computed once per prediction and shared by its parts.
  struct Here {
    double x, z, vz;
  };
  Here here(const Disk& a) const {
    const double ta = now_ - a.t;
    return {a.x + a.vx * ta, flight_.height(a.z, a.vz, ta), flight_.vertical_speed(a.vz, ta)};
  }

  // ---- prediction ----
  void predict_full(int i);
  void search_cells(int i, const Here& h, int column_lo, int column_hi, int row_lo, int row_hi);
  void search_pair(int i, const Disk& a, double xa, double za, double vza, int j, double shift);
  void predict_crossing(int i, const Here& h);
  void predict_walls(int i, const Here& h);
  // The walls from the tuple's last to its first (the piston before the lid, the engine's order before
  // the tuple: 0.6% fewer instructions in `vgas bench particles --quick` than the other way), unrolled
  // at compile time (inlined: a call here measured 6% more instructions in the default scene).
  template <class Window, std::size_t... k>
  [[gnu::always_inline]] void predict_each_wall(int i, const Window& window, std::index_sequence<k...>) {
    (..., predict_wall(i, window, std::get<sizeof...(k) - 1 - k>(walls_), wall_hit(sizeof...(k) - 1 - k)));
  }
  template <class Window, class Wall>
  [[gnu::always_inline]] void predict_wall(int i, const Window& window, const Wall& wall, Hit hit) {
    if (!may_meet(i, wall)) return;
    const double t = wall.predict(window);
    Plan& p = plan_[i];
    if (t < p.t_hit) p.t_hit = t, p.hit = hit;
  }
  bool may_meet_piston(int i) const {
    if constexpr (kLists) return anchor_[i].near_piston;
    else return disk_[i].row < piston_rows_;
  }
  bool may_meet_lid(int i) const {
    if constexpr (kLists) return anchor_[i].near_lid;
    else return disk_[i].row == grid_.rows() - 1;
  }
  template <class Wall>
  bool may_meet(int i, const Wall&) const {
    if constexpr (Wall::reach == WallReach::piston_rows) return may_meet_piston(i);
    else if constexpr (Wall::reach == WallReach::top_row) return may_meet_lid(i);
    else return (void)i, true;
  }
  // A hit whose wall predicts only up to the disk's next crossing: dropped at the crossing (it could
  // only lie before it, so it has fired already) and predicted anew.
  static bool ends_at_crossing(Hit hit) {
    return [&]<std::size_t... k>(std::index_sequence<k...>) {
      return ((std::tuple_element_t<k, Walls>::bounded && hit == wall_hit(k)) || ...);
    }(wall_places);
  }
  // ---- neighbour lists ----
  void predict_shell_exit(int i, const Here& h);
  void search_list(int i, const Here& h, bool only_new);
  void place_anchor(int i, const Here& h);
  void gather(int i, bool both_ways);
  void rebuild(int i);
  void schedule(int i) { tree_.set(i, std::min(plan_[i].t_hit, plan_[i].t_cross)); }

  // ---- processing ----
  void process_next();
  void process_crossing(int i);
  void collide_pair(int i, int j);
  // A contact with a wall (one of Walls): the shared flow here, the wall's physics in its type.
  template <class Wall>
  void collide_with(int i, const Wall& wall);
  template <std::size_t... k>
  [[gnu::always_inline]] void collide_with_wall(int i, Hit hit, std::index_sequence<k...>) {
    ((hit == wall_hit(k) ? collide_with(i, std::get<k>(walls_)) : void()), ...);
  }
  bool elastic_by_tc(int i, int j) const;
  void count_collision(int i, bool at_wall);

  // ---- bookkeeping (what needs the flight; the rest is Bookkeeping, compiled once) ----
  void advance_sums(double t);
  void resync_sums();
  double stored_energy() const;
  double total_z_momentum() const;
  // ---- the run (engine_run.hpp) ----
  void place_start();  // the initial disks, their events and the running sums
  // Every 65536 events: the stopping rule's interruption and the bound on all events of a cycle.
  void poll(const RunCycles& cycles);
  void meet(const RunSchedule::Due& due, RunCycles& cycles);  // the timed operation due now
  void end_cycle(RunCycles& cycles);
  // The profile sample feeds the accumulator disk by disk (a warm path: samplers.hpp); `bed`: one of
  // T_bed's samples too.
  void sample_profiles(double t, bool bed);
  // The closure test's window boundaries and samples (core/run/closure_sampler.hpp), disk by disk.
  void sample_closure_boundary(double t, int window, bool measuring);
  void sample_closure(double t);
  // ---- the way out to the cold paths (samplers, checks, Result assembly) ----
  const DisksAt& disks_at(double t);  // every disk brought to t, into a reused buffer
  EngineConstants constants() const;
  static RoughParams rough_params(const Scene& scene, double radius);
  std::size_t bytes_per_disk() const;
  void stop(const std::string& why);
  Result finish();

  // ---- scene ----
  // References: an Engine lives inside one call of particles::solve (engine_entry.hpp), which holds
  // the scene and the run control for its whole life. (A copy of the Scene here measured 3-5%
  // slower at n = 3: it pushes the hot members apart.)
  const Scene& scene_;
  const RunControl& control_;
  Progress& progress_;
  int N_;
  double L_, d_, radius_, d2_, mass_;
  double period_;
  Flight flight_;
  Walls walls_;
  typename E::disk_law disk_law_;
  RoughParams rough_;
  double tc_time_ = 0;
  double contact_tol2_;  // squared-distance tolerance for "touching"
  double half_L_;

  // ---- engine state ----
  CellGrid grid_;
  std::vector<Disk> disk_;
  std::vector<Plan> plan_;
  std::vector<double> spin_;            // rough disks only
  std::vector<double> last_collision_;  // TC only
  EventTree tree_;
  int piston_rows_;  // rows [0, piston_rows_) can meet the piston
  double now_ = 0;
  // Lists only (empty with cells).
  NeighbourLists lists_;
  std::vector<Anchor> anchor_;
  std::vector<std::uint64_t> mark_;  // == stamp_: in the list before the current rebuild
  std::uint64_t stamp_ = 0;

  // ---- the other parts: the hot ones (counters, guard, the cycle's totals and running sums at the
  // start of Bookkeeping) where their members always were, the cold ones after ----
  EventCounters counts_;
  RunSchedule schedule_;
  ZenoGuard guard_;
  Bookkeeping book_;
  Samplers samplers_;
  Result result_;
  RunClock clock_;
  bool stopped_ = false;
  ClosureSampler* closure_ = nullptr;  // [measure] closure only (owned by samplers_)
  DisksAt at_;  // the buffer of disks_at
  // The wall law (one of E::laws), read once per wall contact: here, after the hot members, so that
  // they keep their places whatever its size (next to the disk law it cost 2-3% in the N = 10^4 gas).
  typename E::laws::variant wall_law_;
};

// ============================================================================================
template <class E>
Engine<E>::Engine(const Scene& scene, const RunControl& control, Progress& progress)
    : scene_(scene),
      control_(control),
      progress_(progress),
      N_(scene.disk_count()),
      L_(scene.box.width),
      d_(scene.grains.diameter),
      radius_(0.5 * d_),
      d2_(d_ * d_),
      mass_(scene.grains.mass),
      period_(scene.period()),
      flight_{scene.gravity_g()},
      walls_(walls::make_walls<Walls>(scene)),
      disk_law_(*scene.restitution.get_if<typename E::disk_law>()),  // the dispatcher chose E from these
      rough_(rough_params(scene, radius_)),
      contact_tol2_(2.0 * contact_tolerance(d_) * d_),
      half_L_(0.5 * scene.box.width),
      grid_(scene.box.width, -0.5 * scene.piston.stroke, scene.lid_height(),
            kLists ? list_cell_size(scene.grains.diameter, shell_for(scene.grains.diameter, scene.box.width)) : cell_size_for(scene.grains.diameter, scene.area_fraction()),
            scene.disk_count()),
      tree_(scene.disk_count()),
      schedule_(scene),
      guard_(scene.run.max_events_per_disk_cycle, scene.disk_count()),
      samplers_(scene, constants()),
      wall_law_(E::laws::to_variant(scene.wall_law())) {
  if constexpr (kTc) tc_time_ = scene.tc->time;
  // Rows whose bottom edge lies below the highest centre that can touch the piston (A/2 + d/2).
  const double reach = 0.5 * scene.piston.stroke + radius_ + 1e-9 * d_;
  piston_rows_ = 0;
  while (piston_rows_ < grid_.rows() && grid_.row_bottom(piston_rows_) < reach) ++piston_rows_;
  if constexpr (kLists) {
    lists_ = NeighbourLists(N_, d_, shell_for(d_, L_));
    anchor_.resize(N_);
    mark_.assign(N_, 0);
  }
}

// ---------------------------------------------------------------------------- prediction ----
template <class E>
void Engine<E>::search_pair(int i, const Disk& a, double xa, double za, double vza, int j, double shift) {
  const Disk& b = disk_[j];
  const double tb = now_ - b.t;
  double rx = xa - (b.x + b.vx * tb) + shift;
  if constexpr (kLists) {  // list partners: the nearest periodic image (shift is 0)
    if (rx > half_L_) rx -= L_;
    else if (rx < -half_L_) rx += L_;
  }
  const double rz = za - flight_.height(b.z, b.vz, tb);
  const double vx = a.vx - b.vx;
  const double vz = vza - flight_.vertical_speed(b.vz, tb);
  const double rv = rx * vx + rz * vz;
  if (rv >= 0) return;  // receding: no contact on straight relative motion
  const double gap2 = rx * rx + rz * rz - d2_;
  double t;
  if (gap2 <= contact_tol2_) {
    t = now_;  // touching (or overlapping by round-off) and approaching: now
  } else {
    // The contact comes no earlier than gap2 / (-2 rv) (the root's denominator is at most -2 rv):
    // a pair that cannot beat the stored hit (with a margin far above round-off) is rejected
    // before the sqrt and the division; the pairs that are kept get exactly the same time as before.
    if (gap2 > (plan_[i].t_hit - now_) * (-2.0 * rv) * (1.0 + 1e-9)) return;
    const double vv = vx * vx + vz * vz;
    const double disc = rv * rv - vv * gap2;
    if (disc < 0) return;
    t = now_ + gap2 / (-rv + std::sqrt(disc));  // the smaller root, without cancellation
  }
  Plan& p = plan_[i];
  if (t < p.t_hit) {
    p.t_hit = t;
    p.hit = hit_pair;
    p.partner = j;
    p.partner_counter = b.counter;
  }
}

template <class E>
[[gnu::always_inline]] inline void Engine<E>::search_cells(int i, const Here& h, int column_lo, int column_hi, int row_lo, int row_hi) {
  const Disk& a = disk_[i];
  const double xa = h.x, za = h.z, vza = h.vz;
  row_lo = std::max(row_lo, 0);
  row_hi = std::min(row_hi, grid_.rows() - 1);
  const int nc = grid_.columns();
  // Columns outside: the periodic image of a column (shifted by -+L across the seam) is found once
  // per column, not once per cell.
  for (int c = column_lo; c <= column_hi; ++c) {
    int cc = c;
    double shift = 0;
    if (cc < 0) cc += nc, shift = L_;
    else if (cc >= nc) cc -= nc, shift = -L_;
    for (int cell = grid_.cell(cc, row_lo), last = grid_.cell(cc, row_hi); cell <= last; cell += nc)
      for (int j = grid_.first(cell); j >= 0; j = grid_.next(j))
        if (j != i) search_pair(i, a, xa, za, vza, j, shift);
  }
}

template <class E>
[[gnu::always_inline]] inline void Engine<E>::predict_crossing(int i, const Here& h) {
  if constexpr (kLists) {
    predict_shell_exit(i, h);
    return;
  }
  const Disk& a = disk_[i];
  Plan& p = plan_[i];
  const double xa = h.x, za = h.z, vza = h.vz;
  // Horizontal: straight.
  double tx = inf;
  Cross kx = cross_none;
  if (a.vx > 0) {
    tx = std::max((grid_.column_left(a.column + 1) - xa) / a.vx, 0.0);
    kx = cross_right;
  } else if (a.vx < 0) {
    tx = std::max((grid_.column_left(a.column) - xa) / a.vx, 0.0);
    kx = cross_left;
  }
  // Vertical: rows are bounded by the piston and the lid, so the grid's outer edges are never crossed.
  const double lo = a.row > 0 ? grid_.row_bottom(a.row) : -inf;
  const double hi = a.row + 1 < grid_.rows() ? grid_.row_bottom(a.row + 1) : inf;
  int dir = 0;
  const double tz = flight_.row_exit(za, vza, lo, hi, dir);
  if (tx <= tz) {
    p.t_cross = now_ + tx;
    p.cross = kx;
  } else {
    p.t_cross = now_ + tz;
    p.cross = dir > 0 ? cross_up : cross_down;
  }
  // Bound the piston search: a disk that stays in a piston row is re-examined every period.
  if (a.row < piston_rows_ && piston().moves && p.t_cross > now_ + period_) {
    p.t_cross = now_ + period_;
    p.cross = cross_recheck;
  }
}

template <class E>
[[gnu::always_inline]] inline void Engine<E>::predict_walls(int i, const Here& h) {
  const Disk& a = disk_[i];
  Plan& p = plan_[i];
  const double horizon = std::isfinite(p.t_cross) ? p.t_cross : now_ + period_;
  // Before the disk leaves its cell; its lowest point in the window is at one of its ends (a
  // parabola opening downwards, or a line).
  const WallWindow window{now_, h.z, h.vz, flight_.g, horizon, radius_, 1e-9 * d_,
                          [&] { return std::min(h.z, flight_.height(a.z, a.vz, horizon - a.t)); }};
  // Of two walls' contacts at one instant (a disk touching both), the one predicted first is kept.
  predict_each_wall(i, window, wall_places);
}

template <class E>
void Engine<E>::predict_full(int i) {
  Plan& p = plan_[i];
  p.t_hit = inf;
  p.hit = hit_none;
  p.partner = -1;
  const Disk& a = disk_[i];
  const Here h = here(a);
  predict_crossing(i, h);
  predict_walls(i, h);
  if constexpr (kLists) search_list(i, h, false);
  else search_cells(i, h, a.column - 1, a.column + 1, a.row - 1, a.row + 1);
  schedule(i);
}

// ---------------------------------------------------------------------------- processing ----
template <class E>
void Engine<E>::process_next() {
  const int i = tree_.top();
  now_ = tree_.top_time();
  ++counts_.events;
  Plan& p = plan_[i];
  if (p.t_cross <= p.t_hit) {
    process_crossing(i);
    return;
  }
  switch (p.hit) {
    case hit_pair: {
      const int j = p.partner;
      if (disk_[j].counter != p.partner_counter) {
        VGAS_TRACE("stale pair %d-%d at %.17g\n", i, j, now_);
        ++counts_.stale;
        predict_full(i);
      } else {
        collide_pair(i, j);
      }
      break;
    }
    case hit_none: predict_full(i); break;
    default: collide_with_wall(i, p.hit, wall_places); break;
  }
}

template <class E>
void Engine<E>::process_crossing(int i) {
  if constexpr (kLists) {
    rebuild(i);
    return;
  }
  Disk& a = disk_[i];
  Plan& p = plan_[i];
  const Cross kind = p.cross;
  ++counts_.crossing;
  int col_lo = 0, col_hi = -1, row_lo = 0, row_hi = -1;  // the newly adjacent cells
  const int nc = grid_.columns();
  switch (kind) {
    case cross_right:
      grid_.remove(i);
      if (++a.column == nc) a.column = 0, a.x -= L_;
      grid_.insert(i, grid_.cell(a.column, a.row));
      col_lo = col_hi = a.column + 1, row_lo = a.row - 1, row_hi = a.row + 1;
      break;
    case cross_left:
      grid_.remove(i);
      if (--a.column < 0) a.column = nc - 1, a.x += L_;
      grid_.insert(i, grid_.cell(a.column, a.row));
      col_lo = col_hi = a.column - 1, row_lo = a.row - 1, row_hi = a.row + 1;
      break;
    case cross_up:
      grid_.remove(i);
      ++a.row;
      grid_.insert(i, grid_.cell(a.column, a.row));
      col_lo = a.column - 1, col_hi = a.column + 1, row_lo = row_hi = a.row + 1;
      break;
    case cross_down:
      grid_.remove(i);
      --a.row;
      grid_.insert(i, grid_.cell(a.column, a.row));
      col_lo = a.column - 1, col_hi = a.column + 1, row_lo = row_hi = a.row - 1;
      break;
    default:
      --counts_.crossing;
      ++counts_.recheck;
      break;
  }
  // The kept hit stays valid (its partner's counter is checked when it fires), unless its wall
  // predicts only up to the crossing (the piston).
  if (ends_at_crossing(p.hit)) p.t_hit = inf, p.hit = hit_none;
  const Here h = here(a);  // after a periodic wrap
  predict_crossing(i, h);
  predict_walls(i, h);
  if (col_hi >= col_lo && row_hi >= row_lo) search_cells(i, h, col_lo, col_hi, row_lo, row_hi);
  schedule(i);
}

template <class E>
bool Engine<E>::elastic_by_tc(int i, int j) const {
  if constexpr (kTc) {
    return now_ - last_collision_[i] < tc_time_ || (j >= 0 && now_ - last_collision_[j] < tc_time_);
  } else {
    (void)i, (void)j;
    return false;
  }
}

template <class E>
void Engine<E>::count_collision(int i, bool at_wall) {
  ++disk_[i].counter;
  if constexpr (kTc) last_collision_[i] = now_;
  if (guard_.count(i)) [[unlikely]] {
    const Disk& a = disk_[i];
    const double x = x_at(a, now_), z = z_at(a, now_);
    stop(guard_.diagnose_disk(i, x, z, z - piston_z(now_) - radius_, lid().height - radius_ - z, d_, now_, period_, at_wall));
  }
}

template <class E>
void Engine<E>::collide_pair(int i, int j) {
  Disk& a = disk_[i];
  Disk& b = disk_[j];
  bring_to(a, now_);
  bring_to(b, now_);
  double rx = a.x - b.x;
  if (rx > 0.5 * L_) rx -= L_;
  else if (rx < -0.5 * L_) rx += L_;
  const double rz = a.z - b.z;
  const double dist = std::sqrt(rx * rx + rz * rz);
  const double nx = rx / dist, nz = rz / dist;
  const double gn = (a.vx - b.vx) * nx + (a.vz - b.vz) * nz;
  if (gn >= 0) {  // not approaching after all (round-off at grazing): nothing happens
    VGAS_TRACE("receding pair %d-%d at %.17g gn %g gap %g\n", i, j, now_, gn, dist - d_);
    ++counts_.stale;
    predict_full(i);
    predict_full(j);
    return;
  }
  ++counts_.pair;
  counts_.max_overlap = std::max(counts_.max_overlap, (d_ - dist) / d_);
  advance_sums(now_);
  Motion ma{a.vx, a.vz, 0.0}, mb{b.vx, b.vz, 0.0};
  if constexpr (kRough) ma.spin = spin_[i], mb.spin = spin_[j];
  const double before = 0.5 * (a.vx * a.vx + a.vz * a.vz + b.vx * b.vx + b.vz * b.vz);
  const bool elastic = elastic_by_tc(i, j);
  if (elastic) ++counts_.tc_activations;
  const double r = elastic ? 1.0 : disk_law_(-gn);
  collide_disks<kRough>(ma, mb, nx, nz, gn, r, rough_, !elastic);
  if (closure_) [[unlikely]]
    closure_->pair({a.z, b.z, rx, rz, a.vx, a.vz, b.vx, b.vz, ma.vx, ma.vz, mb.vx, mb.vz, -gn, piston_z(now_), piston().velocity(now_)});
  a.vx = ma.vx, a.vz = ma.vz, b.vx = mb.vx, b.vz = mb.vz;
  const double after = 0.5 * (a.vx * a.vx + a.vz * a.vz + b.vx * b.vx + b.vz * b.vz);
  double loss = mass_ * (before - after);
  book_.kinetic += mass_ * (after - before);
  if constexpr (kRough) {
    const double inertia = rough_.q * radius_ * radius_;  // I / m
    loss += 0.5 * mass_ * inertia * (spin_[i] * spin_[i] + spin_[j] * spin_[j] - ma.spin * ma.spin - mb.spin * mb.spin);
    spin_[i] = ma.spin, spin_[j] = mb.spin;
  }
  book_.cycle.loss_disks += loss;
  count_collision(i, false);
  count_collision(j, false);
  predict_full(i);
  predict_full(j);
}

template <class E>
template <class Wall>
void Engine<E>::collide_with(int i, const Wall& wall) {
  Disk& a = disk_[i];
  bring_to(a, now_);
  const double u = wall.velocity(now_);
  if (wall.receding(a.vz, u)) {
    VGAS_TRACE("receding from a wall %d at %.17g vz %g\n", i, now_, a.vz - u);
    ++counts_.stale;
    predict_full(i);
    return;
  }
  wall.count(counts_);
  counts_.max_overlap = std::max(counts_.max_overlap, wall.overlap(a.z, now_, radius_) / d_);
  advance_sums(now_);
  const bool elastic = elastic_by_tc(i, -1);
  if (elastic) ++counts_.tc_activations;
  const double impact = wall.impact_speed(a.vz, u);
  const double r = elastic ? 1.0 : restitution(wall_law_, impact);  // one visit, r(v) inlined
  Motion ma{a.vx, a.vz, 0.0};
  if constexpr (kRough) ma.spin = spin_[i];
  wall.template collide<kRough>(ma, u, r, impact, rough_, !elastic, counts_);
  const double before = 0.5 * (a.vx * a.vx + a.vz * a.vz), after = 0.5 * (ma.vx * ma.vx + ma.vz * ma.vz);
  const double impulse = mass_ * (ma.vz - a.vz);
  double gain = mass_ * (after - before);
  book_.kinetic += gain;
  book_.vz_sum += ma.vz - a.vz;
  if constexpr (kRough) {
    const double inertia = rough_.q * radius_ * radius_;
    gain += 0.5 * mass_ * inertia * (ma.spin * ma.spin - spin_[i] * spin_[i]);
    spin_[i] = ma.spin;
  }
  if (closure_) [[unlikely]] walls::sample(wall, *closure_, a.z, impact, impulse, gain, u);
  a.vx = ma.vx, a.vz = ma.vz;
  wall.record(book_.cycle, impulse, gain, u);
  count_collision(i, true);
  predict_full(i);
}

// ---------------------------------------------------------------------------- bookkeeping ----
template <class E>
void Engine<E>::advance_sums(double t) {
  // Between collisions every v_z falls at rate g, so E_kin(t) is a quadratic in t; integrate it
  // exactly (T_total is a uniform time average, docs/physics.md §3).
  const double dt = t - book_.sums_t;
  if (dt <= 0) return;
  if constexpr (Flight::has_gravity) {
    const double g = flight_.g;
    book_.cycle.kinetic_integral += book_.kinetic * dt - 0.5 * mass_ * g * book_.vz_sum * dt * dt + mass_ * N_ * g * g * dt * dt * dt / 6.0;
    book_.kinetic += -mass_ * g * book_.vz_sum * dt + 0.5 * mass_ * N_ * g * g * dt * dt;
    book_.vz_sum -= N_ * g * dt;
  } else {
    book_.cycle.kinetic_integral += book_.kinetic * dt;
  }
  book_.sums_t = t;
}

template <class E>
void Engine<E>::resync_sums() {
  double k = 0, s = 0;
  for (const Disk& a : disk_) {
    const double vz = vz_at(a, book_.sums_t);
    k += 0.5 * mass_ * (a.vx * a.vx + vz * vz);
    s += vz;
  }
  book_.kinetic = k;
  book_.vz_sum = s;
}

template <class E>
double Engine<E>::stored_energy() const {
  double e = 0;
  for (int i = 0; i < N_; ++i) {
    const Disk& a = disk_[i];
    const double vz = vz_at(a, now_);
    e += 0.5 * mass_ * (a.vx * a.vx + vz * vz);
    if constexpr (Flight::has_gravity) e += mass_ * flight_.g * z_at(a, now_);
    if constexpr (kRough) e += 0.5 * mass_ * rough_.q * radius_ * radius_ * spin_[i] * spin_[i];
  }
  return e;
}

template <class E>
double Engine<E>::total_z_momentum() const {
  double p = 0;
  for (const Disk& a : disk_) p += mass_ * vz_at(a, now_);
  return p;
}

template <class E>
const DisksAt& Engine<E>::disks_at(double t) {
  at_.t = t;
  at_.x.resize(N_), at_.z.resize(N_), at_.vx.resize(N_), at_.vz.resize(N_);
  for (int i = 0; i < N_; ++i) {
    const Disk& a = disk_[i];
    at_.x[i] = x_at(a, t);
    at_.z[i] = z_at(a, t);
    at_.vx[i] = a.vx;
    at_.vz[i] = vz_at(a, t);
  }
  return at_;
}

template <class E>
EngineConstants Engine<E>::constants() const {
  return EngineConstants{N_, L_, d_, radius_, mass_, lid().height, period_, flight_.g, Flight::has_gravity, kRough, rough_.q};
}

template <class E>
RoughParams Engine<E>::rough_params(const Scene& scene, double radius) {
  if constexpr (kRough) return RoughParams{scene.rotation->tangential, scene.rotation->inertia, radius};
  else return RoughParams{};
}

template <class E>
void Engine<E>::stop(const std::string& why) {
  if (stopped_) return;
  stopped_ = true;
  result_.complete = false;
  result_.messages["stopped"] = why;
}

}  // namespace vgas::particles

#include "particles/engine_lists.hpp"
#include "particles/engine_run.hpp"
