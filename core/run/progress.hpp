#pragma once
// Progress on stderr (docs/architecture.md): a bar with rate and ETA on a terminal, plain periodic lines when
// not a terminal, nothing when quiet. Thread-safe; a scan shares one Progress among its threads.
#include <chrono>
#include <mutex>
#include <string>

namespace vgas {

class Progress {
 public:
  enum class Mode { bar, lines, quiet };
  explicit Progress(Mode mode = Mode::quiet, std::string label = "");
  static Progress for_stderr(bool quiet, std::string label);  // bar on a tty, lines otherwise

  // The total amount of work in arbitrary units (cycles, points, ...), and how much is done.
  void set_total(double total, std::string unit = "");
  void advance_to(double done);
  void add(double amount);
  void message(const std::string& text);
  void finish();
  bool quiet() const { return mode_ == Mode::quiet; }

 private:
  void draw(bool force);
  Mode mode_;
  std::string label_, unit_;
  double total_ = 0, done_ = 0;
  std::chrono::steady_clock::time_point start_, last_draw_;
  std::mutex mutex_;
};

}  // namespace vgas
