#include "compare/levels.hpp"

#include <sstream>

#include "core/errors.hpp"
#include "dsmc/solve.hpp"
#include "hydro/solve.hpp"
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
