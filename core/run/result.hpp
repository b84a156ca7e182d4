#pragma once
// The Result every level returns (docs/architecture.md, "The one idea"): observables with standard errors,
// power balance, profiles, snapshots, time series, diagnostics and cost.
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "core/scene/scene.hpp"
#include "core/stats/estimate.hpp"

namespace vgas {

// Names of the common observables (docs/physics.md §3). Levels fill what they can.
namespace obs {
inline constexpr const char* pressure = "P";              // N/m, on the lid
inline constexpr const char* lid_rate = "N_c";            // lid collisions per second
inline constexpr const char* lid_impulse = "dI";          // mean impulse per lid collision (N s)
inline constexpr const char* T_total = "T_total";         // <E_kin>/N (J)
inline constexpr const char* T_bed = "T_bed";             // sum n T / sum n (J)
inline constexpr const char* piston_force = "piston_force";  // mean force per length on the piston (N/m)
// Horizontal clustering (measure.clustering): the columns' count spread over the random one (core/run/profile_grid.hpp).
inline constexpr const char* clustering_contrast = "clustering_contrast";
// The common observables in the order tables show them.
inline const std::vector<std::string>& common() {
  static const std::vector<std::string> names{pressure, lid_rate, lid_impulse, T_total, T_bed, piston_force};
  return names;
}
}  // namespace obs

namespace power {
inline constexpr const char* injected = "injected";          // W per box, by the piston (net)
inline constexpr const char* dissipated = "dissipated";      // total of the three channels
inline constexpr const char* disks = "dissipated_disks";     // in disk-disk collisions
inline constexpr const char* lid = "dissipated_lid";
inline constexpr const char* piston = "dissipated_piston";   // inelastic loss at the piston
}  // namespace power

// Profiles on a fixed z grid (bin centres). Fields: "n" (1/m^2), "T", "T_x", "T_z" (J), "u_z" (m/s),
// and at the continuum level also "Kn". Each field has one value per bin; errors where known.
struct ProfileSet {
  std::vector<double> z;
  std::map<std::string, std::vector<double>> field;
  std::map<std::string, std::vector<double>> field_stderr;
  double phase_lo = 0, phase_hi = 1;  // piston-phase window of this set ([0,1) = time average)
};

// The closure test's raw sums (core/run/closure_sampler.hpp), kept per block of cycles so that any
// field derived from them carries its error (core/run/closure_fields.hpp). One set per window of the
// piston phase, [0] the whole cycle. Each named sum is block-major: sums[name][block * len + k].
struct ClosureSet {
  double phase_lo = 0, phase_hi = 1;
  std::vector<double> time;  // seconds of the window covered by each block (all its cycles)
  std::map<std::string, std::vector<double>> sums;
  int blocks() const { return static_cast<int>(time.size()); }
  int length(const std::string& name) const {
    auto it = sums.find(name);
    return it == sums.end() || time.empty() ? 0 : static_cast<int>(it->second.size() / time.size());
  }
};
struct ClosureData {
  double z_lo = 0, z_hi = 0;  // the z grid: bins of equal width, nodes at the bin edges
  int bins = 0;
  double width = 0, mass = 0, diameter = 0, g = 0;
  double near_piston_width = 0;          // the piston-frame grid's bin width (= the z grid's)
  int near_piston_bins = 0;
  std::vector<double> impact_speed_edges;  // m/s, the wall impact spectrum's bins
  std::vector<ClosureSet> sets;
  bool empty() const { return sets.empty(); }
};

struct Snapshot {
  double time = 0, phase = 0, piston_z = 0;
  std::vector<double> x, z;
};

struct TimeSeries {
  std::vector<double> t;
  std::map<std::string, std::vector<double>> value;
};

struct Cost {
  double wall_s = 0;
  long long events = 0;  // particle level: all events (collisions and bookkeeping); DSMC: its collisions; 0 at the continuum level
  long long steps = 0;   // DSMC time steps, Newton iterations, ...
};

struct Result {
  std::string level;  // "particles", "dsmc" or "hydro"
  Scene scene;
  std::map<std::string, Estimate> observables;
  std::map<std::string, Estimate> power;
  std::vector<ProfileSet> profiles;  // [0]: time average; then phase bins if asked
  ClosureData closure;               // [measure] closure only
  std::vector<Snapshot> snapshots;
  std::vector<Snapshot> movie;  // [measure] movie_frames: one cycle, in phase order from phase 0
  TimeSeries time_series;
  std::map<std::string, double> diagnostics;
  std::map<std::string, std::string> messages;  // e.g. "stopped": why a run ended early
  Cost cost;
  bool complete = true;
  // A level's own solver state, for warm-starting a neighbouring scene of a scan (in memory only,
  // never written). Hydro, cycle-resolved: the periodic state at piston phase 0 and its drive speed.
  std::vector<double> warm_state;

  Estimate get(const std::string& name) const {
    auto it = observables.find(name);
    return it == observables.end() ? Estimate{} : it->second;
  }
};

}  // namespace vgas
