#pragma once
// The local Knudsen number of a measured or computed profile (docs/physics.md §4):
//   l = 1 / (sqrt(8) n d chi(nu)),  Kn = l / min(T/|T'|, n/|n'|, T/(m g)),
// derivatives by centred differences on the profile's grid. Hydrodynamics is not valid where
// Kn >~ 0.1.
#include <vector>

#include "core/run/result.hpp"

namespace vgas::compare {

std::vector<double> knudsen_profile(const ProfileSet& profile, const Scene& scene);

}  // namespace vgas::compare
