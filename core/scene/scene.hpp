#pragma once
// A Scene: one physical setup and what to measure (docs/architecture.md, "Scenes: simulate only what is asked for"). Every level takes the same
// Scene. An absent optional section means the effect is off and costs nothing.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/model/piston.hpp"
#include "core/model/restitution.hpp"
#include "core/scene/level_sections.hpp"

namespace vgas {

struct BoxSpec {
  double width = 0.20;  // L (m), periodic in x
  double gap = 0.015;   // h - h0 (m); the lid height follows from the bed
  std::optional<double> height;  // h (m) from the piston's highest position; overrides gap
};

struct GrainSpec {
  double diameter = 0.002;  // d (m)
  double mass = 3e-5;       // m (kg)
  double layers = 1.0;      // n = N d / L
};

struct PistonSpec {
  double stroke = 0.025;    // A, peak to peak (m); 0 = piston at rest
  double frequency = 30.0;  // f (Hz); also the cycle used for time averages when A = 0
  std::string_view waveform = ParabolicPiston::key;  // a key of core/model/piston.hpp's waveforms (static)
};

struct GravitySpec {
  double g = 9.8;  // m/s^2, pointing to -z
};

struct RotationSpec {
  double tangential = -1.0;  // r_t in [-1, 1]; -1 smooth, +1 perfectly rough
  double inertia = 0.5;      // q: I = q m (d/2)^2
};

struct TcSpec {
  double time = 1e-5;  // t_c (s): a collision is elastic if a partner collided less than t_c ago
};

// How a run starts: disks placed without overlap in `region`, Maxwellian velocities of scale `speed`.
struct InitialSpec {
  enum class Region { bed, box } region = Region::bed;
  std::optional<double> speed;  // sqrt(T/m) (m/s); absent: V/2, or 0.1 m/s for a piston at rest
};

struct RunSpec {
  int cycles = 400;                // measured cycles (fixed-length runs)
  int transient = 100;             // discarded cycles
  std::uint64_t seed = 1;
  std::optional<double> rel_error;  // run until stderr(X)/X reaches this for every X (then max_cycles caps it)
  std::vector<std::string> rel_error_of{"P"};  // the Xs: precision_target_observables() (core/run/stopping_rule.hpp)
  int max_cycles = 20000;
  int batches = 20;                     // batch means over whole cycles
  double max_events_per_disk_cycle = 2e5;  // Zeno / collapse guard
  std::optional<double> wall_time;      // s; stop (flagged incomplete) after this much wall time
};

struct ProfileSpec {
  int bins = 60;        // fixed z grid from the piston's lowest position to the lid
  int phase_bins = 0;   // 0: time-averaged only; k > 0: also k bins of the piston phase
};
struct SnapshotSpec {
  double phase = 0.0;  // piston phase in [0, 1); 0 = piston at its lowest position
  int count = 4;       // snapshots spread evenly over the measured cycles
};
struct TimeSeriesSpec {
  double interval = 1e-3;  // s between samples of T_total, T_x, T_z, E
};
// The coarse-grained fields of the closure test (docs/closure.md): kinetic moments sampled at random
// offsets within each window of the piston phase, collisional transfer and dissipation from every
// collision, wall impacts; on a z grid of its own (the profiles' bins by default).
struct ClosureSpec {
  int bins = 60;              // z bins over the heights a centre reaches: A/2 + d/2 below to d/2 under the lid
  int phase_bins = 16;        // windows of the piston phase per cycle (1: the cycle as a whole)
  int samples = 4;            // kinetic samples per window and cycle
  int near_piston_bins = 16;  // bins of the piston-frame grid above the piston (same width)
};
struct MeasureSpec {
  std::optional<ProfileSpec> profiles;
  std::optional<ClosureSpec> closure;
  std::optional<SnapshotSpec> snapshots;
  std::optional<TimeSeriesSpec> time_series;
  bool clustering = false;
  // Frames of one vibration cycle right after the transient, at phases k / movie_frames from the
  // piston's lowest position (`vgas plot --movie`); 0 = none, and then nothing is scheduled.
  int movie_frames = 0;
  static constexpr int max_movie_frames = 500;
};

struct Scene {
  BoxSpec box;
  GrainSpec grains;
  PistonSpec piston;
  std::optional<GravitySpec> gravity;
  RestitutionLaw restitution = VelocityDependentRestitution{};
  std::optional<RestitutionLaw> wall_restitution;  // piston and lid; absent: same as disks
  std::optional<RotationSpec> rotation;
  std::optional<TcSpec> tc;
  InitialSpec initial;
  RunSpec run;
  MeasureSpec measure;
  // The levels' own sections ([dsmc], [hydro], [particles]), each read and reached through its
  // level (e.g. dsmc::settings(scene), dsmc/settings.hpp).
  LevelSections level_sections;

  std::string source_file;  // where it came from ("<embedded default>" for the built-in scene)
  std::string source_text;  // the TOML text as read
  std::vector<std::string> overrides;  // the --set KEY=VALUE applied on top of it

  // --- derived quantities (docs/physics.md §1) ---
  int disk_count() const;            // N = round(n L / d)
  double bed_height() const;         // h0 = n d  [choice]
  double lid_gap() const;            // h, from the piston's highest position
  double lid_height() const;         // z_lid = A/2 + h
  double piston_speed() const;       // V
  double gravity_g() const { return gravity ? gravity->g : 0.0; }
  double reduced_acceleration() const;  // Gamma = max|a_p| / g (inf without gravity)
  double area_fraction() const;      // N pi d^2/4 over the mean box area L z_lid
  double knudsen_estimate() const;   // mean free path at mean density over the mean box height
  double period() const { return 1.0 / piston.frequency; }
  PistonMotion piston_motion() const;
  const RestitutionLaw& wall_law() const { return wall_restitution ? *wall_restitution : restitution; }
  // Piston phase in [0, 1), 0 = piston at its lowest position, for either waveform.
  double piston_phase(double t) const;
  // When movie frame k is due: phase k / movie_frames of the cycle that starts at the piston's lowest
  // position right after the transient (for the sine, 3/4 of a period later than a counted cycle).
  double movie_frame_time(int k) const;
};

}  // namespace vgas
