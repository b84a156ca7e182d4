#include "hydro/cycle_integrator.hpp"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunmatrix/sunmatrix_band.h>

#include <algorithm>
#include <fmt/format.h>

#include "core/scene/errors.hpp"
#include "hydro/sundials_check.hpp"

namespace vgas::hydro {

void CycleTotals::add(const CycleTotals& o) {
  for (int k = 0; k < rate::count; ++k) integral[k] += o.integral[k];
  piston_impulse += o.piston_impulse;
  lid_impulse += o.lid_impulse;
  piston_impulse_work += o.piston_impulse_work;
  piston_impacts += o.piston_impacts;
  lid_impacts += o.lid_impacts;
  piston_releases += o.piston_releases;
  lid_releases += o.lid_releases;
  missed_impacts += o.missed_impacts;
  steps += o.steps;
  rhs_evaluations += o.rhs_evaluations;
  jacobians += o.jacobians;
  restarts += o.restarts;
}

namespace {

struct UserData {
  const CycleModel* model;
  WallContact contact;
  // The stopping rule, asked at every right-hand side (also those of the DQ Jacobian): on a large
  // grid even the 2000 steps between CVODE's returns took minutes (docs/errors.md). A stop is an
  // unrecoverable error of the callback (-1): CVode returns at once with a negative flag.
  const std::function<std::optional<std::string>()>* should_stop = nullptr;
  std::optional<std::string> stopped;
};

int rhs_fn(realtype t, N_Vector y, N_Vector ydot, void* data) {
  auto* d = static_cast<UserData*>(data);
  if (d->should_stop && *d->should_stop) {
    if (!d->stopped) d->stopped = (*d->should_stop)();
    if (d->stopped) return -1;
  }
  return d->model->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), d->contact) ? 0 : 1;
}

int quadrature_fn(realtype t, N_Vector y, N_Vector q, void* data) {
  const auto* d = static_cast<const UserData*>(data);
  Rates r;
  if (!d->model->rates(t, N_VGetArrayPointer(y), d->contact, r)) return 1;
  std::copy(r.begin(), r.end(), N_VGetArrayPointer(q));
  return 0;
}

// Contact: the reaction (plus the hold band), which changes sign where the wall would pull. Free: the gap.
int root_fn(realtype t, N_Vector yv, realtype* g, void* data) {
  const auto* d = static_cast<const UserData*>(data);
  const CycleModel& m = *d->model;
  const double* y = N_VGetArrayPointer(yv);
  g[0] = d->contact.piston ? m.piston_release_margin(t, y) : y[0] - piston_position(m.piston(), t);
  g[1] = d->contact.lid ? m.lid_release_margin(y) : m.z_lid() - m.top_height(y);
  return 0;
}

void quiet_errors(int, const char*, const char*, char*, void*) {}  // failures are reported by flags

}  // namespace

struct CycleIntegrator::Sundials {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr, abstol = nullptr, q = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver linear = nullptr;
  void* cvode = nullptr;
  UserData data{};
  ~Sundials() {
    if (cvode) CVodeFree(&cvode);
    if (linear) SUNLinSolFree(linear);
    if (matrix) SUNMatDestroy(matrix);
    for (N_Vector v : {y, abstol, q})
      if (v) N_VDestroy(v);
    if (ctx) SUNContext_Free(&ctx);
  }
};

CycleIntegrator::CycleIntegrator(const CycleModel& model, IntegratorOptions options)
    : model_(model), options_(options), s_(new Sundials) {
  const int n = model.size();
  sundials_check(SUNContext_Create(nullptr, &s_->ctx), "SUNContext_Create");
  s_->y = sundials_handle(N_VNew_Serial(n, s_->ctx), "N_VNew_Serial");
  s_->abstol = sundials_handle(N_VNew_Serial(n, s_->ctx), "N_VNew_Serial");
  s_->q = sundials_handle(N_VNew_Serial(rate::count, s_->ctx), "N_VNew_Serial");
  double* tol = N_VGetArrayPointer(s_->abstol);
  tol[0] = options.tolerance * options.height_scale;
  for (int i = 0; i <= model.cells(); ++i) tol[model.u_index(i)] = options.tolerance * options.speed_scale;
  for (int j = 0; j < model.cells(); ++j) {
    tol[model.theta_index(j)] = options.tolerance;
    tol[model.tau_index(j)] = options.tolerance;
    if (model.anisotropic()) tol[model.anisotropy_index(j)] = options.tolerance;
  }
  N_VConst(0.0, s_->y);
  N_VConst(0.0, s_->q);
  s_->data.model = &model;
  s_->data.should_stop = &options_.should_stop;
  void* cv = sundials_handle(CVodeCreate(CV_BDF, s_->ctx), "CVodeCreate");
  s_->cvode = cv;
  sundials_check(CVodeSetErrHandlerFn(cv, quiet_errors, nullptr), "CVodeSetErrHandlerFn");
  sundials_check(CVodeInit(cv, rhs_fn, 0.0, s_->y), "CVodeInit");
  sundials_check(CVodeSVtolerances(cv, 0.0, s_->abstol), "CVodeSVtolerances");
  sundials_check(CVodeSetUserData(cv, &s_->data), "CVodeSetUserData");
  // CVODE returns every steps_per_check steps so that should_stop is asked; max_steps is the
  // per-cycle budget counted in advance().
  sundials_check(CVodeSetMaxNumSteps(cv, std::min(options.max_steps, options.steps_per_check)), "CVodeSetMaxNumSteps");
  // Dense cells near close packing make Newton fail now and then; the step is cut and retried.
  sundials_check(CVodeSetMaxConvFails(cv, 100), "CVodeSetMaxConvFails");
  const int bw = model.bandwidth();
  s_->matrix = sundials_handle(SUNBandMatrix(n, bw, bw, s_->ctx), "SUNBandMatrix");
  s_->linear = sundials_handle(SUNLinSol_Band(s_->y, s_->matrix, s_->ctx), "SUNLinSol_Band");
  sundials_check(CVodeSetLinearSolver(cv, s_->linear, s_->matrix), "CVodeSetLinearSolver");
  sundials_check(CVodeRootInit(cv, 2, root_fn), "CVodeRootInit");
  int directions[2] = {-1, -1};
  sundials_check(CVodeSetRootDirection(cv, directions), "CVodeSetRootDirection");
  sundials_check(CVodeSetNoInactiveRootWarn(cv), "CVodeSetNoInactiveRootWarn");
  sundials_check(CVodeQuadInit(cv, quadrature_fn, s_->q), "CVodeQuadInit");
  sundials_check(CVodeSetQuadErrCon(cv, SUNTRUE), "CVodeSetQuadErrCon");
  sundials_check(CVodeQuadSStolerances(cv, options.tolerance, 1e-14), "CVodeQuadSStolerances");
}

CycleIntegrator::~CycleIntegrator() { delete s_; }

void CycleIntegrator::set_should_stop(std::function<std::optional<std::string>()> should_stop) {
  options_.should_stop = std::move(should_stop);
}

void CycleIntegrator::restart(double t, std::vector<double>& y, WallContact contact) {
  // Contact holds only to the integrator's tolerance: put the edges back on their walls.
  model_.snap_to_walls(t, y.data(), contact);
  s_->data.contact = contact;
  std::copy(y.begin(), y.end(), N_VGetArrayPointer(s_->y));
  N_VConst(0.0, s_->q);
  sundials_check(CVodeReInit(s_->cvode, t, s_->y), "CVodeReInit");
  sundials_check(CVodeQuadReInit(s_->cvode, s_->q), "CVodeQuadReInit");
}

void CycleIntegrator::harvest(CycleTotals& totals) {
  double tq = 0;
  sundials_check(CVodeGetQuad(s_->cvode, &tq, s_->q), "CVodeGetQuad");
  const double* q = N_VGetArrayPointer(s_->q);
  for (int k = 0; k < rate::count; ++k) totals.integral[k] += q[k];
  long steps = 0, rhs = 0, jac = 0, rhs_jac = 0;
  CVodeGetNumSteps(s_->cvode, &steps);
  CVodeGetNumRhsEvals(s_->cvode, &rhs);
  CVodeGetNumJacEvals(s_->cvode, &jac);
  CVodeGetNumLinRhsEvals(s_->cvode, &rhs_jac);
  totals.steps += steps;
  totals.rhs_evaluations += rhs + rhs_jac;
  totals.jacobians += jac;
}

WallContact CycleIntegrator::settle_contacts(double t, std::vector<double>& y, WallContact hint) const {
  WallContact c = hint;
  const double slack = 1e-12 + 1e-9 * (model_.z_lid() - piston_position(model_.piston(), t));
  c.piston = hint.piston || y[0] - piston_position(model_.piston(), t) <= slack;
  c.lid = hint.lid || model_.z_lid() - model_.top_height(y.data()) <= slack;
  model_.snap_to_walls(t, y.data(), c);
  if (c.piston && model_.piston_release_margin(t, y.data()) < 0) c.piston = false;
  if (c.lid && model_.lid_release_margin(y.data()) < 0) c.lid = false;
  return c;
}

bool CycleIntegrator::catch_missed_impacts(double t, std::vector<double>& y, WallContact& contact,
                                          CycleTotals& totals) const {
  // A free edge that left its wall with a gap of exactly zero can cross it unseen by the root
  // finder (a root function zero at the start of a stretch is inactive until it leaves zero). The
  // slack is far above the integrator's error: at a sample time the state is interpolated, and a
  // slack of 1e-9 of the box booked spurious impacts there (measured: the measured cycle then
  // differed from the periodic one, momentum balance off by 1.6% at n = 2, 15 Hz, r = 0.7).
  const double slack = 100 * options_.tolerance * options_.height_scale;
  bool any = false;
  if (!contact.piston && y[0] < piston_position(model_.piston(), t) - slack) {
    const double J = model_.impact_piston(t, y.data());
    totals.piston_impulse += J;
    totals.piston_impulse_work += J * piston_velocity(model_.piston(), t);
    contact.piston = true;
    ++totals.piston_impacts;
    ++totals.missed_impacts;
    any = true;
  }
  if (!contact.lid && model_.top_height(y.data()) > model_.z_lid() + slack) {
    totals.lid_impulse -= model_.impact_lid(y.data());
    contact.lid = true;
    ++totals.lid_impacts;
    ++totals.missed_impacts;
    any = true;
  }
  return any;
}

void CycleIntegrator::switch_walls(double t, std::vector<double>& y, WallContact& contact, CycleTotals& totals) {
  int found[2] = {0, 0};
  sundials_check(CVodeGetRootInfo(s_->cvode, found), "CVodeGetRootInfo");
  if (found[0]) {
    if (contact.piston) {
      contact.piston = false;
      ++totals.piston_releases;
    } else {
      const double J = model_.impact_piston(t, y.data());
      totals.piston_impulse += J;
      totals.piston_impulse_work += J * piston_velocity(model_.piston(), t);
      contact.piston = true;
      ++totals.piston_impacts;
    }
  }
  if (found[1]) {
    if (contact.lid) {
      contact.lid = false;
      ++totals.lid_releases;
    } else {
      totals.lid_impulse -= model_.impact_lid(y.data());
      contact.lid = true;
      ++totals.lid_impacts;
    }
  }
  // An edge that hits a wall which at once would pull it leaves again with the wall's velocity.
  if (contact.piston && model_.piston_release_margin(t, y.data()) < 0) {
    contact.piston = false;
    ++totals.piston_releases;
  }
  if (contact.lid && model_.lid_release_margin(y.data()) < 0) {
    contact.lid = false;
    ++totals.lid_releases;
  }
}

void CycleIntegrator::throw_failure(int flag, double reached, double t0, double t1, const WallContact& contact) const {
  if (s_->data.stopped)
    throw IntegrationInterrupted(fmt::format("hydro (cycle-resolved): {} at t = {:.9g} s, phase {:.3f} of a cycle",
                                             *s_->data.stopped, reached, (reached - t0) / (t1 - t0)));
  throw RuntimeFailure(fmt::format("hydro (cycle-resolved): CVODE failed at t = {:.9g} s, phase {:.3f} of the "
                                   "cycle (flag {}, {}); {}; walls in contact: piston {}, lid {}",
                                   reached, (reached - t0) / (t1 - t0), flag, CVodeGetReturnFlagName(flag),
                                   model_.describe(N_VGetArrayPointer(s_->y)), contact.piston ? "yes" : "no",
                                   contact.lid ? "yes" : "no"));
}

CycleTotals CycleIntegrator::advance(double t0, double t1, std::vector<double>& y, WallContact& contact,
                                     const std::vector<double>& sample_times, const Sampler& sample) {
  CycleTotals totals;
  void* cv = s_->cvode;
  const PistonMotion& piston = model_.piston();
  const bool moves = piston_max_speed(piston) > 0;
  const double eps = 1e-12 * (t1 - t0);
  std::size_t next = std::upper_bound(sample_times.begin(), sample_times.end(), t0) - sample_times.begin();
  s_->data.stopped.reset();
  contact = settle_contacts(t0, y, contact);
  restart(t0, y, contact);
  double t = t0;
  int switches = 0;
  long steps_taken = 0;  // counted in whole chunks of steps_per_check (CVODE's returns)
  double* yv = N_VGetArrayPointer(s_->y);
  while (t < t1 - eps) {
    double stop = t1;
    // Where the piston's acceleration jumps (the parabolic waveform's switches): only a gas in
    // contact feels it.
    if (moves && contact.piston) stop = std::min(stop, piston_next_switch(piston, t + eps));
    sundials_check(CVodeSetStopTime(cv, stop), "CVodeSetStopTime");
    const bool to_sample = next < sample_times.size() && sample_times[next] <= stop;
    const double target = to_sample ? sample_times[next] : stop;
    double reached = t;
    const int flag = CVode(cv, target, s_->y, &reached, CV_NORMAL);
    if (flag == CV_TOO_MUCH_WORK) {
      steps_taken += std::min(options_.max_steps, options_.steps_per_check);
      if (steps_taken < options_.max_steps) {
        if (options_.should_stop)
          if (auto why = options_.should_stop())
            throw IntegrationInterrupted(fmt::format("hydro (cycle-resolved): {} at t = {:.9g} s, phase {:.3f} of a cycle, "
                                             "after {} steps in it",
                                             *why, reached, (reached - t0) / (t1 - t0), steps_taken));
        std::copy(yv, yv + y.size(), y.begin());
        t = reached;
        continue;  // CVODE goes on from where it returned
      }
    }
    if (flag < 0) throw_failure(flag, reached, t0, t1, contact);
    std::copy(yv, yv + y.size(), y.begin());
    t = reached;
    if (flag == CV_ROOT_RETURN) {
      harvest(totals);
      switch_walls(t, y, contact, totals);
      if (++switches > options_.max_switches)
        throw RuntimeFailure(fmt::format("hydro (cycle-resolved): more than {} wall switches in one cycle at t = "
                                         "{:.9g} s (a chattering edge: piston {} impacts, {} releases; lid {} "
                                         "impacts, {} releases; {} caught past a wall)",
                                         options_.max_switches, t, totals.piston_impacts, totals.piston_releases,
                                         totals.lid_impacts, totals.lid_releases, totals.missed_impacts));
      restart(t, y, contact);
      ++totals.restarts;
      continue;
    }
    if (catch_missed_impacts(t, y, contact, totals)) {
      harvest(totals);
      restart(t, y, contact);
      ++totals.restarts;
    }
    if (to_sample && t >= target - eps) {
      if (sample) sample(t, y.data(), contact);
      ++next;
    }
    if (t >= stop - eps) {
      harvest(totals);
      if (t < t1 - eps) {
        // The piston's acceleration jumps here: the reaction may change sign with it.
        if (contact.piston && model_.piston_release_margin(t, y.data()) < 0) {
          contact.piston = false;
          ++totals.piston_releases;
        }
        restart(t, y, contact);
        ++totals.restarts;
      }
    }
  }
  return totals;
}

}  // namespace vgas::hydro
