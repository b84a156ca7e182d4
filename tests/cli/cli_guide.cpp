// docs/guide.md cannot rot: every command of its `console` blocks (the lines "$ ..."), its Python
// blocks and its batch script are run here, in order, in one temporary folder, and must exit 0 and
// make the files the page says they make. A comment before a block may shorten what the test runs
// (the page shows what a user types; the test states how it shrinks it):
//
//   <!-- guide-test
//   append: --set run.cycles=20        appended to every vgas command of the next block
//   replace: OLD => NEW                text of the next block replaced (everywhere) before it runs
//   makes: first.h5 first.png          files that must exist, non-empty, after the block
//   -->
//
// `vgas` is the built executable (first on PATH), `data/` the repository's. Lines starting with
// `mpirun` and the batch script need MPI (VGAS_MPIEXEC); without it they are only checked for
// syntax (bash -n) and said so.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/support/cli_run.hpp"
#include "tests/support/read_text.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

struct Shrink {
  std::string append;
  std::vector<std::pair<std::string, std::string>> replace;
  std::vector<std::string> makes;
};

struct Block {
  std::string info;  // the fence's info string: console, python, sh, ...
  std::string text;
  Shrink shrink;
  int line = 0;      // of the opening fence, for messages
};

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

// The fenced blocks of the page, each with the guide-test comment just before it (if any).
std::vector<Block> fenced_blocks(const std::string& page) {
  std::vector<Block> out;
  const auto lines = lines_of(page);
  Shrink pending;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (trim(l) == "<!-- guide-test") {
      pending = {};
      for (++i; i < lines.size() && trim(lines[i]) != "-->"; ++i) {
        const std::string s = trim(lines[i]);
        if (s.rfind("append:", 0) == 0) pending.append.append(" ").append(trim(s.substr(7)));
        else if (s.rfind("makes:", 0) == 0) {
          std::string rest = s.substr(6), word;
          for (char c : rest + " ") {
            if (c == ' ') {
              if (!word.empty()) pending.makes.push_back(word);
              word.clear();
            } else {
              word += c;
            }
          }
        } else if (s.rfind("replace:", 0) == 0) {
          const std::string rest = s.substr(8);
          const auto arrow = rest.find("=>");
          if (arrow != std::string::npos) pending.replace.emplace_back(trim(rest.substr(0, arrow)), trim(rest.substr(arrow + 2)));
        }
      }
      continue;
    }
    if (l.rfind("```", 0) == 0 && trim(l).size() > 3) {
      Block b;
      b.info = trim(l.substr(3));
      b.line = static_cast<int>(i + 1);
      b.shrink = pending;
      pending = {};
      for (++i; i < lines.size() && lines[i].rfind("```", 0) != 0; ++i) b.text += lines[i] + "\n";
      out.push_back(b);
    }
  }
  return out;
}

std::string shrunk(std::string text, const Shrink& s) {
  for (const auto& [from, to] : s.replace) {
    auto at = text.find(from);
    if (at == std::string::npos) FAIL("guide-test replace: '" << from << "' is not in the block");
    for (; at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
  }
  return text;
}

// The commands of a console block: its "$ " lines, with their continuation lines joined.
std::vector<std::string> console_commands(const std::string& text) {
  std::vector<std::string> out;
  bool continued = false;
  for (const std::string& l : lines_of(text)) {
    if (continued) {
      out.back().append(" ").append(trim(l));
    } else if (l.rfind("$ ", 0) == 0) {
      out.push_back(trim(l.substr(2)));
    } else {
      continue;
    }
    continued = !out.back().empty() && out.back().back() == '\\';
    if (continued) out.back().pop_back();
  }
  return out;
}

bool mpi_built() {
#ifdef VGAS_MPIEXEC
  return true;
#else
  return false;
#endif
}

// A python3 that can import h5py (Debian's python3-h5py is /usr/bin/python3's; another python3 may
// come first on PATH).
std::string python_with_h5py() {
  for (const std::string p : {"python3", "/usr/bin/python3"})
    if (cli_test::shell(p + " -c 'import h5py' 2>/dev/null").status == 0) return p;
  return "";
}

}  // namespace

TEST_CASE("guide: every command of docs/guide.md runs and makes its files", "[cli][guide]") {
  const std::string page = vgas_test::read_text("docs/guide.md");
  REQUIRE(!page.empty());
  const auto blocks = fenced_blocks(page);
  vgas_test::TempDir dir("guide");
  fs::create_directories(dir.path / "bin");
  fs::create_symlink(VGAS_EXE, dir.path / "bin" / "vgas");
  fs::create_symlink(fs::absolute("data"), dir.path / "data");
  // Every command in the folder, the built vgas first on PATH; Open MPI as root needs its consent.
  const std::string env = "cd '" + dir.path.string() + "' && export PATH='" + (dir.path / "bin").string() +
                          "':\"$PATH\" OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
                          "OMPI_MCA_rmaps_base_oversubscribe=1 && ";
  int commands = 0, python_blocks = 0, scripts = 0;
  for (const Block& b : blocks) {
    INFO("docs/guide.md:" << b.line << " (" << b.info << " block)");
    const std::string text = shrunk(b.text, b.shrink);
    bool skipped = false;  // an MPI block on a build without MPI (make test-asan): nothing it makes is checked
    if (b.info == "console") {
      for (std::string c : console_commands(text)) {
        const bool mpi = c.rfind("mpirun", 0) == 0;
        if (c.rfind("vgas", 0) == 0 || mpi) c += b.shrink.append;
        INFO("$ " << c);
        if (mpi && !mpi_built()) {
          WARN("MPI not built: not run: " << c);
          skipped = true;
          continue;
        }
        const auto out = cli_test::shell(env + "timeout 300 " + c);
        INFO(out.output);
        CHECK(out.status == 0);
        ++commands;
      }
    } else if (b.info == "python") {
      const std::string python = python_with_h5py();
      REQUIRE(!python.empty());  // scripts/install-deps installs python3-h5py
      std::ofstream(dir / "guide_snippet.py") << text;
      const auto out = cli_test::shell(env + "timeout 120 " + python + " guide_snippet.py");
      INFO(out.output);
      CHECK(out.status == 0);
      ++python_blocks;
    } else if (b.info == "sh") {
      std::ofstream(dir / "guide_job.sh") << text;
      // A stand-in sbatch that only records what it was asked, and the variables Slurm sets.
      std::ofstream(dir.path / "bin" / "sbatch") << "#!/bin/sh\necho \"sbatch $*\" >> sbatch.log\n";
      fs::permissions(dir.path / "bin" / "sbatch", fs::perms::owner_all);
      const std::string slurm = "SLURM_SUBMIT_DIR='" + dir.path.string() +
                                "' SLURM_JOB_ID=1 SLURM_NTASKS=1 SLURM_CPUS_PER_TASK=1 ";
      if (!mpi_built()) {
        WARN("MPI not built: the batch script is only checked for syntax");
        CHECK(cli_test::shell(env + "bash -n guide_job.sh").status == 0);
        skipped = true;
      } else {
        const auto out = cli_test::shell(env + slurm + "timeout 300 bash guide_job.sh");
        INFO(out.output);
        CHECK(out.status == 0);
        CHECK(vgas_test::read_text(dir / "sbatch.log").find("--dependency=afternotok:1") != std::string::npos);
      }
      ++scripts;
    } else {
      continue;
    }
    if (skipped) continue;
    for (const std::string& f : b.shrink.makes) {
      INFO("the page says the block makes " << f);
      CHECK(fs::exists(dir.path / f));
      CHECK((fs::exists(dir.path / f) && fs::file_size(dir.path / f) > 0));
    }
  }
  CHECK(commands >= 10);
  CHECK(python_blocks >= 1);
  CHECK(scripts >= 1);
}

TEST_CASE("guide: the page's test markers are read as written", "[cli][guide]") {
  const std::string page =
      "text\n<!-- guide-test\nappend: --set run.cycles=5\nreplace: 10:30:2 => 20\nmakes: a.h5 b.png\n-->\n"
      "```console\n$ vgas scan --freq 10:30:2 \\\n    --out a.h5\nprinted line\n$ vgas plot a.h5\n```\n"
      "```toml\n[box]\n```\n";
  const auto blocks = fenced_blocks(page);
  REQUIRE(blocks.size() == 2);
  CHECK(blocks[0].info == "console");
  CHECK(blocks[0].shrink.append == " --set run.cycles=5");
  REQUIRE(blocks[0].shrink.makes.size() == 2);
  CHECK(blocks[0].shrink.makes[1] == "b.png");
  const auto commands = console_commands(shrunk(blocks[0].text, blocks[0].shrink));
  REQUIRE(commands.size() == 2);
  CHECK(commands[0] == "vgas scan --freq 20  --out a.h5");
  CHECK(commands[1] == "vgas plot a.h5");
  CHECK(blocks[1].shrink.makes.empty());  // a marker applies to the next block only
}
