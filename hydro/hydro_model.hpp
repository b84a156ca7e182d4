#pragma once
// The steady continuum problem in the mass coordinate (docs/physics.md §5), as a residual apart from any
// solver (Cantera's `eval(x, r, rdt)` habit): the same residual serves Newton (KINSOL) and, with a
// time-derivative term on the energy rows, pseudo-transient continuation (IDA).
//
// Grid: nodes M_i = M_total s_i, i = 0..K. Unknowns per node, interleaved (banded Jacobian):
//   y[3i]   = (z_i - z_bottom) / H           H = z_lid - z_bottom
//   y[3i+1] = ln(T_i / m)                    (T/m in m^2/s^2; T > 0 by construction)
//   y[3i+2] = ln(p_lid / (1 N/m))            (a copy per node, so the Jacobian stays banded)
// Pressure p(M) = p_lid + m g (M_total - M) is explicit; n_i from inverting the equation of state.
// Rows per node:
//   3i:   i = 0: z_0 = z_bottom;  i > 0: z_i - z_{i-1} = dM (1/n_{i-1} + 1/n_i)/2  (trapezoid)
//   3i+1: energy on the control volume [M_{i-1/2}, M_{i+1/2}]:
//         q_{i+1/2} - q_{i-1/2} + dM_cv zeta_i T_i = 0,  q_{i+1/2} = -n [kappa dT + mu dn] / dM
//         at the cell midpoint; the walls supply q_{-1/2} (power into the gas) and q_{K+1/2}
//         (power out of it), or own the row outright (a wall that fixes T: T = T_w). The model asks
//         the walls through `Boundary` (hydro/boundary.hpp) and never which wall it has.
//   3i+2: i < K: p_lid copies equal;  i = K: z_K = z_lid.
// Rows are made dimensionless: the z rows relative to the cell's own dz, the energy rows relative
// to the size of their terms (plus the conductive scale n kappa T / dM, so a uniform-T state is not
// a 0/0), so that KINSOL's tolerance means the same thing in a hot dilute gas and a cold cluster.
#include <vector>

#include "hydro/constitutive.hpp"
#include "hydro/mass_grid.hpp"
#include "hydro/wall_flux.hpp"

namespace vgas::hydro {

struct ModelGeometry {
  double mass_per_width;  // M_total = N / L (1/m)
  double z_bottom, z_lid;
  double g = 0;
};

// The solution fields at the nodes, and the energy budget per unit width (W/m).
struct HydroFields {
  std::vector<double> M, z, T, n, p, zeta;
  std::vector<double> q;  // at the K + 2 faces: q[0] = wall flux at the piston, ..., q[K+1] at the lid
  double p_lid = 0;
  double power_into_gas = 0;   // q[0]: net into the gas at the bottom (<Pi> for the piston)
  double piston_work = 0;      // the bottom wall's work on the gas
  double piston_loss = 0;      // the inelastic loss at the bottom wall
  double lid_loss = 0;         // q[K+1]: net out of the gas at the top (D for the lid)
  double bulk_loss = 0;        // sum dM_cv zeta T  (= int Gamma dz)
};

class HydroModel {
 public:
  HydroModel(const GranularGas& gas, BottomWall bottom, TopWall top, MassGrid grid, ModelGeometry geometry);

  int nodes() const { return grid_.cells() + 1; }
  int size() const { return 3 * nodes(); }
  static constexpr int upper_bandwidth = 4;
  static constexpr int lower_bandwidth = 3;

  // F(y) (+ the pseudo-time term W(y) ydot on the energy rows when ydot != nullptr). Returns false
  // when a value is not finite (KINSOL and IDA then treat it as a recoverable error).
  bool residual(const double* y, double* F, const double* ydot = nullptr) const;
  // Which unknowns carry a time derivative in the pseudo-transient form (1) or are algebraic (0).
  std::vector<double> differential_ids() const;
  HydroFields fields(const double* y) const;

  // A state from a temperature profile (at the nodes) and p_lid: z by the same trapezoid rule.
  std::vector<double> state_from(const std::vector<double>& T, double p_lid) const;
  // The p_lid that makes the trapezoid heights of the given T profile reach the lid exactly.
  double lid_pressure_for(const std::vector<double>& T) const;

  // The continuation parameter of the solver's last rung (continuation in the number of disks):
  // the same walls and tables, another N / L; the state vector keeps its meaning on the s grid.
  void set_mass_per_width(double mass_per_width);
  // Another grid (the regrid rung); states must be mapped onto it (adaptive_grid.hpp).
  void set_grid(MassGrid grid);

  const GranularGas& gas() const { return gas_; }
  const MassGrid& grid() const { return grid_; }
  const ModelGeometry& geometry() const { return geo_; }
  const BottomWall& bottom() const { return bottom_; }
  const TopWall& top() const { return top_; }
  double pressure_at(int node, double p_lid) const;

 private:
  double height_for(const std::vector<double>& T, double p_lid) const;
  // Memo of the equation of state and the transport coefficients, keyed on the unknowns they
  // depend on (bitwise): a difference-quotient Jacobian perturbs a few columns per residual, so
  // most nodes and cells repeat their last inputs. A pure-function cache, not state: one model is
  // used by one thread at a time.
  struct NodeMemo {
    double theta, lam, n, zeta;
  };
  struct CellMemo {
    double keys[4];  // theta_i, theta_{i+1}, lambda_i, lambda_{i+1}
    double n, kappa, mu;
  };
  mutable std::vector<NodeMemo> node_memo_;
  mutable std::vector<CellMemo> cell_memo_;
  // The residual's node arrays (T, n, zeta, q, sink, conductivity), kept between calls so that a
  // residual allocates nothing; scratch, not state (one model per thread, as the memos).
  struct Scratch {
    std::vector<double> T, n, zeta, q, sink, cond;
  };
  mutable Scratch scratch_;
  const GranularGas& gas_;
  BottomWall bottom_;
  TopWall top_;
  MassGrid grid_;
  ModelGeometry geo_;
  std::vector<double> M_, dM_, dMcv_;
};

}  // namespace vgas::hydro
