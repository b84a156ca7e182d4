// T_bed is the thermal part of the kinetic energy (docs/physics.md §3.4): the fluctuation about the
// mean flow at the same height and piston phase. At n = 2, 20 Hz (r(v), gravity: the default scene's
// physics) the bed oscillates coherently with the piston, so T_bed lies below T_total by the mean
// flow's energy, which the phase-resolved profiles measure independently (another grid: 60 z bins x
// 64 phase bins, 64 samples per cycle, against T_bed's own 60 x 16 at 16 phases).
#include <catch2/catch.hpp>

#include <cmath>

#include "particles_support.hpp"

using namespace vgas;
using namespace particles_test;

namespace {
const char* bed_scene = R"(
[grains]
layers = 2
[piston]
frequency = 20
waveform = "parabolic"
[gravity]
g = 9.8
[restitution]
law = "velocity-dependent"
r0 = 0.95
v0 = 0.3
[run]
cycles = 200
transient = 50
)";

// The mean flow's kinetic energy per disk, (m/2) <u^2>, and the centre of mass's, (m/2) <V_cm^2>,
// time-averaged over the phase sets of the profiles (each holds one sampling phase, equal time).
struct FlowEnergy {
  double flow = 0, centre_of_mass = 0;
};
FlowEnergy flow_energy(const Result& r, double mass) {
  FlowEnergy e;
  double disks = 0;
  for (std::size_t k = 1; k < r.profiles.size(); ++k) {
    const ProfileSet& p = r.profiles[k];
    const auto& n = p.field.at("n");
    const auto& u = p.field.at("u_z");
    double N = 0, Nu = 0, Nu2 = 0;
    for (std::size_t b = 0; b < n.size(); ++b) {
      if (!(n[b] > 0)) continue;
      N += n[b], Nu += n[b] * u[b], Nu2 += n[b] * u[b] * u[b];
    }
    e.flow += 0.5 * mass * Nu2;
    e.centre_of_mass += 0.5 * mass * Nu * Nu / N;
    disks += N;
  }
  e.flow /= disks, e.centre_of_mass /= disks;
  return e;
}
}  // namespace

TEST_CASE("particles: T_bed lies below T_total by the mean flow's energy (n = 2, 20 Hz)", "[particles][physics]") {
  const double mass = 3e-5;
  const Result r = run_scene(bed_scene, {"measure.profiles.bins=60", "measure.profiles.phase_bins=64"});
  REQUIRE(r.complete);
  const Estimate Tt = r.get(obs::T_total), Tb = r.get(obs::T_bed);
  const FlowEnergy e = flow_energy(r, mass);
  const double coherent = Tt.value - Tb.value;
  const double sigma = std::hypot(Tt.stderr_, Tb.stderr_);  // conservative: the two are correlated
  INFO("T_total " << Tt.value << " +- " << Tt.stderr_ << ", T_bed " << Tb.value << " +- " << Tb.stderr_
                  << ", flow energy " << e.flow << ", centre of mass " << e.centre_of_mass);
  // The old definition (about the time-averaged u(z) ~ 0) gave T_bed = T_total within 0.1%; the bed's
  // coherent motion is a third of it here (docs/validation/2026-12-23-tbed-phase-bins.md).
  CHECK(coherent > 20 * sigma);
  CHECK(coherent > 0.2 * Tt.value);
  // T_total - T_bed is the mean flow's energy, to a few errors plus the two grids' difference: T_bed
  // at 16 sampling phases against the profiles' 64 (+-0.1% of T_bed in the study) [criterion set
  // before the numbers were seen].
  CHECK(std::abs(coherent - e.flow) < 4 * sigma + 0.002 * Tt.value);
  // Cauchy-Schwarz: the mean flow carries at least the centre of mass's kinetic energy.
  CHECK(coherent > e.centre_of_mass - 4 * sigma);
  CHECK(e.flow >= e.centre_of_mass);
}

TEST_CASE("particles: T_bed does not depend on the profiles a scene asks for", "[particles][physics]") {
  // The sampling does not change the trajectory, and T_bed's 16 samples per cycle sit at the centres
  // of its phase bins with and without profiles (core/run/run_schedule.hpp): the same states read,
  // bit for bit. Before, with profiles they were every 4th of the profiles' 64, 1/8 into each bin,
  // and T_bed moved by up to 0.25% (docs/validation/2026-12-24-tbed-phases.md).
  const Result plain = run_scene(bed_scene);
  const Result with = run_scene(bed_scene, {"measure.profiles.bins=30", "measure.profiles.phase_bins=4"});
  REQUIRE(plain.complete);
  REQUIRE(with.complete);
  REQUIRE(plain.get(obs::T_total).value == with.get(obs::T_total).value);  // the same trajectory
  const Estimate a = plain.get(obs::T_bed), b = with.get(obs::T_bed);
  INFO("T_bed " << a.value << " +- " << a.stderr_ << " without profiles, " << b.value << " +- " << b.stderr_ << " with");
  CHECK(a.value == b.value);
  CHECK(a.stderr_ == b.stderr_);
}
