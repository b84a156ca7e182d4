#include "core/run/progress.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <cstdio>

namespace vgas {

Progress::Progress(Mode mode, std::string label)
    : mode_(mode), label_(std::move(label)), start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

Progress Progress::for_stderr(bool quiet, std::string label) {
  if (quiet) return Progress(Mode::quiet, std::move(label));
  return Progress(isatty(fileno(stderr)) ? Mode::bar : Mode::lines, std::move(label));
}

void Progress::set_total(double total, std::string unit) {
  std::lock_guard lock(mutex_);
  total_ = total;
  unit_ = std::move(unit);
  done_ = 0;
  start_ = std::chrono::steady_clock::now();
}

void Progress::advance_to(double done) {
  std::lock_guard lock(mutex_);
  done_ = done;
  draw(false);
}

void Progress::add(double amount) {
  std::lock_guard lock(mutex_);
  done_ += amount;
  draw(false);
}

void Progress::message(const std::string& text) {
  if (mode_ == Mode::quiet) return;
  std::lock_guard lock(mutex_);
  if (mode_ == Mode::bar) fmt::print(stderr, "\r\033[K");
  fmt::print(stderr, "{}{}\n", label_.empty() ? "" : label_ + ": ", text);
}

void Progress::finish() {
  std::lock_guard lock(mutex_);
  draw(true);
  if (mode_ == Mode::bar) fmt::print(stderr, "\n");
}

void Progress::draw(bool force) {
  if (mode_ == Mode::quiet) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_draw_).count();
  if (!force && since < (mode_ == Mode::bar ? 0.2 : 10.0)) return;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? done_ / elapsed : 0;
  const double frac = total_ > 0 ? std::min(1.0, done_ / total_) : 0;
  const double eta = rate > 0 && total_ > done_ ? (total_ - done_) / rate : 0;
  const std::string head = label_.empty() ? "" : label_ + " ";
  if (mode_ == Mode::bar) {
    const int width = 30, filled = static_cast<int>(frac * width);
    fmt::print(stderr, "\r\033[K{}[{}{}] {:5.1f}%  {:.3g} {}/s  ETA {:.0f} s", head, std::string(filled, '#'),
               std::string(width - filled, '.'), 100 * frac, rate, unit_, eta);
  } else {
    fmt::print(stderr, "{}{:.0f}/{:.0f} {} ({:.1f}%), {:.3g} {}/s, ETA {:.0f} s\n", head, done_, total_, unit_,
               100 * frac, rate, unit_, eta);
  }
  std::fflush(stderr);
}

}  // namespace vgas
