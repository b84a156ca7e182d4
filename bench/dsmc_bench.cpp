#include "bench/bench.hpp"
#include "core/errors.hpp"

namespace vgas::bench {

int run_dsmc(const BenchOptions&) { throw NotBuilt("vgas bench dsmc"); }

}  // namespace vgas::bench
