// Fig. 1: the restitution law of Eq. (1), checked on the law itself (no scan).
#include <fmt/format.h>

#include <cmath>

#include "compare/paper_claims.hpp"
#include "core/model/restitution.hpp"

namespace vgas::compare {

std::vector<ClaimSpec> restitution_claims() {
  ClaimSpec c;
  c.id = std::string("1.law");  // (a plain literal trips GCC 12's false -Wrestrict)
  c.figure = "1";
  c.paper = "r(v) is continuous at v0 = 0.3 m/s and r(1 m/s) ≈ 0.7";
  c.criterion = "|r(1 m/s) − 0.7| < 0.01 and the jump across v0 below 1e-9";
  c.measure = [](const ClaimScans&, const std::string&) {
    const VelocityDependentRestitution r{0.95, 0.3};
    const double r1 = r(1.0), jump = std::abs(r(0.3 * (1 + 1e-12)) - r(0.3 * (1 - 1e-12)));
    Claim row;
    row.statement = "r(v) is continuous at v0 = 0.3 m/s and r(1 m/s) ≈ 0.7";
    row.measured = fmt::format("r(1 m/s) = {:.4f}; jump at v0 = {:.1e}", r1, jump);
    row.verdict = std::abs(r1 - 0.7) < 0.01 && jump < 1e-9 ? Verdict::agrees : Verdict::disagrees;
    return std::vector<Claim>{row};
  };
  return {c};
}

}  // namespace vgas::compare
