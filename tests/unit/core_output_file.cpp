// Outputs that cannot lose data (core/io/output_file.hpp, core/io/result_io.hpp; issue 14): refused
// targets, atomic replacement, a full disk simulated by a file-size limit in a forked child.
#include "tests/support/temp_dir.hpp"
#include <catch2/catch.hpp>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "core/io/hdf5_util.hpp"
#include "core/io/output_file.hpp"
#include "core/io/result_io.hpp"
#include "core/io/scene_io.hpp"
#include "core/scene/errors.hpp"

using namespace vgas;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

using vgas_test::TempDir;

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Result small_result(const std::string& level) {
  Result r;
  r.level = level;
  r.scene = default_scene();
  r.observables["P"] = Estimate{1.25, 0.01};
  return r;
}

// Runs `body` in a forked child (which ends with _exit, so HDF5's exit handlers do not run: a crash
// there is caught by the CLI test "a full disk at the end of a run") limited to files of `max_bytes` bytes, with SIGXFSZ ignored so
// that a write past the limit fails with EFBIG as on a full disk (no root, no mount needed).
// Returns the child's exit code, or -signal if it died of a signal (e.g. -11 for a segfault).
int in_child_with_file_limit(rlim_t max_bytes, const std::function<int()>& body) {
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{max_bytes, max_bytes};
    if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(90);
    int code = 91;
    try {
      code = body();
    } catch (...) {
      code = 92;
    }
    ::_exit(code);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

// Captures what a call prints on stderr (file descriptor 2, where HDF5 prints its error stack).
std::string stderr_of(const std::function<void()>& call) {
  TempDir dir("stderr");
  const std::string file = dir / "err.txt";
  std::fflush(stderr);
  const int saved = ::dup(2);
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ::dup2(fd, 2);
  ::close(fd);
  call();
  std::fflush(stderr);
  ::dup2(saved, 2);
  ::close(saved);
  return read_text(file);
}

}  // namespace

TEST_CASE("outputs that must not be replaced are refused before a run, naming the option", "[output]") {
  TempDir dir("refuse");
  auto refused = [](const std::string& path, const std::string& expect) {
    INFO(path);
    try {
      check_output_path(path, "--out");
      FAIL("accepted " << path);
    } catch (const InputError& e) {
      CHECK(e.key() == "--out");
      CHECK_THAT(e.what(), Contains(expect));
    }
  };
  refused(dir.path.string(), "is a directory");
  refused("/dev/null", "not a regular file");
  fs::create_symlink(dir / "target.h5", dir / "link.h5");
  refused(dir / "link.h5", "symbolic link");
  std::ofstream(dir / "plain.txt") << "x";
  refused(dir / "plain.txt/sub/out.h5", "folder");  // a folder under a regular file cannot be made
  CHECK_NOTHROW(check_output_path(dir / "new/deeper/out.h5", "--out"));
  CHECK_NOTHROW(check_output_path(dir / "plain.txt", "--out"));
  CHECK(fs::is_directory(dir.path / "new/deeper"));
  CHECK(fs::is_empty(dir.path / "new/deeper"));  // the probe file is gone
  CHECK(fs::is_character_file("/dev/null"));
}

TEST_CASE("writing onto a device or a symlink fails and replaces neither", "[output]") {
  TempDir dir("nonregular");
  CHECK_THROWS_AS(write_result_file("/dev/null", small_result("particles")), RuntimeFailure);
  CHECK(fs::is_character_file("/dev/null"));
  CHECK_THROWS_AS(write_text_file_atomic("/dev/null", "text"), RuntimeFailure);
  CHECK(fs::is_character_file("/dev/null"));
  std::ofstream(dir / "target.txt") << "keep";
  fs::create_symlink(dir / "target.txt", dir / "link.txt");
  CHECK_THROWS_AS(write_text_file_atomic(dir / "link.txt", "new"), RuntimeFailure);
  CHECK(fs::is_symlink(dir.path / "link.txt"));
  CHECK(read_text(dir / "target.txt") == "keep");
  CHECK(dir.files() == std::vector<std::string>{"link.txt", "target.txt"});
}

TEST_CASE("same_output_path sees through ./ and ..", "[output]") {
  TempDir dir("same");
  fs::create_directories(dir.path / "a");
  CHECK(same_output_path(dir / "a/x.h5", dir / "a/./x.h5"));
  CHECK(same_output_path(dir / "a/x.h5", dir / "a/../a/x.h5"));
  CHECK_FALSE(same_output_path(dir / "a/x.h5", dir / "a/x.json"));
  std::ofstream(dir / "a/x.h5") << "";
  fs::create_hard_link(dir / "a/x.h5", dir / "a/y.h5");
  CHECK(same_output_path(dir / "a/x.h5", dir / "a/y.h5"));
}

TEST_CASE("an AtomicOutput not committed leaves nothing, and committed it replaces the target", "[output]") {
  TempDir dir("atomic");
  std::ofstream(dir / "out.txt") << "old";
  {
    AtomicOutput out(dir / "out.txt");
    std::ofstream(out.temp_path()) << "half";
    CHECK(dir.files().size() == 2);
  }  // e.g. an exception before commit()
  CHECK(dir.files() == std::vector<std::string>{"out.txt"});
  CHECK(read_text(dir / "out.txt") == "old");
  {
    AtomicOutput out(dir / "out.txt");
    std::ofstream(out.temp_path()) << "new";
    out.commit();
  }
  CHECK(dir.files() == std::vector<std::string>{"out.txt"});
  CHECK(read_text(dir / "out.txt") == "new");
}

TEST_CASE("a full disk during an HDF5 write: no crash, the old file untouched, no temporary left", "[output]") {
  TempDir dir("fullh5");
  const std::string path = dir / "run.h5";
  write_result_file(path, small_result("old-level"));
  const std::string before = read_text(path);
  REQUIRE(before.size() < 100000);

  auto write_in_child = [&](const Result& r, rlim_t limit) {
    return in_child_with_file_limit(limit, [&] {
      try {
        write_result_file(path, r);
      } catch (const RuntimeFailure& e) {
        const std::string what = e.what();
        const bool names_file = what.find(path) != std::string::npos, one_line = what.find('\n') == std::string::npos;
        return names_file && one_line ? 0 : 3;
      }
      return 4;  // the write "succeeded" past the limit
    });
  };
  // The file is built in memory and its image written with checked POSIX writes
  // (h5::write_file_atomic): the limit is hit by the first write or part-way through.
  SECTION("a large file: the write fails part-way") {
    Result big = small_result("new-level");
    big.time_series.t.assign(1000000, 0.5);  // 8 MB, written straight to the file
    CHECK(write_in_child(big, 200000) == 0);
  }
  SECTION("a small file: the first write fails") {
    Result many = small_result("new-level");
    for (int i = 0; i < 200; ++i) many.diagnostics[std::to_string(i)] = i;
    CHECK(write_in_child(many, 4096) == 0);
  }
  CHECK(read_text(path) == before);
  CHECK(read_result_file(path).level == "old-level");
  CHECK(dir.files() == std::vector<std::string>{"run.h5"});
}

TEST_CASE("a full disk during a text write: the old file untouched, no temporary left", "[output]") {
  TempDir dir("fulltxt");
  const std::string path = dir / "summary.json";
  write_text_file_atomic(path, "{\"old\": true}\n");
  const int code = in_child_with_file_limit(100000, [&] {
    try {
      write_text_file_atomic(path, std::string(1000000, 'x'));
    } catch (const RuntimeFailure& e) {
      return std::string(e.what()).find(path) != std::string::npos ? 0 : 3;
    }
    return 4;
  });
  CHECK(code == 0);
  CHECK(read_text(path) == "{\"old\": true}\n");
  CHECK(dir.files() == std::vector<std::string>{"summary.json"});
}

TEST_CASE("an HDF5 failure is one line naming the file, and HDF5 prints nothing", "[output]") {
  TempDir dir("h5line");
  const std::string path = dir / "bad.h5";
  Result r = small_result("particles");
  r.time_series.t = {0.0};
  r.time_series.value["t"] = {1.0};  // collides with the time axis: the write must fail
  std::string message;
  const std::string printed = stderr_of([&] {
    try {
      write_result_file(path, r);
    } catch (const RuntimeFailure& e) {
      message = e.what();
    }
  });
  CHECK(printed.empty());
  CHECK_THAT(message, Contains("cannot write " + path));
  CHECK(message.find('\n') == std::string::npos);
  CHECK(dir.files().empty());
}

TEST_CASE("reading a file that is not a vgas run result is bad input", "[output]") {
  TempDir dir("notvgas");
  std::ofstream(dir / "text.h5") << "not hdf5 at all";
  CHECK_THROWS_AS(read_result_file(dir / "text.h5"), InputError);
  CHECK_THROWS_AS(read_result_file(dir.path.string()), InputError);
  h5::write_file_atomic(dir / "scan.h5", [](hid_t f) { h5::write_attr(f, "kind", std::string("scan")); });
  try {
    read_result_file(dir / "scan.h5");
    FAIL("read a scan file as a run result");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Contains("vgas scan file"));
  }
  CHECK(output_file_kind(dir / "scan.h5") == "scan");
  CHECK(output_file_kind(dir / "text.h5") == "other");
  CHECK(output_file_kind(dir / "missing.h5").empty());
  write_result_file(dir / "run.h5", small_result("dsmc"));
  CHECK(output_file_kind(dir / "run.h5") == "run");
}
