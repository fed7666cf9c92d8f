#pragma once
// Progress of long work on stderr: frames done, rate, time left. On a terminal one line is redrawn in
// place; otherwise (logs, CI) a line is printed every tenth of the way.
#include <chrono>
#include <cstddef>
#include <string>

namespace canyon::cli {

class Progress {
 public:
  Progress(std::string what, std::size_t total, std::string unit = "frames");
  void update(std::size_t done);
  // A line of its own on stderr; on a terminal it replaces the progress line, which the next update redraws.
  void note(const std::string& line);
  void finish();

 private:
  std::string what_, unit_;
  std::size_t total_;
  bool tty_;
  std::size_t last_decile_ = 0;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace canyon::cli
