// Bad inputs and failures of the command line, one test per row of docs/errors.md (issue 14):
// outputs refused before a run, interrupted runs keeping their data, concurrent scans refused.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/io/result_io.hpp"
#include "tests/support/cli_run.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using cli_test::Outcome;
using cli_test::run_vgas;
using cli_test::shell;

namespace {

// A run of a few milliseconds.
const std::string quick = " -q --set run.cycles=4 --set run.transient=1 --set run.batches=2 ";
// A run far longer than any test: only a signal ends it.
const std::string endless = " -q --set run.cycles=100000000 --set run.batches=2 ";

struct TempDir {
  fs::path path;
  TempDir() : path(fs::temp_directory_path() / ("vgas_cli_errors_" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string operator/(const std::string& name) const {  // quoted for the shell
    std::string quoted(1, '\'');  // (built by appending: "'" + s + "'" trips a GCC 12 -Wrestrict false positive)
    quoted += (path / name).string();
    quoted += '\'';
    return quoted;
  }
  std::string raw(const std::string& name) const { return (path / name).string(); }
};

void refused(const Outcome& o, const std::string& expect) {
  INFO(o.output);
  CHECK(o.status == 2);
  CHECK_THAT(o.output, Contains("vgas: error:"));
  CHECK_THAT(o.output, Contains(expect));
}

}  // namespace

TEST_CASE("run --out onto a device node is refused, and the node survives", "[cli][errors]") {
  refused(run_vgas("run --out /dev/null" + endless), "/dev/null: --out: is not a regular file");
  CHECK(fs::is_character_file("/dev/null"));
}

TEST_CASE("run --out onto a directory, a symlink or an uncreatable folder is refused before the run", "[cli][errors]") {
  TempDir dir;
  refused(run_vgas("run --out " + dir.path.string() + endless), "is a directory");
  fs::create_symlink(dir.raw("target.h5"), dir.raw("link.h5"));
  refused(run_vgas("run --out " + dir / "link.h5" + endless), "is a symbolic link");
  CHECK(fs::is_symlink(dir.raw("link.h5")));
  std::ofstream(dir.raw("file")) << "x";
  refused(run_vgas("run --out " + dir / "file/sub/out.h5" + endless), "its folder cannot be created");
  refused(run_vgas("run --json " + dir / "file/out.json" + endless), "--json");
}

TEST_CASE("compare and paper and accuracy refuse an output folder that cannot be made, before any run", "[cli][errors]") {
  TempDir dir;
  std::ofstream(dir.raw("file")) << "x";
  for (const char* command : {"compare", "paper --figure 1", "accuracy"}) {
    INFO(command);
    refused(run_vgas(std::string(command) + " -q --out " + dir / "file/results"), "--out: its folder cannot be created");
  }
}

TEST_CASE("run --out and --json on the same file are refused", "[cli][errors]") {
  TempDir dir;
  refused(run_vgas("run --out " + dir / "a.h5" + " --json " + dir / "./a.h5" + endless), "--json: is also --out");
  CHECK_FALSE(fs::exists(dir.raw("a.h5")));
}

TEST_CASE("run --out onto a scan file is refused without --force", "[cli][errors]") {
  TempDir dir;
  const Outcome scan = run_vgas("scan data/scenes/default.toml --layers 1 --freq 20 --out " + dir / "s.h5" + quick);
  INFO(scan.output);
  REQUIRE(scan.status == 0);
  refused(run_vgas("run --out " + dir / "s.h5" + quick), "exists and is a vgas scan file");
  CHECK(vgas::output_file_kind(dir.raw("s.h5")) == "scan");
  const Outcome forced = run_vgas("run --force --out " + dir / "s.h5" + quick);
  INFO(forced.output);
  CHECK(forced.status == 0);
  CHECK(vgas::output_file_kind(dir.raw("s.h5")) == "run");
  // and the other way round: a scan onto a run result
  refused(run_vgas("scan data/scenes/default.toml --layers 1 --freq 20 --out " + dir / "s.h5" + quick), "not a vgas scan file");
}

TEST_CASE("a scene path that is a directory or an endless stream is refused", "[cli][errors]") {
  refused(run_vgas("check data/scenes"), "data/scenes: is a directory");
  refused(run_vgas("run data/scenes" + quick), "is a directory");
  refused(run_vgas("check /dev/zero"), "longer than 1 MiB");
}

TEST_CASE("thread counts of 0 or below are refused (--threads)", "[cli][errors]") {
  for (const char* n : {"0", "-3"}) {
    const Outcome o = run_vgas(std::string("--threads ") + n + " check");
    INFO(o.output);
    CHECK(o.status == 2);
    CHECK_THAT(o.output, Contains("--threads"));
  }
  CHECK(run_vgas("--threads 1 check").status == 0);
}

TEST_CASE("a full disk at the end of a run: exit 1 naming the file, the summary printed, the old file kept, the JSON still written", "[cli][errors]") {
  TempDir dir;
  REQUIRE(run_vgas("run" + quick + "--out " + dir / "r.h5").status == 0);
  const auto before = fs::file_size(dir.raw("r.h5"));
  // A file-size limit of 20 kB (prlimit, in bytes: the units of `ulimit -f` differ between shells)
  // with SIGXFSZ ignored fails every write past it with EFBIG, as a full disk does; the ignored
  // signal is inherited through exec. The HDF5 file (about 40 kB) does not fit, the JSON summary
  // (about 15 kB) does.
  const Outcome o = shell("trap '' XFSZ; prlimit --fsize=20000 \"$VGAS\" run" + quick + "--out " + dir / "r.h5" +
                          " --json " + dir / "r.json" + "; echo \"exit=$?\"");
  INFO(o.output);
  CHECK_THAT(o.output, Contains("exit=1"));
  CHECK_THAT(o.output, Contains("vgas: failed: cannot write " + dir.raw("r.h5")));
  CHECK_THAT(o.output, Contains("the previous file (if any) is untouched"));
  CHECK_THAT(o.output, Contains("level particles"));  // the summary was printed before the writes
  CHECK(fs::file_size(dir.raw("r.h5")) == before);
  CHECK(vgas::read_result_file(dir.raw("r.h5")).complete);
  // The failed --out did not cost the --json summary.
  CHECK_THAT(o.output, !Contains("cannot write " + dir.raw("r.json")));
  std::ifstream json(dir.raw("r.json"));
  std::string text((std::istreambuf_iterator<char>(json)), std::istreambuf_iterator<char>());
  CHECK_THAT(text, Contains("\"level\": \"particles\""));
  for (auto& e : fs::directory_iterator(dir.path)) CHECK(e.path().string().find(".tmp") == std::string::npos);
}

TEST_CASE("a bad --set value names --set, not the scene file", "[cli][errors]") {
  refused(run_vgas("check data/scenes/default.toml --set piston.frequency=-14"), "--set: piston.frequency: -14 is out of range");
  const Outcome o = run_vgas("check data/scenes/default.toml --set piston.frequency=-14");
  CHECK_THAT(o.output, !Contains("default.toml"));
}

TEST_CASE("disk counts beyond 32 bits are refused by check and run alike", "[cli][errors]") {
  refused(run_vgas("check --set grains.layers=3e9"), "grains.layers: gives N = round(n L / d) = 3e+11 disks");
  refused(run_vgas("run --set box.width=1e7" + quick), "box.width: gives N");
}

TEST_CASE("vgas plot on a file that is not a vgas run result exits 2", "[cli][errors]") {
  TempDir dir;
  std::ofstream(dir.raw("text.h5")) << "not hdf5";
  refused(run_vgas("plot " + dir / "text.h5"), "is not an HDF5 file");
  REQUIRE(run_vgas("scan data/scenes/default.toml --layers 1 --freq 20 --out " + dir / "s.h5" + quick).status == 0);
  refused(run_vgas("plot " + dir / "s.h5"), "is not a vgas run result (it is a vgas scan file)");
}

TEST_CASE("SIGINT or SIGTERM during run keeps the partial result, flagged incomplete", "[cli][errors][signal]") {
  TempDir dir;
  for (const char* signal : {"INT", "TERM"}) {
    INFO("SIG" << signal);
    const std::string out = dir.raw(std::string("partial_") + signal + ".h5");
    const Outcome o = shell("\"$VGAS\" run" + endless + "--out '" + out + "' --json '" + out + ".json' & pid=$!; " + cli_test::until_caught(std::string(signal) == "INT" ? 2 : 15) +
                            "sleep 1; kill -" +  // past the transient: something measured
                            signal + " $pid; wait $pid; echo \"exit=$?\"");
    INFO(o.output);
    CHECK_THAT(o.output, Contains("exit=1"));
    CHECK_THAT(o.output, Contains("interrupted: the partial result (flagged incomplete) is in " + out));
    const vgas::Result r = vgas::read_result_file(out);
    CHECK_FALSE(r.complete);
    CHECK(r.messages.count("interrupted") == 1);
    CHECK(r.observables.at("P").value > 0);  // what was measured is there
    CHECK(fs::exists(out + ".json"));
  }
}

TEST_CASE("a second scan on the same file is refused while the first runs", "[cli][errors][scan]") {
  TempDir dir;
  const std::string scan = " scan data/scenes/default.toml --layers 1 --freq 20 --out " + dir / "s.h5";
  // The first scan runs one endless point; the second starts once the first holds the lock.
  const Outcome o = shell("\"$VGAS\"" + scan + endless + " > " + dir / "first.txt" + " 2>&1 & pid=$!; " +
                          "for i in $(seq 100); do [ -e " + dir / "s.h5.lock" + " ] && break; sleep 0.05; done; " +
                          "timeout 60 \"$VGAS\"" + scan + endless + "; echo \"second=$?\"; kill -INT $pid; wait $pid; " +
                          "echo \"first=$?\"");
  INFO(o.output);
  CHECK_THAT(o.output, Contains("is being written by another vgas scan (process "));
  CHECK_THAT(o.output, Contains("second=2"));
  CHECK_THAT(o.output, Contains("first=1"));  // interrupted, says how to resume
  CHECK_FALSE(fs::exists(dir.raw("s.h5.lock")));
}
