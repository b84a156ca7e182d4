#pragma once
// The claims of McNamara & Falcon (2005) that `vgas paper` checks, as data: one table of claim
// objects (what the paper says, the scans it needs, the criterion written before the numbers were
// seen, and how it is measured), evaluated at every level into report rows. docs/paper.md gives
// each criterion's reasoning.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "compare/exponents.hpp"
#include "compare/paper_scan_ids.hpp"
#include "core/run/result.hpp"

namespace vgas::compare {

// not_decidable: no simulation can decide the claim (e.g. it compares with experimental data the
// paper does not give); the row states why and is never judged.
enum class Verdict { agrees, disagrees, not_measured, not_decidable };

// One row of the report: a claim measured at one level (a claim may give one row per frequency).
struct Claim {
  std::string figure;     // "2b", "4a", "3.1", "3.3", ...
  std::string level;
  std::string statement;  // the paper's claim, for this row
  std::string measured;   // what vgas found, numbers with errors
  Verdict verdict = Verdict::not_measured;
  std::string id;         // the claim object's id (filled by evaluate_claims)
  std::string criterion;  // the test applied (filled by evaluate_claims)
};

// All results of one paper scan, by point key, with the fits of that scan.
struct ScanData {
  std::map<std::string, Result> points;
  std::vector<ExponentFit> fits;
};

using PaperScans = std::map<std::string, ScanData>;

// What a claim's measurement sees: the scans its ClaimSpec::scans declares, by position, so that
// each id is written once (compare/paper_scan_ids.hpp) and no claim reads a scan it does not
// declare. A claim that declares "*" reads every scan through every().
class ClaimScans {
 public:
  ClaimScans(const PaperScans& all, const std::vector<std::string>& declared);
  // The i-th declared scan; nullptr when it was not run. Throws std::logic_error past the list.
  const ScanData* operator[](std::size_t i) const;
  std::size_t size() const { return scans_.size(); }
  const PaperScans& every() const;

 private:
  const PaperScans* all_;
  bool every_ = false;
  std::vector<const ScanData*> scans_;
};

// The ids of a family of scans: prefix + value, in the order given (e.g. check_gap_0.015).
std::vector<std::string> scan_family(const std::string& prefix, const std::vector<std::string>& values);

struct ClaimSpec {
  std::string id;         // e.g. "2b.maximum"
  std::string figure;
  std::string paper;      // what the paper says (its words where short)
  std::string criterion;  // the test
  bool judgement = false; // the criterion reads a qualitative word of the paper ("roughly", "much")
  bool before_numbers = true;  // the criterion was written before its numbers were seen
  // Non-empty: no simulation can decide the claim, for this reason; one row, never judged, no scans.
  std::string undecidable;
  std::vector<std::string> scans;  // paper scans it reads (PaperScan ids)
  // Rows for one level; none when its scans are missing or hold no points of that level.
  std::function<std::vector<Claim>(const ClaimScans&, const std::string& level)> measure;
  std::map<std::string, std::string> likely_cause;  // by level: why it is known to disagree there
};

// The whole table, in report order.
const std::vector<ClaimSpec>& paper_claim_table();

// Groups of the table, one per file (paper_claims_<group>.cpp).
std::vector<ClaimSpec> restitution_claims();  // Fig. 1
std::vector<ClaimSpec> pressure_claims();     // Fig. 2 and Sec. 3.1
std::vector<ClaimSpec> snapshot_claims();     // Fig. 3
std::vector<ClaimSpec> exponent_claims();     // Fig. 4, Fig. 5 and the abstract
std::vector<ClaimSpec> robustness_claims();   // Sec. 3.3
std::vector<ClaimSpec> balance_claims();      // momentum balance of every point

std::vector<Claim> evaluate_claims(const PaperScans& scans, const std::vector<std::string>& levels);
std::string verdict_text(Verdict v);
const ClaimSpec* find_claim_spec(const std::string& id);

}  // namespace vgas::compare
