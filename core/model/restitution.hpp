#pragma once
// Normal restitution laws (docs/physics.md §2): the concept and holder (core/model/restitution_law.hpp), one
// file per law, and the list the levels compile for (core/model/restitution_laws.hpp).
#include "core/model/restitution_law.hpp"
#include "core/model/restitution_laws.hpp"

namespace vgas {

inline double restitution(const RestitutionLaw& law, double impact_speed) { return law(impact_speed); }
inline bool is_constant(const RestitutionLaw& law) { return law.constant(); }

}  // namespace vgas
