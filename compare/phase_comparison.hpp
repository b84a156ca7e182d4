#pragma once
// The levels compared through the piston cycle (issue: phase-resolved comparison), from each
// level's phase-bin profiles (profiles[1..], ProfileSet::phase_lo/hi), with one definition for all:
//   z_cm(phase)   = sum z n / sum n over the bins of a phase set;
//   thermal T_bed = the phase average of sum n T / sum n, with T per phase bin taken about that
//                   bin's own mean velocity (so the bed's coherent oscillation is not counted);
//   D1(phase)     = sum |n - n_ref| / sum n_ref over z, the relative L1 distance of n(z, phase)
//                   to the reference level's.
// A level without phase sets (the steady continuum model) gets none of these.
#include <map>
#include <string>
#include <vector>

#include "compare/level_comparison.hpp"

namespace vgas::compare {

struct PhaseComparison {
  std::vector<double> phase;                                 // bin centres
  std::map<std::string, std::vector<double>> z_cm;           // per level, per phase bin (m)
  std::map<std::string, double> thermal_T_bed;               // per level (J)
  std::map<std::string, std::vector<double>> n_distance;     // per level but the reference, per phase bin
};

PhaseComparison compare_phases(const LevelComparison& c);
std::string phase_markdown(const PhaseComparison& p, const LevelComparison& c);
// STEM.png/svg: n(z) of every level in one panel per phase bin, and z_cm(phase).
bool draw_phase_profiles(const PhaseComparison& p, const LevelComparison& c, const std::string& stem);

}  // namespace vgas::compare
