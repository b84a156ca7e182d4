#pragma once
// REPORT.md of `vgas paper`: a summary table (claims × levels), the disagreements with their likely
// cause, then every row with the paper's words, the criterion and what was measured.
#include <map>
#include <string>
#include <vector>

#include "compare/paper_claims.hpp"

namespace vgas::compare {

struct ReportContext {
  std::string heading;                 // resolution, levels, points, wall time
  std::vector<std::string> levels;     // columns of the summary
  std::map<std::string, std::vector<std::string>> figures;  // figure id -> files (relative paths)
  std::vector<std::string> failures;   // points that failed
  std::vector<std::string> incomplete; // points stored incomplete ("scan level/key: why"); the claims read them
  bool quick = false;                  // quick resolution: the verdicts are indicative
};

std::string paper_report(const std::vector<Claim>& claims, const ReportContext& context);

// One summary cell: "agrees", "DISAGREES (k of m)", "not measured" or "n/a" (no rows).
std::string summary_cell(const std::vector<Claim>& claims, const std::string& id, const std::string& level);

}  // namespace vgas::compare
