// The run schedule both counting levels use (core/run/run_schedule.hpp): trigger times exactly
// first + k step, the counts per cycle, T_bed's samples at the centres of its phase bins with and
// without profiles, the schedules a level splits it into together the whole, the tie rule, the snapshot cadence spread
// evenly, and the closure samples' jitter drawn anew each cycle, unbiased for a known integral.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <vector>

#include "core/io/scene_io.hpp"
#include "core/model/piston.hpp"
#include "core/run/run_schedule.hpp"

using namespace vgas;

namespace {

struct Fired {
  Trigger kind;
  long long index;
  double time;
};

// Every trigger of `s` before `until`, in the order the schedule hands them out.
std::vector<Fired> fire(RunSchedule s, double until) {
  std::vector<Fired> out;
  while (s.next_time() < until) {
    const RunSchedule::Due d = s.next();
    REQUIRE(d.time == s.next_time());
    out.push_back({d.kind, d.index, d.time});
    s.advance();
  }
  return out;
}

const std::vector<std::string> everything = {"measure.profiles.bins=20", "measure.snapshots.phase=0.3",
                                             "measure.closure.bins=20", "measure.closure.phase_bins=8",
                                             "measure.closure.samples=3", "measure.movie_frames=10",
                                             "measure.time_series.interval=0.0037", "run.transient=3"};

}  // namespace

TEST_CASE("run schedule: each trigger at first + k step exactly, as many per cycle as the rule says", "[core][schedule]") {
  for (const char* waveform : {"parabolic", "sine"}) {
    INFO(waveform);
    std::vector<std::string> set = everything;
    set.push_back(std::string("piston.waveform=") + waveform);
    const Scene s = default_scene(set);
    const double tau = s.period();
    const int cycles = 12;
    const std::vector<Fired> all = fire(RunSchedule(s), cycles * tau);
    double phase0 = piston_lowest_phase(s.piston_motion());
    const double snapshot_offset = std::fmod(0.3 + phase0, 1.0);
    std::map<Trigger, long long> seen, index;
    for (const Fired& f : all) {
      const long long k = f.index;
      switch (f.kind) {
        case Trigger::cycle_end: CHECK(f.time == tau + static_cast<double>(k) * tau); break;
        // Both waveforms' phase 0 is a multiple of 1/16 of the period, so both grids start half a
        // spacing after t = 0.
        case Trigger::bed_sample: CHECK(f.time == 0.5 * (tau / 16) + static_cast<double>(k) * (tau / 16)); break;
        case Trigger::profile_sample: CHECK(f.time == 0.5 * (tau / 64) + static_cast<double>(k) * (tau / 64)); break;
        case Trigger::series_sample: CHECK(f.time == static_cast<double>(k) * 0.0037); break;
        case Trigger::phase_sample: CHECK(f.time == snapshot_offset * tau + static_cast<double>(k) * tau); break;
        case Trigger::movie_frame: CHECK(f.time == s.movie_frame_time(0) + static_cast<double>(k) * (tau / 10)); break;
        case Trigger::closure_boundary: CHECK(f.time == phase0 * tau + static_cast<double>(k) * (tau / 8)); break;
        case Trigger::closure_sample: {
          // Inside its own spacing: the jitter is a fraction of it.
          const double spacing = tau / 24, from = phase0 * tau + static_cast<double>(k) * spacing;
          CHECK(f.time >= from);
          CHECK(f.time < from + spacing);
          break;
        }
      }
      // Each trigger's index counts its own firings.
      CHECK(k == index[f.kind]++);
      ++seen[f.kind];
    }
    // Per cycle (12 cycles): 16 T_bed and 64 profile samples, one phase sample, 8 windows of 3 samples
    // each, the time series every 3.7 ms, the 10 movie frames of one cycle.
    CHECK(seen[Trigger::cycle_end] == cycles - 1);  // the 12th ends at 12 tau, not before it
    CHECK(seen[Trigger::bed_sample] == 16 * cycles);
    CHECK(seen[Trigger::profile_sample] == 64 * cycles);
    CHECK(seen[Trigger::phase_sample] == cycles);
    CHECK(seen[Trigger::closure_sample] == 24 * cycles - (phase0 > 0 ? 18 : 0));  // the sine's phase 0 is at 3/4 tau
    CHECK(seen[Trigger::series_sample] == static_cast<long long>(std::ceil(cycles * tau / 0.0037)));
    CHECK(seen[Trigger::movie_frame] == 10);
    // The schedule is sorted in time.
    for (std::size_t i = 1; i < all.size(); ++i) CHECK(all[i].time >= all[i - 1].time);
  }
}

TEST_CASE("run schedule: T_bed's samples at the centres of its 16 phase bins, the same times with and without profiles",
          "[core][schedule]") {
  // T_bed's estimator depends on where in its phase bin it samples (0.1-0.3%): an output switch
  // must not move it (docs/validation/2026-12-24-tbed-phases.md).
  const int cycles = 5;
  for (const std::string& waveform : waveform_keys()) {
    INFO(waveform);
    std::vector<double> bed_times[2];
    for (bool profiles : {false, true}) {
      INFO("profiles " << profiles);
      const std::vector<std::string> set = {"piston.waveform=" + waveform, "piston.frequency=20"};
      const Scene s = profiles ? default_scene(set) : parse_scene("[grains]\nlayers = 2\n", "plain.toml", set);
      REQUIRE(s.measure.profiles.has_value() == profiles);
      REQUIRE(s.period() == 1.0 / 20);
      const double tau = s.period();
      CHECK(RunSchedule::bed_samples(s).spacing == tau / 16);
      CHECK(RunSchedule::profile_samples(s).spacing == tau / 64);
      std::vector<int> per_bin(16 * cycles, 0), per_profile_bin(64 * cycles, 0);
      for (const Fired& f : fire(RunSchedule(s, {Trigger::bed_sample, Trigger::profile_sample}), cycles * tau)) {
        // Where in its bin of the piston's phase (0 = lowest) each sample sits: the centre, 1/2.
        const int bins = f.kind == Trigger::bed_sample ? 16 : 64;
        const double u = s.piston_phase(f.time) * bins;
        const int bin = static_cast<int>(u);
        CHECK(u - bin == Approx(0.5).margin(1e-9));
        const int cycle = static_cast<int>(f.time / tau);
        if (f.kind == Trigger::bed_sample) {
          ++per_bin[cycle * 16 + bin];
          bed_times[profiles].push_back(f.time);
        } else {
          ++per_profile_bin[cycle * 64 + bin];
        }
      }
      for (int n : per_bin) CHECK(n == 1);
      for (int n : per_profile_bin) CHECK(n == (profiles ? 1 : 0));
      // A schedule of the profiles' own samples (DSMC's reads) holds none without profiles.
      const RunSchedule own(s, {Trigger::profile_sample});
      CHECK(own.next_time() == (profiles ? 0.5 * (tau / 64) : std::numeric_limits<double>::infinity()));
    }
    // The same times bit for bit: T_bed reads the same states whatever else is asked.
    REQUIRE(bed_times[0].size() == 16u * cycles);
    CHECK(bed_times[0] == bed_times[1]);
  }
}

TEST_CASE("run schedule: the schedules a level splits it into hand out the whole, bit for bit", "[core][schedule]") {
  const Scene s = default_scene(everything);
  const double until = 7 * s.period();
  const std::vector<Fired> all = fire(RunSchedule(s), until);
  // DSMC's split (dsmc/vibrated_box.hpp): the stops, the reads, the closure samples.
  std::vector<Fired> parts;
  for (TriggerSet kinds : {TriggerSet{Trigger::cycle_end, Trigger::bed_sample, Trigger::closure_boundary},
                           TriggerSet{Trigger::profile_sample, Trigger::series_sample, Trigger::phase_sample, Trigger::movie_frame},
                           TriggerSet{Trigger::closure_sample}})
    for (const Fired& f : fire(RunSchedule(s, kinds), until)) parts.push_back(f);
  REQUIRE(parts.size() == all.size());
  auto key = [](const Fired& f) { return std::make_tuple(f.time, static_cast<int>(f.kind), f.index); };
  std::sort(parts.begin(), parts.end(), [&](const Fired& a, const Fired& b) { return key(a) < key(b); });
  std::vector<Fired> sorted = all;
  std::sort(sorted.begin(), sorted.end(), [&](const Fired& a, const Fired& b) { return key(a) < key(b); });
  for (std::size_t i = 0; i < all.size(); ++i) {
    CHECK(parts[i].time == sorted[i].time);
    CHECK(parts[i].kind == sorted[i].kind);
    CHECK(parts[i].index == sorted[i].index);
  }
  // next_time_of: the next T_bed sample while a profile sample is due.
  RunSchedule grid(s, {Trigger::bed_sample, Trigger::profile_sample});
  REQUIRE(grid.next().kind == Trigger::profile_sample);  // at tau / 128, T_bed's first at tau / 32
  CHECK(grid.next_time_of(Trigger::bed_sample) == 0.5 * (s.period() / 16));
  grid.advance();
  grid.advance();
  REQUIRE(grid.next().kind == Trigger::bed_sample);  // tau / 32, between the profiles' second and third
  CHECK(grid.next_time_of(Trigger::profile_sample) == 2.5 * (s.period() / 64));
  CHECK(grid.next_time_of(Trigger::cycle_end) == std::numeric_limits<double>::infinity());
}

TEST_CASE("run schedule: with a tie, a closure boundary on a cycle's end comes first", "[core][schedule]") {
  // 17.3 Hz: the boundaries' and the cycle ends' times differ by round-off at some cycle ends.
  const Scene s = default_scene({"measure.closure.phase_bins=16", "piston.frequency=17.3"});
  const double tau = s.period();
  auto flips = [&](double tie) {
    int ends = 0, flipped = 0;
    Fired prev{Trigger::cycle_end, -1, 0.0};
    for (const Fired& f : fire(RunSchedule(s, {Trigger::cycle_end, Trigger::closure_boundary}, tie), 300.5 * tau)) {
      if (f.kind == Trigger::cycle_end) {
        ++ends;
        // The boundary of the next cycle's window 0, at the same time up to round-off.
        if (prev.kind != Trigger::closure_boundary || prev.index != 16LL * ends) ++flipped;
        else CHECK(std::abs(prev.time - f.time) < 1e-12 * tau);
      }
      prev = f;
    }
    CHECK(ends == 300);
    return flipped;
  };
  CHECK(flips(1e-9 * tau) == 0);
  CHECK(flips(0.0) > 0);  // exact times order by their round-off (the particle engine's window then closes after the cycle)
}

TEST_CASE("snapshot cadence: count snapshots spread evenly over the measured cycles, one in each share", "[core][schedule]") {
  for (int cycles : {1, 7, 20, 40, 200, 401}) {
    for (int count : {1, 2, 3, 4, 7, 11, 15, 20, 50}) {
      INFO(count << " snapshots over " << cycles << " cycles");
      const SnapshotCadence cadence(count, cycles);
      // One phase sample per measured cycle; sometimes (the 1-ulp flip) a cycle is skipped.
      for (int skip : {0, 5}) {
        std::vector<int> taken;
        for (int m = 0; m < cycles; ++m) {
          if (skip > 0 && m % skip == 3) continue;
          if (cadence.due(m, static_cast<int>(taken.size()))) taken.push_back(m);
        }
        if (count <= cycles && skip == 0) {
          REQUIRE(static_cast<int>(taken.size()) == count);
          for (int j = 0; j < count; ++j) {
            // In its own share of the measured cycles, [j, j + 1) x cycles / count.
            CHECK(taken[j] * static_cast<long long>(count) >= static_cast<long long>(j) * cycles);
            CHECK(taken[j] * static_cast<long long>(count) < static_cast<long long>(j + 1) * cycles);
          }
        }
        CHECK(static_cast<int>(taken.size()) <= count);
        if (count <= cycles && skip > 0) CHECK(static_cast<int>(taken.size()) >= count - 1 - count / skip);
      }
      // Where count divides cycles, the particle level's former rule spacing / 2 + j spacing.
      if (cycles % count == 0)
        for (int j = 0; j < count; ++j) CHECK(cadence.cycle_of(j) == cycles / count / 2 + j * (cycles / count));
    }
  }
  CHECK_FALSE(SnapshotCadence(0, 20).due(5, 0));
}

TEST_CASE("run schedule: the closure samples' jitter is drawn anew each cycle and unbiased", "[core][schedule]") {
  const Scene s = default_scene({"measure.closure.phase_bins=4", "measure.closure.samples=2", "run.seed=7"});
  const double tau = s.period(), spacing = tau / 8;
  RunSchedule samples(s, {Trigger::closure_sample});
  CHECK(samples.closure_sample_weight() == spacing);
  // f(t) = 1 on the first 30% of each spacing, 0 elsewhere: its integral over a cycle is 0.3 tau;
  // a fixed offset reads 0 or tau every cycle, a fresh uniform one is right on average.
  const int cycles = 4000;
  double sum = 0, sum2 = 0;
  std::vector<double> jitters;
  for (int c = 0; c < cycles; ++c) {
    double integral = 0, jitter = -1;
    for (int k = 0; k < 8; ++k) {
      const RunSchedule::Due d = samples.next();
      REQUIRE(d.index == 8LL * c + k);
      const double u = (d.time - static_cast<double>(d.index) * spacing) / spacing;  // phase 0 at t = 0 (parabolic)
      if (k == 0) jitter = u;
      CHECK(u == Approx(jitter).margin(1e-6));  // one offset for the whole cycle
      integral += (u < 0.3 ? 1.0 : 0.0) * samples.closure_sample_weight();
      samples.advance();
    }
    jitters.push_back(jitter);
    sum += integral, sum2 += integral * integral;
  }
  const double mean = sum / cycles, sd = std::sqrt(std::max(0.0, sum2 / cycles - mean * mean));
  const double stderr_mean = sd / std::sqrt(double(cycles));
  CHECK(std::abs(mean - 0.3 * tau) < 4 * stderr_mean);
  CHECK(sd == Approx(tau * std::sqrt(0.3 * 0.7)).epsilon(0.05));  // each cycle reads 0 or tau: redrawn, not fixed
  // The offsets are uniform on [0, 1): their mean and variance (errors from n = 4000 draws).
  double m = 0, v = 0;
  for (double j : jitters) m += j / cycles;
  for (double j : jitters) v += (j - m) * (j - m) / cycles;
  CHECK(std::abs(m - 0.5) < 4 * std::sqrt(1.0 / 12 / cycles));
  CHECK(std::abs(v - 1.0 / 12) < 4 * std::sqrt(1.0 / 180 / cycles));
  // Their own stream: the same seed gives the same offsets, another seed others.
  RunSchedule again(s, {Trigger::closure_sample});
  RunSchedule other(default_scene({"measure.closure.phase_bins=4", "measure.closure.samples=2", "run.seed=8"}),
                    {Trigger::closure_sample});
  CHECK(again.next_time() == jitters[0] * spacing);
  CHECK(other.next_time() != again.next_time());
}
