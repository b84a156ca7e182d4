// gp_quote and the child runner (issue 29): any text reaches gnuplot as the same text and never
// as code; gnuplot and other children run from an argument vector, stopped on an interrupt.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "compare/gnuplot.hpp"
#include "core/io/child_process.hpp"
#include "tests/support/temp_dir.hpp"

using namespace vgas;
using namespace vgas::compare;
namespace fs = std::filesystem;

namespace {
std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
}  // namespace

TEST_CASE("gp_quote: gnuplot reads back exactly the text, and runs none of it", "[compare][gnuplot][security]") {
  vgas_test::TempDir dir("gp_quote");
  const std::vector<std::string> texts{
      "",
      "plain",
      "a'.system('touch PWNED').'",
      "''''",
      "\"$(touch PWNED)\"",
      "`touch PWNED`",
      "@x @ARG0",
      "line one\nsystem('touch PWNED')\nline three",
      "trailing backslash \\",
      "tab\tcr\rdel\x7f bell\x07",
      "\n",
      "'\n'",
      "UTF-8: θ ΔI µm",
  };
  std::string script = "set print " + gp_quote(dir / "out.txt") + "\n";
  for (const std::string& t : texts) script += "print " + gp_quote(t) + ".'<end>'\n";
  std::ofstream(dir / "t.gp") << script;
  const ChildOutcome run = run_child({"gnuplot", dir / "t.gp"}, dir / "t.log");
  INFO(read_all(dir / "t.log"));
  REQUIRE(run.succeeded());
  std::string expected;
  for (const std::string& t : texts) expected += t + "<end>\n";
  CHECK(read_all(dir / "out.txt") == expected);
  CHECK_FALSE(fs::exists(dir / "PWNED"));
  CHECK_FALSE(fs::exists("PWNED"));
}

TEST_CASE("gp_comment keeps a comment on one line", "[compare][gnuplot][security]") {
  CHECK(gp_comment("a\nb\rc") == "a?b?c");
  CHECK(gp_comment("plain 'x'") == "plain 'x'");
}

TEST_CASE("run_child: arguments reach the program verbatim, without a shell", "[core][child][security]") {
  vgas_test::TempDir dir("run_child");
  const std::string odd = "a b 'c' \"d\" $(touch PWNED) `touch PWNED` ; touch PWNED\nnext";
  const ChildOutcome run = run_child({"printf", "%s|", odd, "-x"}, dir / "log", {}, dir.path.string());
  REQUIRE(run.succeeded());
  CHECK(read_all(dir / "log") == odd + "|-x|");
  CHECK_FALSE(fs::exists(dir / "PWNED"));
  // A program that does not exist, a failing one, a log that is a symbolic link.
  const ChildOutcome missing = run_child({"no-such-program-vgas"}, dir / "log");
  CHECK_FALSE(missing.started);
  CHECK_THAT(missing.describe(), Catch::Matchers::Contains("no-such-program-vgas"));
  CHECK(run_child({"false"}, dir / "log").exit_code == 1);
  std::ofstream(dir / "victim") << "kept";
  fs::create_symlink(dir / "victim", dir / "link.log");
  CHECK_FALSE(run_child({"true"}, dir / "link.log").started);
  CHECK(read_all(dir / "victim") == "kept");
}

TEST_CASE("run_child: when cancelled, the child is stopped and waited for", "[core][child][signal]") {
  vgas_test::TempDir dir("run_child_cancel");
  const auto start = std::chrono::steady_clock::now();
  int asked = 0;
  const ChildOutcome run = run_child({"sleep", "30"}, dir / "log", [&] { return ++asked > 20; });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(run.interrupted);
  CHECK(run.signal == SIGTERM);
  CHECK(seconds < 5);
  CHECK_FALSE(run.succeeded());
}

TEST_CASE("render_figure: a stem that starts with '-' and holds quotes is drawn", "[compare][gnuplot][figures]") {
  vgas_test::TempDir dir("render_dash");
  const std::string cwd = fs::current_path().string();
  fs::current_path(dir.path);
  std::ofstream("d.dat") << "1 2\n2 3\n";
  const bool drawn = render_figure("-x'y\"z", "plot 'd.dat' using 1:2 title " + gp_quote("t'\"\n"));
  fs::current_path(cwd);
  CHECK(drawn);
  CHECK(fs::file_size(dir / "-x'y\"z.png") > 0);
  CHECK(read_all(dir / "-x'y\"z.svg").find("</svg>") != std::string::npos);
  for (auto& e : fs::directory_iterator(dir.path)) CHECK(e.path().string().find(".tmp.") == std::string::npos);
}
