#pragma once
// A small terminal progress bar (Debian 12 has no progress-bar library). Prints to stderr, at most ~10 times/s.
#include <chrono>
#include <cstddef>
#include <string>

namespace c2g {

class Progress {
 public:
  Progress(std::string label, std::size_t total, bool enabled = true);
  ~Progress();
  // Advance to `done` items; `extra` is appended to the line (for example the current loss).
  void update(std::size_t done, const std::string& extra = "");
  void finish(const std::string& extra = "");

 private:
  void draw(const std::string& extra);
  std::string label_;
  std::size_t total_;
  std::size_t done_ = 0;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace c2g
