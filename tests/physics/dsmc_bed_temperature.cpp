// DSMC's T_bed is the thermal part of the kinetic energy (docs/physics.md §3.4), sampled at 16 fixed
// phases on which the steps end (core/run/run_schedule.hpp, dsmc/vibrated_box.cpp). At n = 2, 20 Hz
// (the default scene's physics) the bed oscillates coherently with the piston, so T_total - T_bed is
// the mean flow's energy, which the phase-resolved profiles measure independently: 60 z bins x 64
// phase bins from the schedule's 64 samples per cycle (one fixed phase per bin, read at their exact
// times), against T_bed's 30 x 16 at its bins' centres, between those samples. The mean flow's energy is the same
// before and after a step's collisions (they conserve momentum), the thermal part is not: T_bed is
// taken before them, where T_total's integral reads the disks.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "core/io/scene_io.hpp"
#include "dsmc/solve.hpp"
#include "tests/support/level_sections.hpp"
#include "tests/support/vibrated_bed.hpp"

using namespace vgas;

namespace {

Result run(const std::vector<std::string>& knobs) {
  const std::string text = vgas_test::vibrated_bed_toml() +
                           "[restitution]\nlaw = \"velocity-dependent\"\n[run]\ncycles = 200\ntransient = 50\n";
  const Scene s = parse_scene(text, "dsmc bed", knobs, vgas_test::dsmc_only());
  Progress quiet;
  return dsmc::solve(s, RunControl{}, quiet);
}

// The mean flow's kinetic energy per disk, (m/2) <u_z^2>, time-averaged over the phase sets of the
// profiles (equal phase bins; each weighted by the disks it holds).
double flow_energy(const Result& r, double mass) {
  double energy = 0, disks = 0;
  for (std::size_t k = 1; k < r.profiles.size(); ++k) {
    const auto& n = r.profiles[k].field.at("n");
    const auto& u = r.profiles[k].field.at("u_z");
    for (std::size_t b = 0; b < n.size(); ++b) {
      if (!(n[b] > 0)) continue;
      energy += 0.5 * mass * n[b] * u[b] * u[b];
      disks += n[b];
    }
  }
  return energy / disks;
}

}  // namespace

TEST_CASE("dsmc: T_bed lies below T_total by the mean flow's energy (n = 2, 20 Hz)", "[dsmc][physics]") {
  const Result r = run({"measure.profiles.bins=60", "measure.profiles.phase_bins=64"});
  REQUIRE(r.complete);
  const Estimate Tt = r.get(obs::T_total), Tb = r.get(obs::T_bed);
  const double flow = flow_energy(r, 3e-5);
  const double coherent = Tt.value - Tb.value;
  const double sigma = std::hypot(Tt.stderr_, Tb.stderr_);  // conservative: the two are correlated
  INFO("T_total " << Tt.value << " +- " << Tt.stderr_ << ", T_bed " << Tb.value << " +- " << Tb.stderr_
                  << ", coherent " << coherent << ", flow energy from the profiles " << flow);
  CHECK(coherent > 0.2 * Tt.value);
  // [criterion set before the numbers were seen] within 4 errors plus the grids' difference: the
  // profiles' 64 drifting phase bins keep ~0.4% of T_bed of the flow inside their width, the
  // 16-phase quadrature +-0.1% (docs/validation/2026-12-23-tbed-phase-bins.md): 0.5% of T_total.
  CHECK(std::abs(coherent - flow) < 4 * sigma + 0.005 * Tt.value);
}

TEST_CASE("dsmc: T_bed does not depend on the profiles a scene asks for", "[dsmc][physics]") {
  // T_bed's samples sit at the centres of its phase bins with and without profiles (core/run/
  // run_schedule.hpp), the steps end on the same stops, and the profiles are read from a streamed
  // copy: the same run, bit for bit. Before, with profiles the samples and the stops were 1/8 into
  // each bin and T_bed moved by -0.29% on the sine waveform (docs/validation/2026-12-24-tbed-phases.md).
  for (const char* waveform : {"parabolic", "sine"}) {
    INFO(waveform);
    const std::vector<std::string> knobs = {"run.cycles=40", "run.transient=10", std::string("piston.waveform=") + waveform};
    std::vector<std::string> with_profiles = knobs;
    with_profiles.push_back("measure.profiles.bins=60");
    const Result plain = run(knobs), with = run(with_profiles);
    REQUIRE(plain.complete);
    REQUIRE(with.complete);
    REQUIRE(plain.profiles.empty());
    REQUIRE_FALSE(with.profiles.empty());
    for (const auto& [name, e] : plain.observables) {
      INFO(name << ": " << e.value << " +- " << e.stderr_ << " without profiles, " << with.get(name).value << " +- "
                << with.get(name).stderr_ << " with");
      CHECK(e.value == with.get(name).value);
      CHECK(e.stderr_ == with.get(name).stderr_);
    }
    CHECK(plain.get(obs::T_bed).value > 0);
  }
}
