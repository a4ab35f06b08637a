// The named steps of a long stage, logged as they run (issue 24, Deliver 4):
// each step's start, a heartbeat at least every `heartbeat` seconds while it
// runs (inside a library call such as gmsh's generator too: a thread of its
// own writes it), its end with elapsed time and peak memory; and a memory
// bound: past it the process ends with exit 2 and a message naming the step,
// instead of swapping the machine to a standstill.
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

  std::string tool_;
  std::int64_t max_bytes_;
  std::chrono::duration<double> heartbeat_;
  std::vector<Record> records_;
  struct Open {
    size_t record;
    std::chrono::steady_clock::time_point start;
  };
  std::vector<Open> open_;  // the open (nested) steps, innermost last
  std::chrono::steady_clock::time_point start_, last_line_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread watcher_;
};

}  // namespace tunica
