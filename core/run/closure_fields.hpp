#pragma once
// The fields of the closure test, derived from the raw sums of core/run/closure_sampler.hpp, with
// their errors (docs/closure.md, "What is measured"). Every field of a bin is a function of the
// bin's sums per block; its error comes from the block series by the delta method
// (core/stats/correlated_error.hpp), so two fields of one bin, or a field and a closure evaluated at the
// measured fields, keep their correlation.
#include <map>
#include <string>
#include <vector>

#include "core/run/result.hpp"

namespace vgas {

// The sums of one bin of a set, per block or as means over blocks.
struct BinSums {
  double time, w, w_vz, w_vx2, w_vz2, w_vz3, w_vx2vz, collisional_zz, collisional_xx, collisional_energy, pairs,
      pair_g, pair_g2, pair_g3, pair_loss;
};
inline constexpr int bin_sum_count = 15;
BinSums bin_sums_from(const double* values);  // bin_sum_count values in BinSums' order
// Appends the bin's bin_sum_count block series (in BinSums' order) to `series`; `grid` is "" for
// the lab grid, ClosureSampler::piston_frame for the grid that moves with the piston.
void append_bin_series(const ClosureSet& set, int bin, std::vector<std::vector<double>>& series,
                       const std::string& grid = "");

// The measured fields of a bin (per unit area; T in J; u in m/s; stresses in N/m; heat fluxes in
// W/m, upwards, in the frame of the bin's mean flow; dissipation in W/m^2).
struct BinFields {
  double n, u_z, T_x, T_z, T;
  double P_kin_zz, P_kin_xx, P_col_zz, P_col_xx, P_zz, P_xx;
  double q_kin, q_col, q;
  double dissipation, pair_rate;  // loss and collisions per area and time (at the contact point)
  double g1, g2, g3;              // <g_n>, <g_n^2>, <g_n^3> of the pairs colliding in the bin
};
BinFields bin_fields(const BinSums& s, const ClosureData& c);
// The fields by name, in output order ("n", "u_z", ..., "g3"), and their units.
struct FieldName {
  const char* name;
  double BinFields::*member;
  const char* unit;
};
const std::vector<FieldName>& bin_field_names();

// Every field of every bin of set `set` on a grid ("" or ClosureSampler::piston_frame), with errors.
// On the piston-frame grid u_z is the velocity relative to the piston.
std::map<std::string, std::vector<Estimate>> measured_fields(const ClosureData& c, int set, const std::string& grid = "");

// A wall's contacts in a set, per unit length of wall and time: rate (1/(m s)), mean impact speed
// (m/s), mean square speed, power given to the gas (W/m), loss in the wall's frame (W/m), force on
// the gas (N/m). `wall` is "piston" or "lid".
struct WallFields {
  double rate, speed, speed2, power, loss, force;
};
// From the means of a wall's series (time, hits, speed, speed2, gain, loss, impulse).
WallFields wall_fields(const std::vector<double>& means, const ClosureData& c);
void append_wall_series(const ClosureSet& set, const std::string& wall, std::vector<std::vector<double>>& series);

// The balance laws at the grid's nodes, over the set's windows (docs/closure.md, "The balances"):
// the change of the hat-weighted number, z-momentum and energy between the windows' boundaries
// minus the fluxes and sources measured in between. Zero within errors when the fields are right.
struct NodeBalance {
  Estimate mass;      // disks (per block)
  Estimate momentum;  // N s
  Estimate energy;    // J
  double momentum_scale = 0, energy_scale = 0;  // the largest term's magnitude, for relative reading
};
std::vector<NodeBalance> node_balances(const ClosureData& c, int set);

}  // namespace vgas
