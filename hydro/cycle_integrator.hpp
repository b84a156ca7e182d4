#pragma once
// Time integration of the cycle-resolved model (docs/physics.md §5b) by CVODES: BDF with a banded
// difference-quotient Jacobian (stiff conduction and viscosity in dense cells), the time averages
// as error-controlled quadratures, and root functions for the walls' switches: a wall in contact
// lets go where its reaction would pull, a free edge meets its wall where the gap closes. The
// integrator stops at every switch, and at the parabolic piston's jumps of acceleration, and
// restarts there. CVODE rather than IDA because each contact state is an ODE once the wall's motion
// is imposed on the edge node: no algebraic rows are left.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/scene/errors.hpp"
#include "hydro/cycle_model.hpp"

namespace vgas::hydro {

// The stopping rule ended an integration (wall time, cancelled): not a failure of the model.
class IntegrationInterrupted : public RuntimeFailure {
 public:
  using RuntimeFailure::RuntimeFailure;
};

// Absolute tolerances only (CVODE's relative tolerance is 0): the log variables' absolute error is
// a relative error of T and tau, which a relative tolerance on |ln tau| ~ 10 would not be.
struct IntegratorOptions {
  double tolerance = 1e-6;       // ln T and ln tau; velocities in units of V, heights of the box
  double speed_scale = 1.0;      // V (m/s)
  double height_scale = 1.0;     // m
  long max_steps = 200000;       // per cycle
  int max_switches = 2000;       // per cycle: a chattering edge is a failure, not a hang
  long steps_per_check = 2000;   // CVODE steps between two returns of CVode (and asks of should_stop)
  // Asked at every right-hand side evaluation and every steps_per_check steps: a reason to stop
  // (wall time, cancelled), or nothing. A dense cluster can take 10^5 steps in one cycle, and one
  // step on 20000 cells takes ~10 ms; the run's wall-time limit must still hold.
  std::function<std::optional<std::string>()> should_stop;
};

// What one stretch of integration adds up (per unit width).
struct CycleTotals {
  Rates integral{};             // time integrals of the rates
  double piston_impulse = 0;    // impulses given to the gas at impacts (N s / m)
  double lid_impulse = 0;       // impulses given to the lid (N s / m, positive upwards)
  double piston_impulse_work = 0;  // J v_p summed: the piston's work at impacts
  int piston_impacts = 0, lid_impacts = 0, piston_releases = 0, lid_releases = 0;
  int missed_impacts = 0;       // edges found past a wall between roots (then impacts booked there)
  long steps = 0, rhs_evaluations = 0, jacobians = 0, restarts = 0;
  void add(const CycleTotals& o);
};

class CycleIntegrator {
 public:
  CycleIntegrator(const CycleModel& model, IntegratorOptions options);
  ~CycleIntegrator();
  CycleIntegrator(const CycleIntegrator&) = delete;
  CycleIntegrator& operator=(const CycleIntegrator&) = delete;

  using Sampler = std::function<void(double t, const double* y, WallContact contact)>;
  // Integrates y from t0 to t1 in place (contact flags too), calling `sample` at each of the sorted
  // `sample_times` inside (t0, t1]. Throws RuntimeFailure when the integration fails, and
  // IntegrationInterrupted (y then part-way) when should_stop gives a reason.
  CycleTotals advance(double t0, double t1, std::vector<double>& y, WallContact& contact,
                      const std::vector<double>& sample_times = {}, const Sampler& sample = {});

  // Replaces the options' should_stop (the measured period after an interruption gets a grace).
  void set_should_stop(std::function<std::optional<std::string>()> should_stop);

  // Contact flags consistent with a state at time t: an edge at (or past) its wall is in contact
  // unless the wall would pull it; the state is snapped onto the walls it touches.
  WallContact settle_contacts(double t, std::vector<double>& y, WallContact hint) const;

 private:
  void restart(double t, std::vector<double>& y, WallContact contact);
  bool catch_missed_impacts(double t, std::vector<double>& y, WallContact& contact, CycleTotals& totals) const;
  void harvest(CycleTotals& totals);
  // At a root of the switching functions: impacts and releases, then an edge that would at once pull.
  void switch_walls(double t, std::vector<double>& y, WallContact& contact, CycleTotals& totals);
  // A negative CVODE flag: stopped by the stopping rule (IntegrationInterrupted) or failed (RuntimeFailure).
  [[noreturn]] void throw_failure(int flag, double reached, double t0, double t1, const WallContact& contact) const;
  const CycleModel& model_;
  IntegratorOptions options_;
  struct Sundials;
  Sundials* s_;
};

}  // namespace vgas::hydro
