#pragma once
// The cycle-resolved continuum problem (docs/physics.md §5b) as a semi-discrete ODE system, apart from
// any integrator (the steady model's habit: physics in a residual, the solver elsewhere).
//
// Lagrangian mass coordinate, compatible staggered scheme: nodes i = 0..K carry z_i and u_i (mass
// m Mn_i per width: half of each neighbouring cell); cells j = 0..K-1 carry T_j, and their density
// n_j = dM_j / (z_{j+1} - z_j) follows from the node heights, so mass is conserved exactly. Kinetic
// plus internal energy changes only through cooling and the walls: the work -Pi du of a cell is
// exactly the kinetic energy its stress removes from its two nodes.
// State, interleaved so that the Jacobian is banded, with log variables so that T > 0 and n > 0
// by construction:
//   y[0] = z_0 (m, the bottom edge of the gas),  y[1+3i] = u_i (m/s) for nodes i = 0..K,
//   y[2+3j] = ln(T_j / m),  y[3+3j] = ln(tau_j / 1 m^2), tau_j = 1/n_j = (z_{j+1} - z_j) / dM_j.
// Heights follow from z_0 and the tau_j; a cell's density is its own variable, so the integrator's
// tolerance means the same thing in a dilute gas and in a cluster at close packing.
// Walls push but never pull (Shattuck): each wall is in contact (the edge node moves with it, the
// wall's reaction is an output) or free (zero normal stress on the edge; it flies under gravity).
//
// The anisotropic model ([hydro] model = "anisotropic", docs/hydro.md) adds per cell
//   y[4+4j] = ln(T_z,j / T_x,j)   (the layout's stride becomes 4; y[2+4j] stays ln(T/m), T = (T_z + T_x)/2)
// and carries the shear stress by the kinetic anisotropy instead of eta du/dz:
//   P_zz = p(n, T) + n (T_z - T_x)/2 - gamma du/dz,
//   dT_z/dt = 2 (-P_zz du - dq_z)/dM - zeta T_z - nu (T_z - T_x),  dT_x/dt = -2 dq_x/dM - zeta T_x + nu (T_z - T_x),
// the compression work going to T_z, the heat flux shared inside as the energy of the cell it leaves
// (q_z = q T_z / 2T, q_x = q T_x / 2T; equal at isotropy) and the
// walls' losses taken from T_z alone, at D(n, T_z) (the closure test's wall candidate, docs/closure.md).
// The relaxation 2 nu + zeta = p / eta makes the quasi-steady anisotropy n (T_z - T_x)/2 = -eta du/dz:
// the Navier–Stokes stress of the cycle model is its limit.
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/model/piston.hpp"
#include "hydro/constitutive.hpp"
#include "hydro/lid_wall.hpp"
#include "hydro/mass_grid.hpp"
#include "hydro/settings.hpp"

namespace vgas::hydro {

struct WallContact {
  bool piston = false, lid = false;
};

// von Neumann–Richtmyer artificial viscosity, in compressions only: Q = m n (c2 du^2 + c1 c |du|)
// with du < 0 the velocity jump across a cell and c = sqrt(2 p / (m n)) (docs/physics.md §5b).
struct ArtificialViscosity {
  double quadratic = 1.0;
  double linear = 0.2;
};

// What the time averages are made of, per unit width; integrated alongside the state.
namespace rate {
enum : int {
  lid_force,        // the lid's reaction (N/m), in contact only
  piston_force,     // the piston's reaction (N/m)
  piston_work,      // reaction x piston velocity (W/m)
  bulk_loss,        // sum dM zeta T (W/m)
  lid_loss,         // inelastic loss at the lid (W/m)
  piston_loss,      // inelastic loss at the piston, in its frame (W/m)
  lid_collisions,   // lid collisions per width per second (kinetic rate at the wall)
  thermal_energy,   // sum dM T (J/m)
  flow_energy,      // sum Mn m u^2 / 2 (J/m)
  mass_height,      // sum Mn z (m/m): the centre of mass times M_total
  piston_contact,   // 1 while in contact (s/s)
  lid_contact,
  count
};
}
using Rates = std::array<double, rate::count>;

class CycleModel {
 public:
  // `scale`: each closure times a constant ([hydro] closure_scale, hydro/settings.hpp); all 1 by default.
  // `anisotropic`: T_z and T_x apart (above); false: the Navier–Stokes cycle model.
  CycleModel(const GranularGas& gas, PistonMotion piston, LidWall piston_wall, LidWall lid_wall, MassGrid grid,
             double mass_per_width, double z_lid, double g, ArtificialViscosity viscosity = {},
             Settings::ClosureScale scale = {}, bool anisotropic = false,
             Settings::WallTemperature wall_temperature = Settings::WallTemperature::normal);

  int cells() const { return K_; }
  int size() const { return stride_ * K_ + 2; }
  bool anisotropic() const { return stride_ == 4; }
  // Widest coupling of the interleaved layout (a cell's energy row reaches its neighbours' tau, and
  // in the anisotropic model their anisotropy).
  int bandwidth() const { return stride_ + 2; }
  int u_index(int node) const { return 1 + stride_ * node; }
  int theta_index(int cell) const { return 2 + stride_ * cell; }
  int tau_index(int cell) const { return 3 + stride_ * cell; }
  int anisotropy_index(int cell) const { return 4 + stride_ * cell; }  // anisotropic model only

  // dy/dt; false when a value is not finite or a cell has collapsed (the integrator retries).
  bool rhs(double t, const double* y, double* ydot, WallContact contact) const;
  // The integrands of the time averages at (t, y).
  bool rates(double t, const double* y, WallContact contact, Rates& out) const;
  // The walls' reactions per width (positive: the wall pushes the gas), as if in contact.
  double piston_reaction(double t, const double* y) const;
  double lid_reaction(const double* y) const;
  // Contact ends where the reaction falls below -hold, hold = m Mn_edge 1e-3 (g + max|a_p|) [choice]:
  // an edge node released at exactly zero reaction can bounce back on its wall ever faster (a Zeno
  // chatter, measured: 2000 impacts in a few ms at n = 6, 15 Hz); the band stops that at the cost of
  // a pull of at most 1e-3 of the edge node's weight-plus-inertia scale.
  double piston_release_margin(double t, const double* y) const { return piston_reaction(t, y) + hold_piston_; }
  double lid_release_margin(const double* y) const { return lid_reaction(y) + hold_lid_; }

  // Impact of the gas edge on a wall: the edge node takes the wall's velocity (perfectly inelastic
  // node impact), its lost kinetic energy becomes heat of the edge cell, so total energy changes by
  // the wall's impulse times its velocity. Returns the impulse per width given to the gas.
  double impact_piston(double t, double* y) const;
  double impact_lid(double* y) const;
  // Puts an edge exactly on its wall (z and u) when in contact: keeps states fed back by the
  // periodic solver consistent with their contact flags.
  void snap_to_walls(double t, double* y, WallContact contact) const;

  // Field values of a state.
  double number_density(const double* y, int cell) const { return std::exp(-y[tau_index(cell)]); }
  double temperature(const double* y, int cell) const;
  // T_z and T_x of a cell (both T in the Navier–Stokes model).
  std::pair<double, double> temperatures_zx(const double* y, int cell) const;
  std::vector<double> heights(const double* y) const;  // z_0 .. z_K
  double top_height(const double* y) const;             // z_K
  // A state from node heights, node velocities and cell temperatures.
  std::vector<double> state_from(const std::vector<double>& z, const std::vector<double>& u,
                                 const std::vector<double>& T) const;
  double energy(const double* y) const;  // kinetic + thermal + potential, per width (J/m)
  // One line about a state, for failure messages: the densest and the coldest cell, the edges.
  std::string describe(const double* y) const;

  const GranularGas& gas() const { return gas_; }
  const PistonMotion& piston() const { return piston_; }
  const LidWall& lid_wall() const { return lid_wall_; }
  double mass_per_width() const { return M_total_; }
  double z_lid() const { return z_lid_; }
  double g() const { return g_; }
  const std::vector<double>& cell_mass() const { return dM_; }
  const std::vector<double>& node_mass() const { return Mn_; }
  // Evaluations at densities past the cap (nu_c - 1e-4), where the pressure is continued.
  long capped_evaluations() const { return capped_; }

 private:
  struct CellState {
    double n, T, p, stress, zeta, conductance, mu_n;
    double T_z, T_x, isotropisation;  // T_z = T_x = T and nu = 0 in the Navier–Stokes model
    double normal_excess;             // T_z - T the Navier–Stokes stress implies, -eta_k (du/dz) / n
  };
  bool evaluate_cell(const double* y, int j, CellState& c) const;
  // The normal velocities' spread a wall sees: the anisotropic model's T_z; in the Navier–Stokes model
  // (wall_temperature = normal) the T_z its stress implies, T_z - T = -eta_k (du/dz) / n (eta_k the kinetic
  // part of the shear viscosity: the collisional part moves momentum, not the velocities' spread), bounded to
  // (0, 2T) as T (1 + tanh((T_z - T)/T)) [choice: equal to first order; beside the walls Kn ~ 1 and
  // the linear form reaches T_z < 0]; or T (isotropic).
  double wall_temperature(const CellState& c) const;
  // Adds dT/m (per disk, m^2/s^2) to a cell's temperature from an edge node's impact.
  void heat_by_impact(double* y, int cell, double dT_over_m) const;
  bool evaluate_cells(const double* y) const;

  const GranularGas& gas_;
  PistonMotion piston_;
  LidWall piston_wall_, lid_wall_;
  int K_, stride_;
  double M_total_, z_lid_, g_;
  ArtificialViscosity av_;
  Settings::ClosureScale scale_;
  Settings::WallTemperature wall_temperature_;
  std::vector<double> dM_, Mn_;
  mutable std::vector<CellState> cell_;  // scratch of the last evaluation; one model per thread
  mutable std::vector<double> q_;        // heat flux at the K + 1 nodes (positive upwards)
  double n_cap_, hold_piston_, hold_lid_;
  mutable long capped_ = 0;
};

}  // namespace vgas::hydro
