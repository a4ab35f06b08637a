#include "core/progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>

namespace tunica {
namespace {

// One write per line, so lines of concurrent processes do not interleave.
void emit(const std::string& line) { std::cerr << ("[tunica] " + line + "\n") << std::flush; }

}  // namespace

std::string format_seconds(double s) {
  char buf[48];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%.1f s", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%d min %02d s", int(s) / 60, int(s) % 60);
  else
    std::snprintf(buf, sizeof buf, "%d h %02d min", int(s) / 3600, int(s) % 3600 / 60);
  return buf;
}

Progress::Progress(std::string label, long total)
    : label_(std::move(label)),
      total_(total),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {
  const char* env = std::getenv("TUNICA_PROGRESS");
  verbose_ = env ? std::strcmp(env, "1") == 0 : ::isatty(STDERR_FILENO) == 1;
}

void Progress::step(long n) {
  count_ += n;
  if (!verbose_ || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_print_ < std::chrono::milliseconds(500)) return;
  last_print_ = now;
  std::string line = label_ + " " + std::to_string(count_);
  if (total_ > 0) {
    line += "/" + std::to_string(total_) + " (" + std::to_string(100 * count_ / total_) + "%)";
    const double left = eta(elapsed(), count_, total_);
    if (left >= 0) line += ", ETA " + format_seconds(left);
  }
  emit(line);
}

void Progress::done() {
  if (finished_) return;
  finished_ = true;
  std::string line = label_ + " " + std::to_string(count_);
  if (total_ > 0) line += "/" + std::to_string(total_);
  emit(line + ", " + format_seconds(elapsed()));
}

double Progress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

double Progress::eta(double elapsed, long count, long total) {
  if (count <= 0 || total <= 0 || elapsed < 0) return -1;
  if (count >= total) return 0;
  return elapsed * double(total - count) / double(count);
}

void log_info(const std::string& message) { emit(message); }

}  // namespace tunica
