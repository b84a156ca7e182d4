// The `vgas` command line: thin, no physics (docs/architecture.md). The commands and their exit
// codes are app/cli.hpp's; here only what the whole process owes: MPI, the figures, the MPI abort.
#include <fmt/core.h>

#include <cstdio>

#include "app/cli.hpp"
#include "compare/gnuplot.hpp"
#include "compare/scan_mpi.hpp"

int main(int argc, char** argv) {
  vgas::compare::MpiSession mpi;  // MPI only when started by mpirun / srun (compare/scan_mpi.hpp)
  int code = vgas::cli::run_vgas(argc, argv);
  // A figure not drawn was said when it failed (compare/gnuplot.hpp); the command did not do all it
  // was asked, whatever else it did.
  if (code == 0 && vgas::compare::failed_figures() > 0) {
    fmt::print(stderr, "vgas: {} figure(s) could not be drawn (see above); exit 1\n", vgas::compare::failed_figures());
    code = 1;
  }
  // A rank that fails or is interrupted alone would leave the others of an MPI job waiting for it
  // (or hang in MPI_Finalize): the job ends with it, with its exit code.
  if (code != 0 && vgas::compare::mpi_world().size > 1) vgas::compare::mpi_abort(code);
  return code;
}
