// libFuzzer target: whole `vgas` command lines (issue 29), through the CLI's parse and every check
// it makes (the scene, --set, the grids, every output path), with --dry-run put first so that
// nothing runs and nothing is written. The input is split at NUL bytes into the words after
// `vgas --dry-run`: paths, names and values may hold anything else (quotes, newlines, $(), ...).
//
// The contract: vgas::cli::run_vgas (app/cli.hpp) returns 0 (valid) or 2 (refused, naming what);
// 1 would be a failure that escaped as no InputError; a crash, a hang or a sanitizer report is
// caught by libFuzzer.
// And nothing is written: the fuzzer works in a folder of its own that must hold nothing but its
// link `data` to the repository's data/ (so that data/scenes/*.toml are found).
#include <dirent.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/cli.hpp"

namespace {

// Entries of the current folder besides . and ..
int entries_here() {
  DIR* d = ::opendir(".");
  if (!d) return -1;
  int n = 0;
  while (const dirent* e = ::readdir(d)) n += std::string(e->d_name) != "." && std::string(e->d_name) != "..";
  ::closedir(d);
  return n;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // A fresh folder as the current one: a relative output that --dry-run wrongly wrote shows.
  char name[] = "/tmp/vgas_fuzz_cli_XXXXXX";
  if (!::mkdtemp(name) || ::chdir(name) != 0) std::abort();
  if (::symlink(VGAS_SOURCE_DIR "/data", "data") != 0) std::abort();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> words{"vgas", "--dry-run", ""};
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == '\0') words.emplace_back();
    else words.back() += static_cast<char>(data[i]);
  }
  if (words.size() > 64) return -1;  // not kept in the corpus
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const int code = vgas::cli::run_vgas(static_cast<int>(words.size()), argv.data());
  if (code != 0 && code != 2) {
    std::fprintf(stderr, "fuzz contract broken: exit %d (a failure that is not an InputError)\n", code);
    std::abort();
  }
  if (entries_here() != 1) {
    std::fprintf(stderr, "fuzz contract broken: --dry-run wrote into the current folder\n");
    std::abort();
  }
  return 0;
}
