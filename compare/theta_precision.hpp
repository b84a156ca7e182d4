#pragma once
// Precision-targeted scans (issue 13, `vgas scan ... --theta-error E`): how precisely each point of
// a frequency sweep must measure X (P, N_c, ...) so that theta of X ∝ V^theta, fitted by
// unweighted least squares in (ln V, ln X), has the statistical standard error E.
//
// With x_i = ln V_i, w_i = x_i - mean(x), S = sum w_i^2 and independent relative errors e_i of the
// points, Var(theta) = sum w_i^2 e_i^2 / S^2. The cheapest allocation (cost ~ 1/e_i^2 per point)
// with Var(theta) = E^2 is e_i ∝ |w_i|^(-1/2) (Lagrange): the ends of the sweep, which carry the
// slope, get the most cycles; the middle points are capped at `max_relative_error` so that the
// paper's 0.25 rule on ln residuals still sees them (the cap only lowers Var(theta)).
#include <string>
#include <vector>

#include "compare/exponents.hpp"
#include "core/run/result.hpp"

namespace vgas::compare {

// The exponents' observables (exponent_observables()) a run can target (precision_target_observables,
// core/run/stopping_rule.hpp): all five, T_total, T_bed, N_c, dI, P.
const std::vector<std::string>& targetable_theta_observables();
// "P,N_c" -> {"P", "N_c"}; an unknown or untargetable name is an InputError naming --theta-of and
// the allowed names.
std::vector<std::string> parse_theta_observables(const std::string& list);

// [choice] No point of a targeted sweep is measured less precisely than this.
inline constexpr double max_relative_error = 0.05;

// The relative error of X each speed V_i needs (same order as V), the same for every observable X
// (the allocation depends on the speeds only). E > 0; two or more distinct V.
std::vector<double> relative_errors_for_theta(const std::vector<double>& V, double theta_error);

// The statistical standard error of theta from the points' own relative errors (the formula above).
double theta_stderr_from_points(const std::vector<double>& V, const std::vector<double>& relative_errors);

// For each (level, n) sweep of a targeted scan and each exponent observable: theta with the fit's
// error, the statistical error from the points, whether it was targeted, the points at the cycle
// cap, the measured cycles and the wall seconds spent (per sweep). Markdown.
std::string theta_precision_report(const std::vector<Result>& results, const std::vector<ExponentFit>& fits,
                                   double theta_error, const std::vector<std::string>& targeted);

}  // namespace vgas::compare
