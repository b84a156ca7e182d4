#include "hydro/periodic_state.hpp"

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "core/scene/errors.hpp"
#include "hydro/cycle_integrator.hpp"
#include "hydro/sundials_check.hpp"

namespace vgas::hydro {

PeriodicSolver::PeriodicSolver(const CycleModel& model, CycleIntegrator& integrator, double t0, double period,
                               PeriodicOptions options)
    : model_(model), integrator_(integrator), t0_(t0), period_(period), options_(std::move(options)) {
  // Scales of the state's parts: heights by the box, velocities by the piston's top speed.
  const double H = model.z_lid() - std::min(piston_position(model.piston(), t0), 0.0);
  const double V = std::max(piston_max_speed(model.piston()), 1e-6);
  scale_.assign(model.size(), 1.0);
  scale_[0] = H;
  for (int i = 0; i <= model.cells(); ++i) scale_[model.u_index(i)] = V;
}

double PeriodicSolver::scaled_distance(const std::vector<double>& a, const std::vector<double>& b) const {
  double d = 0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::abs(a[k] - b[k]) / scale_[k]);
  return d;
}

CycleTotals PeriodicSolver::map(std::vector<double>& S, WallContact& contact) {
  return integrator_.advance(t0_, t0_ + period_, S, contact);
}

PeriodicSolver::Observables PeriodicSolver::observables(const CycleTotals& c) const {
  const auto& I = c.integral;
  return {(I[rate::lid_force] + c.lid_impulse) / period_, (I[rate::piston_force] + c.piston_impulse) / period_,
          I[rate::thermal_energy] / period_, (I[rate::piston_work] + c.piston_impulse_work) / period_,
          I[rate::mass_height] / period_ / model_.mass_per_width()};
}

namespace {

double relative_change(const PeriodicSolver::Observables& a, const PeriodicSolver::Observables& b, double height) {
  double change = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    // The centre of mass relative to the box height; the others relative to their own size.
    const double scale = k + 1 == a.size() ? height : std::max(std::abs(a[k]), std::abs(b[k]));
    if (scale > 0) change = std::max(change, std::abs(a[k] - b[k]) / scale);
  }
  return change;
}

struct MapData {
  PeriodicSolver* solver;
  WallContact* contact;
  PeriodicStats* stats;
  int evaluations = 0;
  int budget = 0;
};

int kinsol_map(N_Vector u, N_Vector g, void* data) {
  auto* d = static_cast<MapData*>(data);
  if (d->evaluations >= d->budget) return -1;
  ++d->evaluations;
  const double* in = N_VGetArrayPointer(u);
  std::vector<double> S(in, in + N_VGetLength(u));
  WallContact c = *d->contact;
  try {
    d->stats->work.add(d->solver->map(S, c));
  } catch (const RuntimeFailure&) {
    return -1;  // a mixed iterate the integrator cannot carry through a cycle
  }
  *d->contact = c;
  std::copy(S.begin(), S.end(), N_VGetArrayPointer(g));
  return 0;
}

void quiet(int, const char*, const char*, char*, void*) {}

}  // namespace

bool PeriodicSolver::anderson(std::vector<double>& S, WallContact& contact, PeriodicStats& stats) {
  const int n = int(S.size());
  SUNContext ctx = nullptr;
  sundials_check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
  N_Vector u = N_VNew_Serial(n, ctx), scale = N_VNew_Serial(n, ctx);
  void* kin = KINCreate(ctx);
  MapData data{this, &contact, &stats, 0, std::min(options_.anderson_cycles, options_.max_cycles - stats.cycles)};
  bool finite = false;
  if (u && scale && kin && data.budget > 0) {
    std::copy(S.begin(), S.end(), N_VGetArrayPointer(u));
    double* sc = N_VGetArrayPointer(scale);
    for (int k = 0; k < n; ++k) sc[k] = 1.0 / scale_[k];
    KINSetErrHandlerFn(kin, quiet, nullptr);
    KINSetMAA(kin, options_.anderson_depth);
    if (KINInit(kin, kinsol_map, u) >= 0) {
      KINSetUserData(kin, &data);
      // Aim two orders of magnitude below the plain cycles' residual; the budget bounds the attempt.
      KINSetFuncNormTol(kin, 1e-2 * stats.residual);
      KINSetNumMaxIters(kin, data.budget);
      KINSol(kin, u, KIN_FP, scale, scale);
      const double* p = N_VGetArrayPointer(u);
      finite = std::all_of(p, p + n, [](double x) { return std::isfinite(x); });
      if (finite) std::copy(p, p + n, S.begin());
    }
  }
  stats.cycles += data.evaluations;
  stats.path += fmt::format(">anderson({})", data.evaluations);
  if (kin) KINFree(&kin);
  if (u) N_VDestroy(u);
  if (scale) N_VDestroy(scale);
  SUNContext_Free(&ctx);
  return finite;
}

PeriodicStats PeriodicSolver::solve(std::vector<double>& S, WallContact& contact) {
  PeriodicStats stats;
  const double height = scale_[0];
  std::vector<Observables> history;
  int plain = 0, quiet_cycles = 0, quiet_pairs = 0;
  bool tried_anderson = false;
  auto close_plain = [&] {
    if (plain > 0) stats.path += fmt::format("{}plain({})", stats.path.empty() ? "" : ">", plain);
    plain = 0;
  };
  double previous_residual = 0;
  while (stats.cycles < options_.max_cycles) {
    if (options_.should_stop)
      if (auto why = options_.should_stop()) {
        stats.failure = *why;
        break;
      }
    const std::vector<double> before = S;
    const WallContact before_contact = contact;
    CycleTotals cycle;
    try {
      cycle = map(S, contact);
    } catch (const IntegrationInterrupted&) {
      // Stopped inside a cycle: the state and the totals of the last whole cycle stand.
      S = before;
      contact = before_contact;
      stats.failure = options_.should_stop ? options_.should_stop().value_or("interrupted") : "interrupted";
      break;
    }
    stats.work.add(cycle);
    stats.cycle_before_last = stats.last_cycle;
    stats.last_cycle = cycle;
    ++stats.cycles;
    ++plain;
    stats.residual = scaled_distance(S, before);
    history.push_back(observables(cycle));
    if (history.size() >= 2) {
      stats.observable_change = relative_change(history.back(), history[history.size() - 2], height);
      quiet_cycles = stats.observable_change <= options_.tolerance ? quiet_cycles + 1 : 0;
      if (quiet_cycles >= 2) {
        stats.converged = true;
        break;
      }
    }
    if (history.size() >= 3) {
      // A period doubling: the observables repeat over two cycles, twice in a row, but not over one.
      const std::size_t k = history.size() - 1;
      stats.two_cycle_change = relative_change(history[k], history[k - 2], height);
      quiet_pairs = stats.two_cycle_change <= options_.tolerance ? quiet_pairs + 1 : 0;
      if (quiet_pairs >= 2 && stats.observable_change > 10 * options_.tolerance) {
        stats.converged = stats.period_doubling = true;
        break;
      }
    }
    // Slow contraction: hand over to Anderson once, from the state before this cycle.
    if (!tried_anderson && history.size() >= 4 && stats.residual > 0.5 * previous_residual) {
      tried_anderson = true;
      close_plain();
      std::vector<double> start = before;
      WallContact c = before_contact;
      if (anderson(start, c, stats)) {
        S = start;
        contact = c;
        history.clear();
        quiet_cycles = quiet_pairs = 0;
      }
    }
    previous_residual = stats.residual;
  }
  close_plain();
  if (!stats.converged && stats.failure.empty())
    stats.failure = fmt::format("no periodic state after {} cycles (cycle observables still change by {:.3g} per cycle, "
                                "tolerance {:.3g})",
                                stats.cycles, stats.observable_change, options_.tolerance);
  return stats;
}

}  // namespace vgas::hydro
