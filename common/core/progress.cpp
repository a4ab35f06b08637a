#include "core/progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <mutex>

namespace tunica {
namespace {

// The status line (log_status) shown last on a terminal, redrawn after
// every other line until the next status replaces it; "" when none.
std::mutex g_terminal;
std::string g_status;
std::vector<std::string> g_warnings;  // log_warning's, guarded by g_terminal
const void* g_status_owner = nullptr;  // who showed it (a Progress), or null

bool stderr_is_terminal() {
  static const bool terminal = [] {
    const char* env = std::getenv("TUNICA_PLAIN_LOG");
    return ::isatty(STDERR_FILENO) == 1 && !(env && std::strcmp(env, "1") == 0);
  }();
  return terminal;
}

void end_status_line() {
  std::lock_guard<std::mutex> lock(g_terminal);
  if (!g_status.empty()) std::cerr << "\n" << std::flush;
  g_status.clear();
}

// One write per line, so lines of concurrent processes do not interleave.
void emit(const std::string& line) {
  std::lock_guard<std::mutex> lock(g_terminal);
  if (g_status.empty()) {
    std::cerr << ("[tunica] " + line + "\n") << std::flush;
    return;
  }
  std::cerr << ("\r\x1b[K[tunica] " + line + "\n[tunica] " + g_status) << std::flush;
}

}  // namespace

bool status_line_in_place() { return stderr_is_terminal(); }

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

Progress::Progress(std::string label, long total, bool report_steps)
    : label_(std::move(label)),
      total_(total),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {
  const char* env = std::getenv("TUNICA_PROGRESS");
  verbose_ = report_steps && (env ? std::strcmp(env, "1") == 0 : ::isatty(STDERR_FILENO) == 1);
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
  log_status(line, this);
}

void Progress::done() {
  if (finished_) return;
  finished_ = true;
  std::string line = label_ + " " + std::to_string(count_);
  if (total_ > 0) line += "/" + std::to_string(total_);
  finish_status(line + ", " + format_seconds(elapsed()), this);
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

void log_warning(const std::string& message) {
  {
    std::lock_guard<std::mutex> lock(g_terminal);
    g_warnings.push_back(message);
  }
  emit("warning: " + message);
}

std::vector<std::string> logged_warnings() {
  std::lock_guard<std::mutex> lock(g_terminal);
  return g_warnings;
}

void log_status(const std::string& message, const void* owner) {
  if (!stderr_is_terminal()) return emit(message);
  static const int registered = std::atexit(end_status_line);  // the shell's prompt on a line of its own
  (void)registered;
  std::lock_guard<std::mutex> lock(g_terminal);
  g_status = message;
  g_status_owner = owner;
  std::cerr << ("\r\x1b[K[tunica] " + message) << std::flush;
}

void finish_status(const std::string& message, const void* owner) {
  {
    std::lock_guard<std::mutex> lock(g_terminal);
    if (!g_status.empty()) {
      // Its own status line gives way to the final one; another's stays.
      std::cerr << (g_status_owner == owner && owner ? "\r\x1b[K" : "\n") << std::flush;
      g_status.clear();
    }
  }
  emit(message);
}

}  // namespace tunica
