#pragma once
// Ctrl-C during a scan: finish nothing more, keep what is stored, say how to resume. While a guard
// lives, SIGINT/SIGTERM set a flag instead of killing the process (a second signal kills); the
// handlers it found are restored when it goes. One guard at a time (the CLI's command, or one
// run, scan or comparison of the Python module called from the interpreter's main thread).
#include <signal.h>

#include <functional>

#include "core/result.hpp"

namespace vgas::compare {

// A run stopped by SIGINT or SIGTERM: flagged incomplete, and says so in its messages.
void flag_interrupted(Result& result);

class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  bool fired() const;
  std::function<bool()> flag() const;

 private:
  struct sigaction previous_int_, previous_term_;
};

}  // namespace vgas::compare
