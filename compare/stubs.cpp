// Jobs of the comparison layer that are not written yet say so (exit 1).
#include "compare/commands.hpp"
#include "core/errors.hpp"

namespace vgas::compare {

int run_compare(const CompareOptions&) { throw NotBuilt("vgas compare"); }
int run_paper(const PaperOptions&) { throw NotBuilt("vgas paper"); }
int run_accuracy(const AccuracyOptions&) { throw NotBuilt("vgas accuracy"); }
int run_plot(const PlotOptions&) { throw NotBuilt("vgas plot"); }

}  // namespace vgas::compare
