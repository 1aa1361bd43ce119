#include "c2g/common/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace c2g {

Progress::Progress(std::string label, std::size_t total, bool enabled)
    : label_(std::move(label)), total_(total), enabled_(enabled) {
  start_ = last_draw_ = std::chrono::steady_clock::now();
}

Progress::~Progress() {
  if (!finished_) finish();
}

void Progress::update(std::size_t done, const std::string& extra) {
  done_ = done;
  auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(100) && done_ < total_) return;
  last_draw_ = now;
  draw(extra);
}

void Progress::finish(const std::string& extra) {
  if (finished_) return;
  finished_ = true;
  done_ = total_;
  draw(extra);
  if (enabled_) std::fputc('\n', stderr);
}

void Progress::draw(const std::string& extra) {
  if (!enabled_) return;
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double frac = total_ ? static_cast<double>(done_) / static_cast<double>(total_) : 1.0;
  const int width = 30;
  const int filled = static_cast<int>(frac * width);
  std::string bar(filled, '#');
  bar.resize(width, '.');
  const double rate = secs > 0 ? static_cast<double>(done_) / secs : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : 0.0;
  // A carriage return redraws the line on a terminal; in a log file each draw is its own line.
  const char* end = isatty(fileno(stderr)) ? "\r" : "\n";
  std::fprintf(stderr, "%s [%s] %zu/%zu %.1f/s %.0fs eta %.0fs %s%s", label_.c_str(), bar.c_str(), done_, total_, rate,
               secs, eta, extra.c_str(), end);
  std::fflush(stderr);
}

}  // namespace c2g
