#pragma once
// The claims of McNamara & Falcon (2005) that `vgas paper` checks, each evaluated from the scans:
// what the paper says, what vgas measured (numbers with errors), and whether it agrees.
#include <map>
#include <string>
#include <vector>

#include "compare/exponents.hpp"
#include "core/result.hpp"

namespace vgas::compare {

enum class Verdict { agrees, disagrees, not_measured };

struct Claim {
  std::string figure;    // "2b", "4a", "checks", ...
  std::string level;
  std::string statement; // the paper's claim
  std::string measured;  // what vgas found
  Verdict verdict = Verdict::not_measured;
};

// All results of one paper scan, by point key, with the fits of that scan.
struct ScanData {
  std::map<std::string, Result> points;
  std::vector<ExponentFit> fits;
};

std::vector<Claim> evaluate_claims(const std::map<std::string, ScanData>& scans, const std::vector<std::string>& levels);
std::string verdict_text(Verdict v);

}  // namespace vgas::compare
