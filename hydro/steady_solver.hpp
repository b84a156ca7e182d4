#pragma once
// The steady solver (docs/physics.md §5; Cantera's fallback ladder): Newton with a banded
// difference-quotient Jacobian (KINSOL), full steps first, then with line search; when Newton
// fails, pseudo-transient continuation of the energy equation, dT/dt = -(dq/dM + zeta T),
// integrated by IDA (the z and p rows stay algebraic), with Newton again after each stage of
// pseudo time. The last rung, continuation in N with regridding, is mass_continuation.hpp. The
// solver statistics come back as data.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hydro/hydro_model.hpp"

namespace vgas::hydro {

struct SolverOptions {
  double tolerance = 1e-10;   // max-norm of the dimensionless residual
  int max_newton_iterations = 60;
  int pseudo_stages = 14;     // stages of pseudo time, each ~ 4x longer than the last
  int pseudo_steps_per_stage = 300;
  bool allow_pseudo_transient = true;
  // KINSOL's own per-iteration print (0 none, 1-3 more detail): for debugging a solve from a test
  // or a bench; library code reads no environment.
  int kinsol_print_level = 0;
  // Asked between rungs and stages: a reason to stop (cancelled, out of wall time), or nothing.
  std::function<std::optional<std::string>()> should_stop;
  std::optional<std::string> stop_reason() const { return should_stop ? should_stop() : std::nullopt; }
};

struct SolverStats {
  bool converged = false;
  long newton_iterations = 0;  // all KINSOL iterations, over every attempt
  long function_evaluations = 0;
  long pseudo_steps = 0;       // IDA steps
  int newton_attempts = 0;
  int fallbacks_used = 0;      // pseudo-transient stages used
  double residual_norm = 0;    // max-norm of the dimensionless residual at the returned state
  std::string failure;         // why it did not converge (empty when it did)
  std::string path;            // the ladder taken, e.g. "newton" or "newton>newton-ls>ida(1)>newton"
};

class SteadySolver {
 public:
  SteadySolver(const HydroModel& model, SolverOptions options);
  ~SteadySolver();
  SteadySolver(const SteadySolver&) = delete;
  SteadySolver& operator=(const SteadySolver&) = delete;

  // Solves in place from the initial state y; on failure y holds the best state found (finite).
  SolverStats solve(std::vector<double>& y);
  double residual_norm(const std::vector<double>& y) const;

 private:
  bool newton(std::vector<double>& y, SolverStats& stats, bool line_search);
  bool newton_ladder(std::vector<double>& y, SolverStats& stats);
  bool pseudo_transient(std::vector<double>& y, SolverStats& stats);
  const HydroModel& model_;
  SolverOptions options_;
  void* context_ = nullptr;  // SUNContext
};

}  // namespace vgas::hydro
