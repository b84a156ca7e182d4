#include "compare/paper_claims.hpp"

#include <stdexcept>

#include "compare/paper_curves.hpp"

namespace vgas::compare {

ClaimScans::ClaimScans(const PaperScans& all, const std::vector<std::string>& declared) : all_(&all) {
  for (const std::string& id : declared) {
    if (id == "*") every_ = true;
    scans_.push_back(id == "*" ? nullptr : find_scan(all, id));
  }
}

const ScanData* ClaimScans::operator[](std::size_t i) const {
  if (i >= scans_.size()) throw std::logic_error("a paper claim read a scan it does not declare");
  return scans_[i];
}

const PaperScans& ClaimScans::every() const {
  if (!every_) throw std::logic_error("a paper claim read every scan without declaring \"*\"");
  return *all_;
}

std::vector<std::string> scan_family(const std::string& prefix, const std::vector<std::string>& values) {
  std::vector<std::string> ids;
  for (const std::string& v : values) ids.push_back(prefix + v);
  return ids;
}

const std::vector<ClaimSpec>& paper_claim_table() {
  static const std::vector<ClaimSpec> table = [] {
    std::vector<ClaimSpec> all;
    for (auto group : {restitution_claims, pressure_claims, snapshot_claims, exponent_claims, robustness_claims, balance_claims})
      for (ClaimSpec& c : group()) all.push_back(std::move(c));
    return all;
  }();
  return table;
}

const ClaimSpec* find_claim_spec(const std::string& id) {
  for (const ClaimSpec& c : paper_claim_table())
    if (c.id == id) return &c;
  return nullptr;
}

std::vector<Claim> evaluate_claims(const PaperScans& scans, const std::vector<std::string>& levels) {
  std::vector<Claim> rows;
  for (const ClaimSpec& spec : paper_claim_table()) {
    if (!spec.undecidable.empty()) {
      Claim c;
      c.id = spec.id;
      c.figure = spec.figure;
      c.level = std::string("-");  // (a plain literal trips GCC 12's false -Wrestrict)
      c.statement = spec.paper;
      c.criterion = spec.criterion;
      c.measured = "not decidable by simulation: " + spec.undecidable;
      c.verdict = Verdict::not_decidable;
      rows.push_back(std::move(c));
      continue;
    }
    // Level-free claims (Fig. 1) are measured once, under the level "-".
    const bool level_free = spec.scans.empty();
    for (const std::string& level : level_free ? std::vector<std::string>{"-"} : levels)
      for (Claim c : spec.measure(ClaimScans(scans, spec.scans), level)) {
        c.id = spec.id;
        c.figure = spec.figure;
        c.level = level;
        if (c.criterion.empty()) c.criterion = spec.criterion;
        rows.push_back(std::move(c));
      }
  }
  return rows;
}

std::string verdict_text(Verdict v) {
  switch (v) {
    case Verdict::agrees: return "agrees";
    case Verdict::disagrees: return "DISAGREES";
    case Verdict::not_decidable: return "not decidable";
    default: return "not measured";
  }
}

}  // namespace vgas::compare
