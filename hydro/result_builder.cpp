#include "hydro/result_builder.hpp"
#include "hydro/level.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "core/run/balance.hpp"
#include "hydro/knudsen.hpp"

namespace vgas::hydro {
namespace {

Estimate exact(double v) { return Estimate{v, 0.0}; }

// Mass below height z (per unit width), piecewise linear between the nodes.
double mass_below(const HydroFields& f, double z) {
  if (z <= f.z.front()) return 0.0;
  if (z >= f.z.back()) return f.M.back();
  const auto it = std::upper_bound(f.z.begin(), f.z.end(), z);
  const std::size_t j = it - f.z.begin();  // f.z[j-1] <= z < f.z[j]
  const double w = (z - f.z[j - 1]) / (f.z[j] - f.z[j - 1]);
  return f.M[j - 1] + w * (f.M[j] - f.M[j - 1]);
}
double interp(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const std::size_t j = std::upper_bound(x.begin(), x.end(), at) - x.begin();
  const double w = (at - x[j - 1]) / (x[j] - x[j - 1]);
  return y[j - 1] + w * (y[j] - y[j - 1]);
}
// Mean of T over mass [a, b], T linear in M between nodes (trapezoid over the pieces).
double mean_temperature(const HydroFields& f, double a, double b) {
  if (!(b > a)) return interp(f.M, f.T, a);
  std::vector<double> pts{a};
  for (double M : f.M)
    if (M > a && M < b) pts.push_back(M);
  pts.push_back(b);
  double sum = 0;
  for (std::size_t k = 0; k + 1 < pts.size(); ++k)
    sum += 0.5 * (interp(f.M, f.T, pts[k]) + interp(f.M, f.T, pts[k + 1])) * (pts[k + 1] - pts[k]);
  return sum / (b - a);
}

}  // namespace

ProfileSet profile_on_bins(const HydroFields& f, const std::vector<double>& Kn, double z_lo, double z_hi, int bins) {
  ProfileSet p;
  const double dz = (z_hi - z_lo) / bins;
  auto& n = p.field["n"];
  auto& T = p.field["T"];
  auto& Kb = p.field["Kn"];
  for (int b = 0; b < bins; ++b) {
    const double a = z_lo + b * dz, c = a + dz;
    p.z.push_back(a + 0.5 * dz);
    const double Ma = mass_below(f, a), Mc = mass_below(f, c);
    n.push_back((Mc - Ma) / dz);
    T.push_back(mean_temperature(f, Ma, Mc));
    Kb.push_back(p.z.back() < f.z.front() ? 0.0 : interp(f.z, Kn, p.z.back()));
  }
  p.field["T_x"] = T;
  p.field["T_z"] = T;
  p.field["u_z"] = std::vector<double>(bins, 0.0);
  for (const auto& [name, values] : p.field) p.field_stderr[name] = std::vector<double>(values.size(), 0.0);
  return p;
}

// The steady solve's diagnostics: the solver's work, the mass its fields hold, their extremes.
void set_steady_diagnostics(std::map<std::string, double>& d, const HydroModel& model, const HydroFields& f,
                            const std::vector<double>& Kn, const SolverStats& stats, double L) {
  const auto& gas = model.gas();
  const auto& geo = model.geometry();
  const int K = model.nodes() - 1;
  d["newton_iterations"] = double(stats.newton_iterations);
  d["newton_attempts"] = double(stats.newton_attempts);
  d["function_evaluations"] = double(stats.function_evaluations);
  d["pseudo_steps"] = double(stats.pseudo_steps);
  d["residual_norm"] = stats.residual_norm;
  d["fallbacks_used"] = double(stats.fallbacks_used);
  // Mass from the heights: each cell holds dz / <1/n>, which sums to N/L when the z rows are solved.
  double mass = 0;
  for (int i = 0; i < K; ++i) mass += (f.z[i + 1] - f.z[i]) / (0.5 * (1.0 / f.n[i] + 1.0 / f.n[i + 1]));
  d["mass_rel_error"] = std::abs(mass - geo.mass_per_width) / geo.mass_per_width;
  d["max_knudsen"] = *std::max_element(Kn.begin(), Kn.end());
  d["cells"] = K;
  d["p_lid"] = f.p_lid;
  d["T_piston"] = f.T[0];
  d["T_lid"] = f.T[K];
  d["n_lid"] = f.n[K];
  double nu_max = 0;
  for (double n : f.n) nu_max = std::max(nu_max, gas.area_fraction(n));
  d["nu_max"] = nu_max;
  d["z_bottom"] = geo.z_bottom;
  d["power_into_gas"] = L * f.power_into_gas;
  d["table_clamped"] = double(gas.restitution().clamped());
}

Result build_result(const Scene& scene, const HydroModel& model, const std::vector<double>& y, const SolverStats& stats) {
  Result r;
  r.level = level_name;
  r.scene = scene;
  const HydroFields f = model.fields(y.data());
  const auto& gas = model.gas();
  const auto& geo = model.geometry();
  const double L = scene.box.width, m = gas.mass();
  const int K = model.nodes() - 1;

  // --- observables (docs/physics.md §5.4) ---
  const double P = f.p_lid;
  const double impulse = model.top().mean_impulse(f.T[K], m);
  double T_bed = 0;
  for (int i = 0; i < K; ++i) T_bed += 0.5 * (f.T[i] + f.T[i + 1]) * (f.M[i + 1] - f.M[i]);
  T_bed /= geo.mass_per_width;
  r.observables[obs::pressure] = exact(P);
  r.observables[obs::lid_impulse] = exact(impulse);
  r.observables[obs::lid_rate] = exact(P * L / impulse);
  r.observables[obs::T_bed] = exact(T_bed);
  // The time-averaged model has no mean flow: the kinetic energy per disk is the thermal one.
  r.observables[obs::T_total] = exact(T_bed);
  // The pressure falls by m g per unit mass: p(0) - p(M_total) = m g N / L, the piston carries the lid's
  // push and the weight, and the momentum balance below closes by construction, to round-off.
  r.observables[obs::piston_force] = exact(P + geo.mass_per_width * m * geo.g);

  // --- power budget, W for the whole box ---
  r.power[power::injected] = exact(L * f.piston_work);
  r.power[power::piston] = exact(L * f.piston_loss);
  r.power[power::lid] = exact(L * f.lid_loss);
  r.power[power::disks] = exact(L * f.bulk_loss);
  r.power[power::dissipated] = exact(L * (f.piston_loss + f.lid_loss + f.bulk_loss));

  // --- balances (core/run/balance.hpp): momentum to round-off, energy to the solver's tolerance; a
  // steady state stores nothing, so there is no identity apart from the balance ---
  write_balances(r.diagnostics, period_averages(r));

  // --- validity ---
  const auto Kn = local_knudsen(gas, f.z, f.n, f.T, geo.g);
  r.messages["validity"] = knudsen_validity(f.z, Kn);

  set_steady_diagnostics(r.diagnostics, model, f, Kn, stats, L);
  r.messages["solver_path"] = stats.path;
  r.cost.steps = stats.newton_iterations;

  if (!stats.converged) {
    r.complete = false;
    r.messages["stopped"] = "the steady continuum problem did not converge: " + stats.failure +
                            fmt::format(" (best residual {:.3g}; the fields are that state's, not a solution)",
                                        stats.residual_norm);
  }

  if (scene.measure.profiles) {
    const int bins = scene.measure.profiles->bins;
    r.profiles.push_back(profile_on_bins(f, Kn, -0.5 * scene.piston.stroke, scene.lid_height(), bins));
    if (scene.measure.profiles->phase_bins > 0)
      r.messages["profiles"] = "phase-resolved profiles do not exist at the continuum level (time-averaged model); "
                               "only the time average is given";
  }
  return r;
}

}  // namespace vgas::hydro
