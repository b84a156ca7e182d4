#pragma once
// Running the built `vgas` (VGAS_EXE) from the repository root in CLI tests.
#include <catch2/catch.hpp>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace cli_test {

struct Outcome {
  int status = -1;
  std::string output;  // stdout and stderr together
};

// Runs `command` with a shell in the repository root; "$VGAS" in it is the executable. With a time
// limit so that a wrong code path that starts a long run fails the test instead of hanging it.
inline Outcome shell(const std::string& command) {
  const std::string full = "cd '" + std::string(VGAS_SOURCE_DIR) + "' && VGAS='" + std::string(VGAS_EXE) + "' && (" +
                           command + ") 2>&1";
  Outcome out;
  FILE* pipe = popen(full.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) out.output.append(buffer.data(), n);
  const int raw = pclose(pipe);
  out.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return out;
}

// Runs `vgas ARGS` (timeout exits 124).
inline Outcome run_vgas(const std::string& args) { return shell("timeout 120 \"$VGAS\" " + args); }

}  // namespace cli_test
