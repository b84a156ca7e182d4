#include "bench/bench.hpp"
#include "core/errors.hpp"

namespace vgas::bench {

int run_particles(const BenchOptions&) { throw NotBuilt("vgas bench particles"); }

}  // namespace vgas::bench
