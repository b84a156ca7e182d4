#include "hydro/cycle_model.hpp"

#include <fmt/format.h>
#include <numbers>
#include <utility>

#include "core/model/kinetic.hpp"

namespace vgas::hydro {

CycleModel::CycleModel(const GranularGas& gas, PistonMotion piston, LidWall piston_wall, LidWall lid_wall,
                       MassGrid grid, double mass_per_width, double z_lid, double g, ArtificialViscosity viscosity,
                       Settings::ClosureScale scale, bool anisotropic, Settings::WallTemperature wall_temperature)
    : gas_(gas),
      piston_(piston),
      piston_wall_(std::move(piston_wall)),
      lid_wall_(std::move(lid_wall)),
      K_(grid.cells()),
      stride_(anisotropic ? 4 : 3),
      M_total_(mass_per_width),
      z_lid_(z_lid),
      g_(g),
      av_(viscosity),
      scale_(scale),
      wall_temperature_(wall_temperature) {
  dM_.resize(K_);
  Mn_.assign(K_ + 1, 0.0);
  for (int j = 0; j < K_; ++j) {
    dM_[j] = M_total_ * (grid.s[j + 1] - grid.s[j]);
    Mn_[j] += 0.5 * dM_[j];
    Mn_[j + 1] += 0.5 * dM_[j];
  }
  cell_.resize(K_);
  q_.resize(K_ + 1);
  const double d = gas.diameter();
  n_cap_ = (random_close_packing - 1e-4) * 4.0 / (std::numbers::pi * d * d);
  const double a_max = std::visit([](const auto& p) { return p.max_acceleration(); }, piston_);
  hold_piston_ = 1e-3 * gas.mass() * Mn_[0] * (g_ + a_max);
  hold_lid_ = 1e-3 * gas.mass() * Mn_[K_] * (g_ + a_max);
}

double CycleModel::temperature(const double* y, int cell) const {
  return gas_.mass() * std::exp(y[theta_index(cell)]);
}

std::pair<double, double> CycleModel::temperatures_zx(const double* y, int cell) const {
  const double T = temperature(y, cell);
  if (!anisotropic()) return {T, T};
  // T_z = 2T / (1 + T_x/T_z), T_x = 2T / (1 + T_z/T_x).
  const double a = y[anisotropy_index(cell)];
  return {2 * T / (1 + std::exp(-a)), 2 * T / (1 + std::exp(a))};
}

std::vector<double> CycleModel::heights(const double* y) const {
  std::vector<double> z(K_ + 1);
  z[0] = y[0];
  for (int j = 0; j < K_; ++j) z[j + 1] = z[j] + dM_[j] * std::exp(y[tau_index(j)]);
  return z;
}

double CycleModel::top_height(const double* y) const {
  double z = y[0];
  for (int j = 0; j < K_; ++j) z += dM_[j] * std::exp(y[tau_index(j)]);
  return z;
}

std::vector<double> CycleModel::state_from(const std::vector<double>& z, const std::vector<double>& u,
                                           const std::vector<double>& T) const {
  std::vector<double> y(size());
  y[0] = z[0];
  for (int i = 0; i <= K_; ++i) y[u_index(i)] = u[i];
  for (int j = 0; j < K_; ++j) {
    y[theta_index(j)] = std::log(T[j] / gas_.mass());
    y[tau_index(j)] = std::log((z[j + 1] - z[j]) / dM_[j]);
    if (anisotropic()) y[anisotropy_index(j)] = 0.0;
  }
  return y;
}

bool CycleModel::evaluate_cell(const double* y, int j, CellState& c) const {
  const double m = gas_.mass(), theta = y[theta_index(j)], lntau = y[tau_index(j)];
  if (!std::isfinite(theta) || !std::isfinite(lntau) || std::abs(theta) > 600 || std::abs(lntau) > 600) return false;
  c.n = std::exp(-lntau);
  c.T = m * std::exp(theta);
  c.T_z = c.T_x = c.T;
  c.isotropisation = 0;
  if (anisotropic()) {
    const double a = y[anisotropy_index(j)];
    if (!std::isfinite(a) || std::abs(a) > 600) return false;
    c.T_z = 2 * c.T / (1 + std::exp(-a));
    c.T_x = 2 * c.T / (1 + std::exp(a));
  }
  // A Newton iterate may try a density at or past close packing, where chi is infinite. Above
  // n_cap the pressure continues as its tangent there (steep, finite, monotone), so the iteration
  // can come back; a solution never stays there (the pressure would be ~1e4 times the cap's).
  LocalTransport tr;
  if (c.n > n_cap_) {
    const double p_cap = gas_.pressure(n_cap_, c.T), slope = (p_cap - gas_.pressure(n_cap_ * (1 - 1e-7), c.T)) / (n_cap_ * 1e-7);
    c.p = scale_.pressure * (p_cap + slope * (c.n - n_cap_));
    tr = gas_.transport(n_cap_, c.T);
    ++capped_;
  } else {
    c.p = scale_.pressure * gas_.pressure(c.n, c.T);
    tr = gas_.transport(c.n, c.T);
  }
  const double du = y[u_index(j + 1)] - y[u_index(j)];
  // Pi = p - (eta + gamma) n du/dM, with n / dM = 1 / dz.
  const double dz = dM_[j] / c.n;
  if (anisotropic()) {
    // The kinetic anisotropy carries the shear stress; the bulk viscosity stays a Newtonian term.
    const GranularGas::Viscosities v = gas_.viscosities(tr, c.T);
    const double eta = scale_.viscosity * v.eta;
    c.stress = c.p + 0.5 * c.n * (c.T_z - c.T_x) - v.gamma * du / dz;
    // 2 nu + zeta = p / eta (the Navier–Stokes limit). [choice] nu >= 0: a gas never anisotropises itself.
    c.isotropisation = std::max(0.0, 0.5 * (c.p / eta - scale_.cooling * tr.zeta));
  } else {
    const GranularGas::Viscosities v = gas_.viscosities(tr, c.T);
    c.stress = c.p - scale_.viscosity * (v.eta + v.gamma) * du / dz;
    c.normal_excess = -scale_.viscosity * v.eta_kinetic * (du / dz) / c.n;
  }
  if (du < 0) {
    const double sound = std::sqrt(2.0 * c.p / (m * c.n));
    c.stress += m * c.n * (av_.quadratic * du * du - av_.linear * sound * du);
  }
  c.zeta = scale_.cooling * tr.zeta;
  c.conductance = scale_.heat_flux * tr.kappa * c.n;
  c.mu_n = scale_.heat_flux * tr.mu * c.n;
  return std::isfinite(c.stress);
}

double CycleModel::wall_temperature(const CellState& c) const {
  if (anisotropic()) return c.T_z;
  if (wall_temperature_ == Settings::WallTemperature::isotropic) return c.T;
  return c.T * (1.0 + std::tanh(c.normal_excess / c.T));
}

bool CycleModel::evaluate_cells(const double* y) const {
  for (int j = 0; j < K_; ++j)
    if (!evaluate_cell(y, j, cell_[j])) return false;
  // Heat flux at the interior nodes: conduction through the two half cells in series (a cold dense
  // cluster beside a hot dilute gas), plus the density-gradient term with mu n of the cell the heat
  // leaves (donor cell): that term does not vanish with the temperature difference, so with a mean
  // of mu n a hot neighbour's mu drained a cell already at T -> 0 (measured: ln T to -600 in the
  // cell under the free top of an n = 10 bed, and CVODE stopped).
  for (int i = 1; i < K_; ++i) {
    const CellState &a = cell_[i - 1], &b = cell_[i];
    const double resistance = 0.5 * dM_[i - 1] / a.conductance + 0.5 * dM_[i] / b.conductance;
    const double donor_mu_n = b.n < a.n ? a.mu_n : b.mu_n;  // -mu dn/dz > 0: heat goes up, out of a
    q_[i] = -(b.T - a.T) / resistance - donor_mu_n * (b.n - a.n) / Mn_[i];
  }
  return true;
}

bool CycleModel::rhs(double t, const double* y, double* ydot, WallContact contact) const {
  if (!evaluate_cells(y)) return false;
  const double m = gas_.mass();
  // The walls' heat fluxes: the inelastic loss of the gas at the wall, in the wall's frame, at the
  // normal velocities' spread (wall_temperature).
  q_[0] = contact.piston ? -scale_.piston_loss * piston_wall_.loss(cell_[0].n, wall_temperature(cell_[0])) : 0.0;
  q_[K_] = contact.lid ? scale_.lid_loss * lid_wall_.loss(cell_[K_ - 1].n, wall_temperature(cell_[K_ - 1])) : 0.0;
  ydot[0] = y[u_index(0)];
  for (int i = 0; i <= K_; ++i) {
    const double below = i == 0 ? 0.0 : cell_[i - 1].stress;
    const double above = i == K_ ? 0.0 : cell_[i].stress;
    ydot[u_index(i)] = (below - above) / (m * Mn_[i]) - g_;
  }
  if (contact.piston) {
    ydot[0] = piston_velocity(piston_, t);
    ydot[u_index(0)] = piston_acceleration(piston_, t);
  }
  if (contact.lid) ydot[u_index(K_)] = 0.0;
  for (int j = 0; j < K_; ++j) {
    const CellState& c = cell_[j];
    const double du = y[u_index(j + 1)] - y[u_index(j)];
    const double dTdt = (-c.stress * du - (q_[j + 1] - q_[j])) / dM_[j] - c.zeta * c.T;
    ydot[theta_index(j)] = dTdt / c.T;
    ydot[tau_index(j)] = du * c.n / dM_[j];  // d ln tau / dt = (du/dM) / tau
    if (anisotropic()) {
      // The flux of z-energy: inside, q's share T_z / (2T) of the cell the heat leaves (so a component
      // near zero is not drained below it: shared equally, T_x -> 0 at the piston, measured); at an
      // edge, all of the wall's loss.
      auto z_share = [&](int node) {
        const CellState& donor = cell_[q_[node] > 0 ? node - 1 : node];
        return 0.5 * donor.T_z / donor.T;
      };
      const double sz_lo = j == 0 ? 1.0 : z_share(j), sz_hi = j + 1 == K_ ? 1.0 : z_share(j + 1);
      const double qz_lo = sz_lo * q_[j], qz_hi = sz_hi * q_[j + 1];
      const double qx_lo = (1 - sz_lo) * q_[j], qx_hi = (1 - sz_hi) * q_[j + 1];
      const double exchange = c.isotropisation * (c.T_z - c.T_x);
      const double dTz = 2 * (-c.stress * du - (qz_hi - qz_lo)) / dM_[j] - c.zeta * c.T_z - exchange;
      const double dTx = -2 * (qx_hi - qx_lo) / dM_[j] - c.zeta * c.T_x + exchange;
      ydot[anisotropy_index(j)] = dTz / c.T_z - dTx / c.T_x;
    }
  }
  return true;
}

double CycleModel::piston_reaction(double t, const double* y) const {
  // The edge node moving with the piston: m Mn_0 a_p = R - Pi_0 - m g Mn_0.
  CellState c;
  if (!evaluate_cell(y, 0, c)) return 0.0;
  return c.stress + gas_.mass() * Mn_[0] * (piston_acceleration(piston_, t) + g_);
}

double CycleModel::lid_reaction(const double* y) const {
  // The edge node at rest under the lid: 0 = Pi_{K-1} - R - m g Mn_K.
  CellState c;
  if (!evaluate_cell(y, K_ - 1, c)) return 0.0;
  return c.stress - gas_.mass() * g_ * Mn_[K_];
}

bool CycleModel::rates(double t, const double* y, WallContact contact, Rates& out) const {
  if (!evaluate_cells(y)) return false;
  out.fill(0.0);
  const double m = gas_.mass();
  if (contact.piston) {
    const double R = cell_[0].stress + m * Mn_[0] * (piston_acceleration(piston_, t) + g_);
    out[rate::piston_force] = R;
    out[rate::piston_work] = R * piston_velocity(piston_, t);
    out[rate::piston_loss] = scale_.piston_loss * piston_wall_.loss(cell_[0].n, wall_temperature(cell_[0]));
    out[rate::piston_contact] = 1.0;
  }
  if (contact.lid) {
    const CellState& c = cell_[K_ - 1];
    out[rate::lid_force] = c.stress - m * g_ * Mn_[K_];
    const double T_w = wall_temperature(c);
    out[rate::lid_loss] = scale_.lid_loss * lid_wall_.loss(c.n, T_w);
    out[rate::lid_collisions] = lid_wall_.collision_rate(c.n, T_w);
    out[rate::lid_contact] = 1.0;
  }
  double z = y[0];
  for (int i = 0; i <= K_; ++i) {
    const double u = y[u_index(i)];
    out[rate::flow_energy] += 0.5 * m * Mn_[i] * u * u;
    out[rate::mass_height] += Mn_[i] * z;
    if (i < K_) {
      const CellState& c = cell_[i];
      out[rate::bulk_loss] += dM_[i] * c.zeta * c.T;
      out[rate::thermal_energy] += dM_[i] * c.T;
      z += dM_[i] / c.n;
    }
  }
  return true;
}

void CycleModel::heat_by_impact(double* y, int cell, double dT_over_m) const {
  // The node's normal motion becomes the cell's heat: all of it into T_z in the anisotropic model.
  const double theta = y[theta_index(cell)], T_m = std::exp(theta);
  y[theta_index(cell)] = std::log(T_m + dT_over_m);
  if (anisotropic()) {
    const double a = y[anisotropy_index(cell)];
    const double Tz_m = 2 * T_m / (1 + std::exp(-a)), Tx_m = 2 * T_m / (1 + std::exp(a));
    y[anisotropy_index(cell)] = std::log((Tz_m + 2 * dT_over_m) / Tx_m);
  }
}

double CycleModel::impact_piston(double t, double* y) const {
  // The edge node takes the piston's velocity (perfectly inelastic node impact); the kinetic energy
  // it loses in the piston's frame heats the edge cell, so total energy changes by J v_p.
  const double m = gas_.mass(), v = piston_velocity(piston_, t), du = y[u_index(0)] - v;
  heat_by_impact(y, 0, 0.5 * Mn_[0] * du * du / dM_[0]);
  y[0] = piston_position(piston_, t);
  y[u_index(0)] = v;
  return -m * Mn_[0] * du;
}

double CycleModel::impact_lid(double* y) const {
  const double m = gas_.mass(), du = y[u_index(K_)];
  heat_by_impact(y, K_ - 1, 0.5 * Mn_[K_] * du * du / dM_[K_ - 1]);
  y[u_index(K_)] = 0.0;
  // The top edge sits on the lid exactly: the slack goes to z_0 (the heights are z_0 + sum dz).
  y[0] += z_lid_ - top_height(y);
  return -m * Mn_[K_] * du;
}

void CycleModel::snap_to_walls(double t, double* y, WallContact contact) const {
  if (contact.piston) {
    y[0] = piston_position(piston_, t);
    y[u_index(0)] = piston_velocity(piston_, t);
  }
  if (contact.lid) {
    y[u_index(K_)] = 0.0;
    const double top = top_height(y);
    if (!contact.piston) {
      y[0] += z_lid_ - top;
    } else {
      // Squeezed between both walls: every cell takes its share of the mismatch.
      const double stretch = std::log((z_lid_ - y[0]) / (top - y[0]));
      for (int j = 0; j < K_; ++j) y[tau_index(j)] += stretch;
    }
  }
}

std::string CycleModel::describe(const double* y) const {
  const auto z = heights(y);
  int dense = 0, cold = 0;
  for (int j = 1; j < K_; ++j) {
    if (y[tau_index(j)] < y[tau_index(dense)]) dense = j;
    if (y[theta_index(j)] < y[theta_index(cold)]) cold = j;
  }
  std::string anisotropy;
  if (anisotropic()) {
    int far = 0;
    for (int j = 1; j < K_; ++j)
      if (std::abs(y[anisotropy_index(j)]) > std::abs(y[anisotropy_index(far)])) far = j;
    anisotropy = fmt::format("; most anisotropic cell {} at z = {:.4g} m, T_z/T_x = {:.3g}; densest cell's T_z/T_x = {:.3g}",
                             far, 0.5 * (z[far] + z[far + 1]), std::exp(y[anisotropy_index(far)]),
                             std::exp(y[anisotropy_index(dense)]));
  }
  return fmt::format("densest cell {} of {} at z = {:.4g} m, area fraction {:.4f}; coldest cell {} at z = {:.4g} m, "
                     "T/m = {:.3g} m^2/s^2; edges at z = {:.4g} and {:.4g} m, u = {:.3g} and {:.3g} m/s",
                     dense, K_, 0.5 * (z[dense] + z[dense + 1]), gas_.area_fraction(number_density(y, dense)), cold,
                     0.5 * (z[cold] + z[cold + 1]), temperature(y, cold) / gas_.mass(), z[0], z[K_],
                     y[u_index(0)], y[u_index(K_)]) + anisotropy;
}

double CycleModel::energy(const double* y) const {
  const double m = gas_.mass();
  double e = 0, z = y[0];
  for (int i = 0; i <= K_; ++i) {
    const double u = y[u_index(i)];
    e += Mn_[i] * m * (0.5 * u * u + g_ * z);
    if (i < K_) {
      e += dM_[i] * m * std::exp(y[theta_index(i)]);
      z += dM_[i] * std::exp(y[tau_index(i)]);
    }
  }
  return e;
}

}  // namespace vgas::hydro
