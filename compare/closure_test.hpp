#pragma once
// The a-priori closure test (docs/closure.md): every constitutive relation of the continuum level
// evaluated at the fields a counting level measured (core/closure_fields.hpp), against the flux or
// rate it measured directly, per bin of height and window of the piston phase, with errors.
#include <map>
#include <string>
#include <vector>

#include "core/continuum_closures.hpp"
#include "core/result.hpp"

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
  std::vector<double> z;
  std::vector<double> n;          // the measured density (1/m^2), for the mass weights
  int mass_lo = 0, mass_hi = -1;  // the bins holding the central 90% of the set's disks
  std::map<std::string, TermProfile> terms;
  std::map<std::string, WallTerm> walls;
};

// The balance laws at the nodes (core/closure_fields.hpp): the residuals in units of their errors.
struct BalanceSummary {
  int tests = 0;           // nodes x balances with a finite error
  double mean_square = 0;  // of residual / error: 1 within +-4 sqrt(2 / tests) when the fields are right
  double largest = 0;      // the largest |residual / error|
};

struct ClosureTest {
  std::string level, model;
  std::vector<ClosureSetTest> sets;  // [0] the cycle average, then the windows
  BalanceSummary mass, momentum, energy;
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

ClosureTest closure_test(const Result& counting, const ContinuumClosures& closures);

// The worst of each term over the sets, in the heights holding 90% of the mass: where it sits and
// how far it is. For a term that crosses zero, `ratio` is 1 + (closure - measured) / scale.
struct TermVerdict {
  std::string term;
  double mean_ratio = 0;       // mass-weighted over every set's central bins
  double worst_ratio = 1;      // the bin farthest from 1 (among bins measured to 25%)
  Estimate worst;              // its ratio with error
  int worst_set = 0;
  double worst_z = 0, worst_phase_lo = 0, worst_phase_hi = 1;
};
std::vector<TermVerdict> term_verdicts(const ClosureTest& t);

}  // namespace vgas::compare
