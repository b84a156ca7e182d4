#include "bench/bench.hpp"
#include "core/errors.hpp"

namespace vgas::bench {

int run_hydro(const BenchOptions&) { throw NotBuilt("vgas bench hydro"); }

}  // namespace vgas::bench
