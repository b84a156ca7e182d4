#include "hydro/steady_solver.hpp"

#include <ida/ida.h>
#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunmatrix/sunmatrix_band.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <optional>
#include <string>

#include "hydro/sundials_check.hpp"

namespace vgas::hydro {
namespace {

SUNContext ctx_of(void* p) { return static_cast<SUNContext>(p); }

void quiet_errors(int, const char*, const char*, char*, void*) {}  // reported through flags instead

// What KINSOL's and IDA's residual callbacks see. The stopping rule is asked at every residual
// evaluation (a clock read against a residual of K nodes): one KINSol or IDASolve call on a large
// grid runs for many seconds, and between the rungs alone a 5 s limit was overrun by 5 s at 20000
// cells (docs/errors.md). A stop is an unrecoverable error of the callback (return -1), so KINSOL
// returns KIN_SYSFUNC_FAIL and IDA IDA_RES_FAIL at once; `stopped` keeps the reason.
struct ResidualData {
  const HydroModel* model;
  const SolverOptions* options;
  std::optional<std::string> stopped;
  bool stop_now() {
    if (!stopped) stopped = options->stop_reason();
    return stopped.has_value();
  }
};

int kinsol_residual(N_Vector u, N_Vector f, void* data) {
  auto* d = static_cast<ResidualData*>(data);
  if (d->stop_now()) return -1;
  return d->model->residual(N_VGetArrayPointer(u), N_VGetArrayPointer(f)) ? 0 : 1;
}

int ida_residual(realtype, N_Vector y, N_Vector yp, N_Vector r, void* data) {
  auto* d = static_cast<ResidualData*>(data);
  if (d->stop_now()) return -1;
  return d->model->residual(N_VGetArrayPointer(y), N_VGetArrayPointer(r), N_VGetArrayPointer(yp)) ? 0 : 1;
}

// Owns the SUNDIALS objects of one attempt, freed whatever happens.
struct SundialsObjects {
  std::vector<N_Vector> vectors;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver linear = nullptr;
  void* kinsol = nullptr;
  void* ida = nullptr;
  N_Vector vec(int n, SUNContext ctx) {
    vectors.push_back(sundials_handle(N_VNew_Serial(n, ctx), "N_VNew_Serial"));
    return vectors.back();
  }
  ~SundialsObjects() {
    if (kinsol) KINFree(&kinsol);
    if (ida) IDAFree(&ida);
    if (linear) SUNLinSolFree(linear);
    if (matrix) SUNMatDestroy(matrix);
    for (auto v : vectors) N_VDestroy(v);
  }
};

void copy_in(N_Vector v, const std::vector<double>& y) { std::copy(y.begin(), y.end(), N_VGetArrayPointer(v)); }
void copy_out(N_Vector v, std::vector<double>& y) {
  const double* p = N_VGetArrayPointer(v);
  std::copy(p, p + y.size(), y.begin());
}

}  // namespace

SteadySolver::SteadySolver(const HydroModel& model, SolverOptions options) : model_(model), options_(options) {
  SUNContext ctx = nullptr;
  sundials_check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
  context_ = ctx;
}

SteadySolver::~SteadySolver() {
  SUNContext ctx = ctx_of(context_);
  SUNContext_Free(&ctx);
}

double SteadySolver::residual_norm(const std::vector<double>& y) const {
  std::vector<double> F(y.size());
  if (!model_.residual(y.data(), F.data())) return std::numeric_limits<double>::infinity();
  double r = 0;
  for (double f : F) r = std::max(r, std::abs(f));
  return r;
}

bool SteadySolver::newton(std::vector<double>& y, SolverStats& stats, bool line_search) {
  const int n = model_.size();
  SUNContext ctx = ctx_of(context_);
  SundialsObjects s;
  N_Vector u = s.vec(n, ctx), scale = s.vec(n, ctx);
  copy_in(u, y);
  N_VConst(1.0, scale);
  s.kinsol = sundials_handle(KINCreate(ctx), "KINCreate");
  sundials_check(KINInit(s.kinsol, kinsol_residual, u), "KINInit");
  ResidualData data{&model_, &options_, std::nullopt};
  sundials_check(KINSetUserData(s.kinsol, &data), "KINSetUserData");
  sundials_check(KINSetErrHandlerFn(s.kinsol, quiet_errors, nullptr), "KINSetErrHandlerFn");
  s.matrix = sundials_handle(SUNBandMatrix(n, HydroModel::upper_bandwidth, HydroModel::lower_bandwidth, ctx), "SUNBandMatrix");
  s.linear = sundials_handle(SUNLinSol_Band(u, s.matrix, ctx), "SUNLinSol_Band");
  sundials_check(KINSetLinearSolver(s.kinsol, s.linear, s.matrix), "KINSetLinearSolver");
  sundials_check(KINSetFuncNormTol(s.kinsol, options_.tolerance), "KINSetFuncNormTol");
  sundials_check(KINSetScaledStepTol(s.kinsol, 1e-15), "KINSetScaledStepTol");
  // Full steps converge fast or not at all: give them fewer iterations than the line search.
  sundials_check(KINSetNumMaxIters(s.kinsol, line_search ? options_.max_newton_iterations : std::min(25, options_.max_newton_iterations)), "KINSetNumMaxIters");
  // Full steps reuse the Jacobian for 3 iterations (measured fastest, docs/hydro.md); with the line
  // search, the fallback, an exact Newton step each time.
  sundials_check(KINSetMaxSetupCalls(s.kinsol, line_search ? 1 : 3), "KINSetMaxSetupCalls");
  // A step may change ln T by a few units per node at most (rms), so that one bad direction cannot
  // throw the iterate into an unphysical corner.
  sundials_check(KINSetMaxNewtonStep(s.kinsol, 3.0 * std::sqrt(double(n))), "KINSetMaxNewtonStep");
  if (options_.kinsol_print_level > 0) sundials_check(KINSetPrintLevel(s.kinsol, options_.kinsol_print_level), "KINSetPrintLevel");
  const int flag = KINSol(s.kinsol, u, line_search ? KIN_LINESEARCH : KIN_NONE, scale, scale);
  long iters = 0, fevals = 0;
  KINGetNumNonlinSolvIters(s.kinsol, &iters);
  KINGetNumFuncEvals(s.kinsol, &fevals);
  stats.newton_iterations += iters;
  stats.function_evaluations += fevals;
  ++stats.newton_attempts;
  std::vector<double> candidate(y.size());
  copy_out(u, candidate);
  const double norm = residual_norm(candidate);
  // KINSOL may stop on a tiny step with the residual at its round-off floor: accept that floor.
  const bool ok = (flag >= 0) && norm <= 10.0 * options_.tolerance;
  if (std::isfinite(norm) && norm <= residual_norm(y)) y = candidate;
  if (!ok && data.stopped)
    stats.failure += fmt::format("{}stopped during Newton ({}): {} (residual {:.3g})", stats.failure.empty() ? "" : "; ",
                                 line_search ? "line search" : "full steps", *data.stopped, norm);
  else if (!ok)
    stats.failure += fmt::format("{}Newton ({}, KINSOL flag {}) stopped with residual {:.3g}",
                                 stats.failure.empty() ? "" : "; ", line_search ? "line search" : "full steps", flag, norm);
  return ok;
}

bool SteadySolver::pseudo_transient(std::vector<double>& y, SolverStats& stats) {
  const int n = model_.size();
  const int K = model_.nodes() - 1;
  SUNContext ctx = ctx_of(context_);
  // Consistent algebraic unknowns (z, p_lid) for the present temperatures.
  std::vector<double> T(K + 1);
  for (int i = 0; i <= K; ++i) T[i] = model_.gas().mass() * std::exp(y[3 * i + 1]);
  std::vector<double> state = model_.state_from(T, model_.lid_pressure_for(T));

  SundialsObjects s;
  N_Vector yy = s.vec(n, ctx), yp = s.vec(n, ctx), id = s.vec(n, ctx), atol = s.vec(n, ctx);
  copy_in(yy, state);
  N_VConst(0.0, yp);
  copy_in(id, model_.differential_ids());
  N_VConst(1e-7, atol);
  s.ida = sundials_handle(IDACreate(ctx), "IDACreate");
  sundials_check(IDAInit(s.ida, ida_residual, 0.0, yy, yp), "IDAInit");
  ResidualData data{&model_, &options_, std::nullopt};
  sundials_check(IDASetUserData(s.ida, &data), "IDASetUserData");
  sundials_check(IDASetErrHandlerFn(s.ida, quiet_errors, nullptr), "IDASetErrHandlerFn");
  sundials_check(IDASVtolerances(s.ida, 1e-5, atol), "IDASVtolerances");
  s.matrix = sundials_handle(SUNBandMatrix(n, HydroModel::upper_bandwidth, HydroModel::lower_bandwidth, ctx), "SUNBandMatrix");
  s.linear = sundials_handle(SUNLinSol_Band(yy, s.matrix, ctx), "SUNLinSol_Band");
  sundials_check(IDASetLinearSolver(s.ida, s.linear, s.matrix), "IDASetLinearSolver");
  sundials_check(IDASetId(s.ida, id), "IDASetId");
  // IDA steps are costly (a banded DQ Jacobian each): a budget, after which the next rung is tried.
  sundials_check(IDASetMaxNumSteps(s.ida, options_.pseudo_steps_per_stage), "IDASetMaxNumSteps");

  // Pseudo-time scale: the flight time across the box at the mean temperature.
  double Tmean = 0;
  for (double t : T) Tmean += t / (K + 1);
  const double H = model_.geometry().z_lid - model_.geometry().z_bottom;
  double t_out = 0.1 * H / std::sqrt(Tmean / model_.gas().mass());
  if (IDACalcIC(s.ida, IDA_YA_YDP_INIT, 1e-3 * t_out) < 0) {
    stats.failure += data.stopped ? "; stopped during pseudo-transient continuation: " + *data.stopped
                                  : std::string("; IDA could not make the initial state consistent");
    return false;
  }
  for (int stage = 0; stage < options_.pseudo_stages; ++stage, t_out *= 4.0) {
    if (const auto why = options_.stop_reason()) {
      stats.failure += "; stopped during pseudo-transient continuation: " + *why;
      return false;
    }
    realtype t_reached = 0;
    const int flag = IDASolve(s.ida, t_out, &t_reached, yy, yp, IDA_NORMAL);
    long steps = 0;
    IDAGetNumSteps(s.ida, &steps);
    stats.pseudo_steps = steps;
    ++stats.fallbacks_used;
    std::vector<double> trial(y.size());
    copy_out(yy, trial);
    if (flag < 0) {
      if (residual_norm(trial) < residual_norm(y)) y = trial;
      if (data.stopped)
        stats.failure += fmt::format("; stopped during pseudo-transient continuation: {} (at pseudo time {:.3g} s)",
                                     *data.stopped, t_reached);
      else
        stats.failure += fmt::format("; IDA stopped at pseudo time {:.3g} s (flag {})", t_reached, flag);
      return false;
    }
    stats.path += fmt::format(">ida({})", stage + 1);

    SolverStats attempt;
    std::vector<double> polished = trial;
    const bool ok = newton_ladder(polished, attempt);
    stats.newton_iterations += attempt.newton_iterations;
    stats.function_evaluations += attempt.function_evaluations;
    stats.newton_attempts += attempt.newton_attempts;
    stats.path += ">" + attempt.path;
    if (ok) {
      y = polished;
      return true;
    }
    if (residual_norm(trial) < residual_norm(y)) y = trial;
  }
  stats.failure += fmt::format("; {} stages of pseudo-transient continuation (to {:.3g} s) did not reach a "
                               "state from which Newton converges", options_.pseudo_stages, t_out / 4.0);
  return false;
}

bool SteadySolver::newton_ladder(std::vector<double>& y, SolverStats& stats) {
  // Full Newton steps first: the dimensionless rows are not balanced well enough for the L2 merit
  // function of the line search, which then creeps (tests/physics/hydro_barometric.cpp showed 140
  // damped steps where 4 full ones converge). The line search is the fallback from the same start.
  std::vector<double> start = y;
  stats.path += stats.path.empty() ? "newton" : ">newton";
  if (newton(y, stats, false)) return true;
  if (const auto why = options_.stop_reason()) {
    if (stats.failure.find("stopped during") == std::string::npos)
      stats.failure += "; stopped before Newton with line search: " + *why;
    return false;
  }
  std::vector<double> damped = start;
  stats.path += ">newton-ls";
  const bool ok = newton(damped, stats, true);
  if (ok || residual_norm(damped) < residual_norm(y)) y = damped;
  return ok;
}

SolverStats SteadySolver::solve(std::vector<double>& y) {
  SolverStats stats;
  if (const auto why = options_.stop_reason()) {
    // Out of time already (a large grid's initial guess can take longer than the limit): no
    // KINSOL set up at all (its banded Jacobian alone is ~100 bytes per unknown to clear).
    stats.failure = "stopped before Newton: " + *why;
    stats.residual_norm = residual_norm(y);
    return stats;
  }
  stats.converged = newton_ladder(y, stats);
  if (!stats.converged && options_.allow_pseudo_transient) {
    if (const auto why = options_.stop_reason()) stats.failure += "; stopped before pseudo-transient continuation: " + *why;
    else stats.converged = pseudo_transient(y, stats);
  }
  if (stats.converged) stats.failure.clear();
  stats.residual_norm = residual_norm(y);
  return stats;
}

}  // namespace vgas::hydro
