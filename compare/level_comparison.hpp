#pragma once
// The levels on one scene: observables side by side, relative differences against the reference
// level (the particle engine when present), profile distances and the Knudsen map.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/run/result.hpp"

namespace vgas::compare {

struct LevelComparison {
  Scene scene;
  std::string reference;                    // level the others are judged against
  std::map<std::string, Result> results;    // by level
  std::map<std::string, std::string> failures;  // level -> why it did not run
  // distance[level][field] to the reference's profile ("n", "T")
  std::map<std::string, std::map<std::string, double>> profile_distance;
};

// Runs the levels (in parallel threads) on the scene with time-averaged profiles switched on.
// When `cancelled` says stop, a running level stops at its next check and is kept, flagged
// incomplete; a level not started yet is listed in `failures` as not run.
LevelComparison compare_levels(const Scene& scene, const std::vector<std::string>& levels, int threads, bool quiet,
                               const std::function<bool()>& cancelled = {});
// Builds the comparison from results already computed.
LevelComparison compare_results(const Scene& scene, std::map<std::string, Result> results);

// The comparison file (STEM.h5 of `vgas compare`: kind "compare", one run result per level,
// docs/hdf5-layout.md), atomically; and back (InputError when `path` is not one).
void write_comparison_file(const LevelComparison& c, const std::string& path);
LevelComparison read_comparison_file(const std::string& path);

void write_comparison_table(const LevelComparison& c, const std::string& csv_path);
std::string comparison_markdown(const LevelComparison& c);
bool draw_comparison_profiles(const LevelComparison& c, const std::string& stem);

}  // namespace vgas::compare
