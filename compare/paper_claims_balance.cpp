// The momentum balance of every point of every scan: not a claim of the paper but of the physics
// every level must obey, checked on the same points.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "compare/paper_claims.hpp"
#include "compare/paper_curves.hpp"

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
    int count = 0, bad = 0;
    double worst = 0;
    for (auto& [id, s] : scans)
      for (const Result* r : level_points(s, level)) {
        if (!r->complete) continue;
        const Estimate P = r->get(obs::pressure), F = r->get(obs::piston_force);
        if (!P.known() || !F.known()) continue;
        const double weight = r->scene.disk_count() * r->scene.grains.mass * r->scene.gravity_g() / r->scene.box.width;
        const double diff = F.value - P.value - weight;
        const double err = std::hypot(error_or_zero(P), error_or_zero(F));
        ++count;
        worst = std::max(worst, std::abs(diff) / (P.value + weight));
        if (std::abs(diff) > 4 * err && std::abs(diff) > 1e-9 * (P.value + weight)) ++bad;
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
