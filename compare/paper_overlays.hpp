#pragma once
// The levels side by side in one figure: P(n) with one panel per frequency, θ(n) with one panel per
// observable, and the Fig. 3 profiles n(z), T(z); each level a line style. The per-level figures of
// compare/scan_outputs.hpp stay as they are.
#include <string>
#include <vector>

#include "compare/paper_claims.hpp"

namespace vgas::compare {

// STEM_levels_P.png; empty when the scan holds fewer than two levels or gnuplot failed.
std::string draw_pressure_overlay(const ScanData& scan, const std::string& stem, const std::string& title);
// STEM_levels_theta.png; empty when fewer than two levels have fits.
std::string draw_exponent_overlay(const ScanData& scan, const std::string& stem, const std::string& title);
// DIR/fig3_levels_profiles.png from the fig3a and fig3b scans; empty without profiles.
std::string draw_profile_overlay(const PaperScans& scans, const std::string& dir);

}  // namespace vgas::compare
