#pragma once
// A level's memory need, estimated from the scene before anything is allocated, and its refusal
// when the machine cannot hold it (issue 14: a huge box ended in std::bad_alloc). An estimate is a
// list of terms, each with the scene key that sets its size, so that a refusal names the key to
// change. Each level adds its own terms (particles/, dsmc/, hydro/ memory_estimate.*); what
// [measure] keeps (profiles, snapshots, movie frames, time series) is counted here, once.
#include <string>
#include <vector>

#include "core/run/profile_grid.hpp"
#include "core/scene/scene.hpp"

namespace vgas {

struct MemoryTerm {
  std::string key;    // the scene key that sets this term's size, e.g. "hydro.cells"
  std::string what;   // its size in words, e.g. "5e+07 simulated disks"
  double bytes = 0;
};

struct MemoryEstimate {
  std::vector<MemoryTerm> terms;
  void add(std::string key, std::string what, double bytes) { terms.push_back({std::move(key), std::move(what), bytes}); }
  double bytes() const;
  const MemoryTerm& largest() const;  // requires a term
};

// The measured cycles a run may reach: run.cycles, or run.max_cycles for a precision target.
int longest_measurement(const Scene& scene);

// [measure]'s storage at the particle and DSMC levels: the z profiles (per phase bin, per block of
// cycles: core/run/profile_grid.hpp), the snapshots and movie frames (x and z of `frame_disks` disks),
// and the time series (`series_samples` samples).
void add_measurement_terms(const Scene& scene, double frame_disks, double series_samples, const BedGrid& bed, MemoryEstimate& m);

// The machine's physical memory in bytes (0 if unknown).
double physical_memory_bytes();

// Throws InputError (blamed on --set or the file, core/io/scene_io.hpp) naming the largest term's
// key, with the total, each term and the machine's memory, when the total exceeds `machine_bytes`
// (0: unknown, never refused). `level` as said in the message, e.g. "the DSMC level".
void refuse_above_memory(const Scene& scene, const std::string& level, const MemoryEstimate& m, double machine_bytes);

// "12.3 GiB", "456 MiB", "78 kiB" for a message.
std::string format_bytes(double bytes);

}  // namespace vgas
