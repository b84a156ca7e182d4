#pragma once
// What the paper's claims read from the scans: P(n) curves at one frequency, the fitted exponents,
// the points of one level, and a few comparisons with their standard errors.
#include <string>
#include <utility>
#include <vector>

#include "compare/paper_claims.hpp"

namespace vgas::compare {

using Curve = std::vector<std::pair<double, Estimate>>;  // (x, X) sorted by x

const ScanData* find_scan(const PaperScans& scans, const std::string& id);

// X(n) at frequency f for one level (complete or not; absent observables left out).
Curve layer_curve(const ScanData& s, const std::string& level, double f, const std::string& observable = "P");
// X(f) at n for one level.
Curve frequency_curve(const ScanData& s, const std::string& level, double n, const std::string& observable = "P");
std::vector<double> frequencies(const ScanData& s, const std::string& level);
std::vector<double> fitted_layers(const ScanData& s, const std::string& level);
const ExponentFit* find_fit(const ScanData& s, const std::string& level, double n, const std::string& observable);
// The fit only where it passes the paper's 0.25 rule (the paper plots no other exponent).
const ExponentFit* find_power_law_fit(const ScanData& s, const std::string& level, double n, const std::string& observable);
// The layers whose fit of `observable` passes the rule, in order.
std::vector<double> power_law_layers(const ScanData& s, const std::string& level, const std::string& observable);
std::vector<const Result*> level_points(const ScanData& s, const std::string& level);
const Result* find_point(const ScanData& s, const std::string& level, double n, double f);

Curve below(const Curve& c, double x_max);  // points with x < x_max
double argmax_x(const Curve& c);
double max_value(const Curve& c);
// Whether the maximum lies strictly inside the curve's x range.
bool interior_maximum(const Curve& c);
// Fig. 2b's shape: among the beds with n < 4 (below the resonance) the largest P lies strictly
// inside the n range, at n <= 2 (three beds or more).
bool maximum_near_one_layer(const Curve& c);
// Fig. 2c's shape: the largest P at n > 2.
bool largest_beyond_two_layers(const Curve& c);
// The smallest Gamma = 16 A f^2 / g of the paper's own grid (10 Hz, A = 25 mm, g = 9.8): the
// text's premise "Gamma >> 1" (Sec. 3.3) holds from there on.
double paper_smallest_gamma();
// Standard error treated as 0 where a level gives none (hydro's deterministic solves).
double error_or_zero(const Estimate& e);
// b - a in combined standard errors (inf when both errors are 0 and b != a).
double sigmas_apart(const Estimate& a, const Estimate& b);

// The known cause of the continuum level's disagreements (issue 11), one text for every claim.
const std::string& continuum_closure_cause();

// A report row; evaluate_claims fills its id, figure, level and criterion.
Claim claim_row(std::string statement, std::string measured, Verdict verdict);

std::string pm(const Estimate& e);
std::string curve_text(const Curve& c, const std::string& x_name = "n");
std::string join_numbers(const std::vector<double>& v);

}  // namespace vgas::compare
