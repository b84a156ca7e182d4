#pragma once
// Scans over the ranks of an MPI job (issue 16; docs/cluster.md). `mpirun -n K vgas scan|paper`
// starts K copies of the same command: each builds the same list of tasks from the same command
// line and scene files, rank 0 alone opens (and locks) the scan files, plans the chains of points
// and hands them out one at a time (a rank asks for the next chain when one of its threads is
// free), and every finished point goes back to rank 0, which stores it at once. Ranks x threads
// combine: rank 0 runs chains on its own threads too. The points, their seeds and their numbers are
// those of a threaded run; only where and when they ran differs.
//
// Without MPI at build time, or when vgas was not started by an MPI launcher, the world is one rank
// and the scan uses threads only.
#include <functional>
#include <string>
#include <vector>

#include "compare/scan.hpp"

namespace vgas::compare {

struct MpiWorld {
  int rank = 0;
  int size = 1;
  int local_size = 1;  // ranks on this machine (to share its cores between them)
  bool writer() const { return rank == 0; }
};

// The ranks of this process's job: {0, 1, 1} unless an MpiSession started MPI.
const MpiWorld& mpi_world();

// Whether this build has MPI, and which: "no" or e.g. "yes (Open MPI 4.1.4, MPI 3.1)".
bool mpi_built();
std::string mpi_description();

// MPI for the lifetime of main. MPI is started only when the environment shows an MPI launcher
// (mpirun / mpiexec / srun set OMPI_COMM_WORLD_SIZE, PMIX_RANK or PMI_RANK), so a plain `vgas`
// never touches MPI.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
};

// Ends every rank of the job with `code` (a rank that fails alone would leave the others waiting).
[[noreturn]] void mpi_abort(int code);

// Rank 0 of a job of several ranks: what execute_tasks does there.
ScanSummary execute_tasks_mpi(const std::vector<ScanTask>& tasks, const SolverLookup& lookup, int threads,
                              Progress& progress, const std::function<bool()>& cancelled);

// Every other rank: runs the chains rank 0 hands out, on `threads` threads, and sends each point
// back, until rank 0 has none left. `tasks` is the same list as rank 0's (their stores unused, may
// be null); InputError on every rank when the ranks' lists differ. Returns 1 when interrupted.
int serve_scan_tasks(const std::vector<ScanTask>& tasks, const SolverLookup& lookup, int threads,
                     const std::function<bool()>& cancelled);

}  // namespace vgas::compare
