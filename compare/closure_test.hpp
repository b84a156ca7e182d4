#pragma once
// The a-priori closure test (docs/closure.md): every constitutive relation of the continuum level
// evaluated at the fields a counting level measured (core/run/closure_fields.hpp), against the flux or
// rate it measured directly, per bin of height and window of the piston phase, with errors.
#include <map>
#include <string>
#include <vector>

#include "core/model/continuum_closures.hpp"
#include "core/run/result.hpp"

namespace vgas::compare {

// One term in one set: measured, the closure at the measured fields, and their ratio, per bin
// (NaN where the bin holds no disks or the term is undefined).
struct TermProfile {
  std::vector<Estimate> measured, closure, ratio;
};

// A wall's term in one set.
struct WallTerm {
  Estimate measured, closure, ratio;
};

struct ClosureSetTest {
  double phase_lo = 0, phase_hi = 1;
  // The lab grid: bin centres, the measured density (1/m^2, for the mass weights), and the bins the
  // piston enters during the window (their fields average over the time the piston fills them: left
  // out, NaN).
  std::vector<double> z, n;
  std::vector<bool> swept;
  int mass_lo = 0, mass_hi = -1;  // the bins holding the central 90% of the window's disks outside the piston's sweep
  std::map<std::string, TermProfile> terms;
  // The grid that moves with the piston: heights of the bin centres above its contact height.
  std::vector<double> height, piston_n;
  std::map<std::string, TermProfile> piston_terms;
  std::map<std::string, WallTerm> walls;
};

// The balance laws at the nodes (core/run/closure_fields.hpp): the residuals in units of their errors.
struct BalanceSummary {
  int tests = 0;           // nodes x balances with a finite error
  double mean_square = 0;  // of residual / error: 1 within +-4 sqrt(2 / tests) when the fields are right
  double largest = 0;      // the largest |residual / error|
};

struct ClosureTest {
  std::string level, model;
  std::vector<ClosureSetTest> sets;  // [0] the cycle average, then the windows
  BalanceSummary mass, momentum, energy;
  // The anisotropy the isotropic T of a Navier–Stokes model leaves out: sum n T_z / sum n T_x over
  // the windows' central bins, and over the piston layer.
  double bulk_anisotropy = 0, layer_anisotropy = 0;
};

// The terms, in report order, with what they compare (docs/closure.md, "The terms").
struct TermInfo {
  const char* name;
  const char* measured;  // what the counting level measured
  const char* closure;   // the relation
  bool signed_term;      // crosses zero: read its difference against the term's scale, not its ratio
};
const std::vector<TermInfo>& closure_terms();
const std::vector<TermInfo>& wall_terms();

// A wall term over the cycle as the cycle-resolved model sees it: each window's measured value and
// its closure at that window's fields, weighted by the window's share of the cycle and summed (the
// cycle average's closure, at cycle-averaged fields, mixes the phases where the gas touches the wall
// with those where it does not). Windows whose closure has no gas beside the wall add 0 to it.
// Errors: the windows' in quadrature (separate stretches of every cycle) [choice].
WallTerm windows_summed(const ClosureTest& t, const std::string& term);

ClosureTest closure_test(const Result& counting, const ContinuumClosures& closures);

// A term over every window's bins in the heights holding 90% of the mass (or the whole piston layer):
// how far the closure is overall, how its ratio spreads, and the bin farthest from 1.
struct TermVerdict {
  std::string term;
  bool piston_frame = false;  // over the grid that moves with the piston
  // Sum of measured / sum of closure over the bins and windows (space-time integral); for a term
  // that crosses zero, rms(closure - measured) / rms(measured) instead.
  Estimate integrated;
  // For a term that crosses zero: the factor k that brings the closure nearest the measured term,
  // minimising sum n (k closure - measured)^2 (what a constant scale of the closure can mend).
  double best_scale = 0;
  double p10 = 0, median = 0, p90 = 0;  // mass-weighted quantiles of the bins' ratio (positive terms)
  Estimate worst;                       // the ratio farthest from 1 among bins measured to 25%
  int worst_set = 0;
  double worst_z = 0, worst_phase_lo = 0, worst_phase_hi = 1;
};
// The lab grid's terms, then the piston layer's (the piston-frame grid, every bin weighted by its disks).
std::vector<TermVerdict> term_verdicts(const ClosureTest& t);

}  // namespace vgas::compare
