#include "compare/paper_curves.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace vgas::compare {
namespace {

bool same(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a)); }

void sort_unique(std::vector<double>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end(), same), v.end());
}

}  // namespace

const ScanData* find_scan(const PaperScans& scans, const std::string& id) {
  auto it = scans.find(id);
  return it == scans.end() ? nullptr : &it->second;
}

Curve layer_curve(const ScanData& s, const std::string& level, double f, const std::string& observable) {
  Curve out;
  for (auto& [k, r] : s.points)
    if (r.level == level && same(r.scene.piston.frequency, f) && r.get(observable).known())
      out.push_back({r.scene.grains.layers, r.get(observable)});
  std::sort(out.begin(), out.end(), [](auto& a, auto& b) { return a.first < b.first; });
  return out;
}

Curve frequency_curve(const ScanData& s, const std::string& level, double n, const std::string& observable) {
  Curve out;
  for (auto& [k, r] : s.points)
    if (r.level == level && same(r.scene.grains.layers, n) && r.get(observable).known())
      out.push_back({r.scene.piston.frequency, r.get(observable)});
  std::sort(out.begin(), out.end(), [](auto& a, auto& b) { return a.first < b.first; });
  return out;
}

std::vector<double> frequencies(const ScanData& s, const std::string& level) {
  std::vector<double> f;
  for (auto& [k, r] : s.points)
    if (r.level == level) f.push_back(r.scene.piston.frequency);
  sort_unique(f);
  return f;
}

std::vector<double> fitted_layers(const ScanData& s, const std::string& level) {
  std::vector<double> n;
  for (auto& f : s.fits)
    if (f.level == level) n.push_back(f.layers);
  sort_unique(n);
  return n;
}

const ExponentFit* find_fit(const ScanData& s, const std::string& level, double n, const std::string& observable) {
  for (auto& f : s.fits)
    if (f.level == level && same(f.layers, n) && f.observable == observable) return &f;
  return nullptr;
}

const ExponentFit* find_power_law_fit(const ScanData& s, const std::string& level, double n, const std::string& observable) {
  const ExponentFit* f = find_fit(s, level, n, observable);
  return f && f->fit.is_power_law ? f : nullptr;
}

std::vector<double> power_law_layers(const ScanData& s, const std::string& level, const std::string& observable) {
  std::vector<double> out;
  for (double n : fitted_layers(s, level))
    if (find_power_law_fit(s, level, n, observable)) out.push_back(n);
  return out;
}

std::vector<const Result*> level_points(const ScanData& s, const std::string& level) {
  std::vector<const Result*> out;
  for (auto& [k, r] : s.points)
    if (r.level == level) out.push_back(&r);
  return out;
}

const Result* find_point(const ScanData& s, const std::string& level, double n, double f) {
  for (auto& [k, r] : s.points)
    if (r.level == level && same(r.scene.grains.layers, n) && same(r.scene.piston.frequency, f)) return &r;
  return nullptr;
}

Curve below(const Curve& c, double x_max) {
  Curve out;
  for (auto& p : c)
    if (p.first < x_max) out.push_back(p);
  return out;
}

double argmax_x(const Curve& c) {
  return std::max_element(c.begin(), c.end(), [](auto& a, auto& b) { return a.second.value < b.second.value; })->first;
}

double max_value(const Curve& c) {
  return std::max_element(c.begin(), c.end(), [](auto& a, auto& b) { return a.second.value < b.second.value; })->second.value;
}

bool interior_maximum(const Curve& c) {
  if (c.size() < 3) return false;
  const double x = argmax_x(c);
  return x > c.front().first && x < c.back().first;
}

bool maximum_near_one_layer(const Curve& c) {
  const Curve low = below(c, 4);
  return interior_maximum(low) && argmax_x(low) <= 2;
}

bool largest_beyond_two_layers(const Curve& c) { return !c.empty() && argmax_x(c) > 2; }

double paper_smallest_gamma() { return 16 * 0.025 * 10 * 10 / 9.8; }

double error_or_zero(const Estimate& e) { return std::isfinite(e.stderr_) ? e.stderr_ : 0.0; }

double sigmas_apart(const Estimate& a, const Estimate& b) {
  const double d = b.value - a.value, s = std::hypot(error_or_zero(a), error_or_zero(b));
  if (s > 0) return d / s;
  return d == 0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), d);
}

const std::string& continuum_closure_cause() {
  static const std::string text =
      "the continuum closure (isotropic Navier–Stokes, local equilibrium) does not carry the inelastic, anisotropic bed "
      "thrown into the lid every cycle (issue 11, docs/hydro.md)";
  return text;
}

Claim claim_row(std::string statement, std::string measured, Verdict verdict) {
  Claim c;
  c.statement = std::move(statement);
  c.measured = std::move(measured);
  c.verdict = verdict;
  return c;
}

std::string pm(const Estimate& e) {
  if (!std::isfinite(e.stderr_) || e.stderr_ == 0) return fmt::format("{:.4g}", e.value);
  return fmt::format("{:.4g} ± {:.2g}", e.value, e.stderr_);
}

std::string curve_text(const Curve& c, const std::string& x_name) {
  std::string s;
  for (auto& [x, p] : c) s += fmt::format("{}{}={:g}: {:.3g}", s.empty() ? "" : ", ", x_name, x, p.value);
  return s;
}

std::string join_numbers(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += fmt::format("{}{:g}", s.empty() ? "" : ", ", x);
  return s;
}

}  // namespace vgas::compare
