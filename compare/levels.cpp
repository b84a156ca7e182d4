#include "compare/levels.hpp"

#include <sstream>

#include "core/errors.hpp"
#include "dsmc/memory_estimate.hpp"
#include "dsmc/solve.hpp"
#include "hydro/memory_estimate.hpp"
#include "hydro/solve.hpp"
#include "particles/memory_estimate.hpp"
#include "particles/solve.hpp"

namespace vgas::compare {

const std::vector<std::string>& level_names() {
  static const std::vector<std::string> names{"particles", "dsmc", "hydro"};
  return names;
}

SolveFunction solver_for(const std::string& level) {
  if (level == "particles") return particles::solve;
  if (level == "dsmc") return dsmc::solve;
  if (level == "hydro") return hydro::solve;
  throw InputError("--level", "level", "\"" + level + "\" is not a level; allowed: particles, dsmc, hydro");
}

MemoryEstimateFunction memory_estimate_for(const std::string& level) {
  solver_for(level);  // validates the name
  return level == "particles" ? particles::estimate_memory : level == "dsmc" ? dsmc::estimate_memory : hydro::estimate_memory;
}

MemoryRefusalFunction memory_refusal_for(const std::string& level) {
  solver_for(level);
  return level == "particles" ? particles::refuse_if_too_large
         : level == "dsmc"    ? dsmc::refuse_if_too_large
                              : hydro::refuse_if_too_large;
}

std::vector<std::string> parse_level_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    if (item.empty()) continue;
    solver_for(item);  // validates the name
    out.push_back(item);
  }
  if (out.empty()) throw InputError("--levels", "levels", "empty; allowed: a comma-separated list of particles, dsmc, hydro");
  return out;
}

}  // namespace vgas::compare
