#pragma once
// The one registration place of the restitution laws: scene_io accepts these keys in
// [restitution] and [wall_restitution], and the particle engine and DSMC compile their hot loops
// for each. A new law is its file core/model/restitution_<name>.hpp plus one entry here (docs/architecture.md).
#include "core/model/law_list.hpp"
#include "core/model/restitution_constant.hpp"
#include "core/model/restitution_velocity_dependent.hpp"

namespace vgas {

using BuiltinLaws = LawList<ConstantRestitution, VelocityDependentRestitution>;

// The paper's law: the default of a [restitution] section (and of a scene without one).
using DefaultLaw = VelocityDependentRestitution;

inline const LawCatalog& builtin_law_catalog() {
  static const LawCatalog catalog = BuiltinLaws::catalog(DefaultLaw::key);
  return catalog;
}

}  // namespace vgas
