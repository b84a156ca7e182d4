#include "bench/bench.hpp"
#include "compare/interrupt.hpp"

namespace vgas::bench {

RunControl interruptible_run() {
  RunControl control;
  control.cancelled = compare::interrupt_requested;
  return control;
}

}  // namespace vgas::bench
