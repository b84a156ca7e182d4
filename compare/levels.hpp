#pragma once
// The levels by name: compare/ is written once against the solver contract and never knows which
// level produced a Result.
#include <string>
#include <vector>

#include "core/memory_estimate.hpp"
#include "core/scene.hpp"
#include "core/solver.hpp"

namespace vgas::compare {

const std::vector<std::string>& level_names();  // "particles", "dsmc", "hydro"
SolveFunction solver_for(const std::string& level);  // InputError for an unknown name
std::vector<std::string> parse_level_list(const std::string& comma_separated);

// A level's memory estimate and its refusal above the machine's memory, which the level's solve
// also applies before allocating (`vgas check` prints and applies them for every level).
using MemoryEstimateFunction = MemoryEstimate (*)(const Scene&);
using MemoryRefusalFunction = void (*)(const Scene&, double machine_bytes);
MemoryEstimateFunction memory_estimate_for(const std::string& level);
MemoryRefusalFunction memory_refusal_for(const std::string& level);

}  // namespace vgas::compare
