#pragma once
// A result with a NaN or infinite observable, power or error is incomplete (issue 29: DSMC at
// f <= 1 Hz reported T_total, piston_force and power as NaN with exit 0, and a particle run at
// grains.mass = 1e300 every error as NaN). The check runs on every solve the CLI makes
// (compare/levels.cpp solver_for), whatever the level.
#include <string>

#include "core/run/result.hpp"

namespace vgas {

// The non-finite values of `r` ("T_total", "piston_force stderr", "power.injected"), comma-separated;
// empty when all are finite.
std::string non_finite_values(const Result& r);

// Marks `r` incomplete with the message "non_finite" naming them, when there are any.
void flag_non_finite(Result& r);

}  // namespace vgas
