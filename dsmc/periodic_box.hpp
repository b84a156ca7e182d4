#pragma once
// A homogeneous DSMC gas in a doubly periodic box (no walls, no gravity): the test bed for the
// collision step (homogeneous cooling, docs/physics.md §7) and the DSMC benchmark case that is
// comparable with other codes. The same cells, sort and Enskog collision step as the vibrated box.
#include <cstdint>
#include <optional>
#include <variant>

#include "core/model/restitution.hpp"
#include "core/scene/scene.hpp"
#include "dsmc/cell_grid.hpp"
#include "dsmc/cell_sort.hpp"
#include "dsmc/enskog_collider.hpp"
#include "dsmc/particle_arrays.hpp"
#include "dsmc/random_stream.hpp"

namespace vgas::dsmc {

struct PeriodicBoxSpec {
  double width = 0.1, height = 0.1;  // m
  int columns = 1, rows = 1;         // cells
  double diameter = 0.002, mass = 3e-5;
  int sim_disks = 10000;
  double area_fraction = 0.1;        // of the real gas: sets the real density and the weight
  RestitutionLaw law = ConstantRestitution{1.0};
  std::optional<RotationSpec> rotation;
  double speed = 1.0;                // initial Maxwellian sqrt(T/m) (m/s)
  std::uint64_t seed = 1;
  bool stream = true;                // move the disks (off: a purely homogeneous collision process)
};

// One collider per (law of the list, spin on/off), chosen once per box.
template <class Laws>
struct ColliderVariant;
template <class... Laws>
struct ColliderVariant<LawList<Laws...>> {
  using type = std::variant<EnskogCollider<Laws, false>..., EnskogCollider<Laws, true>...>;
};

class PeriodicBox {
 public:
  using AnyCollider = ColliderVariant<BuiltinLaws>::type;
  explicit PeriodicBox(const PeriodicBoxSpec& spec);

  void advance(double dt, int steps);
  double time() const { return time_; }

  double real_density() const { return density_; }
  double chi() const;                                 // at the real area fraction
  double temperature() const;                         // T = m <|v - u|^2> / 2 (per degree of freedom)
  double sonine_a2() const;                           // from <c^4>/<c^2>^2 = 2 (1 + a2) in 2D
  double collision_frequency() const;                 // Enskog: 2 n d chi sqrt(pi T / m)
  double momentum_x() const, momentum_z() const;      // per simulated disk (m/s)
  const CollisionTally& tally() const { return tally_; }
  const ParticleArrays& particles() const { return p_; }
  long long steps() const { return steps_; }

 private:
  template <class Collider>
  void run(Collider& collider, double dt, int steps);

  PeriodicBoxSpec spec_;
  double density_;
  ParticleArrays p_;
  CellGrid grid_;
  CellSorter sorter_;
  CellOccupancy occ_;
  std::vector<double> cell_density_;
  RandomStream rng_;
  CollisionTally tally_;
  double time_ = 0;
  long long steps_ = 0;
  AnyCollider collider_;
};

}  // namespace vgas::dsmc
