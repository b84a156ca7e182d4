// Scans over MPI ranks (issue 16, compare/scan_mpi.hpp): `mpirun -n 2 vgas scan` stores the same
// points with the same numbers as a threaded scan, and a job that loses a rank resumes. Built only
// when MPI is (VGAS_MPIEXEC); at most 2 ranks of 1 thread each, oversubscribed.
#include <catch2/catch.hpp>

#ifdef VGAS_MPIEXEC
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "compare/scan_store.hpp"
#include "tests/support/cli_run.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/bitwise_equal.hpp"

using cli_test::Outcome;
using cli_test::shell;

namespace {

std::string mpirun(int ranks, bool time_limit = true) {
  return std::string(time_limit ? "timeout 300 " : "") + VGAS_MPIEXEC + " -n " + std::to_string(ranks) + " --oversubscribe" +
         (::geteuid() == 0 ? " --allow-run-as-root" : "") + " \"$VGAS\" ";
}

// Particles and DSMC at 2 x 3 points, the continuum level (steady model) as one chain per n.
const std::string scan_args =
    "scan data/scenes/default.toml --layers 1,2 --freq 16,20,24 --levels particles,dsmc,hydro -q "
    "--set run.cycles=6 --set run.transient=2 --set run.batches=2 --set hydro.model=steady ";

using vgas_test::same;

// Equal point by point: every observable, power term, diagnostic and profile value, bit for bit.
void check_same_points(const std::string& a_path, const std::string& b_path, std::size_t expected = 18) {
  const auto a = vgas::compare::read_scan_points(a_path), b = vgas::compare::read_scan_points(b_path);
  REQUIRE(a.size() == expected);
  REQUIRE(b.size() == a.size());
  for (auto& [key, ra] : a) {
    INFO(key);
    REQUIRE(b.count(key) == 1);
    const vgas::Result& rb = b.at(key);
    CHECK(ra.scene.run.seed == rb.scene.run.seed);
    REQUIRE(ra.observables.size() == rb.observables.size());
    for (auto& [name, e] : ra.observables) {
      INFO(name);
      CHECK(same(e.value, rb.observables.at(name).value));
      CHECK(same(e.stderr_, rb.observables.at(name).stderr_));
    }
    for (auto& [name, e] : ra.power) CHECK(same(e.value, rb.power.at(name).value));
    REQUIRE(ra.profiles.size() == rb.profiles.size());
    for (std::size_t i = 0; i < ra.profiles.size(); ++i)
      for (auto& [name, v] : ra.profiles[i].field) {
        INFO("profile " << name);
        CHECK(same(v, rb.profiles[i].field.at(name)));
      }
    CHECK(ra.cost.events == rb.cost.events);
    CHECK(ra.cost.steps == rb.cost.steps);
  }
}

}  // namespace

TEST_CASE("an MPI scan over 2 ranks equals the threaded scan point by point", "[cli][mpi]") {
  vgas_test::TempDir dir("mpi_scan");
  const Outcome threaded = shell("timeout 300 \"$VGAS\" " + scan_args + "-j 2 --out " + dir / "threads.h5");
  INFO(threaded.output);
  REQUIRE(threaded.status == 0);
  const Outcome mpi = shell(mpirun(2) + scan_args + "-j 1 --out " + dir / "mpi.h5");
  INFO(mpi.output);
  REQUIRE(mpi.status == 0);
  CHECK_THAT(mpi.output, Catch::Matchers::Contains("18 points requested, 0 already done, 18 ran"));
  check_same_points(dir / "threads.h5", dir / "mpi.h5");
  // A rerun under MPI finds every point stored.
  const Outcome again = shell(mpirun(2) + scan_args + "-j 1 --out " + dir / "mpi.h5");
  CHECK(again.status == 0);
  CHECK_THAT(again.output, Catch::Matchers::Contains("18 already done, 0 ran"));
}

TEST_CASE("an MPI scan that loses a rank resumes where it stopped", "[cli][mpi]") {
  vgas_test::TempDir dir("mpi_kill");
  const std::string slow = "--set run.cycles=60 ";  // each particle point long enough to be caught running
  REQUIRE(shell("timeout 300 \"$VGAS\" " + scan_args + slow + "-j 2 --out " + dir / "threads.h5").status == 0);
  // Rank 1 is killed (SIGKILL) once the first point is stored; mpirun then ends the whole job.
  const std::string file = dir / "mpi.h5";
  const Outcome killed = shell(
      mpirun(2, false) + scan_args + slow + "-j 1 --out " + file + " > " + dir / "job.txt" + " 2>&1 & job=$!; " +
      "for i in $(seq 1 600); do h5ls -r " + file + " 2>/dev/null | grep -q 'n=' && break; sleep 0.05; done; " +
      "for p in $(pgrep -P $job); do tr '\\0' '\\n' < /proc/$p/environ 2>/dev/null | grep -qx OMPI_COMM_WORLD_RANK=1 && "
      "kill -KILL $p && echo killed-rank-1; done; wait $job; echo job=$?; cat " + dir / "job.txt");
  INFO(killed.output);
  REQUIRE_THAT(killed.output, Catch::Matchers::Contains("killed-rank-1"));
  CHECK_THAT(killed.output, !Catch::Matchers::Contains("job=0"));
  const auto partial = vgas::compare::read_scan_points(file);
  CHECK(partial.size() >= 1);
  CHECK(partial.size() < 18);
  const Outcome resumed = shell(mpirun(2) + scan_args + slow + "-j 1 --out " + file);
  INFO(resumed.output);
  REQUIRE(resumed.status == 0);
  CHECK_THAT(resumed.output, Catch::Matchers::Contains(std::to_string(partial.size()) + " already done"));
  check_same_points(dir / "threads.h5", file);
}

TEST_CASE("mpirun -n 2 vgas paper stores the same points as a threaded paper run", "[cli][mpi]") {
  vgas_test::TempDir dir("mpi_paper");
  const std::string args = "paper --quick --figure checks --levels particles,dsmc -q --out ";
  const Outcome threaded = shell("timeout 300 \"$VGAS\" -j 2 " + args + dir / "threads");
  INFO(threaded.output);
  REQUIRE(threaded.status == 0);
  const Outcome mpi = shell(mpirun(2) + "-j 1 " + args + dir / "mpi");
  INFO(mpi.output);
  REQUIRE(mpi.status == 0);
  CHECK_THAT(mpi.output, Catch::Matchers::Contains("2 MPI ranks x 1 threads"));
  int files = 0;
  for (auto& e : std::filesystem::directory_iterator(dir.path / "threads" / "data")) {
    if (e.path().extension() != ".h5") continue;
    ++files;
    INFO(e.path().filename().string());
    const auto n = vgas::compare::read_scan_points(e.path().string()).size();
    check_same_points(e.path().string(), (dir.path / "mpi" / "data" / e.path().filename()).string(), n);
  }
  CHECK(files >= 5);
}
#endif
