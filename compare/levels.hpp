#pragma once
// The levels by name: compare/ is written once against the solver contract and never knows which
// level produced a Result.
#include <string>
#include <vector>

#include "core/solver.hpp"

namespace vgas::compare {

const std::vector<std::string>& level_names();  // "particles", "dsmc", "hydro"
SolveFunction solver_for(const std::string& level);  // InputError for an unknown name
std::vector<std::string> parse_level_list(const std::string& comma_separated);

}  // namespace vgas::compare
