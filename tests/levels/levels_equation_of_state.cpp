// The equation of state of an elastic gas at rest at both particle levels (issue 33;
// docs/validation/2026-12-23-dsmc-dense.md): N = 450 disks in a box 30 d wide, r = 1, no gravity,
// the piston at rest, heights for nominal area fractions 0.2, 0.4, 0.5, 0.6. Z = P / (n T) from the
// lid pressure and the middle third's density and temperature (profiles of 3 bins).
//
// Criteria, written before these runs: at the DSMC level Z within 1.5% of its own kinetic theory,
// the Enskog equation of state 1 + 2 eta chi(eta) with Henderson's chi (core/model/kinetic.hpp); at the
// particle level within 1.5% of the hard-disk fluid's, for which the reference is the fit of
// H. Liu, "Global equation of state and phase transitions of the hard disc systems",
// arXiv:2010.10624 (2020), Eq. 1 (within 0.1% of S. Luding, Phys. Rev. E 63, 042201 (2001), over
// 0.2-0.6, and within 0.02% of the virial series at 0.2). Each ratio's standard error must stay
// below 0.5%, so that a 1.5% departure would show at 3 of them. At DSMC also the momentum balance
// that tells the bulk from the walls: the whole normal stress n T_z + p_coll of the middle third
// equals the lid pressure within 4 standard errors + 0.2%, so its virial Z is the bulk's own; and at
// 0.6 no layering: on bins of 0.44 d the middle third's density varies by less than 3% rms about
// its mean (with chi at the density averaged over the reach, the choice until 2026-12-23, density
// waves 1.4 d long filled the box: 31% rms on bins of 0.12 d).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>

#include "compare/levels.hpp"
#include "core/io/scene_io.hpp"
#include "core/model/kinetic.hpp"

using namespace vgas;

namespace {

// Liu (2020), Eq. 1: the stable hard-disk fluid.
double hard_disk_compressibility(double eta) {
  return (1.0 + eta * eta / 8.0 + eta * eta * eta / 18.0 - 4.0 * eta * eta * eta * eta / 21.0) /
         ((1.0 - eta) * (1.0 - eta));
}

struct Box {
  double nominal;  // area fraction N pi d^2 / 4 over the box
  double frequency;  // Hz: only the cycle the averages are taken over
  int dsmc_cycles, particle_cycles;
};

// A dilute box decorrelates slowly (sound crosses 60 d): its cycles are 10 times longer. Each run
// first settles for 2 s (at 0.6 the particles' bulk takes that long to reach its wall layers).
const Box boxes[] = {{0.2, 2, 150, 600}, {0.4, 2, 40, 150}, {0.5, 20, 300, 800}, {0.6, 20, 200, 400}};

std::string scene(const Box& b, int cycles, int bins = 3) {
  const double d = 0.002, L = 30 * d, N = 450;
  const double height = N * std::numbers::pi * d * d / 4 / (b.nominal * L);
  return "[box]\nwidth = 0.06\nheight = " + std::to_string(height) +
         "\n[grains]\ndiameter = 0.002\nmass = 3e-5\nlayers = 15\n[piston]\nstroke = 0\nfrequency = " +
         std::to_string(b.frequency) + "\n[restitution]\nlaw = \"constant\"\nr = 1\n[initial]\nregion = \"box\"\n" +
         "[run]\ncycles = " + std::to_string(cycles) + "\ntransient = " + std::to_string(int(std::lround(2.0 * b.frequency))) +
         "\nbatches = 10\n[measure]\nprofiles = { bins = " + std::to_string(bins) + " }\n";
}

struct Bulk {
  double eta, Z, Z_err;  // Z = P / (n T) and its standard error
  double stress, stress_err;  // n T_z + p_coll in the middle third (DSMC), N/m
  double P, P_err;
};

Bulk run(const std::string& level, const Box& b, int cycles) {
  Progress quiet;
  const Result r =
      compare::solver_for(level)(parse_scene(scene(b, cycles), "elastic box", {}, compare::scene_sections()), RunControl{}, quiet);
  REQUIRE(r.complete);
  const ProfileSet& p = r.profiles.at(0);
  const double n = p.field.at("n")[1], T = p.field.at("T")[1], Tz = p.field.at("T_z")[1];
  const double n_rel = p.field_stderr.at("n")[1] / n, T_rel = p.field_stderr.at("T")[1] / T;
  const Estimate P = r.get(obs::pressure);
  Bulk out;
  out.eta = area_fraction_of(n, 0.002);
  out.Z = P.value / (n * T);
  out.Z_err = out.Z * std::sqrt(std::pow(P.stderr_ / P.value, 2) + n_rel * n_rel + T_rel * T_rel);
  out.P = P.value, out.P_err = P.stderr_;
  out.stress = out.stress_err = std::nan("");
  if (p.field.count("p_coll")) {
    out.stress = n * Tz + p.field.at("p_coll")[1];
    out.stress_err = std::hypot(n * Tz * std::hypot(n_rel, p.field_stderr.at("T_z")[1] / Tz), p.field_stderr.at("p_coll")[1]);
  }
  return out;
}

}  // namespace

TEST_CASE("dsmc: an elastic gas at rest has its Enskog equation of state up to area fraction 0.6",
          "[dsmc][levels][slow]") {
  for (const Box& b : boxes) {
    const Bulk x = run("dsmc", b, b.dsmc_cycles);
    const double enskog = enskog_compressibility(x.eta, 2.0);
    INFO("nominal " << b.nominal << ": bulk eta " << x.eta << ", Z " << x.Z << " +- " << x.Z_err << ", Enskog " << enskog
                    << ", ratio " << x.Z / enskog << "; middle stress " << x.stress << " +- " << x.stress_err << " N/m, lid "
                    << x.P << " +- " << x.P_err);
    REQUIRE(x.Z_err / x.Z < 0.005);
    CHECK(std::abs(x.Z / enskog - 1.0) < 0.015);
    CHECK(std::abs(x.stress - x.P) < 4.0 * std::hypot(x.stress_err, x.P_err) + 0.002 * x.P);
  }
  Progress quiet;
  const Box& dense = boxes[3];
  const Result r = compare::solver_for("dsmc")(
      parse_scene(scene(dense, 100, 45), "elastic box", {}, compare::scene_sections()), RunControl{}, quiet);
  const auto& n = r.profiles.at(0).field.at("n");
  double mean = 0, square = 0;
  for (int b = 15; b < 30; ++b) mean += n[b] / 15;
  for (int b = 15; b < 30; ++b) square += (n[b] - mean) * (n[b] - mean) / 15;
  INFO("middle third at nominal 0.6: density rms / mean " << std::sqrt(square) / mean);
  CHECK(std::sqrt(square) / mean < 0.03);
}

TEST_CASE("particles: an elastic gas at rest has the hard-disk equation of state up to area fraction 0.6",
          "[particles][levels][slow]") {
  for (const Box& b : boxes) {
    const Bulk x = run("particles", b, b.particle_cycles);
    const double reference = hard_disk_compressibility(x.eta);
    INFO("nominal " << b.nominal << ": bulk eta " << x.eta << ", Z " << x.Z << " +- " << x.Z_err << ", hard disks (Liu 2020) "
                    << reference << ", ratio " << x.Z / reference);
    REQUIRE(x.Z_err / x.Z < 0.005);
    CHECK(std::abs(x.Z / reference - 1.0) < 0.015);
  }
}
