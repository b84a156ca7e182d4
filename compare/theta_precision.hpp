#pragma once
// Precision-targeted scans (issue 13, `vgas scan ... --theta-error E`): how precisely each point of
// a frequency sweep must measure P so that theta of P ∝ V^theta, fitted by unweighted least
// squares in (ln V, ln P), has the statistical standard error E.
//
// With x_i = ln V_i, w_i = x_i - mean(x), S = sum w_i^2 and independent relative errors e_i of the
// points, Var(theta) = sum w_i^2 e_i^2 / S^2. The cheapest allocation (cost ~ 1/e_i^2 per point)
// with Var(theta) = E^2 is e_i ∝ |w_i|^(-1/2) (Lagrange): the ends of the sweep, which carry the
// slope, get the most cycles; the middle points are capped at `max_relative_error` so that the
// paper's 0.25 rule on ln residuals still sees them (the cap only lowers Var(theta)).
#include <vector>

#include "compare/exponents.hpp"
#include "core/result.hpp"

namespace vgas::compare {

// [choice] No point of a targeted sweep is measured less precisely than this.
inline constexpr double max_relative_error = 0.05;

// The relative error of P each speed V_i needs (same order as V). E > 0; two or more distinct V.
std::vector<double> relative_errors_for_theta(const std::vector<double>& V, double theta_error);

// The statistical standard error of theta from the points' own relative errors (the formula above).
double theta_stderr_from_points(const std::vector<double>& V, const std::vector<double>& relative_errors);

// For each (level, n) sweep of a targeted scan: theta of P with the fit's error, the statistical
// error from the points, the target, the measured cycles and the wall seconds spent. Markdown.
std::string theta_precision_report(const std::vector<Result>& results, const std::vector<ExponentFit>& fits,
                                   double theta_error);

}  // namespace vgas::compare
