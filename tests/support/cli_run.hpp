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

// Shell words that wait (up to 60 s) until the process $pid — or, with `child`, its child (a vgas
// started under `timeout`) — catches `signal` (its SigCgt mask in /proc): a signal sent before vgas
// installs its handler kills it, or is lost (a background job of sh ignores SIGINT), and a fixed
// sleep was too short for an instrumented binary on a loaded machine.
inline std::string until_caught(int signal, bool child = false) {
  const std::string status = child ? "$(grep -l \"^PPid:[[:space:]]*$pid\\$\" /proc/[0-9]*/status 2>/dev/null | head -n 1)"
                                   : "/proc/$pid/status";
  return "for i in $(seq 600); do c=" + status + "; m=$(awk '/^SigCgt/{print $2}' \"$c\" 2>/dev/null); [ -n \"$m\" ] && " +
         "[ $(( (0x$m >> " + std::to_string(signal - 1) + ") & 1 )) = 1 ] && break; sleep 0.1; done; ";
}

}  // namespace cli_test
