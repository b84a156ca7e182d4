#pragma once
// r(v) averaged over a Maxwellian (docs/physics.md §4):
//   eps(T)      = 1 - e_eff^2 = 1/2 int_0^inf x^3 e^{-x^2/2} (1 - r(s x)^2) dx
//   1 + e_p(T)  = sqrt(2/pi) int_0^inf x^2 e^{-x^2/2} (1 + r(s x)) dx
// with s the speed scale of the impacts: s^2 = 2T/m for disk pairs (relative speed, Rayleigh with
// s^2 = 2T/m), s^2 = T/m for a disk on a wall at rest (then D and Delta I of the lid follow, see
// lid_wall.hpp). A law's closed forms are used where it has them (a constant r: eps = 1 - r^2,
// e_p = r, no table, no quadrature); otherwise the integrals are split at the law's kinks (x0 = v0/s
// for r(v)), done by GSL and tabulated in ln T. Any law of core/model/restitution_laws.hpp, or a law a test
// defines, works here through RestitutionLaw's interface.
#include <memory>
#include <optional>

#include "core/model/restitution.hpp"
#include "hydro/log_table.hpp"

namespace vgas::hydro {

enum class ImpactScale { pair, wall };  // s^2 = 2T/m or T/m

// Direct quadrature (no table), for tests and for building the table. `speed` is s (m/s).
double rayleigh_inelasticity(const RestitutionLaw& law, double speed, double rel_tol = 1e-11);    // eps
double rayleigh_pressure_factor(const RestitutionLaw& law, double speed, double rel_tol = 1e-11);  // 1 + e_p
// The viscoelastic limit eps ~ 2.2432 (1 - r0) (s/v0)^(1/5) (s << v0), docs/physics.md §4.
double viscoelastic_inelasticity(const VelocityDependentRestitution& law, double speed);

// eps and 1 + e_p tabulated in ln(s^2) for one law that depends on v: shared by the disk pairs (s^2 = 2T/m)
// and the walls (s^2 = T/m) when they obey the same law, so the quadrature is done once (by fixed
// Gauss–Legendre panels split at the kink; the adaptive functions above are the reference).
struct RayleighTables {
  RayleighTables(const RestitutionLaw& law);
  LogTable inelasticity, pressure_factor;
};

class EffectiveRestitution {
 public:
  EffectiveRestitution(const RestitutionLaw& law, double mass, ImpactScale scale);
  // The same law at another impact scale, sharing the tables.
  EffectiveRestitution(const EffectiveRestitution& same_law, ImpactScale scale);

  double inelasticity(double T) const;      // eps = 1 - e_eff^2
  double restitution(double T) const;       // e_eff
  double pressure_factor(double T) const;   // 1 + e_p
  bool constant() const { return !tables_; }
  std::size_t clamped() const;               // table queries outside its range
  double speed(double T) const;              // s(T)

  // The tables cover s^2 in [1e-14, 2e4] m^2/s^2 (cold clusters to far above any piston speed).
  static constexpr double log_lo = -32.236191301916641;  // ln 1e-14
  static constexpr double log_hi = 9.9034875525361272;   // ln 2e4
  static constexpr double nodes_per_unit = 4.0;          // ~9 per decade

 private:
  double mass_;
  double factor_;  // s^2 = factor T/m
  double eps_const_ = 0, pf_const_ = 2;
  std::shared_ptr<const RayleighTables> tables_;
};

}  // namespace vgas::hydro
