#pragma once
// Profiles of the cycle-resolved model on the common z grid (docs/physics.md §3), time-averaged and per
// bin of the piston phase, from states sampled at regular times over the periodic cycle. Each
// Lagrangian cell spreads its disks uniformly over [z_j, z_{j+1}], so a bin's n is exact for the
// discrete state; T is the thermal (local-mean-velocity) temperature, n-weighted; u_z is the
// n-weighted mean velocity. Also the centre of mass at every sample: z_cm(phase).
#include <vector>

#include "core/run/result.hpp"
#include "hydro/cycle_model.hpp"

namespace vgas::hydro {

class CycleProfiles {
 public:
  CycleProfiles(const CycleModel& model, double z_lo, double z_hi, int bins, int phase_bins);
  void add(const double* y, double phase);
  // [0]: time average; then one set per phase bin (when phase_bins > 0).
  std::vector<ProfileSet> result() const;
  const std::vector<double>& sample_phases() const { return phases_; }
  const std::vector<double>& centre_of_mass() const { return z_cm_; }

 private:
  struct Sums {
    std::vector<double> n, nT, nTz, nTx, nu, nKn;
    int samples = 0;
  };
  ProfileSet finish(const Sums& s, double lo, double hi) const;
  const CycleModel& model_;
  double z_lo_, dz_;
  int bins_, phase_bins_;
  std::vector<Sums> sets_;
  std::vector<double> phases_, z_cm_;
};

}  // namespace vgas::hydro
