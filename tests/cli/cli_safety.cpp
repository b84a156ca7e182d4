// Nothing lost, nothing run that the user did not ask for (issue 29): one test per case of the
// issue, each with its exit code and message (docs/errors.md). Every run is a tiny scene of a few
// cycles.
#include <catch2/catch.hpp>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "compare/scan_store.hpp"
#include "core/io/result_io.hpp"
#include "tests/support/cli_run.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using cli_test::Outcome;
using cli_test::shell;
using cli_test::until_caught;

namespace {

// A run of a few milliseconds: 4 cycles (and half a layer outside scans, whose --layers set it).
const std::string quick = " -q --set run.cycles=4 --set run.transient=1 --set run.batches=2 ";
const std::string small = " --set grains.layers=0.5" + quick;
// A run far longer than any test: only a signal ends it.
const std::string endless = " -q --set run.cycles=100000000 --set run.batches=2 ";
const std::string small_endless = " --set grains.layers=0.5" + endless;

// `s` as one word for /bin/sh, whatever it holds (newlines included).
std::string sq(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Runs `vgas ARGS` with its current folder in `dir` (so relative hostile names stay there).
Outcome vgas_in(const vgas_test::TempDir& dir, const std::string& args) {
  return shell("cd " + sq(dir.path.string()) + " && timeout 120 \"$VGAS\" " + args);
}

void refused(const Outcome& o, int status, const std::string& text) {
  INFO(o.output);
  CHECK(o.status == status);
  CHECK_THAT(o.output, Contains(text));
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// A name that is code to a shell and to gnuplot in every way the issue lists: single and double
// quotes, $(), backquotes, gnuplot's system() and @macros, a newline, a trailing backslash.
const std::string hostile = "h'.system('touch PWNED').'\"$(touch PWNED)`touch PWNED`\n@x \\";

bool complete_png(const std::string& path) {
  const std::string s = read_all(path);
  return s.size() > 12 && s.compare(s.size() - 8, 4, "IEND") == 0;
}

bool complete_svg(const std::string& path) { return read_all(path).find("</svg>") != std::string::npos; }

}  // namespace

TEST_CASE("hostile names run no command and every drawing command still draws", "[cli][safety][security]") {
  vgas_test::TempDir dir("cli_hostile");
  std::filesystem::copy_file("data/scenes/default.toml", dir / (hostile + ".toml"));
  const std::string scene = sq(hostile + ".toml");
  auto no_command_ran = [&] {
    CHECK_FALSE(fs::exists(dir / "PWNED"));
    CHECK_FALSE(fs::exists("PWNED"));
  };
  SECTION("scan") {
    const Outcome o = vgas_in(dir, "scan " + scene + " --layers 0.5,1 --freq 10,20 --out " + sq(hostile + ".h5") + quick);
    INFO(o.output);
    CHECK(o.status == 0);
    no_command_ran();
    CHECK(complete_png(dir / (hostile + "_particles_P.png")));
    CHECK(fs::exists(dir / (hostile + "_particles_P.svg")));
  }
  SECTION("run, then plot (snapshot, profiles) and plot --movie") {
    REQUIRE(vgas_in(dir, "run " + scene + small + "--set measure.movie_frames=3 --out " + sq(hostile + ".h5")).status == 0);
    const Outcome plot = vgas_in(dir, "plot " + sq(hostile + ".h5"));
    INFO(plot.output);
    CHECK(plot.status == 0);
    CHECK(complete_png(dir / (hostile + "_snapshot0.png")));
    CHECK(complete_png(dir / (hostile + "_profiles.png")));
    const Outcome movie = vgas_in(dir, "plot " + sq(hostile + ".h5") + " --movie");
    INFO(movie.output);
    CHECK(movie.status == 0);
    CHECK(fs::file_size(dir / (hostile + "_movie.gif")) > 100);
    no_command_ran();
  }
  SECTION("compare, accuracy and paper into a hostile folder") {
    const Outcome c = vgas_in(dir, "compare " + scene + " --levels particles,dsmc --out " + sq(hostile) + small);
    INFO(c.output);
    CHECK(c.status == 0);
    CHECK(complete_png(dir / (hostile + "/compare_profiles.png")));
    const Outcome a = vgas_in(dir, "accuracy " + scene + " --levels particles --observables P --out " + sq(hostile + "a") + small);
    INFO(a.output);
    CHECK(a.status == 0);
    CHECK(complete_png(dir / (hostile + "a/accuracy_P.png")));
    const Outcome p = vgas_in(dir, "paper --figure 1 -q --out " + sq(hostile + "p"));
    INFO(p.output);
    CHECK(p.status == 0);
    CHECK(complete_png(dir / (hostile + "p/figures/fig1_restitution.png")));
    no_command_ran();
  }
}

TEST_CASE("a symbolic link at the scan lock's name is refused, naming it, and its target is untouched",
          "[cli][safety][security]") {
  vgas_test::TempDir dir("cli_lock_link");
  std::ofstream(dir / "victim") << "precious\n";
  fs::create_symlink(dir / "victim", dir / "s.h5.lock");
  const Outcome o = vgas_in(dir, "scan " + sq(fs::absolute("data/scenes/default.toml").string()) +
                                     " --layers 1 --freq 20 --out s.h5" + quick);
  refused(o, 2, "its lock file s.h5.lock is a symbolic link, which vgas never follows");
  CHECK(read_all(dir / "victim") == "precious\n");
  CHECK(fs::is_symlink(dir / "s.h5.lock"));
  CHECK_FALSE(fs::exists(dir / "s.h5"));
}

TEST_CASE("no output replaces a file of another kind, nor its own input, nor another output of the command",
          "[cli][safety][outputs]") {
  vgas_test::TempDir dir("cli_kinds");
  const std::string scene = sq(fs::absolute("data/scenes/default.toml").string());
  REQUIRE(vgas_in(dir, "scan " + scene + " --layers 0.5 --freq 20 --out scan.h5" + quick).status == 0);
  const std::string scan_bytes = read_all(dir / "scan.h5");
  refused(vgas_in(dir, "run --json scan.h5" + small), 2, "scan.h5: --json: exists and holds HDF5 data, not JSON");
  CHECK(read_all(dir / "scan.h5") == scan_bytes);
  REQUIRE(vgas_in(dir, "run --out r.h5" + small).status == 0);
  refused(vgas_in(dir, "plot r.h5 --xyz r.h5"), 2, "r.h5: --xyz: is also the input (r.h5)");
  refused(vgas_in(dir, "plot r.h5 --xyz scan.h5"), 2, "exists and holds HDF5 data, not extended XYZ");
  refused(vgas_in(dir, "run " + scene + " --json " + scene + small), 2, "--json: is also the scene file");
  // The scan's CSV summary is "scan.csv": --json onto it is refused before any point runs.
  refused(vgas_in(dir, "scan " + scene + " --layers 1 --freq 20 --out scan.h5 --json scan.csv" + quick), 2,
          "scan.csv: --json: is also the CSV summary of --out (scan.csv)");
  // --out x.csv keeps its extension in the summaries' stem: x.csv.csv, never x.csv itself.
  REQUIRE(vgas_in(dir, "scan " + scene + " --layers 0.5 --freq 20 --out x.csv" + quick).status == 0);
  CHECK(vgas::output_file_kind(dir / "x.csv") == "scan");
  CHECK(fs::exists(dir / "x.csv.csv"));
  // st.h5 and st.hdf5 have summaries of their own.
  REQUIRE(vgas_in(dir, "scan " + scene + " --layers 0.5 --freq 20 --out st.h5" + quick).status == 0);
  REQUIRE(vgas_in(dir, "scan " + scene + " --layers 0.5 --freq 20 --out st.hdf5" + quick).status == 0);
  CHECK(fs::exists(dir / "st.csv"));
  CHECK(fs::exists(dir / "st.hdf5.csv"));
  CHECK(fs::exists(dir / "st.hdf5_particles_P.png"));
}

TEST_CASE("a read-only output is refused before any work, named, and stays read-only", "[cli][safety][outputs]") {
  vgas_test::TempDir dir("cli_readonly");
  const std::string scene = sq(fs::absolute("data/scenes/default.toml").string());
  REQUIRE(vgas_in(dir, "scan " + scene + " --layers 0.5 --freq 20 --out s.h5" + quick).status == 0);
  fs::permissions(dir / "s.h5", fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  refused(vgas_in(dir, "scan " + scene + " --layers 0.5,1 --freq 20 --out s.h5" + quick), 2,
          "s.h5: --out: is read-only (mode 0444)");
  struct stat st;
  REQUIRE(::stat((dir / "s.h5").c_str(), &st) == 0);
  CHECK((st.st_mode & 07777) == 0444);
  CHECK(vgas::compare::read_scan_points(dir / "s.h5").size() == 1);  // the second point never ran
}

TEST_CASE("output paths that are empty, a folder or too long are refused before any work", "[cli][safety][outputs]") {
  vgas_test::TempDir dir("cli_out_paths");
  const std::string scene = sq(fs::absolute("data/scenes/default.toml").string());
  refused(vgas_in(dir, "run --out ''" + small), 2, "--out: is empty");
  refused(vgas_in(dir, "scan " + scene + " --out ''" + quick), 2, "--out: is empty");
  refused(vgas_in(dir, "run --out newdir/" + small), 2, "newdir/: --out: ends in '/' (a folder)");
  CHECK_FALSE(fs::exists(dir / "newdir"));
  // 250 characters: the scan file fits NAME_MAX, its figures' temporaries do not.
  const std::string long_name = std::string(247, 'x') + ".h5";
  const Outcome o = vgas_in(dir, "scan " + scene + " --layers 0.5 --freq 20 --out " + long_name + quick);
  refused(o, 2, "File name too long");
  CHECK_FALSE(fs::exists(dir / long_name));
}

TEST_CASE("resume: another --theta-error is refused and incomplete points are computed again", "[cli][safety][scan]") {
  vgas_test::TempDir dir("cli_resume");
  const std::string scan = "scan " + sq(fs::absolute("data/scenes/default.toml").string()) + " --layers 0.5 --freq 10,20 --out s.h5";
  REQUIRE(vgas_in(dir, scan + " --theta-error 0.5 --theta-of P" + quick).status == 0);
  refused(vgas_in(dir, scan + quick), 2, "holds points computed with other settings (--theta-error 0.5 --theta-of P) than "
                                         "this command's (none)");
  refused(vgas_in(dir, scan + " --theta-error 0.01 --theta-of P" + quick), 2, "--theta-error 0.01 --theta-of P");
  // Points stopped by run.wall_time are incomplete: exit 1, and a rerun computes them again.
  const std::string walled = "scan " + sq(fs::absolute("data/scenes/default.toml").string()) +
                             " --layers 0.5 --freq 20 --out w.h5" + endless + "--set run.wall_time=0.2";
  const Outcome first = vgas_in(dir, walled);
  refused(first, 1, "1 point(s) incomplete: rerun the same command to compute them again");
  const Outcome again = vgas_in(dir, walled);
  refused(again, 1, "1 stored point(s) of w.h5 are incomplete and are computed again");
  CHECK_THAT(again.output, Contains("0 already done, 1 ran (1 incomplete)"));
  const Outcome kept = vgas_in(dir, walled + " --keep-incomplete");
  refused(kept, 0, "1 already done, 0 ran");
}

TEST_CASE("a stored point whose data were changed fails its checksum and is computed again", "[cli][safety][scan]") {
  vgas_test::TempDir dir("cli_checksum");
  const std::string scan = "scan " + sq(fs::absolute("data/scenes/default.toml").string()) + " --layers 0.5 --freq 20 --out s.h5";
  REQUIRE(vgas_in(dir, scan + quick).status == 0);
  const auto points = vgas::compare::read_scan_points(dir / "s.h5");
  REQUIRE(points.size() == 1);
  const double P = points.begin()->second.observables.at("P").value;
  // Flip one bit of the stored P: its 8 bytes, as HDF5 stores a little-endian double.
  std::string bytes = read_all(dir / "s.h5");
  char pattern[8];
  std::memcpy(pattern, &P, 8);
  const std::size_t at = bytes.find(std::string(pattern, 8));
  REQUIRE(at != std::string::npos);
  bytes[at] ^= 0x01;
  std::ofstream(dir / "s.h5", std::ios::binary | std::ios::trunc) << bytes;
  CHECK_THROWS_WITH(vgas::compare::read_scan_points(dir / "s.h5"), Contains("Fletcher32 checksum does not match"));
  const Outcome o = vgas_in(dir, scan + quick);
  refused(o, 0, "fails its checksum or cannot be read");
  CHECK_THAT(o.output, Contains("0 already done, 1 ran"));
  CHECK(vgas::compare::read_scan_points(dir / "s.h5").begin()->second.observables.at("P").value == P);  // same seed
}

TEST_CASE("grids are checked before any work for range, size, duplicates and rounded keys", "[cli][safety][grid]") {
  vgas_test::TempDir dir("cli_grid");
  const std::string scan = "scan " + sq(fs::absolute("data/scenes/default.toml").string());
  refused(vgas_in(dir, scan + " --layers 1e9 --freq 20 --out s.h5" + quick), 2, "--layers: the point n = 1e+09, f = 20 Hz:");
  refused(vgas_in(dir, scan + " --layers 1 --freq 2e6 --out s.h5" + quick), 2, "--freq: the point n = 1, f = 2e+06 Hz:");
  refused(vgas_in(dir, scan + " --layers 0.5:3e9:0.5 --freq 20 --out s.h5" + quick), 2, "holds more than 10000 values");
  refused(vgas_in(dir, scan + " --layers 0.5:100:0.5 --freq 1:100:1 --out s.h5" + quick), 2,
          "the grid holds 20000 points (200 n x 100 f x 1 levels); allowed: at most 10000");
  CHECK_FALSE(fs::exists(dir / "s.h5"));
  const Outcome dup = vgas_in(dir, scan + " --layers 0.5,0.5,0.5 --freq 20,20 --out s.h5" + quick);
  refused(dup, 0, "1 points requested");
  // 0.1:0.3:0.1 holds 0.3, the same point as --layers 0.3 (no 0.30000000000000004).
  REQUIRE(vgas_in(dir, scan + " --layers 0.1:0.3:0.1 --freq 20 --out r.h5" + quick).status == 0);
  const Outcome same = vgas_in(dir, scan + " --layers 0.3 --freq 20 --out r.h5" + quick);
  refused(same, 0, "1 already done, 0 ran");
  CHECK(vgas::compare::read_scan_points(dir / "r.h5").count("particles/n=0.3,f=20") == 1);
  refused(vgas_in(dir, scan + " --layers 1 --freq 20 --set grains.layers=2 --out s.h5" + quick), 2,
          "--set: grains.layers: is what the scan's --layers sets at each point");
}

TEST_CASE("values far outside physics are refused naming their own key and where they came from", "[cli][safety][values]") {
  vgas_test::TempDir dir("cli_bounds");
  refused(vgas_in(dir, "check --set piston.frequency=4.9e-324"), 2, "--set: piston.frequency: 5e-324 is out of range; allowed: 1e-3");
  refused(vgas_in(dir, "check --set grains.diameter=1e-300"), 2, "--set: grains.diameter: 1e-300 is out of range");
  refused(vgas_in(dir, "check --set grains.mass=1e300"), 2, "--set: grains.mass: 1e+300 is out of range");
  refused(vgas_in(dir, "check --set initial.speed=1e300"), 2, "--set: initial.speed: 1e+300 is out of range");
  refused(vgas_in(dir, "check --set run.cycles=99999999999999999999"), 2, "--set: run.cycles: 1e+20 is out of range");
  std::string text = read_all("data/scenes/default.toml");
  text.replace(text.find("mass = 3e-5"), 11, "mass = 1e300");
  std::ofstream(dir / "heavy.toml") << text;
  refused(vgas_in(dir, "check heavy.toml"), 2, "heavy.toml:9: grains.mass: 1e+300 is out of range");
  // The continuum level's refusal of a drive it cannot balance names the drive and --set.
  refused(vgas_in(dir, "run --level hydro --set piston.stroke=10 -q"), 2,
          "--set: piston.stroke: the dilute energy balance (piston input = collisional loss) has no root");
}

TEST_CASE("a --set value with a newline is refused, a key given twice keeps the last, an unknown command is named", "[cli][safety][set]") {
  vgas_test::TempDir dir("cli_set");
  refused(vgas_in(dir, "check --set " + sq("piston.frequency=20\nrun.cycles=5")), 2,
          "--set: piston.frequency=20\\nrun.cycles=5: holds a newline, NUL or other control character");
  const Outcome twice = vgas_in(dir, "check --set piston.frequency=14 --set piston.frequency=16");
  refused(twice, 0, "16 Hz");
  refused(vgas_in(dir, "frobnicate"), 2, "'frobnicate' is not a vgas command; allowed: check, run, scan");
}

TEST_CASE("interrupts keep what is finished: two SIGTERMs count as one, compare and accuracy keep their runs", "[cli][safety][signal]") {
  vgas_test::TempDir dir("cli_signals");
  SECTION("run: two SIGTERMs within a second (GNU timeout) keep the partial result") {
    const Outcome o = vgas_in(dir, "run" + small_endless + "--out r.h5 & pid=$!; " + until_caught(15, true) + "kill -TERM $pid; kill -TERM $pid; "
                                   "wait $pid; echo \"exit=$?\"");
    INFO(o.output);
    CHECK_THAT(o.output, Contains("exit=1"));
    CHECK_THAT(o.output, Contains("vgas: SIGTERM: stopping; what is finished is kept"));
    const vgas::Result r = vgas::read_result_file(dir / "r.h5");
    CHECK_FALSE(r.complete);
    CHECK(r.messages.count("interrupted") == 1);
  }
  SECTION("compare: the levels measured until the signal are written, flagged") {
    const Outcome o = vgas_in(dir, "compare --levels particles --out c" + small_endless + "& pid=$!; " + until_caught(2, true) + "sleep 0.5; kill -INT $pid; "
                                   "wait $pid; echo \"exit=$?\"");
    INFO(o.output);
    CHECK_THAT(o.output, Contains("exit=1"));
    CHECK_THAT(o.output, Contains("interrupted (SIGINT): the levels measured until then are in c/compare.h5"));
    CHECK(fs::exists(dir / "c/compare.h5"));
    CHECK(fs::exists(dir / "c/compare.md"));
  }
  SECTION("accuracy: the runs finished are kept, the one under way dropped") {
    const Outcome o = vgas_in(dir, "accuracy --levels particles --observables P --out a" + small_endless +
                                   "& pid=$!; " + until_caught(2, true) + "sleep 0.5; kill -INT $pid; wait $pid; echo \"exit=$?\"");
    INFO(o.output);
    CHECK_THAT(o.output, Contains("exit=1"));
    CHECK_THAT(o.output, Contains("vgas: interrupted: the "));
    CHECK_THAT(o.output, Contains("runs finished of"));
    CHECK_THAT(read_all(dir / "a/accuracy.md"), Contains("Interrupted (SIGINT)"));
  }
}

TEST_CASE("a full disk while gnuplot draws leaves no truncated figure and exits 1", "[cli][safety][figures]") {
  vgas_test::TempDir dir("cli_full_disk");
  REQUIRE(vgas_in(dir, "run --out r.h5" + small).status == 0);
  // A file-size limit of 16 KiB: the data and scripts fit, the figures do not (gnuplot still exits 0
  // on some failed writes; vgas checks the files). SIGXFSZ ignored, so writes fail with EFBIG.
  const Outcome o = vgas_in(dir, "trap '' XFSZ; ulimit -f 32; \"$VGAS\" plot r.h5; echo \"exit=$?\"");
  INFO(o.output);
  CHECK_THAT(o.output, Contains("exit=1"));
  CHECK_THAT(o.output, Contains("not drawn"));
  for (const char* f : {"r.png", "r_profiles.png"})
    if (fs::exists(dir / f)) CHECK(complete_png(dir / f));  // anything under a figure's name is whole
  for (const char* f : {"r.svg", "r_profiles.svg"})
    if (fs::exists(dir / f)) CHECK(complete_svg(dir / f));
  for (auto& e : fs::directory_iterator(dir.path)) CHECK(e.path().string().find(".tmp.") == std::string::npos);
}

TEST_CASE("a dry run checks the command line, the grid and every output, and writes nothing", "[cli][safety][dry-run]") {
  vgas_test::TempDir dir("cli_dry_run");
  const std::string scene = sq(fs::absolute("data/scenes/default.toml").string());
  refused(vgas_in(dir, "--dry-run scan " + scene + " --layers 0.5,1 --freq 10,20 --out sub/s.h5 --json sub/s.json" + quick), 0,
          "dry run: 4 points on 1 level(s) would be computed into sub/s.h5; nothing was run or written");
  refused(vgas_in(dir, "--dry-run run --out r.h5 --json r.json" + small), 0, "dry run: the run command line");
  refused(vgas_in(dir, "--dry-run compare --out c" + small), 0, "nothing was run or written");
  refused(vgas_in(dir, "--dry-run scan " + scene + " --layers 1e9 --freq 20 --out s.h5" + quick), 2, "--layers: the point n = 1e+09");
  // The command-line fuzzer's one timeout (issue 29): a legal grid of 5192 points, each point's
  // scene checked (0.45 s in Release, 11 s under ASan with coverage): accepted, not a hang.
  refused(vgas_in(dir, "--dry-run scan " + scene + " --layers 1.:520:.2 --freq 10,20 --out s.h5 --json s.json"), 0,
          "dry run: 5192 points on 1 level(s)");
  CHECK(dir.files().empty());
}
