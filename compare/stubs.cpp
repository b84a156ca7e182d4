// Jobs of the comparison layer that are not written yet say so (exit 1).
#include "compare/commands.hpp"
#include "core/errors.hpp"

namespace vgas::compare {

int run_accuracy(const AccuracyOptions&) { throw NotBuilt("vgas accuracy"); }

}  // namespace vgas::compare
