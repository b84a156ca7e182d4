// The momentum balance of every point of every scan: not a claim of the paper but of the physics
// every level must obey, checked on the same points through the balance every level writes
// (core/run/balance.hpp): its imbalance, that imbalance's error and its relative size.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "compare/paper_claims.hpp"
#include "compare/paper_curves.hpp"
#include "core/run/balance.hpp"

namespace vgas::compare {

std::vector<ClaimSpec> balance_claims() {
  ClaimSpec c;
  c.id = "balance.momentum";
  c.figure = "balance";
  c.paper = "the mean force on the piston equals P + N m g / L (momentum balance)";
  c.criterion = "at every complete point |F_piston − P − N m g/L| ≤ 4 combined standard errors (or round-off, 1e-9)";
  c.scans = {"*"};
  c.measure = [](const ClaimScans& declared, const std::string& level) {
    const PaperScans& scans = declared.every();
    const BalanceNames& names = balance::momentum;
    int count = 0, bad = 0;
    double worst = 0;
    for (auto& [id, s] : scans)
      for (const Result* r : level_points(s, level)) {
        if (!r->complete || !r->diagnostics.count(names.imbalance)) continue;
        const auto& d = r->diagnostics;
        const double imbalance = d.at(names.imbalance), relative = d.at(names.relative);
        const double err = d.at(names.stderr_);
        ++count;
        worst = std::max(worst, std::abs(relative));
        if (std::abs(imbalance) > 4 * (std::isfinite(err) ? err : 0.0) && std::abs(relative) > 1e-9) ++bad;
      }
    std::vector<Claim> rows;
    if (count)
      rows.push_back(claim_row("the mean force on the piston equals P + N m g / L (momentum balance)",
                      fmt::format("{} points: {} outside 4 standard errors; largest relative difference {:.2g}", count, bad, worst),
                      bad == 0 ? Verdict::agrees : Verdict::disagrees));
    return rows;
  };
  return {c};
}

}  // namespace vgas::compare
