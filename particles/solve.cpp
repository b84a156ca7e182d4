#include "particles/solve.hpp"

#include "core/errors.hpp"

namespace vgas::particles {

Result solve(const Scene&, const RunControl&, Progress&) { throw NotBuilt("the particles level"); }

}  // namespace vgas::particles
