#include "core/step_log.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/atomic_output.hpp"
#include "core/progress.hpp"

namespace tunica {
namespace {

StepLog* g_current = nullptr;

double mb(std::int64_t bytes) { return std::round(double(bytes) / 1048576.0 * 10) / 10; }

}  // namespace

std::int64_t resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  if (!(statm >> pages >> resident)) return 0;
  return std::int64_t(resident) * ::sysconf(_SC_PAGESIZE);
}

std::int64_t physical_memory_bytes() {
  return std::int64_t(::sysconf(_SC_PHYS_PAGES)) * ::sysconf(_SC_PAGESIZE);
}

std::string format_bytes(std::int64_t bytes) {
  char buf[32];
  if (bytes >= (std::int64_t(1) << 30))
    std::snprintf(buf, sizeof buf, "%.2f GB", double(bytes) / double(std::int64_t(1) << 30));
  else
    std::snprintf(buf, sizeof buf, "%.0f MB", double(bytes) / 1048576.0);
  return buf;
}

std::int64_t parse_bytes(const std::string& text) {
  std::istringstream in(text);
  double value = 0;
  std::string unit;
  if (!(in >> value) || !(value > 0)) throw std::invalid_argument("not a positive amount of memory");
  in >> unit;
  std::string rest;
  if (in >> rest) throw std::invalid_argument("one number and one unit expected");
  // GB and GiB alike: binary units, as top and ps report memory.
  double scale = 0;
  if (unit == "GB" || unit == "GiB" || unit == "G") scale = double(std::int64_t(1) << 30);
  else if (unit == "MB" || unit == "MiB" || unit == "M") scale = 1048576.0;
  else throw std::invalid_argument("unit '" + unit + "': use MB or GB");
  return std::int64_t(value * scale);
}

StepLog::StepLog(std::string tool, std::int64_t max_bytes, double heartbeat_seconds)
    : tool_(std::move(tool)),
      max_bytes_(max_bytes),
      heartbeat_(heartbeat_seconds),
      start_(std::chrono::steady_clock::now()) {
  if (const char* env = std::getenv("TUNICA_HEARTBEAT")) {
    char* end = nullptr;
    const double seconds = std::strtod(env, &end);
    if (end != env && seconds > 0) heartbeat_ = std::chrono::duration<double>(seconds);
  }
  g_current = this;
  watcher_ = std::thread([this] { watch(); });
}

StepLog::~StepLog() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  watcher_.join();
  if (g_current == this) g_current = nullptr;
}

StepLog* StepLog::current() { return g_current; }

StepLog::Scope StepLog::mark(const std::string& name) { return Scope(g_current, name); }

StepLog::Scope::Scope(StepLog* log, const std::string& name) : log_(log) {
  if (log_) record_ = log_->begin(name);
}

void StepLog::Scope::then(const std::string& name) {
  StepLog* log = log_ ? log_ : g_current;
  close();
  log_ = log;
  if (log_) record_ = log_->begin(name);
}

void StepLog::Scope::close() {
  if (log_) log_->end(record_);
  log_ = nullptr;
}

size_t StepLog::begin(const std::string& name) {
  std::lock_guard<std::mutex> lock(mutex_);
  records_.push_back({name, 0, resident_bytes()});
  open_.push_back({records_.size() - 1, std::chrono::steady_clock::now()});
  last_line_ = open_.back().start;
  const auto expected = std::find_if(to_come_.begin(), to_come_.end(), [&](const auto& e) { return e.first == name; });
  std::string line = tool_ + ": " + name + " ...";
  if (expected != to_come_.end()) {
    records_.back().expected = expected->second;
    to_come_.erase(to_come_.begin(), expected + 1);  // the steps before it were skipped
    const auto left = time_left_locked(open_.back().start);
    line += " (expected " + format_seconds(left.in_step) + ", " + format_seconds(left.in_all) + " left in all)";
  }
  log_info(line);
  return records_.size() - 1;
}

void StepLog::end(size_t record) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = std::find_if(open_.begin(), open_.end(), [&](const Open& o) { return o.record == record; });
  if (it == open_.end()) return;
  Record& r = records_[record];
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->start).count();
  r.peak_bytes = std::max(r.peak_bytes, resident_bytes());
  finish_status(tool_ + ": " + r.name + " done, " + format_seconds(r.seconds) + ", peak memory " +
                    format_bytes(r.peak_bytes),
                this);
  open_.erase(it);
  // An enclosing step saw this step's peak too.
  for (const Open& o : open_) records_[o.record].peak_bytes = std::max(records_[o.record].peak_bytes, r.peak_bytes);
  last_line_ = std::chrono::steady_clock::now();
}

void StepLog::expect(const std::vector<std::pair<std::string, double>>& steps) {
  std::lock_guard<std::mutex> lock(mutex_);
  to_come_.clear();
  size_t done = 0;  // records before this index are matched or passed
  for (const auto& [name, seconds] : steps) {
    size_t k = done;
    while (k < records_.size() && !(records_[k].name == name && records_[k].expected < 0)) ++k;
    if (k < records_.size()) {
      records_[k].expected = seconds, done = k + 1;
      continue;
    }
    to_come_.emplace_back(name, seconds);
  }
}

double StepLog::speed_locked() const {
  double seconds = 0, expected = 0;
  for (size_t k = 0; k < records_.size(); ++k) {
    const bool open = std::any_of(open_.begin(), open_.end(), [&](const Open& o) { return o.record == k; });
    if (records_[k].expected >= 0 && !open) seconds += records_[k].seconds, expected += records_[k].expected;
  }
  return expected < kSpeedBasis ? 1.0 : std::clamp(seconds / expected, 0.25, 4.0);
}

StepLog::TimeLeft StepLog::time_left_locked(std::chrono::steady_clock::time_point now) const {
  TimeLeft left;
  const double f = speed_locked();
  double later = 0;
  for (const auto& e : to_come_) later += f * e.second;
  if (!open_.empty() && records_[open_.back().record].expected >= 0) {
    const double in_step = std::chrono::duration<double>(now - open_.back().start).count();
    left.in_step = std::max(0.0, f * records_[open_.back().record].expected - in_step);
    left.in_all = left.in_step + later;
  } else if (!to_come_.empty()) {
    left.in_all = later;
  }
  return left;
}

double StepLog::speed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return speed_locked();
}

StepLog::TimeLeft StepLog::time_left() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return time_left_locked(std::chrono::steady_clock::now());
}

// "<step>: 40.0 s (1 min 10 s in all), about 30.0 s left of it, 2 min left
// in all, memory 1.20 GB"; past its expectation, "past the expected 25.0 s".
std::string StepLog::running_line(std::chrono::steady_clock::time_point now) const {
  const Record& r = records_[open_.back().record];
  const double in_step = std::chrono::duration<double>(now - open_.back().start).count();
  std::string line = tool_ + ": " + r.name + ": " + format_seconds(in_step) + " (" +
                     format_seconds(std::chrono::duration<double>(now - start_).count()) + " in all)";
  const TimeLeft left = time_left_locked(now);
  if (r.expected >= 0 && left.in_step > 0)
    line += ", about " + format_seconds(left.in_step) + " left of it";
  else if (r.expected >= 0)
    line += ", past the expected " + format_seconds(speed_locked() * r.expected);
  if (left.in_all >= 0) line += ", about " + format_seconds(left.in_all) + " left in all";
  return line + ", memory " + format_bytes(resident_bytes());
}

// Samples the resident memory twice a second: each open step keeps its peak,
// past the bound the process ends (from this thread: the main one may be deep
// inside gmsh); on a terminal the status line says where the step is every
// second, and every `heartbeat_` without a line a plain one is written.
void StepLog::watch() {
  std::unique_lock<std::mutex> lock(mutex_);
  auto last_status = start_;
  while (!wake_.wait_for(lock, std::chrono::milliseconds(500), [this] { return stop_; })) {
    const std::int64_t now_bytes = resident_bytes();
    for (const Open& o : open_) records_[o.record].peak_bytes = std::max(records_[o.record].peak_bytes, now_bytes);
    const std::string step = open_.empty() ? std::string("(between steps)") : records_[open_.back().record].name;
    if (max_bytes_ > 0 && now_bytes > max_bytes_) {
      log_info(tool_ + ": error: " + step + ": memory " + format_bytes(now_bytes) + " is past the bound of " +
               format_bytes(max_bytes_) +
               " (mesh.max_memory); stopped before the machine swaps. Coarser sizes "
               "(mesh.size, lumen.surface_size) or a larger bound.");
      std::_Exit(2);
    }
    const auto now = std::chrono::steady_clock::now();
    if (open_.empty()) continue;
    if (status_line_in_place() && now - last_status >= std::chrono::seconds(1)) {
      last_status = now;
      log_status(running_line(now), this);
    } else if (!status_line_in_place() && now - last_line_ >= heartbeat_) {
      last_line_ = now;
      log_info(running_line(now));
    }
  }
}

void StepLog::write_json(const std::string& file) const {
  nlohmann::json steps = nlohmann::json::array();
  std::int64_t peak = 0;
  for (const auto& r : records_) {
    steps.push_back({{"step", r.name}, {"seconds", std::round(r.seconds * 100) / 100}, {"peak_memory_mb", mb(r.peak_bytes)}});
    if (r.expected >= 0) steps.back()["expected_reference_seconds"] = std::round(r.expected * 100) / 100;
    peak = std::max(peak, r.peak_bytes);
  }
  nlohmann::json j = {{"tool", tool_},
                      {"steps", steps},
                      {"seconds", std::round(std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count() * 100) / 100},
                      {"peak_memory_mb", mb(peak)},
                      {"max_memory_mb", max_bytes_ > 0 ? nlohmann::json(mb(max_bytes_)) : nlohmann::json(nullptr)}};
  OutputSet out;
  write_text_file(out.add(file), j.dump(1) + "\n");
  out.commit();
}

}  // namespace tunica
