#include "core/run/memory_estimate.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>

#include "core/run/profile_grid.hpp"
#include "core/scene/scene_error.hpp"

namespace vgas {

double MemoryEstimate::bytes() const {
  double sum = 0;
  for (const auto& t : terms) sum += t.bytes;
  return sum;
}

const MemoryTerm& MemoryEstimate::largest() const {
  return *std::max_element(terms.begin(), terms.end(), [](const MemoryTerm& a, const MemoryTerm& b) { return a.bytes < b.bytes; });
}

int longest_measurement(const Scene& s) { return s.run.rel_error ? s.run.max_cycles : s.run.cycles; }

void add_measurement_terms(const Scene& s, double frame_disks, double series_samples, const BedGrid& bed, MemoryEstimate& m) {
  const double cycles = longest_measurement(s);
  const auto& me = s.measure;
  // What a Result holds is held twice when it is written: the Result and its HDF5 image, built in
  // memory (core/io/hdf5_util.hpp).
  constexpr double written = 2;
  // Profiles: per set (the time average, then one per phase bin) up to max_blocks closed blocks and
  // the open one, each 4 doubles per bin; the Result's set has z and 5 fields with their errors.
  // Both counting levels always keep their T_bed grid (`bed`), which the Result does not hold.
  const double blocks = std::min(cycles, double(ProfileAccumulator::max_blocks)) + 1;
  const double bed_sets = 1.0 + bed.phase_bins;
  // Its blocks grow with the measured cycles, up to max_blocks: run.cycles is the key that sizes it.
  m.add("run.cycles", fmt::format("the T_bed grid of {} bins x {:.3g} phase sets", bed.z_bins, bed_sets),
        bed_sets * bed.z_bins * sizeof(double) * 4 * blocks);
  if (me.profiles) {
    const double bins = me.profiles->bins, sets = 1.0 + me.profiles->phase_bins;
    m.add("measure.profiles", fmt::format("profiles of {:.3g} bins x {:.3g} phase sets", bins, sets),
          sets * bins * sizeof(double) * (4 * blocks + 11 * written));
  }
  // Snapshots (at most one per measured cycle) and movie frames: x and z per disk.
  const double frames = (me.snapshots ? std::min<double>(me.snapshots->count, cycles) : 0) + me.movie_frames;
  if (frames > 0)
    m.add(me.snapshots ? "measure.snapshots" : "measure.movie_frames",
          fmt::format("{:.3g} frames of {:.3g} disks", frames, frame_disks), frames * frame_disks * 2 * sizeof(double) * written);
  // Time series: t and 4 values per sample, twice that for the vectors' growth.
  if (me.time_series && series_samples > 0)
    m.add("measure.time_series", fmt::format("{:.3g} time-series samples", series_samples),
          series_samples * 5 * sizeof(double) * (2 + written));
}

double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

std::string format_bytes(double b) {
  constexpr double kib = 1024.0, mib = kib * 1024, gib = mib * 1024, tib = gib * 1024;
  if (b >= tib) return fmt::format("{:.3g} TiB", b / tib);
  if (b >= gib) return fmt::format("{:.3g} GiB", b / gib);
  if (b >= mib) return fmt::format("{:.3g} MiB", b / mib);
  return fmt::format("{:.3g} kiB", b / kib);
}

void refuse_above_memory(const Scene& s, const std::string& level, const MemoryEstimate& m, double machine) {
  const double total = m.bytes();
  if (!(machine > 0) || total <= machine || m.terms.empty()) return;
  std::string parts;
  for (const auto& t : m.terms)
    if (t.bytes >= 0.01 * total) parts += (parts.empty() ? "" : "; ") + t.what + ": " + format_bytes(t.bytes);
  throw_scene_error(s, m.largest().key,
                    fmt::format("{} would need about {} ({}); this machine has {}; allowed: a scene whose estimate fits "
                                "(`vgas check` prints it)", level, format_bytes(total), parts, format_bytes(machine)));
}

}  // namespace vgas
