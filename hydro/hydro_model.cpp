#include "hydro/hydro_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/scene/errors.hpp"

namespace vgas::hydro {

HydroModel::HydroModel(const GranularGas& gas, BottomWall bottom, TopWall top, MassGrid grid, ModelGeometry geometry)
    : gas_(gas), bottom_(std::move(bottom)), top_(std::move(top)), grid_(std::move(grid)), geo_(geometry) {
  set_mass_per_width(geo_.mass_per_width);
}

void HydroModel::set_grid(MassGrid grid) {
  grid_ = std::move(grid);
  set_mass_per_width(geo_.mass_per_width);
}

void HydroModel::set_mass_per_width(double mass_per_width) {
  geo_.mass_per_width = mass_per_width;
  const int K = grid_.cells();
  // The memo is keyed on the unknowns only: the pressures behind it change with M and N / L.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  node_memo_.assign(K + 1, NodeMemo{nan, nan, 0, 0});
  cell_memo_.assign(K, CellMemo{{nan, nan, nan, nan}, 0, 0, 0});
  M_.resize(K + 1);
  dM_.resize(K);
  dMcv_.assign(K + 1, 0.0);
  for (int i = 0; i <= K; ++i) M_[i] = geo_.mass_per_width * grid_.s[i];
  for (int i = 0; i < K; ++i) {
    dM_[i] = M_[i + 1] - M_[i];
    dMcv_[i] += 0.5 * dM_[i];
    dMcv_[i + 1] += 0.5 * dM_[i];
  }
}

double HydroModel::pressure_at(int node, double p_lid) const {
  return p_lid + gas_.mass() * geo_.g * (geo_.mass_per_width - M_[node]);
}

bool HydroModel::residual(const double* y, double* F, const double* ydot) const {
  const int K = grid_.cells();
  const double m = gas_.mass(), H = geo_.z_lid - geo_.z_bottom;
  // Node values.
  auto& [T, n, zeta, q, sink, cond] = scratch_;
  T.resize(K + 1);
  n.resize(K + 1);
  zeta.resize(K + 1);
  q.resize(K + 2);
  sink.resize(K + 1);
  cond.assign(K + 1, 0.0);
  for (int i = 0; i <= K; ++i) {
    const double theta = y[3 * i + 1], lam = y[3 * i + 2];
    if (!std::isfinite(theta) || !std::isfinite(lam) || std::abs(theta) > 700 || std::abs(lam) > 700) return false;
    T[i] = m * std::exp(theta);
    auto& memo = node_memo_[i];
    if (memo.theta != theta || memo.lam != lam) {
      const double p = pressure_at(i, std::exp(lam));
      memo = {theta, lam, gas_.number_density(p, T[i]), 0.0};
      memo.zeta = memo.n > 0 ? gas_.transport(memo.n, T[i]).zeta : 0.0;
    }
    n[i] = memo.n;
    if (!(n[i] > 0)) return false;
    zeta[i] = memo.zeta;
    sink[i] = dMcv_[i] * zeta[i] * T[i];
  }
  // Faces: interior fluxes at the cell midpoints.
  for (int i = 0; i < K; ++i) {
    const double Tm = 0.5 * (T[i] + T[i + 1]);
    auto& memo = cell_memo_[i];
    const double keys[4] = {y[3 * i + 1], y[3 * i + 4], y[3 * i + 2], y[3 * i + 5]};
    if (!std::equal(keys, keys + 4, memo.keys)) {
      const double lam = 0.5 * (keys[2] + keys[3]);
      const double pm = std::exp(lam) + m * geo_.g * (geo_.mass_per_width - 0.5 * (M_[i] + M_[i + 1]));
      std::copy(keys, keys + 4, memo.keys);
      memo.n = gas_.number_density(pm, Tm);
      const auto tr = gas_.transport(memo.n, Tm);
      memo.kappa = tr.kappa;
      memo.mu = tr.mu;
    }
    const double nm = memo.n;
    q[i + 1] = -nm * (memo.kappa * (T[i + 1] - T[i]) + memo.mu * (n[i + 1] - n[i])) / dM_[i];
    const double c = nm * memo.kappa * Tm / dM_[i];
    cond[i] += 0.5 * c;
    cond[i + 1] += 0.5 * c;
  }
  // The walls' boundary terms (q is positive upwards: out of the gas at the top).
  q[0] = bottom_.power_into_gas(n[0], T[0]);
  q[K + 1] = -top_.power_into_gas(n[K], T[K]);

  for (int i = 0; i <= K; ++i) {
    // z rows
    if (i == 0) F[0] = y[0];
    else {
      const double dz = dM_[i - 1] * 0.5 * (1.0 / n[i - 1] + 1.0 / n[i]);
      F[3 * i] = (y[3 * i] - y[3 * i - 3]) * H / dz - 1.0;
    }
    // energy rows
    const double scale = std::sqrt(q[i] * q[i] + q[i + 1] * q[i + 1] + sink[i] * sink[i] + cond[i] * cond[i]) +
                         std::numeric_limits<double>::min();
    double r = (q[i + 1] - q[i] + sink[i]) / scale;
    if (ydot) r += dMcv_[i] * T[i] * ydot[3 * i + 1] / scale;
    F[3 * i + 1] = r;
    // p_lid copies, and the lid height closing the system
    F[3 * i + 2] = i < K ? y[3 * i + 2] - y[3 * i + 5] : y[3 * K] - 1.0;
  }
  // A wall that fixes the temperature owns its edge's energy row outright.
  if (auto Tw = bottom_.fixed_temperature()) F[1] = y[1] - std::log(*Tw / m);
  if (auto Tw = top_.fixed_temperature()) F[3 * K + 1] = y[3 * K + 1] - std::log(*Tw / m);
  for (int k = 0; k < size(); ++k)
    if (!std::isfinite(F[k])) return false;
  return true;
}

std::vector<double> HydroModel::differential_ids() const {
  std::vector<double> id(size(), 0.0);
  for (int i = 0; i < nodes(); ++i) id[3 * i + 1] = 1.0;
  if (bottom_.fixed_temperature()) id[1] = 0.0;
  if (top_.fixed_temperature()) id[3 * (nodes() - 1) + 1] = 0.0;
  return id;
}

HydroFields HydroModel::fields(const double* y) const {
  const int K = grid_.cells();
  const double m = gas_.mass(), H = geo_.z_lid - geo_.z_bottom;
  HydroFields f;
  f.M = M_;
  f.z.resize(K + 1);
  f.T.resize(K + 1);
  f.n.resize(K + 1);
  f.p.resize(K + 1);
  f.zeta.resize(K + 1);
  f.q.assign(K + 2, 0.0);
  f.p_lid = std::exp(y[3 * K + 2]);
  for (int i = 0; i <= K; ++i) {
    f.z[i] = geo_.z_bottom + H * y[3 * i];
    f.T[i] = m * std::exp(y[3 * i + 1]);
    f.p[i] = pressure_at(i, std::exp(y[3 * i + 2]));
    f.n[i] = gas_.number_density(f.p[i], f.T[i]);
    f.zeta[i] = gas_.transport(f.n[i], f.T[i]).zeta;
    f.bulk_loss += dMcv_[i] * f.zeta[i] * f.T[i];
  }
  for (int i = 0; i < K; ++i) {
    const double Tm = 0.5 * (f.T[i] + f.T[i + 1]);
    const double pm = std::exp(0.5 * (y[3 * i + 2] + y[3 * i + 5])) +
                      m * geo_.g * (geo_.mass_per_width - 0.5 * (M_[i] + M_[i + 1]));
    const double nm = gas_.number_density(pm, Tm);
    const auto tr = gas_.transport(nm, Tm);
    f.q[i + 1] = -nm * (tr.kappa * (f.T[i + 1] - f.T[i]) + tr.mu * (f.n[i + 1] - f.n[i])) / dM_[i];
  }
  // The face fluxes at the walls: a wall's boundary term, or, where it fixes the temperature, what
  // closes the edge cell's balance (the heat the thermal wall supplies or takes).
  f.q[0] = bottom_.fixed_temperature() ? f.q[1] + 0.5 * dM_[0] * f.zeta[0] * f.T[0]
                                       : bottom_.power_into_gas(f.n[0], f.T[0]);
  f.q[K + 1] = top_.fixed_temperature() ? f.q[K] - 0.5 * dM_[K - 1] * f.zeta[K] * f.T[K]
                                        : -top_.power_into_gas(f.n[K], f.T[K]);
  const WallPower split = bottom_.power_split(f.n[0], f.T[0]);
  f.power_into_gas = f.q[0];
  f.piston_work = split.work;
  f.piston_loss = split.loss;
  f.lid_loss = f.q[K + 1];
  return f;
}

double HydroModel::height_for(const std::vector<double>& T, double p_lid) const {
  const int K = grid_.cells();
  double z = 0, inv_prev = 1.0 / gas_.number_density(pressure_at(0, p_lid), T[0]);
  for (int i = 1; i <= K; ++i) {
    const double inv = 1.0 / gas_.number_density(pressure_at(i, p_lid), T[i]);
    z += dM_[i - 1] * 0.5 * (inv_prev + inv);
    inv_prev = inv;
  }
  return z;
}

double HydroModel::lid_pressure_for(const std::vector<double>& T) const {
  // The height decreases monotonically and smoothly with ln p_lid: bracket, then regula falsi
  // (Illinois) on ln(height / H), which is nearly linear in ln p_lid for a dilute top.
  const double H = geo_.z_lid - geo_.z_bottom;
  double Tmean = 0;
  for (double t : T) Tmean += t / T.size();
  auto g = [&](double x) { return std::log(height_for(T, std::exp(x)) / H); };
  double lo = std::log(geo_.mass_per_width * Tmean / H) - 1.0, hi = lo + 2.0;
  double glo = g(lo), ghi = g(hi);
  for (int k = 0; k < 200 && glo < 0; ++k) hi = lo, ghi = glo, lo -= 4.0, glo = g(lo);
  for (int k = 0; k < 200 && ghi > 0; ++k) lo = hi, glo = ghi, hi += 4.0, ghi = g(hi);
  int side = 0;
  double x = 0.5 * (lo + hi);
  for (int k = 0; k < 100; ++k) {
    x = (lo * ghi - hi * glo) / (ghi - glo);
    const double gx = g(x);
    if (std::abs(gx) < 1e-15 || hi - lo < 1e-15 * std::max(1.0, std::abs(x))) break;
    if (gx > 0) {
      lo = x, glo = gx;
      if (side == +1) ghi *= 0.5;
      side = +1;
    } else {
      hi = x, ghi = gx;
      if (side == -1) glo *= 0.5;
      side = -1;
    }
  }
  const double p = std::exp(x);
  if (!std::isfinite(p) || !(p > 0)) throw RuntimeFailure("hydro: no lid pressure fits the bed under the lid");
  return p;
}

std::vector<double> HydroModel::state_from(const std::vector<double>& T, double p_lid) const {
  const int K = grid_.cells();
  const double m = gas_.mass(), H = geo_.z_lid - geo_.z_bottom;
  std::vector<double> y(size());
  double z = 0, inv_prev = 1.0 / gas_.number_density(pressure_at(0, p_lid), T[0]);
  for (int i = 0; i <= K; ++i) {
    if (i > 0) {
      const double inv = 1.0 / gas_.number_density(pressure_at(i, p_lid), T[i]);
      z += dM_[i - 1] * 0.5 * (inv_prev + inv);
      inv_prev = inv;
    }
    y[3 * i] = z / H;
    y[3 * i + 1] = std::log(T[i] / m);
    y[3 * i + 2] = std::log(p_lid);
  }
  return y;
}

}  // namespace vgas::hydro
