#pragma once
// The collision rate the DSMC level realises, which sets its time step (docs/dsmc.md, "Time
// step"): per cell, the collisions its disks took part in over the last steps (an exponential
// memory of `memory_steps` steps), divided by the time its disks spent there; the estimate is the
// largest over the cells that held at least `min_count` disks on average (fewer make a noisy
// count). Counting what the collider did, not an Enskog estimate of what it might do, keeps the
// step off the majorants and off the density spike of the layer a wall collects (the contact
// density P/T, several times the bulk's).
#include <vector>

namespace vgas::dsmc {

class RealisedRate {
 public:
  RealisedRate(int min_count, double memory_steps);

  // A step of length `dt`: the disks per cell and the collisions each cell's disks took part in
  // (EnskogCollider::cell_collisions). A grid of another cell count starts the memory afresh.
  void add_step(const std::vector<int>& count, const std::vector<int>& collisions, double dt);
  // Forget the cells (a new grid); the estimate stays until cells of the new grid qualify.
  void reset();
  // Collisions per disk per second, once cells have been remembered for half the memory (until
  // then, and after a reset, the last estimate stands).
  bool has_rate() const { return has_rate_; }
  double rate() const { return rate_; }

 private:
  int min_count_;
  double keep_;         // the memory's factor per step, 1 - 1 / memory_steps
  double ready_weight_;  // half the memory
  bool has_rate_ = false;
  double weight_ = 0;   // sum of keep^k over the remembered steps
  double rate_ = 0;
  std::vector<double> collisions_, disk_time_, disk_steps_;
};

}  // namespace vgas::dsmc
