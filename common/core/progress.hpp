// Progress with an ETA on standard error, for work that can take seconds.
#pragma once
#include <chrono>
#include <string>
#include <vector>

namespace tunica {

/// Progress p("lofting", n_branches); for (...) { ...; p.step(); } p.done();
/// Prints "[tunica] lofting 3/7 (43%), ETA 4.2 s" at most every 0.5 s
/// (and always at the end) when stderr is a terminal or TUNICA_PROGRESS=1;
/// otherwise only the final line, to keep logs short.
class Progress {
 public:
  /// report_steps false: only the final line (the caller reports each step).
  Progress(std::string label, long total, bool report_steps = true);
  void step(long n = 1);
  void done();
  /// Seconds since construction.
  double elapsed() const;
  /// Estimated seconds left after `count` of `total` steps (linear model); <0 if unknown.
  static double eta(double elapsed, long count, long total);

 private:
  std::string label_;
  long total_, count_ = 0;
  std::chrono::steady_clock::time_point start_, last_print_;
  bool verbose_;
  bool finished_ = false;
};

/// "4.2 s", "3 min 07 s", "1 h 05 min".
std::string format_seconds(double seconds);

/// One-line log message on stderr prefixed with the tool name.
void log_info(const std::string& message);
/// log_info("warning: " + message), and kept: run_tool writes the
/// warnings of a run into its folder's tool-log.json (core/run_log.hpp),
/// where the case report shows them.
void log_warning(const std::string& message);
/// The warnings this process logged, in order.
std::vector<std::string> logged_warnings();

/// A line of progress: on a terminal it replaces the previous one in place
/// (and stays the last line, below every log_info, until the next; a
/// newline ends it at exit); elsewhere (a log file, CI, TUNICA_PLAIN_LOG=1)
/// a plain line like log_info's. `owner`: who shows it (a Progress), so
/// that its finish_status replaces it.
void log_status(const std::string& message, const void* owner = nullptr);
/// Whether log_status replaces its line in place (stderr is a terminal and
/// TUNICA_PLAIN_LOG is not 1); a caller that updates often asks first.
bool status_line_in_place();
/// A final line: it replaces the status line `owner` showed; another
/// owner's stays, on a line of its own.
void finish_status(const std::string& message, const void* owner = nullptr);

}  // namespace tunica
