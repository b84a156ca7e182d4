// ProfileAccumulator (n, T_x, T_z, u_z, T, T_bed with batch errors) and the clustering measure
// (docs/physics.md §3) on synthetic samples with known answers.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "core/run/profile_grid.hpp"

using namespace vgas;

namespace {
constexpr double z_lo = 0.0, z_hi = 0.1, width = 0.2, mass = 3e-5;
constexpr int bins = 10;
constexpr double dz = (z_hi - z_lo) / bins;
double centre(int b) { return z_lo + (b + 0.5) * dz; }
// Known per-bin moments of the deterministic test: count, |v_x|, mean v_z, spread of v_z.
int count_in(int b) { return b + 1; }
double vx_of(int b) { return 0.1 + 0.05 * b; }
double uz_of(int b) { return -0.2 + 0.04 * b; }
double cz_of(int b) { return 0.3 - 0.02 * b; }
}  // namespace

TEST_CASE("profiles: known samples give the expected n, T_x, T_z, u_z, T", "[profiles]") {
  ProfileAccumulator acc(z_lo, z_hi, bins, width, mass);
  CHECK(acc.bins() == bins);
  const double dt = 1e-3;
  for (int batch = 0; batch < 20; ++batch) {
    for (int sample = 0; sample < 30; ++sample) {
      for (int b = 0; b < bins; ++b) {
        // count_in(b) pairs: (+vx, uz + cz) and (-vx, uz - cz), anywhere inside the bin.
        for (int k = 0; k < count_in(b); ++k) {
          const double z = z_lo + (b + (k + 0.5) / count_in(b)) * dz;
          acc.add(z, vx_of(b), uz_of(b) + cz_of(b), dt);
          acc.add(z, -vx_of(b), uz_of(b) - cz_of(b), dt);
        }
      }
      // Samples outside the grid are ignored.
      acc.add(z_hi + 1e-3, 5.0, 5.0, dt);
      acc.add(z_lo - 1e-3, 5.0, 5.0, dt);
      acc.add_time(dt);
    }
    acc.next_batch();
  }
  const auto sets = acc.result();
  REQUIRE(sets.size() == 1);
  const ProfileSet& p = sets[0];
  REQUIRE(p.z.size() == static_cast<std::size_t>(bins));
  double num = 0, den = 0;
  for (int b = 0; b < bins; ++b) {
    INFO("bin " << b);
    CHECK(p.z[b] == Approx(centre(b)).epsilon(1e-14));
    const double n = 2.0 * count_in(b) / (width * dz);  // disks per m^2, present all the time
    const double Tx = mass * vx_of(b) * vx_of(b), Tz = mass * cz_of(b) * cz_of(b);
    CHECK(p.field.at("n")[b] == Approx(n).epsilon(1e-12));
    CHECK(p.field.at("u_z")[b] == Approx(uz_of(b)).epsilon(1e-12));
    CHECK(p.field.at("T_x")[b] == Approx(Tx).epsilon(1e-12));
    CHECK(p.field.at("T_z")[b] == Approx(Tz).epsilon(1e-9));
    CHECK(p.field.at("T")[b] == Approx(0.5 * (Tx + Tz)).epsilon(1e-9));
    // Identical batches: zero scatter.
    CHECK(p.field_stderr.at("n")[b] == Approx(0.0).margin(1e-9 * n));
    CHECK(p.field_stderr.at("T")[b] == Approx(0.0).margin(1e-9 * Tx));
    num += n * 0.5 * (Tx + Tz);
    den += n;
  }
  const Estimate Tbed = acc.bed_temperature();
  CHECK(Tbed.value == Approx(num / den).epsilon(1e-9));
  CHECK(Tbed.stderr_ == Approx(0.0).margin(1e-9 * Tbed.value));
}

TEST_CASE("profiles: empty bins and no batches give NaN, not garbage", "[profiles]") {
  ProfileAccumulator acc(z_lo, z_hi, bins, width, mass);
  auto none = acc.result();
  REQUIRE(none.size() == 1);
  CHECK(std::isnan(none[0].field.at("n")[0]));
  acc.add(centre(3), 0.1, 0.1, 1.0);
  acc.add_time(1.0);
  acc.next_batch();
  acc.add(centre(3), 0.1, 0.1, 1.0);
  acc.add_time(1.0);
  acc.next_batch();
  const auto one = acc.result();
  CHECK(one[0].field.at("n")[0] == 0.0);  // an empty bin has zero density ...
  CHECK(std::isnan(one[0].field.at("T")[0]));  // ... and no temperature
  CHECK(one[0].field.at("n")[3] == Approx(1.0 / (width * dz)));
  CHECK(one[0].field.at("T_z")[3] == Approx(0.0).margin(1e-20));
}

TEST_CASE("profiles: phase bins keep their own profiles, and the time average combines them", "[profiles]") {
  ProfileAccumulator acc(z_lo, z_hi, bins, width, mass, 2);
  const double dt = 1e-3;
  for (int batch = 0; batch < 10; ++batch) {
    for (int sample = 0; sample < 10; ++sample) {
      // First half of the cycle: 4 disks in bin 2 at v_x = +-0.1; second half: 2 disks in bin 7 at v_x = +-0.3.
      for (int k = 0; k < 2; ++k) acc.add(centre(2), 0.1, 0.0, dt, 0.25), acc.add(centre(2), -0.1, 0.0, dt, 0.25);
      acc.add_time(dt, 0.25);
      acc.add(centre(7), 0.3, 0.0, dt, 0.75), acc.add(centre(7), -0.3, 0.0, dt, 0.75);
      acc.add_time(dt, 0.75);
    }
    acc.next_batch();
  }
  const auto sets = acc.result();
  REQUIRE(sets.size() == 3);
  CHECK(sets[1].phase_lo == 0.0);
  CHECK(sets[1].phase_hi == 0.5);
  CHECK(sets[2].phase_lo == 0.5);
  CHECK(sets[2].phase_hi == 1.0);
  const double cell = width * dz;
  CHECK(sets[1].field.at("n")[2] == Approx(4 / cell));
  CHECK(sets[1].field.at("n")[7] == 0.0);
  CHECK(sets[2].field.at("n")[7] == Approx(2 / cell));
  CHECK(sets[2].field.at("n")[2] == 0.0);
  CHECK(sets[0].field.at("n")[2] == Approx(2 / cell));  // present half of the time
  CHECK(sets[0].field.at("n")[7] == Approx(1 / cell));
  CHECK(sets[1].field.at("T_x")[2] == Approx(mass * 0.01));
  CHECK(sets[2].field.at("T_x")[7] == Approx(mass * 0.09));
  CHECK(sets[0].field.at("T_x")[7] == Approx(mass * 0.09));
}

TEST_CASE("profiles: the batch standard errors match the actual scatter", "[profiles][slow]") {
  // Poisson numbers of disks per bin with Maxwellian velocities (T/m = 0.04, drift 0.1 m/s).
  std::mt19937_64 rng(123);
  std::normal_distribution<double> gauss(0.0, 0.2);
  const int repetitions = 300;
  std::vector<double> lambda(bins);
  for (int b = 0; b < bins; ++b) lambda[b] = 2.0 + b;
  std::vector<double> sum(bins), sum2(bins), reported(bins), sumT(bins), sumT2(bins), reportedT(bins);
  for (int r = 0; r < repetitions; ++r) {
    ProfileAccumulator acc(z_lo, z_hi, bins, width, mass);
    for (int batch = 0; batch < 20; ++batch) {
      for (int sample = 0; sample < 20; ++sample) {
        for (int b = 0; b < bins; ++b) {
          const int k = std::poisson_distribution<int>(lambda[b])(rng);
          for (int i = 0; i < k; ++i) acc.add(centre(b), gauss(rng), 0.1 + gauss(rng), 1.0);
        }
        acc.add_time(1.0);
      }
      acc.next_batch();
    }
    const ProfileSet p = acc.result()[0];
    for (int b = 0; b < bins; ++b) {
      const double n = p.field.at("n")[b], T = p.field.at("T_x")[b];
      sum[b] += n, sum2[b] += n * n, reported[b] += std::pow(p.field_stderr.at("n")[b], 2);
      sumT[b] += T, sumT2[b] += T * T, reportedT[b] += std::pow(p.field_stderr.at("T_x")[b], 2);
    }
  }
  double ratio_n = 0, ratio_T = 0;
  for (int b = 0; b < bins; ++b) {
    const double mean = sum[b] / repetitions, var = sum2[b] / repetitions - mean * mean;
    const double exact = lambda[b] / (width * dz);
    // Unbiased within 4 standard errors of the mean over repetitions.
    CHECK(std::abs(mean - exact) < 4 * std::sqrt(var / repetitions));
    const double meanT = sumT[b] / repetitions, varT = sumT2[b] / repetitions - meanT * meanT;
    CHECK(std::abs(meanT - mass * 0.04) < 4 * std::sqrt(varT / repetitions) + 1e-3 * mass * 0.04);
    ratio_n += reported[b] / repetitions / var / bins;
    ratio_T += reportedT[b] / repetitions / varT / bins;
  }
  // Each variance ratio has a relative error ~ sqrt(2/300); averaged over 10 bins ~ 2.6%.
  CHECK(ratio_n == Approx(1.0).margin(0.12));
  CHECK(ratio_T == Approx(1.0).margin(0.12));
}

TEST_CASE("clustering: ~1 for uniform random positions, >> 1 for a cluster", "[profiles]") {
  std::mt19937_64 rng(2024);
  const int N = 300, columns = 20, draws = 4000;
  std::uniform_real_distribution<double> U(0.0, width);
  double sum2 = 0, sum4 = 0, sum_c = 0, sum_q = 0;
  for (int i = 0; i < draws; ++i) {
    std::vector<double> x(N);
    for (double& xi : x) xi = U(rng);
    const Clustering c = clustering_measure(x, width, columns);
    sum2 += c.contrast * c.contrast;
    sum4 += std::pow(c.contrast, 4);
    sum_c += c.contrast;
    sum_q += c.densest_quarter_fraction;
  }
  // E[contrast^2] = 1 exactly for multinomial counts; E[contrast] is ~1 - 1/(4(c-1)) by Jensen.
  const double mean2 = sum2 / draws, err2 = std::sqrt((sum4 / draws - mean2 * mean2) / draws);
  CHECK(mean2 == Approx(1.0).margin(4 * err2));
  CHECK(sum_c / draws == Approx(1.0).margin(0.03));
  CHECK(sum_q / draws > 0.25);
  CHECK(sum_q / draws < 0.35);

  // A cluster: every disk within 2 of the 20 columns.
  std::vector<double> cluster(N);
  std::uniform_real_distribution<double> narrow(0.31 * width, 0.31 * width + 0.1 * width);
  for (double& xi : cluster) xi = narrow(rng);
  const Clustering c = clustering_measure(cluster, width, columns);
  // Counts: at most 3 columns non-empty -> cv >= sqrt((c/3 - 1) c / (c - 1)), i.e. contrast >= 2.3 sqrt(N/c).
  CHECK(c.contrast > 2.0 * std::sqrt(double(N) / columns));
  CHECK(c.contrast > 5.0);
  CHECK(c.densest_quarter_fraction == 1.0);
  // Periodic: shifting every position by a box width changes nothing.
  std::vector<double> shifted = cluster;
  for (double& xi : shifted) xi -= 3 * width;
  CHECK(clustering_measure(shifted, width, columns).contrast == Approx(c.contrast));
  // Degenerate input.
  CHECK(clustering_measure({}, width, columns).contrast == 0.0);
}

// A DSMC measure on N_sim = 16 N simulated disks, rescaled to the N real ones, must read what a
// measure on N disks of the same density field reads (core/run/profile_grid.hpp, real_disk_contrast):
// E[contrast^2] of a field with a dense third and a dilute rest, over many draws each.
TEST_CASE("clustering: the contrast of simulated disks rescaled to the real count matches the real count's", "[profiles]") {
  std::mt19937_64 rng(77);
  const int N = 200, per_real = 16, columns = 20, draws = 3000;
  // Density 3x higher on x < width / 3: a disk lands there with probability 3/5.
  std::bernoulli_distribution dense(0.6);
  std::uniform_real_distribution<double> in_dense(0.0, width / 3), in_dilute(width / 3, width);
  auto mean_square = [&](int disks, int real) {
    double s2 = 0, s4 = 0;
    for (int i = 0; i < draws; ++i) {
      std::vector<double> x(disks);
      for (double& xi : x) xi = dense(rng) ? in_dense(rng) : in_dilute(rng);
      const double c = real_disk_contrast(clustering_measure(x, width, columns).contrast, disks, real);
      s2 += c * c;
      s4 += c * c * c * c;
    }
    const double m = s2 / draws;
    return std::pair{m, std::sqrt((s4 / draws - m * m) / draws)};
  };
  // Exactly, for multinomial counts with column probabilities p_j: E[contrast^2] =
  // c / (N (c - 1)) sum_j [N p_j (1 - p_j) + N^2 (p_j - 1/c)^2] (1 for uniform p_j = 1/c).
  double expected = 0;
  for (int j = 0; j < columns; ++j) {
    const double a = double(j) / columns, b = double(j + 1) / columns;  // in units of the width
    const double in_dense_part = std::max(0.0, std::min(b, 1.0 / 3) - a), in_dilute_part = (b - a) - in_dense_part;
    const double p = 0.6 * in_dense_part * 3 + 0.4 * in_dilute_part * 1.5;
    expected += N * p * (1 - p) + double(N) * N * (p - 1.0 / columns) * (p - 1.0 / columns);
  }
  expected *= double(columns) / (double(N) * (columns - 1));  // 4.2
  const auto [real, real_err] = mean_square(N, N);
  const auto [rescaled, rescaled_err] = mean_square(per_real * N, N);
  const auto [raw, raw_err] = mean_square(per_real * N, per_real * N);
  INFO("E[contrast^2]: expected " << expected << "; N disks " << real << " +- " << real_err << ", 16 N rescaled "
                                  << rescaled << " +- " << rescaled_err << ", 16 N raw " << raw << " +- " << raw_err);
  CHECK(std::abs(real - expected) < 4 * real_err);
  CHECK(std::abs(rescaled - expected) < 4 * rescaled_err);
  CHECK(raw > 5 * expected);  // unrescaled, the field's variation counts 16 x: about 52
  CHECK(real_disk_contrast(1.7, 300, 300) == Approx(1.7));
  CHECK(real_disk_contrast(0.1, 100, 400) == 0.0);  // fewer simulated than real: cannot go below 0
}

namespace {
// A bed oscillating coherently with the piston: at sampling phase (j + 1/2)/16 every disk of bin b
// moves with u(j, b) = U sin(2 pi (j + 1/2)/16 + 0.3 b), plus thermal velocities +-a (x), +-c (z)
// in symmetric pairs, so the thermal energy per disk is m (a^2 + c^2) / 2 = T exactly.
constexpr int nodes = 16;
constexpr double U = 0.8, a_th = 0.15, c_th = 0.25;
double phase_of(int j) { return (j + 0.5) / nodes; }
double coherent_u(int j, int b) { return U * std::sin(2 * M_PI * phase_of(j) + 0.3 * b); }
void feed_oscillating_bed(ProfileAccumulator& acc, int cycles) {
  const double dt = 1e-3;
  for (int c = 0; c < cycles; ++c) {
    for (int j = 0; j < nodes; ++j) {
      for (int b = 2; b < 7; ++b)
        for (int k = 0; k < count_in(b); ++k)
          for (double sx : {-1.0, 1.0})
            for (double sz : {-1.0, 1.0}) acc.add(centre(b), sx * a_th, coherent_u(j, b) + sz * c_th, dt, phase_of(j));
      acc.add_time(dt, phase_of(j));
    }
    acc.next_batch();
  }
}
}  // namespace

TEST_CASE("profiles: T_bed is the thermal part, a coherent oscillation u(phase) is not counted", "[profiles]") {
  const double T = 0.5 * mass * (a_th * a_th + c_th * c_th);
  // The mean flow's energy per disk, (m/2) <u^2> over the disks and the sampling phases.
  double flow = 0, disks = 0, within = 0;
  for (int b = 2; b < 7; ++b)
    for (int j = 0; j < nodes; ++j) {
      flow += count_in(b) * 0.5 * mass * coherent_u(j, b) * coherent_u(j, b);
      disks += count_in(b);
      // Two sampling phases per bin of 8: the energy of u about the bin's mean, ((u1 - u2) / 2)^2.
      if (j % 2 == 0) within += 2 * count_in(b) * 0.5 * mass * std::pow(0.5 * (coherent_u(j, b) - coherent_u(j + 1, b)), 2);
    }
  flow /= disks, within /= disks;
  REQUIRE(flow > 0.5 * T);  // a strong oscillation: the old definition would be far off

  ProfileAccumulator resolved(z_lo, z_hi, bins, width, mass, nodes);
  feed_oscillating_bed(resolved, 12);
  const Estimate Tbed = resolved.bed_temperature();
  CHECK(Tbed.value == Approx(T).epsilon(1e-12));
  CHECK(Tbed.stderr_ == Approx(0.0).margin(1e-9 * T));  // identical cycles: no scatter

  // The time-averaged mean flow u(z) (no phase bins): T + (m/2) <u^2>, the old definition.
  ProfileAccumulator averaged(z_lo, z_hi, bins, width, mass, 0);
  feed_oscillating_bed(averaged, 12);
  double mean_u2 = 0;  // the time average's own mean flow is not exactly zero per bin: subtract it
  for (int b = 2; b < 7; ++b) {
    double u = 0;
    for (int j = 0; j < nodes; ++j) u += coherent_u(j, b) / nodes;
    mean_u2 += count_in(b) * nodes * 0.5 * mass * u * u;
  }
  mean_u2 /= disks;
  CHECK(averaged.bed_temperature().value == Approx(T + flow - mean_u2).epsilon(1e-12));
  CHECK(averaged.bed_temperature().value > T + 0.5 * T);

  // Coarser phase bins (8: two sampling phases each) keep u's variation within each bin.
  ProfileAccumulator coarse(z_lo, z_hi, bins, width, mass, nodes / 2);
  feed_oscillating_bed(coarse, 12);
  CHECK(coarse.bed_temperature().value == Approx(T + within).epsilon(1e-12));
}

TEST_CASE("profiles: the phase-resolved T_bed's error matches its scatter", "[profiles][slow]") {
  // Gaussian thermal velocities (T/m = 0.04 per direction) about a coherent u(phase); Poisson
  // numbers of disks per bin. Over repetitions the stated error must match the scatter.
  std::mt19937_64 rng(321);
  std::normal_distribution<double> gauss(0.0, 0.2);
  const int repetitions = 300, phase_bins = 8;
  double sum = 0, sum2 = 0, stated = 0;
  for (int r = 0; r < repetitions; ++r) {
    ProfileAccumulator acc(z_lo, z_hi, bins, width, mass, phase_bins);
    for (int cycle = 0; cycle < 20; ++cycle) {
      for (int j = 0; j < phase_bins; ++j) {
        const double phase = (j + 0.5) / phase_bins;
        for (int b = 0; b < bins; ++b) {
          const int k = std::poisson_distribution<int>(2.0 + b)(rng);
          const double u = U * std::sin(2 * M_PI * phase + 0.3 * b);
          for (int i = 0; i < k; ++i) acc.add(centre(b), gauss(rng), u + gauss(rng), 1.0, phase);
        }
        acc.add_time(1.0, phase);
      }
      acc.next_batch();
    }
    const Estimate T = acc.bed_temperature();
    sum += T.value, sum2 += T.value * T.value, stated += T.stderr_ * T.stderr_;
  }
  const double mean = sum / repetitions, var = sum2 / repetitions - mean * mean;
  // Each (z, phase) bin's spread of v_z about its own sample mean is low by one sample's worth,
  // (n - 1) sigma^2 of n samples: T_z is low by 80 bins / 10400 samples expected, T by half that.
  const double samples = 20.0 * phase_bins * (2.0 * bins + bins * (bins - 1) / 2.0);
  const double T_expected = mass * 0.04 * (1 - 0.5 * bins * phase_bins / samples);
  CHECK(std::abs(mean - T_expected) < 4 * std::sqrt(var / repetitions));
  // A variance ratio over 300 repetitions has the relative error sqrt(2/300) = 8%.
  CHECK(stated / repetitions / var == Approx(1.0).margin(4 * std::sqrt(2.0 / repetitions)));
}
