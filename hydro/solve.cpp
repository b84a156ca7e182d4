#include "hydro/solve.hpp"

#include "core/errors.hpp"

namespace vgas::hydro {

Result solve(const Scene&, const RunControl&, Progress&) { throw NotBuilt("the hydro level"); }

}  // namespace vgas::hydro
