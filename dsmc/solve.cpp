#include "dsmc/solve.hpp"

#include "core/errors.hpp"

namespace vgas::dsmc {

Result solve(const Scene&, const RunControl&, Progress&) { throw NotBuilt("the dsmc level"); }

}  // namespace vgas::dsmc
