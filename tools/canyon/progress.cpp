#include "tools/canyon/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace canyon::cli {

Progress::Progress(std::string what, std::size_t total, std::string unit)
    : what_(std::move(what)), unit_(std::move(unit)), total_(total), tty_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

void Progress::update(std::size_t done) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const double left = rate > 0 ? (total_ - done) / rate : 0.0;
  const std::size_t decile = total_ ? done * 10 / total_ : 10;
  if (tty_) {
    if (done != total_ && now - last_draw_ < std::chrono::milliseconds(200)) return;
    std::fprintf(stderr, "\r%s %zu/%zu  %.1f %s/s  %.0f s left   ", what_.c_str(), done, total_, rate, unit_.c_str(),
                 left);
  } else {
    if (decile == last_decile_ && done != total_) return;
    std::fprintf(stderr, "%s %zu/%zu  %.1f %s/s  %.0f s left\n", what_.c_str(), done, total_, rate, unit_.c_str(), left);
  }
  last_decile_ = decile;
  last_draw_ = now;
  std::fflush(stderr);
}

void Progress::note(const std::string& line) {
  std::fprintf(stderr, "%s%s\n", tty_ ? "\r\33[K" : "", line.c_str());
  std::fflush(stderr);
}

void Progress::finish() {
  if (tty_) std::fprintf(stderr, "\n");
}

}  // namespace canyon::cli
