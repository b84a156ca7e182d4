#pragma once
// The collision rate the DSMC level realises, which sets its time step (docs/dsmc.md, "Time
// step"): per cell, the collisions its disks took part in over a window of steps, divided by the
// time its disks spent there; the window's rate is the largest over the cells that held at least
// `min_count` disks on average (fewer make a noisy count). Counting what the collider did, not an
// Enskog estimate of what it might do, keeps the step off the majorants and off the density spike
// of the layer a wall collects (the contact density P/T, several times the bulk's).
#include <vector>

namespace vgas::dsmc {

class RealisedRate {
 public:
  explicit RealisedRate(int min_count) : min_count_(min_count) {}

  // A step of length `dt`: the disks per cell and the collisions each cell's disks took part in
  // (EnskogCollider::cell_collisions). A new grid (another cell count) starts a new window.
  void add_step(const std::vector<int>& count, const std::vector<int>& collisions, double dt);
  int steps() const { return steps_; }
  // The window's rate (collisions per disk per second) and a new window; 0 when no cell qualified.
  double close_window();

 private:
  int min_count_;
  int steps_ = 0;
  std::vector<double> collisions_, disk_time_, disk_steps_;
};

}  // namespace vgas::dsmc
