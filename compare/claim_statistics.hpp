#pragma once
// The statistics the paper's claims use beyond "3 combined standard errors" (docs/paper.md,
// "The claims and their criteria"): one-sided p-values, Holm–Bonferroni over a row's comparisons,
// a weighted trend, a chi-square test of constancy and the vertex of a maximum, all through GSL.
#include <cstddef>
#include <vector>

namespace vgas::compare {

// The family-wise level of a row's corrected comparisons: the one-sided 3-sigma tail.
inline constexpr double family_alpha = 0.00135;

// P(Z > z) for a standard normal Z.
double one_sided_p(double z);

// How many of the hypotheses Holm's step-down procedure rejects at family-wise level alpha
// (valid for any dependence between the tests).
std::size_t holm_rejections(std::vector<double> p_values, double alpha = family_alpha);

struct Trend {
  double slope = 0, slope_stderr = 0;
};
// Weighted least squares y = a + b x with weights 1/err^2 (gsl_fit_wlinear); needs 3 points or more.
Trend weighted_trend(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& err);

// p-value of chi^2 = sum ((y - weighted mean) / err)^2 with k - 1 degrees of freedom: small when
// y is not a constant within its errors.
double constancy_p(const std::vector<double>& y, const std::vector<double>& err);

// The parabola through three points (x_i, y_i) about a maximum: its vertex position and height,
// with standard errors propagated linearly from the y errors. `valid` is false when the three do
// not bend downward.
struct Vertex {
  double x = 0, x_stderr = 0, y = 0, y_stderr = 0;
  bool valid = false;
};
Vertex parabola_vertex(const double x[3], const double y[3], const double err[3]);

}  // namespace vgas::compare
