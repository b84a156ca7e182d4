#pragma once
// Ctrl-C or SIGTERM during a computing command (issue 29): finish nothing more, keep what is
// finished, say so, stop the children. While a guard lives, SIGINT/SIGTERM set a flag instead of
// killing the process. Signals within one second of the first count as that one (GNU `timeout`
// sends SIGTERM twice, and an impatient Ctrl-C often comes twice); a signal later than that kills
// as usual, for a user who really wants out. Guards nest: the outermost one installs the handler,
// and puts back the handlers it found when it goes (the interpreter's own in the Python module).
#include <functional>

#include "core/run/result.hpp"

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
};

// Whether a signal arrived while a guard lived (false without a guard): for code far from the
// command's guard, e.g. the wait for gnuplot.
bool interrupt_requested();
// Every SIGINT/SIGTERM counted, also those taken as the first: a child started after an interrupt
// (gnuplot drawing what was kept) is stopped only by a signal that comes while it runs.
int signals_received();
// The name of the first signal ("SIGINT", "SIGTERM"), or "" when none came.
const char* interrupt_signal_name();

}  // namespace vgas::compare
