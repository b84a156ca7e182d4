#pragma once
// Ctrl-C during a scan: finish nothing more, keep what is stored, say how to resume. While a guard
// lives, SIGINT/SIGTERM set a flag instead of killing the process (a second signal kills).
#include <functional>

namespace vgas::compare {

class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  bool fired() const;
  std::function<bool()> flag() const;
};

}  // namespace vgas::compare
