#include "compare/claim_statistics.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_fit.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vgas::compare {

double one_sided_p(double z) { return gsl_cdf_ugaussian_Q(z); }

std::size_t holm_rejections(std::vector<double> p, double alpha) {
  std::sort(p.begin(), p.end());
  const std::size_t m = p.size();
  std::size_t rejected = 0;
  for (std::size_t i = 0; i < m; ++i) {
    if (!(p[i] <= alpha / static_cast<double>(m - i))) break;  // step-down: stop at the first retained
    ++rejected;
  }
  return rejected;
}

Trend weighted_trend(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& err) {
  if (x.size() < 3 || x.size() != y.size() || x.size() != err.size())
    throw std::invalid_argument("weighted_trend: needs three points or more, with one error each");
  std::vector<double> w(err.size());
  for (std::size_t i = 0; i < err.size(); ++i) w[i] = 1 / (err[i] * err[i]);
  double c0, c1, cov00, cov01, cov11, chisq;
  gsl_fit_wlinear(x.data(), 1, w.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11, &chisq);
  return {c1, std::sqrt(cov11)};
}

double constancy_p(const std::vector<double>& y, const std::vector<double>& err) {
  if (y.size() < 2) return 1;
  double sw = 0, swy = 0;
  for (std::size_t i = 0; i < y.size(); ++i) sw += 1 / (err[i] * err[i]), swy += y[i] / (err[i] * err[i]);
  const double mean = swy / sw;
  double chi2 = 0;
  for (std::size_t i = 0; i < y.size(); ++i) chi2 += std::pow((y[i] - mean) / err[i], 2);
  return gsl_cdf_chisq_Q(chi2, static_cast<double>(y.size() - 1));
}

namespace {

struct Parabola {
  double a, b, c;  // y = a x^2 + b x + c
};

Parabola through(const double x[3], const double y[3]) {
  // Newton's divided differences.
  const double d01 = (y[1] - y[0]) / (x[1] - x[0]), d12 = (y[2] - y[1]) / (x[2] - x[1]);
  const double a = (d12 - d01) / (x[2] - x[0]);
  const double b = d01 - a * (x[0] + x[1]);
  return {a, b, y[0] - a * x[0] * x[0] - b * x[0]};
}

}  // namespace

Vertex parabola_vertex(const double x[3], const double y[3], const double err[3]) {
  auto vertex = [&](const double* yy, double& xv, double& yv) {
    const Parabola p = through(x, yy);
    xv = -p.b / (2 * p.a);
    yv = p.c - p.b * p.b / (4 * p.a);
    return p.a < 0;
  };
  Vertex v;
  v.valid = vertex(y, v.x, v.y);
  if (!v.valid) return v;
  // Linear propagation: the vertex's derivatives with respect to each y_i by central differences
  // of step err_i / 100 (the vertex is smooth in y while a < 0).
  double var_x = 0, var_y = 0;
  for (int i = 0; i < 3; ++i) {
    if (!(err[i] > 0)) continue;
    const double h = err[i] / 100;
    double up[3] = {y[0], y[1], y[2]}, down[3] = {y[0], y[1], y[2]};
    up[i] += h, down[i] -= h;
    double xu, yu, xd, yd;
    if (!vertex(up, xu, yu) || !vertex(down, xd, yd)) return Vertex{v.x, INFINITY, v.y, INFINITY, true};
    var_x += std::pow((xu - xd) / (2 * h) * err[i], 2);
    var_y += std::pow((yu - yd) / (2 * h) * err[i], 2);
  }
  v.x_stderr = std::sqrt(var_x);
  v.y_stderr = std::sqrt(var_y);
  return v;
}

}  // namespace vgas::compare
