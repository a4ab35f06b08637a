// The named steps of a long stage, logged as they run (issue 24, Deliver 4):
// each step's start, a heartbeat at least every `heartbeat` seconds while it
// runs (inside a library call such as gmsh's generator too: a thread of its
// own writes it), its end with elapsed time and peak memory; and a memory
// bound: past it the process ends with exit 2 and a message naming the step,
// instead of swapping the machine to a standstill.
// Steps given an expected time (expect(), from a cost model) show the time
// left, in the step and in all (issue 29, Deliver 4); on a terminal a status
// line says it every second, in a log the heartbeat does.
//
//   StepLog log("tunica-mesh", max_memory_bytes);
//   { auto s = log.step("boundary layer"); ... }
//   log.write_json("mesh-log.json");
#pragma once
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace tunica {

/// Resident memory of this process now (bytes; /proc/self/statm), 0 if unknown.
std::int64_t resident_bytes();
/// Physical memory of the machine (bytes).
std::int64_t physical_memory_bytes();
/// "1.23 GB" / "456 MB".
std::string format_bytes(std::int64_t bytes);
/// "8 GB", "500 MB", "2.5 GiB" -> bytes; throws std::invalid_argument otherwise.
std::int64_t parse_bytes(const std::string& text);

class StepLog {
 public:
  struct Record {
    std::string name;
    double seconds = 0;
    std::int64_t peak_bytes = 0;
    double expected = -1;  ///< seconds on the reference machine (expect()); < 0: none
  };

  /// `max_bytes` <= 0: no bound.
  StepLog(std::string tool, std::int64_t max_bytes, double heartbeat_seconds = 30);
  ~StepLog();
  StepLog(const StepLog&) = delete;
  StepLog& operator=(const StepLog&) = delete;

  /// RAII: the step ends when the returned object goes out of scope, or when
  /// it goes on to the next (`s.then("next")`).
  class Scope {
   public:
    Scope(StepLog* log, const std::string& name);
    ~Scope() { close(); }
    Scope(Scope&& o) noexcept : log_(o.log_), record_(o.record_) { o.log_ = nullptr; }
    Scope& operator=(Scope&&) = delete;
    Scope(const Scope&) = delete;
    void close();
    /// Ends this step and starts `name` (in the process-wide log when this
    /// one had none).
    void then(const std::string& name);

   private:
    StepLog* log_;
    size_t record_ = 0;
  };
  Scope step(const std::string& name) { return Scope(this, name); }

  const std::vector<Record>& records() const { return records_; }

  /// The expected seconds, on the reference machine of the cost model, of
  /// steps in the order they run: a step done or running by that name and
  /// with no expectation yet takes its own now, the others when they begin
  /// (those passed over then are skipped). A new call replaces the steps
  /// still to come: a stage that goes over its steps again calls it again.
  void expect(const std::vector<std::pair<std::string, double>>& steps);
  /// How much slower than the reference this machine runs: the seconds of
  /// the finished steps over their expected seconds, once those reach
  /// `kSpeedBasis`, within [1/4, 4]; 1 before.
  double speed() const;
  static constexpr double kSpeedBasis = 0.5;
  /// Seconds left in the running (innermost) step and in all, at speed();
  /// < 0 where no step has an expectation.
  struct TimeLeft {
    double in_step = -1, in_all = -1;
  };
  TimeLeft time_left() const;

  std::int64_t max_bytes() const { return max_bytes_; }
  /// {"steps": [{name, seconds, peak_memory_mb}], "peak_memory_mb", "max_memory_mb"}, atomically.
  void write_json(const std::string& file) const;

  /// The process-wide log a tool set up (nullptr when none): library code
  /// marks its steps with `StepLog::mark("...")` without a log passed down.
  static StepLog* current();
  static Scope mark(const std::string& name);

 private:
  size_t begin(const std::string& name);
  void end(size_t record);
  void watch();  // the heartbeat thread
  TimeLeft time_left_locked(std::chrono::steady_clock::time_point now) const;
  double speed_locked() const;
  std::string running_line(std::chrono::steady_clock::time_point now) const;

  std::string tool_;
  std::int64_t max_bytes_;
  std::chrono::duration<double> heartbeat_;  // TUNICA_HEARTBEAT=<seconds> overrides it
  std::vector<Record> records_;
  struct Open {
    size_t record;
    std::chrono::steady_clock::time_point start;
  };
  std::vector<Open> open_;  // the open (nested) steps, innermost last
  std::vector<std::pair<std::string, double>> to_come_;  // expected steps not begun
  std::chrono::steady_clock::time_point start_, last_line_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread watcher_;
};

}  // namespace tunica
