// Elastic disks under gravity over a piston at rest (docs/physics.md §7):
// equilibrium, with the Enskog barometric profile dp/dz = -m g n, p = n T (1 + 2 nu chi), a uniform
// temperature shared equally by x and z, and Maxwellian velocities.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "core/io/scene_io.hpp"
#include "core/model/kinetic.hpp"
#include "dsmc/vibrated_box.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;

TEST_CASE("dsmc: elastic gas under gravity has the Enskog barometric profile and Maxwellian velocities",
          "[dsmc][physics][slow]") {
  const Scene s = parse_scene(
      "[box]\nwidth = 0.1\nheight = 0.06\n[grains]\nlayers = 5\n[piston]\nstroke = 0\nfrequency = 10\n"
      "[gravity]\ng = 9.8\n[restitution]\nlaw = \"constant\"\nr = 1\n[initial]\nspeed = 0.5\n"
      "[run]\ncycles = 40\ntransient = 10\nbatches = 10\n[dsmc]\nsim_per_real = 20\n"
      "[measure]\nprofiles = { bins = 60 }\n",
      "barometric", {}, vgas_test::dsmc_only());
  Progress quiet;
  dsmc::VibratedBox box(s, RunControl{}, quiet);
  const Result r = box.run();
  REQUIRE(r.complete);
  const ProfileSet& p = r.profiles.at(0);
  const auto& n = p.field.at("n");
  const auto& T = p.field.at("T");
  const auto& Tx = p.field.at("T_x");
  const auto& Tz = p.field.at("T_z");
  const auto& n_err = p.field_stderr.at("n");
  const double d = s.grains.diameter, m = s.grains.mass, g = 9.8;
  const double dz = p.z[1] - p.z[0];
  const int bins = static_cast<int>(p.z.size());

  // Energy is conserved exactly by elastic collisions and walls.
  CHECK(std::abs(r.power.at(power::dissipated).value) < 1e-12);
  CHECK(std::abs(r.diagnostics.at("energy_identity_residual")) < 1e-9);

  // Uniform temperature, equipartition between x and z (bins with enough disks).
  const double T_bed = r.get(obs::T_bed).value;
  for (int b = 2; b < bins; ++b) {
    if (n[b] * s.box.width * dz < 3.0) continue;  // fewer than 3 real disks on average
    INFO("bin " << b << " z = " << p.z[b] << ": T = " << T[b] << " +- " << p.field_stderr.at("T")[b]);
    CHECK(std::abs(T[b] - T_bed) < 4 * p.field_stderr.at("T")[b] + 0.01 * T_bed);
    CHECK(std::abs(Tx[b] - Tz[b]) < 4 * std::hypot(p.field_stderr.at("T_x")[b], p.field_stderr.at("T_z")[b]) + 0.01 * T_bed);
  }

  // Hydrostatics between heights a and b, both away from the walls by more than 2 d (the local
  // equation of state does not hold within a diameter or so of a wall):
  // p(a) - p(b) = m g * integral_a^b n dz.
  auto pressure = [&](int b, bool enskog) {
    const double nu = area_fraction_of(n[b], d);
    return n[b] * T_bed * (1.0 + (enskog ? 2.0 * nu * pair_correlation(nu) : 0.0));
  };
  auto pressure_err = [&](int b) {
    const double nu = area_fraction_of(n[b], d), h = 1e-6 * n[b];
    const double slope = (pressure(b, true) - n[b] * 0 - [&] {
                           const double n2 = n[b] - h, nu2 = area_fraction_of(n2, d);
                           return n2 * T_bed * (1.0 + 2.0 * nu2 * pair_correlation(nu2));
                         }()) / h;
    (void)nu;
    return std::abs(slope) * n_err[b];
  };
  const int top = static_cast<int>((s.lid_height() - 3 * d) / dz) - 1;
  int checked = 0;
  for (int a = static_cast<int>(3 * d / dz); a + 10 < top; a += 4) {
    const int b = top;
    double column = 0, column_err2 = 0;
    for (int k = a + 1; k < b; ++k) column += n[k] * dz, column_err2 += n_err[k] * n_err[k] * dz * dz;
    column += 0.5 * (n[a] + n[b]) * dz;  // trapezoid between the bin centres
    const double weight = m * g * column;
    const double enskog = pressure(a, true) - pressure(b, true);
    const double ideal = pressure(a, false) - pressure(b, false);
    const double err = std::sqrt(pressure_err(a) * pressure_err(a) + pressure_err(b) * pressure_err(b) +
                                 m * g * m * g * column_err2);
    // Discretisation of the trapezoid over 1 mm bins on a ~2.5 cm scale height: ~0.1%.
    INFO("a = " << p.z[a] << " m: Enskog dp " << enskog << ", ideal-gas dp " << ideal << ", m g int n " << weight
                << " +- " << err);
    CHECK(std::abs(enskog - weight) < 4 * err + 0.01 * weight);
    CHECK(std::abs(ideal - weight) > 4 * err + 0.01 * weight);  // nu ~ 0.3 at the bottom: the test can tell
    ++checked;
    break;
  }
  CHECK(checked > 0);

  // Maxwellian velocities: per component kurtosis 3, and <c^4>/<c^2>^2 = 2 for the 2D speed.
  const auto& q = box.particles();
  const double N = static_cast<double>(q.size());
  double x2 = 0, x4 = 0, z2 = 0, z4 = 0, c4 = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double a = q.vx[i] * q.vx[i], b = q.vz[i] * q.vz[i];
    x2 += a, x4 += a * a, z2 += b, z4 += b * b, c4 += (a + b) * (a + b);
  }
  const double kx = x4 / N / (x2 / N * x2 / N), kz = z4 / N / (z2 / N * z2 / N);
  const double k2 = c4 / N / ((x2 + z2) / N * (x2 + z2) / N);
  // Standard errors of the kurtosis of N Gaussian samples: sqrt(24 / N); of <c^4>/<c^2>^2: sqrt(4 / N).
  INFO("kurtosis x " << kx << ", z " << kz << ", 2D " << k2 << " from " << N << " disks");
  CHECK(std::abs(kx - 3) < 4 * std::sqrt(24 / N));
  CHECK(std::abs(kz - 3) < 4 * std::sqrt(24 / N));
  CHECK(std::abs(k2 - 2) < 4 * std::sqrt(4 / N));
  CHECK(x2 / N == Approx(z2 / N).epsilon(4 * std::sqrt(4 / N)));
}
